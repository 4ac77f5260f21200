// One driver adapter per browser engine, behind one small interface, so that
// one checklist (checks.mjs) runs unchanged in Chromium, Firefox and WebKit:
//
//   const s = await openEngine('firefox', { width, height, deviceScaleFactor });
//   await s.goto(url); await s.eval(fn, arg); await s.waitFor(fn, arg, ms);
//   await s.click(css); await s.clickAt(x, y); await s.press('ArrowLeft');
//   await s.screenshot(file); s.problems; s.viewport(); await s.close();
//
// `eval` runs `fn` (a function, possibly async, of one JSON argument) in the
// page and returns its JSON result. `problems` collects every console error
// and uncaught page error. Every browser is Debian's (scripts/setup-tools.sh):
// Chromium through playwright-core, Firefox ESR through puppeteer-core over
// WebDriver BiDi, WebKitGTK's MiniBrowser through WebKitWebDriver and
// selenium-webdriver under Xvfb. None of them downloads anything.
//
// Every engine-specific workaround is in WORKAROUNDS below, and nowhere else.

import { createRequire } from 'node:module';
import { spawn, execFileSync } from 'node:child_process';
import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../../..');
const require = createRequire(path.join(ROOT, 'tools', 'package.json'));

export const ENGINES = ['chromium', 'firefox', 'webkit'];

/** What each engine needs done differently, named once. The checklist
 *  reads `caps` to decide which checks apply; a check an engine skips says
 *  why in the output. */
export const WORKAROUNDS = {
  chromium: {
    caps: { touch: true, errorsAtLoad: true },
  },
  firefox: {
    // puppeteer-core's BiDi `setViewport` sets the CSS size and the device
    // pixel ratio; touch emulation (`hasTouch`) is CDP-only, so the phone
    // size is checked for layout, without touch. Headless Firefox's window
    // may not hold the system focus (document.hasFocus() false): then no
    // :focus-visible matches, and the focus ring is checked elsewhere.
    caps: { touch: false, errorsAtLoad: true, unfocusedWindow: true },
  },
  webkit: {
    // WebKitWebDriver reports no console messages and no page errors: a
    // listener is injected right after each load (errors thrown before the
    // page's `load` event are missed; "every plot drawn" catches those
    // that matter). The viewport is the window minus the MiniBrowser's
    // chrome: the window is resized until innerWidth/innerHeight match.
    // WebKitGTK has no headless mode: the browser runs under Xvfb. The
    // MiniBrowser's window cannot be made narrower than its toolbar (about
    // 450 px): the phone layout is checked at the narrowest viewport it
    // gives, and at 390 px in Chromium and Firefox.
    // The engine's fault: in WebKitGTK 2.50.6 (JavaScriptCore) only, and
    // only now and then (5 of 30 checklist runs here on 2026-12-18, in
    // bursts; once in CI), a second or so after a page loads:
    // a "RuntimeError: Out of bounds memory access" page error from the
    // wasm module (or its "Unreachable code should not be executed" trap
    // with no Rust panic before it, or an opaque "Script error."), or a
    // segfault of the web process in libjavascriptcoregtk
    // (the kernel log gives the same instruction and the same low 32 bits
    // of the address, 0x46505845, each time, on the main thread or a
    // worker's), after which the MiniBrowser logs "WebProcess CRASHED" and
    // the session is gone.
    // The module has no `unsafe` code and this never shows in Chromium or
    // Firefox. `engineFaults()` lists these signs (a trap after a panic the
    // page recorded is not one); engines.test.mjs then runs that session
    // once more, saying so, and a second fault fails.
    caps: { touch: false, errorsAtLoad: false, narrowestViewport: 450 },
  },
};

const freePort = () => new Promise((resolve) => {
  const s = net.createServer();
  s.listen(0, '127.0.0.1', () => { const p = s.address().port; s.close(() => resolve(p)); });
});

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/** Polls `evalFn(fn, arg)` until it returns a truthy value (or throws after
 *  `timeout` ms, quoting the last value). */
async function poll(evalFn, fn, arg, timeout, what) {
  const t0 = Date.now();
  let last;
  for (;;) {
    last = await evalFn(fn, arg);
    if (last) return last;
    if (Date.now() - t0 > timeout) throw new Error(`timed out after ${timeout} ms waiting for ${what || fn.toString().slice(0, 160)} (last: ${JSON.stringify(last)})`);
    await sleep(100);
  }
}

async function chromium({ width, height, deviceScaleFactor, isMobile, hasTouch }) {
  const { chromium: pw } = require('playwright-core');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'hvc-engine-chromium-'));
  const context = await pw.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true,
    viewport: { width, height }, deviceScaleFactor, isMobile, hasTouch,
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
      '--disable-component-update', '--disable-sync', '--no-first-run'],
  });
  const page = context.pages()[0] || await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  const ev = (fn, arg) => page.evaluate(fn, arg);
  return {
    problems,
    goto: (url) => page.goto(url, { waitUntil: 'load' }),
    eval: ev,
    click: (sel) => page.click(sel),
    clickAt: (x, y) => page.mouse.click(x, y),
    press: (key) => page.keyboard.press(key),
    tap: (x, y) => page.touchscreen.tap(x, y),
    screenshot: (file) => page.screenshot({ path: file }),
    close: async () => { await context.close(); fs.rmSync(profile, { recursive: true, force: true }); },
    raw: page,
    ev,
  };
}

async function firefox({ width, height, deviceScaleFactor }) {
  const puppeteer = require('puppeteer-core');
  const exe = process.env.FIREFOX || execFileSync('sh', ['-c', 'command -v firefox-esr || command -v firefox'], { encoding: 'utf8' }).trim();
  const browser = await puppeteer.launch({
    browser: 'firefox', executablePath: exe, headless: true, protocol: 'webDriverBiDi',
    defaultViewport: { width, height, deviceScaleFactor },
  });
  const page = (await browser.pages())[0] || await browser.newPage();
  await page.setViewport({ width, height, deviceScaleFactor });
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  const ev = (fn, arg) => page.evaluate(fn, arg);
  return {
    problems,
    goto: (url) => page.goto(url, { waitUntil: 'load' }),
    eval: ev,
    click: (sel) => page.click(sel),
    clickAt: (x, y) => page.mouse.click(x, y),
    press: (key) => page.keyboard.press(key),
    tap: null,
    screenshot: (file) => page.screenshot({ path: file }),
    close: () => browser.close(),
    raw: page,
    ev,
  };
}

/** The MiniBrowser of WebKitGTK (in libwebkit2gtk-4.1-0, off PATH). */
function miniBrowser() {
  if (process.env.MINIBROWSER) return process.env.MINIBROWSER;
  for (const p of ['/usr/lib/x86_64-linux-gnu/webkit2gtk-4.1/MiniBrowser', '/usr/lib/aarch64-linux-gnu/webkit2gtk-4.1/MiniBrowser']) {
    if (fs.existsSync(p)) return p;
  }
  const listed = execFileSync('dpkg', ['-L', 'libwebkit2gtk-4.1-0'], { encoding: 'utf8' }).split('\n').find((l) => l.endsWith('/MiniBrowser'));
  if (!listed) throw new Error('WebKitGTK MiniBrowser not found: run scripts/setup-tools.sh');
  return listed;
}

/** Page-side error recorder for engines whose driver reports none. */
const INSTALL_RECORDER = `
  if (!window.__hvcProblems) {
    window.__hvcProblems = [];
    addEventListener('error', (e) => window.__hvcProblems.push('page error: ' + (e.message || e.error)));
    addEventListener('unhandledrejection', (e) => window.__hvcProblems.push('page error: unhandled rejection ' + (e.reason && e.reason.message || e.reason)));
    const ce = console.error.bind(console);
    console.error = (...a) => { window.__hvcProblems.push('console error: ' + a.join(' ')); ce(...a); };
  }`;

async function webkit({ width, height }) {
  const { Builder, Origin, Key } = require('selenium-webdriver');
  if (!process.env.DISPLAY) throw new Error('WebKitGTK needs a display: run under `xvfb-run -a` (scripts/e2e-engines.sh does)');
  const port = await freePort();
  const driver = spawn('WebKitWebDriver', [`--port=${port}`], { stdio: ['ignore', 'ignore', 'pipe'], detached: true });
  let stderr = '';
  // The driver's stderr carries the MiniBrowser's too: kept (its tail) so
  // that a session that dies mid-check can say why (`s.diagnostics()`).
  driver.stderr.on('data', (d) => { stderr = (stderr + d).slice(-20000); });
  const stopDriver = () => { try { process.kill(-driver.pid, 'SIGTERM'); } catch { /* gone */ } };
  for (let i = 0; ; i++) {
    const up = await new Promise((r) => { const c = net.connect(port, '127.0.0.1', () => { c.end(); r(true); }); c.on('error', () => r(false)); });
    if (up) break;
    if (i > 100) { stopDriver(); throw new Error(`WebKitWebDriver did not start: ${stderr}`); }
    await sleep(100);
  }
  let wd;
  try {
    wd = await new Builder().usingServer(`http://127.0.0.1:${port}`).withCapabilities({
      browserName: 'MiniBrowser',
      'webkitgtk:browserOptions': { binary: miniBrowser(), args: ['--automation'] },
    }).build();
  } catch (e) { stopDriver(); throw e; }
  const problems = [];
  const ev = async (fn, arg) => wd.executeScript(`return (${fn.toString()}).call(null, arguments[0]);`, arg === undefined ? null : arg);
  const collect = async () => {
    // The page keeps a panic's message in <body data-panic> (its console
    // line may come before the recorder): taken once per page.
    const got = await wd.executeScript(`const p = window.__hvcProblems || []; window.__hvcProblems = [];
      const b = document.body;
      if (b && b.dataset.panic && !window.__hvcPanicTaken) { window.__hvcPanicTaken = true; p.push('page panic: ' + b.dataset.panic); }
      return p;`).catch(() => []);
    problems.push(...got);
  };
  // Size the window so that the viewport (not the window) is width x height.
  await wd.manage().window().setRect({ width, height });
  for (let k = 0; k < 3; k++) {
    const [iw, ih] = await wd.executeScript('return [innerWidth, innerHeight];');
    if (iw === width && ih === height) break;
    const r = await wd.manage().window().getRect();
    await wd.manage().window().setRect({ width: r.width + (width - iw), height: r.height + (height - ih) });
  }
  const keys = { ArrowLeft: Key.ARROW_LEFT, ArrowRight: Key.ARROW_RIGHT, ArrowUp: Key.ARROW_UP, ArrowDown: Key.ARROW_DOWN, Enter: Key.ENTER, Escape: Key.ESCAPE, Tab: Key.TAB };
  const s = {
    problems,
    goto: async (url) => {
      await collect();
      await wd.get(url);
      await wd.executeScript(INSTALL_RECORDER);
    },
    eval: async (fn, arg) => { const r = await ev(fn, arg); return r; },
    click: async (sel) => (await wd.findElement({ css: sel })).click(),
    clickAt: (x, y) => wd.actions().move({ x: Math.round(x), y: Math.round(y), origin: Origin.VIEWPORT }).click().perform(),
    press: (key) => wd.actions().sendKeys(keys[key] || key).perform(),
    tap: null,
    screenshot: async (file) => fs.writeFileSync(file, Buffer.from(await wd.takeScreenshot(), 'base64')),
    close: async () => { await collect(); await wd.quit().catch(() => {}); stopDriver(); },
    collect,
    diagnostics: () => stderr.trim().split('\n').slice(-40).join('\n'),
    // What WORKAROUNDS.webkit calls the engine's fault: read after close().
    // A trap after a Rust panic is the page's own failure, not a fault.
    engineFaults: () => {
      const ours = problems.some((p) => /^page panic: |panicked at /.test(p));
      const traps = problems.filter((p) => /RuntimeError: Out of bounds memory access|Unreachable code should not be executed|^page error: Script error\.$/.test(p));
      return [...stderr.split('\n').filter((l) => /WebProcess CRASHED/.test(l)), ...(ours ? [] : traps)];
    },
    raw: wd,
    ev,
  };
  return s;
}

/** Opens `engine` at a viewport of `width` x `height` CSS px. */
export async function openEngine(engine, { width = 1280, height = 800, deviceScaleFactor = 1, isMobile = false, hasTouch = false } = {}) {
  const make = { chromium, firefox, webkit }[engine];
  if (!make) throw new Error(`unknown engine ${engine}: one of ${ENGINES.join(', ')}`);
  const s = await make({ width, height, deviceScaleFactor, isMobile, hasTouch });
  s.engine = engine;
  s.caps = WORKAROUNDS[engine].caps;
  s.waitFor = (fn, arg, timeout = 30000, what) => poll(s.eval, fn, arg, timeout, what);
  /** Every problem so far (for WebKit: asks the page for what it recorded). */
  s.allProblems = async () => { if (s.collect) await s.collect(); return [...s.problems]; };
  return s;
}
