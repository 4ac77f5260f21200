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

/// A direction of an arrow key on the pole map, as drawn on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Direction {
    Left,
    Right,
    Up,
    Down,
}

impl Direction {
    /// `KeyboardEvent.key` to a direction (`ArrowLeft` .. `ArrowDown`).
    pub fn from_key(key: &str) -> Option<Direction> {
        match key {
            "ArrowLeft" => Some(Direction::Left),
            "ArrowRight" => Some(Direction::Right),
            "ArrowUp" => Some(Direction::Up),
            "ArrowDown" => Some(Direction::Down),
            _ => None,
        }
    }

    /// The unit step on screen (pixels, y down).
    fn unit(self) -> (f64, f64) {
        match self {
            Direction::Left => (-1.0, 0.0),
            Direction::Right => (1.0, 0.0),
            Direction::Up => (0.0, -1.0),
            Direction::Down => (0.0, 1.0),
        }
    }
}

/// The pole an arrow key moves the selection to: among `points` (the
/// poles where the map draws them, screen pixels with y down), the next
/// one from `points[from]` in direction `dir`. The nearest within 45
/// degrees of the direction wins (distance along it plus twice the
/// distance across); when none lies in that cone, the nearest by the same
/// cost anywhere on that side, so every pole can be reached. Points on the
/// same pixel (a pole of another mode drawn on top) and non-finite points
/// are skipped. `None`: nothing lies that way (the selection stays).
pub fn next_in_direction(points: &[(f64, f64)], from: usize, dir: Direction) -> Option<usize> {
    let &(x0, y0) = points.get(from)?;
    let (ux, uy) = dir.unit();
    let ranked =
        points.iter().enumerate().filter(|&(i, p)| i != from && p.0.is_finite() && p.1.is_finite()).filter_map(
            |(i, &(x, y))| {
                let (dx, dy) = (x - x0, y - y0);
                let along = dx * ux + dy * uy;
                let across = (dx * uy - dy * ux).abs();
                (along > 0.5).then_some((i, along, across))
            },
        );
    let cost = |&(_, along, across): &(usize, f64, f64)| along + 2.0 * across;
    let best =
        |cands: Vec<(usize, f64, f64)>| cands.into_iter().min_by(|a, b| cost(a).total_cmp(&cost(b))).map(|c| c.0);
    let all: Vec<(usize, f64, f64)> = ranked.collect();
    let cone: Vec<(usize, f64, f64)> = all.iter().copied().filter(|c| c.2 <= c.1).collect();
    if cone.is_empty() {
        best(all)
    } else {
        best(cone)
    }
}

/// The pole map's accessible name with the selection in it, what a screen
/// reader says on focus: `"Pole map, selected GFL pole -0.5 1/s ± 38.9 Hz
/// (stable); arrow keys move the selection"`. `who` names the pole's mode
/// or device; `pole` in 1/s, the frequency |Im|/2π in Hz. With nothing
/// selected, it says how to pick one.
pub fn pole_map_label(who: &str, pole: Option<Complex64>) -> String {
    match pole {
        Some(z) => {
            let f = z.im.abs() / std::f64::consts::TAU;
            let at = if z.im == 0.0 { "(real)".to_string() } else { format!("\u{b1} {f:.1} Hz") };
            let verdict = if z.re < 0.0 { "stable" } else { "unstable" };
            format!("Pole map, selected {who} pole {:.1} 1/s {at} ({verdict}); arrow keys move the selection", z.re)
        }
        None => "Pole map, no pole selected; arrow keys select one".to_string(),
    }
}
