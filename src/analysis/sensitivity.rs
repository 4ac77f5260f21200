//! Eigenvalue sensitivities (issue 14): which parameter moves this pole,
//! and which way.
//!
//! For a selected eigenvalue `lambda` of a scenario (a network, or a
//! single-device scenario as its one-device network) and every parameter
//! path `p` of [`NetworkSpec::param_paths`] (each line's Zg and Rg, each
//! bus's C and G, the grid voltage, and every device's rating, filter,
//! gains, delay and set-points), this computes `d lambda / d p` and the
//! scaled form `p d lambda / d p` (the change for a 100 % change of `p`, so
//! gains of different units compare).
//!
//! **Method.** The eigenvector formula
//! `d lambda / dp = w^H (dA/dp) v / (w^H v)`, with `w`, `v` the left and
//! right eigenvectors at the nominal point ([`super::eigvec`]), where
//! `dA/dp` is the *total* derivative: the operating point (power flow and
//! every device's initialisation) is re-solved at each value of `p`. The
//! model's parameters are plain `f64`, so `dA/dp` is not differentiated
//! analytically: the projection `s(p) = w^H J(x0(p), p) v` (`w`, `v` held
//! at the nominal point; `J v = J Re v + i J Im v`, each by one complex
//! step in `x` on the exact right-hand side, so exact to rounding) is
//! evaluated at re-solved operating points and differentiated in `p` by a
//! fourth-order central stencil (five points, the centre weight zero:
//! `(s(-2h) - 8 s(-h) + 8 s(h) - s(2h)) / 12h`). In one phrase: the
//! eigenvector formula with `dA/dp` by fourth-order differences of the
//! exact (complex-step) Jacobian along the re-solved operating point. It is
//! neither exact nor analytical; tests/sensitivity.rs checks it against
//! central differences of the eigenvalue itself to 1e-5.
//!
//! The step is `h = 1e-3 |p|` ([`REL_STEP`]; [`ABS_STEP`] absolute, in the
//! parameter's own unit, for `p = 0`). Where a point of the central stencil
//! is rejected (a gain that must be `>= 0` sitting at 0, a validation
//! range, no operating point) the one-sided fourth-order stencil forward
//! (`p .. p + 4h`), then backward, is used; a parameter none of the three
//! can evaluate is reported in [`ModeSensitivity::skipped`] with a typed
//! [`SkipReason`], never a panic. A parameter whose perturbation switches a
//! state on or off (`ctrl.nq`, `ctrl.tau_pll` or `ctrl.hpll.kqp` at exactly
//! 0 add a filter state when moved) has no derivative in this state space
//! and is reported as [`SkipReason::Structure`]. A parameter the mode does
//! not use comes out ~0 (to rounding), not skipped.
//!
//! **Which modes.** [`least_damped`]: one eigenvalue per conjugate pair
//! (`Im >= 0`), ordered by the damping ratio `zeta = -Re / |lambda|`
//! ascending (the least damped first; an unstable mode has `zeta < 0`),
//! ties (e.g. real poles, `zeta = +-1`) by `Re` descending.
//!
//! **Which knobs.** [`knob_kind`] sorts the paths into what a designer
//! turns (controller gains and delay, filter, set-points: the default of
//! the page's and the CLI's rankings) and what is ranked only on request:
//! the grid, the ratings and the on/off features `ctrl.vff` and `ctrl.dec`
//! ([`KnobKind::Switch`]: the model takes any value, as a gain, but every
//! design has them at 0 or 1, so their derivative is shown and never
//! offered as a step).

use super::eigen::eigenvalues;
use super::eigvec::{eigen_pair, EigenPair};
use super::error::AnalysisError;
use super::modal::mode_reading;
use super::network::modal::linearise_network;
use crate::model::error::ModelError;
use crate::model::network::init::solve_network;
use crate::model::network::spec::{SINGLE_DEVICE, SINGLE_LINE};
use crate::model::network::{NetworkParams, NetworkSpec};
use crate::model::operating_point::solve;
use crate::model::{Dynamics, Params, Scenario};
use num_complex::Complex64;
use serde::Serialize;
use std::fmt;

/// Relative step of the difference stencils: `h = REL_STEP |p|`.
pub const REL_STEP: f64 = 1e-3;
/// Absolute step for a parameter at exactly 0 (in its own unit).
pub const ABS_STEP: f64 = 1e-3;
/// Complex step in `x` for the products `J u`.
const CSTEP: f64 = 1e-30;

/// Which difference stencil gave a derivative.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Stencil {
    /// `p - 2h .. p + 2h`, fourth order.
    Central,
    /// `p .. p + 4h`, fourth order (a lower bound at or near `p`).
    Forward,
    /// `p - 4h .. p`, fourth order (an upper bound).
    Backward,
}

/// The sensitivity of one eigenvalue to one parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ParamSensitivity {
    /// The parameter path (single-device form for a single-device scenario).
    pub param: String,
    /// Its nominal value.
    pub value: f64,
    /// `d lambda / d p`, `[re, im]` in 1/s per unit of `p`.
    pub d_lambda: [f64; 2],
    /// `p d lambda / d p`, `[re, im]` in 1/s: the change for a 100 % change
    /// of `p` (to first order).
    pub scaled: [f64; 2],
    pub stencil: Stencil,
    /// The stencil step `h`.
    pub step: f64,
}

/// Why a parameter has no sensitivity.
#[derive(Clone, Debug, PartialEq)]
pub enum SkipReason {
    /// No stencil could be evaluated: setting the value or solving the
    /// operating point failed (the central stencil's first failure).
    /// Reported only when no stencil met a layout change.
    Model(ModelError),
    /// A perturbed point has another state layout than the nominal one
    /// (a zero gain that switches a state on).
    Structure { nominal: usize, perturbed: usize },
    /// The difference quotient is not finite.
    NotFinite,
}

impl fmt::Display for SkipReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SkipReason::Model(e) => write!(f, "no stencil point could be solved: {e}"),
            SkipReason::Structure { nominal, perturbed } => write!(
                f,
                "moving it changes the state layout ({nominal} -> {perturbed} states: a zero gain that switches a state on), so it has no derivative here"
            ),
            SkipReason::NotFinite => write!(f, "the difference quotient is not finite"),
        }
    }
}

/// A parameter left out, with its reason.
#[derive(Clone, Debug, PartialEq)]
pub struct Skipped {
    pub param: String,
    pub reason: SkipReason,
}

impl Serialize for Skipped {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeStruct;
        let mut st = s.serialize_struct("Skipped", 3)?;
        st.serialize_field("param", &self.param)?;
        let kind = match self.reason {
            SkipReason::Model(_) => "model",
            SkipReason::Structure { .. } => "structure",
            SkipReason::NotFinite => "not_finite",
        };
        st.serialize_field("kind", kind)?;
        st.serialize_field("reason", &self.reason.to_string())?;
        st.end()
    }
}

/// The sensitivities of one eigenvalue to every parameter.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeSensitivity {
    /// The eigenvalue, `[re, im]`, 1/s.
    pub lambda: [f64; 2],
    /// Damped frequency `|Im| / 2 pi`, Hz.
    pub f_hz: f64,
    /// Damping ratio `-Re / |lambda|`.
    pub damping: f64,
    /// Eigenvalue condition number `|w| |v| / |w^H v|` (per-unit states);
    /// large means sensitive and its sensitivities less reliable.
    pub condition: f64,
    /// One entry per parameter path, in [`NetworkSpec::param_paths`] order.
    pub sensitivities: Vec<ParamSensitivity>,
    /// Paths with no derivative.
    pub skipped: Vec<Skipped>,
}

/// One line of the ranking.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct RankedParam {
    pub param: String,
    /// `Re(p d lambda / dp)`, 1/s: how far a 100 % raise moves the real part.
    pub re_scaled: f64,
    /// E.g. `raise ctrl.kpv: damps this mode`.
    pub direction: String,
}

impl ModeSensitivity {
    /// The parameters ranked by `|Re(p d lambda/dp)|`, largest first, each
    /// with the direction that damps the mode: a positive real part means
    /// raising `p` moves the pole right (destabilises), so lower it.
    pub fn ranked(&self) -> Vec<RankedParam> {
        let mut r: Vec<RankedParam> = self
            .sensitivities
            .iter()
            .map(|s| {
                let re = s.scaled[0];
                let direction = if re < 0.0 {
                    format!("raise {}: damps this mode", s.param)
                } else if re > 0.0 {
                    format!("lower {}: damps this mode", s.param)
                } else {
                    format!("{}: does not move this mode", s.param)
                };
                RankedParam { param: s.param.clone(), re_scaled: re, direction }
            })
            .collect();
        r.sort_by(|a, b| b.re_scaled.abs().total_cmp(&a.re_scaled.abs()));
        r
    }
}

/// What kind of knob a parameter path is, for ranking the ones a designer
/// turns (issue 24): a device's controller gains and delay, its filter,
/// its set-points; the grid (lines, buses, `grid.V`), the ratings (`S`,
/// `S_ref`, `base.*`), and the on/off features (`ctrl.vff`, `ctrl.dec`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum KnobKind {
    /// `ctrl.*` (but the switches), `delay.*`, and a SimplusGT machine's
    /// own parameters (`J`, `D`, `fpll`, ...).
    Gain,
    /// `filter.*`.
    Filter,
    /// `op.*`: the operating point's set-points.
    SetPoint,
    /// Lines, buses and the grid voltage: the system, not the design.
    Grid,
    /// `S`, `S_ref`, `base.*`: a rating or a base.
    Rating,
    /// `ctrl.vff`, `ctrl.dec`: features every design has either on (1) or
    /// off (0); their derivative is that of a fractional feature.
    Switch,
}

/// The device keys that are on/off features rather than tunable gains.
pub const SWITCH_KEYS: [&str; 2] = ["ctrl.vff", "ctrl.dec"];

impl KnobKind {
    /// Whether a designer tunes it: gains, filter, set-points (the
    /// default ranking); the grid, ratings and switches only on request.
    pub fn is_design(self) -> bool {
        matches!(self, KnobKind::Gain | KnobKind::Filter | KnobKind::SetPoint)
    }

    /// Whether a small change of it is a realisable design step (all but
    /// the switches).
    pub fn is_continuous(self) -> bool {
        self != KnobKind::Switch
    }
}

/// A parameter path's device key (`devices.inv1.ctrl.kpv` and the single
/// device's `ctrl.kpv` both give `ctrl.kpv`) and its device's name for a
/// network path.
pub fn device_key(path: &str) -> (Option<&str>, &str) {
    match path.strip_prefix("devices.").and_then(|r| r.split_once('.')) {
        Some((name, key)) => (Some(name), key),
        None => (None, path),
    }
}

/// The kind of knob at `path` (a network path or a single-device path).
pub fn knob_kind(path: &str) -> KnobKind {
    let (device, key) = device_key(path);
    if SWITCH_KEYS.contains(&key) {
        return KnobKind::Switch;
    }
    let head = key.split('.').next().unwrap_or(key);
    match head {
        "ctrl" | "delay" => KnobKind::Gain,
        "filter" => KnobKind::Filter,
        "op" => KnobKind::SetPoint,
        "S" | "S_ref" | "base" => KnobKind::Rating,
        // A machine's own keys (`devices.g1.J`): its design.
        _ if device.is_some() => KnobKind::Gain,
        _ => KnobKind::Grid,
    }
}

/// The `k` least-damped modes: one eigenvalue per conjugate pair
/// (`Im >= 0`), by damping ratio ascending, ties by `Re` descending.
pub fn least_damped(eigs: &[Complex64], k: usize) -> Vec<Complex64> {
    let mut picked: Vec<(f64, Complex64)> =
        eigs.iter().filter(|l| l.im >= 0.0).map(|&l| (mode_reading(l).2, l)).collect();
    picked.sort_by(|a, b| a.0.total_cmp(&b.0).then(b.1.re.total_cmp(&a.1.re)));
    picked.into_iter().take(k).map(|(_, l)| l).collect()
}

/// A selected eigenvalue with its eigenvectors in SI states: `v = D v_pu`
/// split into real and imaginary parts, `l = l_pu D^-1`.
struct Target {
    lambda: Complex64,
    condition: f64,
    left: Vec<Complex64>,
    v_re: Vec<f64>,
    v_im: Vec<f64>,
}

impl Target {
    fn new(pair: &EigenPair, scales: &[f64]) -> Target {
        let v: Vec<Complex64> = pair.right.iter().zip(scales).map(|(v, d)| v * d).collect();
        Target {
            lambda: pair.lambda,
            condition: pair.condition,
            left: pair.left.iter().zip(scales).map(|(l, d)| l / d).collect(),
            v_re: v.iter().map(|z| z.re).collect(),
            v_im: v.iter().map(|z| z.im).collect(),
        }
    }
}

/// Scratch buffers for the complex-step products.
struct Scratch {
    x: Vec<Complex64>,
    f: Vec<Complex64>,
}

/// `J u` at `x0` by one complex step along `u`.
fn jac_times<D: Dynamics>(sys: &D, x0: &[f64], u: &[f64], sc: &mut Scratch, out: &mut [f64]) {
    for ((xc, &x), &ui) in sc.x.iter_mut().zip(x0).zip(u) {
        *xc = Complex64::new(x, CSTEP * ui);
    }
    sys.rhs(&sc.x, &mut sc.f);
    for (o, f) in out.iter_mut().zip(&sc.f) {
        *o = f.im / CSTEP;
    }
}

/// `s_k = l_k J v_k` for every target at a solved point.
fn project<D: Dynamics>(sys: &D, x0: &[f64], targets: &[Target]) -> Vec<Complex64> {
    let n = x0.len();
    let mut sc = Scratch { x: vec![Complex64::new(0.0, 0.0); n], f: vec![Complex64::new(0.0, 0.0); n] };
    let (mut jr, mut ji) = (vec![0.0; n], vec![0.0; n]);
    targets
        .iter()
        .map(|t| {
            jac_times(sys, x0, &t.v_re, &mut sc, &mut jr);
            jac_times(sys, x0, &t.v_im, &mut sc, &mut ji);
            t.left.iter().zip(jr.iter().zip(&ji)).map(|(l, (r, i))| l * Complex64::new(*r, *i)).sum()
        })
        .collect()
}

/// The nominal point: the (normalised) scenario, its state names, the
/// targets and their projections there.
///
/// A single-device scenario is also kept as such: its one-device network
/// has the same states in the same order and units and the same equation
/// (src/model/network/system.rs), and the single-device operating point
/// (closed-form PCC voltage, then the same device initialisation) costs a
/// tenth of the network's (power flow by Newton, assembly, state names), so
/// every path the single-device scenario has is re-solved that way; `S`
/// and `grid.V`, which it has not, go through the network.
struct Nominal {
    spec: NetworkSpec,
    names: Vec<String>,
    targets: Vec<Target>,
    s0: Vec<Complex64>,
    single: Option<SingleNominal>,
}

/// The single-device form of the nominal point.
struct SingleNominal {
    sc: Scenario,
    names: Vec<&'static str>,
    s0: Vec<Complex64>,
}

/// The single-device scenario with `Lg` written as `Zg` and `Rg_pu` as
/// `Rg` (ohm), as [`normalise`] does for a network.
fn normalise_single(sc: &Scenario) -> Result<Scenario, ModelError> {
    let mut s = sc.clone();
    if s.lg.is_some() {
        s.zg = sc.get_param("Zg")?;
        s.lg = None;
    }
    if let Some(r) = s.rg_pu {
        s.rg = r * crate::model::params::Base::from_scenario(sc).zbase;
        s.rg_pu = None;
    }
    Ok(s)
}

/// The single-device path of a one-device network path, if the
/// single-device scenario has it (`S` and `grid.V` it has not).
fn scenario_path(path: &str) -> Option<String> {
    let p = single_device_path(path);
    (p != "S" && p != path).then_some(p)
}

/// The scenario with every line's `Lg` written as `Zg` and `Rg_pu` as `Rg`
/// (ohm), the forms the paths `lines.X.Zg` and `lines.X.Rg` set, so the
/// nominal point and the perturbed ones are the same parameterisation.
fn normalise(spec: &NetworkSpec) -> Result<NetworkSpec, ModelError> {
    let np = NetworkParams::from_spec(spec)?;
    let mut s = spec.clone();
    for i in 0..s.lines.len() {
        let name = s.lines[i].name.clone();
        if s.lines[i].lg.is_some() {
            let z = spec.get_param(&format!("lines.{name}.Zg"))?;
            s.lines[i].lg = None;
            s.lines[i].zg = Some(z);
        }
        if let Some(r) = s.lines[i].rg_pu {
            s.lines[i].rg_pu = None;
            s.lines[i].rg = Some(r * np.base.zbase);
        }
    }
    Ok(s)
}

impl Nominal {
    /// `single`: the single-device scenario `spec` is the one-device
    /// network of (already normalised).
    fn new(spec: &NetworkSpec, single: Option<Scenario>, lambdas: &[Complex64]) -> Result<Nominal, AnalysisError> {
        let spec = normalise(spec)?;
        let lin = linearise_network(&spec)?;
        let eigs = eigenvalues(&lin.a_pu)?;
        if eigs.is_empty() {
            return Err(AnalysisError::NoEigenvalues);
        }
        let mut targets = Vec::with_capacity(lambdas.len());
        for &want in lambdas {
            if !(want.re.is_finite() && want.im.is_finite()) {
                return Err(AnalysisError::Failed(format!(
                    "sensitivity: the selected eigenvalue {want} is not finite"
                )));
            }
            // Snap to the nearest eigenvalue of the nominal matrix.
            let lambda = eigs
                .iter()
                .copied()
                .min_by(|a, b| (a - want).norm().total_cmp(&(b - want).norm()))
                .ok_or(AnalysisError::NoEigenvalues)?;
            let pair = eigen_pair(&lin.a_pu, lambda)?;
            targets.push(Target::new(&pair, &lin.system.scales));
        }
        let s0 = project(&lin.system, &lin.x0, &targets);
        let single = match single {
            Some(sc) => {
                let (sys, x0, _) = solve(&Params::from_scenario(&sc)?)?;
                if sys.layout.n != lin.system.n {
                    return Err(AnalysisError::Failed(format!(
                        "sensitivity: the single-device model has {} states, its one-device network {}",
                        sys.layout.n, lin.system.n
                    )));
                }
                let s0 = project(&sys, &x0, &targets);
                Some(SingleNominal { sc, names: sys.layout.names, s0 })
            }
            None => None,
        };
        Ok(Nominal { spec, names: lin.system.names().to_vec(), targets, s0, single })
    }

    /// The projections at `path = value`, operating point re-solved, and
    /// whether the single-device form computed them.
    fn at(&self, path: &str, value: f64) -> Result<(Vec<Complex64>, bool), SkipReason> {
        if let (Some(single), Some(p)) = (&self.single, scenario_path(path)) {
            let mut sc = single.sc.clone();
            *sc.param_mut(&p).map_err(SkipReason::Model)? = value;
            // Params::from_scenario validates the whole scenario.
            let params = Params::from_scenario(&sc).map_err(SkipReason::Model)?;
            let (sys, x0, _) = solve(&params).map_err(SkipReason::Model)?;
            if sys.layout.names != single.names {
                return Err(SkipReason::Structure { nominal: single.names.len(), perturbed: sys.layout.n });
            }
            return Ok((project(&sys, &x0, &self.targets), true));
        }
        let spec = self.spec.with_param(path, value).map_err(SkipReason::Model)?;
        let np = NetworkParams::from_spec(&spec).map_err(SkipReason::Model)?;
        let (sys, x0, _) = solve_network(&np).map_err(SkipReason::Model)?;
        if sys.names() != self.names {
            return Err(SkipReason::Structure { nominal: self.names.len(), perturbed: sys.names().len() });
        }
        Ok((project(&sys, &x0, &self.targets), false))
    }

    /// The projections at `p0 + k h` for each `k`, stopping at the first
    /// failure, and the nominal projections of the form that computed
    /// them (for the one-sided stencils).
    fn stencil_points(
        &self,
        path: &str,
        p0: f64,
        h: f64,
        ks: &[f64],
    ) -> Result<(Vec<Vec<Complex64>>, &[Complex64]), SkipReason> {
        let mut single = false;
        let mut out = Vec::with_capacity(ks.len());
        for k in ks {
            let (s, by_single) = self.at(path, p0 + k * h)?;
            single = by_single;
            out.push(s);
        }
        let s0 = match (&self.single, single) {
            (Some(sn), true) => &sn.s0,
            _ => &self.s0,
        };
        Ok((out, s0))
    }

    /// `d s_k / dp` for every target: central, else forward, else backward.
    fn derivative(&self, path: &str, p0: f64) -> Result<(Vec<Complex64>, Stencil, f64), SkipReason> {
        let h = if p0 != 0.0 { REL_STEP * p0.abs() } else { ABS_STEP };
        let nt = self.targets.len();
        let central = match self.stencil_points(path, p0, h, &[-2.0, -1.0, 1.0, 2.0]) {
            Ok((s, _)) => {
                let d = (0..nt).map(|t| (s[0][t] - 8.0 * s[1][t] + 8.0 * s[2][t] - s[3][t]) / (12.0 * h)).collect();
                return Ok((d, Stencil::Central, h));
            }
            Err(e) => e,
        };
        let mut structure = None;
        for (sign, stencil) in [(1.0, Stencil::Forward), (-1.0, Stencil::Backward)] {
            let hs = sign * h;
            match self.stencil_points(path, p0, hs, &[1.0, 2.0, 3.0, 4.0]) {
                Ok((s, s0)) => {
                    let d = (0..nt)
                        .map(|t| {
                            (-25.0 * s0[t] + 48.0 * s[0][t] - 36.0 * s[1][t] + 16.0 * s[2][t] - 3.0 * s[3][t])
                                / (12.0 * hs)
                        })
                        .collect();
                    return Ok((d, stencil, h));
                }
                Err(e @ SkipReason::Structure { .. }) => structure = structure.or(Some(e)),
                Err(_) => {}
            }
        }
        // A layout change says more than the range the other side hit.
        Err(match central {
            SkipReason::Structure { .. } => central,
            other => structure.unwrap_or(other),
        })
    }

    /// The value of `path` at the nominal point.
    fn value(&self, path: &str) -> Result<f64, ModelError> {
        self.spec.get_param(path)
    }
}

/// The sensitivities of the eigenvalues nearest each of `lambdas` (each is
/// snapped to the nearest eigenvalue of the nominal state matrix) to every
/// parameter path of the network, named by network path.
///
/// The operating-point re-solves are shared by all the eigenvalues, so ask
/// for several at once rather than one by one.
///
/// Errors: the nominal scenario has no operating point or no eigenvalues,
/// a selected eigenvalue is not finite, or its eigenvectors cannot be
/// computed. A parameter that cannot be differentiated is not an error: it
/// is listed in [`ModeSensitivity::skipped`].
pub fn network_sensitivities(spec: &NetworkSpec, lambdas: &[Complex64]) -> Result<Vec<ModeSensitivity>, AnalysisError> {
    sensitivities_named(spec, None, lambdas, &|p: &str| p.to_string())
}

/// The same for a single-device scenario (as its one-device network),
/// with parameters named by their single-device paths (`Zg`, `Rg`,
/// `ctrl.kpv`, `filter.Cf`, `op.P`, `delay.Td`, `S` for the rating;
/// `grid.V` keeps its network name). Every name is accepted by
/// [`crate::model::network::path::network_path`], so `hvc map` takes it.
pub fn scenario_sensitivities(sc: &Scenario, lambdas: &[Complex64]) -> Result<Vec<ModeSensitivity>, AnalysisError> {
    let sc = normalise_single(sc)?;
    sensitivities_named(&NetworkSpec::from_single(&sc), Some(sc), lambdas, &single_device_path)
}

/// A one-device network path in single-device form: `lines.line.Zg` ->
/// `Zg`, `devices.inv.ctrl.kpv` -> `ctrl.kpv`; others unchanged.
pub fn single_device_path(path: &str) -> String {
    let dev = format!("devices.{SINGLE_DEVICE}.");
    let line = format!("lines.{SINGLE_LINE}.");
    path.strip_prefix(&dev).or_else(|| path.strip_prefix(&line)).unwrap_or(path).to_string()
}

/// The `k` least-damped modes of a network and their sensitivities.
pub fn least_damped_sensitivities(spec: &NetworkSpec, k: usize) -> Result<Vec<ModeSensitivity>, AnalysisError> {
    let lambdas = least_damped(&super::network::modal::network_eigenvalues(spec)?, k);
    network_sensitivities(spec, &lambdas)
}

/// The `k` least-damped modes of a single-device scenario and their
/// sensitivities (single-device names).
pub fn scenario_least_damped_sensitivities(sc: &Scenario, k: usize) -> Result<Vec<ModeSensitivity>, AnalysisError> {
    let sc = normalise_single(sc)?;
    let spec = NetworkSpec::from_single(&sc);
    let lambdas = least_damped(&super::network::modal::network_eigenvalues(&spec)?, k);
    sensitivities_named(&spec, Some(sc), &lambdas, &single_device_path)
}

fn sensitivities_named(
    spec: &NetworkSpec,
    single: Option<Scenario>,
    lambdas: &[Complex64],
    name: &dyn Fn(&str) -> String,
) -> Result<Vec<ModeSensitivity>, AnalysisError> {
    let nominal = Nominal::new(spec, single, lambdas)?;
    if lambdas.is_empty() {
        return Ok(vec![]);
    }
    let mut out: Vec<ModeSensitivity> = nominal
        .targets
        .iter()
        .map(|t| {
            let (f_hz, _, damping) = mode_reading(t.lambda);
            ModeSensitivity {
                lambda: [t.lambda.re, t.lambda.im],
                f_hz,
                damping,
                condition: t.condition,
                sensitivities: vec![],
                skipped: vec![],
            }
        })
        .collect();
    for path in nominal.spec.param_paths() {
        let param = name(&path);
        let p0 = match nominal.value(&path) {
            Ok(v) => v,
            Err(e) => {
                for m in &mut out {
                    m.skipped.push(Skipped { param: param.clone(), reason: SkipReason::Model(e.clone()) });
                }
                continue;
            }
        };
        match nominal.derivative(&path, p0) {
            Ok((d, stencil, step)) => {
                for (m, d) in out.iter_mut().zip(d) {
                    if !(d.re.is_finite() && d.im.is_finite()) {
                        m.skipped.push(Skipped { param: param.clone(), reason: SkipReason::NotFinite });
                        continue;
                    }
                    let s = d * p0;
                    m.sensitivities.push(ParamSensitivity {
                        param: param.clone(),
                        value: p0,
                        d_lambda: [d.re, d.im],
                        scaled: [s.re, s.im],
                        stencil,
                        step,
                    });
                }
            }
            Err(reason) => {
                for m in &mut out {
                    m.skipped.push(Skipped { param: param.clone(), reason: reason.clone() });
                }
            }
        }
    }
    Ok(out)
}
