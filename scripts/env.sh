# Sourced by scripts/serve.sh and scripts/test.sh: puts the pinned tools
# first on PATH. wasm-opt must be binaryen 132 from tools/node_modules
# (Debian's binaryen 108 emits wasm that fails at load).
ROOT=${ROOT:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}
export PATH="$ROOT/tools/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"
export TRUNK_SKIP_VERSION_CHECK=true
export CHROMEDRIVER=${CHROMEDRIVER:-/usr/bin/chromedriver}
# wasm-bindgen-test-runner: which Chromium, and no background network traffic
# (the runner adds headless and no-sandbox itself).
export WASM_BINDGEN_TEST_WEBDRIVER_JSON="$ROOT/tests/webdriver.json"
