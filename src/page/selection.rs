//! Which pole the four-mode view's pole panel reads as the model changes.
//!
//! A pole the user clicked stays selected: it follows its mode to the
//! nearest pole at the new operating point. Otherwise the selection follows
//! the pole that decides stability: the rightmost pole of the most unstable
//! shown mode when one is unstable, else (every shown mode stable) the
//! least-damped pole of the first shown mode. The panel then says when the
//! selected pole is stable but another pole of its mode is not, so a stable
//! reading never hides an unstable mode.

use super::compute::Now;
use num_complex::Complex64;

/// The selected pole: the mode (index in [`crate::model::mode::Mode::PAPER`]),
/// the eigenvalue (1/s, either sign of Im) and whether the user picked it
/// (a click) rather than the page.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Selection {
    pub mode: usize,
    pub pole: Complex64,
    pub picked: bool,
}

/// The pole that decides a mode's stability: its rightmost counted pole
/// when it is unstable, its least-damped pole when it is stable.
pub fn deciding_pole(n: &Now) -> Option<Complex64> {
    let m = if n.stable() { n.least_damped() } else { n.modes.iter().find(|m| !m.reference) }?;
    Some(Complex64::new(m.eigenvalue[0], m.eigenvalue[1]))
}

/// The selection after the results changed: `prev` kept on its mode (the
/// nearest pole) when the user picked it and its mode is still shown with a
/// result; otherwise the deciding pole of the most unstable of the `shown`
/// modes (mode indices, in the page's order), or of the first shown mode
/// with a result when all are stable. `now(i)` is mode `i`'s reading.
pub fn follow<'a>(
    prev: Option<Selection>,
    shown: &[usize],
    now: impl Fn(usize) -> Option<&'a Now>,
) -> Option<Selection> {
    if let Some(s) = prev.filter(|s| s.picked && shown.contains(&s.mode)) {
        let near = now(s.mode)
            .and_then(|n| n.eigs.iter().copied().min_by(|a, b| (a - s.pole).norm().total_cmp(&(b - s.pole).norm())));
        if let Some(pole) = near {
            return Some(Selection { pole, ..s });
        }
    }
    let readings: Vec<(usize, &Now)> = shown.iter().filter_map(|&i| now(i).map(|n| (i, n))).collect();
    let worst = readings
        .iter()
        .filter(|(_, n)| !n.stable() && n.max_re.is_finite())
        .max_by(|a, b| a.1.max_re.total_cmp(&b.1.max_re));
    let (mode, n) = worst.or(readings.first())?;
    deciding_pole(n).map(|pole| Selection { mode: *mode, pole, picked: false })
}

/// The note under a selected pole: whether another pole of its mode is
/// unstable while this one is stable (`None` otherwise).
pub fn other_pole_note(n: &Now, pole: Complex64) -> Option<String> {
    if pole.re < 0.0 && !n.stable() {
        let worst = n.modes.iter().find(|m| !m.reference)?;
        Some(format!(
            "Another pole of this mode is unstable: Re = {:+.1} 1/s at {:.2} Hz (dq frame).",
            worst.eigenvalue[0], worst.freq_hz
        ))
    } else {
        None
    }
}
