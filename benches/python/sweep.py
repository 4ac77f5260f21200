#!/usr/bin/env python3
"""Benchmark reference: the `hvc sweep` Zg sweep written in Python + numpy.

This file exists only to measure the Rust tool against (issue 3: "a sweep
point in under 15 us natively, at least 10x faster than the same sweep in
Python with numpy/scipy"). It is NOT part of the tool and is not used by it.

It mirrors the Rust model (src/model/{system,plant,operating_point,params,
presets}.rs, /work/shared/MODEL.md sections 1-6 and 10) for the presets
`paper-demo` and `paper-literal` and the four paper modes. At each Zg point:

  1. operating point: MODEL.md section 5 (P, Q at the PCC; P=0.5, Q=0),
  2. Jacobian A = df/dx by complex step on the same state equation f, all n
     columns in one vectorised evaluation (x0 + i h e_j for every j at once),
  3. A scaled to per-unit states (D^-1 A D, as the Rust code does; it does not
     change the eigenvalues) and its eigenvalues from LAPACK dgeev
     (numpy.linalg.eigvals by default, scipy.linalg.eigvals with --eig scipy).

Output on stdout is JSON shaped like `hvc sweep`:
  {"mode": ..., "points": [{"zg": ..., "scr": ..., "eigenvalues": [[re, im], ...]}]}
(no branch tracking and no critical-Zg bisection, which `hvc sweep` also does).

--timing prints the in-process time of the sweep loop (time.perf_counter,
imports and JSON output excluded) to stderr as one JSON line.
--batch is the "numpy all the way" variant: every Zg point at once (operating
points, Jacobians and a single stacked eigvals call), to show the best a
numpy user can do; the default is the per-point loop of the issue's wording.

Only the options the two presets use are modelled: dq "pow", Vg_kind
"ll_rms", p_meas "pcc", delay pade1, parallel SI gains, dec 0, tau_pll 0,
kqp 0.
"""

import argparse
import json
import math
import sys
import time

import numpy as np

H = 1e-30  # complex-step size, as in src/analysis/linearise.rs

MODES = {
    # name: (sync, d_loop, q_loop)
    "GFM": ("droop", "voltage", "voltage"),
    "GFL": ("pll", "current", "current"),
    "HYB_DROOP": ("droop", "voltage", "current"),
    "HYB_PLL": ("pll", "voltage", "current"),
}


def preset(name, mode):
    """Resolved SI parameters of a preset (MODEL.md sections 9 and 10)."""
    sync, d_loop, q_loop = MODES[mode]
    v_ll, sbase, f0 = 200.0, 1500.0, 50.0
    w0 = 2 * math.pi * f0
    zbase = v_ll * v_ll / sbase
    p = dict(
        mode=mode, sync=sync, d_loop=d_loop, q_loop=q_loop,
        w0=w0, sbase=sbase, zbase=zbase, lbase=zbase / w0,
        vdq=v_ll, kp=1.0, idq=sbase / v_ll,
        lf=3.6e-3, rf=0.08, cf=30e-6, rg=0.33,
        kpi=12.0, kii=5.0, kpv=0.1, kiv=10.0, kp_pll=0.5, ki_pll=12.0,
        mp=1.5708e-4, wf=6.2832, vff=0.0, nq=0.0, rv=0.0, td=1.5e-4,
        P=0.5, Q=0.0,
    )
    if name == "paper-demo":
        p.update(kpi=12.0, kii=1278.0, vff=1.0, kpv=0.02475, kiv=25.137,
                 kp_pll=0.417, ki_pll=144.0, mp=0.002013, wf=94.289,
                 nq=0.005353, rv=30.0, td=7.5e-5)
    elif name != "paper-literal":
        raise SystemExit(f"unknown preset {name!r} (paper-demo, paper-literal)")
    # Q-V droop only on GFM/HYB_DROOP (voltage-controlled d axis); the
    # virtual resistance only on PLL + voltage d axis (HYB_PLL).
    if not (mode in ("GFM", "HYB_DROOP") and d_loop == "voltage"):
        p["nq"] = 0.0
    if not (sync == "pll" and d_loop == "voltage"):
        p["rv"] = 0.0
    return p


def layout(p):
    """State indices in the order of MODEL.md section 3 / StateLayout::new."""
    names = ["i_ld", "i_lq", "v_cd", "v_cq", "u_d", "u_q", "gi_d", "gi_q"]
    if p["d_loop"] == "voltage":
        names.append("gv_d")
    if p["q_loop"] == "voltage":
        names.append("gv_q")
    names.append("w" if p["sync"] == "droop" else "w_i")
    if p["nq"] > 0:
        names.append("qf")
    names += ["delta", "i_gD", "i_gQ"]
    idx = {k: i for i, k in enumerate(names)}
    # state scales (StateLayout::scales): currents idq, voltages vdq, ...
    scale = {"v_cd": p["vdq"], "v_cq": p["vdq"], "u_d": p["vdq"], "u_q": p["vdq"],
             "gi_d": p["vdq"], "gi_q": p["vdq"], "w": p["w0"], "w_i": p["w0"],
             "qf": p["sbase"] / p["kp"], "delta": 1.0}
    scales = np.array([scale.get(k, p["idq"]) for k in names])
    return names, idx, scales


def rhs(x, p, idx, sp, lg):
    """f(x): the closed-loop state equation (src/model/system.rs).

    `x` has the states along axis 0 and any batch shape after it, real or
    complex; returns dx/dt of the same shape.
    """
    w0, lf, rf, cf, rg = p["w0"], p["lf"], p["rf"], p["cf"], p["rg"]
    ild, ilq, vcd, vcq = x[0], x[1], x[2], x[3]
    ud, uq, gid, giq = x[4], x[5], x[6], x[7]
    delta = x[idx["delta"]]
    igD, igQ = x[idx["i_gD"]], x[idx["i_gQ"]]
    s, c = np.sin(delta), np.cos(delta)
    igd, igq = c * igD + s * igQ, c * igQ - s * igD  # line current, controller frame

    if p["sync"] == "droop":
        w = x[idx["w"]]
    else:
        w = vcq * p["kp_pll"] + x[idx["w_i"]] + w0
    p_m = (vcd * igd + vcq * igq) * p["kp"]
    q_m = (vcq * igd - vcd * igq) * p["kp"]

    vd_ref = sp["vd"]
    if "qf" in idx:
        vd_ref = vd_ref + (sp["qset"] - x[idx["qf"]]) * p["nq"]
    if p["rv"] != 0.0:
        vd_ref = vd_ref - (ild - sp["id0"]) * p["rv"]
    if "gv_d" in idx:
        ild_ref = (vd_ref - vcd) * p["kpv"] + x[idx["gv_d"]]
    else:
        ild_ref = sp["id"]
    if "gv_q" in idx:
        ilq_ref = -vcq * p["kpv"] + x[idx["gv_q"]]
    else:
        ilq_ref = sp["iq"]
    eid, eiq = ild_ref - ild, ilq_ref - ilq
    vsd = eid * p["kpi"] + gid + vcd * p["vff"]
    vsq = eiq * p["kpi"] + giq + vcq * p["vff"]
    k = 2.0 / p["td"]  # pade1 delay
    vid, viq = 2 * ud - vsd, 2 * uq - vsq

    dx = np.empty_like(x)
    dx[0] = (vid - vcd - ild * rf + w * ilq * lf) / lf
    dx[1] = (viq - vcq - ilq * rf - w * ild * lf) / lf
    dx[2] = (ild - igd + w * vcq * cf) / cf
    dx[3] = (ilq - igq - w * vcd * cf) / cf
    dx[4] = (vsd - ud) * k
    dx[5] = (vsq - uq) * k
    dx[6] = eid * p["kii"]
    dx[7] = eiq * p["kii"]
    if "gv_d" in idx:
        dx[idx["gv_d"]] = (vd_ref - vcd) * p["kiv"]
    if "gv_q" in idx:
        dx[idx["gv_q"]] = -vcq * p["kiv"]
    if p["sync"] == "droop":
        dx[idx["w"]] = ((sp["pset"] - p_m) * p["mp"] + w0 - w) * p["wf"]
    else:
        dx[idx["w_i"]] = vcq * p["ki_pll"]
    if "qf" in idx:
        dx[idx["qf"]] = (q_m - x[idx["qf"]]) * p["wf"]
    dx[idx["delta"]] = w - w0
    vcD, vcQ = c * vcd - s * vcq, s * vcd + c * vcq  # PCC voltage, grid frame
    dx[idx["i_gD"]] = (vcD - p["vdq"] - igD * rg + igQ * (w0 * lg)) / lg
    dx[idx["i_gQ"]] = (vcQ - igQ * rg - igD * (w0 * lg)) / lg
    return dx


def operating_point(p, idx, zg):
    """Setpoints and equilibrium x0 at Zg (MODEL.md section 5, P,Q form)."""
    w0, vdq, lf, rf, cf = p["w0"], p["vdq"], p["lf"], p["rf"], p["cf"]
    lg = zg * p["lbase"]
    z = complex(p["rg"], w0 * lg)
    s = complex(p["P"], p["Q"]) * (p["sbase"] / p["kp"])
    sz = s * z.conjugate()
    b = -sz.imag / vdq
    disc = vdq * vdq - 4 * (b * b - sz.real)
    if not disc >= 0:
        raise ValueError(f"no operating point at Zg = {zg} (static transfer limit)")
    vc = complex(0.5 * (vdq + math.sqrt(disc)), b)
    ig = (vc - vdq) / z
    il = ig + 1j * w0 * cf * vc
    vi = vc + complex(rf, w0 * lf) * il
    delta0 = math.atan2(vc.imag, vc.real)
    rot = complex(math.cos(delta0), -math.sin(delta0))
    vc_c, il_c, vi_c, ig_c = vc * rot, il * rot, vi * rot, ig * rot
    s_m = vc_c * ig_c.conjugate() * p["kp"]
    sp = dict(id=il_c.real, iq=il_c.imag, vd=abs(vc_c), pset=s_m.real,
              qset=s_m.imag, id0=il_c.real)
    x = np.zeros(len(idx))
    x[0:8] = [il_c.real, il_c.imag, vc_c.real, vc_c.imag, vi_c.real, vi_c.imag,
              vi_c.real - p["vff"] * vc_c.real, vi_c.imag - p["vff"] * vc_c.imag]
    if "gv_d" in idx:
        x[idx["gv_d"]] = il_c.real
    if "gv_q" in idx:
        x[idx["gv_q"]] = il_c.imag
    if p["sync"] == "droop":
        x[idx["w"]] = w0
    if "qf" in idx:
        x[idx["qf"]] = sp["qset"]
    x[idx["delta"]] = delta0
    x[idx["i_gD"]], x[idx["i_gQ"]] = ig.real, ig.imag
    return sp, x, lg


RESIDUAL_TOL = 1e-9  # max |f_i(x0)| / (scale_i w0), as operating_point.rs


def jacobian(p, idx, sp, lg, x0):
    """A = df/dx by complex step, all columns in one call: column j of X is
    x0 + i h e_j, so Im f(X)[:, j] / h is column j of A. Re f(X)[:, 0] is
    f(x0) (to O(h^2)), returned too for the equilibrium check."""
    n = len(x0)
    X = np.repeat(x0[:, None], n, axis=1).astype(complex)
    X[np.arange(n), np.arange(n)] += 1j * H
    F = rhs(X, p, idx, sp, lg)
    return F.imag / H, F.real[:, 0]


def sweep_point(p, idx, scales, zg, eigvals):
    """Eigenvalues at one Zg, or None if there is no operating point."""
    try:
        sp, x0, lg = operating_point(p, idx, zg)
    except ValueError:
        return None
    a, f0 = jacobian(p, idx, sp, lg, x0)
    if not np.max(np.abs(f0) / (scales * p["w0"])) <= RESIDUAL_TOL:
        raise RuntimeError(f"Zg = {zg}: x0 is not an equilibrium")
    a_pu = a * (scales[None, :] / scales[:, None])  # D^-1 A D
    return eigvals(a_pu)


def sweep_batch(p, idx, scales, zgs):
    """Every point at once: per-point setpoints as arrays broadcast over Zg,
    one rhs call for all Jacobians, one stacked eigvals call. (Assumes every
    point has an operating point, true on the paper sweeps at P = 0.5.)"""
    n, m = len(idx), len(zgs)
    sps, x0s, lgs = zip(*(operating_point(p, idx, zg) for zg in zgs))
    sp = {k: np.array([s[k] for s in sps]) for k in sps[0]}
    lg = np.array(lgs)
    X = np.repeat(np.array(x0s).T[:, None, :], n, axis=1).astype(complex)  # (n, n, m)
    X[np.arange(n), np.arange(n), :] += 1j * H
    F = rhs(X, p, idx, sp, lg)  # (n, n, m)
    f0 = F.real[:, 0, :]
    if not np.max(np.abs(f0) / (scales[:, None] * p["w0"])) <= RESIDUAL_TOL:
        raise RuntimeError("some x0 is not an equilibrium")
    a = np.moveaxis(F.imag / H, 2, 0)  # (m, n, n)
    a_pu = a * (scales[None, None, :] / scales[None, :, None])
    return list(np.linalg.eigvals(a_pu))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--preset", default="paper-demo")
    ap.add_argument("--mode", default="GFL", choices=list(MODES))
    ap.add_argument("--n", type=int, default=100, help="number of Zg points")
    ap.add_argument("--zg", help="FROM:TO (default: the paper sweep of the mode)")
    ap.add_argument("--eig", choices=["numpy", "scipy"], default="numpy")
    ap.add_argument("--batch", action="store_true", help="vectorise over all Zg points")
    ap.add_argument("--timing", action="store_true", help="per-point time to stderr")
    ap.add_argument("--no-output", action="store_true", help="skip the JSON output")
    args = ap.parse_args()

    p = preset(args.preset, args.mode)
    if args.zg:
        z_from, z_to = map(float, args.zg.split(":")[:2])
    else:
        z_from, z_to = (0.2, 0.9) if p["sync"] == "pll" else (0.2, 0.14)
    n = args.n
    zgs = [z_from + (z_to - z_from) * i / (n - 1) for i in range(n)] if n > 1 else [z_from]
    if args.eig == "scipy":
        import scipy.linalg
        eigvals = lambda a: scipy.linalg.eigvals(a, check_finite=False)  # noqa: E731
    else:
        eigvals = np.linalg.eigvals
    names, idx, scales = layout(p)

    t0 = time.perf_counter()
    if args.batch:
        eigs = sweep_batch(p, idx, scales, zgs)
    else:
        eigs = [sweep_point(p, idx, scales, zg, eigvals) for zg in zgs]
    t1 = time.perf_counter()

    if args.timing:
        print(json.dumps({"mode": args.mode, "n": n, "batch": args.batch, "eig": args.eig,
                          "loop_s": t1 - t0, "per_point_us": (t1 - t0) / n * 1e6}),
              file=sys.stderr)
    if not args.no_output:
        points = [{"zg": zg, "scr": 1.0 / zg,
                   "eigenvalues": None if e is None else
                   [[float(l.real), float(l.imag)] for l in e]}
                  for zg, e in zip(zgs, eigs)]
        json.dump({"mode": args.mode, "states": names, "points": points}, sys.stdout)
        sys.stdout.write("\n")


if __name__ == "__main__":
    main()
