// Helpers of the map cards' hover checks (design.test.mjs,
// network.test.mjs, shot.mjs): hovering a map cell and reading the readout,
// and `hvc map`'s cell at the same values to compare it with.

import { spawnSync } from 'node:child_process';
import assert from 'node:assert/strict';
import { ROOT } from './lib.mjs';

/** Moves the mouse over `#canvas` at fractions (fx, fy) of its plotting
 *  area (fy from the bottom) and returns the readout `#readout` shows once
 *  it is complete: its data attributes and text. */
export async function hoverMap(page, canvas, readout, fx, fy) {
  await page.locator(`#${canvas}`).scrollIntoViewIfNeeded();
  const before = await page.getAttribute(`#${readout}`, 'data-cell');
  const at = await page.evaluate(([id, fx, fy]) => {
    const c = document.getElementById(id);
    const [x0, x1, y0, y1] = c.dataset.frame.split(',').map(Number);
    const k = c.clientWidth / c.width;
    const r = c.getBoundingClientRect();
    return { x: r.left + (x0 + fx * (x1 - x0)) * k, y: r.top + (y1 - fy * (y1 - y0)) * k };
  }, [canvas, fx, fy]);
  await page.mouse.move(at.x, at.y);
  // A computed cell's leader is found once the pointer rests on it
  // (`data-lead` appears then).
  await page.waitForFunction(([id, b]) => {
    const d = document.getElementById(id).dataset;
    return d.cell !== undefined && d.cell !== b && (d.verdict === 'infeasible' || d.verdict === 'pending' || d.lead !== undefined);
  }, [readout, before]);
  return page.evaluate((id) => {
    const r = document.getElementById(id);
    return { ...r.dataset, text: document.getElementById(`${id}-text`).textContent };
  }, readout);
}

/** `hvc map ARGS` (JSON; `HVC_BIN` names a built binary, else `cargo run`). */
export function nativeMap(args) {
  const bin = process.env.HVC_BIN;
  const r = bin
    ? spawnSync(bin, ['map', ...args], { encoding: 'utf8' })
    : spawnSync('cargo', ['run', '--offline', '--quiet', '--bin', 'hvc', '--', 'map', ...args], { cwd: ROOT, encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`native hvc map failed:\n${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** The cell of `hvc map` at `(x, y)` of paths `px`, `py` (a 2 x 2 map
 *  starting there): max Re, its mode's Hz, the leader. */
export function nativeCell(pre, px, x, py, y) {
  const ax = (p, v) => `${p}:${v}:${v + 1e-3 * Math.max(Math.abs(v), 1e-3)}:2`;
  const m = nativeMap([...pre, '--x', ax(px, x), '--y', ax(py, y)]);
  return { maxRe: m.max_re[0][0], hz: m.max_re_hz[0][0], device: m.leading_device[0][0], state: m.leading_state[0][0] };
}

/** A readout agrees with `hvc map`'s cell: max Re and the deciding mode's
 *  frequency to 1e-6, the same leader, the frequency and the verdict in
 *  the sentence. */
export function assertReadoutIsCell(r, cell, what) {
  const close = (a, b) => Math.abs(a - b) <= 1e-6 * (1 + Math.abs(b));
  assert.ok(close(Number(r.maxRe), cell.maxRe), `${what}: max Re ${r.maxRe} vs hvc map ${cell.maxRe}`);
  assert.ok(close(Number(r.hz), cell.hz), `${what}: ${r.hz} Hz vs hvc map ${cell.hz}`);
  assert.equal(r.lead, `${cell.device}|${cell.state}`, what);
  assert.equal(r.verdict, cell.maxRe < 0 ? 'stable' : 'unstable', what);
  const hz = Number(cell.hz.toPrecision(3));
  assert.ok(r.text.includes(`decided by a ${hz} Hz mode (dq frame;`), `${what}: ${r.text}`);
  assert.ok(r.text.includes(` ${r.verdict};`), `${what}: ${r.text}`);
}
