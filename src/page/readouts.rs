//! The four-mode view's readouts as data (the network view's are in
//! [`super::network::readouts`]): per shown mode its verdict at the current
//! Zg, its least-damped mode, its stability boundaries over the sweep and
//! whether they are being recomputed; and the operating-point failures,
//! each distinct message said once. `web/app/readouts.rs` writes them as the
//! `#readouts-body` table.

use super::compute::{Crossing, Locus, Now};
use super::state::PageState;

/// What a mode is at the current Zg.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Every eigenvalue in the left half plane; the largest real part, 1/s.
    Stable(f64),
    /// Some eigenvalue in the right half plane; the largest real part, 1/s.
    Unstable(f64),
    /// No operating point or no eigenvalues: why.
    Failed(String),
    /// Not computed.
    Unknown,
}

impl Verdict {
    /// `data-stable`: `true`, `false`, `error` or empty.
    pub fn attr(&self) -> &'static str {
        match self {
            Verdict::Stable(_) => "true",
            Verdict::Unstable(_) => "false",
            Verdict::Failed(_) => "error",
            Verdict::Unknown => "",
        }
    }
}

/// The least-damped mode: Hz, damping ratio and the top three
/// participating states.
#[derive(Clone, Debug, PartialEq)]
pub struct LeastDamped {
    pub freq_hz: f64,
    pub damping: f64,
    pub states: Vec<(String, f64)>,
}

/// What the sweep says about a mode's stability.
#[derive(Clone, Debug, PartialEq)]
pub enum Boundary {
    /// Every stability change, ascending in Zg.
    Crossings(Vec<Crossing>),
    /// No change over `lo..hi` (pu): stable throughout, unstable
    /// throughout, or no operating point anywhere (`None`); `failed` of
    /// `points` had none (the first reason).
    Throughout { stable: Option<bool>, lo: f64, hi: f64, failed: usize, points: usize, first_error: String },
    /// No locus yet.
    Unknown,
}

/// One row of the readouts.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeReadout {
    /// Index in [`crate::model::mode::Mode::PAPER`] and the mode's name.
    pub index: usize,
    pub name: &'static str,
    pub verdict: Verdict,
    pub least: Option<LeastDamped>,
    pub boundary: Boundary,
    /// The boundary shown is for an older model and is being recomputed.
    pub pending: bool,
}

impl ModeReadout {
    /// `data-crit-zg` and `data-crit-f`: the first stability change (pu,
    /// Hz), or empty.
    pub fn crit_attrs(&self) -> (String, String) {
        match &self.boundary {
            Boundary::Crossings(c) if !c.is_empty() => (format!("{:.6}", c[0].zg), format!("{:.4}", c[0].freq_hz)),
            _ => (String::new(), String::new()),
        }
    }
}

/// The readouts of the shown modes.
#[derive(Clone, Debug, PartialEq)]
pub struct Readouts {
    pub rows: Vec<ModeReadout>,
    /// The operating-point failures, each message once with who has it.
    pub said: Vec<(String, String)>,
    /// Every shown mode failed for one reason (one cell says it).
    pub one_reason: bool,
}

/// One mode's results, as the page holds them.
pub struct ModeResults<'a> {
    pub now: Option<&'a Result<Now, String>>,
    pub locus: Option<&'a Locus>,
    /// The model key the locus is for.
    pub key: &'a str,
}

/// The readouts of `st`'s shown modes from their results (`results(i)`
/// for mode index `i`).
pub fn readouts<'a>(st: &PageState, results: impl Fn(usize) -> ModeResults<'a>) -> Readouts {
    let shown = st.shown_modes();
    let model_key = st.model_key();
    let op_errors: Vec<(&str, String)> = shown
        .iter()
        .filter_map(|&(i, name, _)| match results(i).now {
            Some(Err(e)) => Some((name, e.clone())),
            _ => None,
        })
        .collect();
    let said = say_once(&op_errors, shown.len());
    let one_reason = shown.len() > 1 && said.len() == 1 && op_errors.len() == shown.len();
    let rows = shown
        .iter()
        .map(|&(i, name, _)| {
            let r = results(i);
            let (verdict, least) = match r.now {
                Some(Ok(n)) => {
                    let v = if n.stable() { Verdict::Stable(n.max_re) } else { Verdict::Unstable(n.max_re) };
                    let least = n.least_damped().map(|m| LeastDamped {
                        freq_hz: m.freq_hz,
                        damping: m.damping,
                        states: m.participation.iter().take(3).cloned().collect(),
                    });
                    (v, least)
                }
                Some(Err(e)) => (Verdict::Failed(e.clone()), None),
                None => (Verdict::Unknown, None),
            };
            let boundary = match r.locus {
                Some(l) if !l.crossings.is_empty() => Boundary::Crossings(l.crossings.clone()),
                Some(l) => Boundary::Throughout {
                    stable: l.stable_ends.0.or(l.stable_ends.1),
                    lo: l.zgs.first().copied().unwrap_or(0.0),
                    hi: l.zgs.last().copied().unwrap_or(0.0),
                    failed: l.failed,
                    points: l.zgs.len(),
                    first_error: l.first_error.clone().unwrap_or_default(),
                },
                None => Boundary::Unknown,
            };
            // A locus for an older model stays shown until the worker's new
            // one arrives.
            let pending = r.locus.is_some() && r.key != model_key;
            ModeReadout { index: i, name, verdict, least, boundary, pending }
        })
        .collect();
    Readouts { rows, said, one_reason }
}

/// Per-mode messages, each distinct message said once: the modes that share
/// a message are named together ("GFM and GFL"), and when every one of the
/// `shown` modes fails for the same reason they are "every shown mode".
/// Returns `(who, message)` in the order the messages first appear.
pub fn say_once(errors: &[(&str, String)], shown: usize) -> Vec<(String, String)> {
    let mut groups: Vec<(Vec<&str>, &str)> = Vec::new();
    for (name, msg) in errors {
        match groups.iter_mut().find(|g| g.1 == msg.as_str()) {
            Some(g) => g.0.push(name),
            None => groups.push((vec![name], msg.as_str())),
        }
    }
    groups
        .into_iter()
        .map(|(names, msg)| {
            let who = match names.as_slice() {
                [one] => one.to_string(),
                _ if names.len() == shown => format!("Every shown mode ({})", names.join(", ")),
                [init @ .., last] => format!("{} and {last}", init.join(", ")),
                [] => String::new(),
            };
            (who, msg.to_string())
        })
        .collect()
}

/// A dq-frame frequency as the page writes it, tagged, with the pair of
/// abc-frame frequencies it appears at (`f0 - f` and `f0 + f`, Hz) where
/// that helps: an oscillation at `f` in the dq frame shows in the phase
/// currents as sidebands around the fundamental `f0`. HTML.
pub fn hz_dq_abc(f_hz: f64, f0: f64) -> String {
    if f_hz > 0.05 && f_hz < 4.0 * f0 {
        format!(
            "{f_hz:.2} Hz <small title=\"dq frame; in the phase quantities it appears at f0 \u{b1} f\">dq \
             (abc {:.1} / {:.1} Hz)</small>",
            (f0 - f_hz).abs(),
            f0 + f_hz
        )
    } else {
        format!("{f_hz:.2} Hz <small>dq</small>")
    }
}

/// The grid strength beside a Zg readout: SCR = 1/Zg (reactance only) and,
/// when the line has a resistance `rg_pu` (pu of Zbase), 1/|Zg| with it,
/// so that the SCR is not read as including Rg. Plain text.
pub fn scr_text(zg: f64, rg_pu: f64) -> String {
    if rg_pu.abs() > 0.0 {
        format!("SCR = 1/Zg = {:.3}; with Rg {:.3} pu, 1/|Rg + jZg| = {:.3}", 1.0 / zg, rg_pu, 1.0 / rg_pu.hypot(zg))
    } else {
        format!("SCR = 1/Zg = {:.3}", 1.0 / zg)
    }
}

/// The line resistance of `st` in pu of Zbase (0 when its parameters do
/// not build).
pub fn rg_pu(st: &PageState) -> f64 {
    st.sc.rg_pu.unwrap_or_else(|| {
        crate::model::params::Params::from_scenario(&st.scenario(crate::model::mode::Mode::GFL))
            .map_or(0.0, |p| p.line.rg / p.base.zbase)
    })
}
