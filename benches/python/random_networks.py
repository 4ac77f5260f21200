#!/usr/bin/env python3
"""Writes K random network scenarios (MODEL.md section 12) for the Rust /
numpy cross-check in compare_network.sh.

  python3 random_networks.py OUTDIR [--k 20] [--seed 1]

Each case: 2-5 devices of random modes (paper-demo preset, S uniform in
500..3000 VA, P uniform in 0.1..0.6 pu of S, and either Q in -0.2..0.2 or V
in 0.97..1.05), 0-2 floating buses (C uniform in 0.5e-5..2e-5 F), a random
radial tree rooted at the grid bus, or a meshed one (1-3 extra lines, which
may be parallel lines), line Zg uniform in 0.05..0.4 pu, Rg in 0.05..0.5 ohm,
a shunt G (0.001..0.01 S) on about a third of the non-grid buses, and in some
meshed cases one redundant line with "in_service": false. Only cases whose
power flow converges in network.py (mismatch < 1e-12 pu, all bus voltages
within 0.85..1.15 pu, x0 an equilibrium) are kept; the rest are redrawn.
Deterministic for a given seed. Prints one summary line per file.
"""

import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import network  # noqa: E402

MODES = ["GFM", "GFL", "HYB_DROOP", "HYB_PLL"]


def rnd(x, digits=6):
    return float(f"{x:.{digits}g}")


def connected(lines, buses, grid="grid"):
    adj = {b: set() for b in buses + [grid]}
    for l in lines:
        if l.get("in_service", True):
            adj[l["from"]].add(l["to"])
            adj[l["to"]].add(l["from"])
    seen, todo = {grid}, [grid]
    while todo:
        for nb in adj[todo.pop()]:
            if nb not in seen:
                seen.add(nb)
                todo.append(nb)
    return all(b in seen for b in buses)


def draw(rng, meshed):
    n_dev = int(rng.integers(2, 6))
    n_fl = int(rng.integers(0, 3))
    devices, buses = [], []
    for k in range(n_dev):
        mode = MODES[int(rng.integers(0, 4))]
        op = {"P": rnd(rng.uniform(0.1, 0.6))}
        if rng.random() < 0.5:
            op["Q"] = rnd(rng.uniform(-0.2, 0.2))
        else:
            op["V"] = rnd(rng.uniform(0.97, 1.05))
        devices.append({"name": f"inv{k + 1}", "bus": f"B{k + 1}", "mode": mode,
                        "preset": "paper-demo", "S": rnd(rng.uniform(500, 3000)), "op": op})
    for k in range(n_fl):
        buses.append({"name": f"F{k + 1}", "C": rnd(rng.uniform(0.5e-5, 2e-5))})
    node_names = [d["bus"] for d in devices] + [b["name"] for b in buses]
    # shunt G on about a third of the non-grid buses
    for name in node_names:
        if rng.random() < 1 / 3:
            g = rnd(rng.uniform(0.001, 0.01))
            ex = [b for b in buses if b["name"] == name]
            if ex:
                ex[0]["G"] = g
            else:
                buses.append({"name": name, "G": g})
    order = list(rng.permutation(node_names))
    lines = []

    def line(f, t):
        if rng.random() < 0.5:
            f, t = t, f
        lines.append({"name": f"L{len(lines) + 1}", "from": f, "to": t,
                      "Zg": rnd(rng.uniform(0.05, 0.4)), "Rg": rnd(rng.uniform(0.05, 0.5))})

    for i, b in enumerate(order):
        parents = ["grid"] + order[:i]
        line(b, parents[int(rng.integers(0, len(parents)))])
    if meshed:
        allb = ["grid"] + order
        for _ in range(int(rng.integers(1, 4))):
            a, b = rng.choice(len(allb), size=2, replace=False)
            line(allb[a], allb[b])
        if rng.random() < 0.3:
            # switch out one line whose loss keeps every bus connected
            for j in rng.permutation(len(lines)):
                trial = [dict(l) for l in lines]
                trial[j]["in_service"] = False
                if connected(trial, order):
                    lines = trial
                    break
    return {"base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
            "grid": {"bus": "grid", "V": 1.0},
            "buses": buses, "devices": devices, "lines": lines}


def accept(scen):
    try:
        net = network.Network(scen)
        ev, res, _ = net.eig()
    except (network.ScenarioError, RuntimeError):
        return None
    vpu = np.abs(net.v_bus) / net.base.vdq
    if not (np.all(vpu > 0.85) and np.all(vpu < 1.15)):
        return None
    return net, ev, res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("outdir")
    ap.add_argument("--k", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    rng = np.random.default_rng(args.seed)
    kept, tried = 0, 0
    while kept < args.k:
        tried += 1
        if tried > 50 * args.k:
            sys.exit(f"only {kept} of {args.k} cases converged in {tried - 1} draws")
        meshed = kept % 2 == 1
        scen = draw(rng, meshed)
        r = accept(scen)
        if r is None:
            continue
        net, ev, res = r
        kept += 1
        path = os.path.join(args.outdir, f"net{kept:03d}.json")
        with open(path, "w") as f:
            json.dump(scen, f, indent=1)
            f.write("\n")
        modes = ",".join(d["mode"] for d in scen["devices"])
        nfl = sum(1 for b in scen["buses"] if b.get("C"))
        nout = sum(1 for l in scen["lines"] if not l.get("in_service", True))
        print(f"{path}: {'meshed' if meshed else 'radial'} devices={modes} floating={nfl} "
              f"lines={len(scen['lines'])} out_of_service={nout} states={net.n} "
              f"max Re={max(ev.real):.4g} residual={res:.1e}")
    print(f"kept {kept} of {tried} draws", file=sys.stderr)


if __name__ == "__main__":
    main()
