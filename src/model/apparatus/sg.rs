//! SimplusGT's synchronous machine (Type 0, MODEL.md section 13): a
//! voltage behind a stator impedance with a swing equation. States
//! `i_d, i_q` (pu, own frame, load convention), `w` (rad/s, absolute) and
//! `delta` (rad). The field flux `psi_f` and the mechanical torque `T_m`
//! are fixed by the operating point.

use super::interface::{rotate, Apparatus};
use crate::model::scalar::Scalar;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// The machine's data under SimplusGT's names, pu on the system base.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SgParams {
    /// Inertia (SimplusGT's J; `Jpu = 2 J / W0^2`).
    #[serde(rename = "J")]
    pub j: f64,
    /// Damping (SimplusGT's D; `Dpu = D / W0^2`, on `w` itself).
    #[serde(rename = "D")]
    pub d: f64,
    /// Stator reactance `W0 L`, pu.
    #[serde(rename = "wL")]
    pub wl: f64,
    /// Stator resistance, pu.
    #[serde(rename = "R")]
    pub r: f64,
}

impl Default for SgParams {
    /// SimplusGT's default case (both machines).
    fn default() -> Self {
        SgParams { j: 3.5, d: 1.0, wl: 0.05, r: 0.01 }
    }
}

/// A synchronous machine with its operating-point references.
#[derive(Clone, Debug, PartialEq)]
pub struct Sg {
    pub params: SgParams,
    /// rad/s.
    pub w0: f64,
    /// Field flux, pu (`|E| / W0`).
    pub psi_f: f64,
    /// Mechanical torque, pu (load convention: negative when generating).
    pub t_m: f64,
}

const NAMES: &[&str] = &["i_d", "i_q", "w", "delta"];

impl Apparatus for Sg {
    type Params = SgParams;

    /// At `w = W0` the stator equations say `v - (R + j wL) i = j W0 psi_q
    /// ...`, i.e. the internal emf `E = v - (R + j wL) i` is real in the
    /// machine frame: `delta = arg E`, `psi_f = |E| / W0`, and the swing
    /// equation at rest gives `T_m = psi_f i_d - Dpu W0`.
    fn init(p: &SgParams, w0: f64, v: Complex64, i: Complex64) -> (Sg, Vec<f64>) {
        let e = v - Complex64::new(p.r, p.wl) * i;
        let delta = e.arg();
        let psi_f = e.norm() / w0;
        let il = i * Complex64::from_polar(1.0, -delta);
        let dpu = p.d / (w0 * w0);
        let t_m = psi_f * il.re - dpu * w0;
        (Sg { params: *p, w0, psi_f, t_m }, vec![il.re, il.im, w0, delta])
    }

    fn names(&self) -> &'static [&'static str] {
        NAMES
    }

    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        let p = &self.params;
        let w0 = self.w0;
        let l = p.wl / w0;
        let jpu = 2.0 * p.j / (w0 * w0);
        let dpu = p.d / (w0 * w0);
        let (id, iq, w, delta) = (x[0], x[1], x[2], x[3]);
        let vl = rotate(v, -delta);
        let psi_d = id * l;
        let psi_q = iq * l - self.psi_f;
        let te = id * self.psi_f;
        dx[0] = (vl[0] - id * p.r + w * psi_q) / l;
        dx[1] = (vl[1] - iq * p.r - w * psi_d) / l;
        dx[2] = (te - self.t_m - w * dpu) / jpu;
        dx[3] = w - w0;
    }

    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        rotate([x[0], x[1]], x[3])
    }

    fn angle(&self) -> usize {
        3
    }

    fn frequency(&self, x: &[f64]) -> f64 {
        x[2]
    }

    fn scales(&self) -> Vec<f64> {
        vec![1.0, 1.0, self.w0, 1.0]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::apparatus::interface::assert_rests_drawing;

    /// The equilibrium the formulas give is one: `f(x0) = 0` at the bus
    /// voltage it was computed from, for a generating and a motoring point.
    #[test]
    fn sg_init_is_an_equilibrium() {
        let w0 = 2.0 * std::f64::consts::PI * 50.0;
        for (v, i) in [
            (Complex64::from_polar(1.0, 0.3), Complex64::new(-0.5, 0.2)),
            (Complex64::from_polar(0.97, -1.2), Complex64::new(0.3, -0.4)),
        ] {
            let (m, x) = Sg::init(&SgParams::default(), w0, v, i);
            assert_rests_drawing(&m, &x, v, i);
            assert!(m.psi_f > 0.0);
        }
    }
}
