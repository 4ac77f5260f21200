#!/usr/bin/env bash
# README command 2: install what is missing (pinned), then run every check.
# Any failure fails the whole run (set -e). Everything runs offline after
# setup: cargo --offline, trunk offline, chromium talks to 127.0.0.1 only.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-tools.sh
. scripts/env.sh
export CARGO_NET_OFFLINE=true

WASM=(--target wasm32-unknown-unknown --no-default-features)
t0=$SECONDS
step() { printf '\n==> [%3ss] %s\n' "$((SECONDS - t0))" "$*" >&2; }

step "cargo fmt --check"
cargo fmt --all -- --check

step "no file-level import cycle in src/ (scripts/import-cycles.py, and its self-test)"
python3 scripts/import-cycles.py --self-test
python3 scripts/import-cycles.py

step "cargo clippy, native, all targets, -D warnings"
cargo clippy --all-targets -- -D warnings

# The benches compile to empty programs on wasm32 (criterion is native-only).
step "cargo clippy, wasm32, all targets, -D warnings"
cargo clippy --all-targets "${WASM[@]}" -- -D warnings

# Doc links that point at private or missing items are warnings rustdoc
# prints and nobody reads; they fail here.
step "cargo doc, the library, -D warnings"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --lib

step "cargo test, native"
cargo test --no-fail-fast

step "hvc reproduce --check (REPRODUCTION.md and its figures match the code)"
cargo run -q --bin hvc -- reproduce --check >/dev/null

step "hvc lessons --check (every claim of every built-in lesson holds in the native core)"
cargo run -q --bin hvc -- lessons --check >/dev/null

step "wasm-bindgen-test in headless Chromium"
cargo test "${WASM[@]}" --test web_canvas

step "trunk build --release"
trunk build --release

step "end-to-end test of dist/ in headless Chromium"
node tests/e2e/page.test.mjs

step "end-to-end test of the network view of dist/ in headless Chromium"
node tests/e2e/network.test.mjs

step "end-to-end test of the design aids (ranked parameters, stability map, robust range) in headless Chromium"
node tests/e2e/design.test.mjs

step "end-to-end check of what one input does on the main thread (no forced layout, no select rebuilt) in headless Chromium"
node tests/e2e/input-path.test.mjs

step "end-to-end test of the lesson player (every step of every lesson, its claim checked; keys, URL, presenter, phone) in headless Chromium"
node tests/e2e/lessons.test.mjs

step "end-to-end test of what a lecturer tripped over (pole selection, link, projector and zoom layout) in headless Chromium"
node tests/e2e/lecturer.test.mjs

# site/hvc-explorer.html must be built from these sources (git object ids
# of src/, www/, Cargo.toml, ... recorded in the file); the message says how
# to rebuild it (./scripts/build-site.sh).
step "site/hvc-explorer.html is up to date"
node scripts/site.mjs check

step "end-to-end test of site/hvc-explorer.html from file:// in headless Chromium"
node tests/e2e/site.test.mjs

# The same file in all three engines: one checklist (tests/e2e/engines/
# checks.mjs), one driver adapter per engine (tests/e2e/engines/drivers.mjs,
# where every engine workaround is named): the single file's core checks, a
# smoke of the network view and the design aids, phone and desktop layout
# of both views, axe-core.
step "the single file in Chromium, Firefox ESR and WebKitGTK (scripts/e2e-engines.sh)"
./scripts/e2e-engines.sh

step "all tests passed"
