//! SimplusGT's default 4-bus case (MODEL.md section 13) written out in pu
//! for the tests: machines at shunt buses, RL lines (ratio T at the from
//! end), a static power flow, the joint state equation.
#![allow(dead_code)]

use super::W0;
use hvc::model::apparatus::{GflParams, GfmParams, Machine, MachineParams, SgParams};
use hvc::model::{Dynamics, Scalar};
use nalgebra::{DMatrix, DVector};
use num_complex::Complex64;

pub struct Line {
    pub from: usize,
    pub to: usize,
    pub z: Complex64,
    pub t: f64,
}

pub struct FourBus {
    pub machines: Vec<Machine>,
    /// First state of each machine.
    pub offsets: Vec<usize>,
    /// Shunt `G + j W0 C` per bus, pu.
    pub shunts: Vec<Complex64>,
    pub lines: Vec<Line>,
    /// First bus-voltage state; then the line currents.
    pub v0: usize,
    pub i0: usize,
    pub n: usize,
    pub scales: Vec<f64>,
}

enum Kind {
    Slack(f64, f64),
    Pv(f64, f64),
    Pq(f64, f64),
}

fn c(re: f64, im: f64) -> Complex64 {
    Complex64::new(re, im)
}

/// The default case; returns the system and its equilibrium.
pub fn default_case() -> (FourBus, Vec<f64>) {
    let shunts = vec![c(0.6, 1e-5), c(0.6, 1e-5), c(0.75, 1e-5), c(0.05, 1e-5)];
    let z = c(0.01, 0.3);
    let lines = vec![
        Line { from: 0, to: 1, z, t: 1.0 },
        Line { from: 1, to: 2, z, t: 1.0 },
        Line { from: 2, to: 0, z, t: 1.0 },
        Line { from: 2, to: 3, z, t: 0.99 },
    ];
    let kinds = [Kind::Slack(1.0, 0.0), Kind::Pv(0.5, 1.0), Kind::Pv(0.5, 1.0), Kind::Pq(0.5, -0.2)];
    let params = [
        MachineParams::Sg(SgParams::default()),
        MachineParams::Sg(SgParams::default()),
        MachineParams::Gfm(GfmParams::default()),
        MachineParams::Gfl(GflParams::default()),
    ];
    // Ybus.
    let nb = 4;
    let mut y = vec![vec![c(0.0, 0.0); nb]; nb];
    for (k, s) in shunts.iter().enumerate() {
        y[k][k] += s;
    }
    for l in &lines {
        let yl = 1.0 / l.z;
        y[l.from][l.from] += yl / (l.t * l.t);
        y[l.to][l.to] += yl;
        y[l.from][l.to] -= yl / l.t;
        y[l.to][l.from] -= yl / l.t;
    }
    // Unknowns: angle of every non-slack bus, magnitude of every PQ bus.
    let volt = |u: &[f64]| -> Vec<Complex64> {
        let mut j = 0;
        let mut v = vec![];
        for k in &kinds {
            v.push(match *k {
                Kind::Slack(m, a) => Complex64::from_polar(m, a),
                Kind::Pv(_, m) => {
                    j += 1;
                    Complex64::from_polar(m, u[j - 1])
                }
                Kind::Pq(..) => {
                    j += 2;
                    Complex64::from_polar(u[j - 1], u[j - 2])
                }
            });
        }
        v
    };
    let inj = |v: &[Complex64]| -> Vec<Complex64> {
        (0..nb).map(|k| v[k] * (0..nb).map(|j| y[k][j] * v[j]).sum::<Complex64>().conj()).collect()
    };
    let mismatch = |u: &[f64]| -> Vec<f64> {
        let v = volt(u);
        let s = inj(&v);
        let mut out = vec![];
        for (k, kind) in kinds.iter().enumerate() {
            match *kind {
                Kind::Slack(..) => {}
                Kind::Pv(p, _) => out.push(s[k].re - p),
                Kind::Pq(p, q) => {
                    out.push(s[k].re - p);
                    out.push(s[k].im - q);
                }
            }
        }
        out
    };
    let mut u = vec![0.0, 0.0, 0.0, 1.0];
    for _ in 0..30 {
        let f0 = mismatch(&u);
        let m = u.len();
        let mut jac = DMatrix::zeros(m, m);
        for j in 0..m {
            let mut up = u.clone();
            up[j] += 1e-7;
            let fp = mismatch(&up);
            for i in 0..m {
                jac[(i, j)] = (fp[i] - f0[i]) / 1e-7;
            }
        }
        let du = jac.lu().solve(&DVector::from_vec(f0.clone())).unwrap();
        for j in 0..m {
            u[j] -= du[j];
        }
        if f0.iter().all(|e| e.abs() < 1e-13) {
            break;
        }
    }
    let v = volt(&u);
    let s = inj(&v);
    let mut machines = vec![];
    let mut offsets = vec![];
    let mut x0 = vec![];
    let mut scales = vec![];
    for k in 0..nb {
        let i_load = -(s[k] / v[k]).conj();
        let (m, x) = Machine::init(&params[k], W0, v[k], i_load);
        offsets.push(x0.len());
        x0.extend(x);
        scales.extend(m.scales());
        machines.push(m);
    }
    let v0 = x0.len();
    for vk in &v {
        x0.extend([vk.re, vk.im]);
        scales.extend([1.0, 1.0]);
    }
    let i0 = x0.len();
    for l in &lines {
        let i = (v[l.from] / l.t - v[l.to]) / l.z;
        x0.extend([i.re, i.im]);
        scales.extend([1.0, 1.0]);
    }
    let n = x0.len();
    (FourBus { machines, offsets, shunts, lines, v0, i0, n, scales }, x0)
}

impl Dynamics for FourBus {
    fn dim(&self) -> usize {
        self.n
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        let nb = self.shunts.len();
        let v: Vec<[T; 2]> = (0..nb).map(|k| [x[self.v0 + 2 * k], x[self.v0 + 2 * k + 1]]).collect();
        let mut out: Vec<[T; 2]> = vec![[T::cst(0.0), T::cst(0.0)]; nb];
        for (k, m) in self.machines.iter().enumerate() {
            let o = self.offsets[k];
            let xm = &x[o..o + m.n()];
            m.rhs(xm, v[k], &mut dx[o..o + m.n()]);
            let i = m.current(xm);
            out[k] = [out[k][0] + i[0], out[k][1] + i[1]];
        }
        for (j, l) in self.lines.iter().enumerate() {
            let o = self.i0 + 2 * j;
            let i = [x[o], x[o + 1]];
            out[l.from] = [out[l.from][0] + i[0] / l.t, out[l.from][1] + i[1] / l.t];
            out[l.to] = [out[l.to][0] - i[0], out[l.to][1] - i[1]];
            let lw = l.z.im / W0;
            let vf = [v[l.from][0] / l.t, v[l.from][1] / l.t];
            dx[o] = (vf[0] - v[l.to][0] - i[0] * l.z.re + i[1] * l.z.im) / lw;
            dx[o + 1] = (vf[1] - v[l.to][1] - i[1] * l.z.re - i[0] * l.z.im) / lw;
        }
        for (k, y) in self.shunts.iter().enumerate() {
            let o = self.v0 + 2 * k;
            let cap = y.im / W0;
            dx[o] = (-out[k][0] - v[k][0] * y.re + v[k][1] * y.im) / cap;
            dx[o + 1] = (-out[k][1] - v[k][1] * y.re - v[k][0] * y.im) / cap;
        }
    }
}
