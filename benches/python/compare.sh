#!/usr/bin/env bash
# Side-by-side speed of `hvc sweep` (Rust) and benches/python/sweep.py (the
# numpy/LAPACK benchmark reference) on the same machine, for issue 3:
# "a sweep point in under 15 us natively, at least 10x faster than the same
# sweep in Python with numpy/scipy, measured whole-process side by side".
#
# Measures, per mode:
#   * whole-process wall time (hyperfine, or a repeated-timing loop if
#     hyperfine is missing) of
#       hvc sweep --preset P --mode M --zg A:B:N
#       python sweep.py --preset P --mode M --n N            (per-point loop)
#       python sweep.py --preset P --mode M --n N --batch    (all points at once)
#   * Python's in-process sweep time per point (time.perf_counter around the
#     loop, imports and JSON output excluded), median of RUNS runs.
# Note `hvc sweep` does more than the Python script: besides the N points it
# runs the critical-Zg scan (max(N, 200) points, stopping at the first
# stability change) and bisection, and tracks branches; so the whole-process
# ratio is conservative for Rust. Python runs with OPENBLAS_NUM_THREADS=1
# (Rust is single-threaded; threads only add noise on 3x3..15x15 matrices).
#
# Usage, from anywhere (best on an idle machine; check `uptime` first):
#   bash benches/python/compare.sh
# Environment knobs: N=400 RUNS=20 WARMUP=3 PRESET=paper-demo
#   MODES="GFM GFL HYB_DROOP HYB_PLL" CHECK=1 (eigenvalue agreement first)
#   CRITERION=1 (also run the native in-process criterion bench
#   `cargo bench --bench eigen -- 'point/|sweep400/'`; 0 to skip)
set -euo pipefail

HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
N="${N:-400}"
RUNS="${RUNS:-20}"
WARMUP="${WARMUP:-3}"
PRESET="${PRESET:-paper-demo}"
MODES="${MODES:-GFM GFL HYB_DROOP HYB_PLL}"
CHECK="${CHECK:-1}"
CRITERION="${CRITERION:-1}"
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1

cd "$ROOT"
PY="$HERE/.venv/bin/python"
if [ ! -x "$PY" ]; then
  echo "== creating $HERE/.venv" >&2
  python3 -m venv "$HERE/.venv"
  "$PY" -m pip install -q -r "$HERE/requirements.txt"
fi

echo "== cargo build --release --bin hvc" >&2
cargo build --release --bin hvc >&2
HVC="$ROOT/target/release/hvc"

if [ "$CHECK" = 1 ]; then
  echo "== eigenvalue agreement" >&2
  "$PY" "$HERE/check_agreement.py" --preset "$PRESET" --n 50 >&2
fi

sweep_range() {  # the paper sweep of a mode
  case "$1" in GFL|HYB_PLL) echo "0.2:0.9" ;; *) echo "0.2:0.14" ;; esac
}

TMP="$(mktemp -d)"
trap 'rm -rf "$TMP"' EXIT

# median_ms NAME CMD...: whole-process median wall time in ms.
median_ms() {
  local name="$1"; shift
  if command -v hyperfine >/dev/null 2>&1; then
    local cmd
    cmd="$(printf '%q ' "$@")"
    if ! hyperfine -N --warmup "$WARMUP" --runs "$RUNS" --export-json "$TMP/$name.json" "$cmd" >"$TMP/$name.log" 2>&1; then
      cat "$TMP/$name.log" >&2
      return 1
    fi
    "$PY" -c 'import json,sys; print("%.2f" % (json.load(open(sys.argv[1]))["results"][0]["median"] * 1e3))' "$TMP/$name.json"
  else
    local i
    for ((i = 0; i < WARMUP; i++)); do "$@" >/dev/null; done
    for ((i = 0; i < RUNS; i++)); do
      local t0 t1
      t0=$(date +%s%N); "$@" >/dev/null; t1=$(date +%s%N)
      echo $(( t1 - t0 ))
    done | "$PY" -c 'import sys,statistics; print("%.2f" % (statistics.median(float(l) for l in sys.stdin) / 1e6))'
  fi
}

# per_point_us ARGS...: median in-process Python time per point, us.
per_point_us() {
  local i
  for ((i = 0; i < RUNS; i++)); do
    "$PY" "$HERE/sweep.py" --timing --no-output "$@" 2>&1 >/dev/null
  done | "$PY" -c 'import sys,json,statistics; print("%.1f" % statistics.median(json.loads(l)["per_point_us"] for l in sys.stdin))'
}

echo "== timing: preset $PRESET, N=$N points, $RUNS runs, $(command -v hyperfine >/dev/null && echo hyperfine || echo shell loop)" >&2
LOAD_BEFORE="$(uptime)"
IMPORT_MS="$(median_ms import "$PY" -c "import numpy")"
ROWS=()
for M in $MODES; do
  R="$(sweep_range "$M")"
  T_HVC="$(median_ms "hvc_$M" "$HVC" sweep --preset "$PRESET" --mode "$M" --zg "$R:$N")"
  T_PY="$(median_ms "py_$M" "$PY" "$HERE/sweep.py" --preset "$PRESET" --mode "$M" --n "$N")"
  T_PYB="$(median_ms "pyb_$M" "$PY" "$HERE/sweep.py" --preset "$PRESET" --mode "$M" --n "$N" --batch)"
  PP="$(per_point_us --preset "$PRESET" --mode "$M" --n "$N")"
  PPB="$(per_point_us --preset "$PRESET" --mode "$M" --n "$N" --batch)"
  ROWS+=("$M $T_HVC $T_PY $T_PYB $PP $PPB")
  echo "   $M done" >&2
done
LOAD_AFTER="$(uptime)"

echo
echo "preset $PRESET, N=$N Zg points, median of $RUNS runs (whole process, wall clock)"
echo "load before: $LOAD_BEFORE"
echo "load after:  $LOAD_AFTER"
echo "python startup alone (python -c 'import numpy'): $IMPORT_MS ms"
echo
printf '%-10s | %9s | %9s %7s | %9s %7s | %12s | %10s %10s\n' \
  mode "hvc ms" "py ms" ratio "py-bat ms" ratio "hvc us/pt*" "py us/pt" "py-bat us"
printf -- '-%.0s' {1..104}; echo
for row in "${ROWS[@]}"; do
  # shellcheck disable=SC2086
  set -- $row
  awk -v m="$1" -v h="$2" -v p="$3" -v b="$4" -v pp="$5" -v pb="$6" -v n="$N" 'BEGIN {
    printf "%-10s | %9.2f | %9.2f %6.1fx | %9.2f %6.1fx | %12.2f | %10s %10s\n",
      m, h, p, p / h, b, b / h, h * 1000 / n, pp, pb }'
done
echo
echo "hvc ms, py ms: whole-process medians; ratio = python / hvc."
echo "py-bat: sweep.py --batch (every point in one vectorised numpy pass)."
echo "hvc us/pt*: whole hvc process / N, an upper bound on the native cost of a"
echo "  point (it includes process start, the critical scan + bisection, branch"
echo "  tracking and JSON). py us/pt, py-bat us: in-process, imports excluded."

if [ "$CRITERION" = 1 ]; then
  echo
  echo "native, in-process (criterion, benches/eigen.rs): one point, and a 400-point"
  echo "sweep (operating point + Jacobian + eigenvalues + branch tracking) / 400:"
  cargo bench --bench eigen -- 'point/|sweep400/' 2>/dev/null | "$PY" -c '
import re, sys
units = {"ns": 1e-3, "µs": 1.0, "us": 1.0, "ms": 1e3, "s": 1e6}
for line in sys.stdin:
    m = re.match(r"^(point|sweep400)/(\S+)\s+time:\s+\[\S+ \S+ ([\d.]+) (\S+) ", line)
    if m:
        us = float(m.group(3)) * units[m.group(4)]
        if m.group(1) == "point":
            print("  %-10s one point   %8.2f us" % (m.group(2), us))
        else:
            print("  %-10s sweep400/400 %7.2f us per point" % (m.group(2), us / 400))
'
  echo "load after criterion: $(uptime)"
fi
