//! SimplusGT's grid-following inverter with a DC link (Type 10, MODEL.md
//! section 13): an L filter, a dq current PI, a PLL on the local `v_q`
//! with a low-pass on its frequency, and a DC-link voltage PI that sets the
//! d-current reference. States, in order (own frame, pu, load
//! convention): the filter current `i` and the current controller's
//! integral `i_int` (dq each), the PLL integral `w_pll_i` and the PLL
//! frequency `w` (rad/s, absolute), the DC voltage `v_dc` and its
//! controller's integral `v_dc_i`, and `delta` (rad). The q-current
//! reference and the DC power `P_dc` are fixed by the operating point.
//!
//! Without a DC link (SimplusGT's Type 11, [`GflParams::dc_link`] false)
//! the d-current reference is the operating point's `i_d` (SimplusGT's
//! `P0/V0`, constant) and `v_dc`, `v_dc_i` are not states: seven states,
//! `delta` the seventh. `Vdc`, `Cdc` and `fvdc` then do nothing.

use super::interface::{rotate, Apparatus};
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
    /// Whether the DC link and its voltage loop are modelled (SimplusGT's
    /// Type 10); false: the d-current reference is constant (Type 11).
    /// Not a file key: the file's kind word says it.
    #[serde(skip)]
    pub dc_link: bool,
}

impl Default for GflParams {
    /// SimplusGT's default case (the inverter at bus 4).
    fn default() -> Self {
        GflParams {
            vdc: 2.5,
            cdc: 1.25,
            fvdc: 5.0,
            wlf: 0.03,
            r: 0.01,
            fpll: 5.0,
            ftau_pll: 300.0,
            fidq: 600.0,
            dc_link: true,
        }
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
    /// d-current reference without a DC link (own frame, pu, load
    /// convention); with one, the DC-voltage loop sets it.
    pub i_d_ref: f64,
    /// Power the DC side draws from the link, pu.
    pub p_dc: f64,
}

const NAMES: &[&str] = &["i_d", "i_q", "i_d_i", "i_q_i", "w_pll_i", "w", "v_dc", "v_dc_i", "delta"];
/// Without a DC link (Type 11): no `v_dc`, `v_dc_i`.
const NAMES_NO_DC: &[&str] = &["i_d", "i_q", "i_d_i", "i_q_i", "w_pll_i", "w", "delta"];

/// Index of the PLL frequency in the state vector.
const W: usize = 5;
/// Index of `v_dc` with a DC link (`v_dc_i` follows).
const VDC: usize = 6;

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
    /// Without a DC link `i_d_ref = i_d` and there are no DC states.
    fn init(p: &GflParams, w0: f64, v: Complex64, i: Complex64) -> (Gfl, Vec<f64>) {
        let delta = v.arg();
        let vl = Complex64::new(v.norm(), 0.0);
        let il = i * Complex64::from_polar(1.0, -delta);
        let e = vl - il * Complex64::new(p.r, p.wlf);
        let p_dc = (e * il.conj()).re;
        let mut x = vec![il.re, il.im, e.re, e.im, w0, w0];
        if p.dc_link {
            x.extend([p.vdc, il.re]);
        }
        x.push(delta);
        (Gfl { params: *p, w0, i_q_ref: il.im, i_d_ref: il.re, p_dc }, x)
    }

    fn names(&self) -> &'static [&'static str] {
        if self.params.dc_link {
            NAMES
        } else {
            NAMES_NO_DC
        }
    }

    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        let p = &self.params;
        let k = Gains::of(p, self.w0);
        let (i, i_int) = ([x[0], x[1]], [x[2], x[3]]);
        let (w_pll_i, w, delta) = (x[4], x[W], x[self.angle()]);
        let vl = rotate(v, -delta);

        // With a DC link its voltage PI sets the d-current reference.
        let i_d_ref = if p.dc_link {
            let (v_dc, v_dc_i) = (x[VDC], x[VDC + 1]);
            let dv = -v_dc + p.vdc;
            dx[VDC + 1] = dv * k.ki_vdc;
            dv * k.kp_vdc + v_dc_i
        } else {
            T::cst(self.i_d_ref)
        };
        let i_ref = [i_d_ref, T::cst(self.i_q_ref)];

        // PLL on the local v_q, its frequency low-pass filtered.
        let e_ang = vl[1];
        dx[4] = e_ang * k.ki_pll;
        dx[W] = (w_pll_i + e_ang * k.kp_pll - w) / k.tau;
        dx[self.angle()] = w - self.w0;

        // Current loop: e = -kp_i (i_ref - i) + i_int.
        let ei = [i_ref[0] - i[0], i_ref[1] - i[1]];
        let e = [i_int[0] - ei[0] * k.kp_i, i_int[1] - ei[1] * k.kp_i];
        dx[2] = -ei[0] * k.ki_i;
        dx[3] = -ei[1] * k.ki_i;

        // Cdc v_dc dv_dc/dt = Re(e conj(i)) - P_dc.
        if p.dc_link {
            dx[VDC] = ((e[0] * i[0] + e[1] * i[1]) - self.p_dc) / (x[VDC] * p.cdc);
        }

        // L filter in the rotating own frame.
        dx[0] = (vl[0] - i[0] * p.r + w * i[1] * k.lf - e[0]) / k.lf;
        dx[1] = (vl[1] - i[1] * p.r - w * i[0] * k.lf - e[1]) / k.lf;
    }

    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        rotate([x[0], x[1]], x[self.angle()])
    }

    /// The last state.
    fn angle(&self) -> usize {
        self.names().len() - 1
    }

    fn frequency(&self, x: &[f64]) -> f64 {
        x[W]
    }

    fn scales(&self) -> Vec<f64> {
        let mut s = vec![1.0; self.names().len()];
        s[4] = self.w0;
        s[W] = self.w0;
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::apparatus::interface::assert_rests_drawing;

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
            assert_rests_drawing(&m, &x, v, i);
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

    /// Without a DC link (Type 11): seven states, `delta` the last, still
    /// an equilibrium drawing its current, and the d-current reference is
    /// the operating point's `i_d` (a step in `v` moves no DC state).
    #[test]
    fn gfl_without_dc_link_has_seven_states_and_init_is_an_equilibrium() {
        let p = GflParams { dc_link: false, ..GflParams::default() };
        let v = Complex64::from_polar(1.02, -0.7);
        let i = Complex64::new(-0.6, 0.1);
        let (m, x) = Gfl::init(&p, W0, v, i);
        assert_eq!(m.names(), ["i_d", "i_q", "i_d_i", "i_q_i", "w_pll_i", "w", "delta"]);
        assert_eq!((x.len(), m.angle(), m.scales().len()), (7, 6, 7));
        assert!((x[6] - v.arg()).abs() < 1e-15);
        assert_rests_drawing(&m, &x, v, i);
        let il = i * Complex64::from_polar(1.0, -v.arg());
        assert!((m.i_d_ref - il.re).abs() < 1e-15);
        // Off equilibrium the d-current error drives its integral at
        // -ki (i_d_ref - i_d), whatever Vdc says.
        let mut y = x.clone();
        y[0] += 0.1;
        let q = GflParams { vdc: 9.0, ..p };
        let (m9, _) = Gfl::init(&q, W0, v, i);
        let (mut d1, mut d2) = (vec![0.0; 7], vec![0.0; 7]);
        m.rhs(&y, [v.re, v.im], &mut d1);
        m9.rhs(&y, [v.re, v.im], &mut d2);
        assert_eq!(d1, d2, "Vdc does nothing without a DC link");
        let k = Gains::of(&p, W0);
        assert!((d1[2] - 0.1 * k.ki_i).abs() < 1e-9 * k.ki_i);
    }
}
