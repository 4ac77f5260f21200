// Shared by the end-to-end test and the benchmark: a static server for
// dist/ on 127.0.0.1 and a headless Chromium (Debian's, via playwright-core
// pinned in tools/) that records every console error, page error, failed
// request, HTTP error and request leaving the site.

import { createRequire } from 'node:module';
import { spawnSync } from 'node:child_process';
import assert from 'node:assert/strict';
import http from 'node:http';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
export const DIST = path.join(ROOT, 'dist');
const require = createRequire(path.join(ROOT, 'tools', 'package.json'));
const { chromium } = require('playwright-core');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm', '.css': 'text/css; charset=utf-8', '.svg': 'image/svg+xml',
  '.png': 'image/png', '.json': 'application/json',
};

/** Serves `dir` on 127.0.0.1 (a free port). */
export function serve(dir = DIST) {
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

/** Starts the browser; `problems` collects everything that must not happen.
 *  `allow(url)` says which requests are fine (default: `origin` and
 *  blob:/data: URLs); `requests` lists every request the pages made. */
export async function launch(origin, {
  width = 1280, height = 800, deviceScaleFactor = 1, isMobile = false, hasTouch = false,
  allow = (u) => u.startsWith(origin + '/') || u.startsWith('blob:') || u.startsWith('data:'),
} = {}) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'hvc-e2e-profile-'));
  const problems = [];
  const requests = [];
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    viewport: { width, height },
    deviceScaleFactor,
    isMobile,
    hasTouch,
    acceptDownloads: true,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run',
      // Profiling experiments only (e.g. `--js-flags=--no-wasm-deopt`); never set by the tests.
      ...(process.env.HVC_CHROMIUM_ARGS ? process.env.HVC_CHROMIUM_ARGS.split(' ') : [])],
  });
  await context.route('**/*', (route) => {
    const u = route.request().url();
    if (allow(u)) return route.continue();
    problems.push(`request outside ${origin}: ${u}`);
    return route.abort();
  });
  const page = context.pages()[0] || await context.newPage();
  const watch = (p) => {
    p.on('request', (r) => {
      requests.push(r.url());
      if (!allow(r.url())) problems.push(`request not allowed: ${r.url().slice(0, 200)}`);
    });
    p.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
    p.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
    p.on('requestfailed', (r) => problems.push(`request failed: ${r.url()} ${r.failure()?.errorText}`));
    p.on('response', (r) => { if (r.status() >= 400) problems.push(`HTTP ${r.status()}: ${r.url()}`); });
  };
  watch(page);
  const close = async () => {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  };
  return { context, page, problems, requests, close, watch };
}

/** Waits until the page is wired up, the worker's loci are in and the
 *  time-domain runs are done. */
export async function ready(page, timeout = 30000) {
  await page.waitForSelector('body[data-ready="true"]', { timeout });
  await page.waitForFunction(() => document.getElementById('pole-map').dataset.lociState === 'done', null, { timeout });
  await page.waitForFunction(() => document.getElementById('waveforms').dataset.state === 'done', null, { timeout });
}

/** A TAP-like checklist: `check(name, fn)` runs one check and prints
 *  `ok`/`not ok` with its time; `report(name, ms, err)` records a result
 *  run elsewhere; `finish(label)` prints the count and exits non-zero on
 *  any failure. */
export function checklist() {
  const results = [];
  /** Records (and prints) one result: `err` null when it passed. */
  const report = (name, ms, err) => {
    results.push([!err, name]);
    if (!err) console.log(`ok - ${name} (${ms} ms)`);
    else console.log(`not ok - ${name}\n  ${String(err.stack || err).replace(/\n/g, '\n  ')}`);
  };
  const check = async (name, fn) => {
    const t = Date.now();
    try { await fn(); report(name, Date.now() - t, null); } catch (e) { report(name, Date.now() - t, e); }
  };
  const finish = (label) => {
    const failed = results.filter(([ok]) => !ok).length;
    console.log(`\n${label}: ${results.length - failed} passed, ${failed} failed`);
    process.exit(failed ? 1 : 0);
  };
  return { check, finish, report };
}

/** Native eigenvalues of a scenario or network file, from the CLI
 *  (`hvc eig -`; `HVC_BIN` names a built binary, else `cargo run`). */
export function nativeEig(json) {
  const bin = process.env.HVC_BIN;
  const r = bin
    ? spawnSync(bin, ['eig', '-'], { input: json, encoding: 'utf8' })
    : spawnSync('cargo', ['run', '--offline', '--quiet', '--bin', 'hvc', '--', 'eig', '-'],
      { cwd: ROOT, input: json, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`native hvc eig failed:\n${r.stderr}`);
  return JSON.parse(r.stdout).eigenvalues;
}

/** Every page eigenvalue matches a distinct native one (relative tol). */
export function assertSameEigs(page, native, tol, what) {
  assert.equal(page.length, native.length, `${what}: number of eigenvalues`);
  const free = native.map(() => true);
  for (const [re, im] of page) {
    let best = -1, bestD = Infinity;
    native.forEach(([nr, ni], j) => {
      const d = Math.hypot(re - nr, im - ni);
      if (free[j] && d < bestD) { best = j; bestD = d; }
    });
    const [nr, ni] = native[best];
    assert.ok(bestD <= tol * Math.max(Math.hypot(nr, ni), 1), `${what}: page ${re}+j${im} vs native ${nr}+j${ni}`);
    free[best] = false;
  }
}

/**
 * Every thread's busy time in a Chromium timeline trace (`events`, with
 * `thread_name` metadata): per `pid:tid`, the CPU (`tdur`) and wall (`dur`)
 * ms of its tasks that start in [t0, t1] (trace microseconds). A task shows
 * as `ThreadControllerImpl::RunTask` with a `RunTask` inside it: only the
 * outermost of nested ones is counted (counting both doubled every number).
 * Thread-pool tasks (`ThreadPool_RunTask`) count too: the browser
 * process's pool is where Chromium's autofill parsed the page's forms, half
 * a core during a preset storm that no renderer thread showed. Names are
 * `process/thread` (every process has a `ThreadPoolForegroundWorker`).
 */
export function threadTasks(events, t0 = -Infinity, t1 = Infinity) {
  const procs = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'process_name') procs.set(e.pid, e.args.name);
  const names = new Map();
  for (const e of events) {
    if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, `${procs.get(e.pid) || e.pid}/${e.args.name}`);
  }
  const byThread = new Map();
  for (const e of events) {
    if (e.ph !== 'X' || e.tdur === undefined || e.ts < t0 || e.ts > t1) continue;
    if (!['ThreadControllerImpl::RunTask', 'RunTask', 'ThreadPool_RunTask'].includes(e.name)) continue;
    const k = `${e.pid}:${e.tid}`;
    if (!byThread.has(k)) byThread.set(k, []);
    byThread.get(k).push(e);
  }
  const out = new Map();
  for (const [k, es] of byThread) {
    es.sort((a, b) => a.ts - b.ts || b.dur - a.dur);
    let end = -Infinity;
    const t = { name: names.get(k) || '?', cpu: 0, wall: 0 };
    for (const e of es) {
      if (e.ts < end) continue;
      end = e.ts + e.dur;
      t.cpu += e.tdur / 1000;
      t.wall += e.dur / 1000;
    }
    out.set(k, t);
  }
  return out;
}

/**
 * The renderer main thread's CPU in a timeline trace by event name, as
 * `"name ms (count)"` for the top `top` (nested events count in each;
 * events starting in [t0, t1], trace microseconds).
 */
export function mainThreadByEvent(events, top = 14, t0 = -Infinity, t1 = Infinity) {
  const main = events.find((e) => e.ph === 'M' && e.name === 'thread_name' && e.args.name === 'CrRendererMain');
  const byName = new Map();
  for (const e of events) {
    if (!main || e.pid !== main.pid || e.tid !== main.tid || e.ph !== 'X' || e.tdur === undefined || e.ts < t0 || e.ts > t1) continue;
    const v = byName.get(e.name) || { ms: 0, n: 0 };
    v.ms += e.tdur / 1000;
    v.n += 1;
    byName.set(e.name, v);
  }
  return [...byName.entries()].sort((a, b) => b[1].ms - a[1].ms).slice(0, top).map(([k, v]) => `${k} ${v.ms.toFixed(0)} (${v.n})`).join('; ');
}

