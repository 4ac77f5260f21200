// The stability map on the worker pool (issue 20): a full 100x100 map after
// an axis change, N times (N = env RUNS, default 9), with the coarse grid's
// time, the longest main-thread task meanwhile (Long Tasks API) and the
// pool's size. Serves dist/ (build it first: `. scripts/env.sh; trunk build --release`).
//   node tests/e2e/bench-map.mjs
// NET=net-ring (a network preset) times the network view's map card instead
// (its y range's end changed by a small step each run; RUNS default 3 there).
// TRACE=1 records a timeline trace over the runs and prints each thread's CPU
// time (its tasks' thread time, robust to a busy machine): the workers' sum
// per cell is what a cell costs in wasm, the main thread's what the page
// spends drawing and receiving the slices.
import { serve, launch, ready, threadTasks, mainThreadByEvent } from './lib.mjs';
import os from 'node:os';

const NET = process.env.NET || '';
const RUNS = Number(process.env.RUNS || (NET ? 3 : 9));
// DIST=dir serves another build (a baseline).
const server = await serve(process.env.DIST || undefined);
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, problems, close } = await launch(origin, { width: 1280, height: 800 });
// CORES=n makes the page see n cores (its pool's size), to compare.
if (process.env.CORES) {
  await page.addInitScript((n) => {
    Object.defineProperty(Navigator.prototype, 'hardwareConcurrency', { get: () => n });
  }, Number(process.env.CORES));
}
await page.addInitScript(() => {
  window.__longTasks = [];
  try {
    new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__longTasks.push(e.duration); })
      .observe({ type: 'longtask', buffered: true });
  } catch { /* no Long Tasks API */ }
});
try {
  await page.goto(origin + (NET ? `/?view=network&net=${encodeURIComponent(NET)}` : '/?preset=paper-demo'), { waitUntil: 'load' });
  await ready(page);
  await page.waitForFunction(() => document.body.dataset.worker === 'ready');
  const trace = !!process.env.TRACE;
  if (trace) {
    // The page's first map and loci before the trace starts.
    await page.waitForFunction((net) => {
      const m = document.getElementById(net ? 'net-stability-map' : 'stability-map');
      const pole = document.getElementById(net ? 'net-pole-map' : 'pole-map'), td = document.getElementById('waveforms');
      return m.dataset.state === 'done' && m.dataset.job === m.dataset.posted
        && pole.dataset.lociState === 'done' && (net || td.dataset.state === 'done');
    }, NET, { timeout: 60000, polling: 20 });
  }
  const cdp = trace ? await page.context().newCDPSession(page) : null;
  const events = [];
  if (trace) {
    cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
    await cdp.send('Tracing.start', { categories: 'toplevel,devtools.timeline,disabled-by-default-devtools.timeline,__metadata', transferMode: 'ReportEvents' });
  }
  const r = await page.evaluate(async ({ runs, net }) => {
    const wait = (f) => new Promise((res) => { const iv = setInterval(() => { if (f()) { clearInterval(iv); res(); } }, 2); });
    const m = document.getElementById(net ? 'net-stability-map' : 'stability-map');
    const pole = document.getElementById(net ? 'net-pole-map' : 'pole-map'), td = document.getElementById('waveforms');
    const idle = () => m.dataset.state === 'done' && m.dataset.job === m.dataset.posted
      && pole.dataset.lociState === 'done' && (net || td.dataset.state === 'done');
    await wait(idle);
    const yTo = document.getElementById(net ? 'net-map-y-to' : 'map-y-to');
    const y0 = Number(yTo.value);
    const out = [];
    for (let k = 0; k < runs; k++) {
      window.__longTasks.length = 0;
      const t0 = performance.now();
      const i = yTo;
      i.value = net ? String(y0 * (1 - 0.01 * (1 + (k % 2)) - 0.001 * k)) : String(0.8 + 0.01 * (k % 2 ? 1 : 2) + 0.001 * k);
      i.dispatchEvent(new Event('change', { bubbles: true }));
      const id = m.dataset.posted;
      await wait(() => m.dataset.job === id && m.dataset.coarse === 'true');
      const tc = performance.now() - t0;
      await wait(() => m.dataset.job === id && m.dataset.state === 'done');
      out.push({ coarse: tc, full: performance.now() - t0, fullMs: Number(m.dataset.fullMs), cells: Number(m.dataset.cellsDone),
        longest: Math.max(0, ...window.__longTasks) });
      await wait(idle);
    }
    return { out, workers: document.body.dataset.workers, cores: navigator.hardwareConcurrency };
  }, { runs: RUNS, net: NET });
  const med = (a) => { const s = [...a].sort((x, y) => x - y); return s[Math.floor(s.length / 2)]; };
  console.log(JSON.stringify({
    view: NET ? `network ${NET}` : 'four-mode paper-demo', workers: r.workers, hardwareConcurrency: r.cores, load: os.loadavg().map((x) => x.toFixed(1)).join(' '),
    full_ms: r.out.map((x) => x.fullMs.toFixed(0)).join(' '), full_median_ms: med(r.out.map((x) => x.fullMs)),
    coarse_median_ms: med(r.out.map((x) => x.coarse)), longest_task_ms: Math.max(...r.out.map((x) => x.longest)),
    cells: r.out[0].cells,
  }, null, 1));
  if (trace) {
    const done = new Promise((res) => cdp.once('Tracing.tracingComplete', res));
    await cdp.send('Tracing.end');
    await done;
    const names = new Map();
    for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
    // Top-level tasks only (nested ones are inside them).
    const tasks = threadTasks(events);
    const cpu = new Map([...tasks].map(([k, t]) => [k, t.cpu])), wall = new Map([...tasks].map(([k, t]) => [k, t.wall]));
    const rows = [...cpu.entries()].map(([k, ms]) => [`${names.get(k) || "?"} ${k}`, ms]).filter(([n, ms]) => ms > 20 || /Worker/.test(n)).sort((a, b) => b[1] - a[1]);
    const cells = r.out.reduce((a, x) => a + x.cells, 0);
    const workers = rows.filter(([n]) => /Worker/.test(n)).reduce((a, [, ms]) => a + ms, 0);
    console.log(`thread CPU over ${r.out.length} maps (${cells} cells, coarse passes besides): ` + rows.map(([n, ms]) => `${n} ${ms.toFixed(0)} ms`).join('; '));
    console.log('the same threads\' busy wall time (tasks, not CPU): ' + [...wall.entries()].map(([k, ms]) => [names.get(k) || k, ms])
      .filter(([, ms]) => ms > 20).sort((a, b) => b[1] - a[1]).map(([n, ms]) => `${n} ${ms.toFixed(0)} ms`).join('; '));
    console.log(`workers' CPU per cell: ${(1000 * workers / cells).toFixed(1)} us`);
    // The main thread's CPU by what the browser was doing (nested events
    // are counted in each).
    console.log('main thread CPU by event (ms, count): ' + mainThreadByEvent(events));
  }
  if (problems.length) console.log('problems:', problems);
} finally {
  await close();
  server.close();
}
