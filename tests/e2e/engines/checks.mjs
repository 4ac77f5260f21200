// The one checklist every engine runs (Chromium, Firefox, WebKit), written
// against the adapter of drivers.mjs only: page-side JavaScript and a few
// real clicks and key presses, nothing engine-specific. It opens the single
// file site/hvc-explorer.html from file:// and checks the single-file suite's
// engine-neutral core, then a smoke subset of the network view and the
// design aids:
//
// - four-mode view: every plot drawn; the Web Worker is used (a gain
//   change's loci come from it); a slider move redraws the pole map and its
//   time-domain runs complete; CSV/PNG/JSON exports produce their files; a
//   scenario file imports; the state survives a reload of the file:// URL;
//   an error every mode shares is said once; the stability map and the
//   ranked parameters of a clicked pole (design aids);
// - network view: every preset draws every plot, the value slider moves the
//   poles, the run completes, the loci come from the worker; arrow keys move
//   the selected pole, Tab reaches the diagram's elements and Enter opens
//   the element's editor;
// - phone (390x844) and desktop sizes: nothing wider than the screen in
//   either view;
// - no console error and no uncaught page error, in any engine.
//
// What an engine cannot do is in drivers.mjs (WORKAROUNDS); a check that
// does not apply says so in its name.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { ROOT } from './drivers.mjs';

const AXE = fs.readFileSync(path.join(ROOT, 'tools', 'node_modules', 'axe-core', 'axe.min.js'), 'utf8');

/** axe-core's serious and critical violations of the page as it is now
 *  (moderate and minor ones are printed, not failed). */
export async function axeViolations(s, what) {
  const v = await s.eval(async (src) => {
    if (!window.axe) (0, eval)(src);
    const r = await window.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((x) => ({ id: x.id, impact: x.impact, nodes: x.nodes.slice(0, 5).map((n) => n.target.join(' ')) }));
  }, AXE);
  const minor = v.filter((x) => x.impact !== 'serious' && x.impact !== 'critical');
  if (minor.length) console.log(`# ${s.engine} ${what}: axe (not failed): ${minor.map((x) => `${x.impact} ${x.id} ${x.nodes.join(', ')}`).join('; ')}`);
  return v.filter((x) => x.impact === 'serious' || x.impact === 'critical');
}

/** Sliders a screen reader reads without a name or without the value's
 *  unit (the number box's label shows the unit in brackets). */
export const unlabelledSliders = (s) => s.eval(() => [...document.querySelectorAll('#controls input[type=range]')].filter((r) => {
  const name = r.getAttribute('aria-label') || [...r.labels].map((l) => l.textContent).join('');
  const unit = document.getElementById(`${r.id}-unit`);
  const vt = r.getAttribute('aria-valuetext') || '';
  const box = document.getElementById(`${r.id}-number`);
  const wantUnit = unit && unit.textContent.trim() !== '';
  return !name.trim() || (box && !vt.startsWith(box.value)) || (wantUnit && !/\d\s+\S/.test(vt));
}).map((r) => `#${r.id} (${r.getAttribute('aria-valuetext')})`));

/** Pixel counts of a canvas: dark (axes, text) and coloured (data). */
const inkOf = (id) => {
  const c = document.getElementById(id);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0, colour = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) colour++;
  }
  return { id, n, colour, w: c.width, h: c.height, cssW: c.clientWidth, cssH: c.clientHeight };
};

export async function allDrawn(s, ids) {
  for (const id of ids) {
    const p = await s.eval(inkOf, id);
    assert.ok(p.cssW > 150 && p.w >= p.cssW, `${s.engine}: ${id} sized: ${JSON.stringify(p)}`);
    assert.ok(p.n > 2000 && p.colour > 200, `${s.engine}: ${id} has axes and coloured data: ${JSON.stringify(p)}`);
  }
}

const MODES_PLOTS = ['pole-map', 'bode', 'waveforms', 'pf-chart'];

/** The four-mode view is done: wired up, loci and runs in. */
export const modesReady = (s, timeout = 60000) => s.waitFor(() => document.body.dataset.ready === 'true'
  && document.getElementById('pole-map').dataset.lociState === 'done'
  && document.getElementById('waveforms').dataset.state === 'done', null, timeout, 'the four-mode view to settle');

/** The network view is done: loci and run in. */
export const networkReady = (s, timeout = 60000) => s.waitFor(() => document.body.dataset.ready === 'true'
  && document.body.dataset.view === 'network'
  && document.getElementById('net-pole-map').dataset.lociState === 'done'
  && document.getElementById('net-waveforms').dataset.state === 'done', null, timeout, 'the network view to settle');

/** Sets an input's value and dispatches `ev` (input or change), as a user's edit does. */
const setValue = (s, id, value, ev = 'input') => s.eval(([id, value, ev]) => {
  const e = document.getElementById(id);
  e.value = String(value);
  e.dispatchEvent(new Event(ev, { bubbles: true }));
  return true;
}, [id, String(value), ev]);

const attr = (s, id, name) => s.eval(([id, name]) => document.getElementById(id).getAttribute(name), [id, name]);
const text = (s, id) => s.eval((id) => document.getElementById(id).textContent, id);

/** Everything wider than the viewport, in the rendered layout (not only the
 *  document's scroll width: a card inside an overflow-hidden box would hide
 *  it), as `tag#id.class: right edge`. */
export const overflowing = (s) => s.eval(() => {
  const W = document.documentElement.clientWidth;
  const out = [];
  for (const e of document.body.querySelectorAll('*')) {
    const cs = getComputedStyle(e);
    if (cs.display === 'none' || cs.visibility === 'hidden' || cs.position === 'fixed') continue;
    const b = e.getBoundingClientRect();
    if (b.width === 0 || b.height === 0) continue;
    if (b.right > W + 1 || b.left < -1) {
      // Skip what an ancestor scrolls or clips on purpose (a table in a scroller).
      let p = e.parentElement, inside = false;
      while (p && p !== document.body) {
        const o = getComputedStyle(p).overflowX;
        if ((o === 'auto' || o === 'scroll') && p.getBoundingClientRect().right <= W + 1) { inside = true; break; }
        p = p.parentElement;
      }
      if (!inside) out.push(`${e.tagName.toLowerCase()}${e.id ? '#' + e.id : ''}${e.className && typeof e.className === 'string' ? '.' + e.className.split(' ')[0] : ''}: ${b.left.toFixed(0)}..${b.right.toFixed(0)}`);
    }
  }
  return { W, scrollW: document.documentElement.scrollWidth, out: out.slice(0, 12) };
});

/** Captures the page's downloads (anchors clicked with `download`) and
 *  reads each file's text (or its first bytes for a PNG). */
const CAPTURE_DOWNLOADS = () => {
  window.__downloads = [];
  const click = HTMLAnchorElement.prototype.click;
  HTMLAnchorElement.prototype.click = function () {
    if (this.download) {
      const name = this.download;
      window.__downloads.push(fetch(this.href).then((r) => r.arrayBuffer()).then((b) => {
        const u = new Uint8Array(b);
        return { name, size: u.length, head: String.fromCharCode(...u.subarray(0, 4)), text: new TextDecoder().decode(u.subarray(0, 4000)) };
      }));
      return undefined;
    }
    return click.call(this);
  };
  return true;
};

/** Focuses what comes just before the first element matching `css` in the
 *  page's Tab order (tabindex >= 0, not hidden), so one real Tab press
 *  must land on it. */
const focusBefore = (s, css) => s.eval((css) => {
  const all = [...document.querySelectorAll('a[href], button, input, select, textarea, summary, [tabindex]')]
    .filter((e) => e.tabIndex >= 0 && !e.disabled && e.getClientRects().length > 0 && getComputedStyle(e).visibility !== 'hidden');
  const k = all.findIndex((e) => e.matches(css));
  if (k < 1) return `no element before ${css} (${k})`;
  all[k - 1].focus();
  return all[k - 1].id || all[k - 1].tagName;
}, css);

/** The focused element: its id, class, aria-label and outline as drawn. */
const focused = (s) => s.eval(() => {
  const e = document.activeElement;
  const cs = getComputedStyle(e);
  return {
    id: e.id, cls: e.className, label: e.getAttribute('aria-label') || '',
    outline: `${cs.outlineStyle} ${parseFloat(cs.outlineWidth)}`, windowFocused: document.hasFocus(),
  };
});

/** The focus ring of `f` (from `focused`) is drawn. A window without the
 *  system's focus (drivers.mjs WORKAROUNDS: headless Firefox) matches no
 *  :focus-visible, so there the ring is not checked, and it says so. */
function assertRing(s, f) {
  if (!f.windowFocused && s.caps.unfocusedWindow) {
    console.log(`# ${s.engine}: the window has no system focus, :focus-visible cannot match: the focus ring is checked in the other engines`);
    return;
  }
  assert.match(f.outline, /^solid [2-9]/, `a visible focus ring: ${f.outline}`);
}

/** Runs the checklist on an open session `s` of `site` (a file:// URL). */
export async function siteChecklist(s, site, check) {
  const E = s.engine;
  await check(`${E}: opens from file://, wires up and draws every plot`, async () => {
    const t0 = Date.now();
    await s.goto(site + '?preset=paper-demo');
    await modesReady(s);
    console.log(`# ${E}: every plot in ${Date.now() - t0} ms after goto`);
    assert.match(await s.eval(() => document.title), /HVC explorer/);
    await allDrawn(s, MODES_PLOTS);
    assert.equal(await s.eval(() => document.querySelectorAll('#readouts-body tr[data-mode]').length), 4);
  });

  await check(`${E}: the Web Worker starts from the file and a gain change's loci come from it`, async () => {
    await s.waitFor(() => document.body.dataset.worker === 'ready', null, 15000, 'the worker');
    const crit = () => s.eval(() => document.querySelector('#readouts-body tr[data-mode="GFL"]').dataset.critZg);
    const before = await crit();
    // Set and read in one script: a fast worker may answer before a second one.
    const state = await s.eval(() => {
      const e = document.getElementById('kpi');
      e.value = '700';
      e.dispatchEvent(new Event('input', { bubbles: true }));
      return document.getElementById('pole-map').dataset.lociState;
    });
    assert.equal(state, 'pending', 'the loci are asked of the worker');
    const id = await attr(s, 'pole-map', 'data-loci-posted');
    await modesReady(s);
    assert.equal(await attr(s, 'pole-map', 'data-loci-job'), id);
    assert.match(await attr(s, 'pole-map', 'data-loci-jobs'), new RegExp(`GFL:${id}`));
    assert.notEqual(await crit(), before, 'the boundary moved');
    assert.equal(await s.eval(() => document.body.dataset.worker), 'ready', 'still the worker, not the fallback');
    await setValue(s, 'kpi-number', '12');
    await modesReady(s);
  });

  await check(`${E}: moving #zg redraws the pole map; the time-domain runs complete for the new Zg`, async () => {
    const before = await s.eval(() => document.getElementById('pole-map').toDataURL());
    const poles = await attr(s, 'pole-map', 'data-poles');
    await setValue(s, 'zg', '0.8');
    assert.equal(await attr(s, 'pole-map', 'data-zg'), '0.8');
    assert.notEqual(await attr(s, 'pole-map', 'data-poles'), poles);
    assert.notEqual(await s.eval(() => document.getElementById('pole-map').toDataURL()), before, 'pixels changed');
    assert.equal(await s.eval(() => document.getElementById('scr-number').value), '1.25', 'SCR linked');
    await modesReady(s);
    assert.equal(await attr(s, 'waveforms', 'data-zg'), '0.8');
    assert.match(await text(s, 'td-status'), /runs done/);
    await allDrawn(s, ['waveforms']);
  });

  await check(`${E}: CSV, PNG and scenario JSON exports make their files`, async () => {
    await s.eval(CAPTURE_DOWNLOADS);
    for (const id of ['csv-pole', 'csv-bode', 'csv-td', 'csv-pf', 'png-pole', 'export-json']) await s.click(`#${id}`);
    const got = await s.eval(() => Promise.all(window.__downloads));
    assert.equal(got.length, 6, JSON.stringify(got.map((g) => g.name)));
    const [pole, bode, td, pf, png, json] = got;
    assert.match(pole.text, /^# poles/, pole.name);
    assert.match(bode.text, /^mode,f_dq_hz/, bode.name);
    assert.match(td.text, /^mode,t_s/, td.name);
    assert.match(pf.text, /^mode,re/, pf.name);
    assert.ok(td.text.split('\n').length > 5, 'the run has rows');
    assert.equal(png.head.slice(1), 'PNG', `${png.name} is a PNG`);
    assert.ok(png.size > 5000, `${png.name}: ${png.size} bytes`);
    assert.ok(JSON.parse(json.text).ctrl, 'scenario JSON');
  });

  await check(`${E}: a scenario file imports (the file input's change)`, async () => {
    await s.eval((json) => {
      const dt = new DataTransfer();
      dt.items.add(new File([json], 'mine.json', { type: 'application/json' }));
      const input = document.getElementById('import-file');
      input.files = dt.files;
      input.dispatchEvent(new Event('change', { bubbles: true }));
      return true;
    }, JSON.stringify({ mode: 'GFL', Zg: 0.42, ctrl: { kpi: 9 } }));
    await s.waitFor(() => document.getElementById('import-status').textContent.includes('Loaded'), null, 10000, 'the import');
    assert.equal(await s.eval(() => document.getElementById('zg-number').value), '0.42');
    assert.equal(await s.eval(() => document.getElementById('kpi-number').value), '9');
    await modesReady(s);
  });

  await check(`${E}: the state lives in the file:// URL and survives a reload`, async () => {
    await setValue(s, 'preset', 'paper-demo', 'change');
    await modesReady(s);
    await setValue(s, 'zg', '0.55');
    await modesReady(s);
    const url = await s.eval(() => location.href);
    assert.match(url, /^file:.*\?.*zg=0\.55/, url);
    await s.goto(url);
    await modesReady(s);
    assert.equal(await s.eval(() => document.getElementById('zg-number').value), '0.55');
  });

  await check(`${E}: an error every shown mode shares is said once, and the page recovers`, async () => {
    await setValue(s, 'p-number', '1.5');
    const err = await text(s, 'op-error');
    assert.match(err, /^Every shown mode \(GFM, GFL, HYB_DROOP, HYB_PLL\) at Zg = [\d.]+ pu: .*no operating point/i, err);
    assert.equal(err.split('no operating point').length - 1, 1, `said once: ${err}`);
    await modesReady(s);
    await setValue(s, 'p-number', '0.5');
    assert.equal(await text(s, 'op-error'), '');
    await modesReady(s);
    await allDrawn(s, MODES_PLOTS);
  });

  await check(`${E}: design aids: the stability map fills from the worker; a clicked pole ranks its parameters`, async () => {
    await s.waitFor(() => { const d = document.getElementById('stability-map').dataset; return d.state === 'done' && d.job === d.posted; }, null, 90000, 'the stability map');
    const d = await s.eval(() => ({ ...document.getElementById('stability-map').dataset }));
    assert.equal(d.cellsDone, d.cells, JSON.stringify(d));
    assert.ok(Number(d.segments) > 50, `boundary segments: ${d.segments}`);
    await allDrawn(s, ['stability-map']);
    // Click GFL's critical pole through the pole map's frame.
    await s.eval(() => { window.scrollTo(0, 0); return true; });
    const at = await s.eval(() => {
      const c = document.getElementById('pole-map');
      const gfl = JSON.parse(c.dataset.poles).GFL;
      const [re, im] = gfl.filter((p) => p[1] >= 0).sort((a, b) => b[0] - a[0])[0];
      const [x0, x1, y0, y1, r0, r1, h0, h1] = c.dataset.frame.split(',').map(Number);
      const k = c.clientWidth / c.width;
      const px = x0 + (re - r0) / (r1 - r0) * (x1 - x0);
      const py = y1 - (im / (2 * Math.PI) - h0) / (h1 - h0) * (y1 - y0);
      const b = c.getBoundingClientRect();
      return { x: b.left + px * k, y: b.top + py * k };
    });
    await s.clickAt(at.x, at.y);
    await s.waitFor(() => (document.getElementById('pole-sens').dataset.key || '').startsWith('GFL|'), null, 10000, 'the ranking of GFL\'s pole');
    const n = await s.eval(() => document.querySelectorAll('#pole-sens li').length);
    assert.ok(n >= 3, `${n} ranked parameters`);
  });


  await check(`${E}: keyboard: Tab reaches the pole map with a visible focus; arrow keys move the selected pole`, async () => {
    await s.goto(site + '?preset=paper-demo');
    await modesReady(s);
    const from = await focusBefore(s, '#pole-map');
    await s.press('Tab');
    const f = await focused(s);
    assert.equal(f.id, 'pole-map', `Tab from #${from} lands on ${JSON.stringify(f)}`);
    assertRing(s, f);
    assert.match(f.label, /^Pole map, selected (GFM|GFL|HYB_DROOP|HYB_PLL) pole -?\d+\.\d 1\/s/, f.label);
    const seen = new Set([f.label]);
    for (const key of ['ArrowUp', 'ArrowLeft', 'ArrowDown', 'ArrowRight']) {
      await s.press(key);
      seen.add(await attr(s, 'pole-map', 'aria-label'));
    }
    assert.ok(seen.size >= 3, `the arrows moved the selection: ${[...seen].join(' | ')}`);
    const url = await s.eval(() => location.href);
    assert.match(url, /[?&]pole=\d:/, `a key pins the pole as a click does: ${url}`);
    assert.equal(await s.eval(() => document.activeElement.id), 'pole-map', 'the focus stays on the map');
  });

  await check(`${E}: network view: every preset draws every plot from the worker`, async () => {
    await s.goto(site + '?view=network');
    await networkReady(s);
    const presets = await s.eval(() => [...document.getElementById('net-preset').options].map((o) => o.value).filter((v) => v.startsWith('net-') || v.startsWith('simplus-')));
    assert.ok(presets.length >= 3, `${presets}`);
    for (const p of presets) {
      await setValue(s, 'net-preset', p, 'change');
      await networkReady(s, 120000);
      const a = await s.eval(() => {
        const d = (id) => document.getElementById(id).dataset;
        return {
          diagram: +d('diagram').draws, devices: +d('diagram').devices,
          poles: Object.values(JSON.parse(d('net-pole-map').poles || '{}')).flat().length,
          loci: +d('net-pole-map').lociPoints, bode: +d('net-bode').points, pf: +d('net-pf').bars,
          td: +d('net-waveforms').draws, worker: document.body.dataset.worker,
        };
      });
      assert.ok(a.diagram > 0 && a.devices > 0, `${p}: diagram ${JSON.stringify(a)}`);
      assert.ok(a.poles > 10 && a.loci > 100, `${p}: poles/loci ${JSON.stringify(a)}`);
      assert.ok(a.bode > 50 && a.pf > 0 && a.td > 0, `${p}: bode/pf/td ${JSON.stringify(a)}`);
      assert.equal(a.worker, 'ready', `${p}: the worker`);
      await allDrawn(s, ['net-pole-map', 'net-waveforms']);
    }
    console.log(`# ${E}: network presets drawn: ${presets.join(', ')}`);
  });

  await check(`${E}: network view: the value slider moves the poles and the run completes`, async () => {
    await setValue(s, 'net-preset', 'net-feeder', 'change');
    await networkReady(s);
    const good = await attr(s, 'net-pole-map', 'data-poles');
    await s.eval(() => { const e = document.getElementById('net-value'); e.value = String(+e.value - 50); e.dispatchEvent(new Event('input', { bubbles: true })); return true; });
    await s.waitFor((g) => document.getElementById('net-pole-map').dataset.poles !== g, good, 10000, 'the poles to move');
    await networkReady(s);
    await allDrawn(s, ['net-pole-map', 'net-waveforms']);
  });


  await check(`${E}: network view keyboard: arrows move the selected pole; Tab reaches the diagram's elements and Enter opens the editor`, async () => {
    await setValue(s, 'net-preset', 'net-feeder', 'change');
    await networkReady(s);
    await s.eval(() => { document.getElementById('net-pole-map').focus(); return true; });
    const before = await attr(s, 'net-pole-map', 'aria-label');
    assert.match(before, /^Pole map, selected \S+ pole/, before);
    await s.press('ArrowUp');
    await s.press('ArrowLeft');
    const after = await attr(s, 'net-pole-map', 'aria-label');
    assert.notEqual(after, before, 'the arrows moved the selection');
    const vt = await s.eval(() => [document.getElementById('net-value').getAttribute('aria-valuetext') || '', document.getElementById('net-value-number').value]);
    assert.ok(vt[0].startsWith(vt[1]), `the value slider reads its value: ${vt}`);
    const keys = await s.eval(() => document.querySelectorAll('#diagram-keys .diagram-key').length);
    const devices = Number(await attr(s, 'diagram', 'data-devices'));
    assert.ok(keys >= devices + 1, `${keys} keyboard targets for ${devices} devices and the lines and buses`);
    const from = await focusBefore(s, '.diagram-key');
    await s.press('Tab');
    const f = await focused(s);
    assert.match(f.cls, /diagram-key/, `Tab from #${from} lands on ${JSON.stringify(f)}`);
    assert.match(f.label, /^(Device|Line|Bus) .*open its editor$/, f.label);
    assertRing(s, f);
    await s.press('Enter');
    await s.waitFor(() => document.getElementById('net-editor').dataset.form === 'edit', null, 5000, 'the editor');
    const name = f.label.match(/^(?:Device|Line|Bus) ([^ ,(:]+)/)[1];
    assert.ok((await text(s, 'net-editor')).includes(name), `the editor of ${name}`);
    assert.match(await s.eval(() => document.activeElement.closest('#net-editor') ? 'in' : document.activeElement.id), /^in$/, 'the focus moves into the editor');
  });

  await check(`${E}: no console error, no uncaught page error`, async () => {
    assert.deepEqual(await s.allProblems(), []);
  });
}

/** The layout checklist at one screen size, in both views. */
export async function screenChecklist(s, site, screen, check) {
  const E = s.engine;
  await check(`${E} ${screen.name}: both views fit the screen (nothing wider than it, the map card included)`, async () => {
    await s.goto(site + '?preset=paper-demo');
    await modesReady(s);
    await s.waitFor(() => document.getElementById('stability-map').dataset.state === 'done', null, 90000, 'the stability map');
    const vp = await s.eval(() => [innerWidth, innerHeight]);
    const narrowest = s.caps.narrowestViewport || 0;
    if (screen.width < narrowest) {
      console.log(`# ${E}: the viewport cannot be ${screen.width} px wide (drivers.mjs WORKAROUNDS): checked at ${vp[0]} px`);
      assert.ok(vp[0] <= narrowest, `${E}: viewport ${vp[0]} px, wider than its narrowest (${narrowest} px): the layout widened the page`);
    } else {
      // A page wider than the screen widens a mobile viewport (Chromium's isMobile): that is the overflow.
      assert.equal(vp[0], screen.width, `viewport ${vp[0]} px wide at a ${screen.width} px screen: something is wider than the screen`);
    }
    await allDrawn(s, MODES_PLOTS);
    const m = await overflowing(s);
    assert.ok(m.out.length === 0, `four-mode view at ${m.W}: wider than the screen: ${m.out.join(', ')}`);
    const head = await s.eval(() => { const r = document.querySelector('.top-row'); return { sw: r.scrollWidth, cw: r.clientWidth }; });
    assert.ok(head.sw <= head.cw + 1, `the header's row overflows: its content is ${head.sw} px in ${head.cw} px`);
    assert.ok(m.scrollW <= m.W, `four-mode view at ${m.W}: scroll width ${m.scrollW}`);
    await s.goto(site + '?view=network');
    await networkReady(s);
    const n = await overflowing(s);
    assert.ok(n.scrollW <= n.W && n.out.length === 0, `network view at ${n.W}: scroll width ${n.scrollW}; wider: ${n.out.join(', ')}`);
    assert.deepEqual(await s.allProblems(), []);
  });

  await check(`${E} ${screen.name}: axe-core finds no serious or critical violation in either view; every slider reads its value with its unit`, async () => {
    await s.goto(site + '?preset=paper-demo');
    await modesReady(s);
    assert.deepEqual(await axeViolations(s, `${screen.name} four-mode view`), []);
    assert.deepEqual(await unlabelledSliders(s), [], 'sliders without a name or a unit');
    await setValue(s, 'zg', '0.8');
    assert.equal(await s.eval(() => document.getElementById('zg').getAttribute('aria-valuetext')), '0.8 pu', 'the value text follows the slider');
    await s.goto(site + '?view=network');
    await networkReady(s);
    assert.deepEqual(await axeViolations(s, `${screen.name} network view`), []);
    assert.deepEqual(await s.allProblems(), []);
  });
}
