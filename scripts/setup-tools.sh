#!/usr/bin/env bash
# Installs, when missing, every tool the build and the tests need, each pinned.
# Idempotent: a second run checks versions and installs nothing.
# Sources: crates.io (trunk, wasm-bindgen-cli), the npm registry (binaryen's
# wasm-opt, playwright-core, puppeteer-core, selenium-webdriver, axe-core),
# Debian (chromium, chromium-driver, firefox-esr, webkit2gtk-driver, xvfb).
# Nothing else.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD

TRUNK_VERSION=0.21.14
WASM_BINDGEN_VERSION=0.2.130   # must equal the wasm-bindgen pin in Cargo.toml
CARGO_BIN=${CARGO_HOME:-$HOME/.cargo}/bin

log() { printf '[setup] %s\n' "$*" >&2; }

# 1. The wasm32 target.
if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  log "adding rustup target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

# 2. trunk (0.22 needs rustc >= 1.96.1; 0.21.14 builds on 1.95).
if [ "$("$CARGO_BIN/trunk" --version 2>/dev/null || true)" != "trunk $TRUNK_VERSION" ]; then
  log "installing trunk $TRUNK_VERSION from crates.io (about 10 minutes on 2 cores)"
  cargo install --locked trunk --version "$TRUNK_VERSION"
fi

# 3. wasm-bindgen-cli at exactly the crate's version. Its published lock pins
#    webpki-roots 1.0.11, which is gone from the index, so build it from the
#    unpacked crate source with that one entry moved to 1.0.10.
if [ "$("$CARGO_BIN/wasm-bindgen" --version 2>/dev/null || true)" != "wasm-bindgen $WASM_BINDGEN_VERSION" ] \
   || [ ! -x "$CARGO_BIN/wasm-bindgen-test-runner" ]; then
  log "installing wasm-bindgen-cli $WASM_BINDGEN_VERSION from crates.io (about 7 minutes)"
  work=$(mktemp -d)
  mkdir -p "$work/fetch/src"
  cat > "$work/fetch/Cargo.toml" <<TOML
[package]
name = "fetch-wasm-bindgen-cli"
version = "0.0.0"
edition = "2021"
[dependencies]
wasm-bindgen-cli = "=$WASM_BINDGEN_VERSION"
TOML
  echo 'fn main() {}' > "$work/fetch/src/main.rs"
  (cd "$work/fetch" && cargo fetch -q)
  src=$(ls -d "${CARGO_HOME:-$HOME/.cargo}"/registry/src/*/wasm-bindgen-cli-"$WASM_BINDGEN_VERSION" | head -1)
  cp -r "$src" "$work/cli"
  (cd "$work/cli" && { cargo update -q -p webpki-roots --precise 1.0.10 || true; } && cargo install --locked --path . --root "${CARGO_HOME:-$HOME/.cargo}")
  rm -rf "$work"
fi

# 4. npm tools pinned by tools/package-lock.json: wasm-opt (binaryen 132;
#    Debian's binaryen 108 emits wasm that fails at load), playwright-core
#    (drives Debian's chromium), puppeteer-core (Debian's Firefox over
#    WebDriver BiDi), selenium-webdriver (WebKitWebDriver) and axe-core (the
#    accessibility audit). None of them downloads a browser.
if ! (cd tools && npm ls --depth=0 >/dev/null 2>&1) || [ ! -x tools/node_modules/.bin/wasm-opt ]; then
  log "installing npm tools (binaryen, playwright-core, puppeteer-core, selenium-webdriver, axe-core) from the npm registry"
  if [ -f tools/package-lock.json ]; then
    (cd tools && npm ci --no-audit --no-fund --loglevel=error)
  else
    # First run ever: resolve the exact pins of package.json into a lock (commit it).
    (cd tools && npm install --no-audit --no-fund --loglevel=error)
  fi
fi

# 5. chromium and chromium-driver from Debian, installed together so their
#    versions match.
if ! command -v chromium >/dev/null || ! command -v chromedriver >/dev/null; then
  log "installing chromium and chromium-driver from Debian"
  export DEBIAN_FRONTEND=noninteractive
  apt_get() { if [ "$(id -u)" = 0 ]; then apt-get "$@"; else sudo apt-get "$@"; fi; }
  apt_get update -qq
  apt_get install -y -qq --no-install-recommends chromium chromium-driver >/dev/null
fi
cv=$(chromium --version 2>/dev/null | grep -oE '[0-9]+\.[0-9.]+' | head -1)
dv=$(chromedriver --version 2>/dev/null | grep -oE '[0-9]+\.[0-9.]+' | head -1)
if [ "$cv" != "$dv" ]; then
  log "chromium $cv and chromedriver $dv differ: reinstall both from the same Debian source"; exit 1
fi

# 6. Firefox ESR, WebKitGTK's WebDriver (it brings the MiniBrowser) and Xvfb
#    (WebKitGTK has no headless mode) from Debian, at the versions the suite
#    was measured with when Debian still serves them, else Debian's current
#    one (bookworm's security updates replace the older builds).
FIREFOX_VERSION=153.9.0esr-1~deb12u1
WEBKIT_DRIVER_VERSION=2.50.6-1~deb12u2
XVFB_VERSION=2:21.1.7-3+deb12u13
want=()
for pv in "firefox-esr=$FIREFOX_VERSION" "webkit2gtk-driver=$WEBKIT_DRIVER_VERSION" "xvfb=$XVFB_VERSION"; do
  pkg=${pv%%=*}
  if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then want+=("$pv"); fi
done
if [ ${#want[@]} -gt 0 ]; then
  log "installing ${want[*]%%=*} from Debian"
  export DEBIAN_FRONTEND=noninteractive
  apt_get() { if [ "$(id -u)" = 0 ]; then apt-get "$@"; else sudo apt-get "$@"; fi; }
  apt_get update -qq
  if ! apt_get install -y -qq --no-install-recommends "${want[@]}" >/dev/null; then
    log "the pinned versions are gone from Debian's index; installing the current ones"
    apt_get install -y -qq --no-install-recommends "${want[@]%%=*}" >/dev/null
  fi
fi
for tool in firefox-esr WebKitWebDriver xvfb-run; do
  command -v "$tool" >/dev/null || { log "$tool missing after the install"; exit 1; }
done
ffv=$(dpkg-query -W -f='${Version}' firefox-esr)
wkv=$(dpkg-query -W -f='${Version}' webkit2gtk-driver)

# 7. The crates, so that trunk's offline build finds them.
cargo fetch -q
log "tools ready: $("$CARGO_BIN/trunk" --version), $("$CARGO_BIN/wasm-bindgen" --version), wasm-opt $(tools/node_modules/.bin/wasm-opt --version | head -1), chromium $cv, firefox-esr $ffv, webkit2gtk-driver $wkv"
