#!/usr/bin/env bash
# Cross-check of the Rust network model (`hvc eig FILE`) against the
# independent numpy implementation benches/python/network.py (MODEL.md
# section 12).
#
# Usage (from anywhere):
#   bash benches/python/compare_network.sh DIR      # every DIR/*.json (e.g. from random_networks.py)
#   bash benches/python/compare_network.sh FILE...  # the given scenario files
#   bash benches/python/compare_network.sh --single # single-device check: 4 modes x 2 presets,
#                                                   # explicit files and `--preset P --mode M`
# For each scenario runs
#   cargo run -q --release --bin hvc -- eig FILE     (from the repo root)
#   python3 network.py FILE
# matches the two eigenvalue sets one-to-one (minimum-cost assignment on
# |a - b| / max(1, |a|)), prints the largest relative difference per file and
# exits non-zero if any exceeds RTOL (default 1e-6; 1e-9 for --single), if the
# state counts differ, or if either side fails.
#
# Environment: RTOL=1e-6, HVC="cargo run -q --release --bin hvc --" (e.g.
# HVC=target/release/hvc to skip cargo's freshness check), PY (default
# benches/python/.venv/bin/python if it exists, else python3; needs numpy,
# scipy is used for the matching if present).
set -uo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
if [[ -z "${PY:-}" ]]; then
  if [[ -x "$HERE/.venv/bin/python" ]]; then PY="$HERE/.venv/bin/python"; else PY=python3; fi
fi
HVC="${HVC:-cargo run -q --release --bin hvc --}"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1

SINGLE=0
if [[ "${1:-}" == "--single" ]]; then
  SINGLE=1
  shift
fi
if [[ $SINGLE == 1 ]]; then RTOL="${RTOL:-1e-9}"; else RTOL="${RTOL:-1e-6}"; fi

TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

# compare A.json B.json LABEL -> prints one line, returns 1 if over RTOL
compare() {
  "$PY" - "$1" "$2" "$3" "$RTOL" <<'EOF'
import json, sys
import numpy as np
fa, fb, label, rtol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
try:
    ra, rb = json.load(open(fa)), json.load(open(fb))
except Exception as e:
    print(f"FAIL  {label}: unreadable output ({e})")
    sys.exit(1)
a = np.array([complex(x, y) for x, y in ra["eigenvalues"]])
b = np.array([complex(x, y) for x, y in rb["eigenvalues"]])
if len(a) != len(b):
    print(f"FAIL  {label}: {len(a)} eigenvalues (hvc) vs {len(b)} (python)")
    sys.exit(1)
cost = np.abs(a[:, None] - b[None, :]) / np.maximum(1.0, np.abs(a))[:, None]
try:
    from scipy.optimize import linear_sum_assignment
    r, c = linear_sum_assignment(cost)
    worst = float(cost[r, c].max()) if len(a) else 0.0
except ImportError:  # greedy nearest matching
    used, worst = set(), 0.0
    for i in np.argsort(cost.min(axis=1)):
        j = min((j for j in range(len(b)) if j not in used), key=lambda j: cost[i, j])
        used.add(j)
        worst = max(worst, float(cost[i, j]))
ok = worst <= rtol
maxre = max(l.real for l in a) if len(a) else float("nan")
print(f"{'ok  ' if ok else 'FAIL'}  {label}: n={len(a)} max Re={maxre:.6g} "
      f"max rel diff={worst:.3e} (python residual {rb.get('max_residual', float('nan')):.1e})")
sys.exit(0 if ok else 1)
EOF
}

fail=0
count=0
run_case() {  # LABEL, hvc args..., --, python args...
  local label="$1"; shift
  local hargs=() pargs=()
  while [[ "$1" != "--" ]]; do hargs+=("$1"); shift; done
  shift
  pargs=("$@")
  count=$((count + 1))
  local ho="$TMP/hvc.json" po="$TMP/py.json"
  if ! (cd "$ROOT" && $HVC eig "${hargs[@]}") >"$ho" 2>"$TMP/hvc.err"; then
    echo "FAIL  $label: hvc failed: $(head -c 300 "$TMP/hvc.err")"
    fail=1
    return
  fi
  if ! "$PY" "$HERE/network.py" "${pargs[@]}" >"$po" 2>"$TMP/py.err"; then
    echo "FAIL  $label: network.py failed: $(head -c 300 "$TMP/py.err")"
    fail=1
    return
  fi
  compare "$ho" "$po" "$label" || fail=1
}

if [[ $SINGLE == 1 ]]; then
  for preset in paper-demo paper-literal; do
    for mode in GFM GFL HYB_DROOP HYB_PLL; do
      f="$TMP/single-$preset-$mode.json"
      "$PY" "$HERE/network.py" --emit-single "$preset" "$mode" >"$f"
      run_case "$preset $mode (file)" "$f" -- "$f"
      run_case "$preset $mode (--preset)" --preset "$preset" --mode "$mode" -- --preset "$preset" --mode "$mode"
      # a PV operating point and another Zg, same preset values
      g="$TMP/single-$preset-$mode-pv.json"
      "$PY" - "$f" "$g" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
s["op"] = {"P": 0.3, "V": 1.01}
s["Zg"] = 0.3
json.dump(s, open(sys.argv[2], "w"))
EOF
      run_case "$preset $mode (file, P V op, Zg 0.3)" "$g" -- "$g"
    done
  done
else
  files=()
  if [[ $# -eq 0 ]]; then
    echo "usage: $0 DIR | FILE... | --single" >&2
    exit 2
  fi
  for a in "$@"; do
    if [[ -d "$a" ]]; then
      for f in "$a"/*.json; do [[ -e "$f" ]] && files+=("$(cd "$(dirname "$f")" && pwd)/$(basename "$f")"); done
    else
      files+=("$(cd "$(dirname "$a")" && pwd)/$(basename "$a")")
    fi
  done
  for f in "${files[@]}"; do
    run_case "$(basename "$f")" "$f" -- "$f"
  done
fi

if [[ $fail == 0 ]]; then
  echo "all $count cases agree to $RTOL"
else
  echo "DISAGREEMENT or failure (tolerance $RTOL), see FAIL lines above"
fi
exit $fail
