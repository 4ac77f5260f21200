#!/usr/bin/env python3
"""Independent Python + numpy reference for the network model of MODEL.md
section 12 (several inverters on one RL network with an infinite bus).

Written from /work/shared/MODEL.md only (sections 1-5, 9, 10, 12), not from
the Rust sources, so that it can cross-check them. It is a test/benchmark aid,
not part of the tool.

  python3 network.py FILE.json            eigenvalues of the scenario
  python3 network.py FILE.json --sweep PATH FROM TO N [--timing]
  python3 network.py --preset paper-demo --mode GFL   (single device, preset defaults)
  python3 network.py --emit-single PRESET MODE        explicit single-device JSON
  python3 network.py --emit-ring4                     the 4-device timing scenario (56 states)
  python3 network.py --selftest

FILE is a network scenario (MODEL.md section 12) or a single-device scenario
(section 9), which means one device `inv` at bus `pcc` with line `line` from
`pcc` to `grid`. A device block may say "preset": "paper-demo" or
"paper-literal" (section 9 defaults / section 10 values; given keys override
them, `op` replaces). A single-device file may also carry "preset" (an
extension of this script; the Rust single-device reader does not take it).

Per point:
  1. power flow (Newton, rectangular coordinates, flat start, grid bus slack,
     PQ / PV devices, floating buses with shunt G + j w0 C), mismatch < 1e-12 pu;
  2. x0: each device from its own (v_c, i_g) as section 5 (frame on its v_c),
     floating bus voltages and line currents from the solution;
  3. A = df/dx by complex step (all columns in one vectorised call);
  4. A scaled to per-unit states (D^-1 A D), eigenvalues by numpy.linalg.eigvals.

Output: {"eigenvalues": [[re, im], ...], "n_states": N, "max_residual": r}
(eigenvalues sorted by real part descending, then imaginary part; r is
max_i |f_i(x0)| / (scale_i w0), dimensionless).

Readings of MODEL.md where it leaves a choice (section 12 unless noted):
  * a single-device file without Zg/Lg has Zg 0.7 (section 9 default); the
    per-mode 0.15 / 0.7 pu is the default of --preset/--mode only;
  * a line without Rg/Rg_pu has Rg 0.33 ohm; Zg or Lg is required;
  * rating scaling N = S_ref/S applies to SI values only: Lf, Rf, kpi, mp
    (droop_units SI), nq, rv times N; Cf, kpv over N; with pi_form parallel
    also kii times N and kiv over N; pu gains are converted on the device's own
    base (Zbase_k = V_LL^2/S_k, mp times w0/S_k) and not scaled; nq is always
    V/var; PLL gains, kqp, wf, wpf, Td, vff, dec unchanged;
  * nq acts only if the mode is in nq_modes and its d axis is voltage
    controlled; rv, kqp only on HYB_PLL (ignored elsewhere, so the preset's
    rv 30 touches HYB_PLL only); the qf state exists iff the effective nq != 0,
    pf iff kqp != 0;
  * a device bus's shunt G is part of the network: its current is in the
    device's i_g and in the power "from its PCC into the network" (P, Q, V
    specified at the PCC, the G load included);
  * the bus of an out-of-service device is a bus without a device: a line
    whose only connection there is that bus (one line, no C) is open-ended and
    carries nothing (dropped, repeatedly); if two or more in-service lines
    meet there it needs C > 0 (it is then floating), else an error; a
    floating bus no in-service line touches is dropped (no states); a
    grid-bus shunt is an error;
  * power flow: PV buses start at their V setpoint, the rest flat at grid V;
    V of a PV device is pu of the rated Vdq, not of grid V;
  * state scaling for D^-1 A D: device currents on the device's base
    S_k/(kP Vdq), line currents on the system base, voltages Vdq, w and w_i
    w0, qf and pf S_k/kP (a similarity: eigenvalues unchanged).
"""

import argparse
import copy
import json
import math
import sys
import time

import numpy as np

H = 1e-30  # complex-step size
PF_TOL = 1e-12  # power-flow mismatch, pu of the system base
RESIDUAL_TOL = 1e-9  # max |f_i(x0)| / (scale_i w0)

MODES = {
    # name: (sync, d_loop, q_loop)
    "GFM": ("droop", "voltage", "voltage"),
    "GFL": ("pll", "current", "current"),
    "HYB_DROOP": ("droop", "voltage", "current"),
    "HYB_PLL": ("pll", "voltage", "current"),
}


class ScenarioError(Exception):
    pass


# ----------------------------------------------------------------------------
# presets (MODEL.md sections 9 and 10)

LITERAL = {
    "filter": {"Lf": 0.0036, "Rf": 0.08, "Cf": 3e-05},
    "ctrl": {"kpi": 12.0, "kii": 5.0, "kpv": 0.1, "kiv": 10.0, "kp_pll": 0.5,
             "ki_pll": 12.0, "mp": 1.5708e-4, "wf": 6.2832,
             "loop_units": "SI", "pll_units": "SI", "droop_units": "SI",
             "dq": "pow", "p_meas": "pcc", "tau_pll": 0.0, "vff": 0.0, "dec": 0.0,
             "pi_form": "parallel", "nq": 0.0, "nq_modes": ["GFM", "HYB_DROOP"],
             "hpll": {"rv": 0.0, "kqp": 0.0, "wpf": 62.832}},
    "delay": {"type": "pade1", "Td": 1.5e-4},
    "op": {"P": 0.5, "Q": 0.0},
}
DEMO_CHANGES = {
    "ctrl": {"kpi": 12.0, "kii": 1278.0, "vff": 1.0, "kpv": 0.02475, "kiv": 25.137,
             "kp_pll": 0.417, "ki_pll": 144.0, "mp": 0.002013, "wf": 94.289,
             "nq": 0.005353, "nq_modes": ["GFM", "HYB_DROOP"],
             "hpll": {"rv": 30.0, "kqp": 0.0, "wpf": 62.832}},
    "delay": {"type": "pade1", "Td": 7.5e-5},
    "op": {"P": 0.5, "Q": 0.0},
}
# per-mode single-device Zg default of both presets (section 10)
MODE_ZG = {"GFM": 0.15, "HYB_DROOP": 0.15, "GFL": 0.7, "HYB_PLL": 0.7}


def deep_merge(base, over):
    out = copy.deepcopy(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_merge(out[k], v)
        else:
            out[k] = copy.deepcopy(v)
    return out


def preset_values(name):
    if name in (None, "paper-literal"):
        return copy.deepcopy(LITERAL)
    if name == "paper-demo":
        return deep_merge(LITERAL, DEMO_CHANGES)
    raise ScenarioError(f"preset: unknown preset {name!r} (paper-demo, paper-literal)")


# ----------------------------------------------------------------------------
# key validation

BASE_KEYS = {"Vg", "Vg_kind", "Sbase", "f0"}
FILTER_KEYS = {"Lf", "Rf", "Cf"}
CTRL_KEYS = set(LITERAL["ctrl"])
HPLL_KEYS = {"rv", "kqp", "wpf"}
DELAY_KEYS = {"type", "Td"}
OP_KEYS = {"P", "Q", "V"}
SINGLE_KEYS = {"mode", "Zg", "Lg", "Rg", "Rg_pu", "base", "filter", "ctrl", "delay",
               "op", "step", "sim", "preset"}
NET_KEYS = {"base", "grid", "buses", "devices", "lines", "step", "sim"}
GRID_KEYS = {"bus", "V"}
BUS_KEYS = {"name", "C", "G"}
DEV_KEYS = {"name", "bus", "mode", "S", "S_ref", "filter", "ctrl", "delay", "op",
            "preset", "in_service"}
LINE_KEYS = {"name", "from", "to", "Zg", "Lg", "Rg", "Rg_pu", "in_service"}


def check_keys(d, allowed, where):
    if not isinstance(d, dict):
        raise ScenarioError(f"{where}: expected an object")
    for k in d:
        if k not in allowed:
            raise ScenarioError(f"{where}{'.' if where else ''}{k}: unknown key")


def num(d, key, where, default=None, positive=False, nonneg=False):
    v = d.get(key, default)
    if v is None:
        return None
    if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
        raise ScenarioError(f"{where}.{key}: {v!r} is not a finite number")
    v = float(v)
    if positive and not v > 0:
        raise ScenarioError(f"{where}.{key}: {v} is out of range (> 0)")
    if nonneg and not v >= 0:
        raise ScenarioError(f"{where}.{key}: {v} is out of range (>= 0)")
    return v


# ----------------------------------------------------------------------------
# scenario normalisation: single-device form -> network form

def is_network(scen):
    return any(k in scen for k in ("devices", "lines", "buses", "grid"))


def to_network(scen):
    """A single-device scenario (section 9) as its one-device network."""
    if is_network(scen):
        check_keys(scen, NET_KEYS, "")
        return copy.deepcopy(scen)
    check_keys(scen, SINGLE_KEYS, "")
    mode = scen.get("mode", "GFL")
    dev = {"name": "inv", "bus": "pcc", "mode": mode}
    for k in ("filter", "ctrl", "delay", "op", "preset"):
        if k in scen:
            dev[k] = copy.deepcopy(scen[k])
    line = {"name": "line", "from": "pcc", "to": "grid"}
    for k in ("Zg", "Lg", "Rg", "Rg_pu"):
        if scen.get(k) is not None:
            line[k] = scen[k]
    if "Zg" not in line and "Lg" not in line:
        line["Zg"] = 0.7  # section 9 default (the per-mode 0.15 / 0.7 is the presets' CLI default)
    net = {"devices": [dev], "lines": [line], "grid": {"bus": "grid", "V": 1.0}}
    if "base" in scen:
        net["base"] = copy.deepcopy(scen["base"])
    return net


def set_path(net, path, value):
    """Set a scalar parameter path such as lines.L1.Zg, devices.inv1.S,
    devices.inv2.ctrl.kpv, devices.inv1.op.P, grid.V, buses.B0.C, base.Sbase
    in a network-form scenario (in place)."""
    parts = path.split(".")
    if parts[0] in ("devices", "lines", "buses"):
        if len(parts) < 3:
            raise ScenarioError(f"{path}: expected {parts[0]}.NAME.KEY")
        items = [it for it in net.get(parts[0], []) if it.get("name") == parts[1]]
        if not items:
            raise ScenarioError(f"{path}: no {parts[0][:-1]} named {parts[1]!r}")
        obj, keys = items[0], parts[2:]
        if parts[0] == "devices" and keys[0] == "op" and "op" not in obj:
            obj["op"] = preset_values(obj.get("preset"))["op"]
        if parts[0] == "lines" and len(keys) == 1:
            # the other form of the same quantity goes away
            other = {"Zg": "Lg", "Lg": "Zg", "Rg": "Rg_pu", "Rg_pu": "Rg"}.get(keys[0])
            if other:
                obj.pop(other, None)
        if parts[0] == "devices" and keys[0] == "op" and len(keys) == 2:
            other = {"Q": "V", "V": "Q"}.get(keys[1])
            if other:
                obj["op"].pop(other, None)
    elif parts[0] in ("grid", "base"):
        obj, keys = net.setdefault(parts[0], {}), parts[1:]
    else:
        raise ScenarioError(f"{path}: unknown parameter path")
    for k in keys[:-1]:
        obj = obj.setdefault(k, {})
    obj[keys[-1]] = value


# ----------------------------------------------------------------------------
# the system base

class Base:
    def __init__(self, b, dq):
        b = b or {}
        check_keys(b, BASE_KEYS, "base")
        vg = num(b, "Vg", "base", 200.0, positive=True)
        kind = b.get("Vg_kind", "ll_rms")
        if kind == "ll_rms":
            self.v_ll = vg
        elif kind == "ph_rms":
            self.v_ll = vg * math.sqrt(3.0)
        elif kind == "ph_peak":
            self.v_ll = vg * math.sqrt(1.5)
        else:
            raise ScenarioError(f"base.Vg_kind: unknown value {kind!r}")
        self.sbase = num(b, "Sbase", "base", 1500.0, positive=True)
        self.f0 = num(b, "f0", "base", 50.0, positive=True)
        self.w0 = 2 * math.pi * self.f0
        self.zbase = self.v_ll ** 2 / self.sbase
        self.lbase = self.zbase / self.w0
        if dq == "pow":
            self.vdq, self.kp = self.v_ll, 1.0
        elif dq == "amp":
            self.vdq, self.kp = self.v_ll * math.sqrt(2.0 / 3.0), 1.5
        else:
            raise ScenarioError(f"ctrl.dq: unknown value {dq!r}")
        self.ibase = self.sbase / (self.kp * self.vdq)  # dq current of 1 pu power at 1 pu voltage


# ----------------------------------------------------------------------------
# one device: resolved SI parameters (sections 3, 4, 9, 10, 12 rating scaling)

class Device:
    def __init__(self, blk, base, where):
        check_keys(blk, DEV_KEYS, where)
        vals = preset_values(blk.get("preset"))
        for k in ("filter", "ctrl", "delay"):
            if k in blk:
                over = blk[k]
                allowed = {"filter": FILTER_KEYS, "ctrl": CTRL_KEYS, "delay": DELAY_KEYS}[k]
                check_keys(over, allowed, f"{where}.{k}")
                if k == "ctrl" and "hpll" in over:
                    check_keys(over["hpll"], HPLL_KEYS, f"{where}.ctrl.hpll")
                vals[k] = deep_merge(vals[k], over)
        if "op" in blk:
            check_keys(blk["op"], OP_KEYS, f"{where}.op")
            vals["op"] = copy.deepcopy(blk["op"])
        self.name = blk.get("name")
        self.bus = blk.get("bus")
        self.mode = blk.get("mode", "GFL")
        if self.mode not in MODES:
            raise ScenarioError(f"{where}.mode: unknown mode {self.mode!r}")
        self.sync, self.d_loop, self.q_loop = MODES[self.mode]
        fl, ct, dl, op = vals["filter"], vals["ctrl"], vals["delay"], vals["op"]
        hp = ct["hpll"]
        w = where
        self.S = num(blk, "S", w, base.sbase, positive=True)
        self.S_ref = num(blk, "S_ref", w, base.sbase, positive=True)
        N = self.S_ref / self.S
        self.N = N
        w0, vdq, kP = base.w0, base.vdq, base.kp
        zb_k = base.v_ll ** 2 / self.S
        self.w0, self.vdq, self.kP = w0, vdq, kP
        # filter: SI at S_ref
        self.lf = num(fl, "Lf", w + ".filter", positive=True) * N
        self.rf = num(fl, "Rf", w + ".filter", nonneg=True) * N
        self.cf = num(fl, "Cf", w + ".filter", positive=True) / N
        # current and voltage PIs
        pi_form = ct["pi_form"]
        if pi_form not in ("parallel", "series"):
            raise ScenarioError(f"{w}.ctrl.pi_form: unknown value {pi_form!r}")
        kpi, kii = num(ct, "kpi", w + ".ctrl"), num(ct, "kii", w + ".ctrl")
        kpv, kiv = num(ct, "kpv", w + ".ctrl"), num(ct, "kiv", w + ".ctrl")
        lu = ct["loop_units"]
        if lu == "SI":
            kpi, kpv = kpi * N, kpv / N
            if pi_form == "parallel":
                kii, kiv = kii * N, kiv / N
        elif lu == "pu":
            kpi, kii, kpv, kiv = kpi * zb_k, kii * zb_k, kpv / zb_k, kiv / zb_k
        else:
            raise ScenarioError(f"{w}.ctrl.loop_units: unknown value {lu!r}")
        if pi_form == "series":
            kii, kiv = kpi * kii, kpv * kiv
        self.kpi, self.kii, self.kpv, self.kiv = kpi, kii, kpv, kiv
        # PLL
        kpp, kip = num(ct, "kp_pll", w + ".ctrl"), num(ct, "ki_pll", w + ".ctrl")
        pu_ = ct["pll_units"]
        if pu_ == "pu":
            kpp, kip = kpp * w0 / vdq, kip * w0 / vdq
        elif pu_ != "SI":
            raise ScenarioError(f"{w}.ctrl.pll_units: unknown value {pu_!r}")
        self.kp_pll, self.ki_pll = kpp, kip
        self.tau_pll = num(ct, "tau_pll", w + ".ctrl", nonneg=True)
        # droop
        mp = num(ct, "mp", w + ".ctrl")
        du = ct["droop_units"]
        if du == "SI":
            mp = mp * N
        elif du == "pu":
            mp = mp * w0 / self.S
        else:
            raise ScenarioError(f"{w}.ctrl.droop_units: unknown value {du!r}")
        self.mp = mp
        self.wf = num(ct, "wf", w + ".ctrl", positive=True)
        self.vff = num(ct, "vff", w + ".ctrl")
        self.dec = num(ct, "dec", w + ".ctrl")
        self.dq = ct["dq"]
        self.p_meas = ct["p_meas"]
        if self.p_meas not in ("pcc", "inv"):
            raise ScenarioError(f"{w}.ctrl.p_meas: unknown value {self.p_meas!r}")
        nq_modes = ct["nq_modes"]
        for m in nq_modes:
            if m not in MODES:
                raise ScenarioError(f"{w}.ctrl.nq_modes: unknown mode {m!r}")
        nq = num(ct, "nq", w + ".ctrl") * N
        self.nq = nq if (self.mode in nq_modes and self.d_loop == "voltage") else 0.0
        hyb_pll = self.sync == "pll" and self.d_loop == "voltage"
        self.rv = num(hp, "rv", w + ".ctrl.hpll") * N if hyb_pll else 0.0
        self.kqp = num(hp, "kqp", w + ".ctrl.hpll") if hyb_pll else 0.0
        self.wpf = num(hp, "wpf", w + ".ctrl.hpll", positive=True)
        # delay
        self.delay = dl["type"]
        if self.delay not in ("pade1", "lag1", "none"):
            raise ScenarioError(f"{w}.delay.type: unknown value {self.delay!r}")
        self.td = num(dl, "Td", w + ".delay", positive=True)
        # operating point (pu of own S)
        self.P = num(op, "P", w + ".op", 0.5)
        if "V" in op and "Q" in op:
            raise ScenarioError(f"{w}.op: give Q or V, not both")
        if "V" in op:
            self.pv, self.V = True, num(op, "V", w + ".op", positive=True)
            self.Q = None
        else:
            self.pv, self.V = False, None
            self.Q = num(op, "Q", w + ".op", 0.0)
        self.ibase = self.S / (kP * vdq)

    def layout(self, off):
        """Assign state indices from off; returns the next free index."""
        names = ["i_ld", "i_lq", "v_cd", "v_cq"]
        if self.delay != "none":
            names += ["u_d", "u_q"]
        names += ["gi_d", "gi_q"]
        if self.d_loop == "voltage":
            names.append("gv_d")
        if self.q_loop == "voltage":
            names.append("gv_q")
        if self.sync == "droop":
            names.append("w")
        else:
            names.append("w_i")
            if self.tau_pll > 0:
                names.append("w")
        if self.nq != 0.0:
            names.append("qf")
        if self.kqp != 0.0:
            names.append("pf")
        names.append("delta")
        self.names = names
        self.idx = {k: off + i for i, k in enumerate(names)}
        sc = {"v_cd": self.vdq, "v_cq": self.vdq, "u_d": self.vdq, "u_q": self.vdq,
              "gi_d": self.vdq, "gi_q": self.vdq, "w": self.w0, "w_i": self.w0,
              "qf": self.S / self.kP, "pf": self.S / self.kP, "delta": 1.0}
        self.scales = [sc.get(k, self.ibase) for k in names]
        return off + len(names)

    def set_point(self, vc, ig):
        """States and references from the PCC voltage and the current into the
        network (grid frame, SI), section 5. Returns {index: value}."""
        w0 = self.w0
        il = ig + 1j * w0 * self.cf * vc
        vi = vc + complex(self.rf, w0 * self.lf) * il
        delta0 = math.atan2(vc.imag, vc.real)
        rot = complex(math.cos(delta0), -math.sin(delta0))
        vc_c, il_c, vi_c, ig_c = vc * rot, il * rot, vi * rot, ig * rot
        meas = il_c if self.p_meas == "inv" else ig_c
        s_m = vc_c * meas.conjugate() * self.kP
        self.sp = dict(id=il_c.real, iq=il_c.imag, vd=abs(vc_c), pset=s_m.real,
                       qset=s_m.imag, id0=il_c.real)
        ix = self.idx
        x = {ix["i_ld"]: il_c.real, ix["i_lq"]: il_c.imag,
             ix["v_cd"]: vc_c.real, ix["v_cq"]: vc_c.imag, ix["delta"]: delta0}
        if "u_d" in ix:
            x[ix["u_d"]], x[ix["u_q"]] = vi_c.real, vi_c.imag
        x[ix["gi_d"]] = vi_c.real - self.vff * vc_c.real + self.dec * w0 * self.lf * il_c.imag
        x[ix["gi_q"]] = vi_c.imag - self.vff * vc_c.imag - self.dec * w0 * self.lf * il_c.real
        if "gv_d" in ix:
            x[ix["gv_d"]] = il_c.real
        if "gv_q" in ix:
            x[ix["gv_q"]] = il_c.imag
        if "w" in ix:
            x[ix["w"]] = w0
        if "w_i" in ix:
            x[ix["w_i"]] = 0.0
        if "qf" in ix:
            x[ix["qf"]] = self.sp["qset"]
        if "pf" in ix:
            x[ix["pf"]] = self.sp["pset"]
        return x

    def rhs(self, x, dx, igd, igq):
        """Device equations (section 4); igd, igq: current from the PCC into
        the network in the controller frame. Writes dx, returns nothing."""
        ix, sp, w0 = self.idx, self.sp, self.w0
        lf, rf, cf = self.lf, self.rf, self.cf
        ild, ilq, vcd, vcq = x[ix["i_ld"]], x[ix["i_lq"]], x[ix["v_cd"]], x[ix["v_cq"]]
        gid, giq = x[ix["gi_d"]], x[ix["gi_q"]]
        if self.sync == "droop":
            w = x[ix["w"]]
        else:
            w_pll = vcq * self.kp_pll + x[ix["w_i"]] + w0
            w = x[ix["w"]] if "w" in ix else w_pll
        if self.p_meas == "inv":
            md, mq = ild, ilq
        else:
            md, mq = igd, igq
        p_m = (vcd * md + vcq * mq) * self.kP
        q_m = (vcq * md - vcd * mq) * self.kP
        vd_ref = sp["vd"]
        if "qf" in ix:
            vd_ref = vd_ref + (sp["qset"] - x[ix["qf"]]) * self.nq
        if self.rv != 0.0:
            vd_ref = vd_ref - (ild - sp["id0"]) * self.rv
        if "gv_d" in ix:
            ild_ref = (vd_ref - vcd) * self.kpv + x[ix["gv_d"]]
        else:
            ild_ref = sp["id"]
        if "gv_q" in ix:
            ilq_ref = -vcq * self.kpv + x[ix["gv_q"]]
        else:
            ilq_ref = sp["iq"]
            if "pf" in ix:
                ilq_ref = ilq_ref + (x[ix["pf"]] - sp["pset"]) * self.kqp
        eid, eiq = ild_ref - ild, ilq_ref - ilq
        vsd = eid * self.kpi + gid + vcd * self.vff
        vsq = eiq * self.kpi + giq + vcq * self.vff
        if self.dec != 0.0:
            vsd = vsd - w * lf * ilq * self.dec
            vsq = vsq + w * lf * ild * self.dec
        if self.delay == "pade1":
            ud, uq = x[ix["u_d"]], x[ix["u_q"]]
            k = 2.0 / self.td
            dx[ix["u_d"]] = (vsd - ud) * k
            dx[ix["u_q"]] = (vsq - uq) * k
            vid, viq = 2 * ud - vsd, 2 * uq - vsq
        elif self.delay == "lag1":
            ud, uq = x[ix["u_d"]], x[ix["u_q"]]
            dx[ix["u_d"]] = (vsd - ud) / self.td
            dx[ix["u_q"]] = (vsq - uq) / self.td
            vid, viq = ud, uq
        else:
            vid, viq = vsd, vsq
        dx[ix["i_ld"]] = (vid - vcd - ild * rf + w * ilq * lf) / lf
        dx[ix["i_lq"]] = (viq - vcq - ilq * rf - w * ild * lf) / lf
        dx[ix["v_cd"]] = (ild - igd + w * vcq * cf) / cf
        dx[ix["v_cq"]] = (ilq - igq - w * vcd * cf) / cf
        dx[ix["gi_d"]] = eid * self.kii
        dx[ix["gi_q"]] = eiq * self.kii
        if "gv_d" in ix:
            dx[ix["gv_d"]] = (vd_ref - vcd) * self.kiv
        if "gv_q" in ix:
            dx[ix["gv_q"]] = -vcq * self.kiv
        if self.sync == "droop":
            dx[ix["w"]] = ((sp["pset"] - p_m) * self.mp + w0 - w) * self.wf
        else:
            dx[ix["w_i"]] = vcq * self.ki_pll
            if "w" in ix:
                dx[ix["w"]] = (w_pll - w) / self.tau_pll
        if "qf" in ix:
            dx[ix["qf"]] = (q_m - x[ix["qf"]]) * self.wf
        if "pf" in ix:
            dx[ix["pf"]] = (p_m - x[ix["pf"]]) * self.wpf
        dx[ix["delta"]] = w - w0


# ----------------------------------------------------------------------------
# the network

class Network:
    def __init__(self, scen):
        net = to_network(scen)
        self.raw = net
        devs_raw = net.get("devices", [])
        lines_raw = net.get("lines", [])
        buses_raw = net.get("buses", [])
        for key, lst in (("devices", devs_raw), ("lines", lines_raw), ("buses", buses_raw)):
            if not isinstance(lst, list):
                raise ScenarioError(f"{key}: expected a list")
        # common dq convention
        dqs = {}
        for i, d in enumerate(devs_raw):
            check_keys(d, DEV_KEYS, f"devices[{i}]")
            ct = preset_values(d.get("preset"))["ctrl"]
            dqs[d.get("name", f"devices[{i}]")] = d.get("ctrl", {}).get("dq", ct["dq"])
        dq_set = sorted(set(dqs.values()))
        if len(dq_set) > 1:
            first = next(iter(dqs.values()))
            odd = [n for n, v in dqs.items() if v != first][0]
            raise ScenarioError(f"devices.{odd}.ctrl.dq: {dqs[odd]!r} differs from "
                                f"{first!r} (all devices share one dq convention)")
        self.base = base = Base(net.get("base"), dq_set[0] if dq_set else "pow")
        grid = net.get("grid", {})
        check_keys(grid, GRID_KEYS, "grid")
        self.grid_bus = grid.get("bus", "grid")
        self.v_grid = num(grid, "V", "grid", 1.0, positive=True)

        # buses
        names = {}
        self.bus_C, self.bus_G = {}, {}
        for i, b in enumerate(buses_raw):
            check_keys(b, BUS_KEYS, f"buses[{i}]")
            n = b.get("name")
            if not isinstance(n, str):
                raise ScenarioError(f"buses[{i}].name: missing")
            if n in self.bus_C:
                raise ScenarioError(f"buses.{n}: duplicate bus name")
            self.bus_C[n] = num(b, "C", f"buses.{n}", 0.0, nonneg=True)
            self.bus_G[n] = num(b, "G", f"buses.{n}", 0.0, nonneg=True)
            if n == self.grid_bus and (self.bus_C[n] or self.bus_G[n]):
                raise ScenarioError(f"buses.{n}: the grid bus takes no shunt")
        known = set(self.bus_C) | {self.grid_bus}
        # devices
        self.devices = []
        dev_bus = {}
        off_bus = set()  # buses of out-of-service devices
        for i, d in enumerate(devs_raw):
            n = d.get("name")
            if not isinstance(n, str):
                raise ScenarioError(f"devices[{i}].name: missing")
            if n in names:
                raise ScenarioError(f"devices.{n}: duplicate name")
            names[n] = "device"
            bus = d.get("bus")
            if not isinstance(bus, str):
                raise ScenarioError(f"devices.{n}.bus: missing")
            if bus == self.grid_bus:
                raise ScenarioError(f"devices.{n}.bus: a device cannot sit on the grid bus")
            known.add(bus)
            ins = d.get("in_service", True)
            if not isinstance(ins, bool):
                raise ScenarioError(f"devices.{n}.in_service: expected true or false")
            dev = Device(d, base, f"devices.{n}")
            if not ins:
                off_bus.add(bus)
                continue
            if bus in dev_bus:
                raise ScenarioError(f"devices.{n}.bus: bus {bus!r} already has device "
                                    f"{dev_bus[bus]!r} (at most one per bus)")
            if self.bus_C.get(bus, 0.0) > 0:
                raise ScenarioError(f"buses.{bus}.C: a shunt C on a device bus "
                                    f"(device {n}) is an error; its capacitor is Cf")
            dev_bus[bus] = n
            self.devices.append(dev)
        # lines
        self.lines = []
        for i, l in enumerate(lines_raw):
            check_keys(l, LINE_KEYS, f"lines[{i}]")
            n = l.get("name")
            if not isinstance(n, str):
                raise ScenarioError(f"lines[{i}].name: missing")
            if n in names:
                raise ScenarioError(f"lines.{n}: duplicate name")
            names[n] = "line"
            w = f"lines.{n}"
            for end in ("from", "to"):
                if l.get(end) not in known:
                    raise ScenarioError(f"{w}.{end}: unknown bus {l.get(end)!r}")
            if l["from"] == l["to"]:
                raise ScenarioError(f"{w}: from and to are the same bus")
            if ("Zg" in l) == ("Lg" in l):
                raise ScenarioError(f"{w}: give exactly one of Zg, Lg")
            if "Rg" in l and "Rg_pu" in l:
                raise ScenarioError(f"{w}: give Rg or Rg_pu, not both")
            L = (num(l, "Zg", w, positive=True) * base.lbase if "Zg" in l
                 else num(l, "Lg", w, positive=True))
            R = (num(l, "Rg_pu", w, nonneg=True) * base.zbase if "Rg_pu" in l
                 else num(l, "Rg", w, 0.33, nonneg=True))
            ins = l.get("in_service", True)
            if not isinstance(ins, bool):
                raise ScenarioError(f"{w}.in_service: expected true or false")
            if ins:
                self.lines.append(dict(name=n, f=l["from"], t=l["to"], L=L, R=R))
        # a line whose only other end is the bus of an out-of-service device
        # (no C there, one line) is open-ended and carries nothing: drop it
        open_bus = {b for b in off_bus - set(dev_bus) if self.bus_C.get(b, 0.0) <= 0}
        while True:
            deg = {}
            for ln in self.lines:
                for b in (ln["f"], ln["t"]):
                    deg[b] = deg.get(b, 0) + 1
            dead = [ln for ln in self.lines
                    if (ln["f"] in open_bus and deg[ln["f"]] == 1)
                    or (ln["t"] in open_bus and deg[ln["t"]] == 1)]
            if not dead:
                break
            self.lines = [ln for ln in self.lines if ln not in dead]
        # active buses: grid, device buses, floating buses touched by a line
        touched = {b for ln in self.lines for b in (ln["f"], ln["t"])}
        order = [self.grid_bus] + [d.bus for d in self.devices]
        for b in sorted(touched):
            if b not in order:
                if self.bus_C.get(b, 0.0) <= 0:
                    raise ScenarioError(f"buses.{b}: a bus with no device needs a shunt C > 0")
                order.append(b)
        self.bus_names = order
        self.bix = {b: i for i, b in enumerate(order)}
        self.floating = [b for b in order[1:] if b not in dev_bus]
        # connectivity to the grid bus
        adj = {b: set() for b in order}
        for ln in self.lines:
            adj[ln["f"]].add(ln["t"])
            adj[ln["t"]].add(ln["f"])
        seen, todo = {self.grid_bus}, [self.grid_bus]
        while todo:
            for nb in adj[todo.pop()]:
                if nb not in seen:
                    seen.add(nb)
                    todo.append(nb)
        for b in order:
            if b not in seen:
                who = f"device {dev_bus[b]}" if b in dev_bus else "floating bus"
                raise ScenarioError(f"buses.{b}: no path to the grid bus ({who})")
        # state layout: devices, then lines, then floating buses
        off = 0
        scales = []
        for d in self.devices:
            off = d.layout(off)
            scales += d.scales
        self.state_names = [f"{d.name}.{k}" for d in self.devices for k in d.names]
        for ln in self.lines:
            ln["i"] = off
            off += 2
            scales += [base.ibase, base.ibase]
            self.state_names += [f"{ln['name']}.i_D", f"{ln['name']}.i_Q"]
        self.fl_idx = {}
        for b in self.floating:
            self.fl_idx[b] = off
            off += 2
            scales += [base.vdq, base.vdq]
            self.state_names += [f"{b}.v_D", f"{b}.v_Q"]
        self.n = off
        self.scales = np.array(scales)
        self.dev_of_bus = {d.bus: d for d in self.devices}

    # ------------------------------------------------------------------
    def ybus(self):
        """Static network admittance matrix at f0 (SI), over self.bus_names."""
        nb, w0 = len(self.bus_names), self.base.w0
        Y = np.zeros((nb, nb), complex)
        for ln in self.lines:
            y = 1.0 / complex(ln["R"], w0 * ln["L"])
            f, t = self.bix[ln["f"]], self.bix[ln["t"]]
            Y[f, f] += y
            Y[t, t] += y
            Y[f, t] -= y
            Y[t, f] -= y
        for b in self.bus_names[1:]:
            g = self.bus_G.get(b, 0.0)
            c = self.bus_C.get(b, 0.0) if b in self.floating else 0.0
            Y[self.bix[b], self.bix[b]] += complex(g, w0 * c)
        return Y

    def power_flow(self, max_iter=60):
        """Newton in rectangular coordinates, pu of the system base. Returns
        (bus voltages in SI dq units, final max mismatch in pu)."""
        base = self.base
        Y = self.ybus() * base.zbase  # pu
        nb = len(self.bus_names)
        m = nb - 1
        s_spec = np.zeros(nb, complex)
        pv = np.zeros(nb, bool)
        vset = np.zeros(nb)
        for d in self.devices:
            k = self.bix[d.bus]
            if d.pv:
                s_spec[k] = d.P * d.S / base.sbase
                pv[k], vset[k] = True, d.V
            else:
                s_spec[k] = complex(d.P, d.Q) * d.S / base.sbase
        v = np.ones(nb, complex) * self.v_grid
        v[pv] = vset[pv]
        nonslack = np.arange(1, nb)

        def mismatch(v):
            i = Y @ v
            s = v * np.conj(i)
            dp = (s.real - s_spec.real)[1:]
            dq = np.where(pv, np.abs(v) ** 2 - vset ** 2, s.imag - s_spec.imag)[1:]
            return np.concatenate([dp, dq]), i

        best = math.inf
        stall = 0
        for _ in range(max_iter):
            F, i = mismatch(v)
            err = np.max(np.abs(F)) if m else 0.0
            if not np.isfinite(err):
                break
            if err < 1e-15 or (err < PF_TOL and stall >= 2):
                break
            stall = stall + 1 if err >= best * 0.5 else 0
            best = min(best, err)
            # dS/de and dS/df (Wirtinger, rectangular coordinates)
            dSde = np.diag(np.conj(i)) + np.diag(v) @ np.conj(Y)
            dSdf = 1j * np.diag(np.conj(i)) - 1j * np.diag(v) @ np.conj(Y)
            dSde, dSdf = dSde[np.ix_(nonslack, nonslack)], dSdf[np.ix_(nonslack, nonslack)]
            pvn = pv[1:]
            J = np.zeros((2 * m, 2 * m))
            J[:m, :m], J[:m, m:] = dSde.real, dSdf.real
            J[m:, :m] = np.where(pvn[:, None], np.diag(2 * v[1:].real), dSde.imag)
            J[m:, m:] = np.where(pvn[:, None], np.diag(2 * v[1:].imag), dSdf.imag)
            try:
                dxv = np.linalg.solve(J, -F)
            except np.linalg.LinAlgError:
                break
            v[1:] += dxv[:m] + 1j * dxv[m:]
        F, _ = mismatch(v)
        err = float(np.max(np.abs(F))) if m else 0.0
        if not err < PF_TOL:
            who = ", ".join(d.name for d in self.devices)
            raise ScenarioError(f"power flow did not converge (mismatch {err:.3g} pu; "
                                f"devices {who}): no operating point (static transfer limit?)")
        return v * base.vdq, err

    def operating_point(self):
        """x0 (and the device references) from the power flow."""
        v, err = self.power_flow()
        self.pf_mismatch = err
        self.v_bus = v
        x0 = np.zeros(self.n)
        w0 = self.base.w0
        i_out = {b: 0j for b in self.bus_names}
        for ln in self.lines:
            i = (v[self.bix[ln["f"]]] - v[self.bix[ln["t"]]]) / complex(ln["R"], w0 * ln["L"])
            x0[ln["i"]], x0[ln["i"] + 1] = i.real, i.imag
            i_out[ln["f"]] += i
            i_out[ln["t"]] -= i
        for d in self.devices:
            vc = v[self.bix[d.bus]]
            ig = i_out[d.bus] + self.bus_G.get(d.bus, 0.0) * vc
            for k, val in d.set_point(vc, ig).items():
                x0[k] = val
        for b in self.floating:
            vb = v[self.bix[b]]
            x0[self.fl_idx[b]], x0[self.fl_idx[b] + 1] = vb.real, vb.imag
        self.x0 = x0
        return x0

    def rhs(self, x):
        """f(x) of the whole network; x has the states on axis 0 and any batch
        shape after it, real or complex."""
        w0 = self.base.w0
        dx = np.empty_like(x)
        vD, vQ = {self.grid_bus: self.v_grid * self.base.vdq}, {self.grid_bus: 0.0}
        trig = {}
        for d in self.devices:
            ix = d.idx
            delta = x[ix["delta"]]
            s, c = np.sin(delta), np.cos(delta)
            trig[d.name] = (s, c)
            vcd, vcq = x[ix["v_cd"]], x[ix["v_cq"]]
            vD[d.bus], vQ[d.bus] = c * vcd - s * vcq, s * vcd + c * vcq
        for b, k in self.fl_idx.items():
            vD[b], vQ[b] = x[k], x[k + 1]
        oD, oQ = {}, {}
        for b in self.bus_names[1:]:
            g = self.bus_G.get(b, 0.0)
            oD[b], oQ[b] = vD[b] * g, vQ[b] * g
        for ln in self.lines:
            k, L, R, f, t = ln["i"], ln["L"], ln["R"], ln["f"], ln["t"]
            iD, iQ = x[k], x[k + 1]
            dx[k] = (vD[f] - vD[t] - iD * R + iQ * (w0 * L)) / L
            dx[k + 1] = (vQ[f] - vQ[t] - iQ * R - iD * (w0 * L)) / L
            if f != self.grid_bus:
                oD[f] = oD[f] + iD
                oQ[f] = oQ[f] + iQ
            if t != self.grid_bus:
                oD[t] = oD[t] - iD
                oQ[t] = oQ[t] - iQ
        for b, k in self.fl_idx.items():
            C = self.bus_C[b]
            # oD, oQ already hold G v + i_out
            dx[k] = (-oD[b] + vQ[b] * (w0 * C)) / C
            dx[k + 1] = (-oQ[b] - vD[b] * (w0 * C)) / C
        for d in self.devices:
            s, c = trig[d.name]
            igD, igQ = oD[d.bus], oQ[d.bus]
            d.rhs(x, dx, c * igD + s * igQ, c * igQ - s * igD)
        return dx

    def jacobian(self, x0=None):
        x0 = self.x0 if x0 is None else x0
        n = self.n
        X = np.repeat(x0[:, None], n, axis=1).astype(complex)
        X[np.arange(n), np.arange(n)] += 1j * H
        F = self.rhs(X)
        return F.imag / H, F.real[:, 0]

    def eig(self):
        """Operating point, Jacobian, scaled eigenvalues, residual."""
        x0 = self.operating_point()
        A, f0 = self.jacobian(x0)
        res = float(np.max(np.abs(f0) / (self.scales * self.base.w0))) if self.n else 0.0
        if not res <= RESIDUAL_TOL:
            raise RuntimeError(f"x0 is not an equilibrium (max residual {res:.3g})")
        a_pu = A * (self.scales[None, :] / self.scales[:, None])
        ev = np.linalg.eigvals(a_pu) if self.n else np.zeros(0, complex)
        return ev, res, A


def sort_eigs(ev):
    ev = np.asarray(ev)
    return ev[np.lexsort((ev.imag, -ev.real))]


def eig_json(ev):
    return [[float(l.real), float(l.imag)] for l in sort_eigs(ev)]


def analyse(scen):
    net = Network(scen)
    ev, res, _ = net.eig()
    return net, ev, res


# ----------------------------------------------------------------------------
# explicit single-device model (sections 4-5 with i_g states and the closed-form
# operating point), used by the self-test to check the network assembly

class SingleDirect:
    def __init__(self, scen):
        net = Network(scen)  # parsing and device parameters only
        assert len(net.devices) == 1 and len(net.lines) == 1 and not net.floating
        self.d = d = net.devices[0]
        self.base = net.base
        ln = net.lines[0]
        self.L, self.R = ln["L"], ln["R"]
        self.vg = net.v_grid * net.base.vdq
        off = d.layout(0)
        self.ig = off
        self.n = off + 2
        self.scales = np.array(d.scales + [net.base.ibase] * 2)

    def operating_point(self):
        d, w0, vdq = self.d, self.base.w0, self.vg
        z = complex(self.R, w0 * self.L)
        if d.pv:
            V = d.V * self.base.vdq  # V pu of the rated Vdq
            arg = (d.P * d.S / d.kP * abs(z) ** 2 - self.R * V * V) / (vdq * V * abs(z))
            if abs(arg) > 1:
                raise ScenarioError("no operating point (static transfer limit)")
            dv = math.atan2(self.R, z.imag) + math.asin(arg)
            vc = V * complex(math.cos(dv), math.sin(dv))
        else:
            s = complex(d.P, d.Q) * d.S / d.kP
            sz = s * z.conjugate()
            b = -sz.imag / vdq
            disc = vdq * vdq - 4 * (b * b - sz.real)
            if disc < 0:
                raise ScenarioError("no operating point (static transfer limit)")
            vc = complex(0.5 * (vdq + math.sqrt(disc)), b)
        ig = (vc - vdq) / z
        x0 = np.zeros(self.n)
        for k, val in d.set_point(vc, ig).items():
            x0[k] = val
        x0[self.ig], x0[self.ig + 1] = ig.real, ig.imag
        self.vc = vc
        return x0

    def rhs(self, x):
        d, w0, L, R = self.d, self.base.w0, self.L, self.R
        dx = np.empty_like(x)
        delta = x[d.idx["delta"]]
        s, c = np.sin(delta), np.cos(delta)
        igD, igQ = x[self.ig], x[self.ig + 1]
        d.rhs(x, dx, c * igD + s * igQ, c * igQ - s * igD)
        vcd, vcq = x[d.idx["v_cd"]], x[d.idx["v_cq"]]
        vcD, vcQ = c * vcd - s * vcq, s * vcd + c * vcq
        dx[self.ig] = (vcD - self.vg - igD * R + igQ * (w0 * L)) / L
        dx[self.ig + 1] = (vcQ - igQ * R - igD * (w0 * L)) / L
        return dx

    def eig(self):
        x0 = self.operating_point()
        n = self.n
        X = np.repeat(x0[:, None], n, axis=1).astype(complex)
        X[np.arange(n), np.arange(n)] += 1j * H
        F = self.rhs(X)
        A, f0 = F.imag / H, F.real[:, 0]
        res = float(np.max(np.abs(f0) / (self.scales * self.base.w0)))
        a_pu = A * (self.scales[None, :] / self.scales[:, None])
        return np.linalg.eigvals(a_pu), res


# ----------------------------------------------------------------------------
# self-test

def match_err(a, b):
    """Largest relative distance |d| / max(1, |lambda|) of a one-to-one
    matching of the eigenvalue sets a and b (equal size), greedy on the
    sorted lists with a fallback to optimal assignment."""
    a, b = np.asarray(a), np.asarray(b)
    if len(a) != len(b):
        return math.inf
    if len(a) == 0:
        return 0.0
    cost = np.abs(a[:, None] - b[None, :]) / np.maximum(1.0, np.abs(a))[:, None]
    try:
        from scipy.optimize import linear_sum_assignment
        r, c = linear_sum_assignment(cost)
        return float(cost[r, c].max())
    except ImportError:
        used, worst = set(), 0.0
        for i in np.argsort(cost.min(axis=1)):
            j = min((j for j in range(len(b)) if j not in used), key=lambda j: cost[i, j])
            used.add(j)
            worst = max(worst, cost[i, j])
        return float(worst)


def contains_err(big, small):
    """Largest relative distance from each eigenvalue of `small` to a distinct
    eigenvalue of `big` (the small spectrum contained in the big one)."""
    big, small = np.asarray(big), np.asarray(small)
    cost = np.abs(small[:, None] - big[None, :]) / np.maximum(1.0, np.abs(small))[:, None]
    from scipy.optimize import linear_sum_assignment
    r, c = linear_sum_assignment(cost)
    return float(cost[r, c].max())


def single_file(preset, mode, **extra):
    """An explicit single-device scenario (section 9 form) with the preset's
    values written out (the Rust reader takes no "preset" key)."""
    v = preset_values(preset)
    s = {"mode": mode, "Zg": MODE_ZG[mode], "Rg": 0.33,
         "base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
         "filter": v["filter"], "ctrl": v["ctrl"], "delay": v["delay"], "op": v["op"]}
    s.update(extra)
    return s


def ring4():
    """The timing scenario: GFL, GFM, HYB_DROOP on a ring of three buses fed
    by the grid, HYB_PLL on a spur (56 states)."""
    dev = lambda name, bus, mode, S, op: {"name": name, "bus": bus, "mode": mode,
                                          "preset": "paper-demo", "S": S, "op": op}
    return {"base": {"Vg": 200, "Vg_kind": "ll_rms", "Sbase": 1500, "f0": 50},
            "grid": {"bus": "grid", "V": 1.0},
            "buses": [{"name": "B3", "G": 0.005}],
            "devices": [dev("gfl", "B1", "GFL", 1500, {"P": 0.5, "Q": 0.0}),
                        dev("gfm", "B2", "GFM", 1500, {"P": 0.4, "V": 1.0}),
                        dev("hdr", "B3", "HYB_DROOP", 1000, {"P": 0.3, "Q": 0.05}),
                        dev("hpl", "B4", "HYB_PLL", 800, {"P": 0.5, "Q": 0.0})],
            "lines": [{"name": "Lfeed", "from": "B1", "to": "grid", "Zg": 0.3, "Rg": 0.33},
                      {"name": "L12", "from": "B1", "to": "B2", "Zg": 0.1, "Rg": 0.1},
                      {"name": "L23", "from": "B2", "to": "B3", "Zg": 0.15, "Rg": 0.15},
                      {"name": "L31", "from": "B3", "to": "B1", "Zg": 0.12, "Rg": 0.1},
                      {"name": "L24", "from": "B4", "to": "B2", "Zg": 0.2, "Rg": 0.2}]}


def selftest():
    ok = True
    report = []

    def check(name, val, tol):
        nonlocal ok
        good = bool(val <= tol)
        ok &= good
        report.append((name, float(val), tol, good))
        print(f"{'PASS' if good else 'FAIL'}  {name}: {val:.3e} (tol {tol:g})", file=sys.stderr)

    presets = ["paper-demo", "paper-literal"]
    modes = list(MODES)
    # 1. single-device scenario = its explicit one-device network = the
    #    closed-form section-5 model with i_g states
    worst_net, worst_direct, worst_jac = 0.0, 0.0, 0.0
    for pr in presets:
        for mode in modes:
            for op in ({"P": 0.5, "Q": 0.0}, {"P": 0.4, "Q": 0.1}, {"P": 0.3, "V": 1.02}):
                single = single_file(pr, mode, op=op)
                _, e1, _ = analyse(single)
                explicit = {
                    "base": single["base"], "grid": {"bus": "slack", "V": 1.0},
                    "buses": [{"name": "P1", "G": 0.0}],
                    "devices": [{"name": "u", "bus": "P1", "mode": mode, "preset": pr,
                                 "S": 1500, "S_ref": 1500, "op": op}],
                    "lines": [{"name": "Lx", "from": "slack", "to": "P1",
                               "Lg": MODE_ZG[mode] * Base(None, "pow").lbase,
                               "Rg_pu": 0.33 / Base(None, "pow").zbase}]}
                _, e2, _ = analyse(explicit)
                e3, r3 = SingleDirect(single).eig()
                worst_net = max(worst_net, match_err(e1, e2))
                worst_direct = max(worst_direct, match_err(e1, e3), r3)
            # Jacobian: complex step vs central differences
            net = Network(single_file(pr, mode))
            net.operating_point()
            A, _ = net.jacobian()
            h = 1e-6 * np.maximum(np.abs(net.x0), net.scales * 1e-3)
            Ac = np.empty_like(A)
            for j in range(net.n):
                xp, xm = net.x0.copy(), net.x0.copy()
                xp[j] += h[j]
                xm[j] -= h[j]
                Ac[:, j] = (net.rhs(xp) - net.rhs(xm)) / (2 * h[j])
            S = net.scales
            Ap, Acp = A * S[None, :] / S[:, None], Ac * S[None, :] / S[:, None]
            worst_jac = max(worst_jac, float(np.max(np.abs(Ap - Acp)) / np.max(np.abs(Ap))))
    check("single-device file == explicit one-device network (8 cases x 3 ops)", worst_net, 1e-9)
    check("network path == closed-form section-5 single-device model", worst_direct, 1e-9)
    check("complex-step Jacobian vs central differences (rel. to max|A|)", worst_jac, 1e-6)

    # 2. two devices each on their own line to the grid: union of spectra
    worst = 0.0
    for pr in presets:
        for m1, m2, z1, z2, s1, s2 in (("GFL", "GFM", 0.6, 0.15, 1500, 800),
                                       ("HYB_PLL", "HYB_DROOP", 0.5, 0.2, 2500, 1500),
                                       ("GFM", "GFL", 0.25, 0.3, 700, 3000)):
            net = {"devices": [
                {"name": "a", "bus": "A", "mode": m1, "preset": pr, "S": s1, "op": {"P": 0.4, "Q": 0.05}},
                {"name": "b", "bus": "B", "mode": m2, "preset": pr, "S": s2, "op": {"P": 0.3, "V": 1.01}}],
                "buses": [{"name": "A", "G": 0.004}],
                "lines": [{"name": "la", "from": "A", "to": "grid", "Zg": z1, "Rg": 0.2},
                          {"name": "lb", "from": "grid", "to": "B", "Zg": z2, "Rg": 0.4}]}
            _, e, _ = analyse(net)
            ea = analyse({"devices": [net["devices"][0]], "buses": net["buses"],
                          "lines": [net["lines"][0]]})[1]
            eb = analyse({"devices": [net["devices"][1]], "lines": [net["lines"][1]]})[1]
            worst = max(worst, match_err(e, np.concatenate([ea, eb])))
    check("two devices on own lines == union of single spectra (6 cases)", worst, 1e-9)

    # 3. aggregation identity: N copies at S_ref/N behind N Za to a floating
    #    bus fed through Zb contain the spectrum of one device at S_ref behind Za
    worst = 0.0
    for pr in presets:
        for mode in modes:
            for N in (2, 3):
                za, ra, zb, rb = 0.1, 0.1, 0.3, 0.25
                fl = {"name": "B0", "C": 1e-5, "G": 0.002}
                dev = {"mode": mode, "preset": pr, "S_ref": 1500, "op": {"P": 0.45, "Q": 0.05}}
                one = {"buses": [fl],
                       "devices": [dict(dev, name="d", bus="D", S=1500)],
                       "lines": [{"name": "a", "from": "D", "to": "B0", "Zg": za, "Rg": ra},
                                 {"name": "feed", "from": "B0", "to": "grid", "Zg": zb, "Rg": rb}]}
                many = {"buses": [fl],
                        "devices": [dict(dev, name=f"d{k}", bus=f"D{k}", S=1500 / N)
                                    for k in range(N)],
                        "lines": [{"name": f"a{k}", "from": f"D{k}", "to": "B0",
                                   "Zg": N * za, "Rg": N * ra} for k in range(N)]
                        + [{"name": "feed", "from": "B0", "to": "grid", "Zg": zb, "Rg": rb}]}
                _, e1, _ = analyse(one)
                _, eN, _ = analyse(many)
                worst = max(worst, contains_err(eN, e1))
    check("aggregation identity, N = 2, 3, four modes, both presets", worst, 1e-9)

    # 4. power flow mismatch, PQ and PV, radial and meshed
    worst, worst_v = 0.0, 0.0
    radial = {"buses": [{"name": "F", "C": 1.2e-5, "G": 0.003}, {"name": "B2", "G": 0.01}],
              "devices": [
                  {"name": "g1", "bus": "B1", "mode": "GFL", "preset": "paper-demo", "S": 2000,
                   "op": {"P": 0.5, "Q": 0.1}},
                  {"name": "g2", "bus": "B2", "mode": "GFM", "preset": "paper-demo", "S": 1000,
                   "op": {"P": 0.3, "V": 1.02}},
                  {"name": "g3", "bus": "B3", "mode": "HYB_PLL", "preset": "paper-demo", "S": 700,
                   "op": {"P": 0.6, "Q": -0.1}}],
              "lines": [{"name": "l1", "from": "B1", "to": "F", "Zg": 0.2, "Rg": 0.2},
                        {"name": "l2", "from": "B2", "to": "F", "Zg": 0.1, "Rg": 0.1},
                        {"name": "l3", "from": "B3", "to": "B1", "Zg": 0.15, "Rg": 0.3},
                        {"name": "feed", "from": "F", "to": "grid", "Zg": 0.3, "Rg": 0.33}]}
    meshed = copy.deepcopy(radial)
    meshed["lines"] += [{"name": "m1", "from": "B3", "to": "B2", "Zg": 0.25, "Rg": 0.2},
                        {"name": "m2", "from": "B1", "to": "grid", "Zg": 0.35, "Rg": 0.4},
                        {"name": "feed2", "from": "F", "to": "grid", "Zg": 0.4, "Rg": 0.1}]
    for case in (radial, meshed):
        net = Network(case)
        v, err = net.power_flow()
        worst = max(worst, err)
        # independent recheck of the solution in SI: powers at each device
        i = net.ybus() @ v
        for d in net.devices:
            k = net.bix[d.bus]
            s = v[k] * np.conj(i[k]) * net.base.kp / d.S
            worst = max(worst, abs(s.real - d.P) * d.S / net.base.sbase)
            if d.pv:
                worst_v = max(worst_v, abs(abs(v[k]) / net.base.vdq - d.V))
            else:
                worst = max(worst, abs(s.imag - d.Q) * d.S / net.base.sbase)
        for b in net.floating:
            worst = max(worst, abs(i[net.bix[b]] * np.conj(v[net.bix[b]])) / net.base.sbase)
        ev, res, _ = net.eig()
        worst_res = res
        check(f"x0 residual ({'meshed' if case is meshed else 'radial'}, {net.n} states)", res, 1e-12)
    check("power flow mismatch, PQ + PV, radial + meshed (pu)", worst, 1e-12)
    check("PV voltage magnitude error (pu)", worst_v, 1e-12)
    del worst_res

    # 5. in_service: an out-of-service line / device is the same as leaving it out
    base_case = copy.deepcopy(meshed)
    with_out = copy.deepcopy(meshed)
    with_out["lines"].append({"name": "extra", "from": "B2", "to": "grid", "Zg": 0.2,
                              "in_service": False})
    with_out["devices"].append({"name": "g4", "bus": "B4", "mode": "GFM", "in_service": False})
    e1, e2 = analyse(base_case)[1], analyse(with_out)[1]
    check("out-of-service line and device == left out", match_err(e1, e2), 1e-12)

    # 6. bad input is a typed error naming the key / bus / device
    bad = {
        "unknown key": (dict(meshed, foo=1), "foo"),
        "unknown bus": (dict(meshed, lines=meshed["lines"] + [
            {"name": "lz", "from": "B1", "to": "nowhere", "Zg": 0.1}]), "nowhere"),
        "duplicate name": (dict(meshed, lines=meshed["lines"] + [meshed["lines"][0]]), "l1"),
        "C on device bus": (dict(meshed, buses=meshed["buses"] + [{"name": "B1", "C": 1e-5}]), "B1"),
        "floating bus without C": (dict(meshed, buses=[{"name": "F", "G": 0.01}]), "F"),
        "dq mix": (dict(meshed, devices=meshed["devices"][:2] + [
            dict(meshed["devices"][2], ctrl={"dq": "amp"})]), "g3"),
        "infeasible": (dict(meshed, devices=[dict(d, S=30000) for d in meshed["devices"]]), "g1"),
    }
    n_bad = 0
    for what, (case, token) in bad.items():
        try:
            Network(case).eig()
            print(f"FAIL  {what}: no error", file=sys.stderr)
        except ScenarioError as e:
            if token in str(e):
                n_bad += 1
            else:
                print(f"FAIL  {what}: error does not name {token!r}: {e}", file=sys.stderr)
    check(f"bad inputs rejected with a named error ({n_bad}/{len(bad)})",
          float(len(bad) - n_bad), 0.0)
    print(json.dumps({"selftest": "pass" if ok else "FAIL",
                      "checks": [{"name": n, "value": v, "tol": t, "pass": g}
                                 for n, v, t, g in report]}))
    return 0 if ok else 1


# ----------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("file", nargs="?", help="scenario JSON (- for stdin)")
    ap.add_argument("--sweep", nargs=4, metavar=("PATH", "FROM", "TO", "N"))
    ap.add_argument("--timing", action="store_true", help="loop time to stderr")
    ap.add_argument("--preset", help="single device from preset defaults (with --mode)")
    ap.add_argument("--mode", default="GFL", choices=list(MODES))
    ap.add_argument("--emit-single", nargs=2, metavar=("PRESET", "MODE"),
                    help="print an explicit single-device scenario and exit")
    ap.add_argument("--emit-ring4", action="store_true",
                    help="print the 4-device timing scenario and exit")
    ap.add_argument("--selftest", action="store_true")
    ap.add_argument("--no-output", action="store_true")
    args = ap.parse_args()

    if args.selftest:
        return selftest()
    if args.emit_ring4:
        json.dump(ring4(), sys.stdout, indent=1)
        sys.stdout.write("\n")
        return 0
    if args.emit_single:
        json.dump(single_file(*args.emit_single), sys.stdout)
        sys.stdout.write("\n")
        return 0
    try:
        if args.preset:
            scen = single_file(args.preset, args.mode)
        elif args.file:
            text = sys.stdin.read() if args.file == "-" else open(args.file).read()
            scen = json.loads(text)
        else:
            ap.error("give FILE, --preset or --selftest")
        if not args.sweep:
            t0 = time.perf_counter()
            net, ev, res = analyse(scen)
            t1 = time.perf_counter()
            if args.timing:
                print(json.dumps({"n_states": net.n, "loop_s": t1 - t0}), file=sys.stderr)
            if not args.no_output:
                json.dump({"eigenvalues": eig_json(ev), "n_states": net.n,
                           "max_residual": res, "states": net.state_names}, sys.stdout)
                sys.stdout.write("\n")
            return 0
        path, a, b, n = args.sweep
        a, b, n = float(a), float(b), int(n)
        values = [a + (b - a) * i / (n - 1) for i in range(n)] if n > 1 else [a]
        net0 = to_network(scen)
        Network(net0)  # validate once
        points = []
        t0 = time.perf_counter()
        for val in values:
            s = copy.deepcopy(net0)
            set_path(s, path, val)
            try:
                net, ev, res = analyse(s)
                points.append({"value": val, "eigenvalues": ev, "n_states": net.n,
                               "max_residual": res})
            except ScenarioError as e:  # no operating point at this value
                points.append({"value": val, "eigenvalues": None, "error": str(e)})
        t1 = time.perf_counter()
        if args.timing:
            print(json.dumps({"path": path, "n": n, "loop_s": t1 - t0,
                              "per_point_us": (t1 - t0) / n * 1e6,
                              "n_states": points[0].get("n_states")}), file=sys.stderr)
        if not args.no_output:
            for p in points:
                if p["eigenvalues"] is not None:
                    p["eigenvalues"] = eig_json(p["eigenvalues"])
            json.dump({"path": path, "points": points}, sys.stdout)
            sys.stdout.write("\n")
        return 0
    except ScenarioError as e:
        print(f"network.py: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
