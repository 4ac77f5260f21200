//! The tool's numbers behind each claim of [`super::table`]: every sweep,
//! step, admittance band and variant the verdicts need, computed through the
//! public model and analysis APIs.

use super::table::{self, Kind, CLAIMS, FIG2_ZG, FIG2_ZG_ALT, LOW_BAND};
use crate::analysis::admittance::{device_admittance, log_grid, to_pu};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::{closed_loop_eigenvalues, rightmost};
use crate::analysis::sweep::{critical, grid, Critical};
use crate::analysis::timedomain::{analyse, simulate, SimOptions, SimReport, SimRun};
use crate::model::options::VgKind;
use crate::model::presets::preset;
use crate::model::scenario::OpSpec;
use crate::model::{Mode, Params, Scenario};
use num_complex::Complex64;

/// The presets compared, in column order; the last is the HYB_PLL candidate
/// (it equals paper-demo for the other modes).
pub const PRESETS: [&str; 3] = ["paper-literal", "paper-demo", table::CANDIDATE];

/// Scan density before the critical bisection.
const SCAN: usize = 141;
/// Points of the rightmost-real-part profile along a sweep.
const PROFILE: usize = 71;
/// Frequencies of the low-frequency admittance band (log-spaced).
const BAND_POINTS: usize = 401;

/// The admittance at one frequency, pu.
#[derive(Clone, Copy, Debug)]
pub struct BandPoint {
    /// dq-frame frequency, Hz.
    pub f_hz: f64,
    /// `Y+`, pu.
    pub y_plus: Complex64,
    /// Largest singular value of `Y_dq`, pu.
    pub sigma: f64,
    /// `|Ydd|`, `|Yqq|`, pu (PCC-voltage frame).
    pub ydd: f64,
    pub yqq: f64,
}

/// How a run through the paper's step ends.
#[derive(Clone, Debug)]
pub struct StepOutcome {
    /// Largest `|P - P(0)|` before the step, pu: a drift means the starting
    /// equilibrium is unstable.
    pub pre_drift: f64,
    /// P at the equilibrium after the step (references frozen), pu, or why
    /// Newton found none.
    pub after_p: Result<f64, String>,
    /// P at the end of the run and its spread (max - min) over the last
    /// [`END_WINDOW`] s, pu.
    pub end_p: f64,
    pub end_spread: f64,
    /// Largest `|P - P_after|` after the step, pu.
    pub max_dev: f64,
    pub diverged: bool,
    /// No divergence, no drift before the step, and the run ends at rest at
    /// the new equilibrium, or (a slow mode) the linearisation after the step
    /// is stable and P has closed more than half of its largest distance to
    /// the new equilibrium.
    pub settles: bool,
    /// Settles by the second rule: still on its way at the end of the run.
    pub slow: bool,
}

/// Window at the end of a run over which "at rest" is judged, s.
pub const END_WINDOW: f64 = 0.25;
/// Largest drift before the step, spread at the end and distance from the
/// new equilibrium (pu of P) that still count as at rest.
const REST_PU: f64 = 5e-3;

fn step_outcome(run: &SimRun, report: &SimReport, t_step: f64) -> StepOutcome {
    let p0 = run.samples.first().map(|s| s.p).unwrap_or(f64::NAN);
    let pre_drift = run.samples.iter().filter(|s| s.t < t_step).map(|s| (s.p - p0).abs()).fold(0.0, f64::max);
    let t_end = run.samples.last().map(|s| s.t).unwrap_or(0.0);
    let tail: Vec<f64> = run.samples.iter().filter(|s| s.t >= t_end - END_WINDOW).map(|s| s.p).collect();
    let (lo, hi) = tail.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    let end_p = tail.last().copied().unwrap_or(f64::NAN);
    let after_p = match (&report.after, &report.after_error) {
        (Some(op), _) => Ok(op.p),
        (None, Some(e)) => Err(e.clone()),
        (None, None) => Err("not computed".into()),
    };
    let max_dev = match &after_p {
        Ok(pa) => run.samples.iter().filter(|s| s.t >= t_step).map(|s| (s.p - pa).abs()).fold(0.0, f64::max),
        Err(_) => f64::NAN,
    };
    let clean = run.diverged.is_none() && pre_drift < REST_PU;
    let end_dev = after_p.as_ref().map(|p| (end_p - p).abs()).unwrap_or(f64::NAN);
    let at_rest = clean && hi - lo < REST_PU && end_dev < REST_PU;
    let linear_stable = report.linear.as_ref().is_some_and(|l| l.stable);
    let slow = !at_rest && clean && linear_stable && end_dev < 0.5 * max_dev;
    StepOutcome {
        pre_drift,
        after_p,
        end_p,
        end_spread: hi - lo,
        max_dev,
        diverged: run.diverged.is_some(),
        settles: at_rest || slow,
        slow,
    }
}

impl StepOutcome {
    /// How a settling run settles, as a clause.
    pub fn settle_text(&self) -> String {
        match (&self.after_p, self.slow) {
            (Ok(p), true) => format!(
                ", approaches the new equilibrium slowly (P {:.3} pu at the end, {:.3} pu at the equilibrium, from a largest distance of {:.3} pu)",
                self.end_p, p, self.max_dev
            ),
            _ => ", settles at the new equilibrium".into(),
        }
    }

    /// Why the run does not count as settling, if it does not.
    pub fn why_not(&self) -> Option<String> {
        if self.settles {
            return None;
        }
        let mut r = Vec::new();
        if self.diverged {
            if let Err(e) = &self.after_p {
                r.push(format!("with the references frozen there is no equilibrium after the step ({e})"));
            }
            return (!r.is_empty()).then(|| r.join("; "));
        }
        if self.pre_drift >= REST_PU {
            r.push(format!(
                "the equilibrium before the step is unstable (P drifts by {:.3} pu before the step)",
                self.pre_drift
            ));
        }
        match &self.after_p {
            Err(e) => r.push(format!("with the references frozen there is no equilibrium after the step ({e})")),
            Ok(p) if (self.end_p - p).abs() >= REST_PU && self.end_p.is_finite() => {
                r.push(format!("P ends at {:.3} pu, not at the new equilibrium's {:.3} pu", self.end_p, p))
            }
            _ => {}
        }
        if self.end_spread >= REST_PU && self.end_spread.is_finite() {
            r.push(format!("P still swings by {:.3} pu in the last {END_WINDOW} s", self.end_spread));
        }
        (!r.is_empty()).then(|| r.join("; "))
    }
}

/// One mode under one preset.
pub struct ModeEvidence {
    pub preset: &'static str,
    pub name: &'static str,
    pub mode: Mode,
    pub scenario: Scenario,
    /// The paper's sweep for this mode.
    pub sweep: (f64, f64),
    /// First stability change along the sweep, if any.
    pub critical: Option<Critical>,
    /// Rightmost eigenvalue at the sweep's start.
    pub start_rightmost: Complex64,
    /// `(Zg, rightmost real part)` along the sweep (`None`: no operating
    /// point).
    pub profile: Vec<(f64, Option<f64>)>,
    /// The paper's step (table), run from the scenario's step time.
    pub run: SimRun,
    pub report: SimReport,
    pub step: StepOutcome,
    /// Rightmost eigenvalue at the step's starting Zg and at [`FIG2_ZG`].
    pub at_step_from: Option<Complex64>,
    pub at_fig2: Option<Complex64>,
    /// Low-frequency band at [`FIG2_ZG`] and at [`FIG2_ZG_ALT`].
    pub band: Vec<BandPoint>,
    pub band_alt: Vec<BandPoint>,
    /// The band's mirror at [`FIG2_ZG`]: the same dq-frame frequencies with
    /// the negative sign, ascending (`Y+(-f)` is not `conj(Y+(f))`, so this
    /// side is its own check; natural frame just below the fundamental).
    pub band_neg: Vec<BandPoint>,
    /// Magnitude of the line's admittance at the fundamental, pu, at
    /// [`FIG2_ZG`] (`1/|Rg + j Zg|`).
    pub y_line: f64,
    /// Stable SCR intervals over SCR 0.5 .. 50, each edge bisected.
    pub scr_ranges: Vec<ScrRange>,
    /// SCR below which no operating point exists, if any.
    pub scr_infeasible_below: Option<f64>,
}

/// One stable SCR interval. An edge where stability is lost is bisected to
/// the sweep's tolerance and carries the frequency of the crossing mode; an
/// edge at the end of the scan or at the feasibility limit carries none and
/// is the last stable scan point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ScrRange {
    /// Lowest and highest stable SCR.
    pub lo: f64,
    pub hi: f64,
    /// dq-frame frequency (Hz) of the mode that crosses at the low and the
    /// high edge.
    pub lo_hz: Option<f64>,
    pub hi_hz: Option<f64>,
}

impl ScrRange {
    /// Width in decades of SCR.
    pub fn decades(&self) -> f64 {
        (self.hi / self.lo).log10()
    }
}

/// A HYB_PLL law variant checked over the whole sweep and the step.
pub struct Variant {
    pub label: String,
    pub scenario: Scenario,
    /// Rightmost eigenvalue at the step's starting Zg and at its end.
    pub at_from: Result<Complex64, String>,
    pub at_to: Result<Complex64, String>,
    /// Largest rightmost real part along the sweep and where.
    pub worst: Option<(f64, f64)>,
    /// First stability change along the sweep.
    pub critical: Option<Critical>,
    /// Stable at every sweep point.
    pub stable_throughout: bool,
    /// The step: diverged, or the dominant oscillation grows.
    pub step_fails: Option<bool>,
    pub step_text: String,
}

impl Variant {
    /// A cure holds over the whole sweep and survives the paper's step.
    pub fn is_cure(&self) -> bool {
        self.stable_throughout && self.step_fails == Some(false)
    }
}

/// The candidate moved by one parameter.
pub struct Robustness {
    pub label: String,
    pub variant: Variant,
    /// Over [`table::CANDIDATE_BAND`] at [`FIG2_ZG`]: the smallest ratio
    /// `|Y+| / |Y+ of GFM|` and the smallest `Re Y+` (pu).
    pub min_ratio: f64,
    pub min_re: f64,
}

/// A control law of a preset that the paper's equations do not have, and
/// that the judge can take out again to see which verdicts rest on it.
#[derive(Clone, Copy)]
pub struct Law {
    /// The scenario key, as the document names it.
    pub key: &'static str,
    /// Whether the scenario carries the law.
    pub present: fn(&Scenario) -> bool,
    /// Takes the law out (the paper's equation as written).
    pub remove: fn(&mut Scenario),
}

/// The laws re-evaluated by removal: the voltage feed-forward of the current
/// loop (eq. (3) has none) and the Q-V droop of the droop modes (the paper
/// tabulates none). HYB_PLL's `hpll.rv` and `hpll.kqp` are named on every
/// HYB_PLL verdict instead ([`super::verdict::laws_not_in_paper`]).
pub const REMOVABLE_LAWS: [Law; 2] = [
    Law { key: "vff", present: |s| s.ctrl.vff != 0.0, remove: |s| s.ctrl.vff = 0.0 },
    Law { key: "nq", present: |s| s.ctrl.nq != 0.0, remove: |s| s.ctrl.nq = 0.0 },
];

/// The four modes of a preset with one law taken out.
pub struct WithoutLaw {
    pub preset: &'static str,
    pub law: &'static str,
    /// In the order of [`Mode::PAPER`].
    pub modes: Vec<ModeEvidence>,
}

/// Everything the document reports.
pub struct Evidence {
    /// `[preset][mode]` in the order of [`PRESETS`] and [`Mode::PAPER`].
    pub modes: Vec<Vec<ModeEvidence>>,
    /// Each preset again with each of [`REMOVABLE_LAWS`] it carries taken out.
    pub without: Vec<WithoutLaw>,
    /// HYB_PLL with the literal gains: rightmost eigenvalue at
    /// [`STRONG_GRID_ZG`] and along the sweep.
    pub hyb_pll_rhp: Vec<(f64, Complex64)>,
    /// HYB_PLL as written (no `hpll.rv`, no `hpll.kqp`), exporting: the
    /// stable Zg interval around [`STRONG_GRID_ZG`], literal gains first,
    /// then paper-demo's gains.
    pub hyb_pll_strong: Vec<StrongGrid>,
    /// HYB_PLL variants, each over the sweep and the step.
    pub variants: Vec<Variant>,
    /// HYB_PLL importing (P of the preset with its sign turned):
    /// `(label, first crossing)` over the sweep, and whether it starts stable.
    pub importing: Vec<(String, Option<Critical>, bool)>,
    /// Literal GFM: the first stability change below the paper's sweep.
    pub literal_gfm_crossing: Option<Critical>,
    /// The candidate with each parameter moved by -20 % and +20 %.
    pub robustness: Vec<Robustness>,
    /// With the demo gains and no power feedback, the smallest `hpll.rv`
    /// (ohm, to 0.05 ohm) at which HYB_PLL is stable over the whole sweep,
    /// searched up to paper-demo's value.
    pub rv_min: Option<f64>,
    /// The first frequency (Hz) from 0.1 to 100 Hz at which the candidate's
    /// HYB_PLL `|Y+|` is no longer above paper-demo's GFM (at [`FIG2_ZG`]),
    /// with the frequency before it.
    pub candidate_order_fails: Option<(f64, f64)>,
    /// Zg (pu) of the paper's two line inductances (strong, weak label), and
    /// whether the operating point exists there with paper-demo.
    pub line_labels: Option<[(f64, bool); 2]>,
    /// The same two inductances if the paper's grid voltage were a phase
    /// peak instead of the line-line rms the tool assumes: Zg (pu) on that
    /// base, and whether paper-demo's GFM, run on that base, has an operating
    /// point there.
    pub line_labels_phase_peak: Option<[(f64, bool); 2]>,
}

/// HYB_PLL as written on strong grids: whether it is stable at
/// [`STRONG_GRID_ZG`], and the stability changes found scanning from there
/// towards [`STRONG_SCAN`]`.0` (stronger) and towards [`STRONG_SCAN`]`.1`.
pub struct StrongGrid {
    pub label: String,
    pub stable_at: bool,
    pub stronger: Option<Critical>,
    pub weaker: Option<Critical>,
}

/// Zg (pu) of a strong grid at which HYB_PLL as written is checked, below
/// the paper's sweep.
pub const STRONG_GRID_ZG: f64 = 0.1;
/// The scan for HYB_PLL's strong-grid stability limit, Zg pu.
pub const STRONG_SCAN: (f64, f64) = (0.02, table::PLL_SWEEP.1);

impl Evidence {
    pub fn get(&self, preset: &str, name: &str) -> &ModeEvidence {
        self.modes_of(preset).iter().find(|m| m.name == name).expect("every paper mode is gathered")
    }

    /// The four modes of a preset.
    pub fn modes_of(&self, preset: &str) -> &[ModeEvidence] {
        let p = PRESETS.iter().position(|x| *x == preset).expect("a compared preset");
        &self.modes[p]
    }
}

/// A mode's evidence by name among one preset's four.
pub fn find<'a>(modes: &'a [ModeEvidence], name: &str) -> &'a ModeEvidence {
    modes.iter().find(|m| m.name == name).expect("every paper mode is gathered")
}

/// Each preset with each removable law it carries taken out, all four modes.
fn gather_without() -> Result<Vec<WithoutLaw>, AnalysisError> {
    let mut out = Vec::new();
    for p in PRESETS {
        for law in REMOVABLE_LAWS {
            let scenarios: Vec<Scenario> = Mode::PAPER.iter().map(|(_, m)| preset(p, *m)).collect::<Result<_, _>>()?;
            if !scenarios.iter().any(law.present) {
                continue;
            }
            let mut modes = Vec::new();
            for ((name, mode), mut sc) in Mode::PAPER.into_iter().zip(scenarios) {
                (law.remove)(&mut sc);
                modes.push(gather_scenario(p, name, mode, sc)?);
            }
            out.push(WithoutLaw { preset: p, law: law.key, modes });
        }
    }
    Ok(out)
}

fn err(e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError::Failed(e.to_string())
}

pub fn largest_singular_value(y: &nalgebra::Matrix2<Complex64>) -> f64 {
    // sigma_max^2 = largest eigenvalue of Y^H Y (2x2 Hermitian).
    let h = y.adjoint() * y;
    let (a, d) = (h[(0, 0)].re, h[(1, 1)].re);
    let b = h[(0, 1)].norm();
    (0.5 * (a + d) + (0.25 * (a - d) * (a - d) + b * b).sqrt()).sqrt()
}

fn rightmost_at(params: &Params, zg: f64) -> Result<Complex64, AnalysisError> {
    let e = closed_loop_eigenvalues(&params.with_zg(zg))?;
    rightmost(&e).ok_or_else(|| AnalysisError::Failed("empty spectrum".into()))
}

/// `(Zg, rightmost real part)` at `n` points of the sweep.
pub fn profile(params: &Params, sweep: (f64, f64), n: usize) -> Vec<(f64, Option<f64>)> {
    grid(sweep.0, sweep.1, n).into_iter().map(|zg| (zg, rightmost_at(params, zg).ok().map(|l| l.re))).collect()
}

/// The low-frequency admittance band of `params` at `zg`: `lo_hi` Hz
/// (dq frame, both > 0), log-spaced.
pub fn band(params: &Params, zg: f64, lo_hi: (f64, f64)) -> Result<Vec<BandPoint>, AnalysisError> {
    band_at(params, zg, &log_grid(lo_hi.0, lo_hi.1, BAND_POINTS).map_err(err)?)
}

/// The mirror of [`band`]: dq-frame `-lo_hi.1 .. -lo_hi.0` Hz, ascending.
pub fn band_negative(params: &Params, zg: f64, lo_hi: (f64, f64)) -> Result<Vec<BandPoint>, AnalysisError> {
    let pos = log_grid(lo_hi.0, lo_hi.1, BAND_POINTS).map_err(err)?;
    band_at(params, zg, &pos.iter().rev().map(|f| -f).collect::<Vec<_>>())
}

fn band_at(params: &Params, zg: f64, freqs: &[f64]) -> Result<Vec<BandPoint>, AnalysisError> {
    let p = params.with_zg(zg);
    let dev = device_admittance(&p).map_err(err)?;
    let zbase = p.base.zbase;
    Ok(dev
        .curve(freqs)
        .map_err(err)?
        .into_iter()
        .map(|pt| {
            let y = to_pu(&pt.y_dq, zbase);
            BandPoint {
                f_hz: pt.f_hz,
                y_plus: pt.y_plus * zbase,
                sigma: largest_singular_value(&y),
                ydd: y[(0, 0)].norm(),
                yqq: y[(1, 1)].norm(),
            }
        })
        .collect())
}

/// Points of the SCR scan (log-spaced from [`SCR_SCAN`]'s first to its last
/// SCR) before each edge is bisected.
pub const SCR_POINTS: usize = 301;
/// The SCR scan: from 50 down to 0.5.
pub const SCR_SCAN: (f64, f64) = (50.0, 0.5);

fn stable_scr_ranges(params: &Params) -> Result<(Vec<ScrRange>, Option<f64>), AnalysisError> {
    let zgs: Vec<f64> =
        grid((1.0 / SCR_SCAN.0).ln(), (1.0 / SCR_SCAN.1).ln(), SCR_POINTS).into_iter().map(f64::exp).collect();
    let states: Vec<Option<bool>> = zgs.iter().map(|&zg| rightmost_at(params, zg).ok().map(|l| l.re < 0.0)).collect();
    let infeasible = zgs.iter().zip(&states).find(|(_, s)| s.is_none()).map(|(z, _)| 1.0 / z);
    // An edge between two solved points is bisected; one next to an
    // unsolvable point or at the scan's end stays at the last stable point.
    let edge = |k_stable: usize, k_other: Option<usize>| -> Result<(f64, Option<f64>), AnalysisError> {
        let z = zgs[k_stable];
        match k_other.filter(|&k| states[k].is_some()) {
            Some(k) => Ok(match critical(params, z, zgs[k], 2)? {
                Some(c) => (c.scr, Some(c.freq_hz)),
                None => (1.0 / z, None),
            }),
            None => Ok((1.0 / z, None)),
        }
    };
    let mut ranges = Vec::new();
    let mut k = 0;
    while k < zgs.len() {
        if states[k] != Some(true) {
            k += 1;
            continue;
        }
        let start = k;
        while k + 1 < zgs.len() && states[k + 1] == Some(true) {
            k += 1;
        }
        // Zg rises with k: the start is the high-SCR edge.
        let (hi, hi_hz) = edge(start, start.checked_sub(1))?;
        let (lo, lo_hz) = edge(k, (k + 1 < zgs.len()).then_some(k + 1))?;
        ranges.push(ScrRange { lo, hi, lo_hz, hi_hz });
        k += 1;
    }
    Ok((ranges, infeasible))
}

/// The paper's sweep and step for a mode, from the claim table.
fn paper_sweep_step(mode: Mode) -> ((f64, f64), table::Step) {
    let sync_of = |c: &table::Claim| Mode::from_name(c.mode).map(|m| m.sync);
    let sweep = CLAIMS
        .iter()
        .find(|c| matches!(c.kind, Kind::LosesStability { .. }) && sync_of(c) == Some(mode.sync))
        .and_then(|c| c.sweep())
        .expect("a sweep per synchronisation");
    let step = CLAIMS
        .iter()
        .find(|c| c.step().is_some() && sync_of(c) == Some(mode.sync))
        .and_then(|c| c.step())
        .expect("a step per synchronisation");
    (sweep, step)
}

/// Runs the paper's step on a scenario; `(run, report)`.
fn run_step(sc: &Scenario, step: table::Step) -> Result<(SimRun, SimReport), AnalysisError> {
    let mut sc = sc.clone();
    sc.zg = step.zg_from;
    sc.step.zg_to = step.zg_to;
    let params = Params::from_scenario(&sc)?;
    let opts = SimOptions::from_scenario(&sc);
    let run = simulate(&params, &opts).map_err(|e| AnalysisError::Failed(e.to_string()))?;
    let report = analyse(&run, &opts);
    Ok((run, report))
}

/// The dominant oscillation of a run, if it carries real amplitude.
pub fn dominant(report: &SimReport) -> Option<&crate::analysis::oscillation::Dominant> {
    report.oscillation().dominant.as_ref().filter(|d| d.amplitude.abs() > 1e-6)
}

fn gather_mode(preset_name: &'static str, name: &'static str, mode: Mode) -> Result<ModeEvidence, AnalysisError> {
    gather_scenario(preset_name, name, mode, preset(preset_name, mode)?)
}

fn gather_scenario(
    preset_name: &'static str,
    name: &'static str,
    mode: Mode,
    scenario: Scenario,
) -> Result<ModeEvidence, AnalysisError> {
    let params = Params::from_scenario(&scenario)?;
    let (sweep, step) = paper_sweep_step(mode);
    let crit = critical(&params, sweep.0, sweep.1, SCAN)?;
    let start_rightmost = rightmost_at(&params, sweep.0)?;
    let (run, report) = run_step(&scenario, step)?;
    let step_out = step_outcome(&run, &report, scenario.step.t);
    let (scr_ranges, scr_infeasible_below) = stable_scr_ranges(&params)?;
    let line = params.with_zg(FIG2_ZG);
    let z_line = Complex64::new(line.line.rg, line.base.w0 * line.line.lg) / line.base.zbase;
    Ok(ModeEvidence {
        preset: preset_name,
        name,
        mode,
        sweep,
        critical: crit,
        start_rightmost,
        profile: profile(&params, sweep, PROFILE),
        run,
        report,
        step: step_out,
        at_step_from: rightmost_at(&params, step.zg_from).ok(),
        at_fig2: rightmost_at(&params, FIG2_ZG).ok(),
        band: band(&params, FIG2_ZG, LOW_BAND)?,
        band_alt: band(&params, FIG2_ZG_ALT, LOW_BAND)?,
        band_neg: band_negative(&params, FIG2_ZG, LOW_BAND)?,
        y_line: 1.0 / z_line.norm(),
        scr_ranges,
        scr_infeasible_below,
        scenario,
    })
}

/// A HYB_PLL scenario checked over the sweep and the step.
pub fn variant(label: &str, sc: Scenario) -> Result<Variant, AnalysisError> {
    let (sweep, step) = paper_sweep_step(Mode::HYB_PLL);
    let params = Params::from_scenario(&sc)?;
    let prof = profile(&params, sweep, PROFILE);
    let worst = prof.iter().filter_map(|(z, r)| r.map(|r| (*z, r))).max_by(|a, b| a.1.total_cmp(&b.1));
    let stable_throughout = prof.iter().all(|(_, r)| r.is_some_and(|r| r < 0.0));
    let crit = critical(&params, sweep.0, sweep.1, SCAN)?;
    let (step_fails, step_text) = match run_step(&sc, step) {
        Ok((run, report)) => {
            let out = step_outcome(&run, &report, sc.step.t);
            let dom = dominant(&report);
            let fails = !out.settles || dom.is_some_and(|d| d.grows);
            // A fit of a run that leaves its equilibrium without diverging
            // reads nothing meaningful; only a growing one is reported.
            let dom = dom.filter(|d| out.settles || d.grows);
            let mut text = match (&run.diverged, dom) {
                (Some(d), _) => format!("diverges at t = {:.3} s ({})", d.t, d.reason),
                (None, Some(d)) => format!(
                    "{} at {:.2} Hz (sigma {:+.2} 1/s)",
                    if d.grows { "grows" } else { "decays" },
                    d.freq_hz,
                    d.sigma
                ),
                (None, None) if out.settles => "no oscillation found".into(),
                (None, None) => "does not diverge".into(),
            };
            if out.settles {
                text.push_str(&out.settle_text());
            } else if let Some(w) = out.why_not() {
                text = format!("{text}; {w}");
            }
            (Some(fails), text)
        }
        Err(e) => (None, format!("cannot start: {e}")),
    };
    Ok(Variant {
        label: label.into(),
        at_from: rightmost_at(&params, step.zg_from).map_err(|e| e.to_string()),
        at_to: rightmost_at(&params, step.zg_to).map_err(|e| e.to_string()),
        worst,
        critical: crit,
        stable_throughout,
        step_fails,
        step_text,
        scenario: sc,
    })
}

fn demo_without_rv() -> Result<Scenario, AnalysisError> {
    let mut s = preset("paper-demo", Mode::HYB_PLL)?;
    s.ctrl.hpll.rv = 0.0;
    Ok(s)
}

fn gather_variants() -> Result<Vec<Variant>, AnalysisError> {
    let lit = || preset("paper-literal", Mode::HYB_PLL);
    let mut v = Vec::new();
    v.push(variant("literal gains (paper-literal)", lit()?)?);
    let mut s = lit()?;
    s.ctrl.hpll.kqp = -0.005;
    v.push(variant("literal gains + kqp = -0.005 A/W", s)?);
    let mut s = lit()?;
    s.ctrl.hpll.kqp = 0.005;
    v.push(variant("literal gains + kqp = +0.005 A/W", s)?);
    v.push(variant("demo gains without rv", demo_without_rv()?)?);
    v.push(variant("demo gains, rv = 30 ohm (paper-demo)", preset("paper-demo", Mode::HYB_PLL)?)?);
    let mut s = demo_without_rv()?;
    s.ctrl.hpll.rv = 11.0;
    v.push(variant("demo gains, rv = 11 ohm", s)?);
    let mut s = demo_without_rv()?;
    s.ctrl.hpll.kqp = -0.02;
    v.push(variant("demo gains without rv, kqp = -0.02 A/W", s)?);
    for (wpf, label) in [(std::f64::consts::TAU * 10.0, "2 pi 10"), (std::f64::consts::TAU * 20.0, "2 pi 20")] {
        let mut s = demo_without_rv()?;
        s.ctrl.hpll.kqp = -0.005;
        s.ctrl.hpll.wpf = wpf;
        v.push(variant(&format!("demo gains without rv, kqp = -0.005 A/W, wpf = {label} rad/s"), s)?);
    }
    v.push(variant(&format!("{} (candidate)", table::CANDIDATE), preset(table::CANDIDATE, Mode::HYB_PLL)?)?);
    Ok(v)
}

fn gather_importing() -> Result<Vec<(String, Option<Critical>, bool)>, AnalysisError> {
    let (sweep, _) = paper_sweep_step(Mode::HYB_PLL);
    let mut out = Vec::new();
    let cases: [(&str, Scenario); 3] = [
        ("literal gains", preset("paper-literal", Mode::HYB_PLL)?),
        ("demo gains without rv", demo_without_rv()?),
        ("demo gains, rv = 30 ohm (paper-demo)", preset("paper-demo", Mode::HYB_PLL)?),
    ];
    for (label, mut sc) in cases {
        sc.op = OpSpec::PQ { p: -sc.op.p(), q: 0.0 };
        let params = Params::from_scenario(&sc)?;
        let starts = rightmost_at(&params, sweep.0)?.re < 0.0;
        out.push((label.to_string(), critical(&params, sweep.0, sweep.1, SCAN)?, starts));
    }
    Ok(out)
}

fn stable_over_sweep(sc: &Scenario) -> Result<bool, AnalysisError> {
    let (sweep, _) = paper_sweep_step(Mode::HYB_PLL);
    let params = Params::from_scenario(sc)?;
    Ok(rightmost_at(&params, sweep.0).is_ok_and(|l| l.re < 0.0) && critical(&params, sweep.0, sweep.1, SCAN)?.is_none())
}

fn rv_min() -> Result<Option<f64>, AnalysisError> {
    let hi_rv = preset("paper-demo", Mode::HYB_PLL)?.ctrl.hpll.rv;
    let with = |rv: f64| -> Result<bool, AnalysisError> {
        let mut sc = demo_without_rv()?;
        sc.ctrl.hpll.rv = rv;
        stable_over_sweep(&sc)
    };
    if !with(hi_rv)? {
        return Ok(None);
    }
    let (mut lo, mut hi) = (0.0, hi_rv);
    while hi - lo > 0.05 {
        let mid = 0.5 * (lo + hi);
        if with(mid)? {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    Ok(Some(hi))
}

/// The relative move of each candidate parameter in the robustness check.
pub const ROBUSTNESS: f64 = 0.2;

/// The candidate's five parameters, each moved by -20 % and +20 %.
fn gather_robustness(gfm: &ModeEvidence) -> Result<Vec<Robustness>, AnalysisError> {
    type Edit = fn(&mut Scenario, f64);
    let params: [(&str, Edit); 5] = [
        ("kpv", |s, k| s.ctrl.kpv *= k),
        ("kiv", |s, k| s.ctrl.kiv *= k),
        ("hpll.rv", |s, k| s.ctrl.hpll.rv *= k),
        ("hpll.kqp", |s, k| s.ctrl.hpll.kqp *= k),
        ("hpll.wpf", |s, k| s.ctrl.hpll.wpf *= k),
    ];
    let gfm_band = band(&Params::from_scenario(&gfm.scenario)?, FIG2_ZG, table::CANDIDATE_BAND)?;
    let mut out = Vec::new();
    for (name, edit) in params {
        for k in [1.0 - ROBUSTNESS, 1.0 + ROBUSTNESS] {
            let mut sc = preset(table::CANDIDATE, Mode::HYB_PLL)?;
            edit(&mut sc, k);
            let label = format!("{name} {:+.0} %", 100.0 * (k - 1.0));
            let b = band(&Params::from_scenario(&sc)?, FIG2_ZG, table::CANDIDATE_BAND)?;
            let min_ratio =
                b.iter().zip(&gfm_band).map(|(a, g)| a.y_plus.norm() / g.y_plus.norm()).fold(f64::INFINITY, f64::min);
            let min_re = b.iter().map(|a| a.y_plus.re).fold(f64::INFINITY, f64::min);
            out.push(Robustness { variant: variant(&label, sc)?, label, min_ratio, min_re });
        }
    }
    Ok(out)
}

/// Runs every analysis the document needs.
pub fn gather() -> Result<Evidence, AnalysisError> {
    let mut modes = Vec::new();
    for p in PRESETS {
        let mut row = Vec::new();
        for (name, mode) in Mode::PAPER {
            row.push(gather_mode(p, name, mode)?);
        }
        modes.push(row);
    }
    let literal = Params::from_scenario(&preset("paper-literal", Mode::HYB_PLL)?)?;
    let mut hyb_pll_rhp = Vec::new();
    let (pll_sweep, _) = paper_sweep_step(Mode::HYB_PLL);
    for zg in std::iter::once(STRONG_GRID_ZG).chain(grid(pll_sweep.0, pll_sweep.1, 8)) {
        hyb_pll_rhp.push((zg, rightmost_at(&literal, zg)?));
    }
    let literal_gfm = Params::from_scenario(&preset("paper-literal", Mode::GFM)?)?;
    let (droop_sweep, _) = paper_sweep_step(Mode::GFM);
    let literal_gfm_crossing = critical(&literal_gfm, droop_sweep.0, 0.01, 400)?;
    let mut hyb_pll_strong = Vec::new();
    for (label, sc) in
        [("literal gains", preset("paper-literal", Mode::HYB_PLL)?), ("demo gains without rv", demo_without_rv()?)]
    {
        let p = Params::from_scenario(&sc)?;
        hyb_pll_strong.push(StrongGrid {
            label: label.to_string(),
            stable_at: rightmost_at(&p, STRONG_GRID_ZG)?.re < 0.0,
            stronger: critical(&p, STRONG_GRID_ZG, STRONG_SCAN.0, SCAN)?,
            weaker: critical(&p, STRONG_GRID_ZG, STRONG_SCAN.1, SCAN)?,
        });
    }
    let mut ev = Evidence {
        modes,
        without: gather_without()?,
        hyb_pll_strong,
        line_labels_phase_peak: None,
        hyb_pll_rhp,
        variants: gather_variants()?,
        importing: gather_importing()?,
        literal_gfm_crossing,
        robustness: Vec::new(),
        line_labels: None,
        candidate_order_fails: None,
        rv_min: None,
    };
    ev.rv_min = rv_min()?;
    {
        let wide = (LOW_BAND.0, 100.0);
        let c = band(&Params::from_scenario(&preset(table::CANDIDATE, Mode::HYB_PLL)?)?, FIG2_ZG, wide)?;
        let g = band(&Params::from_scenario(&ev.get("paper-demo", "GFM").scenario)?, FIG2_ZG, wide)?;
        ev.candidate_order_fails =
            (1..c.len()).find(|&k| c[k].y_plus.norm() <= g[k].y_plus.norm()).map(|k| (c[k - 1].f_hz, c[k].f_hz));
    }
    ev.robustness = gather_robustness(ev.get("paper-demo", "GFM"))?;
    if let Some(Kind::LineLabels { strong_h, weak_h }) =
        CLAIMS.iter().map(|c| c.kind).find(|k| matches!(k, Kind::LineLabels { .. }))
    {
        let demo = Params::from_scenario(&preset("paper-demo", Mode::GFM)?)?;
        let at = |lg: f64| {
            let zg = demo.base.zg_from_lg(lg);
            (zg, rightmost_at(&demo, zg).is_ok())
        };
        ev.line_labels = Some([at(strong_h), at(weak_h)]);
        // Read as a phase peak, the same voltage is a larger line-line rms:
        // the whole model runs on that base (the SI gains unchanged).
        let mut peak_sc = preset("paper-demo", Mode::GFM)?;
        peak_sc.base.vg_kind = VgKind::PhPeak;
        let peak = Params::from_scenario(&peak_sc)?;
        let at_peak = |lg: f64| {
            let zg = peak.base.zg_from_lg(lg);
            (zg, rightmost_at(&peak, zg).is_ok())
        };
        ev.line_labels_phase_peak = Some([at_peak(strong_h), at_peak(weak_h)]);
    }
    Ok(ev)
}
