#!/usr/bin/env bash
# README command 1: install what is missing (pinned), build the site in
# release mode and serve it on 127.0.0.1 (rebuilding on change).
#   PORT=8080 by default.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/setup-tools.sh
. scripts/env.sh
PORT=${PORT:-8080}
echo "[serve] building, then serving at http://127.0.0.1:$PORT/  (Ctrl-C stops)" >&2
exec trunk serve --release --address 127.0.0.1 --port "$PORT" --open=false --disable-address-lookup
