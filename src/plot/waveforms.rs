//! The time-domain waveform plot, shared by the page's two time-domain
//! cards and `hvc sim --svg`: labelled traces over time, shown in a window
//! of the run, on one common axis or each trace scaled to its own range
//! (so a +-12 pu swing does not flatten a 0.01 pu one).

use super::lines::{draw_line_chart, LineChart, LineSeries};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;

/// How the traces share the vertical axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TraceScale {
    /// One axis in the signal's unit.
    Common,
    /// Each trace mapped to -1..1 over its own range in the window (its
    /// range written in its legend).
    Normalised,
}

impl TraceScale {
    /// The scale named by a control's value (`common`, `each`).
    pub fn from_value(v: &str) -> TraceScale {
        if v == "each" {
            TraceScale::Normalised
        } else {
            TraceScale::Common
        }
    }
}

/// Everything the waveform plot draws.
#[derive(Clone, Debug, PartialEq)]
pub struct Waveforms {
    /// The signal and its unit, e.g. "P  (pu)".
    pub y_label: String,
    /// One trace per mode or device, points `(t s, y)`.
    pub traces: Vec<LineSeries>,
    /// The time range shown, s; `None`: all of it.
    pub window: Option<(f64, f64)>,
    pub scale: TraceScale,
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// The points of `points` inside `window`, with the neighbour on either
/// side so the curve reaches the window's edges.
fn in_window(points: &[(f64, f64)], window: Option<(f64, f64)>) -> Vec<(f64, f64)> {
    let Some((lo, hi)) = window else { return points.to_vec() };
    let first = points.iter().position(|p| p.0 >= lo).unwrap_or(points.len());
    let last = points.iter().rposition(|p| p.0 <= hi).map_or(0, |i| i + 1);
    if first >= last {
        return Vec::new();
    }
    points[first.saturating_sub(1)..(last + 1).min(points.len())].to_vec()
}

/// Points `(t s, y)`.
type Points = Vec<(f64, f64)>;

/// A trace mapped to -1..1 over the range of its finite points, and that
/// range; a flat trace sits at 0.
fn normalised(points: &[(f64, f64)]) -> (Points, Option<(f64, f64)>) {
    let (lo, hi) = points
        .iter()
        .filter(|p| p.1.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.1), hi.max(p.1)));
    if !(lo <= hi) {
        return (points.to_vec(), None);
    }
    let (mid, half) = (0.5 * (lo + hi), 0.5 * (hi - lo));
    let scale = if half > 1e-12 * mid.abs().max(1e-12) { 1.0 / half } else { 0.0 };
    (points.iter().map(|&(t, y)| (t, (y - mid) * scale)).collect(), Some((lo, hi)))
}

/// The line chart the waveforms are drawn as: the traces cut to the
/// window and scaled as asked.
pub fn waveform_chart(w: &Waveforms) -> LineChart {
    let series = w
        .traces
        .iter()
        .map(|s| {
            let pts = in_window(&s.points, w.window);
            match w.scale {
                TraceScale::Common => LineSeries { points: pts, ..s.clone() },
                TraceScale::Normalised => {
                    let (points, range) = normalised(&pts);
                    let label = match range {
                        Some((lo, hi)) => format!("{} ({}..{})", s.label, short(lo), short(hi)),
                        None => s.label.clone(),
                    };
                    LineSeries { label, points, ..s.clone() }
                }
            }
        })
        .collect();
    let y_label = match w.scale {
        TraceScale::Common => w.y_label.clone(),
        TraceScale::Normalised => format!("{}, each trace over its range", w.y_label),
    };
    LineChart {
        title: String::new(),
        x_label: "t  (s)".into(),
        y_label,
        x_log: false,
        y_log: false,
        series,
        pixel_ratio: w.pixel_ratio,
    }
}

/// A range end in the legend: 3 significant digits.
fn short(v: f64) -> String {
    if v == 0.0 || (1e-3..1e5).contains(&v.abs()) {
        let digits = (2 - v.abs().log10().floor().max(-3.0) as i32).clamp(0, 5) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.2e}")
    }
}

/// The time range the chart of `w` shows, s (the first and last point
/// drawn), if any point is.
pub fn shown_range(w: &Waveforms) -> Option<(f64, f64)> {
    let chart = waveform_chart(w);
    let ts =
        chart.series.iter().flat_map(|s| s.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).map(|p| p.0));
    ts.fold(None, |r, t| Some(r.map_or((t, t), |(a, b): (f64, f64)| (a.min(t), b.max(t)))))
}

/// Draws `w` onto `area`.
pub fn draw_waveforms<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, w: &Waveforms) -> Result<(), PlotError> {
    draw_line_chart(area, &waveform_chart(w))
}

/// Renders `w` to an SVG document.
#[cfg(not(target_arch = "wasm32"))]
pub fn waveforms_svg(w: &Waveforms, width: u32, height: u32) -> Result<String, PlotError> {
    super::lines::line_chart_svg(&waveform_chart(w), width, height)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    fn trace(label: &str, amp: f64) -> LineSeries {
        let points = (0..3000).map(|k| k as f64 * 1e-3).map(|t| (t, amp * (40.0 * t).sin())).collect();
        LineSeries { label: label.into(), color: (1, 2, 3), points, dashed: false }
    }

    fn waves(window: Option<(f64, f64)>, scale: TraceScale) -> Waveforms {
        Waveforms {
            y_label: "P  (pu)".into(),
            traces: vec![trace("GFM", 12.0), trace("GFL", 0.01)],
            window,
            scale,
            pixel_ratio: 1.0,
        }
    }

    #[test]
    fn the_window_cuts_the_time_axis_to_its_range() {
        let (lo, hi) = shown_range(&waves(Some((0.95, 1.5)), TraceScale::Common)).unwrap();
        assert!((lo - 0.949).abs() < 1e-9 && (hi - 1.501).abs() < 1e-9, "{lo}..{hi}");
        assert_eq!(shown_range(&waves(None, TraceScale::Common)), Some((0.0, 2.999)));
        // A window outside the run shows nothing (the chart says no data).
        assert_eq!(shown_range(&waves(Some((5.0, 6.0)), TraceScale::Common)), None);
    }

    #[test]
    fn each_trace_normalised_spans_minus_one_to_one_and_names_its_range() {
        let c = waveform_chart(&waves(None, TraceScale::Normalised));
        for s in &c.series {
            let (lo, hi) = s.points.iter().fold((f64::MAX, f64::MIN), |(a, b), p| (a.min(p.1), b.max(p.1)));
            assert!((lo + 1.0).abs() < 1e-9 && (hi - 1.0).abs() < 1e-9, "{}: {lo}..{hi}", s.label);
        }
        assert!(c.series[0].label.starts_with("GFM (-12.0..12.0)"), "{}", c.series[0].label);
        assert!(c.series[1].label.starts_with("GFL (-0.010"), "{}", c.series[1].label);
        assert!(c.y_label.contains("each trace over its range"));
        // On the common axis the small trace keeps its own numbers.
        let common = waveform_chart(&waves(None, TraceScale::Common));
        assert!(common.series[1].points.iter().all(|p| p.1.abs() <= 0.01));
    }
}
