#!/usr/bin/env bash
# The cross-engine checklist (tests/e2e/engines/checks.mjs) on
# site/hvc-explorer.html in Chromium, Firefox and WebKit, one after the other
# (the machine has 2 cores); prints each engine's time and fails if any
# engine fails. `scripts/e2e-engines.sh firefox` runs one engine.
# WebKitGTK has no headless mode: its run is under xvfb-run (Xvfb on a free
# display, stopped with the run).
set -euo pipefail
cd "$(dirname "$0")/.."
engines=("${@:-chromium firefox webkit}")
read -r -a engines <<<"${engines[*]}"
failed=()
times=()
for e in "${engines[@]}"; do
  t=$SECONDS
  if [ "$e" = webkit ]; then
    xvfb-run -a node tests/e2e/engines.test.mjs "$e" || failed+=("$e")
  else
    node tests/e2e/engines.test.mjs "$e" || failed+=("$e")
  fi
  times+=("$e $((SECONDS - t)) s")
done
printf '# time per engine: %s\n' "$(IFS=,; echo "${times[*]}" | sed 's/,/, /g')"
if [ ${#failed[@]} -gt 0 ]; then
  echo "the engines checklist failed in: ${failed[*]}" >&2
  exit 1
fi
