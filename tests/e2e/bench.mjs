// Browser benchmark of the built site (not run by scripts/test.sh: tests do
// not time). `node tests/e2e/bench.mjs` after `trunk build --release`;
// `RUNS=1` for a quick look (default 3 runs, each in a fresh browser),
// `LONG=0` skips the long-use run.
//
// Measures, in headless Chromium at 1280x800, DPR 1, paper-demo with all
// four modes (100-point loci, 300-frequency Bode), with performance.now()
// around dispatchEvent (the handler recomputes and redraws every
// synchronous plot before it returns; loci and time-domain runs follow from
// the worker):
//  - zg_drag: 60 moves 0.30 -> 0.89 pu, one per animation frame;
//  - zg_jumps: 200 jumps to random positions across the whole slider
//    (0.01-2 pu, infeasible values beyond the transfer limit included), one
//    per frame; zg_jumps_burst: the same, four per frame;
//  - kpi_drag: the kpi slider dragged from one end to the other (200 moves),
//    kpi_moves: 200 random positions across it, one per frame (a gain: the
//    loci follow from the worker);
//  - every_control: 8 random jumps of every slider of the page, one per frame;
//  - presets: 50 preset changes, one per frame;
//  - worker_busy: 10 gain moves each followed by the worker's loci and
//    time-domain runs; the longest main-thread task meanwhile (Long Tasks
//    API: tasks over 50 ms; and the longest gap of a MessageChannel
//    heartbeat, which sees shorter ones too);
//  - stability_map: six map requests (100x100, GFL over Zg and kp_pll)
//    after an axis-range change (worker otherwise idle) and six after a
//    gain move (the loci job goes first): request -> coarse grid drawn,
//    -> full grid drawn, and the longest main-thread task meanwhile;
//  - long_use: 5000 slider moves (zg drag, zg jumps, kpi, kii, kpv moves)
//    with a preset change every 100: move times of the first and the last
//    500, the main wasm memory (memory.buffer.byteLength) at start, after
//    the first 50 moves and at the end (and the worker's, as it last
//    reported it), DOM nodes and event listeners
//    (CDP, after a forced GC) before and after;
//  - navigation start -> first complete draw, and to the runs done;
//  - the wasm size, raw and gzip;
//  - before and after each run, a fixed CPU loop in node (calibration_ms):
//    how fast the machine was then.

import { serve, launch, ready, DIST } from './lib.mjs';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import os from 'node:os';

const RUNS = Number(process.env.RUNS || 3);
const LONG = process.env.LONG !== '0';

const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.max(0, Math.ceil(p * s.length) - 1))];
  return { n: s.length, median: q(0.5), p95: q(0.95), max: s[s.length - 1] };
};

/** A fixed pseudo-random sequence in [0, 1) (the same every run). */
function rng(seed) {
  let x = seed >>> 0;
  return () => {
    x = (Math.imul(x, 1664525) + 1013904223) >>> 0;
    return x / 2 ** 32;
  };
}

async function oneRun(origin) {
  const { page, problems, close } = await launch(origin, { width: 1280, height: 800 });
  await page.addInitScript(() => {
    addEventListener('TrunkApplicationStarted', (e) => { window.__hvcWasm = e.detail.wasm; });
    window.__longTasks = [];
    try {
      new PerformanceObserver((l) => { for (const e of l.getEntries()) window.__longTasks.push(e.duration); })
        .observe({ type: 'longtask', buffered: true });
    } catch { /* no Long Tasks API */ }
  });
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Performance.enable');
  const domCounts = async () => {
    await cdp.send('HeapProfiler.collectGarbage');
    const { metrics } = await cdp.send('Performance.getMetrics');
    const m = Object.fromEntries(metrics.map((x) => [x.name, x.value]));
    return { nodes: m.Nodes, listeners: m.JSEventListeners };
  };
  try {
    const loads = [];
    for (let k = 0; k < 3; k++) {
      await page.goto(origin + '/?preset=paper-demo', { waitUntil: 'load' });
      await ready(page);
      loads.push(await page.evaluate(() => {
        const nav = performance.getEntriesByType('navigation')[0];
        return { firstDraw: Number(document.body.dataset.readyAt) - nav.startTime, tdDone: Number(document.getElementById('waveforms').dataset.doneAt) - nav.startTime };
      }));
    }
    await page.waitForFunction(() => document.body.dataset.worker === 'ready');
    // `steps`: [id, value] pairs (id "preset" is a <select>); `perFrame`
    // inputs between animation frames. Returns the time of each dispatch.
    const play = (steps, perFrame = 1) => page.evaluate(({ steps, perFrame }) => new Promise((resolve) => {
      const out = [];
      let k = 0;
      const step = () => {
        for (let j = 0; j < perFrame; j++) {
          if (k >= steps.length) return resolve(out);
          const [id, v] = steps[k++];
          const el = document.getElementById(id);
          const t0 = performance.now();
          el.value = String(v);
          el.dispatchEvent(new Event(el.tagName === 'SELECT' ? 'change' : 'input', { bubbles: true }));
          out.push(performance.now() - t0);
        }
        requestAnimationFrame(step);
      };
      requestAnimationFrame(step);
    }), { steps, perFrame });
    const settle = () => ready(page, 60000);
    const r = rng(13);

    // Zg: 0.30 .. 0.89 pu in 60 steps (all four modes feasible and shown).
    const zgs = Array.from({ length: 60 }, (_, i) => ['zg', (0.3 + 0.01 * i).toFixed(3)]);
    await play(zgs.slice(0, 5)); // warm-up
    const zgDrag = stats(await play(zgs));
    const jumps = () => Array.from({ length: 200 }, () => ['zg', (0.01 + 1.99 * r()).toFixed(3)]);
    const zgJumps = stats(await play(jumps()));
    const zgBurst = stats(await play(jumps(), 4));
    await settle();
    // kpi is a log slider (positions 0..1000).
    const kpiDrag = stats(await play(Array.from({ length: 200 }, (_, i) => ['kpi', 5 * i])));
    await settle();
    const kpiMoves = stats(await play(Array.from({ length: 200 }, () => ['kpi', Math.round(1000 * r())])));
    await settle();
    const sliders = await page.evaluate(() => [...document.querySelectorAll('input[type=range]')].map((s) => [s.id, Number(s.min), Number(s.max)]));
    const every = [];
    for (const [id, lo, hi] of sliders) for (let k = 0; k < 8; k++) every.push([id, (lo + (hi - lo) * r()).toPrecision(6)]);
    const everyControl = stats(await play(every));
    await play([['preset', 'paper-demo']]);
    await settle();
    const presetNames = await page.evaluate(() => [...document.querySelectorAll('#preset option')].map((o) => o.value).filter((v) => v !== 'custom'));
    const presets = stats(await play(Array.from({ length: 50 }, (_, k) => ['preset', presetNames[(k + 1) % presetNames.length]])));
    await play([['preset', 'paper-demo']]);
    await settle();

    // The longest main-thread task while the worker computes.
    const busy = await page.evaluate(async () => {
      window.__longTasks.length = 0;
      let last = performance.now(), maxGap = 0, on = true;
      const ch = new MessageChannel();
      ch.port1.onmessage = () => {
        const t = performance.now();
        maxGap = Math.max(maxGap, t - last);
        last = t;
        if (on) ch.port2.postMessage(0);
      };
      ch.port2.postMessage(0);
      const wait = (f) => new Promise((res) => { const iv = setInterval(() => { if (f()) { clearInterval(iv); res(); } }, 5); });
      const pole = document.getElementById('pole-map'), td = document.getElementById('waveforms');
      const times = [];
      for (let k = 0; k < 10; k++) {
        const s = document.getElementById('kpi');
        const t0 = performance.now();
        s.value = String(700 + 7 * k);
        s.dispatchEvent(new Event('input', { bubbles: true }));
        await wait(() => pole.dataset.lociState === 'done');
        const tLoci = performance.now() - t0;
        await wait(() => td.dataset.state === 'done');
        times.push([tLoci, performance.now() - t0]);
      }
      on = false;
      return { longTasks: window.__longTasks.slice(), maxGap, times };
    });
    const workerBusy = {
      long_tasks_over_50ms: busy.longTasks.length,
      longest_task_ms: busy.longTasks.length ? Math.max(...busy.longTasks) : 0,
      heartbeat_max_gap_ms: busy.maxGap,
      input_to_loci_ms: stats(busy.times.map((t) => t[0])),
      input_to_runs_done_ms: stats(busy.times.map((t) => t[1])),
    };

    // The stability map (issue 14): request -> coarse grid drawn -> full
    // grid drawn, with the worker otherwise idle (an axis range changed)
    // and after a gain move (the loci go first); the longest main-thread
    // task meanwhile (Long Tasks API; MessageChannel heartbeat).
    const mapBench = async (how) => page.evaluate(async (how) => {
      const wait = (f) => new Promise((res) => { const iv = setInterval(() => { if (f()) { clearInterval(iv); res(); } }, 2); });
      const m = document.getElementById('stability-map');
      const pole = document.getElementById('pole-map'), td = document.getElementById('waveforms');
      const idle = () => m.dataset.state === 'done' && m.dataset.job === m.dataset.posted
        && pole.dataset.lociState === 'done' && td.dataset.state === 'done';
      await wait(idle);
      window.__longTasks.length = 0;
      let last = performance.now(), maxGap = 0, on = true;
      const ch = new MessageChannel();
      ch.port1.onmessage = () => {
        const t = performance.now();
        maxGap = Math.max(maxGap, t - last);
        last = t;
        if (on) ch.port2.postMessage(0);
      };
      ch.port2.postMessage(0);
      const times = [];
      for (let k = 0; k < 6; k++) {
        const t0 = performance.now();
        if (how === 'axis') {
          const i = document.getElementById('map-y-to');
          i.value = String(0.8 + 0.01 * (k % 2 ? 1 : 2) + 0.001 * k);
          i.dispatchEvent(new Event('change', { bubbles: true }));
        } else {
          const s = document.getElementById('kii-number');
          s.value = String(1200 + 10 * k);
          s.dispatchEvent(new Event('input', { bubbles: true }));
        }
        const id = m.dataset.posted;
        await wait(() => m.dataset.job === id && m.dataset.coarse === 'true');
        const tc = performance.now() - t0;
        await wait(() => m.dataset.job === id && m.dataset.state === 'done');
        times.push([tc, performance.now() - t0, Number(m.dataset.cellsDone)]);
        await wait(idle);
      }
      on = false;
      return { longTasks: window.__longTasks.slice(), maxGap, times };
    }, how);
    const mapStats = (b) => ({
      coarse_visible_ms: stats(b.times.map((t) => t[0])),
      full_ms: stats(b.times.map((t) => t[1])),
      cells: b.times[0][2],
      long_tasks_over_50ms: b.longTasks.length,
      longest_task_ms: b.longTasks.length ? Math.max(...b.longTasks) : 0,
      heartbeat_max_gap_ms: b.maxGap,
    });
    const stabilityMap = { axis_change: mapStats(await mapBench('axis')), after_gain_move: mapStats(await mapBench('gain')) };
    await play([['preset', 'paper-demo']]);
    await settle();

    let longUse = null;
    if (LONG) {
      const mem = () => page.evaluate(() => window.__hvcWasm.memory.buffer.byteLength);
      const wmem = () => page.evaluate(() => Number(document.body.dataset.workerMemory));
      const wmem0 = await wmem();
      const dom0 = await domCounts();
      const mem0 = await mem();
      const steps = [];
      let drag = 0.3;
      for (let k = 0; k < 5000; k++) {
        if (k % 100 === 99) steps.push(['preset', presetNames[(k / 100 | 0) % presetNames.length]]);
        switch (k % 5) {
          case 0: drag = drag >= 0.89 ? 0.3 : drag + 0.01; steps.push(['zg', drag.toFixed(3)]); break;
          case 1: steps.push(['zg', (0.01 + 1.99 * r()).toFixed(3)]); break;
          case 2: steps.push(['kpi', Math.round(1000 * r())]); break;
          case 3: steps.push(['kii', Math.round(1000 * r())]); break;
          default: steps.push(['kpv', Math.round(1000 * r())]); break;
        }
      }
      const first = await play(steps.slice(0, 50));
      const memHigh = await mem();
      const rest = await play(steps.slice(50));
      await play([['preset', 'paper-demo']]);
      await settle();
      const memEnd = await mem();
      const wmemEnd = await wmem();
      const dom1 = await domCounts();
      const all = first.concat(rest);
      const moves = all.filter((_, k) => steps[k][0] !== 'preset');
      const f500 = stats(moves.slice(0, 500)), l500 = stats(moves.slice(-500));
      longUse = {
        moves: moves.length,
        preset_changes: steps.length - moves.length,
        first_500_ms: f500,
        last_500_ms: l500,
        p95_last_over_first: l500.p95 / f500.p95,
        wasm_memory_bytes: { start: mem0, after_50_moves: memHigh, end: memEnd },
        worker_wasm_memory_bytes: { start: wmem0, end: wmemEnd },
        dom: { before: dom0, after: dom1 },
      };
    }
    const info = await page.evaluate(() => ({
      dpr: devicePixelRatio,
      loci: document.getElementById('pole-map').dataset.lociPoints,
      bode: document.getElementById('bode').dataset.points,
      modes: document.querySelectorAll('#readouts-body tr').length,
      worker: document.body.dataset.worker,
      stale_dropped: document.body.dataset.staleDropped,
      jobs_cancelled: document.body.dataset.jobsCancelled,
    }));
    return {
      page: info,
      zg_drag_ms: zgDrag,
      zg_jumps_ms: zgJumps,
      zg_jumps_burst_ms: zgBurst,
      kpi_drag_ms: kpiDrag,
      kpi_moves_ms: kpiMoves,
      every_control_ms: { ...everyControl, sliders: sliders.length },
      preset_change_ms: presets,
      worker_busy: workerBusy,
      stability_map: stabilityMap,
      long_use: longUse,
      load_ms: { first_complete_draw: stats(loads.map((l) => l.firstDraw)), time_domain_done: stats(loads.map((l) => l.tdDone)) },
      problems: problems.filter((p) => !/integrity/.test(p)),
    };
  } finally {
    await close();
  }
}

/** The machine's speed just now: the median time (ms) of a fixed CPU loop
 * in node, five times. This VM's speed varies by half within minutes; a
 * run with a slower calibration is a slower machine, not a slower page. */
function calibrate() {
  const t = [];
  for (let k = 0; k < 5; k++) {
    const t0 = performance.now();
    let x = 0;
    for (let i = 1; i < 5e6; i++) x += Math.sqrt(i) / i;
    if (x < 0) console.log(x);
    t.push(performance.now() - t0);
  }
  return Number(t.sort((a, b) => a - b)[2].toFixed(2));
}

// DIST=dir serves another build (a baseline to alternate with).
const dist = process.env.DIST || DIST;
const server = await serve(dist);
const origin = `http://127.0.0.1:${server.address().port}`;
try {
  const runs = [];
  calibrate(); // its first call warms node's JIT up
  for (let k = 0; k < RUNS; k++) {
    const t0 = Date.now();
    const before = calibrate();
    const run = await oneRun(origin);
    run.calibration_ms = { before, after: calibrate() };
    runs.push(run);
    console.error(`[bench] run ${k + 1} of ${RUNS} in ${((Date.now() - t0) / 1000).toFixed(0)} s, load ${os.loadavg()[0].toFixed(2)}, ` +
      `calibration ${run.calibration_ms.before} -> ${run.calibration_ms.after} ms`);
  }
  const wasm = fs.readdirSync(dist).find((f) => f.endsWith('.wasm'));
  const raw = fs.readFileSync(path.join(dist, wasm));
  const gz = zlib.gzipSync(raw, { level: 9 });
  // One line per figure: median and p95 of each run.
  const pick = (f) => runs.map((r) => { const s = f(r); return s ? `${s.median.toFixed(1)}/${s.p95.toFixed(1)}` : '-'; }).join('  ');
  const summary = {
    'zg drag (median/p95 per run)': pick((r) => r.zg_drag_ms),
    'zg jumps, one per frame': pick((r) => r.zg_jumps_ms),
    'zg jumps, four per frame': pick((r) => r.zg_jumps_burst_ms),
    'kpi drag across the whole range': pick((r) => r.kpi_drag_ms),
    'kpi jumps over the whole range': pick((r) => r.kpi_moves_ms),
    'every slider, random jumps': pick((r) => r.every_control_ms),
    'preset changes': pick((r) => r.preset_change_ms),
    'longest task while the worker computes (long tasks > 50 ms; heartbeat max gap)': runs.map((r) => `${r.worker_busy.long_tasks_over_50ms} (${r.worker_busy.longest_task_ms.toFixed(0)} ms); ${r.worker_busy.heartbeat_max_gap_ms.toFixed(1)} ms`).join('  '),
    'stability map 100x100 after an axis change: coarse visible / full (median/p95 ms)': runs.map((r) => `${r.stability_map.axis_change.coarse_visible_ms.median.toFixed(0)}/${r.stability_map.axis_change.coarse_visible_ms.p95.toFixed(0)} ; ${r.stability_map.axis_change.full_ms.median.toFixed(0)}/${r.stability_map.axis_change.full_ms.p95.toFixed(0)}`).join('  '),
    'stability map after a gain move (loci first): coarse visible / full (median/p95 ms)': runs.map((r) => `${r.stability_map.after_gain_move.coarse_visible_ms.median.toFixed(0)}/${r.stability_map.after_gain_move.coarse_visible_ms.p95.toFixed(0)} ; ${r.stability_map.after_gain_move.full_ms.median.toFixed(0)}/${r.stability_map.after_gain_move.full_ms.p95.toFixed(0)}`).join('  '),
    'longest main-thread task while the map computes (long tasks > 50 ms; heartbeat max gap)': runs.map((r) => ['axis_change', 'after_gain_move'].map((k) => `${r.stability_map[k].long_tasks_over_50ms} (${r.stability_map[k].longest_task_ms.toFixed(0)} ms); ${r.stability_map[k].heartbeat_max_gap_ms.toFixed(1)} ms`).join(' | ')).join('  '),
    'long use: first 500 / last 500 (median/p95)': runs.map((r) => r.long_use ? `${r.long_use.first_500_ms.median.toFixed(1)}/${r.long_use.first_500_ms.p95.toFixed(1)} -> ${r.long_use.last_500_ms.median.toFixed(1)}/${r.long_use.last_500_ms.p95.toFixed(1)}` : '-').join('  '),
    'long use: wasm memory start / after 50 / end (bytes)': runs.map((r) => r.long_use ? Object.values(r.long_use.wasm_memory_bytes).join('/') : '-').join('  '),
    'long use: worker wasm memory start / end (bytes)': runs.map((r) => r.long_use ? Object.values(r.long_use.worker_wasm_memory_bytes).join('/') : '-').join('  '),
    'long use: DOM nodes, listeners before -> after': runs.map((r) => r.long_use ? `${r.long_use.dom.before.nodes},${r.long_use.dom.before.listeners} -> ${r.long_use.dom.after.nodes},${r.long_use.dom.after.listeners}` : '-').join('  '),
  };
  const out = {
    machine: `${os.cpus().length} x ${os.cpus()[0].model}, ${os.platform()} ${os.release()}`,
    summary,
    runs,
    wasm: { file: wasm, raw_bytes: raw.length, gzip_bytes: gz.length },
  };
  console.log(JSON.stringify(out, (k, v) => (typeof v === 'number' ? Math.round(v * 100) / 100 : v), 2));
} finally {
  server.close();
}
