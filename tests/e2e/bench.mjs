// Browser benchmark of the built site (not run by scripts/test.sh: tests do
// not time). `node tests/e2e/bench.mjs` after `trunk build --release`.
//
// Measures, in headless Chromium with performance.now():
//  - slider input -> every synchronous plot redrawn (pole map with four
//    modes' 100-point loci, participation bars, 300-frequency Bode,
//    readouts), over 60 moves of #zg: median and p95. The `input` handler
//    runs the whole recompute and redraw synchronously, so the time around
//    dispatchEvent is the time to the last canvas call;
//  - the same for 60 moves of #kpi (a gain: loci and critical values are
//    recomputed too);
//  - navigation start -> first complete draw (body data-ready), and to the
//    time-domain runs done;
//  - the wasm size, raw and gzip.

import { serve, launch, ready, DIST } from './lib.mjs';
import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import os from 'node:os';

const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.ceil(p * s.length) - 1)];
  return { n: s.length, median: q(0.5), p95: q(0.95), max: s[s.length - 1] };
};

const server = await serve(DIST);
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, problems, close } = await launch(origin, { width: 1280, height: 800 });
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
  // One move per animation frame, as a drag delivers them: the browser
  // paints between moves, so each move pays for its own drawing only.
  const move = (id, values) => page.evaluate(({ id, values }) => new Promise((resolve) => {
    const s = document.getElementById(id);
    const out = [];
    let k = 0;
    const step = () => {
      if (k >= values.length) return resolve(out);
      const t0 = performance.now();
      s.value = String(values[k++]);
      s.dispatchEvent(new Event('input', { bubbles: true }));
      out.push(performance.now() - t0);
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }), { id, values });
  // Zg: 0.30 .. 0.89 pu in 60 steps (all four modes feasible and shown).
  const zgs = Array.from({ length: 60 }, (_, i) => (0.3 + 0.01 * i).toFixed(3));
  await move('zg', zgs.slice(0, 5)); // warm-up
  const zg = stats(await move('zg', zgs));
  // kpi is a log slider (positions 0..1000): 60 positions around 12 V/A.
  const kpis = Array.from({ length: 60 }, (_, i) => 740 + i);
  const kpi = stats(await move('kpi', kpis));
  const info = await page.evaluate(() => ({
    dpr: devicePixelRatio,
    loci: document.getElementById('pole-map').dataset.lociPoints,
    bode: document.getElementById('bode').dataset.points,
    modes: document.querySelectorAll('#readouts-body tr').length,
  }));
  const wasm = fs.readdirSync(DIST).find((f) => f.endsWith('.wasm'));
  const raw = fs.readFileSync(path.join(DIST, wasm));
  const gz = zlib.gzipSync(raw, { level: 9 });
  const r = {
    machine: `${os.cpus().length} x ${os.cpus()[0].model}, ${os.platform()} ${os.release()}`,
    page: info,
    zg_move_ms: zg,
    kpi_move_ms: kpi,
    load_ms: { first_complete_draw: stats(loads.map((l) => l.firstDraw)), time_domain_done: stats(loads.map((l) => l.tdDone)) },
    wasm: { file: wasm, raw_bytes: raw.length, gzip_bytes: gz.length },
    problems,
  };
  console.log(JSON.stringify(r, (k, v) => (typeof v === 'number' ? Math.round(v * 100) / 100 : v), 2));
} finally {
  await close();
  server.close();
}
