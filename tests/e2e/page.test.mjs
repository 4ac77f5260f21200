// End-to-end test of the built site (dist/) in real headless Chromium.
//
//   node tests/e2e/page.test.mjs      (after `trunk build --release`)
//
// Serves dist/ on 127.0.0.1, drives the page with playwright-core (from
// tools/node_modules, pinned; it uses Debian's /usr/bin/chromium and never
// downloads a browser) and checks that:
//  - the page loads with no console error, no failed request, no HTTP error
//    and no request to anywhere but 127.0.0.1;
//  - moving #zg (script and keyboard) redraws the plot;
//  - the poles the page computed in WebAssembly equal the native ones
//    (examples/passive_poles.rs), order-insensitive, relative tol 1e-9;
//  - bad input in the number box gives a sentence, not a crash.
// Writes a screenshot to target/e2e/page.png.

import { createRequire } from 'node:module';
import { spawnSync } from 'node:child_process';
import http from 'node:http';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import assert from 'node:assert/strict';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const DIST = path.join(ROOT, 'dist');
const OUT = path.join(ROOT, 'target', 'e2e');
const require = createRequire(path.join(ROOT, 'tools', 'package.json'));
const { chromium } = require('playwright-core');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
const REL_TOL = 1e-9;

// ---- native reference ------------------------------------------------------
const ZGS = ['0.7', '1.3', '1.31', '0.25'];
function nativePoles() {
  // HVC_PASSIVE_POLES: a prebuilt examples/passive_poles binary (debugging).
  const bin = process.env.HVC_PASSIVE_POLES;
  const r = bin
    ? spawnSync(bin, ZGS, { encoding: 'utf8' })
    : spawnSync('cargo', ['run', '--offline', '--quiet', '--example', 'passive_poles', '--', ...ZGS],
      { cwd: ROOT, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`native passive_poles failed:\n${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** Every page pole matches a distinct native pole within REL_TOL. */
function assertSamePoles(page, native, what) {
  assert.equal(page.length, native.length, `${what}: number of poles`);
  const free = native.map(() => true);
  for (const [re, im] of page) {
    let best = -1, bestD = Infinity;
    native.forEach(([nr, ni], j) => {
      const d = Math.hypot(re - nr, im - ni);
      if (free[j] && d < bestD) { best = j; bestD = d; }
    });
    const [nr, ni] = native[best];
    const scale = Math.max(Math.hypot(nr, ni), 1);
    assert.ok(bestD <= REL_TOL * scale,
      `${what}: page pole ${re}+j${im} vs native ${nr}+j${ni} (|diff| ${bestD})`);
    free[best] = false;
  }
}

// ---- static server for dist/ -----------------------------------------------
const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm', '.css': 'text/css; charset=utf-8', '.svg': 'image/svg+xml',
  '.png': 'image/png', '.json': 'application/json',
};
function serve(dir) {
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.join(dir, path.normalize(rel));
    if (!file.startsWith(dir + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, { 'content-type': 'text/plain' });
      res.end('not found');
      return;
    }
    res.writeHead(200, { 'content-type': TYPES[path.extname(file)] || 'application/octet-stream' });
    fs.createReadStream(file).pipe(res);
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

// ---- the test ----------------------------------------------------------------
const results = [];
async function check(name, fn) {
  try { await fn(); results.push([true, name]); console.log(`ok - ${name}`); }
  catch (e) { results.push([false, name]); console.log(`not ok - ${name}\n  ${String(e.stack || e).replace(/\n/g, '\n  ')}`); }
}

async function main() {
  assert.ok(fs.existsSync(path.join(DIST, 'index.html')), 'dist/index.html missing: run `trunk build --release` first');
  const native = nativePoles();
  const server = await serve(DIST);
  const origin = `http://127.0.0.1:${server.address().port}`;
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'hvc-e2e-profile-'));
  const problems = [];

  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width: 1400, height: 900 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  try {
    await context.route('**/*', (route) => {
      const u = route.request().url();
      if (u.startsWith(origin + '/')) return route.continue();
      problems.push(`request outside 127.0.0.1: ${u}`);
      return route.abort();
    });
    const page = context.pages()[0] || await context.newPage();
    page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
    page.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });

    const attr = (name) => page.getAttribute('#pole-map', name);
    const poles = async () => JSON.parse(await attr('data-poles'));
    const snapshot = () => page.evaluate(() => document.getElementById('pole-map').toDataURL());
    const waitZg = (zg) => page.waitForFunction(
      (v) => document.getElementById('pole-map').dataset.zg === v, zg, { timeout: 10000 });

    await check('page loads, wires up and draws the pole map', async () => {
      await page.goto(origin + '/', { waitUntil: 'load' });
      await page.waitForSelector('body[data-ready="true"]', { timeout: 20000 });
      assert.match(await page.title(), /HVC explorer/);
      assert.equal(await attr('data-zg'), '0.7');
      const painted = await page.evaluate(() => {
        const c = document.getElementById('pole-map');
        const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
        let ink = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i] < 200 || d[i + 1] < 200) ink++;
        return { ink, w: c.width, h: c.height, cssW: c.clientWidth };
      });
      assert.ok(painted.w >= painted.cssW && painted.cssW > 300, `canvas sized: ${JSON.stringify(painted)}`);
      assert.ok(painted.ink > 1000, `plot has ink: ${JSON.stringify(painted)}`);
      assert.equal(await page.locator('#poles-body tr').count(), 6);
    });

    await check('default poles (Zg 0.7 pu) equal the native computation', async () => {
      assertSamePoles(await poles(), native['0.7'], 'Zg 0.7');
    });

    await check('moving #zg redraws the plot with the new poles', async () => {
      const before = await snapshot();
      const draws = Number(await attr('data-draws'));
      await page.evaluate(() => {
        const s = document.getElementById('zg');
        s.value = '1.3';
        s.dispatchEvent(new Event('input', { bubbles: true }));
      });
      await waitZg('1.3');
      assert.ok(Number(await attr('data-draws')) > draws, 'redraw counter advanced');
      assert.notEqual(await snapshot(), before, 'canvas pixels changed');
      assert.equal(await page.inputValue('#zg-number'), '1.3', 'number box follows the slider');
      assertSamePoles(await poles(), native['1.3'], 'Zg 1.3');
    });

    await check('the keyboard moves #zg and redraws (real input events)', async () => {
      const before = await snapshot();
      await page.focus('#zg');
      await page.keyboard.press('ArrowRight');
      await waitZg('1.31');
      assert.notEqual(await snapshot(), before, 'canvas pixels changed');
      assertSamePoles(await poles(), native['1.31'], 'Zg 1.31');
    });

    await check('bad input in the number box is explained in words, plot kept', async () => {
      const draws = await attr('data-draws');
      const cases = [['abc', /not a number/], ['NaN', /not a finite number/], ['-1', /positive/],
        ['5', /outside the range/], ['', /Enter a value/]];
      for (const [text, msg] of cases) {
        await page.fill('#zg-number', text);
        const err = await page.textContent('#zg-error');
        assert.match(err, msg, `input ${JSON.stringify(text)} -> ${JSON.stringify(err)}`);
        assert.equal(await page.getAttribute('#zg-number', 'aria-invalid'), 'true');
      }
      assert.equal(await attr('data-draws'), draws, 'no redraw on bad input');
      assert.equal(await attr('data-zg'), '1.31', 'last good Zg kept');
    });

    await check('typing a number moves the slider and redraws', async () => {
      await page.fill('#zg-number', '0.25');
      await waitZg('0.25');
      assert.equal(await page.textContent('#zg-error'), '');
      assert.equal(await page.inputValue('#zg'), '0.25', 'slider follows the number box');
      assertSamePoles(await poles(), native['0.25'], 'Zg 0.25');
    });

    await check('screenshot written', async () => {
      await page.fill('#zg-number', '0.7');
      await waitZg('0.7');
      fs.mkdirSync(OUT, { recursive: true });
      await page.screenshot({ path: path.join(OUT, 'page.png'), fullPage: true });
    });

    await check('no console errors, failed or outside requests, HTTP errors', async () => {
      assert.deepEqual(problems, []);
    });
  } finally {
    await context.close();
    server.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  const failed = results.filter(([ok]) => !ok).length;
  console.log(`\ne2e: ${results.length - failed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(e); process.exit(1); });
