// End-to-end test of the single-file site, site/hvc-explorer.html, opened
// the way a person without tools opens it: through a file:// URL.
//
//   node tests/e2e/site.test.mjs      (after ./scripts/build-site.sh)
//
// Checks: every plot drawn; the Web Worker starts from the file and a gain
// change's loci come from it; #zg moves the pole map; a time-domain run
// completes; CSV, PNG and JSON exports and the import work; the URL keeps
// the state over a reload; an error every shown mode shares is said once;
// each screen size (phone 390x844 with touch, tablet, projector 1024x768,
// desktop 1280x800 and 1920x1080) lays out without a horizontal scroll bar
// and with a one-row header, nothing wider than the screen in either view
// (the stability map card and the network view included); on the phone the plots come first, the
// controls open in a drawer and a finger moves the Zg slider and picks a
// pole; the same file served over http works too. No console error, and
// no request other than the file itself and data:/blob: URLs. Screenshots
// go to target/e2e/site-*.png (and the phone, its drawer and the projector
// to docs/screenshots/ with UPDATE_SCREENSHOTS=1).

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import assert from 'node:assert/strict';
import { serve, launch, ready, ROOT, checklist } from './lib.mjs';
import { overflowing } from './engines/checks.mjs';

const SITE = path.join(ROOT, 'site', 'hvc-explorer.html');
const OUT = path.join(ROOT, 'target', 'e2e');
const SHOTS = path.join(ROOT, 'docs', 'screenshots');
const FILE_URL = pathToFileURL(SITE).href;
const fromFile = (u) => u === FILE_URL || u.startsWith(FILE_URL + '?') || u.startsWith(FILE_URL + '#')
  || u.startsWith('blob:') || u.startsWith('data:');

const { check, finish } = checklist();

const ink = (page, id) => page.evaluate((id) => {
  const c = document.getElementById(id);
  const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
  let n = 0, colour = 0;
  for (let i = 0; i < d.length; i += 4) {
    if (d[i] < 200 || d[i + 1] < 200 || d[i + 2] < 200) n++;
    if (Math.max(d[i], d[i + 1], d[i + 2]) - Math.min(d[i], d[i + 1], d[i + 2]) > 60) colour++;
  }
  return { n, colour, w: c.width, h: c.height, cssW: c.clientWidth, cssH: c.clientHeight };
}, id);

async function allDrawn(page) {
  for (const id of ['pole-map', 'bode', 'waveforms', 'pf-chart']) {
    const p = await ink(page, id);
    assert.ok(p.cssW > 150 && p.w >= p.cssW, `${id} sized: ${JSON.stringify(p)}`);
    assert.ok(p.n > 2000 && p.colour > 200, `${id} has axes and coloured data: ${JSON.stringify(p)}`);
  }
}

const setSlider = (page, id, value) => page.evaluate(({ id, value }) => {
  const s = document.getElementById(id);
  s.value = String(value);
  s.dispatchEvent(new Event('input', { bubbles: true }));
}, { id, value });

/** Layout facts the screens are judged by. */
const layout = (page) => page.evaluate(() => {
  const r = (sel) => { const e = document.querySelector(sel); if (!e) return null; const b = e.getBoundingClientRect(); return { x: b.x, y: b.y, w: b.width, h: b.height, top: b.top + scrollY }; };
  return {
    scrollW: document.documentElement.scrollWidth, innerW: innerWidth,
    header: r('header.top'), controls: r('#controls'), pole: r('#pole-map'), bode: r('#bode'),
    controlsShown: getComputedStyle(document.getElementById('controls')).display !== 'none',
    toggleShown: getComputedStyle(document.getElementById('controls-toggle')).display !== 'none',
    fontPx: parseFloat(getComputedStyle(document.documentElement).fontSize),
    labelPx: parseFloat(getComputedStyle(document.querySelector('.ctl label')).fontSize),
  };
});

async function main() {
  assert.ok(fs.existsSync(SITE), 'site/hvc-explorer.html missing: run ./scripts/build-site.sh first');
  fs.mkdirSync(OUT, { recursive: true });
  const copy = process.env.UPDATE_SCREENSHOTS === '1';
  if (copy) fs.mkdirSync(SHOTS, { recursive: true });
  const kib = (fs.statSync(SITE).size / 1024).toFixed(0);
  console.log(`# ${path.relative(ROOT, SITE)}: ${kib} KiB`);

  const { page, problems, requests, close } = await launch('file://', { width: 1280, height: 800, allow: fromFile });
  try {
    await check('opens from file://: wires up and draws every plot', async () => {
      const t0 = Date.now();
      await page.goto(FILE_URL, { waitUntil: 'load' });
      await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
      const readyAt = Number(await page.getAttribute('body', 'data-ready-at'));
      await ready(page);
      console.log(`# load from file://: first complete draw ${readyAt.toFixed(0)} ms after navigation start, time-domain runs done ${Date.now() - t0} ms after goto`);
      assert.match(await page.title(), /HVC explorer/);
      await allDrawn(page);
      assert.equal(await page.locator('#readouts-body tr[data-mode]').count(), 4);
      assert.equal(await page.locator('#td-notes li').count(), 4, 'a note per time-domain run');
    });

    await check('the Web Worker starts from the file (Blob URL, no fetch) and computes a gain change\'s loci', async () => {
      await page.waitForFunction(() => document.body.dataset.worker === 'ready', null, { timeout: 10000 });
      const crit = () => page.evaluate(() => document.querySelector('#readouts-body tr[data-mode="GFL"]').dataset.critZg);
      const before = await crit();
      const state = await page.evaluate(() => {
        const s = document.getElementById('kpi');
        s.value = '700';
        s.dispatchEvent(new Event('input', { bubbles: true }));
        return document.getElementById('pole-map').dataset.lociState;
      });
      assert.equal(state, 'pending', 'the loci are asked of the worker');
      const id = await page.getAttribute('#pole-map', 'data-loci-posted');
      await ready(page);
      assert.equal(await page.getAttribute('#pole-map', 'data-loci-job'), id);
      assert.match(await page.getAttribute('#pole-map', 'data-loci-jobs'), new RegExp(`GFL:${id}`));
      assert.notEqual(await crit(), before, 'the boundary moved');
      assert.equal(await page.getAttribute('body', 'data-worker'), 'ready', 'still the worker, not the fallback');
      await page.fill('#kpi-number', '12');
      await ready(page);
    });

    await check('moving #zg changes the pole map; the time-domain run completes for the new Zg', async () => {
      const before = await page.evaluate(() => document.getElementById('pole-map').toDataURL());
      const poles = await page.getAttribute('#pole-map', 'data-poles');
      await setSlider(page, 'zg', '0.8');
      assert.equal(await page.getAttribute('#pole-map', 'data-zg'), '0.8');
      assert.notEqual(await page.getAttribute('#pole-map', 'data-poles'), poles);
      assert.notEqual(await page.evaluate(() => document.getElementById('pole-map').toDataURL()), before, 'pixels changed');
      assert.equal(await page.inputValue('#scr-number'), '1.25', 'SCR linked');
      await ready(page);
      assert.equal(await page.getAttribute('#waveforms', 'data-zg'), '0.8');
      assert.match(await page.textContent('#td-status'), /runs done/);
      assert.match(await page.textContent('#td-notes'), /GFL: diverged at|GFL.*oscillat/);
    });

    await check('CSV, PNG and scenario JSON exports download', async () => {
      for (const [id, head] of [['csv-pole', /^# poles/], ['csv-bode', /^mode,f_dq_hz/], ['csv-td', /^mode,t_s/], ['csv-pf', /^mode,re/]]) {
        const [dl] = await Promise.all([page.waitForEvent('download'), page.click(`#${id}`)]);
        const text = fs.readFileSync(await dl.path(), 'utf8');
        assert.match(text, head, id);
        assert.ok(text.split('\n').length > 5, `${id} has rows`);
      }
      const [png] = await Promise.all([page.waitForEvent('download'), page.click('#png-pole')]);
      assert.equal(fs.readFileSync(await png.path()).subarray(1, 4).toString(), 'PNG');
      const [js] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
      assert.ok(JSON.parse(fs.readFileSync(await js.path(), 'utf8')).ctrl, 'scenario JSON');
    });

    await check('importing a scenario file works from file://', async () => {
      const sc = { mode: 'GFL', Zg: 0.42, ctrl: { kpi: 9 } };
      await page.setInputFiles('#import-file', { name: 'mine.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(sc)) });
      await page.waitForFunction(() => document.getElementById('import-status').textContent.includes('Loaded'));
      assert.equal(await page.inputValue('#zg-number'), '0.42');
      assert.equal(await page.inputValue('#kpi-number'), '9');
      await ready(page);
    });

    await check('the state lives in the file:// URL and survives a reload', async () => {
      await page.selectOption('#preset', 'paper-demo');
      await ready(page);
      await setSlider(page, 'zg', '0.55');
      await ready(page);
      assert.match(page.url(), /^file:.*\?.*zg=0\.55/, page.url());
      await page.reload();
      await ready(page);
      assert.equal(await page.inputValue('#zg-number'), '0.55');
    });

    await check('an error every shown mode shares is said once', async () => {
      await page.fill('#p-number', '1.5');
      const err = await page.textContent('#op-error');
      assert.match(err, /^Every shown mode \(GFM, GFL, HYB_DROOP, HYB_PLL\) at Zg = [\d.]+ pu: .*no operating point/i, err);
      assert.equal(err.split('no operating point').length - 1, 1, `said once: ${err}`);
      assert.equal(await page.locator('#readouts-body td.one-reason').count(), 1, 'one cell in the readouts');
      assert.equal(await page.locator('#readouts-body tr[data-stable="error"]').count(), 4);
      const bode = await page.textContent('#bode-error');
      assert.ok(bode === '' || /^Every shown mode/.test(bode), `Bode says it once: ${bode}`);
      await ready(page);
      const notes = await page.locator('#td-notes li').allTextContents();
      assert.ok(notes.length <= 1, `time domain says it once: ${JSON.stringify(notes)}`);
      await page.fill('#p-number', '0.5');
      assert.equal(await page.textContent('#op-error'), '');
      await ready(page);
    });

    await check('no console error; no request but the file and data:/blob: URLs', async () => {
      assert.deepEqual(problems, []);
      assert.ok(requests.length > 0 && requests.every(fromFile), JSON.stringify(requests.filter((u) => !fromFile(u))));
    });
  } finally {
    await close();
  }

  // Every screen. Projector = 1024x768: large text; phone with touch.
  const screens = [
    { name: '390x844', width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
    { name: '768x1024', width: 768, height: 1024, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
    { name: '1024x768', width: 1024, height: 768, deviceScaleFactor: 1 },
    { name: '1280x800', width: 1280, height: 800, deviceScaleFactor: 1 },
    { name: '1920x1080', width: 1920, height: 1080, deviceScaleFactor: 1 },
  ];
  for (const s of screens) {
    const b = await launch('file://', { ...s, allow: fromFile });
    try {
      await check(`${s.name}: fits the screen, one-row header, every plot drawn`, async () => {
        await b.page.goto(FILE_URL + '?preset=paper-demo');
        await ready(b.page);
        await allDrawn(b.page);
        const l = await layout(b.page);
        assert.ok(l.scrollW <= l.innerW, `no horizontal scroll: ${l.scrollW} > ${l.innerW}`);
        // Every element, the stability map card's tool row included, and the network view.
        const ev = { eval: (f, a) => b.page.evaluate(f, a) };
        await b.page.waitForFunction(() => document.getElementById('stability-map').dataset.state === 'done', null, { timeout: 60000 });
        const wide = await overflowing(ev);
        assert.deepEqual(wide.out, [], `four-mode view: wider than the screen at ${wide.W} px`);
        assert.ok(l.header.h <= (s.width <= 600 ? 56 : 90), `header is one row: ${l.header.h} px tall`);
        if (s.width <= 900) {
          assert.equal(l.controlsShown, false, 'controls in a closed drawer');
          assert.equal(l.toggleShown, true, 'a Controls button');
          assert.ok(l.pole.y < s.height * 0.3, `the pole map comes first: at ${l.pole.y}`);
          assert.ok(l.pole.w >= s.width - 50, `the pole map is full width: ${l.pole.w}`);
        } else {
          assert.equal(l.controlsShown, true);
          assert.equal(l.toggleShown, false);
          assert.ok(l.pole.y + l.pole.h <= s.height, `the pole map fits the first screen: ${JSON.stringify(l.pole)}`);
        }
        if (s.name === '1024x768') assert.ok(l.fontPx >= 16 && l.labelPx >= 13.5, `large text for a projector: ${l.fontPx}/${l.labelPx} px`);
        b.page.mouse.move(0, 0).catch(() => {});
        const file = path.join(OUT, `site-${s.name}.png`);
        await b.page.screenshot({ path: file });
        // The desktop sizes go to docs/ from page.test.mjs; the phone and the projector from here.
        if (copy && ['390x844', '1024x768'].includes(s.name)) fs.copyFileSync(file, path.join(SHOTS, `page-${s.name}.png`));
      });
      await check(`${s.name}: the network view fits the screen`, async () => {
        await b.page.goto(FILE_URL + '?view=network');
        await b.page.waitForFunction(() => document.body.dataset.view === 'network'
          && document.getElementById('net-waveforms').dataset.state === 'done', null, { timeout: 60000 });
        const n = await overflowing({ eval: (f, a) => b.page.evaluate(f, a) });
        assert.ok(n.scrollW <= n.W, `no horizontal scroll: ${n.scrollW} > ${n.W}`);
        assert.deepEqual(n.out, [], `network view: wider than the screen at ${n.W} px`);
        await b.page.goto(FILE_URL + '?preset=paper-demo');
        await ready(b.page);
      });
      if (s.hasTouch && s.width <= 600) {
        await check(`${s.name}: the drawer opens; a finger drags the Zg slider and picks a pole`, async () => {
          const p = b.page;
          await p.tap('#controls-toggle');
          assert.equal(await p.getAttribute('#controls-toggle', 'aria-expanded'), 'true');
          const l = await layout(p);
          assert.equal(l.controlsShown, true);
          assert.ok(l.controls.y >= s.height * 0.4, `a bottom sheet: top at ${l.controls.y}`);
          assert.ok(l.pole.y >= l.header.h - 1 && l.pole.y + l.pole.h <= l.controls.y + 1,
            `the pole map in sight above the sheet: ${JSON.stringify(l.pole)}, sheet at ${l.controls.y}`);
          await p.screenshot({ path: path.join(OUT, `site-${s.name}-drawer.png`) });
          if (copy) fs.copyFileSync(path.join(OUT, `site-${s.name}-drawer.png`), path.join(SHOTS, `page-${s.name}-drawer.png`));
          // Drag the #zg slider with touch events (CDP), left to right.
          const box = await p.locator('#zg').boundingBox();
          const zg0 = await p.getAttribute('#pole-map', 'data-zg');
          const cdp = await p.context().newCDPSession(p);
          const y = box.y + box.height / 2;
          const touch = (type, x) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }] });
          // Start on the thumb (0.7 pu of paper-demo) and move it a little
          // to the right (staying where every mode has an operating point).
          const f = await p.evaluate(() => { const e = document.getElementById('zg'); return (e.value - e.min) / (e.max - e.min); });
          const x0 = box.x + 8 + (box.width - 16) * f;
          await touch('touchStart', x0);
          for (let k = 1; k <= 6; k++) await touch('touchMove', x0 + 4 * k);
          await touch('touchEnd');
          const zg1 = await p.getAttribute('#pole-map', 'data-zg');
          assert.notEqual(zg1, zg0, `a finger moved Zg: ${zg0} -> ${zg1}`);
          assert.ok(Number(zg1) > Number(zg0) && Number(zg1) < 0.9, `a little to the right: ${zg0} -> ${zg1}`);
          await p.tap('#controls-close');
          assert.equal((await layout(p)).controlsShown, false, 'Done closes the drawer');
          await p.tap('#controls-toggle');
          await p.keyboard.press('Escape');
          assert.equal((await layout(p)).controlsShown, false, 'Escape closes the drawer');
          // Tap poles until the reading changes.
          await ready(p);
          await p.evaluate(() => window.scrollTo(0, 0));
          const before = await p.textContent('#pole-info');
          const pm = await p.locator('#pole-map').boundingBox();
          let changed = false;
          for (let fx = 0.3; fx < 0.95 && !changed; fx += 0.05) {
            for (let fy = 0.1; fy < 0.9 && !changed; fy += 0.08) {
              await p.touchscreen.tap(pm.x + fx * pm.width, pm.y + fy * pm.height);
              changed = (await p.textContent('#pole-info')) !== before;
            }
          }
          assert.ok(changed, 'a tap picked another pole');
          assert.match(await p.textContent('#pole-info'), /damping ratio/);
          await cdp.detach();
        });
      }
      await check(`${s.name}: no console error, no request but the file and data:/blob:`, async () => {
        assert.deepEqual(b.problems, []);
      });
    } finally {
      await b.close();
    }
  }

  // The same file served over http.
  const server = await serve(path.dirname(SITE));
  const origin = `http://127.0.0.1:${server.address().port}`;
  const h = await launch(origin, { width: 1280, height: 800 });
  try {
    await check('the same file works when served over http', async () => {
      await h.page.goto(`${origin}/hvc-explorer.html`);
      await ready(h.page);
      await allDrawn(h.page);
      assert.deepEqual(h.problems, []);
      assert.deepEqual(h.requests.filter((u) => !u.startsWith('data:') && !u.startsWith('blob:')), [`${origin}/hvc-explorer.html`]);
    });
  } finally {
    await h.close();
    server.close();
  }

  finish('site e2e');
}

main().catch((e) => { console.error(e); process.exit(1); });
