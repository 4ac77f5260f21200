//! What the time-domain cards say under their waveforms, as HTML list
//! items: per mode on the four-mode view (how the run ended, the
//! oscillation of P, the linear prediction after the step), and for the
//! network's run (where it stopped, each device's oscillation of P, the
//! equilibrium after the step).

use super::html::{esc, hex};
use super::run::{TdNote, TdResult};
use super::td_view::{verdict, TdVerdict};

/// One line of the four-mode view's notes: what mode `name`'s run did and
/// what the linearisation after the step predicts (`color`: the mode's).
pub fn mode_note(name: &str, color: (u8, u8, u8), n: &TdNote) -> String {
    let c = hex(color);
    let mut s = format!("<li><span class=\"swatch\" style=\"background:{c}\"></span><b>{name}</b>: ");
    match &n.diverged {
        Some(d) => s.push_str(&format!("<span class=\"bad\">diverged at {:.3} s: {}</span>. ", d.t, esc(&d.reason))),
        None => s.push_str("ran to the end. "),
    }
    let cycle = matches!(verdict(n, 0), TdVerdict::LimitCycle { .. });
    match (verdict(n, 0), n.dominant.first().copied().flatten()) {
        (TdVerdict::LimitCycle { freq_hz, amplitude }, _) => s.push_str(&limit_cycle_sentence(freq_hz, amplitude)),
        (_, Some(o)) => s.push_str(&format!(
            "P oscillates at {:.2} Hz, {} (&sigma; = {:+.2} 1/s). ",
            o.freq_hz,
            if o.grows { "<span class=\"bad\">growing</span>" } else { "decaying" },
            o.sigma
        )),
        (_, None) => s.push_str("No oscillation in P after the step. "),
    }
    match n.linear {
        Some((Some((f, sg)), stable)) => s.push_str(&format!(
            "Linear prediction after the step: least-damped mode {f:.2} Hz, &sigma; = {sg:+.2} 1/s ({}){}.",
            if stable { "stable" } else { "unstable" },
            if cycle && !stable { ": the mode grows until a nonlinearity (a limit) holds its swing" } else { "" }
        )),
        Some((None, stable)) => s.push_str(&format!(
            "Linear prediction: {} (no oscillatory mode).",
            if stable { "stable" } else { "unstable" }
        )),
        None => s.push_str(&format!(
            "No equilibrium after the step{}.",
            n.after_error.as_ref().map(|e| format!(": {}", esc(e))).unwrap_or_default()
        )),
    }
    s.push_str("</li>");
    s
}

/// "P holds a limit cycle at f Hz, amplitude A pu" (HTML), with what that
/// means.
fn limit_cycle_sentence(freq_hz: f64, amplitude: f64) -> String {
    format!(
        "P holds a <span class=\"bad\">limit cycle at {freq_hz:.2} Hz, amplitude {amplitude:.3} pu</span> (dq frame; the swing neither grows nor decays over the last periods). "
    )
}

/// The network run's notes: where it stopped, each device's oscillation of
/// P after the step (in `color_of` the device), and the equilibrium after
/// the step; or why there is no run.
pub fn network_notes(run: &Result<TdResult, String>, color_of: impl Fn(&str) -> (u8, u8, u8)) -> Vec<String> {
    let r = match run {
        Ok(r) => r,
        Err(e) => return vec![format!("<li class=\"bad\">No run: {}.</li>", esc(e))],
    };
    let mut notes = Vec::new();
    let n = &r.note;
    if let Some(d) = &n.diverged {
        notes.push(format!("<li class=\"bad\">The run stopped: {}.</li>", esc(&d.sentence)));
    }
    for (k, (dev, o)) in r.devices.iter().zip(&n.dominant).enumerate() {
        if let TdVerdict::LimitCycle { freq_hz, amplitude } = verdict(n, k) {
            notes.push(format!(
                "<li><span class=\"swatch\" style=\"background:{}\"></span>{}: {}</li>",
                hex(color_of(dev)),
                esc(dev),
                limit_cycle_sentence(freq_hz, amplitude).trim_end()
            ));
            continue;
        }
        let Some(o) = o.filter(|o| o.freq_hz.is_finite() && o.sigma.is_finite()) else { continue };
        notes.push(format!(
            "<li><span class=\"swatch\" style=\"background:{}\"></span>{}: P oscillates at {:.1} Hz, {} {:.2} 1/s</li>",
            hex(color_of(dev)),
            esc(dev),
            o.freq_hz,
            if o.sigma < 0.0 { "decaying at" } else { "growing at" },
            o.sigma.abs()
        ));
    }
    match n.linear {
        Some((_, true)) => notes.push("<li>After the step the network has a stable equilibrium.</li>".into()),
        Some((_, false)) => notes.push("<li class=\"bad\">After the step the equilibrium is unstable.</li>".into()),
        None => {
            if let Some(e) = &n.after_error {
                notes.push(format!("<li>No equilibrium after the step: {}.</li>", esc(e)));
            }
        }
    }
    notes
}
