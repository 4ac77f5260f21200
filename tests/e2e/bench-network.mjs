// Browser benchmark of the network view (issue 10's bars), on dist/:
//
//   NET=simplus-4bus node tests/e2e/bench-network.mjs [ROUNDS]
//
// For the preset NET (default net-ring, three devices in service): a slider move of the locus
// parameter to poles and readouts redrawn (`data-net-sync-ms`, the
// synchronous recompute and redraw; the admittances follow in the next
// task, `data-net-bode-ms`), and the 100-point locus recomputed in the
// worker after a model change (`data-loci-ms` of `#net-pole-map`), with the
// longest main-thread task while it runs (PerformanceObserver longtask).
// The slider steps over its own range; the model change switches between
// the preset's locus parameter and the next one of its menu.
import { serve, launch } from './lib.mjs';

const rounds = +(process.argv[2] || 3);
const net = process.env.NET || 'net-ring';
const q = (a, p) => { const s = [...a].sort((x, y) => x - y); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };
// DIST=dir serves another build (a baseline to alternate with).
const server = await serve(process.env.DIST || undefined);
const origin = `http://127.0.0.1:${server.address().port}`;
const out = [];
for (let r = 0; r < rounds; r++) {
  const { page, problems, close } = await launch(origin);
  await page.goto(`${origin}/index.html?view=network&net=${encodeURIComponent(net)}`);
  await page.waitForSelector('body[data-ready="true"]');
  await page.waitForFunction(() => document.getElementById('net-pole-map').dataset.lociState === 'done');
  const res = await page.evaluate(async () => {
    const sleep = (ms) => new Promise((f) => setTimeout(f, ms));
    const sl = document.getElementById('net-value');
    const lo = +sl.min, hi = +sl.max;
    const sync = [], bode = [], bodeParts = [];
    for (let k = 0; k < 60; k++) {
      sl.value = String(lo + (hi - lo) * (0.2 + 0.02 * (k % 30))); sl.dispatchEvent(new Event('input', { bubbles: true }));
      sync.push(+document.body.dataset.netSyncMs);
      await sleep(20);
      bode.push(+document.body.dataset.netBodeMs);
      bodeParts.push(document.body.dataset.netBodeParts || '');
    }
    // A model change (a gain of gfm) makes new loci; watch long tasks.
    const long = [];
    const obs = new PerformanceObserver((l) => l.getEntries().forEach((e) => long.push(e.duration)));
    obs.observe({ type: 'longtask', buffered: false });
    const loci = [];
    const cur = document.getElementById('locus-param').value;
    const other = [...document.getElementById('locus-param').options].map((o) => o.value).find((v) => v !== cur);
    const paths = [cur, other];
    for (let k = 0; k < 5; k++) {
      const d = document.getElementById('net-pole-map').dataset;
      const before = d.lociJob;
      document.getElementById('locus-param').value = paths[(k + 1) % 2];
      document.getElementById('locus-param').dispatchEvent(new Event('change', { bubbles: true }));
      while (d.lociState !== 'done' || d.lociJob === before) await sleep(5);
      loci.push(+d.lociMs);
    }
    obs.disconnect();
    return { bg: document.getElementById("net-pole-map").dataset.bgDraws, sync, bode, loci, long, parts: document.body.dataset.netComputeParts, draw: document.body.dataset.netDrawMs, bodeParts };
  });
  out.push(res);
  // The next task's parts ("compute 3.1 bode 2.0 ..."), median of each.
  const partNames = (res.bodeParts[0] || '').split(' ').filter((_, i) => i % 2 === 0);
  const partMedians = partNames.map((n, i) => `${n} ${q(res.bodeParts.map((p) => +p.split(' ')[2 * i + 1]), 0.5)}`).join(' ');
  console.log(`${net} round ${r + 1}: slider sync median ${q(res.sync, 0.5)} ms, p95 ${q(res.sync, 0.95)} ms; admittances next task median ${q(res.bode, 0.5)} ms (${partMedians});`
    + ` locus in the worker median ${q(res.loci, 0.5)} ms (max ${Math.max(...res.loci)}); longest main-thread task while it ran ${Math.max(0, ...res.long)} ms;`
    + ` bg draws ${res.bg}; last split: ${res.parts}; ${res.draw}; problems ${JSON.stringify(problems)}`);
  await close();
}
const all = (k) => out.flatMap((o) => o[k]);
console.log(`${net} all rounds: slider sync p95 ${q(all('sync'), 0.95)} ms, locus median ${q(all('loci'), 0.5)} ms, longest task ${Math.max(0, ...all('long'))} ms`);
server.close();
