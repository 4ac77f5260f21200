//! The closed-loop state equation `f(x)`: control parts assembled per mode,
//! the LC filter and the line. This is the only copy of the dynamics; the
//! operating point, the Jacobian, the admittance and the time-domain runs
//! all evaluate it.

use super::mode::{AxisLoop, SyncKind};
use super::params::{DelayKind, Params, PowerPoint};
use super::plant::{filter_rhs, line_rhs};
use super::scalar::Scalar;
use super::Dynamics;

/// Where each state sits in `x`. Optional parts have `None`.
#[derive(Clone, Debug, PartialEq)]
pub struct StateLayout {
    /// Inverter-side current `i_ld, i_lq` (A, controller frame).
    pub il: usize,
    /// Capacitor (PCC) voltage `v_cd, v_cq` (V, controller frame).
    pub vc: usize,
    /// Delay states `u_d, u_q` (V).
    pub u: Option<usize>,
    /// Current-PI integrators `gi_d, gi_q` (V).
    pub gi: usize,
    /// Voltage-PI integrator of the d axis (A), if voltage controlled.
    pub gv_d: Option<usize>,
    /// Voltage-PI integrator of the q axis (A), if voltage controlled.
    pub gv_q: Option<usize>,
    /// Droop: frequency `w` (rad/s). PLL: integrator `w_i` (rad/s).
    pub sync: usize,
    /// PLL output filter state `w` (rad/s), if `tau_pll > 0`.
    pub w_pll: Option<usize>,
    /// Q-V droop filtered reactive power `qf` (W-like dq units).
    pub qf: Option<usize>,
    /// HYB_PLL filtered active power `pf`.
    pub pf: Option<usize>,
    /// Angle of the controller frame relative to the grid frame (rad).
    pub delta: usize,
    /// Line current `i_gD, i_gQ` (A, grid frame); always the last two.
    pub ig: usize,
    /// Total number of states.
    pub n: usize,
    /// State names, in order.
    pub names: Vec<&'static str>,
}

impl StateLayout {
    /// The layout for a parameter set, in the order of MODEL.md section 3.
    pub fn new(p: &Params) -> StateLayout {
        let mut names: Vec<&'static str> = Vec::with_capacity(18);
        let mut push = |n: &'static str| {
            names.push(n);
            names.len() - 1
        };
        let il = push("i_ld");
        push("i_lq");
        let vc = push("v_cd");
        push("v_cq");
        let u = (p.delay != DelayKind::None).then(|| {
            let i = push("u_d");
            push("u_q");
            i
        });
        let gi = push("gi_d");
        push("gi_q");
        let gv_d = (p.mode.d_loop == AxisLoop::Voltage).then(|| push("gv_d"));
        let gv_q = (p.mode.q_loop == AxisLoop::Voltage).then(|| push("gv_q"));
        let (sync, w_pll) = match p.mode.sync {
            SyncKind::Droop => (push("w"), None),
            SyncKind::Pll => {
                let wi = push("w_i");
                (wi, (p.gains.tau_pll > 0.0).then(|| push("w_pll")))
            }
        };
        let qf = (p.gains.nq > 0.0).then(|| push("qf"));
        let pf = (p.gains.kqp != 0.0).then(|| push("pf"));
        let delta = push("delta");
        let ig = push("i_gD");
        push("i_gQ");
        let n = names.len();
        StateLayout { il, vc, u, gi, gv_d, gv_q, sync, w_pll, qf, pf, delta, ig, n, names }
    }

    /// Typical magnitude of each state (A, V, rad/s, rad, W), used to scale
    /// the state matrix to per unit before the eigen solve and to judge
    /// residuals.
    pub fn scales(&self, p: &Params) -> Vec<f64> {
        let b = &p.base;
        let mut s = vec![b.idq; self.n];
        let mut set = |i: Option<usize>, v: f64| {
            if let Some(i) = i {
                s[i] = v;
            }
        };
        set(Some(self.vc), b.vdq);
        set(Some(self.vc + 1), b.vdq);
        set(self.u, b.vdq);
        set(self.u.map(|i| i + 1), b.vdq);
        set(Some(self.gi), b.vdq);
        set(Some(self.gi + 1), b.vdq);
        set(Some(self.sync), b.w0);
        set(self.w_pll, b.w0);
        set(self.qf, b.sbase / b.kp);
        set(self.pf, b.sbase / b.kp);
        set(Some(self.delta), 1.0);
        s
    }
}

/// References frozen at the operating point (MODEL.md section 5).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Setpoints {
    /// Current references of current-controlled axes, A.
    pub id: f64,
    pub iq: f64,
    /// d-axis voltage reference, V.
    pub vd: f64,
    /// Active and reactive power setpoints, dq units (`kp` included), W/var.
    pub pset: f64,
    pub qset: f64,
    /// d-axis inductor current at the operating point (virtual resistance), A.
    pub id0: f64,
}

/// The closed-loop system: parameters, layout and frozen setpoints.
#[derive(Clone, Debug, PartialEq)]
pub struct InverterSystem {
    pub params: Params,
    pub layout: StateLayout,
    pub setpoints: Setpoints,
}

/// Signals the control parts share, computed once per evaluation.
struct Signals<T> {
    w: T,
    p_m: T,
    q_m: T,
}

impl InverterSystem {
    /// The device part (everything but the line): derivatives of
    /// `x[..n-2]`, given the line current `ig` in the grid frame. Also used
    /// for the port admittance, where `ig` is the input.
    pub fn device_rhs<T: Scalar>(&self, x: &[T], ig: [T; 2], dx: &mut [T]) {
        let p = &self.params;
        let g = &p.gains;
        let l = &self.layout;
        let sp = &self.setpoints;
        let w0 = p.base.w0;
        let il = [x[l.il], x[l.il + 1]];
        let vc = [x[l.vc], x[l.vc + 1]];
        let delta = x[l.delta];
        let (s, c) = (delta.sin(), delta.cos());
        let ig_c = [c * ig[0] + s * ig[1], c * ig[1] - s * ig[0]];

        let sig = self.signals(x, il, vc, ig_c);
        let w = sig.w;

        // d-axis and q-axis current references.
        let mut vd_ref = T::cst(sp.vd);
        if let Some(qf) = l.qf {
            vd_ref = vd_ref + (T::cst(sp.qset) - x[qf]) * g.nq;
        }
        if g.rv != 0.0 {
            vd_ref = vd_ref - (il[0] - sp.id0) * g.rv;
        }
        let il_ref_d = match l.gv_d {
            Some(k) => (vd_ref - vc[0]) * g.kpv + x[k],
            None => T::cst(sp.id),
        };
        let il_ref_q = match l.gv_q {
            Some(k) => (-vc[1]) * g.kpv + x[k],
            None => match l.pf {
                Some(k) => (x[k] - sp.pset) * g.kqp + sp.iq,
                None => T::cst(sp.iq),
            },
        };
        let e_i = [il_ref_d - il[0], il_ref_q - il[1]];
        let v_star = [
            e_i[0] * g.kpi + x[l.gi] + vc[0] * g.vff - w * il[1] * (g.dec * p.filter.lf),
            e_i[1] * g.kpi + x[l.gi + 1] + vc[1] * g.vff + w * il[0] * (g.dec * p.filter.lf),
        ];
        let vi = match (p.delay, l.u) {
            (DelayKind::Pade1, Some(u)) => {
                let k = 2.0 / p.td;
                dx[u] = (v_star[0] - x[u]) * k;
                dx[u + 1] = (v_star[1] - x[u + 1]) * k;
                [x[u] * 2.0 - v_star[0], x[u + 1] * 2.0 - v_star[1]]
            }
            (DelayKind::Lag1, Some(u)) => {
                dx[u] = (v_star[0] - x[u]) / p.td;
                dx[u + 1] = (v_star[1] - x[u + 1]) / p.td;
                [x[u], x[u + 1]]
            }
            _ => v_star,
        };

        let df = filter_rhs(&p.filter, il, vc, vi, ig_c, w);
        dx[l.il..l.il + 2].copy_from_slice(&df[..2]);
        dx[l.vc..l.vc + 2].copy_from_slice(&df[2..]);
        dx[l.gi] = e_i[0] * g.kii;
        dx[l.gi + 1] = e_i[1] * g.kii;
        if let Some(k) = l.gv_d {
            dx[k] = (vd_ref - vc[0]) * g.kiv;
        }
        if let Some(k) = l.gv_q {
            dx[k] = (-vc[1]) * g.kiv;
        }
        match p.mode.sync {
            SyncKind::Droop => {
                let k = l.sync;
                dx[k] = ((-sig.p_m + sp.pset) * g.mp + w0 - x[k]) * g.wf;
            }
            SyncKind::Pll => {
                dx[l.sync] = vc[1] * g.ki_pll;
                if let Some(k) = l.w_pll {
                    dx[k] = (vc[1] * g.kp_pll + x[l.sync] + w0 - x[k]) / g.tau_pll;
                }
            }
        }
        if let Some(k) = l.qf {
            dx[k] = (sig.q_m - x[k]) * g.wf;
        }
        if let Some(k) = l.pf {
            dx[k] = (sig.p_m - x[k]) * g.wpf;
        }
        dx[l.delta] = w - w0;
    }

    fn signals<T: Scalar>(&self, x: &[T], il: [T; 2], vc: [T; 2], ig_c: [T; 2]) -> Signals<T> {
        let p = &self.params;
        let l = &self.layout;
        let w = match p.mode.sync {
            SyncKind::Droop => x[l.sync],
            SyncKind::Pll => match l.w_pll {
                Some(k) => x[k],
                None => vc[1] * p.gains.kp_pll + x[l.sync] + p.base.w0,
            },
        };
        let i_m = match p.p_meas {
            PowerPoint::Pcc => ig_c,
            PowerPoint::Inverter => il,
        };
        let kp = p.base.kp;
        Signals { w, p_m: (vc[0] * i_m[0] + vc[1] * i_m[1]) * kp, q_m: (vc[1] * i_m[0] - vc[0] * i_m[1]) * kp }
    }

    /// The PCC voltage in the grid frame `[v_cD, v_cQ]`.
    pub fn pcc_voltage_grid<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        let l = &self.layout;
        let (vcd, vcq) = (x[l.vc], x[l.vc + 1]);
        let delta = x[l.delta];
        let (s, c) = (delta.sin(), delta.cos());
        [c * vcd - s * vcq, s * vcd + c * vcq]
    }

    /// Active and reactive power at the measurement point (W, var in dq
    /// units including `kp`), and the controller frequency (rad/s).
    pub fn power_and_frequency(&self, x: &[f64]) -> (f64, f64, f64) {
        let l = &self.layout;
        let il = [x[l.il], x[l.il + 1]];
        let vc = [x[l.vc], x[l.vc + 1]];
        let (s, c) = x[l.delta].sin_cos();
        let ig = [x[l.ig], x[l.ig + 1]];
        let ig_c = [c * ig[0] + s * ig[1], c * ig[1] - s * ig[0]];
        let sig = self.signals(x, il, vc, ig_c);
        (sig.p_m, sig.q_m, sig.w)
    }
}

impl Dynamics for InverterSystem {
    fn dim(&self) -> usize {
        self.layout.n
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        let k = self.layout.ig;
        let ig = [x[k], x[k + 1]];
        self.device_rhs(x, ig, dx);
        let vc = self.pcc_voltage_grid(x);
        let p = &self.params;
        let d = line_rhs(&p.line, p.base.w0, p.base.vdq, vc, ig);
        dx[k] = d[0];
        dx[k + 1] = d[1];
    }
}
