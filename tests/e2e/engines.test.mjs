// The cross-engine checklist (tests/e2e/engines/checks.mjs) in one engine:
//
//   node tests/e2e/engines.test.mjs chromium|firefox|webkit
//   (WebKit needs a display: `xvfb-run -a node tests/e2e/engines.test.mjs webkit`;
//   scripts/test.sh runs all three)
//
// Opens site/hvc-explorer.html from file:// (after ./scripts/build-site.sh)
// at 1280x800 for the full checklist, then at a phone's 390x844 (2x) and at
// 1280x800 for the layout of both views. Prints the engine's time.

import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import assert from 'node:assert/strict';
import { checklist } from './lib.mjs';
import { openEngine, ENGINES, ROOT } from './engines/drivers.mjs';
import { siteChecklist, screenChecklist } from './engines/checks.mjs';

const engine = process.argv[2];
if (!ENGINES.includes(engine)) {
  console.error(`usage: node tests/e2e/engines.test.mjs ${ENGINES.join('|')}`);
  process.exit(2);
}
const SITE = path.join(ROOT, 'site', 'hvc-explorer.html');
const OUT = path.join(ROOT, 'target', 'e2e');
const { check, finish } = checklist();

async function main() {
  assert.ok(fs.existsSync(SITE), 'site/hvc-explorer.html missing: run ./scripts/build-site.sh first');
  fs.mkdirSync(OUT, { recursive: true });
  const url = pathToFileURL(SITE).href;
  const t0 = Date.now();
  let s = await openEngine(engine, { width: 1280, height: 800 });
  try {
    await siteChecklist(s, url, check);
    await s.screenshot(path.join(OUT, `engine-${engine}-network.png`));
  } finally {
    await s.close();
  }
  for (const screen of [
    { name: '390x844', width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
    { name: '1280x800', width: 1280, height: 800, deviceScaleFactor: 1 },
  ]) {
    s = await openEngine(engine, screen);
    try {
      await screenChecklist(s, url, screen, check);
      await s.screenshot(path.join(OUT, `engine-${engine}-${screen.name}.png`));
    } finally {
      await s.close();
    }
  }
  console.log(`# ${engine}: ${((Date.now() - t0) / 1000).toFixed(0)} s for the checklist`);
  finish(`engines e2e (${engine})`);
}

main().catch((e) => { console.error(e); process.exit(1); });
