// Screenshots of the lecturer's demo (issue 24, page items 1-7), at a
// laptop's 1280x800 and a projector's 1024x768, into
// docs/screenshots/lecturer/ (referenced from docs/user-guide.md):
//
//   node tests/e2e/lecturer-shots.mjs      (after `trunk build --release`)
//
// Each shot opens a link, waits for the page to settle, scrolls the card
// the step is about into view, does what the lecturer did (a click, a
// choice) and takes the viewport as a user sees it. Not a test: the
// behaviour is checked by lecturer.test.mjs; this only makes the pictures.

import fs from 'node:fs';
import path from 'node:path';
import { serve, launch, ready, ROOT } from './lib.mjs';

const OUT = path.join(ROOT, 'docs', 'screenshots', 'lecturer');

const settle = async (page, ms = 1500) => {
  await ready(page);
  await page.waitForTimeout(ms);
};
const show = (page, sel) => page.evaluate((s) => {
  const e = document.querySelector(s);
  if (e) e.scrollIntoView({ block: 'start' });
}, sel);

const STEPS = [
  // 1. The pole panel follows the unstable pole as Zg grows.
  { name: '1-pole-follows', query: '?preset=paper-demo&zg=0.9', at: '.pole-card' },
  // 2. What moves this pole: design knobs with the controls' own labels, "try it".
  { name: '2-what-moves', query: '?preset=paper-demo&zg=0.76', at: '#pole-info', act: async (page) => {
    await page.waitForSelector('#pole-sens button.sens-try', { timeout: 20000 }).catch(() => {});
    const b = await page.$('#pole-sens button.sens-try');
    if (b) { await b.click(); await settle(page, 1200); }
    await show(page, '#pole-sens');
  } },
  // 3. "link to this view" copies without reloading.
  { name: '3-link', query: '?preset=paper-demo&zg=0.7', at: 'header', act: async (page) => {
    await page.click('#share-link');
    await page.waitForTimeout(600);
  } },
  // 4. The time domain around the divergence.
  { name: '4-time-domain', query: '?preset=paper-demo&zg=0.7&zg-to=0.8', at: '#td-h', act: async (page) => {
    await page.waitForFunction(() => !document.getElementById('td-window')?.querySelector('option[value="divergence"]')?.disabled,
      null, { timeout: 30000 }).catch(() => {});
    await page.selectOption('#td-window', 'divergence').catch(() => {});
    await settle(page, 800);
    await show(page, '#td-h');
  } },
  // 5. The stability map: Unicode in its title and axes.
  { name: '5-map', query: '?preset=paper-demo&zg=0.7', at: '#stability-map', wait: 6000 },
  // 6. The pole reading above the fold.
  { name: '6-pole-reading', query: '?preset=paper-demo&zg=0.76', at: null },
  // 7. The network view: labels and units as the four-mode view's.
  { name: '7-network', query: '?view=network&net=net-feeder', at: '#net-pole-h' },
];

async function main() {
  fs.mkdirSync(OUT, { recursive: true });
  const server = await serve();
  const origin = `http://127.0.0.1:${server.address().port}`;
  const made = [];
  for (const [w, h] of [[1280, 800], [1024, 768]]) {
    const { context, page, problems, close } = await launch(origin, { width: w, height: h });
    await context.grantPermissions(['clipboard-read', 'clipboard-write']).catch(() => {});
    try {
      for (const s of STEPS) {
        await page.goto(`${origin}/index.html${s.query}`);
        await settle(page, s.wait || 1500);
        if (s.at) await show(page, s.at);
        if (s.act) await s.act(page);
        await page.waitForTimeout(300);
        const file = path.join(OUT, `${s.name}-${w}x${h}.png`);
        await page.screenshot({ path: file });
        made.push(path.relative(ROOT, file));
      }
      if (problems.length) console.error(`problems at ${w}x${h}:`, problems);
    } finally {
      await close();
    }
  }
  server.close();
  console.log(made.join('\n'));
}

main().catch((e) => { console.error(e); process.exit(1); });
