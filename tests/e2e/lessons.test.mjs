// End-to-end test of the lesson player (issue 22) of the single file
// site/hvc-explorer.html, opened from file:// as a teacher opens it, in
// headless Chromium:
//
//   node tests/e2e/lessons.test.mjs      (after ./scripts/build-site.sh)
//
// Checks: every step of every built-in lesson (lessons/*.json), walked with
// #lesson-next from ?lesson=NAME, shows its step number, the element it
// points at outlined, and its claim checked by the page's core as `holds`;
// the pole map changes as a lesson moves; the URL keeps the step
// (lesson-step=K) and a URL with &lesson-step=3 (or an old link's &step=3)
// opens step 3; ArrowRight and PageUp move the lesson, an
// arrow key in a slider does not; the menu opens another lesson; moving a
// slider leaves the lesson's state and "Back to the lesson" restores it;
// a lesson that does not exist is a sentence, not a crash; presenter mode
// (&present=1) has lesson text of 20 px or more; a lesson file imports
// (a bad one is a sentence naming its step and field) and is shared as a
// link that opens it at its step. No console error, no request leaving the
// file. With UPDATE_SCREENSHOTS=1 the presenter view (1024x768) and the
// phone bottom sheet go to docs/screenshots/lesson-present.png and
// lesson-phone.png.

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import assert from 'node:assert/strict';
import { launch, ROOT, checklist } from './lib.mjs';

const OUT = path.join(ROOT, 'target', 'e2e');
const SHOTS = path.join(ROOT, 'docs', 'screenshots');
const SITE = path.join(ROOT, 'site', 'hvc-explorer.html');
const SITE_URL = pathToFileURL(SITE).href;
const fromFile = (u) => u === SITE_URL || u.startsWith(SITE_URL + '?') || u.startsWith(SITE_URL + '#')
  || u.startsWith('blob:') || u.startsWith('data:');
const { check, finish } = checklist();

const LESSONS = fs.readdirSync(path.join(ROOT, 'lessons')).filter((f) => f.endsWith('.json')).sort()
  .map((f) => JSON.parse(fs.readFileSync(path.join(ROOT, 'lessons', f), 'utf8')));

const panel = (page) => page.evaluate(() => ({ ...document.getElementById('lesson').dataset }));

/** Waits until the page is up and the step's claim check is in (or the step has none). */
async function settled(page, step, timeout = 60000) {
  await page.waitForSelector('body[data-ready="true"]', { timeout });
  await page.waitForFunction((k) => {
    const p = document.getElementById('lesson');
    if (!p || p.hidden || p.dataset.step !== String(k)) return false;
    const c = document.getElementById('lesson-check');
    return !c || c.classList.contains('holds') || c.classList.contains('fails');
  }, step, { timeout });
  return panel(page);
}

/** The poles on screen: the network view's or the four modes'. */
const polesShown = (page) => page.evaluate(() => {
  const net = document.body.dataset.view === 'network';
  return document.getElementById(net ? 'net-pole-map' : 'pole-map').dataset.poles || '';
});

async function main() {
  assert.ok(fs.existsSync(SITE), 'site/hvc-explorer.html missing: run ./scripts/build-site.sh first');
  fs.mkdirSync(OUT, { recursive: true });
  assert.ok(LESSONS.length >= 3, `${LESSONS.length} lessons`);
  const origin = SITE_URL;
  const { page, problems, close } = await launch('file://', { width: 1280, height: 800, allow: fromFile });
  try {
    for (const lesson of LESSONS) {
      await check(`${lesson.name}: every step walked with #lesson-next, every claim holds`, async () => {
        await page.goto(`${origin}?lesson=${lesson.name}`);
        const seen = new Set();
        for (let k = 1; k <= lesson.steps.length; k++) {
          if (k > 1) await page.click('#lesson-next');
          const d = await settled(page, k);
          const step = lesson.steps[k - 1];
          assert.equal(d.lesson, lesson.name);
          assert.equal(d.steps, String(lesson.steps.length));
          const text = await page.textContent('#lesson-check').catch(() => '');
          assert.equal(d.claim, step.claim ? 'holds' : 'none', `step ${k}: ${text}`);
          assert.match(await page.textContent('#lesson-step-title'), new RegExp(`^${k} / ${lesson.steps.length}: `));
          if (step.point) {
            const outlined = await page.evaluate((id) => document.getElementById(id)?.classList.contains('lesson-point'), step.point);
            assert.ok(outlined, `step ${k} points at #${step.point}`);
            assert.equal(await page.locator('.lesson-point').count(), 1, 'one element outlined');
          }
          assert.equal(new URL(page.url()).searchParams.get('lesson-step'), String(k), `the URL keeps step ${k}: ${page.url()}`);
          assert.equal(await page.locator('#lesson-back').count(), 0, 'the view shows the step\'s state');
          await page.waitForTimeout(50);
          seen.add(await polesShown(page));
          console.log(`  ${lesson.name} ${k}: ${text}`);
        }
        assert.ok(seen.size >= 2, 'the pole map changes as the lesson moves');
        // Past the end nothing moves.
        await page.click('#lesson-next');
        assert.equal((await panel(page)).step, String(lesson.steps.length));
      });
    }

    await check('a URL with &lesson-step=3 (or an old &step=3) opens step 3; ArrowRight and PageUp move; an arrow in a slider or on the pole map does not', async () => {
      const l = LESSONS.find((x) => x.name === 'weak-and-stiff-grids') || LESSONS[0];
      await page.goto(`${origin}?lesson=${l.name}&step=3`);
      assert.equal((await settled(page, 3)).step, '3');
      await page.goto(`${origin}?lesson=${l.name}&lesson-step=3`);
      assert.equal((await settled(page, 3)).step, '3');
      await page.locator('#lesson-next').focus();
      await page.keyboard.press('ArrowRight');
      assert.equal((await settled(page, 4)).step, '4');
      await page.keyboard.press('PageUp');
      assert.equal((await settled(page, 3)).step, '3');
      if (await page.locator('#modes-view:not([hidden]) #zg').count()) {
        await page.locator('#zg').focus();
        await page.keyboard.press('ArrowRight');
        await page.waitForTimeout(400);
        assert.equal((await panel(page)).step, '3', 'the slider took the arrow');
        await page.locator('#pole-map').focus();
        await page.keyboard.press('ArrowRight');
        await page.waitForTimeout(300);
        assert.equal((await panel(page)).step, '3', 'the pole map took the arrow');
      }
    });

    await check('moving a slider leaves the lesson\'s state, "Back to the lesson" restores it', async () => {
      const l = LESSONS.find((x) => x.name === 'weak-and-stiff-grids') || LESSONS[0];
      await page.goto(`${origin}?lesson=${l.name}&step=1`);
      await settled(page, 1);
      const before = await polesShown(page);
      await page.fill('#zg-number', '0.3');
      await page.waitForSelector('#lesson-back', { timeout: 5000 });
      assert.match(page.url(), /zg=0\.3/, `the URL is the view's own: ${page.url()}`);
      assert.notEqual(await polesShown(page), before);
      await page.click('#lesson-back');
      await settled(page, 1);
      await page.waitForTimeout(300);
      assert.equal(await page.locator('#lesson-back').count(), 0);
      assert.equal(await polesShown(page), before, 'the step\'s poles again');
      assert.equal(new URL(page.url()).searchParams.get('lesson'), l.name);
    });

    await check('the menu opens another lesson at its first step', async () => {
      const other = LESSONS[LESSONS.length - 1];
      await page.selectOption('#lesson-menu', other.name);
      const d = await settled(page, 1);
      assert.equal(d.lesson, other.name);
      assert.equal(new URL(page.url()).searchParams.get('lesson'), other.name);
    });

    await check('a lesson that does not exist is a sentence naming the lessons there are', async () => {
      await page.goto(`${origin}?lesson=no-such-lesson`);
      await page.waitForSelector('body[data-ready="true"]');
      const t = await page.textContent('#url-error');
      assert.match(t, /There is no lesson .no-such-lesson.; the page has /);
      assert.ok(await page.locator('#lesson').isHidden());
    });

    await check('a lesson file imports (a bad one names its step and field) and is shared as a link that opens it', async () => {
      const mine = {
        name: 'my-weak-grid', title: 'My weak grid', audience: 'a class',
        steps: [1, 2].map((k) => ({
          title: `Step ${k}`, state: `preset=paper-demo&modes=GFL&zg=0.${k + 3}`, point: 'pole-map',
          text: 'GFL on a grid of this strength.', claim: { kind: 'stable', mode: 'GFL' },
        })),
      };
      const load = (json, name) => page.evaluate(([json, name]) => {
        const dt = new DataTransfer();
        dt.items.add(new File([json], name, { type: 'application/json' }));
        const input = document.getElementById('lesson-import');
        input.files = dt.files;
        input.dispatchEvent(new Event('change', { bubbles: true }));
        return true;
      }, [json, name]);
      await page.goto(`${origin}?lesson=reading-a-pole-map`);
      await settled(page, 1);
      const bad = JSON.parse(JSON.stringify(mine));
      bad.steps[1].claim.kind = 'stabel';
      await load(JSON.stringify(bad), 'bad.json');
      await page.waitForFunction(() => document.getElementById('lesson-note').textContent.includes('cannot be used'));
      const said = await page.textContent('#lesson-note');
      assert.match(said, /bad\.json .*lesson "my-weak-grid", step 2, field "claim/, said);
      assert.equal((await panel(page)).lesson, 'reading-a-pole-map', 'a bad file changes nothing');
      await load(JSON.stringify(mine), 'mine.json');
      let d = await settled(page, 1);
      assert.equal(d.lesson, 'my-weak-grid');
      assert.equal(d.claim, 'holds');
      assert.ok(await page.evaluate(() => [...document.getElementById('lesson-menu').options].some((o) => o.value === 'my-weak-grid')), 'the menu lists it');
      await page.click('#lesson-next');
      await settled(page, 2);
      await page.click('#lesson-share');
      const href = await page.getAttribute('#lesson-link', 'href');
      assert.match(href, /lesson-file=/, href);
      // Another tab with only the file: the link carries the lesson.
      await page.goto(href);
      d = await settled(page, 2);
      assert.equal(d.lesson, 'my-weak-grid');
      assert.equal(d.claim, 'holds');
    });

    await check('presenter mode: lesson text of 20 px or more, secondary cards hidden', async () => {
      await page.setViewportSize({ width: 1024, height: 768 });
      await page.goto(`${origin}?lesson=weak-and-stiff-grids&step=2&present=1`);
      const d = await settled(page, 2);
      assert.equal(d.present, '1');
      const px = await page.evaluate(() => parseFloat(getComputedStyle(document.getElementById('lesson-text')).fontSize));
      assert.ok(px >= 20, `lesson text ${px} px`);
      assert.ok(await page.locator('#bode').isHidden(), 'the Bode card is hidden');
      assert.ok(await page.locator('#pole-map').isVisible(), 'the pole map stays');
      await page.screenshot({ path: path.join(OUT, 'lesson-present-1024x768.png') });
      // The button leaves presenter mode and the URL follows.
      await page.click('#lesson-present');
      assert.equal((await panel(page)).present, '0');
      assert.equal(new URL(page.url()).searchParams.get('present'), null, page.url());
      assert.ok(await page.locator('#bode').isVisible(), 'the Bode card is back');
      assert.ok(parseFloat(await page.evaluate(() => getComputedStyle(document.getElementById('lesson-text')).fontSize)) < 20);
      if (process.env.UPDATE_SCREENSHOTS) {
        fs.copyFileSync(path.join(OUT, 'lesson-present-1024x768.png'), path.join(SHOTS, 'lesson-present.png'));
      }
    });
  } finally {
    await close();
  }
  // The phone: the panel is a bottom sheet, the pole map in sight above it.
  const phone = await launch('file://', { width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true, allow: fromFile });
  try {
    await check('on a phone the lesson is a bottom sheet that leaves the pole map in sight', async () => {
      const p = phone.page;
      await p.goto(`${origin}?lesson=weak-and-stiff-grids&step=2`);
      await settled(p, 2);
      const r = await p.evaluate(() => {
        const b = document.getElementById('lesson').getBoundingClientRect();
        const m = document.getElementById('pole-map').getBoundingClientRect();
        return { top: b.top, bottom: b.bottom, h: innerHeight, mapTop: m.top };
      });
      assert.ok(Math.abs(r.bottom - r.h) < 2 && r.top > r.h * 0.5, `sheet ${JSON.stringify(r)}`);
      assert.ok(r.mapTop < r.top, 'the pole map starts above the sheet');
      await p.screenshot({ path: path.join(OUT, 'lesson-phone-390x844.png') });
      if (process.env.UPDATE_SCREENSHOTS) {
        fs.copyFileSync(path.join(OUT, 'lesson-phone-390x844.png'), path.join(SHOTS, 'lesson-phone.png'));
      }
    });
  } finally {
    await phone.close();
  }
  const all = [...problems, ...phone.problems];
  await check('no console error, no request leaving the file', async () => {
    assert.deepEqual(all, []);
  });
  finish("lessons e2e");
}

main().catch((e) => { console.error(e); process.exit(1); });
