// End-to-end test of the network view of the built site (dist/) in
// headless Chromium.
//
//   node tests/e2e/network.test.mjs      (after `trunk build --release`)
//
// Checks: every network preset draws every plot; a network built from the
// empty one through the page (a bus, a GFL and a GFM unit) finds the GFM
// rating at which the GFL plant becomes stable, and its link reopens the
// same view; adding a device and moving one of its gains moves the poles;
// the poles shown equal `hvc eig` of the network the page exports; another
// locus parameter redraws the loci; the stability map card maps net-ring
// over two paths (coarse first, the old map kept, SCR, click, URL) and
// hovering its cells reads them out as `hvc map` computes them; bad edits (unknown bus, island,
// letters, infeasible operating point) are explained next to their field and
// the page keeps working; no console error, no request leaving the site.
// Screenshots go to target/e2e/ (and docs/screenshots/ with
// UPDATE_SCREENSHOTS=1).

import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { serve, launch, ROOT, DIST, checklist, nativeEig, assertSameEigs } from './lib.mjs';
import { hoverMap, nativeMap, nativeCell, assertReadoutIsCell } from './map-hover.mjs';

const OUT = path.join(ROOT, 'target', 'e2e');
const SHOTS = path.join(ROOT, 'docs', 'screenshots');
const { check, finish } = checklist();



/** Every pole the page shows, from `#net-pole-map[data-poles]`. */
async function poles(page) {
  const d = JSON.parse(await page.getAttribute('#net-pole-map', 'data-poles') || '{}');
  return Object.values(d).flat();
}

/** Waits until the loci and the run are done for the state shown. */
async function settled(page, timeout = 30000) {
  await page.waitForSelector('body[data-ready="true"]', { timeout });
  await page.waitForFunction(() => document.body.dataset.view === 'network', null, { timeout });
  await page.waitForFunction(() => {
    const p = document.getElementById('net-pole-map').dataset;
    const w = document.getElementById('net-waveforms').dataset;
    return p.lociState === 'done' && w.state === 'done';
  }, null, { timeout });
}

async function setBox(page, sel, value) {
  await page.fill(sel, String(value));
  await page.dispatchEvent(sel, 'change');
}

/** Opens an add form and fills it; `fields` maps editor keys to values. */
async function addVia(page, button, fields) {
  await page.click(button);
  for (const [k, v] of Object.entries(fields)) {
    const id = `#ed-${k.replace('.', '-')}`;
    const tag = await page.$eval(id, (e) => e.tagName);
    if (tag === 'SELECT') await page.selectOption(id, String(v)); else await page.fill(id, String(v));
  }
  await page.click('#ed-add');
}

const netMap = (page) => page.evaluate(() => ({ ...document.getElementById('net-stability-map').dataset }));

/** Waits until the network map on screen is the newest one posted, done. */
async function netMapDone(page, timeout = 240000) {
  await page.waitForFunction(() => {
    const d = document.getElementById('net-stability-map').dataset;
    return d.state === 'done' && d.job === d.posted;
  }, null, { timeout });
  return netMap(page);
}

/** Clicks #net-stability-map at fractions (fx, fy) of its plotting area
 *  (fy from the bottom); returns the parameter values there. */
async function clickNetMap(page, fx, fy) {
  await page.locator('#net-stability-map').scrollIntoViewIfNeeded();
  const at = await page.evaluate(([fx, fy]) => {
    const c = document.getElementById('net-stability-map');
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
  const { page, problems, close } = await launch(origin);
  try {
    await page.goto(`${origin}/index.html`);
    await page.waitForSelector('body[data-ready="true"]');

    await check('#view switches to the network view and back; both are in the URL', async () => {
      await page.selectOption('#view', 'network');
      await settled(page);
      assert.match(page.url(), /view=network/);
      assert.ok(await page.isVisible('#diagram'));
      assert.ok(!(await page.isVisible('#pole-map')));
      await page.selectOption('#view', 'modes');
      await page.waitForFunction(() => document.body.dataset.view === 'modes');
      await page.waitForFunction(() => !location.search.includes('view=network'));
      assert.ok(await page.isVisible('#pole-map'));
      await page.selectOption('#view', 'network');
      await settled(page);
    });

    const presets = await page.$$eval('#net-preset option', (os) => os.map((o) => o.value).filter((v) => v.startsWith('net-')));
    await check(`each network preset draws every plot (${presets.join(', ')})`, async () => {
      assert.ok(presets.length >= 3, `${presets}`);
      for (const p of presets) {
        await page.selectOption('#net-preset', p);
        await settled(page);
        const a = await page.evaluate(() => {
          const d = (id) => document.getElementById(id).dataset;
          return {
            diagram: +d('diagram').draws, devices: +d('diagram').devices,
            poles: Object.values(JSON.parse(d('net-pole-map').poles || '{}')).flat().length,
            loci: +d('net-pole-map').lociPoints, bode: +d('net-bode').points, pf: +d('net-pf').bars,
            td: +d('net-waveforms').draws, text: document.getElementById('net-readouts').textContent,
            params: document.getElementById('locus-param').options.length,
          };
        });
        assert.ok(a.diagram > 0 && a.devices > 0, `${p}: diagram ${JSON.stringify(a)}`);
        assert.ok(a.poles > 10 && a.loci > 100, `${p}: poles/loci ${JSON.stringify(a)}`);
        assert.ok(a.bode > 50 && a.pf > 0 && a.td > 0, `${p}: bode/pf/td ${JSON.stringify(a)}`);
        assert.match(a.text, /stable|unstable/);
        assert.ok(a.params > 10, `${p}: locus parameters`);
        await page.screenshot({ path: path.join(OUT, `network-${p}.png`), fullPage: true });
      }
    });

    await check('Y+ at a bus is drawn as SimplusGT does: two sides (f < 0 mirrored, f > 0), the device alone, the rest and the closed loop', async () => {
      await page.selectOption('#net-preset', 'simplus-4bus');
      await settled(page);
      await page.selectOption('#net-bus', 'B3');
      await page.waitForFunction(() => document.getElementById('net-bode-note').textContent.includes('B3'));
      const a = await page.evaluate(() => ({
        sides: document.getElementById('net-bode').dataset.sides, points: +document.getElementById('net-bode').dataset.points,
        note: document.getElementById('net-bode-note').textContent, error: document.getElementById('net-bode-error').textContent,
      }));
      assert.equal(a.sides, '2', JSON.stringify(a));
      assert.match(a.note, /SimplusGT's bus admittance at B3/);
      assert.equal(a.error, '');
      assert.ok(a.points >= 100 && a.points % 2 === 0, `both sides of every frequency: ${a.points}`);
      await page.screenshot({ path: path.join(OUT, 'network-simplus-4bus-ydq-plus.png'), fullPage: true });
      await page.selectOption('#net-entry', 'dd');
      await page.waitForFunction(() => document.getElementById('net-bode').dataset.sides === '1');
      assert.equal(await page.textContent('#net-bode-note'), '');
      await page.selectOption('#net-entry', 'yp');
      await page.selectOption('#net-preset', 'net-feeder');
      await settled(page);
      await page.selectOption('#net-bus', 'B0');
      await page.waitForFunction(() => document.getElementById('net-bode-note').textContent.includes('holds no device'));
    });

    await check('the poles shown equal hvc eig of the exported network (1e-7 relative)', async () => {
      await page.selectOption('#net-preset', 'net-ring');
      await settled(page);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#net-export-json')]);
      const file = path.join(OUT, 'network-export.json');
      await dl.saveAs(file);
      const json = fs.readFileSync(file, 'utf8');
      assertSameEigs(await poles(page), nativeEig(json), 1e-7, 'net-ring');
    });

    await check('CSV and PNG of every plot of the view', async () => {
      const get = async (id) => {
        const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`#${id}`)]);
        const f = path.join(OUT, `dl-${id}`);
        await dl.saveAs(f);
        return fs.readFileSync(f);
      };
      const csv = (await get('csv-net-pole')).toString();
      assert.equal(csv.split('\n').filter((l) => l.startsWith('pole,')).length, (await poles(page)).length);
      assert.ok(csv.split('\n').filter((l) => l.startsWith('locus,')).length > 100);
      assert.match((await get('csv-net-pf')).toString(), /^# pole/);
      assert.ok((await get('csv-net-bode')).toString().split('\n').length > 100);
      const td = (await get('csv-net-td')).toString();
      assert.match(td.split('\n')[0], /gfl_p_pu.*gfm_p_pu.*hpll_p_pu/);
      assert.ok(td.split('\n').length > 100);
      for (const id of ['png-diagram', 'png-net-pole', 'png-net-pf', 'png-net-bode', 'png-net-td']) {
        const png = await get(id);
        assert.equal(png.subarray(1, 4).toString(), 'PNG', id);
        assert.ok(png.length > 5000, `${id}: ${png.length} bytes`);
      }
    });

    await check('the selected pole ranks the parameters that move it, and the top one moves it as predicted', async () => {
      await page.selectOption('#net-preset', 'net-feeder');
      await settled(page);
      await page.waitForFunction(() => document.querySelectorAll('#net-pole-sens li').length >= 3, null, { timeout: 30000 });
      const top = await page.$eval('#net-pole-sens li', (li) => ({ param: li.dataset.param, re: +li.dataset.re }));
      assert.match(top.param, /^(devices|lines|buses|grid)\./, top.param);
      const sel = async () => (await page.getAttribute('#net-pole-map', 'data-selected')).split(',').map(Number);
      const [re0] = await sel();
      await page.selectOption('#locus-param', top.param);
      await settled(page);
      const v = +(await page.inputValue('#net-value-number'));
      const before = await page.getAttribute('#net-pole-map', 'data-poles');
      await page.fill('#net-value-number', String(v * 1.01));
      await page.dispatchEvent('#net-value-number', 'input');
      await page.waitForFunction((b) => document.getElementById('net-pole-map').dataset.poles !== b, before);
      const [re1] = await sel();
      const predicted = 0.01 * top.re;
      assert.ok(Math.abs(re1 - re0 - predicted) <= 0.2 * Math.abs(predicted) + 1e-3,
        `${top.param} +1 %: Re moved ${re1 - re0}, predicted ${predicted}`);
    });

    await check('another locus parameter redraws the loci', async () => {
      const before = await page.getAttribute('#net-pole-map', 'data-loci-job');
      await page.selectOption('#locus-param', 'devices.gfm.ctrl.kpv');
      await page.waitForFunction((b) => {
        const d = document.getElementById('net-pole-map').dataset;
        return d.param === 'devices.gfm.ctrl.kpv' && d.lociState === 'done' && d.lociJob !== b;
      }, before);
      assert.ok(+(await page.getAttribute('#net-pole-map', 'data-loci-points')) > 100);
      // Named by the label table (the element and the page's unit), not by its path.
      assert.match(await page.textContent('#net-readouts'), /At gfm \(GFM\): kpv = [\d.e-]+ (A\/V|pu)/);
      assert.match(await page.textContent('#net-value-label'), /^gfm \(GFM\): kpv \((A\/V|pu)\)$/);
    });

    await check('from the empty network to the GFL + GFM feeder through the page; the GFM rating that stabilises it; its link', async () => {
      await page.selectOption('#net-preset', 'empty');
      await page.waitForFunction(() => document.getElementById('diagram').dataset.devices === '0');
      assert.match(await page.textContent('#net-readouts'), /no device/);
      await addVia(page, '#net-add-bus', { name: 'B0', C: '10', G: '0', connect: 'grid', Zg: '0.7', Rg: '0.33' });
      await page.waitForFunction(() => document.getElementById('net-edit-error').textContent === '');
      await addVia(page, '#net-add-device', { name: 'gfl', mode: 'GFL', bus: 'B1', connect: 'B0', Zg: '0.05', Rg: '0.05', S: '1.5', 'op.P': '0.5', 'op.Q': '0' });
      await page.waitForFunction(() => document.getElementById('diagram').dataset.devices === '1');
      await settled(page);
      // The GFL plant alone on the weak feeder is unstable.
      assert.equal(await page.getAttribute('#net-readouts', 'data-stable'), 'false');
      await addVia(page, '#net-add-device', { name: 'gfm', mode: 'GFM', bus: 'B2', connect: 'B0', Zg: '0.05', Rg: '0.05', S: '1', 'op.P': '0', 'op.Q': '0' });
      await page.waitForFunction(() => document.getElementById('diagram').dataset.devices === '2');
      await page.selectOption('#locus-param', 'devices.gfm.S');
      // The rating's boxes read kVA (the file holds VA).
      assert.equal(await page.textContent('#net-value-label'), 'gfm (GFM): rating S (kVA)');
      await setBox(page, '#net-from', 0.2);
      await setBox(page, '#net-to', 3);
      await settled(page);
      await page.waitForFunction(() => document.getElementById('net-readouts').dataset.critPending === 'false');
      const crit = +(await page.getAttribute('#net-readouts', 'data-crit'));
      // net-feeder's boundary with a fixed 0.05 pu connection: 0.844 kVA.
      assert.ok(Math.abs(crit - 844.4) < 2, `boundary ${crit} VA`);
      assert.equal(await page.getAttribute('#net-readouts', 'data-stable'), 'true');
      const url = page.url();
      const before = await poles(page);
      await page.goto(url);
      await settled(page);
      assert.equal(await page.$eval('#locus-param', (s) => s.value), 'devices.gfm.S');
      assertSameEigs(await poles(page), before, 1e-9, 'after the link');
      await page.screenshot({ path: path.join(OUT, 'network-built-1280x800.png') });
    });

    await check('adding a device and moving one of its gains changes the poles', async () => {
      await addVia(page, '#net-add-device', { name: 'hyb', mode: 'HYB_PLL', bus: 'B3', connect: 'B0', Zg: '0.1', Rg: '0.1', S: '0.5', 'op.P': '0.2', 'op.Q': '0' });
      await page.waitForFunction(() => document.getElementById('diagram').dataset.devices === '3');
      const n3 = (await poles(page)).length;
      const before = JSON.stringify(await poles(page));
      // The editor's boxes and selects, built after the page, each have a
      // form of their own too (src/web/forms.rs).
      const shared = await page.evaluate(() => [...document.querySelectorAll('#net-editor select, #net-editor input[type=text]')]
        .filter((e) => !e.form || e.form.elements.length !== 1).map((e) => e.id));
      assert.deepEqual(shared, [], 'editor fields sharing a form or with none');
      // The editor of the new device is open: move its kpv slider.
      await page.$eval('#ed-g-kpv', (s) => { s.value = String(Math.min(+s.max, +s.value + 80)); s.dispatchEvent(new Event('input', { bubbles: true })); });
      await page.waitForFunction((b) => document.getElementById('net-pole-map').dataset.poles !== b, before);
      assert.equal((await poles(page)).length, n3);
      assert.notEqual(JSON.stringify(await poles(page)), before);
      // A line between two device buses: two more states, other poles.
      const before2 = JSON.stringify(await poles(page));
      await addVia(page, '#net-add-line', { name: 'L12', from: 'B1', to: 'B2', Zg: '0.2', Rg: '0.2' });
      await page.waitForFunction(() => document.getElementById('diagram').dataset.lines === '5');
      await page.waitForFunction((b) => document.getElementById('net-pole-map').dataset.poles !== b, before2);
      assert.equal((await poles(page)).length, n3 + 2, 'a line adds its two current states');
    });

    await check('bad edits say why next to their field and the last good network is kept', async () => {
      const good = JSON.stringify(await poles(page));
      const say = async (sel) => page.waitForFunction((s) => document.querySelector(s)?.textContent.length > 10, sel);
      // Letters in a number box.
      await page.click('#net-add-line');
      await page.fill('#ed-Zg', 'abc');
      await page.click('#ed-add');
      await say('#ed-Zg-error');
      assert.match(await page.textContent('#ed-Zg-error'), /not a number/);
      // An unknown bus.
      await page.fill('#ed-Zg', '0.1');
      await page.fill('#ed-from', 'B1');
      await page.fill('#ed-to', 'nowhere');
      await page.click('#ed-add');
      await page.waitForFunction(() => /nowhere/.test(document.getElementById('net-editor').textContent + document.getElementById('net-edit-error').textContent));
      // An island: a floating bus connected to nothing but itself.
      await page.click('#net-add-bus');
      await page.fill('#ed-name', 'Bx');
      await page.$eval('#ed-connect', (s) => { const o = document.createElement('option'); o.value = 'Bx'; o.textContent = 'Bx'; s.append(o); s.value = 'Bx'; });
      await page.click('#ed-add');
      await page.waitForFunction(() => /two different buses/.test(document.getElementById('net-editor').textContent + document.getElementById('net-edit-error').textContent));
      // An island: the feeder line out of service (its editor opened by the link's sel=).
      const url = page.url().replace(/&sel=[^&]*/, '') + '&sel=l:LB0_1';
      await page.goto(url);
      await settled(page);
      await page.waitForSelector('#ed-in-service');
      await page.click('#ed-in-service');
      await page.waitForFunction(() => /island/.test(document.getElementById('net-editor').textContent + document.getElementById('net-edit-error').textContent));
      assert.equal(await page.$eval('#ed-in-service', (c) => c.checked), true, 'the box shows the state kept');
      assert.equal(JSON.stringify(await poles(page)), good, 'an island keeps the last good network');
      // An infeasible operating point: far more power than the feeder carries.
      await addVia(page, '#net-add-device', { name: 'big', mode: 'GFL', bus: 'B9', connect: 'B0', Zg: '0.05', Rg: '0.05', S: '1.5', 'op.P': '6', 'op.Q': '0' });
      await page.waitForFunction(() => {
        const t = document.getElementById('net-editor').textContent + document.getElementById('net-edit-error').textContent;
        return /power flow|operating point|infeasible|converge/i.test(t);
      });
      assert.equal(JSON.stringify(await poles(page)), good, 'the poles stay those of the last good network');
      assert.equal(await page.getAttribute('#diagram', 'data-devices'), '3');
      // Still working: the value slider moves the poles.
      await page.$eval('#net-value', (s) => { s.value = String(+s.value - 50); s.dispatchEvent(new Event('input', { bubbles: true })); });
      await page.waitForFunction((g) => document.getElementById('net-pole-map').dataset.poles !== g, good);
    });

    await check('a broken network link is explained and the default network shown', async () => {
      await page.goto(`${origin}/index.html?view=network&net=net-nowhere`);
      await settled(page);
      assert.match(await page.textContent('#url-error'), /network in the URL/);
      assert.ok((await poles(page)).length > 10);
    });

    await check('the network map: net-ring over two paths, coarse first, the old map kept, SCR, click, robust range, URL', async () => {
      await page.goto(`${origin}/index.html?view=network&net=net-ring`);
      await settled(page);
      let d = await netMapDone(page);
      assert.equal(d.x, 'lines.Lfeed.Zg', 'x starts on the locus parameter');
      assert.equal(d.cells, '10000');
      assert.equal(d.cellsDone, '10000');
      assert.ok(Number(d.segments) > 0, 'net-ring has a boundary over its feed');
      const first = d;
      const helperSlices = () => page.evaluate(() => Number(document.body.dataset.helperSlices || 0));
      const [workers, slices0] = [Number(await page.getAttribute('body', 'data-workers')), await helperSlices()];
      // Another y path: the old map stays on screen until the new one's first cells.
      await page.selectOption('#net-map-y', 'devices.hpll.S');
      await page.waitForFunction((p) => document.getElementById('net-stability-map').dataset.posted !== p, first.posted);
      const during = await netMap(page);
      assert.ok(during.job === first.job || during.job === during.posted, 'a map is on screen while the next computes');
      d = await netMapDone(page);
      assert.equal(d.y, 'devices.hpll.S');
      if (workers > 1) {
        // The pool's helpers compute their share of the rows (the network
        // map once ran on the first worker alone).
        const rows = (await helperSlices()) - slices0;
        assert.ok(rows >= 100 / workers / 2, `the helpers sent ${rows} of the 100 rows (${workers} workers)`);
      }
      console.log(`  net-ring 100x100 map: coarse ${d.coarseMs} ms, full ${d.fullMs} ms`);
      assert.ok(Number(d.coarseMs) < Number(d.fullMs));
      assert.ok(Number(d.fullMs) < 20000, `the full map took ${d.fullMs} ms`);
      assert.match(page.url(), /map=lines\.Lfeed\.Zg:0\.05:0\.65:100:devices\.hpll\.S:/);
      await page.waitForFunction(() => document.getElementById('net-map-robust').dataset.state === 'done', null, { timeout: 60000 });
      const ranges = JSON.parse(await page.getAttribute('#net-map-robust', 'data-ranges'));
      assert.ok(Array.isArray(ranges), 'robust ranges as JSON');
      assert.match(await page.textContent('#net-map-robust'), /^Robust range: /);
      // SCR where Xg is.
      const opts = await page.$$eval('#net-map-x option', (os) => os.map((o) => o.value));
      assert.equal(opts[opts.indexOf('lines.Lfeed.Zg') + 1], 'lines.Lfeed.SCR');
      await page.selectOption('#net-map-x', 'lines.Lfeed.SCR');
      d = await netMapDone(page);
      assert.equal(d.x, 'lines.Lfeed.SCR');
      assert.ok(Math.abs(Number(d.current.split(',')[0]) - 1 / 0.3) < 1e-3, `current SCR ${d.current}`);
      // A click sets both: the line's Xg to 1/SCR and the rating.
      const v = await clickNetMap(page, 0.5, 0.5);
      await page.waitForFunction((c) => document.getElementById('net-stability-map').dataset.current !== c, d.current);
      const [cx, cy] = (await netMap(page)).current.split(',').map(Number);
      assert.ok(Math.abs(cx - v.x) / v.x < 0.01 && Math.abs(cy - v.y) / v.y < 0.01, `clicked ${v.x},${v.y}, now ${cx},${cy}`);
      assert.ok(Math.abs(Number(await page.inputValue('#net-value-number')) - 1 / cx) < 2e-3, 'the locus box shows the new Xg');
      // The link reopens the same map.
      await page.waitForFunction(() => /map=lines\.Lfeed\.SCR:/.test(location.search));
      await page.goto(page.url());
      await settled(page);
      d = await netMapDone(page);
      assert.equal(`${d.x}|${d.y}`, 'lines.Lfeed.SCR|devices.hpll.S');
    });

    await check('hovering the network map reads two cells out as hvc map computes them; an infeasible cell says so', async () => {
      // The map on screen: net-ring over the feed's SCR and hpll's rating.
      const d = await netMapDone(page);
      assert.equal(`${d.x}|${d.y}`, 'lines.Lfeed.SCR|devices.hpll.S');
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#net-export-json')]);
      const file = path.join(OUT, 'network-map-hover.json');
      await dl.saveAs(file);
      const seen = [];
      for (const [fx, fy] of [[0.6, 0.3], [0.9, 0.8]]) {
        const r = await hoverMap(page, 'net-stability-map', 'net-map-readout', fx, fy);
        assert.ok(r.text.startsWith('Line Lfeed: SCR = 1/Xg = '), r.text);
        const cell = nativeCell([file], 'lines.Lfeed.Zg', 1 / Number(r.x), 'devices.hpll.S', Number(r.y));
        assertReadoutIsCell(r, cell, `cell ${r.cell}`);
        seen.push(r);
      }
      assert.notEqual(seen[0].cell, seen[1].cell);
      assert.notEqual(seen[0].text, seen[1].text);
      assert.equal((await netMap(page)).current, d.current, 'hovering sets nothing');
      // SCR 1 is a feed of 1 pu: net-ring has no operating point there.
      const r = await hoverMap(page, 'net-stability-map', 'net-map-readout', 0.002, 0.5);
      assert.equal(r.verdict, 'infeasible', r.text);
      assert.match(r.text, /: infeasible: no operating point\.$/);
      const m = nativeMap([file, '--x', `lines.Lfeed.Zg:${1 / Number(r.x)}:${1 / Number(r.x) + 1e-3}:2`, '--y', `devices.hpll.S:${r.y}:${Number(r.y) + 1}:2`]);
      assert.equal(m.feasible[0][0], false, 'hvc map agrees: no operating point');
    });

    await check('the editor speaks kVA and µF: a typed rating changes the poles, a bad one names the unit; vff is a switch', async () => {
      await page.goto(`${origin}/index.html?view=network&net=net-feeder&sel=d:gfm`);
      await settled(page);
      await page.waitForSelector('#ed-S');
      assert.equal(await page.textContent('label[for="ed-S"]'), 'Rating S (kVA)');
      assert.equal(await page.inputValue('#ed-S'), '1', 'net-feeder\'s GFM is 1000 VA');
      const before = JSON.stringify(await poles(page));
      await setBox(page, '#ed-S', '2');
      await page.waitForFunction((b) => document.getElementById('net-pole-map').dataset.poles !== b, before);
      await settled(page);
      // The scenario holds VA: the exported file and the link say 2000.
      const link = decodeURIComponent(page.url());
      assert.match(link, /[?&]set=([^&]*,)?devices\.gfm\.S:2e3(,|&|$)/, link);
      // Out of range: refused, in kVA, the network kept.
      const two = JSON.stringify(await poles(page));
      await setBox(page, '#ed-S', '5000');
      await page.waitForFunction(() => document.getElementById('ed-S-error').textContent.length > 0);
      assert.match(await page.textContent('#ed-S-error'), /Rating S must be 0\.1 to 1000 kVA/);
      assert.equal(JSON.stringify(await poles(page)), two);
      // The bus's shunt in µF.
      await page.goto(`${origin}/index.html?view=network&net=net-feeder&sel=b:B0`);
      await settled(page);
      await page.waitForSelector('#ed-C');
      assert.equal(await page.textContent('label[for="ed-C"]'), 'Shunt C (µF)');
      // The GFL unit's feed-forward is a switch: turning it off moves its poles.
      await page.goto(`${origin}/index.html?view=network&net=net-feeder&sel=d:gfl`);
      await settled(page);
      const sw = '#ed-g-vff';
      await page.waitForSelector(sw);
      assert.equal(await page.$eval(sw, (c) => `${c.type}|${c.getAttribute('role')}`), 'checkbox|switch');
      const on = await page.$eval(sw, (c) => c.checked);
      const p0 = JSON.stringify(await poles(page));
      await page.click(sw);
      await page.waitForFunction((b) => document.getElementById('net-pole-map').dataset.poles !== b, p0);
      assert.equal(await page.$eval(sw, (c) => c.checked), !on);
      for (const [w, h] of [[1280, 800], [390, 844]]) {
        const v = await launch(origin, { width: w, height: h });
        try {
          await v.page.goto(`${origin}/index.html?view=network&net=net-feeder&sel=d:gfm`);
          await settled(v.page);
          // A phone keeps the controls, the editor among them, in a drawer.
          if (await v.page.isVisible('#controls-toggle')) await v.page.click('#controls-toggle');
          await v.page.locator('#net-editor').scrollIntoViewIfNeeded();
          await v.page.screenshot({ path: path.join(OUT, `network-editor-gfm-${w}x${h}.png`) });
          await v.page.locator('#ed-g-vff').scrollIntoViewIfNeeded();
          await v.page.screenshot({ path: path.join(OUT, `network-editor-switch-${w}x${h}.png`) });
          assert.deepEqual(v.problems, []);
        } finally {
          await v.close();
        }
      }
    });

    await check('screenshots at 1280x800 and 1920x1080', async () => {
      const copy = process.env.UPDATE_SCREENSHOTS === '1';
      for (const [w, h] of [[1280, 800], [1920, 1080]]) {
        const big = await launch(origin, { width: w, height: h });
        try {
          await big.page.goto(`${origin}/index.html?view=network&net=net-ring`);
          await settled(big.page);
          const f = path.join(OUT, `network-${w}x${h}.png`);
          await big.page.screenshot({ path: f });
          if (copy) fs.copyFileSync(f, path.join(SHOTS, `network-${w}x${h}.png`));
          assert.deepEqual(big.problems, []);
        } finally {
          await big.close();
        }
      }
    });

    await check('no console errors, failed or outside requests, HTTP errors', async () => {
      assert.deepEqual(problems, []);
    });
  } finally {
    await close();
    server.close();
  }
  finish('network e2e');
}

main().catch((e) => { console.error(e); process.exit(1); });
