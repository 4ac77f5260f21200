#!/usr/bin/env python3
"""Checks that benches/python/sweep.py (the numpy benchmark reference) and
`hvc sweep` compute the same eigenvalues, so the speed comparison in
compare.sh compares like with like.

For each mode, runs
    hvc sweep --preset PRESET --mode MODE --zg FROM:TO:N
    python sweep.py --preset PRESET --mode MODE --n N
matches the eigenvalues at every point set-wise (minimum-cost assignment on
the relative distance |a - b| / max(|a|, |b|, 1)), prints the worst mismatch
per mode and exits non-zero if any exceeds --rtol (default 1e-6).

Usage (from the repo root, after `cargo build --release --bin hvc`):
    benches/python/.venv/bin/python benches/python/check_agreement.py [--n 50] [--preset paper-demo]
"""

import argparse
import json
import os
import subprocess
import sys

import numpy as np
from scipy.optimize import linear_sum_assignment

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MODES = ["GFM", "GFL", "HYB_DROOP", "HYB_PLL"]
PAPER_SWEEP = {"GFM": (0.2, 0.14), "HYB_DROOP": (0.2, 0.14), "GFL": (0.2, 0.9), "HYB_PLL": (0.2, 0.9)}


def run_json(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return json.loads(out)


def eig_array(point):
    e = point["eigenvalues"]
    return None if e is None else np.array([complex(re, im) for re, im in e])


def compare_mode(hvc, preset, mode, n):
    z_from, z_to = PAPER_SWEEP[mode]
    rust = run_json([hvc, "sweep", "--preset", preset, "--mode", mode, "--zg", f"{z_from}:{z_to}:{n}"])
    py = run_json([sys.executable, os.path.join(HERE, "sweep.py"), "--preset", preset, "--mode", mode, "--n", str(n)])
    assert len(rust["points"]) == len(py["points"]) == n, "point counts differ"
    worst = (0.0, None, None, None)  # (rel error, zg, rust eig, python eig)
    for pr, pp in zip(rust["points"], py["points"]):
        assert abs(pr["zg"] - pp["zg"]) <= 1e-12 * abs(pr["zg"]), (pr["zg"], pp["zg"])
        er, ep = eig_array(pr), eig_array(pp)
        if er is None or ep is None:
            assert er is None and ep is None, f"{mode} Zg={pr['zg']}: solved by one side only"
            continue
        assert len(er) == len(ep), f"{mode} Zg={pr['zg']}: {len(er)} vs {len(ep)} eigenvalues"
        scale = np.maximum(np.maximum(np.abs(er)[:, None], np.abs(ep)[None, :]), 1.0)
        cost = np.abs(er[:, None] - ep[None, :]) / scale
        rows, cols = linear_sum_assignment(cost)
        k = np.argmax(cost[rows, cols])
        if cost[rows[k], cols[k]] > worst[0]:
            worst = (cost[rows[k], cols[k]], pr["zg"], er[rows[k]], ep[cols[k]])
    return worst, len(er)


def main():
    ap = argparse.ArgumentParser(description="hvc sweep vs sweep.py eigenvalue agreement")
    ap.add_argument("--hvc", default=os.path.join(ROOT, "target", "release", "hvc"))
    ap.add_argument("--preset", default="paper-demo")
    ap.add_argument("--n", type=int, default=50)
    ap.add_argument("--rtol", type=float, default=1e-6)
    args = ap.parse_args()
    failed = []
    print(f"preset {args.preset}, {args.n} points per mode, rtol {args.rtol:g}")
    for mode in MODES:
        (err, zg, a, b), nstates = compare_mode(args.hvc, args.preset, mode, args.n)
        ok = err <= args.rtol
        if not ok:
            failed.append(mode)
        where = f" at Zg={zg:.6f}: hvc {a:.10g} vs numpy {b:.10g}" if zg is not None else ""
        print(f"{mode:10s} n_states={nstates:2d} worst rel. mismatch {err:.3e}{where}  {'ok' if ok else 'FAIL'}")
    if failed:
        print("disagreement in: " + ", ".join(failed))
        sys.exit(1)
    print("all modes agree")


if __name__ == "__main__":
    main()
