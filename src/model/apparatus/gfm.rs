//! SimplusGT's droop grid-forming inverter with an LCL filter (Type 20,
//! MODEL.md section 13). States, in order (own frame, pu, load
//! convention): the converter-side inductor current `i_l` and its
//! controller's integral `i_l_int`, the filter-capacitor voltage `v_o` and
//! its controller's integral `v_o_int`, the grid-side inductor current
//! `i_o` (dq each), then `w` (rad/s, absolute) and `delta` (rad).
//!
//! Control: a P-w droop through a low-pass filter sets `w`; a voltage PI on
//! `v_o` (with a virtual reactance `Xov` on `i_o`) gives the current
//! reference of a current PI on `i_l`, whose output is the converter
//! voltage `e`. No Q-V droop, no feed-forward, no decoupling. The voltage
//! reference `v_r` and the power setpoint `P0` are fixed by the operating
//! point.

use super::interface::{rotate, Apparatus};
use crate::model::scalar::Scalar;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// The inverter's data under SimplusGT's names, pu on the system base
/// (reactances at `W0`), frequencies in Hz.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GfmParams {
    /// Converter-side filter reactance `W0 Lf`, pu.
    #[serde(rename = "wLf")]
    pub wlf: f64,
    /// Converter-side filter resistance, pu.
    #[serde(rename = "Rf")]
    pub rf: f64,
    /// Filter capacitor susceptance `W0 Cf`, pu.
    #[serde(rename = "wCf")]
    pub wcf: f64,
    /// Grid-side filter reactance `W0 Lc`, pu.
    #[serde(rename = "wLc")]
    pub wlc: f64,
    /// Grid-side filter resistance, pu.
    #[serde(rename = "Rc")]
    pub rc: f64,
    /// Virtual reactance of the voltage loop, pu.
    #[serde(rename = "Xov")]
    pub xov: f64,
    /// P-w droop, pu frequency per pu power (the gain is `Dw W0`, rad/s per pu).
    #[serde(rename = "Dw")]
    pub dw: f64,
    /// Corner of the droop's power low-pass filter, Hz.
    pub fdroop: f64,
    /// Bandwidth of the voltage loop, Hz.
    pub fvdq: f64,
    /// Bandwidth of the current loop, Hz.
    pub fidq: f64,
}

impl Default for GfmParams {
    /// SimplusGT's default case (the inverter at bus 3).
    fn default() -> Self {
        GfmParams {
            wlf: 0.05,
            rf: 0.01,
            wcf: 0.02,
            wlc: 0.01,
            rc: 0.002,
            xov: 0.01,
            dw: 0.05,
            fdroop: 5.0,
            fvdq: 300.0,
            fidq: 600.0,
        }
    }
}

/// A droop grid-forming inverter with its operating-point references.
#[derive(Clone, Debug, PartialEq)]
pub struct Gfm {
    pub params: GfmParams,
    /// Nominal frequency `W0`, rad/s.
    pub w0: f64,
    /// Power setpoint of the droop, pu, generator convention, measured at
    /// the filter capacitor (`p = -Re(v_o conj(i_o))`).
    pub p0: f64,
    /// Voltage reference of the voltage loop (own frame, pu).
    pub v_r: [f64; 2],
}

const NAMES: &[&str] =
    &["i_ld", "i_lq", "i_ld_i", "i_lq_i", "v_od", "v_oq", "v_od_i", "v_oq_i", "i_od", "i_oq", "w", "delta"];

/// Index of `w` and `delta` in the state vector.
const W: usize = 10;
const DELTA: usize = 11;

/// Controller gains and filter elements derived from [`GfmParams`] at `W0`
/// (SimplusGT's tuning: PI loops critically damped at their bandwidths).
struct Gains {
    lf: f64,
    cf: f64,
    lc: f64,
    kp_i: f64,
    ki_i: f64,
    kp_v: f64,
    ki_v: f64,
    /// Droop gain `Dw W0`, rad/s per pu power.
    droop: f64,
    /// Low-pass corner, rad/s.
    wf: f64,
}

impl Gains {
    fn of(p: &GfmParams, w0: f64) -> Gains {
        let lf = p.wlf / w0;
        let cf = p.wcf / w0;
        let wi = 2.0 * PI * p.fidq;
        let wv = 2.0 * PI * p.fvdq;
        Gains {
            lf,
            cf,
            lc: p.wlc / w0,
            kp_i: wi * lf,
            ki_i: wi * wi * lf / 4.0,
            kp_v: wv * cf,
            // SimplusGT's factor 50 on the voltage integral gain.
            ki_v: wv * wv * cf / 4.0 * 50.0,
            droop: p.dw * w0,
            wf: 2.0 * PI * p.fdroop,
        }
    }
}

impl Apparatus for Gfm {
    type Params = GfmParams;

    /// The frame is the bus voltage's (`delta = arg v`, `w = W0`), so the
    /// local bus voltage is `|v|` and the filter is solved backwards from
    /// the drawn current: `v_o = v - (Rc + j wLc) i_o`,
    /// `i_l = i_o - j wCf v_o`, `e = v_o - (Rf + j wLf) i_l`. At rest both
    /// PI errors vanish: `i_l_int = e`, `v_o_int = -i_l`,
    /// `v_r = v_o - j Xov i_o`, and `P0 = p` at `v_o` (SimplusGT sets
    /// `v_o_int = +i_l` and `P0` from the bus power, neither an exact
    /// equilibrium; `A` depends on neither).
    fn init(p: &GfmParams, w0: f64, v: Complex64, i: Complex64) -> (Gfm, Vec<f64>) {
        let delta = v.arg();
        let vl = Complex64::new(v.norm(), 0.0);
        let io = i * Complex64::from_polar(1.0, -delta);
        let vo = vl - io * Complex64::new(p.rc, p.wlc);
        let il = io - Complex64::new(0.0, p.wcf) * vo;
        let e = vo - il * Complex64::new(p.rf, p.wlf);
        let vr = vo - Complex64::new(0.0, p.xov) * io;
        let p0 = -(vo * io.conj()).re;
        let x = vec![il.re, il.im, e.re, e.im, vo.re, vo.im, -il.re, -il.im, io.re, io.im, w0, delta];
        (Gfm { params: *p, w0, p0, v_r: [vr.re, vr.im] }, x)
    }

    fn names(&self) -> &'static [&'static str] {
        NAMES
    }

    fn rhs<T: Scalar>(&self, x: &[T], v: [T; 2], dx: &mut [T]) {
        let p = &self.params;
        let k = Gains::of(p, self.w0);
        let (il, il_int, vo, vo_int, io) = ([x[0], x[1]], [x[2], x[3]], [x[4], x[5]], [x[6], x[7]], [x[8], x[9]]);
        let (w, delta) = (x[W], x[DELTA]);
        let vl = rotate(v, -delta);

        // Droop: power measured at the filter capacitor, generator convention.
        let pm = -(vo[0] * io[0] + vo[1] * io[1]);
        dx[W] = ((-pm + self.p0) * k.droop + self.w0 - w) * k.wf;
        dx[DELTA] = w - self.w0;

        // Voltage loop: e_v = v_r - v_o - j Xov (-i_o).
        let ev = [-vo[0] + self.v_r[0] - io[1] * p.xov, -vo[1] + self.v_r[1] + io[0] * p.xov];
        let il_ref = [-(ev[0] * k.kp_v + vo_int[0]), -(ev[1] * k.kp_v + vo_int[1])];
        dx[6] = ev[0] * k.ki_v;
        dx[7] = ev[1] * k.ki_v;

        // Current loop: e = -kp_i (i_l_ref - i_l) + i_l_int.
        let ei = [il_ref[0] - il[0], il_ref[1] - il[1]];
        let e = [il_int[0] - ei[0] * k.kp_i, il_int[1] - ei[1] * k.kp_i];
        dx[2] = -ei[0] * k.ki_i;
        dx[3] = -ei[1] * k.ki_i;

        // The LCL filter in the rotating own frame (-j w L i terms).
        dx[0] = (vo[0] - e[0] - il[0] * p.rf + w * il[1] * k.lf) / k.lf;
        dx[1] = (vo[1] - e[1] - il[1] * p.rf - w * il[0] * k.lf) / k.lf;
        dx[4] = (io[0] - il[0] + w * vo[1] * k.cf) / k.cf;
        dx[5] = (io[1] - il[1] - w * vo[0] * k.cf) / k.cf;
        dx[8] = (vl[0] - vo[0] - io[0] * p.rc + w * io[1] * k.lc) / k.lc;
        dx[9] = (vl[1] - vo[1] - io[1] * p.rc - w * io[0] * k.lc) / k.lc;
    }

    fn current<T: Scalar>(&self, x: &[T]) -> [T; 2] {
        rotate([x[8], x[9]], x[DELTA])
    }

    fn angle(&self) -> usize {
        DELTA
    }

    fn frequency(&self, x: &[f64]) -> f64 {
        x[W]
    }

    fn scales(&self) -> Vec<f64> {
        let mut s = vec![1.0; NAMES.len()];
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
    /// generating, an absorbing and a reactive-absorbing point off angle 0,
    /// and the drawn current is the one it was given.
    #[test]
    fn gfm_init_is_an_equilibrium_that_draws_its_current() {
        for (v, i) in [
            (Complex64::from_polar(1.0, 0.3), Complex64::new(-0.5, 0.2)),
            (Complex64::from_polar(1.02, -2.1), Complex64::new(0.4, -0.3)),
            (Complex64::from_polar(0.97, 1.4), Complex64::new(-0.2, -0.6)),
        ] {
            let (m, x) = Gfm::init(&GfmParams::default(), W0, v, i);
            assert_rests_drawing(&m, &x, v, i);
        }
    }

    /// `P0` is the power at the capacitor: the bus power plus the loss in
    /// `Rc`, which is what makes the droop at rest.
    #[test]
    fn gfm_power_setpoint_includes_the_grid_side_loss() {
        let p = GfmParams::default();
        let v = Complex64::from_polar(1.0, 0.2);
        let i = Complex64::new(-0.5, 0.1);
        let (m, _) = Gfm::init(&p, W0, v, i);
        let p_bus = -(v * i.conj()).re;
        assert!((m.p0 - (p_bus + p.rc * i.norm_sqr())).abs() < 1e-14);
    }
}
