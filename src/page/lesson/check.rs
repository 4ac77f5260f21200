//! The check of a step's [`Claim`] by the native core, at the step's view
//! state: the same analyses that draw the page's plots (the modal reading,
//! the locus with its bisected boundaries, the sensitivity ranking, the
//! time-domain run). Used by `hvc lessons --check` and by the page's
//! player, so a lesson cannot drift from what the tool shows.

use super::format::{Claim, Step, StepView};
use crate::analysis::modal::ModeInfo;
use crate::analysis::network::modal::PathModel;
use crate::analysis::sensitivity::{network_sensitivities, scenario_sensitivities};
use crate::analysis::sweep::relative_tol;
use crate::model::mode::Mode;
use crate::model::params::Params;
use crate::model::small_signal::SmallSignalSystem;
use crate::page::compute::{locus, locus_model, now, Crossing, Now};
use crate::page::network::view::NET_LOCUS_POINTS;
use crate::page::run::{run_network, run_scenario, TdNote};
use crate::page::state::LOCUS_POINTS;
use num_complex::Complex64;
use serde::Serialize;

/// The outcome of one claim.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ClaimCheck {
    /// The claim as the lesson states it.
    pub claim: String,
    /// What the tool computed, e.g. "unstable: +37.0 1/s at 37.0 Hz".
    pub computed: String,
    pub holds: bool,
}

/// Checks `step`'s claim at its state; `None` without a claim. A state
/// the core cannot solve makes the claim fail, the reason in `computed`.
pub fn check_step(step: &Step) -> Option<ClaimCheck> {
    let claim = step.claim.as_ref()?;
    let (holds, computed) = match StepView::of(&step.state) {
        Err(why) => (false, format!("the state is not usable: {why}")),
        Ok(view) => match evaluate(claim, &view) {
            Ok(x) => x,
            Err(why) => (false, why),
        },
    };
    Some(ClaimCheck { claim: claim.statement(), computed, holds })
}

/// The dominant mode: the rightmost one that counts (modes come rightmost first).
fn dominant(modes: &[ModeInfo]) -> Option<&ModeInfo> {
    modes.iter().find(|m| !m.reference)
}

/// "+37.0 1/s at 37.0 Hz".
fn pole_text(m: &ModeInfo) -> String {
    format!("{:+.3} 1/s at {:.3} Hz", m.eigenvalue[0], m.freq_hz)
}

fn inside(x: f64, w: [f64; 2]) -> bool {
    x >= w[0] && x <= w[1]
}

/// `(holds, computed)` of one claim, or why it could not be computed.
fn evaluate(claim: &Claim, view: &StepView) -> Result<(bool, String), String> {
    match view {
        StepView::Modes(st) => {
            let name = claim.mode().unwrap_or("");
            let mode = Mode::from_name(name).ok_or_else(|| format!("\"{name}\" is not a mode"))?;
            let sc = st.scenario(mode);
            let params = Params::from_scenario(&sc).map_err(|e| e.to_string())?;
            match claim {
                Claim::Critical { within, .. } => {
                    let l = locus(&params, st.sweep.0, st.sweep.1, LOCUS_POINTS);
                    Ok(boundaries(&l.crossings, *within, "Zg = ", " pu"))
                }
                Claim::Decays { .. } | Claim::Diverges { .. } => {
                    let (head, _) = run_scenario(&sc)?;
                    Ok(run_verdict(claim, &head.note))
                }
                Claim::TopParameter { param, .. } => {
                    let reading = now(&params)?;
                    let m = dominant(&reading.modes).ok_or("the system has no mode")?;
                    let lambda = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
                    let s = scenario_sensitivities(&sc, &[lambda]).map_err(|e| e.to_string())?;
                    Ok(top_verdict(param, s.first().map(|s| s.ranked()).unwrap_or_default(), m))
                }
                _ => modal_verdict(claim, &now(&params)?),
            }
        }
        StepView::Network(v) => {
            let spec = v.spec();
            match claim {
                Claim::Critical { within, .. } => {
                    let (from, to) = v.range;
                    let m = PathModel { spec, path: &v.path };
                    let l = locus_model(&m, from, to, NET_LOCUS_POINTS, relative_tol(from, to));
                    Ok(boundaries(&l.crossings, *within, &format!("{} = ", v.path), ""))
                }
                Claim::Decays { .. } | Claim::Diverges { .. } => {
                    let (head, _) = run_network(&v.spec_with_step().to_json())?;
                    Ok(run_verdict(claim, &head.note))
                }
                _ => {
                    let lin = crate::analysis::network::modal::linearise_network(spec).map_err(|e| e.to_string())?;
                    let reading = Now::of(lin)?;
                    if let Claim::TopParameter { param, .. } = claim {
                        let m = dominant(&reading.modes).ok_or("the network has no mode")?;
                        let lambda = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
                        let s = network_sensitivities(spec, &[lambda]).map_err(|e| e.to_string())?;
                        return Ok(top_verdict(param, s.first().map(|s| s.ranked()).unwrap_or_default(), m));
                    }
                    modal_verdict(claim, &reading)
                }
            }
        }
    }
}

/// Stable, unstable, the dominant mode's frequency and its leading device.
fn modal_verdict<S: SmallSignalSystem>(claim: &Claim, reading: &Now<S>) -> Result<(bool, String), String> {
    let m = dominant(&reading.modes).ok_or("the system has no mode")?;
    let stable = reading.stable();
    let word = if stable { "stable" } else { "unstable" };
    Ok(match claim {
        Claim::Stable { .. } => (stable, format!("{word}, dominant mode {}", pole_text(m))),
        Claim::Unstable { .. } => (!stable, format!("{word}, dominant mode {}", pole_text(m))),
        Claim::Frequency { within, .. } => (inside(m.freq_hz, *within), format!("dominant mode {}", pole_text(m))),
        Claim::LeadingDevice { device } => {
            let (lead, share) = m.participation_by_device.first().cloned().unwrap_or_default();
            (lead == *device, format!("{lead} leads the dominant mode ({}) with {:.0} %", pole_text(m), 100.0 * share))
        }
        _ => return Err("this claim is not a reading of the modes".into()),
    })
}

/// Whether a boundary lies within `w`, and every boundary found.
fn boundaries(cs: &[Crossing], w: [f64; 2], prefix: &str, unit: &str) -> (bool, String) {
    if cs.is_empty() {
        return (false, "no stability boundary in the locus range".into());
    }
    let list: Vec<String> = cs
        .iter()
        .map(|c| {
            let side = if c.unstable_above { "unstable above" } else { "unstable below" };
            format!("{prefix}{:.4}{unit} ({:.1} Hz, {side})", c.zg, c.freq_hz)
        })
        .collect();
    (cs.iter().any(|c| inside(c.zg, w)), format!("boundary at {}", list.join("; ")))
}

/// The top-ranked parameter against the claimed one.
fn top_verdict(param: &str, ranked: Vec<crate::analysis::sensitivity::RankedParam>, m: &ModeInfo) -> (bool, String) {
    match ranked.first() {
        None => (false, "no parameter moves the dominant mode".into()),
        Some(r) => (
            r.param == param,
            format!("{} ranked first for the mode {} (p dRe/dp {:+.3} 1/s)", r.param, pole_text(m), r.re_scaled),
        ),
    }
}

/// Decays or diverges, from what the run says beside its samples.
fn run_verdict(claim: &Claim, note: &TdNote) -> (bool, String) {
    let grows = note.dominant.iter().flatten().find(|o| o.grows);
    let (diverges, text) = match (&note.diverged, grows) {
        (Some(s), _) => (true, format!("the run stopped at t = {:.3} s: {}", s.t, s.reason)),
        (None, Some(o)) => (true, format!("the oscillation grows: {:.2} Hz, sigma {:+.3} 1/s", o.freq_hz, o.sigma)),
        (None, None) => {
            let slowest = note.dominant.iter().flatten().max_by(|a, b| a.sigma.total_cmp(&b.sigma));
            let text = match slowest {
                Some(o) => format!("the run decays: {:.2} Hz, sigma {:+.3} 1/s", o.freq_hz, o.sigma),
                None => "the run settles without a dominant oscillation".to_string(),
            };
            (false, text)
        }
    };
    let holds = if matches!(claim, Claim::Diverges { .. }) { diverges } else { !diverges };
    (holds, text)
}
