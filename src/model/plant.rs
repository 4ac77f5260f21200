//! The electrical plant: LC filter in a frame rotating at `w`, and the RL
//! line in the grid frame rotating at `w0`.
//!
//! Both the full model and the passive network use these two functions, so
//! the plant is written exactly once.

use super::scalar::Scalar;

/// Filter parameters (SI): inverter-side inductor `lf` (H) with resistance
/// `rf` (ohm), shunt capacitor `cf` (F) at the PCC.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Filter {
    /// Inverter-side inductance, H.
    pub lf: f64,
    /// Its series resistance, ohm.
    pub rf: f64,
    /// PCC capacitance, F.
    pub cf: f64,
}

/// The grid line between the PCC and the infinite bus (SI).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GridLine {
    /// Line inductance, H.
    pub lg: f64,
    /// Line resistance, ohm.
    pub rg: f64,
}

/// Time derivatives of the filter states `[i_ld, i_lq, v_cd, v_cq]` in a
/// frame rotating at `w` (rad/s), given the inverter voltage `vi` and the
/// line current `ig`, both in that same frame.
#[inline]
pub fn filter_rhs<T: Scalar>(f: &Filter, il: [T; 2], vc: [T; 2], vi: [T; 2], ig: [T; 2], w: T) -> [T; 4] {
    let [ild, ilq] = il;
    let [vcd, vcq] = vc;
    [
        (vi[0] - vcd - ild * f.rf + w * ilq * f.lf) / f.lf,
        (vi[1] - vcq - ilq * f.rf - w * ild * f.lf) / f.lf,
        (ild - ig[0] + w * vcq * f.cf) / f.cf,
        (ilq - ig[1] - w * vcd * f.cf) / f.cf,
    ]
}

/// Time derivatives of the line current `[i_gD, i_gQ]` in the grid frame
/// (rotating at `w0`, D on the infinite bus voltage `vdq`), given the PCC
/// voltage `vc` in the grid frame.
#[inline]
pub fn line_rhs<T: Scalar>(line: &GridLine, w0: f64, vdq: f64, vc: [T; 2], ig: [T; 2]) -> [T; 2] {
    branch_rhs(line, w0, vc, [T::cst(vdq), T::cst(0.0)], ig)
}

/// Time derivatives of the current `[i_D, i_Q]` of an RL branch from a node
/// at voltage `v_from` to one at `v_to` (both grid frame, V), current
/// positive from -> to: `L di/dt = v_from - v_to - R i + w0 L J i`. The one
/// line equation of the single-device model and of every network line.
#[inline]
pub fn branch_rhs<T: Scalar>(line: &GridLine, w0: f64, v_from: [T; 2], v_to: [T; 2], i: [T; 2]) -> [T; 2] {
    [
        ((v_from[0] - v_to[0]) - i[0] * line.rg + i[1] * (w0 * line.lg)) / line.lg,
        ((v_from[1] - v_to[1]) - i[1] * line.rg - i[0] * (w0 * line.lg)) / line.lg,
    ]
}
