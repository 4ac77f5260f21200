// Profiling aid (not a test): CPU profile of the main thread during a kpi drag
// in the four-mode view; prints self time by function and the tracing split
// (script / style / layout / paint). `node tests/e2e/prof-input.mjs [slider] [n]`;
// QUERY="?view=network&net=net-ring" and slider `-` for the network view's first slider;
// PROFDIST=dir serves another build (e.g. one with wasm names kept);
// JUMPS=1 jumps to random positions (bench.mjs's fixed sequence) instead of
// dragging; it prints the page's own split of the five slowest inputs.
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
  const jumps = !!process.env.JUMPS;
  const times = await page.evaluate(({ id, N, jumps }) => new Promise((resolve) => {
    const out = []; let k = 0;
    let x = 12345;
    const rnd = () => { x = (Math.imul(x, 1664525) + 1013904223) >>> 0; return x / 2 ** 32; };
    window.__slow = [];
    const el = id === '-' ? [...document.querySelectorAll('#net-controls input[type=range]')].find((e) => e.offsetParent !== null) : document.getElementById(id);
    const max = Number(el.max), min = Number(el.min);
    const step = () => {
      if (k >= N) return resolve(out);
      const t0 = performance.now();
      el.value = String(min + (max - min) * (jumps ? rnd() : k / N));
      k++;
      el.dispatchEvent(new Event('input', { bubbles: true }));
      const ms = performance.now() - t0;
      out.push(ms);
      const b = document.body.dataset;
      window.__slow.push({ ms, value: el.value, comp: b.perfCompute || '', draw: b.perfDraw || '' });
      requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }), { id, N, jumps });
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
  const slow = (await page.evaluate(() => window.__slow)).sort((a, b) => b.ms - a.ms).slice(0, 5);
  for (const r of slow) console.log(`  slow: ${r.ms.toFixed(1)} ms at ${r.value}: ${r.comp} | ${r.draw}`);
} finally { await close(); server.close(); }
