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
// SITE=file.html checks another build of the one-file page (an A/B).
const SITE = process.env.SITE ? path.resolve(process.env.SITE) : path.join(ROOT, 'site', 'hvc-explorer.html');
const OUT = path.join(ROOT, 'target', 'e2e');
const { finish, report } = checklist();

/** Runs `block(s, check)` in a fresh session of the engine opened with
 *  `opts`, then screenshots to `shot`. The results are held until the
 *  session ends. If the engine showed its own fault (WebKitGTK 2.50: see
 *  `engineFaults` in drivers.mjs WORKAROUNDS), the session's results are
 *  dropped, said so with the fault's words, and the whole block runs once
 *  more in a new session; a second fault fails. Any other failure counts
 *  at once. */
async function session(opts, block, shot) {
  for (let attempt = 1; ; attempt++) {
    const s = await openEngine(engine, opts);
    const held = [];
    const check = async (name, fn) => {
      const t = Date.now();
      try { await fn(); held.push([name, Date.now() - t, null]); } catch (e) { held.push([name, Date.now() - t, e]); }
    };
    try {
      await block(s, check);
      await s.screenshot(shot);
    } catch (e) {
      held.push([`${engine}: the session ran to its end`, 0, e]);
    }
    const failed = held.filter(([, , e]) => e);
    if (failed.length && s.diagnostics) {
      console.log(`# ${engine}: the driver's log after a failure:\n${(s.diagnostics() || '(empty)').replace(/^/gm, '#   ')}`);
    }
    await s.close();
    const faults = s.engineFaults ? s.engineFaults() : [];
    if (faults.length && attempt === 1) {
      console.log(`# ${engine}: the engine's own fault in this session (${faults.map((f) => f.trim().slice(0, 160)).join(' | ')}); `
        + `its ${held.length} results are dropped (${failed.length} failed: ${failed.map(([n]) => n).join('; ')}) and it runs again once`);
      continue;
    }
    for (const [name, ms, e] of held) report(name, ms, e);
    return;
  }
}

async function main() {
  assert.ok(fs.existsSync(SITE), 'site/hvc-explorer.html missing: run ./scripts/build-site.sh first');
  fs.mkdirSync(OUT, { recursive: true });
  const url = pathToFileURL(SITE).href;
  const t0 = Date.now();
  await session({ width: 1280, height: 800 }, (s, check) => siteChecklist(s, url, check),
    path.join(OUT, `engine-${engine}-network.png`));
  for (const screen of [
    { name: '390x844', width: 390, height: 844, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
    { name: '1280x800', width: 1280, height: 800, deviceScaleFactor: 1 },
  ]) {
    await session(screen, (s, check) => screenChecklist(s, url, screen, check),
      path.join(OUT, `engine-${engine}-${screen.name}.png`));
  }
  console.log(`# ${engine}: ${((Date.now() - t0) / 1000).toFixed(0)} s for the checklist`);
  finish(`engines e2e (${engine})`);
}

main().catch((e) => { console.error(e); process.exit(1); });
