// Profiling aid (not a test): CPU profile of the main thread during a kpi drag
// in the four-mode view; prints self time by function and the tracing split
// (script / style / layout / paint). `node tests/e2e/prof-input.mjs [slider] [n]`;
// QUERY="?view=network&net=net-ring" and slider `-` for the network view's first slider;
// PROFDIST=dir serves another build (e.g. one with wasm names kept).
import { serve, launch, ready, DIST } from './lib.mjs';
const id = process.argv[2] || 'kpi';
const N = Number(process.argv[3] || 200);
const server = await serve(process.env.PROFDIST || DIST);
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, close } = await launch(origin, { width: 1280, height: 800 });
try {
  await page.goto(origin + '/' + (process.env.QUERY || '?preset=paper-demo'), { waitUntil: 'load' });
  await ready(page);
  await page.waitForFunction(() => document.body.dataset.worker === 'ready');
  await page.waitForTimeout(1500);
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  await cdp.send('Profiler.start');
  const times = await page.evaluate(({ id, N }) => new Promise((resolve) => {
    const out = []; let k = 0;
    const el = id === '-' ? [...document.querySelectorAll('#net-controls input[type=range]')].find((e) => e.offsetParent !== null) : document.getElementById(id);
    const max = Number(el.max), min = Number(el.min);
    const step = () => {
      if (k >= N) return resolve(out);
      const t0 = performance.now();
      el.value = String(min + (max - min) * (k++ / N));
      el.dispatchEvent(new Event('input', { bubbles: true }));
      out.push(performance.now() - t0);
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }), { id, N });
  const { profile } = await cdp.send('Profiler.stop');
  const s = [...times].sort((a, b) => a - b);
  console.log(`input ms: median ${s[s.length >> 1].toFixed(1)} p95 ${s[Math.ceil(0.95 * s.length) - 1].toFixed(1)}`);
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const self = new Map();
  const dt = profile.timeDeltas;
  profile.samples.forEach((sid, i) => {
    const n = byId.get(sid);
    const name = n.callFrame.functionName || `(${n.callFrame.url.split('/').pop()})`;
    self.set(name, (self.get(name) || 0) + (dt[i] || 0) / 1000);
  });
  const total = [...self.values()].reduce((a, b) => a + b, 0);
  console.log(`total sampled ${total.toFixed(0)} ms`);
  for (const [k, v] of [...self.entries()].sort((a, b) => b[1] - a[1]).slice(0, 45)) console.log(`${v.toFixed(1).padStart(8)} ms  ${(100 * v / total).toFixed(1).padStart(5)} %  ${k.slice(0, 110)}`);
  const attrs = await page.evaluate(() => ({ draw: document.body.dataset.perfDraw, comp: document.body.dataset.perfCompute, sync: document.body.dataset.syncMs }));
  console.log(attrs);
} finally { await close(); server.close(); }
