#!/usr/bin/env bash
# Builds site/hvc-explorer.html, the whole page in one file that opens from
# file:// with nothing installed: `trunk build --release` into dist/, then
# scripts/site.mjs inlines dist/ into the one file and records the hashes of
# the sources it was built from (scripts/test.sh checks them). Commit
# site/hvc-explorer.html afterwards. Warm (target/ built): 20-40 s.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-tools.sh
. scripts/env.sh
export CARGO_NET_OFFLINE=true
trunk build --release
node scripts/site.mjs build
node scripts/site.mjs check
