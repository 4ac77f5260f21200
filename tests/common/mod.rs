//! Shared test harness: a SimplusGT apparatus at a shunt bus fed from a
//! stiff source behind a series RL (pu, global frame at `W0`).
#![allow(dead_code)]

use hvc::model::apparatus::Machine;
use hvc::model::{Dynamics, Scalar};
use num_complex::Complex64;
use std::f64::consts::PI;

pub const W0: f64 = 2.0 * PI * 50.0;

/// The bus shunt `G + j B` (pu): bus 3 of the default case's `G`, a
/// susceptance large enough to keep the bus poles moderate.
pub const SHUNT: Complex64 = Complex64::new(0.75, 1e-3);

/// An apparatus at a shunt bus `G || C` fed from a stiff source `E` behind
/// a series RL. States: the apparatus's, then the bus voltage, then the
/// source current (global frame, pu).
pub struct StiffSource {
    pub m: Machine,
    pub e: [f64; 2],
    /// Series RL, pu (`x = W0 L`).
    pub r: f64,
    pub x: f64,
    /// Bus shunt, pu (`b = W0 C`).
    pub g: f64,
    pub b: f64,
}

impl StiffSource {
    /// The source and the whole state that put the apparatus (states `xm`)
    /// at bus voltage `v` drawing `i`, behind `z`, with the shunt `y`.
    pub fn at(
        m: Machine,
        xm: Vec<f64>,
        v: Complex64,
        i: Complex64,
        z: Complex64,
        y: Complex64,
    ) -> (StiffSource, Vec<f64>) {
        let i_src = i + y * v;
        let e = v + z * i_src;
        let mut x0 = xm;
        x0.extend([v.re, v.im, i_src.re, i_src.im]);
        (StiffSource { m, e: [e.re, e.im], r: z.re, x: z.im, g: y.re, b: y.im }, x0)
    }

    /// Typical state magnitudes.
    pub fn scales(&self) -> Vec<f64> {
        let mut s = self.m.scales();
        s.extend([1.0; 4]);
        s
    }
}

impl Dynamics for StiffSource {
    fn dim(&self) -> usize {
        self.m.n() + 4
    }

    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        let n = self.m.n();
        let v = [x[n], x[n + 1]];
        let is = [x[n + 2], x[n + 3]];
        self.m.rhs(&x[..n], v, &mut dx[..n]);
        let im = self.m.current(&x[..n]);
        // C dv/dt = i_src - i_dev - (G + j W0 C) v.
        let c = self.b / W0;
        dx[n] = (is[0] - im[0] - v[0] * self.g + v[1] * self.b) / c;
        dx[n + 1] = (is[1] - im[1] - v[1] * self.g - v[0] * self.b) / c;
        // L di/dt = E - v - (R + j W0 L) i.
        let l = self.x / W0;
        dx[n + 2] = (-v[0] + self.e[0] - is[0] * self.r + is[1] * self.x) / l;
        dx[n + 3] = (-v[1] + self.e[1] - is[1] * self.r - is[0] * self.x) / l;
    }
}
