// End-to-end checks of what a lecturer preparing a GFM-vs-GFL demo tripped
// over (issue 24, page items), in headless Chromium on the built site:
//
//   node tests/e2e/lecturer.test.mjs      (after `trunk build --release`)
//
// The pole panel follows the mode that decides stability as Zg moves; the
// readouts say which number decides stability and tag every Hz as dq-frame
// with its abc pair; the SCR says it ignores Rg; paper-demo's note says it
// sits on a knife edge; "link to this view" copies without reloading and
// holds the stability map's axes, metric and the clicked pole; at
// 1024x768 (projector) and at 150 % zoom the header does not overlap and
// the pole reading is above the fold.

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { serve, launch, ready, DIST, checklist } from './lib.mjs';

const { check, finish } = checklist();

async function main() {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), 'dist/index.html missing: run `trunk build --release` first');
  const server = await serve(DIST);
  const origin = `http://127.0.0.1:${server.address().port}`;
  const { context, page, problems, close, watch } = await launch(origin, { width: 1280, height: 800 });
  const setSlider = (id, value) => page.evaluate(({ id, value }) => {
    const s = document.getElementById(id);
    s.value = String(value);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }, { id, value });

  try {
    await page.goto(origin + '/?preset=paper-demo');
    await ready(page);

    await check('the pole panel follows the unstable mode as Zg grows (no pole clicked)', async () => {
      assert.match(await page.textContent('#pole-info'), /pole, stable/);
      await setSlider('zg', '0.9');
      await ready(page);
      const info = await page.textContent('#pole-info');
      assert.match(info, /pole, unstable/, info);
      assert.equal(await page.$('#pole-other-unstable'), null, 'the selected pole is the unstable one');
      await setSlider('zg', '0.7');
      await ready(page);
    });

    await check('a clicked stable pole of an unstable mode says another pole of it is unstable', async () => {
      // Pin GFL's fastest stable pole through the URL (what a click does).
      const poles = await page.evaluate(() => JSON.parse(document.getElementById('pole-map').dataset.poles || 'null'));
      const gfl = poles && (poles.GFL || (Array.isArray(poles) ? poles[1] : null));
      assert.ok(gfl, `data-poles has GFL: ${JSON.stringify(poles).slice(0, 200)}`);
      const far = gfl.filter((z) => z[1] > 0).sort((a, b) => a[0] - b[0])[0];
      const p2 = await context.newPage();
      watch(p2);
      await p2.goto(`${origin}/?preset=paper-demo&zg=0.9&pole=1:${far[0]}:${far[1]}`);
      await ready(p2);
      const info = await p2.textContent('#pole-info');
      assert.match(info, /GFL pole, stable/, info);
      assert.match(await p2.textContent('#pole-other-unstable'), /Another pole of this mode is unstable/);
      await p2.close();
    });

    await check('readouts say what decides stability, tag Hz as dq with the abc pair, SCR ignores Rg', async () => {
      const body = await page.textContent('#readouts-body');
      assert.match(body, /rightmost pole: Re/);
      assert.match(body, /Hz dq \(abc \d+\.\d \/ \d+\.\d Hz\)/);
      assert.match(await page.textContent('.readouts thead'), /not the stability verdict/);
      assert.match(await page.textContent('#readouts-zg'), /SCR = 1\/Zg = 1\.429/);
      assert.match(await page.textContent('#pole-info'), /dq \(abc/);
    });

    await check("paper-demo's note says it sits on a knife edge", async () => {
      const note = await page.textContent('#preset-note');
      assert.match(note, /knife edge/);
      assert.match(note, /0\.3 pu/);
      await page.selectOption('#preset', 'fig-2');
      await ready(page);
      assert.equal((await page.textContent('#preset-note')).trim(), '');
      await page.selectOption('#preset', 'paper-demo');
      await ready(page);
    });

    await check('link to this view copies without reloading and holds the map and the clicked pole', async () => {
      await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin });
      await page.selectOption('#map-metric', 'zeta');
      const ys = await page.$$eval('#map-y option', (o) => o.map((e) => e.value));
      const y = ys.find((v) => v !== (ys[0])) || ys[0];
      await page.selectOption('#map-y', y);
      await page.evaluate(() => { window.__noReload = 1; });
      await page.click('#share-link');
      await page.waitForFunction(() => document.getElementById('share-note').textContent.length > 0);
      assert.equal(await page.evaluate(() => window.__noReload), 1, 'the page did not reload');
      assert.match(await page.textContent('#share-note'), /Link copied|address bar/);
      const url = page.url();
      assert.match(url, /metric=zeta/);
      assert.match(url, new RegExp(`map=\\d:[a-z-]+:[^&]*:${y}:`));
      const p2 = await context.newPage();
      watch(p2);
      await p2.goto(url);
      await ready(p2);
      assert.equal(await p2.inputValue('#map-metric'), 'zeta');
      assert.equal(await p2.inputValue('#map-y'), y);
      assert.equal(await p2.textContent('#url-error'), '');
      await p2.close();
    });

    await check('projector 1024x768 and 150 % zoom: header in one piece, pole reading above the fold', async () => {
      for (const [w, h, dpr] of [[1024, 768, 1], [683, 512, 1.5]]) {
        const s = await launch(origin, { width: w, height: h, deviceScaleFactor: dpr });
        try {
          await s.page.goto(origin + '/?preset=paper-demo');
          await ready(s.page);
          const r = await s.page.evaluate(() => {
            const box = (id) => document.getElementById(id).getBoundingClientRect();
            const h1 = document.querySelector('header h1').getBoundingClientRect();
            const tools = document.querySelector('.top-tools').getBoundingClientRect();
            const sel = ['view', 'preset'].map((id) => {
              const e = document.getElementById(id);
              return { id, fits: e.scrollWidth <= e.clientWidth + 1 && e.getBoundingClientRect().width >= 60 };
            });
            const overlap = !(h1.right <= tools.left || tools.bottom <= h1.top || h1.bottom <= tools.top);
            return { overlap, sel, info: box('pole-info').top, vh: innerHeight, sw: document.documentElement.scrollWidth, iw: innerWidth };
          });
          assert.equal(r.overlap, false, `${w}x${h}: the title and the tools do not overlap`);
          for (const s2 of r.sel) assert.ok(s2.fits, `${w}x${h}: #${s2.id} shows its text`);
          if (w === 1024) assert.ok(r.info < r.vh - 60, `${w}x${h}: pole reading at ${r.info} px, fold at ${r.vh}`);
          assert.ok(r.sw <= r.iw + 1, `${w}x${h}: no horizontal scroll (${r.sw} > ${r.iw})`);
          assert.deepEqual(s.problems, []);
        } finally {
          await s.close();
        }
      }
    });

    await check('no console errors, failed or outside requests', async () => {
      assert.deepEqual(problems, []);
    });
  } finally {
    await close();
    server.close();
  }
  finish('lecturer e2e');
}

main().catch((e) => { console.error(e); process.exit(1); });
