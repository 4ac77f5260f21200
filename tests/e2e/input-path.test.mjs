// What one input costs the main thread, counted (not timed: tests do not
// time; tests/e2e/bench.mjs times): in both views, a slider move or a preset
// change must not force a synchronous layout (no layout-reading property
// read, no element added to the page to measure text: plotters' own legend
// did that three times per legend row), must not rebuild a select's options
// that did not change, and sets each canvas's font only when it changes.
// And the map pool: a drag holds the helper workers (they compute no map
// slice while controls move) and the map is shared out again at rest.
//
//   node tests/e2e/input-path.test.mjs      (after `trunk build --release`)

import assert from 'node:assert/strict';
import { serve, launch, ready, DIST, checklist } from './lib.mjs';

const { check, finish } = checklist();

/** Installs counters of what forces layout or rewrites the page. */
const instrument = () => {
  const c = (window.__inputPath = { layoutReads: [], appended: 0, options: [], fonts: 0, on: false });
  const watch = (proto, name) => {
    const d = Object.getOwnPropertyDescriptor(proto, name);
    if (!d) return;
    if (d.get) {
      Object.defineProperty(proto, name, { ...d, get() { if (c.on) c.layoutReads.push(`${this.id || this.tagName}.${name}`); return d.get.call(this); } });
    } else if (typeof d.value === 'function') {
      const f = d.value;
      proto[name] = function (...a) { if (c.on) c.layoutReads.push(`${this.id || this.tagName}.${name}()`); return f.apply(this, a); };
    }
  };
  for (const n of ['offsetHeight', 'offsetWidth', 'offsetTop', 'offsetLeft', 'innerText']) watch(HTMLElement.prototype, n);
  for (const n of ['clientWidth', 'clientHeight', 'scrollHeight', 'scrollWidth', 'getBoundingClientRect', 'getClientRects']) watch(Element.prototype, n);
  const gcs = window.getComputedStyle;
  window.getComputedStyle = function (...a) { if (c.on) c.layoutReads.push('getComputedStyle()'); return gcs.apply(this, a); };
  window.__inputPathTake = () => mo.takeRecords().reduce((n, m) => n + m.addedNodes.length, 0);
  const mo = new MutationObserver(() => {});
  document.addEventListener('DOMContentLoaded', () => mo.observe(document.body, { childList: true }));
  const ih = Object.getOwnPropertyDescriptor(Element.prototype, 'innerHTML');
  Object.defineProperty(Element.prototype, 'innerHTML', { ...ih, set(v) { if (c.on && this.tagName === 'SELECT') c.options.push(this.id); ih.set.call(this, v); } });
  const f = Object.getOwnPropertyDescriptor(CanvasRenderingContext2D.prototype, 'font');
  Object.defineProperty(CanvasRenderingContext2D.prototype, 'font', { ...f, set(v) { if (c.on) c.fonts++; f.set.call(this, v); } });
};

/** Dispatches `steps` ([id, value]) one per frame with the counters on. */
const play = (page, steps) => page.evaluate((steps) => new Promise((resolve) => {
  const c = window.__inputPath;
  c.layoutReads = []; c.appended = 0; c.options = []; c.fonts = 0;
  let k = 0;
  const step = () => {
    if (k >= steps.length) return resolve({ ...c, n: steps.length });
    const [id, v] = steps[k++];
    const el = document.getElementById(id);
    c.on = true;
    el.value = String(v);
    el.dispatchEvent(new Event(el.tagName === 'SELECT' ? 'change' : 'input', { bubbles: true }));
    c.on = false;
    c.appended += window.__inputPathTake();
    requestAnimationFrame(step);
  };
  requestAnimationFrame(step);
}), steps);

// HVC_DIST: another build to check (the test must fail on one that measures text in the page).
const server = await serve(process.env.HVC_DIST || DIST);
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, problems, close } = await launch(origin, { width: 1280, height: 800 });
try {
  await page.addInitScript(instrument);
  await page.goto(origin + '/?preset=paper-demo', { waitUntil: 'load' });
  await ready(page);
  await page.waitForFunction(() => document.body.dataset.worker === 'ready');

  for (const [name, steps] of [
    ['a Zg drag', Array.from({ length: 20 }, (_, i) => ['zg', (0.3 + 0.02 * i).toFixed(3)])],
    ['a kpi drag (a gain: the loci and the map restart)', Array.from({ length: 20 }, (_, i) => ['kpi', 300 + 20 * i])],
    ['preset changes', ['gfl-weak', 'paper-demo', 'gfl-weak', 'paper-demo'].map((p) => ['preset', p])],
  ]) {
    await check(`four-mode view, ${name}: no forced layout, no element added, no select rebuilt, few font changes`, async () => {
      const r = await play(page, steps);
      assert.deepEqual(r.layoutReads, [], `layout-reading calls during the inputs: ${r.layoutReads.slice(0, 8).join(', ')}`);
      assert.equal(r.appended, 0, 'elements added under <html>/<body> during the inputs (text measured in the page?)');
      if (!name.startsWith('preset')) assert.deepEqual(r.options, [], `selects rebuilt by an input that does not change them: ${r.options}`);
      // Each redraw draws some hundred labels in three or four fonts.
      assert.ok(r.fonts / r.n <= 40, `${(r.fonts / r.n).toFixed(1)} font assignments per input`);
    });
  }

  await check('the map pool: helpers compute no map slice during a drag, and share the map at rest', async () => {
    const workers = Number(await page.getAttribute('body', 'data-workers'));
    if (!(workers > 1)) return console.log(`  (one worker here: no helper to hold)`);
    const slices = () => page.evaluate(() => Number(document.body.dataset.helperSlices || 0));
    const idle = () => page.waitForFunction(() => {
      const m = document.getElementById('stability-map');
      return m.dataset.state === 'done' && m.dataset.job === m.dataset.posted;
    }, null, { timeout: 60000 });
    await idle();
    const before = await slices();
    // 90 frames of kpi moves (each restarts the map): the helpers hold from the first one.
    const drag = page.evaluate(() => new Promise((resolve) => {
      let k = 0; const seen = [];
      const step = () => {
        if (k >= 90) return resolve(seen);
        const el = document.getElementById('kpi');
        el.value = String(300 + 4 * k++);
        el.dispatchEvent(new Event('input', { bubbles: true }));
        seen.push(Number(document.body.dataset.helperSlices || 0));
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    }));
    const seen = await drag;
    // A slice under way when a hold arrives may still come, and a frame
    // slower than the hold (150 ms) on a loaded machine lets one through;
    // a helper that does not hold answers a slice every few ms.
    assert.ok(seen[seen.length - 1] - seen[2] <= 5, `helper slices during the drag: ${seen[2]} -> ${seen[seen.length - 1]}`);
    await idle();
    assert.ok((await slices()) > seen[seen.length - 1], `the helpers took their part of the map at rest (${before} -> ${await slices()})`);
  });

  await page.goto(origin + '/?view=network&net=net-ring', { waitUntil: 'load' });
  await ready(page);
  await page.waitForFunction(() => document.body.dataset.view === 'network', null, { timeout: 60000 });
  await page.waitForFunction(() => document.getElementById('net-pole-map').dataset.lociState === 'done', null, { timeout: 60000 });
  const slider = await page.evaluate(() => {
    const s = [...document.querySelectorAll('#net-controls input[type=range]')].find((e) => e.offsetParent !== null);
    return s ? [s.id, Number(s.min), Number(s.max)] : null;
  });
  await check('network view, a slider drag: no forced layout, no element added, no select rebuilt', async () => {
    assert.ok(slider, 'a visible slider in the network view');
    const [id, lo, hi] = slider;
    const r = await play(page, Array.from({ length: 15 }, (_, i) => [id, (lo + (hi - lo) * (0.2 + 0.04 * i)).toPrecision(6)]));
    assert.deepEqual(r.layoutReads, [], `layout-reading calls during the inputs: ${r.layoutReads.slice(0, 8).join(', ')}`);
    assert.equal(r.appended, 0, 'elements added during the inputs');
    assert.deepEqual(r.options, [], `selects rebuilt by a slider move: ${r.options}`);
  });
  await check('no console error, no request leaving the site', async () => {
    assert.deepEqual(problems.filter((p) => !/integrity/.test(p)), []);
  });
} finally {
  await close();
  server.close();
}
finish('input path');
