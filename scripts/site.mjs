// The single-file site: site/hvc-explorer.html, the whole page in one HTML
// file that opens from file:// (double-click) with nothing installed.
//
//   node scripts/site.mjs build   inline dist/ (after `trunk build --release`)
//                                 into site/hvc-explorer.html
//   node scripts/site.mjs check   exit 1, with a sentence saying how to
//                                 rebuild, if the file is stale
//   node scripts/site.mjs hashes  print the source hashes of this checkout
//
// `./scripts/build-site.sh` runs `trunk build --release` and then `build`.
//
// What goes in: Trunk's dist/index.html with the stylesheet as a <style>,
// the favicon as a data: URL, the wasm-bindgen JS glue as an inline
// <script type="module" data-hvc-glue> (between //@hvc-glue-begin and
// //@hvc-glue-end: the page's Web Worker is made from the same text), and
// the .wasm gzip-compressed and base64-encoded in that script, unpacked with
// DecompressionStream and handed to the glue's init as bytes (the worker
// gets the compiled module from the page). Nothing is fetched: Chromium blocks module scripts
// and fetch() from file:// pages, and the file works the same when served.
//
// Freshness: the file records the git object ids of the sources it was
// built from (SOURCES below): the tree ids of src/ and www/ and the blob ids
// of the files, as git would store the working tree now (staged or not,
// untracked files included, .gitignore respected). On a clean checkout they
// equal `git rev-parse HEAD:src` etc., so a fresh CI clone checks the
// committed tree. They are computed through a throw-away copy of the index
// (GIT_INDEX_FILE), so the real index is never touched.

import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const DIST = path.join(ROOT, 'dist');
const OUT = path.join(ROOT, 'site', 'hvc-explorer.html');
const REBUILD = './scripts/build-site.sh';
/** What the page is built from. */
export const SOURCES = ['src', 'www', 'Cargo.toml', 'Cargo.lock', 'Trunk.toml', 'scripts/site.mjs'];

function fail(msg) {
  console.error(`[site] ${msg}`);
  process.exit(1);
}

function git(args, env = {}) {
  return execFileSync('git', args, { cwd: ROOT, env: { ...process.env, ...env }, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] }).trim();
}

function inGit() {
  try { return git(['rev-parse', '--is-inside-work-tree']) === 'true'; } catch { return false; }
}

/** Git object ids of SOURCES as they are in the working tree now. */
export function sourceHashes() {
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'hvc-site-index-'));
  try {
    const index = path.join(tmp, 'index');
    const real = path.resolve(ROOT, git(['rev-parse', '--git-path', 'index']));
    if (fs.existsSync(real)) fs.copyFileSync(real, index); // keeps git's stat cache: fast
    const env = { GIT_INDEX_FILE: index };
    git(['add', '--all', '--', ...SOURCES], env);
    const tree = git(['write-tree'], env);
    return Object.fromEntries(SOURCES.map((p) => [p, git(['rev-parse', `${tree}:${p}`])]));
  } finally {
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

/** The hashes recorded in the built file, or null. */
function recordedHashes(html) {
  const m = html.match(/<script type="application\/json" id="hvc-build">([\s\S]*?)<\/script>/);
  if (!m) return null;
  try { return JSON.parse(m[1]).sources; } catch { return null; }
}

function build() {
  const t0 = Date.now();
  const indexPath = path.join(DIST, 'index.html');
  if (!fs.existsSync(indexPath)) fail(`${path.relative(ROOT, indexPath)} is missing: run \`trunk build --release\` first (or ${REBUILD}).`);
  if (fs.existsSync(path.join(DIST, 'snippets'))) fail('dist/snippets/ exists (wasm-bindgen inline JS): the inliner does not handle it yet.');
  let html = fs.readFileSync(indexPath, 'utf8');
  const read = (href) => {
    const rel = decodeURIComponent(href.replace(/^(\.\/|\/)/, '').replace(/[?#].*$/, ''));
    const file = path.join(DIST, rel);
    if (!file.startsWith(DIST + path.sep) || !fs.existsSync(file)) fail(`dist/index.html refers to ${href}, which is not in dist/.`);
    return fs.readFileSync(file);
  };
  const attr = (tag, name) => (tag.match(new RegExp(`\\s${name}\\s*=\\s*"([^"]*)"`, 'i')) || tag.match(new RegExp(`\\s${name}\\s*=\\s*'([^']*)'`, 'i')) || [])[1];

  // <link> tags: preloads go, the stylesheet and the icon come inline.
  let css = 0, icon = 0;
  html = html.replace(/<link\b[^>]*>/gi, (tag) => {
    const rel = (attr(tag, 'rel') || '').toLowerCase();
    const href = attr(tag, 'href');
    if (rel === 'modulepreload' || rel === 'preload') return '';
    if (rel === 'stylesheet') {
      css++;
      const text = read(href).toString('utf8');
      if (/<\/style/i.test(text)) fail(`${href} contains "</style": cannot inline it.`);
      if (/url\(\s*['"]?(?!data:)/i.test(text)) fail(`${href} refers to another file with url(...): inline it first.`);
      return `<style>\n${text.trim()}\n</style>`;
    }
    if (rel.split(/\s+/).includes('icon')) {
      icon++;
      const type = href.endsWith('.svg') ? 'image/svg+xml' : href.endsWith('.png') ? 'image/png' : 'image/x-icon';
      return `<link rel="icon" type="${type}" href="data:${type};base64,${read(href).toString('base64')}">`;
    }
    if (href && !/^(data:|https?:|#)/.test(href)) fail(`unexpected <link rel="${rel}" href="${href}"> in dist/index.html.`);
    return tag;
  });
  if (css !== 1) fail(`expected one stylesheet in dist/index.html, found ${css}.`);
  if (icon !== 1) fail(`expected one icon in dist/index.html, found ${icon}.`);

  // Trunk's loader (`import init ... from '/x.js'; await init({module_or_path: '/x_bg.wasm'})`).
  let loaders = 0;
  let glueName = '', wasmName = '';
  html = html.replace(/<script\b([^>]*)>([\s\S]*?)<\/script>/gi, (whole, attrs, body) => {
    if (/\ssrc\s*=/.test(attrs)) fail(`unexpected external script in dist/index.html: ${whole.slice(0, 120)}`);
    const imp = body.match(/from\s+['"]([^'"]+\.js)['"]/);
    if (!imp) return whole;
    const wasm = body.match(/['"]([^'"]+_bg\.wasm)['"]/);
    if (!wasm) fail('the loader script in dist/index.html names no _bg.wasm.');
    loaders++;
    glueName = imp[1];
    wasmName = wasm[1];
    return '@@LOADER@@';
  });
  if (loaders !== 1) fail(`expected one wasm loader script in dist/index.html, found ${loaders}.`);

  let glue = read(glueName).toString('utf8');
  if (/^\s*import\s/m.test(glue)) fail(`${glueName} imports other modules (snippets?): the inliner does not handle that.`);
  // The init function: `export { initSync, __wbg_init as default };` (or `export default __wbg_init;`).
  const def = glue.match(/^export\s*\{[^}]*?\b(\w+)\s+as\s+default\b[^}]*\}/m) || glue.match(/^export default (\w+);?\s*$/m);
  if (!def) fail(`${glueName} exports no default init function (wasm-bindgen --target web glue expected).`);
  if (/<\/script/i.test(glue)) glue = glue.replace(/<\/script/gi, '<\\/script');
  const wasmBytes = read(wasmName);
  const gz = zlib.gzipSync(wasmBytes, { level: 9 });
  const b64 = gz.toString('base64');

  const sources = sourceHashes();
  // No commit id or date: the same sources give the same file, so a rebuild
  // with nothing changed leaves git clean.
  const meta = { built_by: REBUILD, sources, wasm_bytes: wasmBytes.length, wasm_gzip_bytes: gz.length };

  // The page's Web Worker runs the same glue: the page reads it from this
  // script between the two markers (src/web/app/offload.rs), so it is in the
  // file once and nothing is fetched.
  if (/^\/\/@hvc-glue-(begin|end)/m.test(glue)) fail(`${glueName} contains the glue markers.`);
  const loader = `<script type="module" data-hvc-glue>
// ---- wasm-bindgen glue (${path.basename(glueName)}), inlined by scripts/site.mjs ----
//@hvc-glue-begin
${glue.trim()}
//@hvc-glue-end
// ---- start: the wasm (${wasmBytes.length} bytes, gzip + base64 below) from this file, no fetch ----
const HVC_WASM_GZ = "${b64}";
(async () => {
  try {
    if (typeof DecompressionStream !== 'function') {
      throw new Error('this browser has no DecompressionStream (Chromium 80+, Firefox 113+, Safari 16.4+ do)');
    }
    const gz = Uint8Array.from(atob(HVC_WASM_GZ), (c) => c.charCodeAt(0));
    const stream = new Blob([gz]).stream().pipeThrough(new DecompressionStream('gzip'));
    const bytes = await new Response(stream).arrayBuffer();
    await ${def[1]}({ module_or_path: bytes });
  } catch (e) {
    const box = document.getElementById('url-error');
    if (box) {
      box.textContent = 'The explorer could not start: ' + (e && e.message ? e.message : e) + '.';
      box.hidden = false;
    }
    throw e;
  }
})();
</script>`;
  const stamp = `<script type="application/json" id="hvc-build">${JSON.stringify(meta)}</script>`;
  html = html.replace('@@LOADER@@', () => loader);
  html = html.replace(/<\/head>/i, () => `${stamp}\n</head>`);
  const banner = `<!--
  HVC explorer, the whole page in one file: open it in a browser (file:// works).
  Generated by ${REBUILD} from \`trunk build --release\`; do not edit by hand.
  Built from (git object ids; \`node scripts/site.mjs check\` compares them):
${SOURCES.map((p) => `    ${p.padEnd(17)} ${sources[p]}`).join('\n')}
-->`;
  html = html.replace(/^(\s*<!doctype html>)/i, (d) => `${d}\n${banner}`);
  if (!html.includes(banner)) fail('dist/index.html does not start with <!doctype html>.');

  // Nothing may point at dist/ any more.
  const left = html.replace(/<script type="module" data-hvc-glue>[\s\S]*?<\/script>/, '').match(/\s(?:href|src)\s*=\s*["'](?!data:|#|\?|https?:)[^"']+["']/gi);
  if (left) fail(`references to other files left in the page: ${left.join(', ')}`);

  fs.mkdirSync(path.dirname(OUT), { recursive: true });
  const tmp = `${OUT}.tmp-${process.pid}`;
  fs.writeFileSync(tmp, html);
  fs.renameSync(tmp, OUT);
  const kb = (n) => `${(n / 1024).toFixed(0)} KiB`;
  console.error(`[site] wrote ${path.relative(ROOT, OUT)}: ${kb(html.length)} (wasm ${kb(wasmBytes.length)}, gzip ${kb(gz.length)}) in ${Date.now() - t0} ms`);
}

function check() {
  const rel = path.relative(ROOT, OUT);
  if (!fs.existsSync(OUT)) fail(`${rel} is missing. Build it with ${REBUILD} and commit it.`);
  if (!inGit()) {
    console.error(`[site] not a git checkout: cannot tell whether ${rel} is up to date (skipped).`);
    return;
  }
  const recorded = recordedHashes(fs.readFileSync(OUT, 'utf8'));
  if (!recorded) fail(`${rel} records no source hashes (not made by ${REBUILD}?). Rebuild it with ${REBUILD} and commit it.`);
  const now = sourceHashes();
  const stale = SOURCES.filter((p) => recorded[p] !== now[p]);
  if (stale.length) {
    const what = stale.length > 1 ? `${stale.slice(0, -1).join(', ')} and ${stale[stale.length - 1]}` : stale[0];
    fail(`${rel} is out of date: ${what} changed since it was built. Rebuild it with ${REBUILD} and commit ${rel}.`);
  }
  console.error(`[site] ${rel} is up to date (same ${SOURCES.join(', ')} as this checkout).`);
}

const cmd = process.argv[2];
if (cmd === 'build') build();
else if (cmd === 'check') check();
else if (cmd === 'hashes') console.log(JSON.stringify(sourceHashes(), null, 2));
else fail('usage: node scripts/site.mjs build | check | hashes');
