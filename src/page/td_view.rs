//! What the time-domain plots show, decided natively (the DOM only shows
//! it): the window of the run on the time axis (the whole run, around the
//! step, or around the divergence: a runaway is a few tens of ms at the end
//! of seconds of run), and what each trace did after the step
//! ([`TdVerdict`]: diverged, a limit cycle, growing, decaying, settled).

use super::run::TdNote;

/// Which part of the run the plot shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TdWindow {
    /// The whole run.
    Whole,
    /// From just before the step to [`AFTER_STEP_S`] after it.
    Step,
    /// The last [`BEFORE_DIVERGENCE_S`] before the first divergence (from
    /// just before the step at the earliest).
    Divergence,
}

/// Shown before the step, s.
pub const BEFORE_STEP_S: f64 = 0.05;
/// Shown after the step in [`TdWindow::Step`], s.
pub const AFTER_STEP_S: f64 = 0.5;
/// Shown before a divergence in [`TdWindow::Divergence`], s.
pub const BEFORE_DIVERGENCE_S: f64 = 0.3;

impl TdWindow {
    /// The window named by a control's value (`all`, `step`, `divergence`);
    /// anything else is the whole run.
    pub fn from_value(v: &str) -> TdWindow {
        match v {
            "step" => TdWindow::Step,
            "divergence" => TdWindow::Divergence,
            _ => TdWindow::Whole,
        }
    }

    /// The control's value of this window.
    pub fn value(self) -> &'static str {
        match self {
            TdWindow::Whole => "all",
            TdWindow::Step => "step",
            TdWindow::Divergence => "divergence",
        }
    }

    /// The time range (s) to show of a run sampled from `t_first` to
    /// `t_last` with its step at `t_step`, where the first trace to diverge
    /// did so at `diverged_at`; `None`: the whole run (also for
    /// [`TdWindow::Divergence`] when nothing diverged, and for a window
    /// that would be empty).
    pub fn range(self, t_first: f64, t_last: f64, t_step: f64, diverged_at: Option<f64>) -> Option<(f64, f64)> {
        let (lo, hi) = match self {
            TdWindow::Whole => return None,
            TdWindow::Step => (t_step - BEFORE_STEP_S, t_step + AFTER_STEP_S),
            TdWindow::Divergence => {
                let td = diverged_at?;
                ((td - BEFORE_DIVERGENCE_S).max(t_step - BEFORE_STEP_S), td)
            }
        };
        let (lo, hi) = (lo.max(t_first), hi.min(t_last));
        (lo.is_finite() && hi.is_finite() && hi > lo).then_some((lo, hi))
    }
}

/// What one trace's P did after the step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TdVerdict {
    /// The run stopped at `t` s.
    Diverged { t: f64 },
    /// A bounded oscillation whose envelope neither grows nor decays over
    /// the last periods: `freq_hz` Hz, `amplitude` pu (half the swing).
    LimitCycle { freq_hz: f64, amplitude: f64 },
    /// The fitted oscillation grows (`sigma` 1/s > 0) and did not settle
    /// into a limit cycle before the end of the run.
    Growing { freq_hz: f64, sigma: f64 },
    /// The fitted oscillation decays (`sigma` 1/s <= 0).
    Decaying { freq_hz: f64, sigma: f64 },
    /// No oscillation after the step.
    Settled,
}

/// The verdict on device `k` of a run's note: a divergence first, then a
/// sustained oscillation (a limit cycle outranks the fit, whose growth rate
/// over a non-decaying oscillation is noise around 0), then the fit.
pub fn verdict(note: &TdNote, k: usize) -> TdVerdict {
    if let Some(d) = &note.diverged {
        return TdVerdict::Diverged { t: d.t };
    }
    if let Some(s) = note.after.sustained.get(k).copied().flatten() {
        return TdVerdict::LimitCycle { freq_hz: s.freq_hz, amplitude: s.amplitude };
    }
    match note.dominant.get(k).copied().flatten() {
        Some(o) if o.grows => TdVerdict::Growing { freq_hz: o.freq_hz, sigma: o.sigma },
        Some(o) => TdVerdict::Decaying { freq_hz: o.freq_hz, sigma: o.sigma },
        None => TdVerdict::Settled,
    }
}
