//! SimplusGT's grid-following inverter with a DC link (Type 10, MODEL.md
//! section 13): an L filter, a dq current PI, a PLL on the local `v_q`
//! with a low-pass on its frequency, and a DC-link voltage PI that sets the
//! d-current reference. States, in order (own frame, pu, load
//! convention): the filter current `i` and the current controller's
//! integral `i_int` (dq each), the PLL integral `w_pll_i` and the PLL
//! frequency `w` (rad/s, absolute), the DC voltage `v_dc` and its
//! controller's integral `v_dc_i`, and `delta` (rad). The q-current
//! reference and the DC power `P_dc` are fixed by the operating point.

use super::{rotate, Apparatus};
use crate::model::scalar::Scalar;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The inverter's data under SimplusGT's names, pu on the system base
/// (reactance at `W0`), frequencies in Hz.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GflParams {
    /// DC-link voltage reference, pu.
    #[serde(rename = "Vdc")]
    pub vdc: f64,
    /// DC-link capacitance, pu (energy `Cdc v_dc^2 / 2` in pu seconds).
    #[serde(rename = "Cdc")]
    pub cdc: f64,
    /// Bandwidth of the DC-voltage loop, Hz.
    pub fvdc: f64,
    /// Filter reactance `W0 Lf`, pu.
    #[serde(rename = "wLf")]
    pub wlf: f64,
    /// Filter resistance, pu.
    #[serde(rename = "R")]
    pub r: f64,
    /// Bandwidth of the PLL, Hz.
    pub fpll: f64,
    /// Corner of the low-pass on the PLL frequency, Hz.
    pub ftau_pll: f64,
    /// Bandwidth of the current loop, Hz.
    pub fidq: f64,
}

impl Default for GflParams {
    /// SimplusGT's default case (the inverter at bus 4).
    fn default() -> Self {
        GflParams { vdc: 2.5, cdc: 1.25, fvdc: 5.0, wlf: 0.03, r: 0.01, fpll: 5.0, ftau_pll: 300.0, fidq: 600.0 }
    }
}

/// A grid-following inverter with its operating-point references.
#[derive(Clone, Debug, PartialEq)]
pub struct Gfl {
    pub params: GflParams,
    /// Nominal frequency `W0`, rad/s.
    pub w0: f64,
    /// q-current reference (own frame, pu, load convention).
    pub i_q_ref: f64,
    /// Power the DC side draws from the link, pu.
    pub p_dc: f64,
}

const NAMES: &[&str] = &["i_d", "i_q", "i_d_i", "i_q_i", "w_pll_i", "w", "v_dc", "v_dc_i", "delta"];

/// Index of the PLL frequency and of `delta` in the state vector.
const W: usize = 5;
const DELTA: usize = 8;

/// Controller gains derived from [`GflParams`] at `W0` (SimplusGT's
/// tuning: PI loops critically damped at their bandwidths).
struct Gains {
    lf: f64,
    kp_i: f64,
    ki_i: f64,
    kp_pll: f64,
    ki_pll: f64,
    /// Time constant of the PLL frequency's low-pass, s.
    tau: f64,
    kp_vdc: f64,
    ki_vdc: f64,
}

impl Gains {
    fn of(p: &GflParams, w0: f64) -> Gains {
        let lf = p.wlf / w0;
        let wi = 2.0 * PI * p.fidq;
        let wvdc = 2.0 * PI * p.fvdc;
        let kp_vdc = p.vdc * p.cdc * wvdc;
        let kp_pll = 2.0 * PI * p.fpll;
        Gains {
            lf,
            kp_i: lf * wi,
            ki_i: lf * wi * wi / 4.0,
            kp_pll,
            ki_pll: kp_pll * kp_pll / 4.0,
            tau: 1.0 / (2.0 * PI * p.ftau_pll),
            kp_vdc,
            ki_vdc: kp_vdc * wvdc / 4.0,
        }
    }
}

impl Apparatus for Gfl {
    type Params = GflParams;

    /// The frame is the bus voltage's (`delta = arg v`, the PLL locked:
    /// local `v_q = 0`, `w = w_pll_i = W0`), so the converter voltage is
    /// `e = |v| - (R + j wLf) i` and, both PI errors being zero at rest,
    /// `i_int = e`, `v_dc = Vdc`, `v_dc_i = i_d`, `i_q_ref = i_q`; the DC
    /// side draws what the AC side delivers, `P_dc = Re(e conj(i))`.
    fn init(p: &GflParams, w0: f64, v: Complex64, i: Complex64) -> (Gfl, Vec<f64>) {
        let delta = v.arg();
        let vl = Complex64::new(v.norm(), 0.0);
        let il = i * Complex64::from_polar(1.0, -delta);
        let e = vl - il * Complex64::new(p.r, p.wlf);
        let p_dc = (e * il.conj()).re;
        let x = vec![il.re, il.im, e.re, e.im, w0, w0, p.vdc, il.re, delta];
        (Gfl { params: *p, w0, i_q_ref: il.im, p_dc }, x)
    }

    fn names(&self) -> &'static [&'static str] {
        NAMES
    }

    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        let p = &self.params;
        let k = Gains::of(p, self.w0);
        let (i, i_int) = ([x[0], x[1]], [x[2], x[3]]);
        let (w_pll_i, w, v_dc, v_dc_i, delta) = (x[4], x[W], x[6], x[7], x[DELTA]);
        let vl = rotate(v, -delta);

        // DC link: its voltage PI sets the d-current reference.
        let dv = -v_dc + p.vdc;
        let i_ref = [dv * k.kp_vdc + v_dc_i, T::cst(self.i_q_ref)];

        // PLL on the local v_q, its frequency low-pass filtered.
        let e_ang = vl[1];
        dx[4] = e_ang * k.ki_pll;
        dx[W] = (w_pll_i + e_ang * k.kp_pll - w) / k.tau;
        dx[DELTA] = w - self.w0;

        // Current loop: e = -kp_i (i_ref - i) + i_int.
        let ei = [i_ref[0] - i[0], i_ref[1] - i[1]];
        let e = [i_int[0] - ei[0] * k.kp_i, i_int[1] - ei[1] * k.kp_i];
        dx[2] = -ei[0] * k.ki_i;
        dx[3] = -ei[1] * k.ki_i;

        // Cdc v_dc dv_dc/dt = Re(e conj(i)) - P_dc.
        dx[6] = ((e[0] * i[0] + e[1] * i[1]) - self.p_dc) / (v_dc * p.cdc);
        dx[7] = dv * k.ki_vdc;

        // L filter in the rotating own frame.
        dx[0] = (vl[0] - i[0] * p.r + w * i[1] * k.lf - e[0]) / k.lf;
        dx[1] = (vl[1] - i[1] * p.r - w * i[0] * k.lf - e[1]) / k.lf;
    }

    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        rotate([x[0], x[1]], x[DELTA])
    }

    fn angle(&self) -> usize {
        DELTA
    }

    fn frequency(&self, x: &[f64]) -> f64 {
        x[W]
    }

    fn scales(&self) -> Vec<f64> {
        let mut s = vec![1.0; NAMES.len()];
        s[4] = self.w0;
        s[W] = self.w0;
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const W0: f64 = 2.0 * PI * 50.0;

    /// `f(x0) = 0` at the voltage the equilibrium was computed from, for a
    /// generating point absorbing reactive power, an absorbing point and a
    /// point far off angle 0, and the drawn current is the one it was given.
    #[test]
    fn gfl_init_is_an_equilibrium_that_draws_its_current() {
        for (v, i) in [
            (Complex64::from_polar(1.0, 0.3), Complex64::new(-0.5, -0.2)),
            (Complex64::from_polar(1.03, -2.4), Complex64::new(0.4, 0.3)),
            (Complex64::from_polar(0.96, 2.9), Complex64::new(-0.3, 0.5)),
        ] {
            let (m, x) = Gfl::init(&GflParams::default(), W0, v, i);
            let mut dx = vec![0.0; x.len()];
            m.rhs(&x, [v.re, v.im], &mut dx);
            let worst = dx.iter().fold(0.0f64, |a, d| a.max(d.abs()));
            assert!(worst < 1e-10, "residual {worst} at v {v}, i {i}");
            let ig = m.current(&x);
            assert!((ig[0] - i.re).abs() < 1e-12 && (ig[1] - i.im).abs() < 1e-12);
        }
    }

    /// The DC side takes the AC power less the filter loss: generating,
    /// `P_dc` is below zero by more than the bus power.
    #[test]
    fn gfl_dc_power_is_the_bus_power_less_the_filter_loss() {
        let p = GflParams::default();
        let v = Complex64::from_polar(1.0, -0.4);
        let i = Complex64::new(-0.5, 0.2);
        let (m, _) = Gfl::init(&p, W0, v, i);
        let p_bus = (v * i.conj()).re;
        assert!((m.p_dc - (p_bus - p.r * i.norm_sqr())).abs() < 1e-14);
    }
}
