// Profiling aid (not a test): the four-mode view's preset changes as bench.mjs
// plays them (every preset in turn, one `change` per animation frame, from
// paper-demo with the worker ready), with a CPU profile of the main thread.
// Prints the change times, the page's own split of each change (medians and
// p95 of every part of `data-perf-compute` and `data-perf-draw`) and self time
// by function. `node tests/e2e/prof-presets.mjs [n]` (default 50 changes);
// PROFDIST=dir serves another build (e.g. one with wasm names kept);
// SETTLE=1 waits for the worker (loci, map, runs) to finish before each
// change, to see what contention with it costs;
// NOPROF=1 plays without the profiler (the sampling slows every change);
// TRACE=1 records a timeline trace instead and prints the change handlers'
// thread (CPU) time, robust to a busy machine, and the browser's own work
// inside them (forced style recalcs and layouts, HTML parsing)
// by event name; WRITES=1 counts the DOM writes in the change handlers by element
// and kind (innerHTML, textContent, attributes, values, canvas text, fonts, images, strokes; with their time);
// with the profiler, CALLERS=name prints where the time under a function came
// from and CALLEES=name what it went to.
import { serve, launch, ready, DIST, threadTasks, mainThreadByEvent } from './lib.mjs';
const N = Number(process.argv[2] || 50);
const server = await serve(process.env.PROFDIST || DIST);
const origin = `http://127.0.0.1:${server.address().port}`;
const { page, close } = await launch(origin, { width: 1280, height: 800 });
const stats = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const q = (p) => s[Math.min(s.length - 1, Math.max(0, Math.ceil(p * s.length) - 1))];
  return `median ${q(0.5).toFixed(2)} p95 ${q(0.95).toFixed(2)} max ${s[s.length - 1].toFixed(2)}`;
};
try {
  if (process.env.WRITES) {
    await page.addInitScript(() => {
      window.__writes = new Map();
      window.__count = false;
      const note = (kind, el, ms) => {
        if (!window.__count) return;
        const key = `${kind} #${el.id || el.parentElement?.id || el.tagName}`;
        const v = window.__writes.get(key) || { n: 0, ms: 0 };
        v.n += 1;
        v.ms += ms;
        window.__writes.set(key, v);
      };
      const wrap = (proto, prop, kind) => {
        const d = Object.getOwnPropertyDescriptor(proto, prop);
        Object.defineProperty(proto, prop, {
          ...d,
          set(v) {
            const t = performance.now();
            d.set.call(this, v);
            note(kind, this, performance.now() - t);
          },
        });
      };
      wrap(Element.prototype, 'innerHTML', 'innerHTML');
      wrap(Node.prototype, 'textContent', 'textContent');
      wrap(HTMLInputElement.prototype, 'value', 'value');
      wrap(HTMLInputElement.prototype, 'checked', 'checked');
      wrap(HTMLSelectElement.prototype, 'value', 'select');
      const C = CanvasRenderingContext2D.prototype;
      for (const f of ['fillText', 'measureText', 'drawImage', 'putImageData', 'stroke', 'fill']) {
        const orig = C[f];
        C[f] = function (...a) {
          const t = performance.now();
          const r = orig.apply(this, a);
          note(f, this.canvas, performance.now() - t);
          return r;
        };
      }
      wrap(C, 'font', 'font');
      const sa = Element.prototype.setAttribute;
      Element.prototype.setAttribute = function (n, v) {
        const t = performance.now();
        sa.call(this, n, v);
        note(`attr ${n}`, this, performance.now() - t);
      };
    });
  }
  await page.goto(origin + '/?preset=paper-demo', { waitUntil: 'load' });
  await ready(page);
  await page.waitForFunction(() => document.body.dataset.worker === 'ready');
  await page.waitForTimeout(1500);
  const cdp = await page.context().newCDPSession(page);
  const trace = !!process.env.TRACE;
  const prof = !process.env.NOPROF && !trace;
  const events = [];
  if (trace) {
    cdp.on('Tracing.dataCollected', (d) => events.push(...d.value));
    await cdp.send('Tracing.start', { categories: 'toplevel,devtools.timeline,disabled-by-default-devtools.timeline,__metadata,v8.execute,blink,cc', transferMode: 'ReportEvents' });
  }
  if (prof) {
    await cdp.send('Profiler.enable');
    await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
    await cdp.send('Profiler.start');
  }
  const settle = !!process.env.SETTLE;
  const runs = await page.evaluate(({ N, settle }) => new Promise((resolve) => {
    const idle = () => document.getElementById('pole-map').dataset.lociState === 'done'
      && document.getElementById('waveforms').dataset.state === 'done'
      && document.getElementById('stability-map').dataset.state !== 'pending'
      && document.getElementById('stability-map').dataset.state !== 'running';
    const sel = document.getElementById('preset');
    const names = [...sel.options].map((o) => o.value).filter((v) => v !== 'custom');
    const out = [];
    let k = 0;
    const step = () => {
      if (k >= N) return resolve(out);
      const t0 = performance.now();
      sel.value = names[(++k) % names.length];
      window.__count = true;
      sel.dispatchEvent(new Event('change', { bubbles: true }));
      window.__count = false;
      const ms = performance.now() - t0;
      const b = document.body.dataset;
      out.push({ ms, preset: sel.value, comp: b.perfCompute || '', draw: b.perfDraw || '' });
      if (!settle) return requestAnimationFrame(step);
      const t1 = performance.now();
      const wait = () => (idle() || performance.now() - t1 > 10000 ? requestAnimationFrame(step) : setTimeout(wait, 20));
      setTimeout(wait, 200);
    };
    requestAnimationFrame(step);
  }), { N, settle });
  console.log(`change ms: ${stats(runs.map((r) => r.ms))}`);
  // Each split part: "name value name value ...".
  const parts = new Map();
  for (const r of runs) {
    for (const s of [r.comp, r.draw]) {
      const w = s.split(' ');
      for (let i = 0; i + 1 < w.length; i += 2) {
        if (!parts.has(w[i])) parts.set(w[i], []);
        parts.get(w[i]).push(Number(w[i + 1]));
      }
    }
  }
  // What the split does not name: the handler outside the recompute and
  // redraw (the preset read, the deferred run's scheduling, the split's own
  // writes).
  parts.set('(other)', runs.map((r) => r.ms - [r.comp, r.draw].flatMap((s) => s.split(' ').filter((_, i) => i % 2)).reduce((a, b) => a + Number(b), 0)));
  parts.set('(sum)', runs.map((r) => [r.comp, r.draw].flatMap((s) => s.split(' ').filter((_, i) => i % 2)).reduce((a, b) => a + Number(b), 0)));
  for (const [k, v] of parts) console.log(`  ${k.padEnd(10)} ${stats(v)}`);
  const slow = [...runs].sort((a, b) => b.ms - a.ms).slice(0, 5);
  for (const r of slow) console.log(`  slow: ${r.ms.toFixed(1)} ms ${r.preset}: ${r.comp} | ${r.draw}`);
  if (process.env.WRITES) {
    const w = await page.evaluate(() => [...window.__writes.entries()]);
    const kinds = new Map();
    for (const [k, v] of w) {
      const kind = k.split(' #')[0];
      const t = kinds.get(kind) || { n: 0, ms: 0 };
      t.n += v.n;
      t.ms += v.ms;
      kinds.set(kind, t);
    }
    console.log(`by kind, per change (count, ms), of ${N} changes:`);
    for (const [k, v] of [...kinds.entries()].sort((a, b) => b[1].ms - a[1].ms)) {
      console.log(`${(v.n / N).toFixed(1).padStart(7)} ${(v.ms / N).toFixed(3).padStart(8)} ms  ${k}`);
    }
    console.log(`DOM writes per change (count, ms), of ${N} changes:`);
    for (const [k, v] of w.sort((a, b) => b[1].ms - a[1].ms || b[1].n - a[1].n).slice(0, 60)) {
      console.log(`${(v.n / N).toFixed(1).padStart(7)} ${(v.ms / N).toFixed(3).padStart(8)} ms  ${k}`);
    }
  }
  if (trace) {
    const done = new Promise((res) => cdp.once('Tracing.tracingComplete', res));
    await cdp.send('Tracing.end');
    await done;
    // The change handlers' intervals, then what the browser did inside them.
    const within = events.filter((e) => e.name === 'EventDispatch' && e.args?.data?.type === 'change' && e.dur);
    const tid = within[0]?.tid;
    const spans = within.map((e) => [e.ts, e.ts + e.dur]);
    const inside = (e) => spans.some(([a, b]) => e.ts >= a && e.ts < b);
    const byName = new Map();
    for (const e of events) {
      if (e.tid !== tid || e.ph !== 'X' || !e.dur || e.name === 'EventDispatch' || !inside(e)) continue;
      const v = byName.get(e.name) || { ms: 0, n: 0, cpu: 0 };
      v.ms += e.dur / 1000;
      v.cpu += (e.tdur ?? e.dur) / 1000;
      v.n += 1;
      byName.set(e.name, v);
    }
    const handlers = spans.reduce((a, [x, y]) => a + (y - x) / 1000, 0);
    // Thread time (`tdur`): what the handler ran on the CPU, without the time
    // it waited for one (the machine's other work, the worker).
    const cpu = within.filter((e) => e.tdur !== undefined).map((e) => e.tdur / 1000);
    if (cpu.length) console.log(`change handlers' thread time ms: ${stats(cpu)}; wall: ${stats(within.map((e) => e.dur / 1000))}`);
    console.log(`${within.length} change handlers, ${handlers.toFixed(0)} ms; inside them (ms, count; nested events counted in each):`);
    for (const [k, v] of [...byName.entries()].sort((a, b) => b[1].ms - a[1].ms).slice(0, 25)) {
      console.log(`${v.ms.toFixed(1).padStart(8)} ms (CPU ${v.cpu.toFixed(1).padStart(6)}) ${String(v.n).padStart(6)}  ${k}`);
    }
    // The slowest handlers: their wall and CPU time and the browser's
    // events over 1 ms inside them.
    for (const h of [...within].sort((a, b) => b.dur - a.dur).slice(0, 5)) {
      const inner = events.filter((e) => e.tid === tid && e.ph === 'X' && e.dur > 1000 && e !== h && e.ts >= h.ts && e.ts < h.ts + h.dur);
      console.log(`  slow handler ${(h.dur / 1000).toFixed(1)} ms (CPU ${((h.tdur ?? 0) / 1000).toFixed(1)}): ` +
        inner.map((e) => `${e.name} ${(e.dur / 1000).toFixed(1)}/${((e.tdur ?? e.dur) / 1000).toFixed(1)}`).join(', '));
    }
    // Every thread's CPU over the changes (its top-level tasks' thread
    // time): what the page competes with for the machine's cores.
    const names = new Map();
    for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
    const t0 = spans[0]?.[0] ?? 0, t1 = spans[spans.length - 1]?.[1] ?? 0;
    const threadCpu = new Map([...threadTasks(events, t0, t1)].map(([k, t]) => [`${t.name} ${k}`, t.cpu]));
    // The main thread's CPU over the changes by what it was doing (nested
    // events count in each): the handlers, and what runs between them.
    console.log('main thread CPU by event over the changes (ms, count): ' + mainThreadByEvent(events, 16, t0, t1));
    console.log(`threads' CPU over the ${((t1 - t0) / 1000).toFixed(0)} ms of changes: ` + [...threadCpu.entries()].filter(([, ms]) => ms > 5).sort((a, b) => b[1] - a[1]).map(([k, ms]) => `${k} ${ms.toFixed(0)}`).join('; '));
    // Where the forced style recalcs and layouts came from: the JS frames
    // the trace records with them (the wasm function that read layout).
    const forced = new Map();
    for (const e of events) {
      if (e.tid !== tid || !['UpdateLayoutTree', 'Layout'].includes(e.name) || !inside(e)) continue;
      const st = e.args?.beginData?.stackTrace || e.args?.data?.stackTrace;
      const where = st ? st.slice(0, 3).map((f) => f.functionName || '?').join(' < ') : '(no stack)';
      const k = `${e.name}: ${where}`;
      const v = forced.get(k) || { ms: 0, n: 0 };
      v.ms += (e.dur || 0) / 1000;
      v.n += 1;
      forced.set(k, v);
    }
    if (forced.size) console.log('forced style and layout, by the JS that asked:');
    for (const [k, v] of [...forced.entries()].sort((a, b) => b[1].ms - a[1].ms).slice(0, 12)) {
      console.log(`${v.ms.toFixed(1).padStart(8)} ms ${String(v.n).padStart(6)}  ${k.slice(0, 200)}`);
    }
  }
  if (prof) {
    const { profile } = await cdp.send('Profiler.stop');
    // Only the samples inside the change handlers (under `step`, the frame
    // callback above): self time by function, and total (inclusive) time.
    const byId = new Map(profile.nodes.map((n) => [n.id, n]));
    const parent = new Map();
    for (const n of profile.nodes) for (const c of n.children || []) parent.set(c, n.id);
    const nameOf = (n) => n.callFrame.functionName || `(${n.callFrame.url.split('/').pop()})`;
    const self = new Map();
    const incl = new Map();
    const dt = profile.timeDeltas;
    let total = 0;
    let all = 0;
    profile.samples.forEach((sid, i) => {
      const ms = (dt[i + 1] || 0) / 1000;
      all += ms;
      const chain = [];
      for (let id = sid; id !== undefined; id = parent.get(id)) chain.push(nameOf(byId.get(id)));
      if (!chain.includes('step')) return;
      total += ms;
      self.set(chain[0], (self.get(chain[0]) || 0) + ms);
      for (const f of new Set(chain)) incl.set(f, (incl.get(f) || 0) + ms);
    });
    console.log(`sampled ${all.toFixed(0)} ms, ${total.toFixed(0)} ms of it in the change handlers; self time:`);
    const top = (m, n) => {
      for (const [k, v] of [...m.entries()].sort((a, b) => b[1] - a[1]).slice(0, n)) {
        console.log(`${v.toFixed(1).padStart(8)} ms  ${(100 * v / total).toFixed(1).padStart(5)} %  ${k.slice(0, 110)}`);
      }
    };
    top(self, 40);
    console.log('total time:');
    top(incl, 60);
    // CALLERS=name: where the time under `name` came from (the nearest
    // caller of the crate's own, hvc::).
    const target = process.env.CALLERS;
    if (target) {
      const from = new Map();
      profile.samples.forEach((sid, i) => {
        const ms = (dt[i + 1] || 0) / 1000;
        const chain = [];
        for (let id = sid; id !== undefined; id = parent.get(id)) chain.push(nameOf(byId.get(id)));
        const at = chain.findIndex((f) => f.includes(target));
        if (at < 0 || !chain.includes('step')) return;
        const caller = chain.slice(at + 1).find((f) => f.startsWith('hvc::') && !f.includes('web_sys')) || '?';
        from.set(caller, (from.get(caller) || 0) + ms);
      });
      console.log(`callers of ${target}:`);
      top(from, 25);
    }
    // CALLEES=name: the time under `name` by the function it called.
    const under = process.env.CALLEES;
    if (under) {
      const to = new Map();
      profile.samples.forEach((sid, i) => {
        const ms = (dt[i + 1] || 0) / 1000;
        const chain = [];
        for (let id = sid; id !== undefined; id = parent.get(id)) chain.push(nameOf(byId.get(id)));
        const at = chain.findIndex((f) => f.includes(under));
        if (at < 0 || !chain.includes('step')) return;
        const callee = at === 0 ? '(self)' : chain[at - 1];
        to.set(callee, (to.get(callee) || 0) + ms);
      });
      console.log(`under ${under}:`);
      top(to, 25);
    }
  }
} finally {
  await close();
  server.close();
}
