//! Verdicts: each claim of [`super::table`] judged against the evidence of
//! one preset. The wording of every verdict is fixed here, once.

use super::evidence::{dominant, find, BandPoint, Evidence, ModeEvidence};
use super::table::{claim, Claim, Kind};
use crate::model::Mode;
use std::fmt;

/// What the tool found for a claim.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// Found by the tool with a preset that was not tuned to it.
    Reproduced,
    /// Found, but the preset was chosen to produce it: agreement by
    /// construction, not a prediction.
    MatchedByCalibration,
    /// The behaviour (instability, decay) is there; the frequency is outside
    /// the tolerance. `calibrated`: the behaviour itself was tuned for.
    FrequencyDiffers {
        calibrated: bool,
    },
    /// Holds over part of the sweep or band only.
    HoldsInPart,
    /// Not in `|Y+|`, the metric of the paper's Fig. 2 (complex-vector dq
    /// frame), but in sigma_max of Y_dq over the whole band.
    MetricDependent,
    /// Found, but it follows from other claims (its dependencies), at least
    /// one of which the preset was tuned to: no independent prediction.
    FollowsFromCalibrated,
    NotReproduced,
    /// The tool cannot test it (hardware).
    OutOfScope,
    /// The model has no part for it.
    NotModelled,
    /// The paper contradicts itself.
    PaperInconsistent,
    /// The paper does not give what the model needs.
    PaperOmits,
    /// A difference between the paper's set-up and the tool's that the tool
    /// shows to have no effect.
    NoEffect,
    /// The paper's statement checks out against its own numbers.
    PaperConsistent,
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let s = match self {
            Verdict::Reproduced => "reproduced",
            Verdict::MatchedByCalibration => "matched by calibration",
            Verdict::FrequencyDiffers { calibrated: false } => "behaviour reproduced, frequency not",
            Verdict::FrequencyDiffers { calibrated: true } => "behaviour matched by calibration, frequency not",
            Verdict::HoldsInPart => "holds in part",
            Verdict::MetricDependent => "not reproduced in Y+ (the paper's metric); holds in sigma_max",
            Verdict::FollowsFromCalibrated => "follows from calibrated claims",
            Verdict::NotReproduced => "not reproduced",
            Verdict::OutOfScope => "out of scope",
            Verdict::NotModelled => "not modelled",
            Verdict::PaperInconsistent => "inconsistent in the paper",
            Verdict::PaperOmits => "not given in the paper",
            Verdict::NoEffect => "no effect",
            Verdict::PaperConsistent => "consistent",
        };
        f.write_str(s)
    }
}

impl Verdict {
    /// Whether the claim is supported (fully) by the tool's numbers.
    pub fn supports(&self) -> bool {
        matches!(self, Verdict::Reproduced | Verdict::MatchedByCalibration | Verdict::FollowsFromCalibrated)
    }

    /// The class a verdict falls in when a law is taken out: a verdict
    /// "rests on" the law when its class changes. Supported (0), the
    /// behaviour without the frequency (1), in part or in another metric
    /// (2), contradicted (3); verdicts about the paper itself are their own
    /// class (4).
    pub fn class(&self) -> u8 {
        match self {
            v if v.supports() => 0,
            Verdict::FrequencyDiffers { .. } => 1,
            Verdict::HoldsInPart | Verdict::MetricDependent => 2,
            Verdict::NotReproduced => 3,
            _ => 4,
        }
    }
}

/// A verdict with the numbers behind it.
#[derive(Clone, Debug)]
pub struct Outcome {
    pub verdict: Verdict,
    /// Laws in the preset that the paper does not have, if the result
    /// depends on the mode carrying them (HYB_PLL's `rv`, `kqp`).
    pub needs_law: Option<String>,
    /// For [`Verdict::FollowsFromCalibrated`]: the ids of the claims it
    /// follows from.
    pub follows_from: Vec<&'static str>,
    /// Laws of [`super::evidence::REMOVABLE_LAWS`] whose removal changes the
    /// verdict's class, with the verdict without the law.
    pub rests_on: Vec<(&'static str, Verdict)>,
    /// A qualification the verdict itself carries (e.g. that another mode
    /// than the paper's decides it), short and long.
    pub caveat: Option<(String, String)>,
    /// For the admittance claims, judged on the positive side of 0 Hz: the
    /// verdict the same check gives on the mirrored band (negative dq-frame
    /// frequencies).
    pub other_side: Option<Verdict>,
    /// The tool's numbers, as a sentence fragment.
    pub measured: String,
}

impl Outcome {
    fn new(verdict: Verdict, measured: String) -> Outcome {
        Outcome {
            verdict,
            needs_law: None,
            follows_from: Vec::new(),
            rests_on: Vec::new(),
            caveat: None,
            other_side: None,
            measured,
        }
    }

    /// Whether the verdict rests on the law `key` (by removal).
    pub fn rests_on_law(&self, key: &str) -> bool {
        self.rests_on.iter().any(|(k, _)| *k == key)
    }

    /// The verdict as the document prints it.
    pub fn label(&self) -> String {
        self.label_with(self.needs_law.clone(), false)
    }

    /// The verdict with only the names of the laws, for the summary.
    pub fn short_label(&self) -> String {
        let names = self.needs_law.as_ref().map(|l| {
            l.split(", ").filter_map(|x| x.split(" = ").next()).map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
        });
        self.label_with(names, true)
    }

    fn label_with(&self, law: Option<String>, short: bool) -> String {
        let mut head = self.verdict.to_string();
        if !short && !self.follows_from.is_empty() {
            head = format!("{head} ({})", self.follows_from.join(", "));
        }
        if let Some((s, l)) = &self.caveat {
            head = format!("{head}; {}", if short { s } else { l });
        }
        let mut t = match &law {
            Some(l) if self.verdict.supports() || matches!(self.verdict, Verdict::FrequencyDiffers { .. }) => {
                format!("{head}; needs a law the paper does not have ({l})")
            }
            Some(l) => format!("{head}, even with a law the paper does not have ({l})"),
            None => head,
        };
        for (key, without) in &self.rests_on {
            // A higher class is a weaker verdict: the law carries the
            // verdict if taking it out weakens it, and holds it back if
            // taking it out strengthens it.
            let carries = without.class() > self.verdict.class();
            let what = if carries { "rests on" } else { "held back by" };
            if short {
                t.push_str(&format!("; {what} `{key}`"));
            } else {
                t.push_str(&format!("; {what} `{key}` (without it: {without})"));
            }
        }
        t
    }
}

/// A crossing whose frequency is off by more than this factor is another
/// mode than the paper's: not a reproduction with a frequency error.
pub const SAME_MODE_RATIO: f64 = 2.0;

/// Whether a preset is judged on a claim: the candidate differs from
/// paper-demo only in HYB_PLL, so it is judged only on HYB_PLL's claims.
pub fn applies(c: &Claim, preset: &str) -> bool {
    if independent(c) {
        return preset == "paper-demo";
    }
    preset != super::table::CANDIDATE || c.mode == "HYB_PLL"
}

/// Claims about the paper itself, the same under every preset (judged once).
pub fn independent(c: &Claim) -> bool {
    matches!(c.kind, Kind::Experiment { .. } | Kind::CaptionScr { .. } | Kind::LineLabels { .. })
}

/// HYB_PLL's law variants that the paper does not have, as set in a scenario.
pub fn laws_not_in_paper(m: &ModeEvidence) -> Option<String> {
    if m.mode != Mode::HYB_PLL {
        return None;
    }
    let h = &m.scenario.ctrl.hpll;
    let mut laws = Vec::new();
    if h.rv != 0.0 {
        laws.push(format!("hpll.rv = {} ohm", h.rv));
    }
    if h.kqp != 0.0 {
        laws.push(format!("hpll.kqp = {} A/W with wpf = {} rad/s", h.kqp, h.wpf));
    }
    (!laws.is_empty()).then(|| laws.join(", "))
}

fn calibrated(c: &Claim, preset: &str) -> bool {
    c.calibrated_by.contains(&preset)
}

fn found(c: &Claim, preset: &str) -> Verdict {
    if calibrated(c, preset) {
        Verdict::MatchedByCalibration
    } else {
        Verdict::Reproduced
    }
}

/// `lo-hi` ranges (of the first coordinate) where `holds` is true.
pub fn intervals(points: &[(f64, bool)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    let mut open: Option<(f64, f64)> = None;
    for &(x, h) in points {
        match (h, open.as_mut()) {
            (true, Some(r)) => r.1 = x,
            (true, None) => open = Some((x, x)),
            (false, _) => {
                if let Some(r) = open.take() {
                    out.push(r);
                }
            }
        }
    }
    out.extend(open);
    out
}

/// `a-b, c-d` with the given number of decimals.
pub fn ranges_text(r: &[(f64, f64)], decimals: usize) -> String {
    if r.is_empty() {
        return "nowhere".into();
    }
    r.iter()
        .map(|(a, b)| match (a == b, *a < 0.0 || *b < 0.0) {
            (true, _) => format!("{a:.decimals$}"),
            // "-5.00 to -0.10": a hyphen between negative numbers misreads.
            (false, true) => format!("{a:.decimals$} to {b:.decimals$}"),
            (false, false) => format!("{a:.decimals$}-{b:.decimals$}"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn hz(l: num_complex::Complex64) -> f64 {
    l.im.abs() / std::f64::consts::TAU
}

/// The critical-Zg result of a sweep in words.
pub fn crit_text(m: &ModeEvidence) -> String {
    match &m.critical {
        Some(c) => format!(
            "{} at Zg = {:.4} pu (SCR {:.2}), {:.2} Hz",
            if c.loses_stability { "loses stability" } else { "regains stability" },
            c.zg,
            c.scr,
            c.freq_hz
        ),
        None if m.start_rightmost.re < 0.0 => "stable throughout".to_string(),
        None => format!(
            "unstable throughout (rightmost eigenvalue {:.2} 1/s, {}, at the sweep's start)",
            m.start_rightmost.re,
            if m.start_rightmost.im == 0.0 { "real".to_string() } else { format!("{:.2} Hz", hz(m.start_rightmost)) }
        ),
    }
}

/// The step in words.
pub fn run_text(m: &ModeEvidence) -> String {
    let dom = dominant(&m.report).filter(|d| m.step.settles || d.grows).map(|d| {
        format!(
            "{} at {:.2} Hz (sigma {:+.2} 1/s, {} of the fitted energy)",
            if d.grows { "grows" } else { "decays" },
            d.freq_hz,
            d.sigma,
            share_text(d.energy_share)
        )
    });
    let linear = m.report.linear.as_ref().map(|l| {
        if l.stable {
            "the linearisation after the step is stable, so this is a large-signal loss of synchronism".to_string()
        } else {
            format!("the linearisation after the step is unstable (rightmost {:.2} 1/s)", l.rightmost[0])
        }
    });
    let fft = m.report.oscillation().fft_peak_hz.map(|f| format!(" [FFT {f:.2} Hz]")).unwrap_or_default();
    let grows = dominant(&m.report).is_some_and(|d| d.grows);
    let rest = if m.step.settles {
        format!(";{}", m.step.settle_text().trim_start_matches(','))
    } else {
        match m.step.why_not() {
            Some(w) if !grows => format!("; {w}"),
            _ => String::new(),
        }
    };
    let body = match (&m.run.diverged, dom) {
        (Some(d), dom) => {
            let mut t = format!("diverges at t = {:.3} s ({})", d.t, d.reason);
            if let Some(x) = dom {
                t = format!("{x}, then {t}");
            }
            if let Some(l) = linear {
                t = format!("{t}; {l}");
            }
            t
        }
        (None, Some(x)) => x,
        (None, None) => "no oscillation found".to_string(),
    };
    let before = m
        .at_step_from
        .filter(|l| l.re >= 0.0)
        .map(|l| {
            format!(
                "the equilibrium before the step is unstable (rightmost {:+.2} 1/s), so the run drifts off it and the step acts on a state already moving; ",
                l.re
            )
        })
        .unwrap_or_default();
    format!("{before}{body}{fft}{rest}")
}

/// An energy share (0..1) as a percentage with the digits it needs.
pub fn share_text(share: f64) -> String {
    if share >= 0.1 {
        format!("{:.0} %", 100.0 * share)
    } else {
        format!("{:.2} %", 100.0 * share)
    }
}

/// The paper's claims about one mode.
fn claims_of_mode(mode: &str) -> impl Iterator<Item = &'static Claim> + '_ {
    super::table::CLAIMS.iter().filter(move |d| d.mode == mode)
}

/// The bisected edges of a mode's stable SCR ranges, as a clause.
pub fn edges_text(e: &ModeEvidence) -> String {
    let parts: Vec<String> = e
        .scr_ranges
        .iter()
        .flat_map(|r| [(r.lo, r.lo_hz), (r.hi, r.hi_hz)])
        .filter_map(|(scr, f)| f.map(|f| format!("SCR {scr:.2} ({f:.1} Hz)")))
        .collect();
    if parts.is_empty() {
        String::new()
    } else {
        format!("; {}'s range ends where a mode crosses at {}", e.name, parts.join(" and "))
    }
}

/// Per-frequency comparison of two bands by a metric.
fn compare(a: &[BandPoint], b: &[BandPoint], metric: fn(&BandPoint) -> f64, factor: f64) -> Vec<(f64, bool)> {
    a.iter().zip(b).map(|(x, y)| (x.f_hz, metric(x) > factor * metric(y))).collect()
}

pub fn y_plus_abs(p: &BandPoint) -> f64 {
    p.y_plus.norm()
}
pub fn sigma(p: &BandPoint) -> f64 {
    p.sigma
}

fn span(v: impl Iterator<Item = f64>) -> (f64, f64) {
    v.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), x| (lo.min(x), hi.max(x)))
}

/// A resonance in the band: `(f Hz, peak |Y+|, median |Y+|)` when the
/// largest `|Y+|` lies inside the band (not at an edge) and is more than
/// three times the median.
pub fn resonance(b: &[BandPoint]) -> Option<(f64, f64, f64)> {
    let mut mags: Vec<f64> = b.iter().map(y_plus_abs).collect();
    mags.sort_by(f64::total_cmp);
    let median = mags[mags.len() / 2];
    let (k, peak) = b.iter().enumerate().max_by(|x, y| y_plus_abs(x.1).total_cmp(&y_plus_abs(y.1)))?;
    let interior = k > 0 && k + 1 < b.len();
    (interior && y_plus_abs(peak) > 3.0 * median).then_some((peak.f_hz, y_plus_abs(peak), median))
}

/// Frequency ranges `(lo, hi)` in Hz (or Zg ranges in pu).
pub type Ranges = Vec<(f64, f64)>;

/// The admittance relation `a > b` over the band: a verdict from both
/// metrics, and the ranges where it holds in `|Y+|` and in sigma_max.
pub fn relation_verdict(a: &[BandPoint], b: &[BandPoint], factor: f64) -> (Verdict, Ranges, Ranges) {
    let yp = compare(a, b, y_plus_abs, factor);
    let sg = compare(a, b, sigma, factor);
    let all = |v: &[(f64, bool)]| v.iter().all(|x| x.1);
    let none = |v: &[(f64, bool)]| v.iter().all(|x| !x.1);
    // Judged in |Y+|, the paper's metric; sigma_max only qualifies a
    // relation that fails in |Y+| everywhere.
    let verdict = if all(&yp) {
        Verdict::Reproduced
    } else if !none(&yp) {
        Verdict::HoldsInPart
    } else if all(&sg) {
        Verdict::MetricDependent
    } else {
        Verdict::NotReproduced
    };
    (verdict, intervals(&yp), intervals(&sg))
}

/// Where a Zg (pu) falls among the paper's steps and sweeps, as a clause
/// (empty if outside all of them): the steps first, they are narrower.
pub fn where_in_paper(zg: f64) -> String {
    let within = |a: f64, b: f64| zg >= a.min(b) && zg <= a.max(b);
    let claims = super::table::CLAIMS;
    if let Some(c) = claims.iter().find(|c| c.step().is_some_and(|s| within(s.zg_from, s.zg_to))) {
        let s = c.step().expect("a step");
        return format!(", inside the {} step Zg {} -> {} pu of {}", c.mode, s.zg_from, s.zg_to, c.figure);
    }
    if let Some(c) = claims.iter().find(|c| c.sweep().is_some_and(|s| within(s.0, s.1))) {
        let s = c.sweep().expect("a sweep");
        return format!(", on the {} sweep Zg {} -> {} pu of {}", c.mode, s.0, s.1, c.figure);
    }
    String::new()
}

/// A band's frequency span in words, `-5 to -0.1 Hz`.
pub fn side_text(b: &[BandPoint]) -> String {
    match (b.first(), b.last()) {
        (Some(x), Some(y)) => format!("{} to {} Hz", round_hz(x.f_hz), round_hz(y.f_hz)),
        _ => "no frequencies".into(),
    }
}

fn round_hz(f: f64) -> f64 {
    (f * 1e6).round() / 1e6
}

/// Which side of 0 Hz an admittance verdict holds on: `v` is judged on the
/// positive band, `v_neg` on its mirror. Short and long, as
/// [`Outcome::caveat`].
pub fn sides_caveat(v: Verdict, v_neg: Verdict, pos: &[BandPoint], neg: &[BandPoint]) -> (String, String) {
    if v.class() == v_neg.class() {
        (
            "the same on both sides of 0 Hz".into(),
            format!("the same on both sides of 0 Hz ({} and {})", side_text(pos), side_text(neg)),
        )
    } else {
        let which = match (v.supports(), v_neg.supports()) {
            (true, false) => "holds on the positive side only",
            (false, true) => "holds on the negative side only",
            _ => "the sides differ",
        };
        (format!("{which} (negative side: {v_neg})"), format!("{which}: on {} {v_neg}", side_text(neg)))
    }
}

/// The claims a claim follows from, derived from the kinds of the table's
/// rows: a margin or SCR-range comparison of mode A with mode B follows from
/// A's stability over its sweep and B's loss of stability on it; an
/// admittance ordering A > B follows from A > X and X > B for a third mode X.
pub fn dependencies(c: &Claim, claims: &'static [Claim]) -> Vec<&'static Claim> {
    let of = |mode: &str, pick: fn(&Kind) -> bool| claims.iter().find(|d| d.mode == mode && pick(&d.kind));
    match c.kind {
        Kind::MarginLarger { other, .. } | Kind::WiderScrRange { other } => {
            match (
                of(c.mode, |k| matches!(k, Kind::StableThroughout { .. })),
                of(other, |k| matches!(k, Kind::LosesStability { .. })),
            ) {
                (Some(a), Some(b)) => vec![a, b],
                _ => Vec::new(),
            }
        }
        Kind::AdmittanceAbove { other, .. } => claims
            .iter()
            .filter_map(|first| match first.kind {
                Kind::AdmittanceAbove { other: x, .. } if first.mode == c.mode && x != other => claims
                    .iter()
                    .find(|second| {
                        second.mode == x && matches!(second.kind, Kind::AdmittanceAbove { other: o, .. } if o == other)
                    })
                    .map(|second| vec![first, second]),
                _ => None,
            })
            .next()
            .unwrap_or_default(),
        _ => Vec::new(),
    }
}

/// Whether a claim is judged on the modes (and so can rest on a law), not on
/// the paper's text or set-up.
fn on_mode(c: &Claim) -> bool {
    !matches!(
        c.kind,
        Kind::Experiment { .. }
            | Kind::Overcurrent { .. }
            | Kind::CaptionScr { .. }
            | Kind::LineLabels { .. }
            | Kind::VoltagePiGiven { .. }
            | Kind::StepTime { .. }
    )
}

/// Judges claim `c` on the evidence of `preset`: the claim's own check, then
/// "follows from calibrated claims" where its dependencies
/// ([`dependencies`]) hold and one of them was tuned, then each removable
/// law of the preset taken out and the claim judged again.
pub fn judge(c: &Claim, preset: &str, ev: &Evidence) -> Outcome {
    judge_in(c, preset, ev, super::table::CLAIMS)
}

/// [`judge`] with the dependencies looked up in `claims` (a test can pass a
/// table whose calibration marks differ).
pub fn judge_in(c: &Claim, preset: &str, ev: &Evidence, claims: &'static [Claim]) -> Outcome {
    let mut out = judge_derived(c, preset, ev, ev.modes_of(preset), claims);
    if on_mode(c) {
        for w in ev.without.iter().filter(|w| w.preset == preset) {
            let o = judge_derived(c, preset, ev, &w.modes, claims);
            if o.verdict.class() != out.verdict.class() {
                out.rests_on.push((w.law, o.verdict));
            }
        }
    }
    out
}

fn judge_derived(c: &Claim, preset: &str, ev: &Evidence, modes: &[ModeEvidence], claims: &'static [Claim]) -> Outcome {
    let mut out = judge_on(c, preset, ev, modes);
    if out.verdict == Verdict::Reproduced {
        let deps = dependencies(c, claims);
        let hold = deps.iter().all(|d| judge_on(d, preset, ev, modes).verdict.supports());
        if !deps.is_empty() && hold && deps.iter().any(|d| calibrated(d, preset)) {
            out.verdict = Verdict::FollowsFromCalibrated;
            out.follows_from = deps.iter().map(|d| d.id).collect();
        }
    }
    out
}

/// The claim's own check on one set of the four modes.
fn judge_on(c: &Claim, preset: &str, ev: &Evidence, modes: &[ModeEvidence]) -> Outcome {
    let m = |name: &str| find(modes, name);
    let mut out = match c.kind {
        Kind::LosesStability { freq_hz, .. } => {
            let e = m(c.mode);
            match &e.critical {
                Some(cr) if cr.loses_stability => {
                    let rel = cr.freq_hz / freq_hz - 1.0;
                    let ratio = (cr.freq_hz / freq_hz).max(freq_hz / cr.freq_hz);
                    let (v, note) = if rel.abs() <= c.tolerance {
                        (found(c, preset), "")
                    } else if ratio <= SAME_MODE_RATIO {
                        (Verdict::FrequencyDiffers { calibrated: calibrated(c, preset) }, "")
                    } else {
                        (Verdict::NotReproduced, "; a different mode crosses")
                    };
                    Outcome::new(v, format!("{} ({:+.1} % in frequency{note})", crit_text(e), 100.0 * rel))
                }
                _ => Outcome::new(Verdict::NotReproduced, crit_text(e)),
            }
        }
        Kind::StableThroughout { .. } => {
            let e = m(c.mode);
            let v = if e.critical.is_none() && e.start_rightmost.re < 0.0 {
                found(c, preset)
            } else {
                Verdict::NotReproduced
            };
            let worst = e.profile.iter().filter_map(|(z, r)| r.map(|r| (*z, r))).max_by(|a, b| a.1.total_cmp(&b.1));
            let extra = worst
                .filter(|_| v.supports())
                .map(|(z, r)| format!(" (rightmost real part at most {r:.2} 1/s, at Zg {z:.3})"))
                .unwrap_or_default();
            Outcome::new(v, format!("{}{extra}", crit_text(e)))
        }
        Kind::Step { grows, freq_hz, .. } => {
            let e = m(c.mode);
            let dom = dominant(&e.report);
            let linear_unstable = e.report.linear.as_ref().is_some_and(|l| !l.stable);
            let oscillatory_growth = dom.is_some_and(|d| d.grows) || (e.run.diverged.is_some() && linear_unstable);
            let decays = e.step.settles && !dom.is_some_and(|d| d.grows);
            let behaviour = if grows { oscillatory_growth } else { decays };
            let f = dom.map(|d| d.freq_hz);
            let v = if !behaviour {
                Verdict::NotReproduced
            } else if f.is_none() {
                // Settles, but without the oscillation the paper describes.
                Verdict::HoldsInPart
            } else if f.is_some_and(|f| (f / freq_hz - 1.0).abs() <= c.tolerance) {
                found(c, preset)
            } else {
                Verdict::FrequencyDiffers { calibrated: calibrated(c, preset) }
            };
            let rel = f.map(|f| format!(" ({:+.1} % in frequency)", 100.0 * (f / freq_hz - 1.0))).unwrap_or_default();
            Outcome::new(v, format!("{}{rel}", run_text(e)))
        }
        Kind::AdmittanceAbove { other, .. } => {
            let (a, b) = (m(c.mode), m(other));
            let (v, yp, sg) = relation_verdict(&a.band, &b.band, c.tolerance);
            let (v_alt, _, _) = relation_verdict(&a.band_alt, &b.band_alt, c.tolerance);
            let v = match v {
                Verdict::Reproduced => found(c, preset),
                v => v,
            };
            let (ya, yb) = (span(a.band.iter().map(y_plus_abs)), span(b.band.iter().map(y_plus_abs)));
            let (sa, sb) = (span(a.band.iter().map(sigma)), span(b.band.iter().map(sigma)));
            let mut t = format!(
                "\\|Y+\\| {:.3}-{:.3} against {:.3}-{:.3} pu, above on {} Hz; sigma_max {:.3}-{:.3} against {:.3}-{:.3} pu, above on {} Hz",
                ya.0,
                ya.1,
                yb.0,
                yb.1,
                ranges_text(&yp, 2),
                sa.0,
                sa.1,
                sb.0,
                sb.1,
                ranges_text(&sg, 2)
            );
            let ratio = span(a.band.iter().zip(&b.band).map(|(x, y)| y_plus_abs(x) / y_plus_abs(y)));
            t.push_str(&format!(
                "; \\|Y+\\| ratio {} / {other} {:.3}-{:.3} (the check asks for a ratio above {})",
                c.mode, ratio.0, ratio.1, c.tolerance
            ));
            for (name, e) in [(c.mode, a), (other, b)] {
                if let Some((f, peak, median)) = resonance(&e.band) {
                    t.push_str(&format!(
                        "; {name}'s \\|Y+\\| rides a device resonance at {f:.2} Hz ({peak:.1} pu against a median of {median:.2})"
                    ));
                }
            }
            let same = match (v_alt, v) {
                (Verdict::Reproduced, Verdict::MatchedByCalibration) => true,
                (x, y) => x == y,
            };
            for e in [a, b] {
                if let Some(l) = e.at_fig2.filter(|l| l.re >= 0.0) {
                    t.push_str(&format!(
                        "; {}'s closed loop is unstable at this Zg (rightmost {:+.2} 1/s), so its curve describes no steady state",
                        e.name, l.re
                    ));
                }
            }
            t.push_str(&format!(
                "; at Zg {} pu the verdict is {}",
                super::table::FIG2_ZG_ALT,
                if same { "the same".to_string() } else { format!("\"{v_alt}\"") }
            ));
            let (v_neg, yp_neg, _) = relation_verdict(&a.band_neg, &b.band_neg, c.tolerance);
            let (na, nb) = (span(a.band_neg.iter().map(y_plus_abs)), span(b.band_neg.iter().map(y_plus_abs)));
            let ratio_neg = span(a.band_neg.iter().zip(&b.band_neg).map(|(x, y)| y_plus_abs(x) / y_plus_abs(y)));
            t.push_str(&format!(
                "; on the negative side ({}): \\|Y+\\| {:.3}-{:.3} against {:.3}-{:.3} pu, above on {} Hz, ratio {:.3}-{:.3}",
                side_text(&a.band_neg),
                na.0,
                na.1,
                nb.0,
                nb.1,
                ranges_text(&yp_neg, 2),
                ratio_neg.0,
                ratio_neg.1
            ));
            let mut out = Outcome::new(v, t);
            out.other_side = Some(v_neg);
            out.caveat = Some(sides_caveat(v, v_neg, &a.band, &a.band_neg));
            out
        }
        Kind::PositiveDamping { .. } => {
            let e = m(c.mode);
            let pos: Vec<(f64, bool)> = e.band.iter().map(|p| (p.f_hz, p.y_plus.re > 0.0)).collect();
            let re = span(e.band.iter().map(|p| p.y_plus.re));
            let unstable = e
                .at_fig2
                .filter(|l| l.re >= 0.0)
                .map(|l| format!("; the closed loop is unstable at this Zg (rightmost {:+.2} 1/s)", l.re))
                .unwrap_or_default();
            let ang = span(e.band.iter().map(|p| p.y_plus.arg().to_degrees()));
            let v = if pos.iter().all(|x| x.1) {
                found(c, preset)
            } else if pos.iter().any(|x| x.1) {
                Verdict::HoldsInPart
            } else {
                Verdict::NotReproduced
            };
            let pos_neg: Vec<(f64, bool)> = e.band_neg.iter().map(|p| (p.f_hz, p.y_plus.re > 0.0)).collect();
            let re_neg = span(e.band_neg.iter().map(|p| p.y_plus.re));
            let v_neg = if pos_neg.iter().all(|x| x.1) {
                Verdict::Reproduced
            } else if pos_neg.iter().any(|x| x.1) {
                Verdict::HoldsInPart
            } else {
                Verdict::NotReproduced
            };
            let mut out = Outcome::new(
                v,
                format!(
                    "Re Y+ from {:.3} to {:.3} pu (angle of Y+ {:.0} to {:.0} deg); Re Y+ > 0 on {} Hz; on the negative side ({}): Re Y+ from {:.3} to {:.3} pu, > 0 on {} Hz{unstable}",
                    re.0,
                    re.1,
                    ang.0,
                    ang.1,
                    ranges_text(&intervals(&pos), 2),
                    side_text(&e.band_neg),
                    re_neg.0,
                    re_neg.1,
                    ranges_text(&intervals(&pos_neg), 2)
                ),
            );
            out.other_side = Some(v_neg);
            out.caveat = Some(sides_caveat(v, v_neg, &e.band, &e.band_neg));
            out
        }
        Kind::MarginLarger { other, .. } => {
            let (a, b) = (m(c.mode), m(other));
            let cmp: Vec<(f64, bool)> = a
                .profile
                .iter()
                .zip(&b.profile)
                .filter_map(|((z, ra), (_, rb))| match (ra, rb) {
                    (Some(ra), Some(rb)) => Some((*z, ra < rb)),
                    _ => None,
                })
                .collect();
            let v = if cmp.iter().all(|x| x.1) {
                found(c, preset)
            } else if cmp.iter().any(|x| x.1) {
                Verdict::HoldsInPart
            } else {
                Verdict::NotReproduced
            };
            let ends = |e: &ModeEvidence| {
                let f = e.profile.first().and_then(|p| p.1);
                let l = e.profile.last().and_then(|p| p.1);
                let s = |x: Option<f64>| x.map(|x| format!("{x:.2}")).unwrap_or_else(|| "-".into());
                format!("{} {} and {}", e.name, s(f), s(l))
            };
            let mut r = intervals(&cmp);
            if a.sweep.0 > a.sweep.1 {
                r = r.into_iter().map(|(x, y)| (y, x)).collect();
                r.reverse();
            }
            Outcome::new(
                v,
                format!(
                    "rightmost real part left of {other}'s {}; at the sweep's ends (Zg {} and {}): {}, {} 1/s",
                    if r.is_empty() {
                        "nowhere on the sweep".to_string()
                    } else {
                        format!("on Zg {} pu", ranges_text(&r, 3))
                    },
                    a.sweep.0,
                    a.sweep.1,
                    ends(a),
                    ends(b)
                ),
            )
        }
        Kind::WiderScrRange { other } => {
            let width = |e: &ModeEvidence| e.scr_ranges.iter().map(|r| r.decades()).sum::<f64>();
            let (wa, wb) = (width(m(c.mode)), width(m(other)));
            let v = if wa > wb { found(c, preset) } else { Verdict::NotReproduced };
            let mut out = Outcome::new(
                v,
                format!("{:.2} decades of SCR against {other}'s {:.2}{}", wa, wb, edges_text(m(other))),
            );
            // The paper's crossing of `other`: if none of `other`'s edges is
            // that mode, the wider range is decided by another mode.
            let paper_f = claims_of_mode(other).find_map(|d| match d.kind {
                Kind::LosesStability { freq_hz, .. } => Some(freq_hz),
                _ => None,
            });
            let edges: Vec<(f64, f64)> = m(other)
                .scr_ranges
                .iter()
                .flat_map(|r| [(r.lo, r.lo_hz), (r.hi, r.hi_hz)])
                .filter_map(|(scr, f)| f.map(|f| (scr, f)))
                .collect();
            if let Some(pf) = paper_f.filter(|_| v.supports()) {
                let same = |f: f64| (f / pf).max(pf / f) <= SAME_MODE_RATIO;
                if !edges.iter().any(|(_, f)| same(*f)) {
                    if let Some((scr, f)) = edges.first() {
                        out.caveat = Some((
                            "by another mode than the paper's".into(),
                            format!(
                                "by another mode than the paper's: {other}'s range ends at SCR {scr:.2} on a {f:.0} Hz mode, not its {pf} Hz mode of the paper"
                            ),
                        ));
                    }
                }
            }
            out
        }
        Kind::AxisCharacter { .. } => {
            let e = m(c.mode);
            let d = span(e.band.iter().map(|p| p.ydd));
            let q = span(e.band.iter().map(|p| p.yqq));
            let d_voltage = d.0 > c.tolerance * e.y_line;
            let q_current = q.1 * c.tolerance < e.y_line;
            let d_where =
                intervals(&e.band.iter().map(|p| (p.f_hz, p.ydd <= c.tolerance * e.y_line)).collect::<Vec<_>>());
            let q_where =
                intervals(&e.band.iter().map(|p| (p.f_hz, p.yqq * c.tolerance >= e.y_line)).collect::<Vec<_>>());
            let v = match (d_voltage, q_current) {
                (true, true) => found(c, preset),
                (false, false) => Verdict::NotReproduced,
                _ => Verdict::HoldsInPart,
            };
            Outcome::new(
                v,
                format!(
                    "\\|Ydd\\| {:.3}-{:.3} pu ({}), \\|Yqq\\| {:.3}-{:.3} pu ({}), against the line's {:.3} pu{}",
                    d.0,
                    d.1,
                    if d_voltage {
                        "voltage-like".to_string()
                    } else {
                        format!("not voltage-like on {} Hz", ranges_text(&d_where, 2))
                    },
                    q.0,
                    q.1,
                    if q_current {
                        "current-like".to_string()
                    } else {
                        format!("not current-like on {} Hz", ranges_text(&q_where, 2))
                    },
                    e.y_line,
                    e.at_fig2
                        .filter(|l| l.re >= 0.0)
                        .map(|l| format!("; the closed loop is unstable at this Zg (rightmost {:+.2} 1/s)", l.re))
                        .unwrap_or_default()
                ),
            )
        }
        Kind::Experiment { experiment, simulated, rating_w } => {
            let sim: Vec<f64> = simulated.iter().filter_map(|id| claim(id).freq_hz()).collect();
            let equal = sim.len() == experiment.len() && sim.iter().zip(&experiment).all(|(a, b)| a == b);
            let list = |v: &[f64]| v.iter().map(|x| format!("{x} Hz")).collect::<Vec<_>>().join(", ");
            Outcome::new(
                Verdict::OutOfScope,
                format!(
                    "hardware on a {:.1} kW platform; the paper's experimental frequencies ({}) {} its simulated ones ({})",
                    rating_w / 1000.0,
                    list(&experiment),
                    if equal { "are identical to" } else { "differ from" },
                    list(&sim)
                ),
            )
        }
        Kind::Overcurrent { step_of } => {
            let e = m(claim(step_of).mode);
            let t_step = e.scenario.step.t;
            let mag = |s: &crate::analysis::timedomain::Sample| s.il_dq[0].hypot(s.il_dq[1]);
            let before = e.run.samples.iter().filter(|s| s.t < t_step).map(mag).fold(0.0, f64::max);
            let after = e.run.samples.iter().filter(|s| s.t >= t_step).map(mag).fold(0.0, f64::max);
            Outcome::new(
                Verdict::NotModelled,
                format!(
                    "no current limiter; the tool reports the current instead: {}'s \\|i_l\\| is {:.3} pu before the step and peaks at {:.3} pu after it (run of {} s), and a run stops beyond {} pu",
                    e.name,
                    before,
                    after,
                    e.scenario.sim.t,
                    crate::analysis::timedomain::Limits::default().i_max_pu
                ),
            )
        }
        Kind::CaptionScr { step_of } => {
            let step = claim(step_of).step().expect("a step claim");
            let (s0, s1) = (1.0 / step.zg_from, 1.0 / step.zg_to);
            let (c0, c1) = step.caption_scr;
            let close = |a: f64, b: f64| (a / b - 1.0).abs() <= c.tolerance;
            let says_fall = step.caption_says_decrease;
            let ok = close(s0, c0) && close(s1, c1) && (s1 > s0) == (c1 > c0) && says_fall == (c1 < c0);
            Outcome::new(
                if ok { Verdict::PaperConsistent } else { Verdict::PaperInconsistent },
                format!(
                    "Zg {} -> {} pu is SCR {:.2} -> {:.2} (SCR {}); the caption calls {} -> {} a {}, and {} -> {} {}",
                    step.zg_from,
                    step.zg_to,
                    s0,
                    s1,
                    if s1 > s0 { "rises" } else { "falls" },
                    c0,
                    c1,
                    if says_fall { "decrease" } else { "increase" },
                    c0,
                    c1,
                    if c1 > c0 { "is a rise" } else { "is a fall" }
                ),
            )
        }
        Kind::LineLabels { strong_h, weak_h } => match (ev.line_labels, ev.line_labels_phase_peak) {
            (Some(ll), Some(peak)) => {
                let feas = |f: bool| if f { "an operating point exists" } else { "no operating point at P = 0.5 pu" };
                let reading = |[(zs, fs), (zw, fw)]: [(f64, bool); 2]| {
                    format!(
                        "\"strong\" {:.0} mH is Zg {:.3} pu (SCR {:.2}; {}{}), \"weak\" {:.0} mH is Zg {:.3} pu (SCR {:.2}; {}{}): {}",
                        strong_h * 1e3,
                        zs,
                        1.0 / zs,
                        feas(fs),
                        where_in_paper(zs),
                        weak_h * 1e3,
                        zw,
                        1.0 / zw,
                        feas(fw),
                        where_in_paper(zw),
                        if zs > zw { "the labels are swapped" } else { "the labels fit" }
                    )
                };
                let swapped = |[(zs, _), (zw, _)]: [(f64, bool); 2]| zs > zw;
                let both = swapped(ll) == swapped(peak);
                Outcome::new(
                    if swapped(ll) || swapped(peak) { Verdict::PaperInconsistent } else { Verdict::PaperConsistent },
                    format!(
                        "the pu mapping depends on a base the paper does not state; with its grid voltage as a line-line rms (the tool's reading): {}; as a phase peak: {}; {}",
                        reading(ll),
                        reading(peak),
                        if both {
                            "the verdict is the same on both bases"
                        } else {
                            "the verdict depends on the base"
                        }
                    ),
                )
            }
            _ => Outcome::new(Verdict::NotReproduced, "not evaluated".into()),
        },
        Kind::VoltagePiGiven { modes } => {
            let lit = &m(c.mode).scenario.ctrl;
            let e = m(c.mode);
            let given = modes.contains(&c.mode);
            Outcome::new(
                if given { Verdict::PaperConsistent } else { Verdict::PaperOmits },
                format!(
                    "the table gives kpv, kiv for {} only; {preset} runs HYB_PLL with kpv = {} A/V, kiv = {} A/(V s){}",
                    modes.join(" and "),
                    lit.kpv,
                    lit.kiv,
                    if e.scenario.ctrl.kpv == m("GFM").scenario.ctrl.kpv {
                        " (GFM's values)"
                    } else {
                        " (its own values, not GFM's)"
                    }
                ),
            )
        }
        Kind::StepTime { step_of } => {
            let step = claim(step_of).step().expect("a step claim");
            let mut worst = 0.0f64;
            let mut unstable = Vec::new();
            let mut t_tool = f64::NAN;
            for (name, _) in Mode::PAPER {
                let e = m(name);
                t_tool = e.scenario.step.t;
                if e.at_step_from.is_some_and(|l| l.re < 0.0) {
                    worst = worst.max(e.step.pre_drift);
                } else {
                    unstable.push(name);
                }
            }
            let rest = if unstable.is_empty() {
                String::new()
            } else {
                format!(
                    "; {}'s starting equilibrium is unstable, so it drifts away whenever the step comes (a later step only lets it drift further)",
                    unstable.join(" and ")
                )
            };
            Outcome::new(
                if unstable.is_empty() { Verdict::NoEffect } else { Verdict::HoldsInPart },
                format!(
                    "the paper steps at {} s, the tool at {} s: each run starts at its equilibrium; where that is stable, P moves by at most {:.1e} pu before the step, so the step time does not matter{rest}",
                    step.t_paper, t_tool, worst
                ),
            )
        }
    };
    if on_mode(c) {
        out.needs_law = laws_not_in_paper(m(c.mode));
    }
    out
}
