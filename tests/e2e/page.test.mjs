// End-to-end test of the built site (dist/) in real headless Chromium.
//
//   node tests/e2e/page.test.mjs      (after `trunk build --release`)
//
// Serves dist/ on 127.0.0.1 and drives the page with playwright-core (from
// tools/node_modules, pinned; Debian's /usr/bin/chromium, never a
// download). Checks: every plot is drawn; #zg moves the pole map and the
// readouts; paper-demo shows MODEL.md section 11's critical values; the
// page's poles equal the native CLI's for the scenario the page exports;
// bad entries are explained and the page keeps working; the URL round
// trip; bad URL parameters; presets; export and import; the time-domain
// run's newest request wins; HiDPI canvases; no console error, no request
// leaving the site. Screenshots go to target/e2e/ (and to
// docs/screenshots/ with UPDATE_SCREENSHOTS=1).

import fs from 'node:fs';
import path from 'node:path';
import assert from 'node:assert/strict';
import { serve, launch, ready, ROOT, DIST, checklist, nativeEig, assertSameEigs } from './lib.mjs';

const OUT = path.join(ROOT, 'target', 'e2e');
const SHOTS = path.join(ROOT, 'docs', 'screenshots');

const { check, finish } = checklist();



async function main() {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), 'dist/index.html missing: run `trunk build --release` first');
  fs.mkdirSync(OUT, { recursive: true });
  const server = await serve(DIST);
  const origin = `http://127.0.0.1:${server.address().port}`;
  const { context, page, problems, close, watch } = await launch(origin, { width: 1280, height: 800 });

  const attr = (sel, name) => page.getAttribute(sel, name);
  const snapshot = (id) => page.evaluate((id) => document.getElementById(id).toDataURL(), id);
  const ink = (id) => page.evaluate((id) => {
    const c = document.getElementById(id);
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0, colour = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
      if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) colour++;
    }
    return { n, colour, w: c.width, h: c.height, cssW: c.clientWidth, cssH: c.clientHeight };
  }, id);
  const rows = () => page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#readouts-body tr[data-mode]')]
    .map((r) => [r.dataset.mode, { ...r.dataset, text: r.innerText }])));
  const setSlider = (id, value) => page.evaluate(({ id, value }) => {
    const s = document.getElementById(id);
    s.value = String(value);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, { id, value });
  const choosePreset = async (name) => {
    await page.selectOption('#preset', name);
    await ready(page);
  };

  try {
    await check('page loads, wires up and draws every plot (not blank)', async () => {
      await page.goto(origin + '/', { waitUntil: 'load' });
      await ready(page);
      assert.match(await page.title(), /HVC explorer/);
      for (const id of ['pole-map', 'bode', 'waveforms', 'pf-chart']) {
        const p = await ink(id);
        assert.ok(p.cssW > 150 && p.w >= p.cssW, `${id} sized: ${JSON.stringify(p)}`);
        assert.ok(p.n > 2000 && p.colour > 200, `${id} has axes and coloured data: ${JSON.stringify(p)}`);
      }
      assert.equal(Number(await attr('#pole-map', 'data-loci-points')) > 4 * 100 * 10, true, 'loci of four modes');
      assert.equal(await attr('#bode', 'data-points'), '300');
      assert.ok(Number(await attr('#pf-chart', 'data-bars')) > 0, 'participation bars');
      assert.equal(Object.keys(await rows()).length, 4);
      assert.equal((await page.locator('#td-notes li').count()), 4, 'a note per time-domain run');
    });

    await check('paper-demo: the readouts show MODEL.md section 11', async () => {
      await choosePreset('paper-demo');
      const r = await rows();
      const near = (v, want, tol, what) => assert.ok(Math.abs(Number(v) - want) <= tol, `${what}: ${v} vs ${want}`);
      near(r.GFL.critZg, 0.7436, 5e-4, 'GFL critical Zg');
      near(r.GFL.critF, 38.91, 0.02, 'GFL frequency');
      near(r.GFM.critZg, 0.1450, 5e-4, 'GFM critical Zg');
      near(r.GFM.critF, 11.83, 0.02, 'GFM frequency');
      assert.match(r.GFL.text, /0\.743\d pu/);
      assert.match(r.GFM.text, /0\.14(49|50) pu/);
      for (const m of ['HYB_DROOP', 'HYB_PLL']) {
        assert.equal(r[m].critZg, '', `${m} has no boundary`);
        assert.match(r[m].text, /stable throughout/);
      }
    });

    await check('the poles the page computed equal the native CLI for the exported scenario', async () => {
      for (const [mode, i] of [['GFL', 1], ['HYB_DROOP', 2]]) {
        const [dl] = await Promise.all([page.waitForEvent('download'),
          page.click(`#readouts-body button[data-export-mode="${i}"]`)]);
        const json = fs.readFileSync(await dl.path(), 'utf8');
        assert.equal(JSON.parse(json).mode, mode);
        const poles = JSON.parse(await attr('#pole-map', 'data-poles'))[mode];
        assertSameEigs(poles, nativeEig(json), 1e-7, mode);
      }
    });

    await check('moving #zg changes the pole map and the readouts, loci stay', async () => {
      const before = await snapshot('pole-map');
      const r0 = await rows();
      const draws = Number(await attr('#pole-map', 'data-draws'));
      const loci = await attr('#pole-map', 'data-loci-points');
      await setSlider('zg', '0.8');
      assert.equal(await attr('#pole-map', 'data-zg'), '0.8');
      assert.ok(Number(await attr('#pole-map', 'data-draws')) > draws);
      assert.notEqual(await snapshot('pole-map'), before, 'pixels changed');
      assert.equal(await page.inputValue('#zg-number'), '0.8', 'number box follows');
      assert.equal(await page.inputValue('#scr-number'), '1.25', 'SCR linked');
      const r1 = await rows();
      assert.equal(r1.GFL.stable, 'false', 'GFL unstable above 0.7436 pu');
      assert.equal(r0.GFL.stable, 'true');
      assert.notEqual(r1.HYB_PLL.text, r0.HYB_PLL.text, 'readouts follow');
      assert.equal(await attr('#pole-map', 'data-loci-points'), loci, 'loci unchanged by Zg');
      assert.match(await page.textContent('#readouts-zg'), /0\.8 pu/);
    });

    await check('a small #zg move redraws the Bode curves over its cached frame, the same picture as a fresh frame', async () => {
      const frames = async () => Number(await attr('#bode', 'data-frame-draws'));
      const draws = async () => Number(await attr('#bode', 'data-draws'));
      await setSlider('zg', '0.801');
      const [f0, d0, moved] = [await frames(), await draws(), await snapshot('bode')];
      await setSlider('zg', '0.8');
      assert.ok((await draws()) > d0, 'the Bode plot was redrawn');
      assert.equal(await frames(), f0, 'its frame came from the cache (the snapped axes did not change)');
      const cached = await snapshot('bode');
      assert.notEqual(cached, moved, 'the curves moved');
      // Another entry changes the axis title: a new frame; back again, the
      // frame is drawn anew and the picture must be the cached one's.
      await page.selectOption('#bode-entry', 'dq');
      assert.ok((await frames()) > f0, 'a new frame for Y dq');
      await page.selectOption('#bode-entry', 'dd');
      await ready(page);
      assert.equal(await snapshot('bode'), cached, 'cached frame + curves = fresh frame + curves');
      const p = await ink('bode');
      assert.ok(p.n > 2000 && p.colour > 200, `axes and coloured curves: ${JSON.stringify(p)}`);
    });

    await check('the keyboard and the SCR box move Zg too', async () => {
      await page.focus('#zg');
      await page.keyboard.press('ArrowRight');
      assert.equal(await attr('#pole-map', 'data-zg'), '0.801');
      await page.fill('#scr-number', '2');
      assert.equal(await attr('#pole-map', 'data-zg'), '0.5');
      assert.equal(await page.inputValue('#zg-number'), '0.5');
    });

    // Chromium's autofill re-reads a changed select's whole form (all the
    // page's formless controls when it has none): 40 ms of browser CPU per
    // preset change when every control was formless (src/web/forms.rs).
    await check('each select and text box is the only field of its form; Enter in a box submits nothing', async () => {
      const lonely = () => page.evaluate(() => [...document.querySelectorAll('select, input[type=text], input:not([type]), textarea')]
        .filter((e) => !e.form || e.form.elements.length !== 1 || e.form.elements[0] !== e)
        .map((e) => e.id || e.outerHTML.slice(0, 80)));
      assert.deepEqual(await lonely(), [], 'fields sharing a form or with none');
      const n = await page.evaluate(() => document.querySelectorAll('#own-forms form').length);
      assert.ok(n >= 30, `${n} forms`);
      await page.evaluate(() => { window.__sameDocument = true; });
      await page.fill('#zg-number', '0.55');
      await page.press('#zg-number', 'Enter');
      await page.waitForTimeout(200);
      assert.equal(await page.evaluate(() => window.__sameDocument), true, 'Enter did not reload the page');
      assert.equal(await attr('#pole-map', 'data-zg'), '0.55');
    });

    await check('a gain moves the loci and the boundary', async () => {
      const r0 = (await rows()).GFL.critZg;
      const loci = await snapshot('pole-map');
      await page.fill('#kp-pll-number', '0.3');
      await ready(page);
      const r1 = (await rows()).GFL.critZg;
      assert.notEqual(r1, r0, `GFL boundary moved: ${r0} -> ${r1}`);
      assert.notEqual(await snapshot('pole-map'), loci);
      await page.fill('#kp-pll-number', '0.417');
      await ready(page);
      assert.equal((await rows()).GFL.critZg, r0);
      // Gain labels follow the units choice of their loop.
      assert.equal(await page.textContent('#kpi-unit'), '(V/A)');
      // (The choice sits in the collapsed "Advanced" group: set it as a user would after opening it.)
      const units = (v) => page.evaluate((v) => {
        const s = document.getElementById('loop-units');
        s.value = v;
        s.dispatchEvent(new Event('change', { bubbles: true }));
      }, v);
      await units('pu');
      await ready(page);
      assert.equal(await page.textContent('#kpi-unit'), '(pu)');
      assert.equal(await page.textContent('#mp-unit'), '(rad/s per W)');
      await units('SI');
      await ready(page);
      assert.equal(await page.textContent('#kpi-unit'), '(V/A)');
    });

    // The Web Worker (issue 13): behaviour, not time. `data-test-worker-delay`
    // on <body> makes every slice of every worker job last at least that
    // many ms (a slow worker); the page records which job each mode's locus
    // on screen came from (`#pole-map[data-loci-jobs]`).
    const lociJobs = () => page.evaluate(() => Object.fromEntries(
      (document.getElementById('pole-map').dataset.lociJobs || '').split(',').filter(Boolean).map((p) => p.split(':'))));
    const slow = (ms) => page.evaluate((ms) => { document.body.dataset.testWorkerDelay = String(ms); }, ms);
    /** Watches #pole-map[data-loci-jobs] and the pole map's draws from now on. */
    const watchLoci = () => page.evaluate(() => {
      window.__seenLociJobs = [];
      window.__lociObserver?.disconnect();
      window.__lociObserver = new MutationObserver(() => window.__seenLociJobs.push(document.getElementById('pole-map').dataset.lociJobs));
      window.__lociObserver.observe(document.getElementById('pole-map'), { attributes: true, attributeFilter: ['data-loci-jobs'] });
    });
    const seenLoci = () => page.evaluate(() => window.__seenLociJobs.flatMap((v) => v.split(',').map((p) => Number(p.split(':')[1]))));
    const kpiPos = (pos) => setSlider('kpi', String(pos));
    const posted = async () => Number(await attr('#pole-map', 'data-loci-posted'));

    await check('a gain change: its loci arrive from the worker and replace the old ones', async () => {
      await ready(page);
      assert.equal(await page.getAttribute('body', 'data-worker'), 'ready', 'the worker runs');
      const before = await rows();
      const results0 = Number(await page.getAttribute('body', 'data-job-results') || 0);
      await page.evaluate(() => {
        const s = document.getElementById('kpi');
        s.value = '700';
        s.dispatchEvent(new Event('input', { bubbles: true }));
        // Right after the input the poles are new, the loci not yet.
        window.__afterInput = { state: document.getElementById('pole-map').dataset.lociState,
          pending: document.querySelector('#readouts-body tr[data-mode="GFL"]').dataset.critPending };
      });
      const after = await page.evaluate(() => window.__afterInput);
      assert.deepEqual(after, { state: 'pending', pending: 'true' }, 'loci pending after the input, old ones marked');
      const id = await posted();
      await ready(page);
      const jobs = await lociJobs();
      for (const m of ['GFM', 'GFL', 'HYB_DROOP', 'HYB_PLL']) assert.equal(Number(jobs[m]), id, `${m} locus from job ${id}`);
      const r = await rows();
      assert.notEqual(r.GFL.critZg, before.GFL.critZg, 'the boundary moved');
      assert.equal(r.GFL.critPending, 'false');
      assert.equal(Number(await page.getAttribute('body', 'data-job-results')) - results0 >= 4, true, 'four loci from the worker');
      // The worker's loci equal the page's own (a fresh load computes them on the page).
      const url = page.url();
      const p2 = await context.newPage();
      watch(p2);
      await p2.goto(url.includes('kpi=') ? url : url + '&kpi=' + await page.inputValue('#kpi-number'));
      await ready(p2);
      const own = await p2.evaluate(() => document.querySelector('#readouts-body tr[data-mode="GFL"]').dataset.critZg);
      await p2.close();
      assert.equal(own, r.GFL.critZg, 'worker and page agree');
    });

    await check('a newer input cancels an older worker job', async () => {
      await ready(page);
      await slow(250);
      const cancelled0 = Number(await page.getAttribute('body', 'data-jobs-cancelled') || 0);
      await watchLoci();
      await kpiPos(710);
      const older = await posted();
      await page.waitForTimeout(60);
      await kpiPos(720);
      const newer = await posted();
      assert.ok(newer > older);
      await ready(page);
      await slow(0);
      assert.ok(Number(await page.getAttribute('body', 'data-jobs-cancelled')) > cancelled0, 'the older job was cancelled');
      const jobs = await lociJobs();
      for (const m of ['GFM', 'GFL', 'HYB_DROOP', 'HYB_PLL']) assert.equal(Number(jobs[m]), newer, `${m} from the newer job`);
      assert.ok(!(await seenLoci()).includes(older), 'nothing of the older job was drawn');
    });

    await check('stale results are never drawn', async () => {
      await ready(page);
      // Each slice takes 300 ms and the worker cannot hear the newer input
      // while it runs one: the older job's first result reaches the page
      // after the state changed, and the page drops it.
      await slow(300);
      const stale0 = Number(await page.getAttribute('body', 'data-stale-dropped') || 0);
      await watchLoci();
      await kpiPos(730);
      const older = await posted();
      await page.waitForTimeout(100);
      await kpiPos(740);
      const newer = await posted();
      await ready(page);
      await slow(0);
      assert.ok(Number(await page.getAttribute('body', 'data-stale-dropped')) > stale0, 'a stale result arrived and was dropped');
      const seen = await seenLoci();
      assert.ok(!seen.includes(older), `no locus of job ${older} drawn (saw ${[...new Set(seen)]})`);
      assert.ok(seen.includes(newer));
    });

    await check('the page keeps working while the worker is slow; progress shows after 200 ms', async () => {
      await ready(page);
      await slow(700);
      await kpiPos(750);
      const id = await posted();
      assert.equal(await page.isVisible('#loci-status'), false, 'no progress at once');
      await page.waitForTimeout(350);
      assert.equal(await page.isVisible('#loci-status'), true, 'progress after 200 ms');
      assert.match(await page.textContent('#loci-status-text'), /of 4 modes/);
      // Meanwhile every synchronous view follows the input.
      for (const v of ['0.45', '0.5', '0.55']) {
        const poles = await attr('#pole-map', 'data-poles');
        await setSlider('zg', v);
        assert.equal(await attr('#pole-map', 'data-zg'), v);
        assert.notEqual(await attr('#pole-map', 'data-poles'), poles, 'poles moved');
        assert.match(await page.textContent('#readouts-zg'), new RegExp(v));
        assert.ok(Number(await page.getAttribute('body', 'data-sync-ms')) < 200, 'input handled on time');
      }
      assert.equal(await attr('#pole-map', 'data-loci-state'), 'pending');
      await ready(page);
      await slow(0);
      assert.equal(Number(await attr('#pole-map', 'data-loci-job')), id);
      assert.equal(await page.isVisible('#loci-status'), false, 'progress gone');
      await kpiPos(742);
      await ready(page);
    });

    await check('without a worker (none can be made) the page computes loci and runs itself', async () => {
      const p2 = await context.newPage();
      watch(p2);
      await p2.addInitScript(() => {
        window.Worker = function () { throw new Error('no workers here'); };
        console.warn = () => {}; // the page says why it computes on its own
      });
      await p2.goto(origin + '/?preset=paper-demo');
      await ready(p2);
      assert.equal(await p2.getAttribute('body', 'data-worker'), 'inline');
      assert.match(await p2.getAttribute('body', 'data-worker-why'), /no workers here/);
      const crit = () => p2.evaluate(() => document.querySelector('#readouts-body tr[data-mode="GFL"]').dataset.critZg);
      const before = await crit();
      await p2.fill('#kp-pll-number', '0.3');
      await ready(p2);
      assert.notEqual(await crit(), before, 'the boundary moved');
      assert.match(await p2.textContent('#td-status'), /runs done/);
      await p2.close();
    });

    await check('letters, negative, huge and empty entries are explained; the page keeps working', async () => {
      const cases = [['zg', 'abc', /not a number/], ['zg', '-1', /cannot be negative|out of range/], ['zg', '1e9', /out of range/],
        ['kpi', 'twelve', /not a number/], ['kpi', '-3', /negative/], ['kpi', '1e30', /out of range/], ['kpi', 'NaN', /not a finite/],
        ['p', '', /Enter a value/], ['td', '0', /out of range/]];
      const draws = await attr('#pole-map', 'data-draws');
      for (const [id, text, msg] of cases) {
        await page.fill(`#${id}-number`, text);
        const err = await page.textContent(`#${id}-error`);
        assert.match(err, msg, `${id} ${JSON.stringify(text)} -> ${JSON.stringify(err)}`);
        assert.equal(await page.getAttribute(`#${id}-number`, 'aria-invalid'), 'true');
      }
      assert.equal(await attr('#pole-map', 'data-draws'), draws, 'no redraw on bad input');
      await page.fill('#kpi-number', '12');
      assert.equal(await page.textContent('#kpi-error'), '');
      await setSlider('zg', '0.6');
      assert.equal(await attr('#pole-map', 'data-zg'), '0.6', 'still working');
    });

    await check('an infeasible operating point is explained next to it, and the page recovers', async () => {
      await page.fill('#p-number', '1.5');
      const err = await page.textContent('#op-error');
      assert.match(err, /no operating point/i, err);
      assert.ok(Object.values(await rows()).some((r) => r.stable === 'error'));
      await page.fill('#p-number', '0.5');
      assert.equal(await page.textContent('#op-error'), '');
      assert.equal(Object.values(await rows()).filter((r) => r.stable === 'error').length, 0);
    });

    await check('the time-domain run: progress, newest request wins', async () => {
      await page.evaluate(() => {
        const s = document.getElementById('zg');
        for (const v of ['0.61', '0.62', '0.63', '0.64']) { s.value = v; s.dispatchEvent(new Event('input')); }
      });
      assert.notEqual(await attr('#waveforms', 'data-state'), 'done');
      await ready(page);
      assert.equal(await attr('#waveforms', 'data-zg'), '0.64', 'the last Zg was run');
      assert.match(await page.textContent('#td-status'), /runs done/);
      assert.equal(await page.locator('#td-notes li').count(), 4);
    });

    await check('a diverging run is reported in words', async () => {
      await choosePreset('weak-grid');
      const notes = await page.textContent('#td-notes');
      assert.match(notes, /GFL: diverged at [\d.]+ s/);
      const r = await rows();
      assert.deepEqual(Object.keys(r), ['GFL', 'HYB_PLL']);
      assert.equal(r.GFL.stable, 'false');
      assert.equal(r.HYB_PLL.stable, 'true');
      await choosePreset('strong-grid');
      const s = await rows();
      assert.deepEqual(Object.keys(s), ['GFM', 'HYB_DROOP']);
      assert.equal(s.GFM.stable, 'false');
      assert.equal(s.HYB_DROOP.stable, 'true');
      const near = (v, want, tol, what) => assert.ok(Math.abs(Number(v) - want) <= tol, `${what}: ${v} vs ${want}`);
      // The figure views of REPRODUCTION.md: Fig. 6 shows GFM crossing in
      // the paper's sweep 0.2 -> 0.14 and HYB_DROOP holding.
      await choosePreset('fig-6-8');
      const f = await rows();
      assert.deepEqual(Object.keys(f), ['GFM', 'HYB_DROOP']);
      assert.equal(f.GFM.stable, 'true');
      near(f.GFM.critZg, 0.1450, 5e-4, 'Fig. 6: GFM critical Zg');
      assert.equal(f.HYB_DROOP.stable, 'true');
      assert.equal(f.HYB_DROOP.critZg, '', 'Fig. 6: HYB_DROOP has no boundary');
      await choosePreset('fig-5-7');
      const g = await rows();
      assert.deepEqual(Object.keys(g), ['GFL', 'HYB_PLL']);
      near(g.GFL.critZg, 0.7436, 5e-4, 'Fig. 5: GFL critical Zg');
      assert.equal(g.HYB_PLL.critZg, '', 'Fig. 5: HYB_PLL has no boundary');
    });

    await check('URL round trip restores the state', async () => {
      await choosePreset('paper-demo');
      await setSlider('zg', '0.55');
      await page.fill('#kpi-number', '10');
      await page.uncheck('#show-gfm');
      await page.selectOption('#bode-entry', 'yp');
      await page.selectOption('#op-kind', 'V');
      await page.fill('#v-number', '1.02');
      await page.check('#full-view');
      await ready(page);
      const url = page.url();
      assert.match(url, /zg=0\.55/);
      const want = await page.evaluate(() => ({
        poles: document.getElementById('pole-map').dataset.poles,
        rows: document.getElementById('readouts-body').innerText,
      }));
      const p2 = await context.newPage();
      watch(p2);
      await p2.goto(url);
      await ready(p2);
      assert.equal(await p2.inputValue('#zg-number'), '0.55');
      assert.equal(await p2.inputValue('#kpi-number'), '10');
      assert.equal(await p2.inputValue('#v-number'), '1.02');
      assert.equal(await p2.isChecked('#show-gfm'), false);
      assert.equal(await p2.isChecked('#full-view'), true);
      assert.equal(await p2.inputValue('#bode-entry'), 'yp');
      assert.equal(await p2.inputValue('#op-kind'), 'V');
      const got = await p2.evaluate(() => ({
        poles: document.getElementById('pole-map').dataset.poles,
        rows: document.getElementById('readouts-body').innerText,
      }));
      assert.deepEqual(got, want);
      await p2.reload();
      await ready(p2);
      assert.equal(await p2.inputValue('#zg-number'), '0.55', 'reload restores');
      await p2.close();
    });

    await check('vff and dec are switches: toggling vff moves the poles, the URL round-trips it, a fraction reads as on with a note', async () => {
      await choosePreset('paper-demo');
      for (const id of ['vff', 'dec']) {
        assert.equal(await page.$eval(`#${id}`, (c) => `${c.type}|${c.getAttribute('role')}`), 'checkbox|switch', id);
        assert.equal(await page.locator(`#${id}-number`).count(), 0, `${id}: no number box`);
      }
      assert.equal(await page.isChecked('#vff'), true, 'paper-demo has the feed-forward on');
      const before = await attr('#pole-map', 'data-poles');
      const openAdvanced = (p) => p.$eval('#vff', (c) => { c.closest('details').open = true; });
      await openAdvanced(page);
      // The ranking's switch row (the grid, ratings and switches shown)
      // toggles its switch.
      await page.waitForSelector('#sens-all');
      if (!(await page.isChecked('#sens-all'))) await page.click('#sens-all');
      const row = '#pole-sens li[data-kind="switch"][data-control="vff"] button[data-focus]';
      await page.waitForSelector(row);
      await page.click(row);
      await ready(page);
      assert.equal(await page.isChecked('#vff'), false, 'the row toggled the switch');
      if (await page.isChecked('#sens-all')) await page.click('#sens-all');
      assert.notEqual(await attr('#pole-map', 'data-poles'), before, 'the feed-forward off moves the poles');
      const url = page.url();
      assert.match(url, /[?&]vff=0(&|$)/, url);
      const off = await attr('#pole-map', 'data-poles');
      const p2 = await context.newPage();
      watch(p2);
      await p2.goto(url);
      await ready(p2);
      assert.equal(await p2.isChecked('#vff'), false, 'the link keeps it off');
      assert.equal(await p2.getAttribute('#pole-map', 'data-poles'), off);
      // A fraction from a link: accepted and kept, shown as on, with a note.
      await p2.goto(origin + '/?preset=paper-demo&vff=0.5');
      await ready(p2);
      assert.equal(await p2.isChecked('#vff'), true);
      assert.match(await p2.textContent('#vff-note'), /vff = 0\.5 .*shown as on/);
      assert.equal(await p2.textContent('#url-error'), '', 'a fraction is no error');
      await openAdvanced(p2);
      await p2.locator('#row-vff').scrollIntoViewIfNeeded();
      await p2.screenshot({ path: path.join(OUT, 'switches-1280x800.png') });
      await p2.click('#vff');
      await ready(p2);
      assert.match(p2.url(), /[?&]vff=0(&|$)/, 'a click sets 0');
      assert.equal(await p2.textContent('#vff-note'), '');
      await p2.close();
      // The box itself: on again, the poles are back.
      await page.locator('#vff').scrollIntoViewIfNeeded();
      await page.click('#vff');
      await ready(page);
      assert.equal(await page.isChecked('#vff'), true);
      assert.equal(await attr('#pole-map', 'data-poles'), before, 'on again: the poles are back');
    });

    await check('bad URL parameters give a message, never a crash', async () => {
      const p3 = await context.newPage();
      watch(p3);
      await p3.goto(origin + '/?preset=nope&zg=abc&kpi=-4&modes=GFL,XYZ&bogus=1&dq=sideways');
      await ready(p3);
      const msg = await p3.textContent('#url-error');
      for (const m of [/preset/, /zg/, /kpi/, /XYZ/, /bogus/, /dq/]) assert.match(msg, m, msg);
      assert.equal(await p3.isVisible('#url-error'), true);
      assert.equal(await p3.getAttribute('#pole-map', 'data-zg'), '0.7', 'defaults kept');
      await p3.close();
    });

    await check('the waveforms zoom to the step and the divergence, scale per trace, reset; the step controls sit beside them', async () => {
      await choosePreset('weak-grid');
      const range = async () => (await attr('#waveforms', 'data-x-range')).split(',').map(Number);
      const whole = await range();
      assert.ok(whole[1] - whole[0] > 1, `whole run ${whole}`);
      assert.equal(await page.isDisabled('#td-window option[value=divergence]'), false, 'a run diverged');
      await page.selectOption('#td-window', 'step');
      const step = await range();
      assert.equal(await attr('#waveforms', 'data-window'), 'step');
      assert.ok(step[0] > whole[0] && step[1] - step[0] < 0.6, `step window ${step} of ${whole}`);
      await page.selectOption('#td-window', 'divergence');
      const div = await range();
      assert.equal(await attr('#waveforms', 'data-window'), 'divergence');
      assert.ok(div[1] - div[0] < 0.35 && div[0] >= step[0], `divergence window ${div}`);
      await page.selectOption('#td-scale', 'each');
      assert.equal(await attr('#waveforms', 'data-scale'), 'each');
      await page.click('#td-reset');
      assert.deepEqual(await range(), whole, 'reset shows the whole run');
      assert.equal(await attr('#waveforms', 'data-scale'), 'common');
      const c = await page.locator('#waveforms').boundingBox();
      const g = await page.locator('#g-step').boundingBox();
      assert.ok(g.x >= c.x + c.width - 1 && g.x - (c.x + c.width) < 40, `step controls right of the plot: ${JSON.stringify({ c, g })}`);
      assert.ok(g.y < c.y + c.height && g.y + g.height > c.y, 'step controls level with the plot');
      assert.ok(await page.locator('#td-h').evaluate((h) => h.closest('section').contains(document.getElementById('g-step'))));
    });

    await check('CSV and PNG exports of every plot', async () => {
      for (const [id, head] of [['csv-pole', /^# poles/], ['csv-bode', /^mode,f_dq_hz/], ['csv-td', /^mode,t_s/], ['csv-pf', /^mode,re/]]) {
        const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`#${id}`)]);
        const text = fs.readFileSync(await dl.path(), 'utf8');
        assert.match(text, head, id);
        assert.ok(text.split('\n').length > 5, `${id} has rows`);
      }
      for (const id of ['png-pole', 'png-bode', 'png-td', 'png-pf']) {
        const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`#${id}`)]);
        const b = fs.readFileSync(await dl.path());
        assert.equal(b.subarray(1, 4).toString(), 'PNG', id);
      }
    });

    await check('importing a scenario file applies it; a bad file is explained', async () => {
      const sc = { mode: 'HYB_PLL', Zg: 0.42, ctrl: { kpi: 9, kii: 1000, vff: 1, hpll: { rv: 20 } }, delay: { type: 'lag1', Td: 1e-4 } };
      await page.setInputFiles('#import-file', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(sc)) });
      await page.waitForFunction(() => document.getElementById('import-status').textContent.includes('Loaded'));
      assert.equal(await page.inputValue('#zg-number'), '0.42');
      assert.equal(await page.inputValue('#kpi-number'), '9');
      assert.equal(await page.inputValue('#rv-number'), '20');
      assert.equal(await page.inputValue('#delay-type'), 'lag1');
      await page.setInputFiles('#import-file', { name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from('{"ctrl": {"kpi": "x"}}') });
      await page.waitForFunction(() => document.getElementById('import-error').textContent.length > 0);
      assert.match(await page.textContent('#import-error'), /bad\.json was not loaded: ctrl\.kpi/);
      assert.equal(await page.inputValue('#kpi-number'), '9', 'state kept');
    });

    await check('hover and click on a pole show its reading and participation', async () => {
      await choosePreset('paper-demo');
      const target = await page.evaluate(() => {
        const c = document.getElementById('pole-map');
        return { w: c.clientWidth, h: c.clientHeight };
      });
      const before = await page.textContent('#pole-info');
      // Scan the plot until the reading changes (a pole was hit).
      let changed = false;
      for (let x = 0.3; x < 0.95 && !changed; x += 0.02) {
        for (let y = 0.1; y < 0.9 && !changed; y += 0.04) {
          await page.mouse.click(0, 0); // reset nothing, just move focus
          const box = await page.locator('#pole-map').boundingBox();
          await page.mouse.click(box.x + x * target.w, box.y + y * target.h);
          changed = (await page.textContent('#pole-info')) !== before;
        }
      }
      assert.ok(changed, 'a click selected another pole');
      assert.match(await page.textContent('#pole-info'), /damping ratio/);
      assert.ok(Number(await attr('#pf-chart', 'data-bars')) > 0);
    });

    await check('screenshots at 1280x800 and 1920x1080, and HiDPI canvases', async () => {
      const copy = process.env.UPDATE_SCREENSHOTS === '1';
      if (copy) fs.mkdirSync(SHOTS, { recursive: true });
      await choosePreset('paper-demo');
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.mouse.move(0, 0);
      await page.screenshot({ path: path.join(OUT, 'page-1280x800.png') });
      if (copy) fs.copyFileSync(path.join(OUT, 'page-1280x800.png'), path.join(SHOTS, 'page-1280x800.png'));
      await page.screenshot({ path: path.join(OUT, 'page-full.png'), fullPage: true });
      if (copy) fs.copyFileSync(path.join(OUT, 'page-full.png'), path.join(SHOTS, 'page-full.png'));
      const big = await launch(origin, { width: 1920, height: 1080, deviceScaleFactor: 2 });
      try {
        await big.page.goto(origin + '/?preset=weak-grid');
        await ready(big.page);
        const c = await big.page.evaluate(() => {
          const e = document.getElementById('pole-map');
          return { w: e.width, cw: e.clientWidth, h: e.height, ch: e.clientHeight, dpr: devicePixelRatio };
        });
        assert.equal(c.dpr, 2);
        assert.equal(c.w, 2 * c.cw, `canvas width in device pixels: ${JSON.stringify(c)}`);
        assert.equal(c.h, 2 * c.ch);
        await big.page.screenshot({ path: path.join(OUT, 'page-1920x1080.png') });
        if (copy) fs.copyFileSync(path.join(OUT, 'page-1920x1080.png'), path.join(SHOTS, 'page-1920x1080.png'));
        assert.deepEqual(big.problems, []);
      } finally {
        await big.close();
      }
    });

    await check('no console errors, failed or outside requests, HTTP errors', async () => {
      assert.deepEqual(problems, []);
    });
  } finally {
    await close();
    server.close();
  }
  finish('e2e');
}

main().catch((e) => { console.error(e); process.exit(1); });
