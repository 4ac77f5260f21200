// End-to-end test of the design aids (issue 14) of the built site (dist/)
// in headless Chromium:
//
//   node tests/e2e/design.test.mjs      (after `trunk build --release`)
//
// Checks: clicking a pole shows its ranked parameters with their direction,
// and another pole gives another ranking; the stability map draws from the
// worker, coarse first, then row slices until every cell is in; a click on
// the map moves both controls (their boxes, the pole map and the URL
// follow); a newer map request cancels an older one, whose cells are never
// drawn (a slow worker through `data-test-worker-delay`); the robust range
// of the map's y parameter; bad range input is a sentence, not a crash; the
// done-when sequence of issue 14 (GFL's critical pole -> the gain to move ->
// move it -> the boundary on the map moves); "try it" (issue 24: the slider
// moves, predicted and actual shift shown, the actual is the selected
// pole; design knobs by default, the toggle adds the rest), with screenshots in
// target/e2e/ (and docs/screenshots/design-aids-1280x800.png with
// UPDATE_SCREENSHOTS=1); hovering map cells reads each out as `hvc map`
// computes it (deciding mode, Hz, leader), an infeasible cell says so, a
// tap reads and its button sets the point; no console error, no request
// leaving the site.

import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { serve, launch, ready, ROOT, DIST, checklist } from './lib.mjs';
import { hoverMap, nativeMap, nativeCell, assertReadoutIsCell } from './map-hover.mjs';

const OUT = path.join(ROOT, 'target', 'e2e');
const SHOTS = path.join(ROOT, 'docs', 'screenshots');

const { check, finish } = checklist();

const mapData = (page) => page.evaluate(() => ({ ...document.getElementById('stability-map').dataset }));

async function mapDone(page, timeout = 60000) {
  await page.waitForFunction(() => {
    const d = document.getElementById('stability-map').dataset;
    return d.state === 'done' && d.job === d.posted;
  }, null, { timeout });
  return mapData(page);
}

/** Clicks the pole of `mode` nearest `(re, im)` (1/s, rad/s) on #pole-map. */
async function clickPole(page, re, im) {
  const at = await page.evaluate(([re, im]) => {
    const c = document.getElementById('pole-map');
    const [x0, x1, y0, y1, r0, r1, h0, h1] = c.dataset.frame.split(',').map(Number);
    const k = c.clientWidth / c.width;
    const px = x0 + (re - r0) / (r1 - r0) * (x1 - x0);
    const py = y1 - (im / (2 * Math.PI) - h0) / (h1 - h0) * (y1 - y0);
    const b = c.getBoundingClientRect();
    return { x: b.left + px * k, y: b.top + py * k };
  }, [re, im]);
  await page.mouse.click(at.x, at.y);
}

/** The page's poles of `mode` (from #pole-map's data-poles). */
const poles = async (page, mode) => JSON.parse(await page.getAttribute('#pole-map', 'data-poles'))[mode];

/** The ranked list on screen. */
const ranking = (page) => page.evaluate(() => {
  const s = document.getElementById('pole-sens');
  return {
    key: s.dataset.key,
    ms: Number(s.dataset.ms),
    items: [...s.querySelectorAll('li')].map((li) => ({
      param: li.dataset.param, control: li.dataset.control, re: Number(li.dataset.re), text: li.innerText,
    })),
  };
});

/** Clicks #stability-map at fractions (fx, fy) of its plotting area (fy from
 *  the bottom); returns the parameter values there. */
async function clickMap(page, fx, fy) {
  await page.locator('#stability-map').scrollIntoViewIfNeeded();
  const at = await page.evaluate(([fx, fy]) => {
    const c = document.getElementById('stability-map');
    const [x0, x1, y0, y1, a, b, c0, c1] = c.dataset.frame.split(',').map(Number);
    const k = c.clientWidth / c.width;
    const r = c.getBoundingClientRect();
    return {
      x: r.left + (x0 + fx * (x1 - x0)) * k, y: r.top + (y1 - fy * (y1 - y0)) * k,
      vx: a + fx * (b - a), vy: c0 + fy * (c1 - c0),
    };
  }, [fx, fy]);
  await page.mouse.click(at.x, at.y);
  return { x: at.vx, y: at.vy };
}

async function main() {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), 'dist/index.html missing: run `trunk build --release` first');
  fs.mkdirSync(OUT, { recursive: true });
  const server = await serve();
  const origin = `http://127.0.0.1:${server.address().port}`;
  const { page, problems, close } = await launch(origin, { width: 1280, height: 800 });
  try {
    await page.goto(origin + '/?preset=paper-demo');
    await ready(page);

    await check('the stability map draws from the worker: GFL over Zg and kp_pll, every cell, a boundary', async () => {
      const d = await mapDone(page);
      assert.equal(d.mode, 'GFL');
      assert.equal(d.x, 'zg');
      assert.equal(d.y, 'kp-pll');
      assert.equal(d.cells, '10000');
      assert.equal(d.cellsDone, '10000');
      assert.equal(d.coarse, 'true');
      assert.ok(Number(d.segments) > 50, `boundary segments: ${d.segments}`);
      assert.equal(d.xRange, '0.05,0.95', 'x = Zg over the sweep range');
      assert.equal(d.current, '0.7,0.417');
      assert.equal(await page.textContent('#map-error'), '');
    });

    await check('the robust range of kp_pll over the Zg sweep is in a sentence', async () => {
      await page.waitForFunction(() => document.getElementById('map-robust').dataset.state === 'done');
      const t = await page.textContent('#map-robust');
      assert.match(t, /kp_pll .*keeps GFL stable for every Zg in 0\.05\.\.0\.95 pu|No kp_pll in .* keeps GFL stable for every Zg in 0\.05\.\.0\.95 pu/);
      assert.ok(Array.isArray(JSON.parse(await page.getAttribute('#map-robust', 'data-ranges'))));
    });

    let gflRanking;
    await check('hovering two cells reads each out as hvc map computes it (mode, Hz, leader), and sets nothing', async () => {
      const before = (await mapDone(page)).current;
      const seen = [];
      for (const [fx, fy] of [[0.2, 0.3], [0.85, 0.75]]) {
        const r = await hoverMap(page, 'stability-map', 'map-readout', fx, fy);
        const cell = nativeCell(['--preset', 'paper-demo', '--mode', 'GFL'], 'Zg', Number(r.x), 'ctrl.kp_pll', Number(r.y));
        assertReadoutIsCell(r, cell, `cell ${r.cell}`);
        assert.ok(r.text.startsWith(`Zg = ${Number(Number(r.x).toPrecision(4))} pu, kp_pll = `), r.text);
        assert.ok(r.text.includes(`led by GFL, top state ${cell.state.replace(/^inv\./, '')}`), r.text);
        seen.push(r);
      }
      assert.notEqual(seen[0].cell, seen[1].cell);
      assert.notEqual(seen[0].text, seen[1].text);
      assert.equal((await mapData(page)).current, before, 'hovering sets no control');
      await page.mouse.move(0, 0);
      await page.waitForFunction(() => document.getElementById('map-readout').dataset.cell === undefined);
      assert.match(await page.textContent('#map-readout'), /Point at the map/);
    });

    await check("clicking GFL's critical pole ranks the parameters that move it, with the direction", async () => {
      const gfl = await poles(page, 'GFL');
      const crit = gfl.filter((p) => p[1] >= 0).sort((a, b) => b[0] - a[0])[0];
      await page.evaluate(() => window.scrollTo(0, 0));
      await clickPole(page, crit[0], crit[1]);
      await page.waitForFunction(() => (document.getElementById('pole-sens').dataset.key || '').startsWith('GFL|'));
      const r = await ranking(page);
      const [, re] = r.key.split('|').map(Number);
      assert.ok(Math.abs(re - crit[0]) < 1e-3 * Math.max(1, Math.abs(crit[0])), `ranked pole ${r.key} vs clicked ${crit}`);
      assert.ok(r.items.length >= 3 && r.items.length <= 6, `${r.items.length} ranked`);
      for (let k = 1; k < r.items.length; k++) {
        assert.ok(Math.abs(r.items[k - 1].re) >= Math.abs(r.items[k].re), 'ranked by |Re p dlambda/dp|');
      }
      for (const it of r.items) {
        const verb = it.re < 0 ? 'raise' : 'lower';
        // "raise PLL kp_pll: damps this mode", or the knob is at its slider's end.
        const end = it.re < 0 ? 'maximum' : 'minimum';
        assert.match(it.text, new RegExp(`^(${verb} [^:]+: damps this mode|\\S.* is at its ${end})`), it.text);
      }
      // Named by the page's control labels where the path is a control.
      assert.ok(r.items.some((it) => it.control === 'kp-pll' && /kp_pll/.test(it.text)), JSON.stringify(r.items));
      assert.ok(r.ms < 50, `sensitivities took ${r.ms} ms`);
      gflRanking = r;
      console.log(`  GFL critical pole ${crit[0].toFixed(2)}+j${crit[1].toFixed(1)}: ${r.items.map((i) => i.text.split(':')[0]).join(', ')} (${r.ms} ms)`);
    });

    await check('another pole gives another ranking; a ranked entry focuses its control', async () => {
      const gfm = await poles(page, 'GFM');
      const p = gfm.filter((z) => z[1] > 0).sort((a, b) => b[0] - a[0])[0];
      await clickPole(page, p[0], p[1]);
      await page.waitForFunction(() => (document.getElementById('pole-sens').dataset.key || '').startsWith('GFM|'));
      const r = await ranking(page);
      assert.notDeepEqual(r.items.map((i) => i.param), gflRanking.items.map((i) => i.param));
      const first = r.items.find((i) => i.control);
      await page.click(`#pole-sens button[data-focus="${first.control}"]`);
      assert.equal(await page.evaluate(() => document.activeElement.id), `${first.control}-number`);
    });

    await check('a click on the map sets both controls; the pole map, the marker and the URL follow', async () => {
      await mapDone(page);
      const draws = Number(await page.getAttribute('#pole-map', 'data-draws'));
      const want = await clickMap(page, 0.3, 0.7);
      await page.waitForFunction((d) => Number(document.getElementById('pole-map').dataset.draws) > d, draws);
      const zg = Number(await page.inputValue('#zg-number'));
      const kp = Number(await page.inputValue('#kp-pll-number'));
      const tol = (a, b) => Math.abs(a - b) <= 0.01 * Math.abs(b) + 1e-3;
      assert.ok(tol(zg, want.x), `zg box ${zg}, clicked ${want.x}`);
      assert.ok(tol(kp, want.y), `kp_pll box ${kp}, clicked ${want.y}`);
      assert.equal(await page.getAttribute('#pole-map', 'data-zg'), String(zg));
      assert.equal((await mapData(page)).current, `${zg},${kp}`);
      await page.waitForFunction(([z, k]) => location.search.includes(`zg=${z}`) && location.search.includes(`=${k}`), [zg, kp]);
      // Both axes are the map's own: the map is not recomputed.
      const d = await mapData(page);
      assert.equal(d.state, 'done');
    });

    await check('coarse first, then row slices: cells done grow to the full grid', async () => {
      await page.evaluate(() => { document.body.dataset.testWorkerDelay = '60'; });
      await page.evaluate(() => {
        window.__cells = [];
        const c = document.getElementById('stability-map');
        new MutationObserver(() => window.__cells.push([c.dataset.coarse, Number(c.dataset.cellsDone), c.dataset.job, c.dataset.posted]))
          .observe(c, { attributes: true, attributeFilter: ['data-cells-done', 'data-coarse'] });
      });
      await page.fill('#map-y-to', '0.9');
      await page.dispatchEvent('#map-y-to', 'change');
      const d = await mapDone(page);
      assert.equal(d.yRange, '0.1,0.9');
      const seen = await page.evaluate(() => window.__cells);
      const mine = seen.filter((s) => s[2] === d.posted);
      assert.ok(mine.length >= 10, `slices seen: ${JSON.stringify(mine)}`);
      assert.equal(mine[0][0], 'true', 'the coarse grid comes first');
      assert.equal(mine[0][1], 0, 'with no full-grid cell yet');
      for (let k = 1; k < mine.length; k++) assert.ok(mine[k][1] >= mine[k - 1][1], 'cells done never shrink');
      assert.equal(mine[mine.length - 1][1], 10000);
      await page.evaluate(() => { delete document.body.dataset.testWorkerDelay; });
    });

    await check('a newer map request cancels the older one, whose cells are never drawn', async () => {
      await page.evaluate(() => { document.body.dataset.testWorkerDelay = '150'; });
      const cancelled0 = Number(await page.evaluate(() => document.body.dataset.jobsCancelled || 0));
      await page.fill('#map-y-from', '0.15');
      await page.dispatchEvent('#map-y-from', 'change');
      const older = (await mapData(page)).posted;
      // Wait until the older job has drawn its coarse grid, then supersede it.
      await page.waitForFunction((id) => document.getElementById('stability-map').dataset.job === id, older);
      await page.evaluate(() => {
        window.__jobs = [];
        const c = document.getElementById('stability-map');
        new MutationObserver(() => window.__jobs.push([c.dataset.posted, c.dataset.job]))
          .observe(c, { attributes: true, attributeFilter: ['data-job', 'data-cells-done', 'data-posted'] });
      });
      await page.fill('#map-y-from', '0.2');
      await page.dispatchEvent('#map-y-from', 'change');
      const newer = (await mapData(page)).posted;
      assert.ok(Number(newer) > Number(older));
      await page.evaluate(() => { delete document.body.dataset.testWorkerDelay; });
      const d = await mapDone(page);
      assert.equal(d.job, newer);
      assert.equal(d.yRange, '0.2,0.9');
      const jobs = (await page.evaluate(() => window.__jobs)).filter(([p]) => p === newer).map(([, j]) => j);
      assert.ok(jobs.length > 0 && !jobs.includes(older), `the older job's cells were drawn after the newer request: ${jobs}`);
      assert.ok(jobs.every((j) => j === '' || j === newer), `${jobs}`);
      await page.waitForFunction((c0) => Number(document.body.dataset.jobsCancelled || 0) > c0, cancelled0);
    });

    await check('bad range input is a sentence and the map keeps working', async () => {
      await page.fill('#map-y-to', 'abc');
      await page.dispatchEvent('#map-y-to', 'change');
      assert.match(await page.textContent('#map-error'), /kp_pll/);
      await page.fill('#map-y-to', '0.2');
      await page.dispatchEvent('#map-y-to', 'change');
      assert.match(await page.textContent('#map-error'), /two different ends/);
      await page.selectOption('#map-y', 'zg');
      assert.match(await page.textContent('#map-error'), /two different parameters/);
      await page.selectOption('#map-y', 'kp-pll');
      const d = await mapDone(page);
      assert.equal(d.y, 'kp-pll');
      assert.equal(await page.textContent('#map-error'), '');
    });

    await check("done when: GFL's critical pole, the gain to move, move it, the boundary moves on the map", async () => {
      await page.goto(origin + '/?preset=paper-demo');
      await ready(page);
      await mapDone(page);
      // Map GFL over Zg and the current loop's kpi (a gain the ranking names).
      const gfl = await poles(page, 'GFL');
      const crit = gfl.filter((p) => p[1] >= 0).sort((a, b) => b[0] - a[0])[0];
      await page.evaluate(() => window.scrollTo(0, 0));
      await clickPole(page, crit[0], crit[1]);
      await page.waitForFunction(() => (document.getElementById('pole-sens').dataset.key || '').startsWith('GFL|'));
      const r = await ranking(page);
      // The top-ranked gain that is a page control and not an axis of the map.
      const gain = r.items.find((i) => i.control && i.control !== 'zg' && i.control !== 'kp-pll' && i.param.startsWith('ctrl.'));
      assert.ok(gain, `a gain in the ranking: ${JSON.stringify(r.items)}`);
      await page.evaluate(() => document.querySelector('.pole-card').scrollIntoView({ block: 'start' }));
      await page.screenshot({ path: path.join(OUT, 'design-1-ranked.png') });
      const before = await mapData(page);
      // The entry leads to its control (opening the Advanced group if it is there).
      await page.click(`#pole-sens button[data-focus="${gain.control}"]`);
      assert.equal(await page.evaluate(() => document.activeElement.id), `${gain.control}-number`);
      const v0 = Number(await page.inputValue(`#${gain.control}-number`));
      // Move it the way the ranking says, by 2 % (the scaled sensitivity
      // is for a 100 % change, to first order).
      const v1 = Number((gain.re < 0 ? v0 * 1.02 : v0 / 1.02).toPrecision(4));
      await page.fill(`#${gain.control}-number`, String(v1));
      await page.dispatchEvent(`#${gain.control}-number`, 'input');
      await page.waitForFunction((b) => document.getElementById('stability-map').dataset.posted !== b, before.posted);
      const after = await mapDone(page);
      // The critical pole moved left.
      const gfl2 = await poles(page, 'GFL');
      // The same mode: the pole nearest the first-order prediction.
      const predicted = [crit[0] + gain.re * (v1 / v0 - 1), crit[1]];
      const crit2 = gfl2.slice().sort((a, b) => Math.hypot(a[0] - predicted[0], a[1] - predicted[1])
        - Math.hypot(b[0] - predicted[0], b[1] - predicted[1]))[0];
      assert.ok(crit2[0] < crit[0], `GFL's critical mode ${crit[0]} -> ${crit2[0]} after ${gain.control} ${v0} -> ${v1}`);
      assert.ok(Number(after.segments) > 0);
      // The map says where the boundary is on the current kp_pll row, now and before.
      const line = await page.textContent('#map-boundary');
      assert.match(line, /^Boundary at kp_pll = [\d.]+: Zg = [\d., ]+ pu \(before the last change: [\d., ]+\)\.$/, line);
      console.log(`  ${line}`);
      await page.evaluate(() => document.getElementById('pole-sens').scrollIntoView({ block: 'start' }));
      await page.evaluate(() => window.scrollBy(0, -6));
      await page.mouse.move(0, 0);
      const shot = path.join(OUT, 'design-aids-1280x800.png');
      await page.screenshot({ path: shot });
      if (process.env.UPDATE_SCREENSHOTS === '1') {
        fs.mkdirSync(SHOTS, { recursive: true });
        fs.copyFileSync(shot, path.join(SHOTS, 'design-aids-1280x800.png'));
      }
      console.log(`  moved ${gain.control} ${v0} -> ${v1}: GFL's critical mode ${crit[0].toFixed(2)} -> ${crit2[0].toFixed(2)} 1/s `
        + `(first order: ${predicted[0].toFixed(2)}); map boundary ${before.segments} -> ${after.segments} segments`);
    });

    await check('"try it" moves the slider, shows predicted and actual shift, and the actual is the selected pole', async () => {
      await page.goto(origin + '/?preset=paper-demo');
      await ready(page);
      const gfl = await poles(page, 'GFL');
      const crit = gfl.filter((p) => p[1] >= 0).sort((a, b) => b[0] - a[0])[0];
      await page.evaluate(() => window.scrollTo(0, 0));
      await clickPole(page, crit[0], crit[1]);
      await page.waitForFunction(() => (document.getElementById('pole-sens').dataset.key || '').startsWith('GFL|'));
      // Design knobs only by default: no grid, rating or switch.
      const kinds = await page.$$eval('#pole-sens li', (l) => l.map((li) => li.dataset.kind));
      assert.ok(kinds.length > 0 && kinds.every((k) => ['gain', 'filter', 'set_point'].includes(k)), kinds.join());
      const li = await page.$eval('#pole-sens li:has(button.sens-try)', (li) => ({ ...li.dataset }));
      const slider0 = await page.inputValue(`#${li.control}`);
      const key0 = await page.getAttribute('#pole-sens', 'data-key');
      await page.click(`#pole-sens li[data-param="${li.param}"] button.sens-try`);
      await page.waitForSelector('#pole-sens .sens-try-out');
      const out = await page.$eval('#pole-sens .sens-try-out', (d) => ({ ...d.dataset, text: d.innerText }));
      // The control moved to the step, its slider too.
      assert.equal(Number(await page.inputValue(`#${li.control}-number`)), Number(li.to));
      assert.notEqual(await page.inputValue(`#${li.control}`), slider0, 'the slider moved');
      assert.equal(Number(out.to), Number(li.to));
      assert.match(out.text, /predicted \(first order\) Re [-+][\d.e-]+ 1\/s.*actual Re [-+][\d.e-]+ 1\/s/, out.text);
      const [pr] = out.predicted.split(',').map(Number);
      const [ar, ai] = out.actual.split(',').map(Number);
      assert.ok(Number.isFinite(pr) && Number.isFinite(ar));
      // The actual is the new pole map's selected pole, a pole on the map.
      const key = await page.getAttribute('#pole-sens', 'data-key');
      assert.notEqual(key, key0);
      const [, kr, ki] = key.split('|');
      assert.ok(Math.abs(Number(kr) - ar) < 1e-5 && Math.abs(Number(ki) - ai) < 1e-5, `selected ${key} vs actual ${out.actual}`);
      const now = await poles(page, 'GFL');
      assert.ok(now.some((p) => Math.hypot(p[0] - ar, p[1] - ai) < 1e-6 * Math.max(1, Math.hypot(ar, ai))), 'actual on the map');
      await page.evaluate(() => document.getElementById('pole-sens').scrollIntoView({ block: 'start' }));
      await page.screenshot({ path: path.join(OUT, 'design-try-it.png') });
      console.log(`  try it: ${li.control} -> ${li.to}: ${out.text.split('\n')[0]}`);
      // The toggle adds the grid, ratings and switches.
      await page.click('#sens-all');
      await page.waitForFunction(() => [...document.querySelectorAll('#pole-sens li')].some((li) => !['gain', 'filter', 'set_point'].includes(li.dataset.kind)));
    });

    await check('an infeasible cell reads "infeasible: no operating point"; a tap reads a cell and its button sets it', async () => {
      await page.goto(origin + '/?preset=paper-demo');
      await ready(page);
      await mapDone(page);
      await page.fill('#map-x-to', '1.5');
      await page.dispatchEvent('#map-x-to', 'change');
      let d = await mapDone(page);
      assert.equal(d.xRange, '0.05,1.5');
      const r = await hoverMap(page, 'stability-map', 'map-readout', 0.995, 0.5);
      assert.equal(r.verdict, 'infeasible', r.text);
      assert.match(r.text, /^Zg = 1\.[45]\d* pu, kp_pll = .*: infeasible: no operating point\.$/);
      assert.equal(r.maxRe, undefined, 'an infeasible cell has no value');
      const m = nativeMap(['--preset', 'paper-demo', '--mode', 'GFL', '--x', `Zg:${r.x}:${Number(r.x) + 0.01}:2`, '--y', `ctrl.kp_pll:${r.y}:${Number(r.y) + 0.01}:2`]);
      assert.equal(m.feasible[0][0], false, 'hvc map agrees: no operating point');
      // A tap (touch) reads a cell out and does not set it; the button does.
      const before = d.current;
      // No mouse over the map (its leaving would clear the readout).
      await page.mouse.move(0, 0);
      await page.evaluate(() => {
        const c = document.getElementById('stability-map');
        const [x0, x1, y0, y1] = c.dataset.frame.split(',').map(Number);
        const k = c.clientWidth / c.width;
        const b = c.getBoundingClientRect();
        const at = { clientX: b.left + (x0 + 0.3 * (x1 - x0)) * k, clientY: b.top + (y1 - 0.6 * (y1 - y0)) * k };
        for (const type of ['pointerdown', 'pointerup', 'pointerleave']) {
          c.dispatchEvent(new PointerEvent(type, { ...at, pointerType: 'touch', bubbles: true, isPrimary: true }));
        }
      });
      await page.waitForFunction(() => !document.getElementById('map-readout-set').hidden);
      const tapped = await page.evaluate(() => ({ ...document.getElementById('map-readout').dataset }));
      assert.notEqual(tapped.verdict, 'infeasible');
      assert.equal((await mapData(page)).current, before, 'a tap sets nothing');
      // The button pressed as a finger would (no mouse crossing the map).
      await page.$eval('#map-readout-set', (b) => b.click());
      await page.waitForFunction((c) => document.getElementById('stability-map').dataset.current !== c, before);
      const [cx, cy] = (await mapData(page)).current.split(',').map(Number);
      assert.ok(Math.abs(cx - Number(tapped.x)) < 0.01 && Math.abs(cy - Number(tapped.y)) < 0.01, `${cx},${cy} vs ${tapped.x},${tapped.y}`);
    });

    await check('no console errors, failed or outside requests, HTTP errors', async () => {
      assert.deepEqual(problems, []);
    });
  } finally {
    await close();
    server.close();
  }
  finish('e2e design');
}

main().catch((e) => { console.error(e); process.exit(1); });
