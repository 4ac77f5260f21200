//! The figures of the reproduction, drawn by the same plot code as the page.
//!
//! Each figure is one SVG put together from panels (title, plots, legend),
//! each panel drawn by its own plotters backend and nested in the figure by
//! its offset: the legend sits in its own strip beside the data, never on it.
//! The pole maps keep their own legend, in a band below the real axis that
//! the view leaves empty (only the upper half plane is drawn; the poles come
//! in conjugate pairs).

use super::evidence::{BandPoint, Evidence, ModeEvidence};
use super::table::{Step, CANDIDATE, DROOP_STEP, FIG2_ZG, LOW_BAND, PLL_STEP};
use super::FIGURE_DIR;
use crate::analysis::admittance::{device_admittance, grid_impedance_dq, log_grid};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::closed_loop_eigenvalues;
use crate::analysis::sweep::grid;
use crate::model::Params;
use crate::plot::lines::{line_chart_svg, LineChart, LineSeries};
use crate::plot::palette::{mode_color, GRID};
use crate::plot::pole_map::{draw_pole_map_with, PoleMapData, PoleMapExtras, PoleMapRanges, PoleSeries};
use crate::plot::style::TEXT;
use crate::plot::PlotError;
use num_complex::Complex64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::f64::consts::TAU;

/// Width of every figure, px, and of its legend strip.
const W: u32 = 900;
const LEGEND_W: u32 = 220;
/// Height of a one-panel figure, of one panel of a stacked figure, and of
/// a title strip, px.
const H: u32 = 460;
const PANEL_H: u32 = 320;
const TITLE_H: u32 = 30;
/// Sweep points drawn on a pole map.
const POLE_POINTS: usize = 36;
/// Below the real axis the pole maps keep this share of the upper half's
/// height free for their legend.
const LEGEND_BAND: f64 = 0.45;
/// Re Y+ beyond this (pu) is drawn at the limit, so the low-frequency
/// differences stay readable next to a resonance.
const RE_CLIP: f64 = 20.0;

fn plot_err(e: PlotError) -> AnalysisError {
    AnalysisError::Failed(format!("figure: {e}"))
}

fn backend_err<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> AnalysisError {
    plot_err(crate::plot::style::backend(e))
}

/// One legend entry and how its sample is drawn.
struct Entry {
    label: String,
    color: (u8, u8, u8),
    sample: Sample,
}

#[derive(Clone, Copy)]
enum Sample {
    Line,
    Dashed,
}

/// Nests `panels` (`(x, y, svg)`, offsets in px) in one SVG of `w` x `h`.
fn compose(w: u32, h: u32, panels: &[(u32, u32, String)]) -> String {
    let mut out =
        format!("<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" xmlns=\"http://www.w3.org/2000/svg\">\n");
    for (x, y, svg) in panels {
        out.push_str(&svg.replacen("<svg ", &format!("<svg x=\"{x}\" y=\"{y}\" "), 1));
    }
    out.push_str("</svg>\n");
    out
}

/// Splits a label into lines of at most `width` characters, at spaces.
fn wrap(label: &str, width: usize) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    for word in label.split(' ') {
        match lines.last_mut() {
            Some(l) if l.len() + 1 + word.len() <= width => {
                l.push(' ');
                l.push_str(word);
            }
            _ => lines.push(word.to_string()),
        }
    }
    lines
}

/// The legend strip: a sample and the label of each entry, from the top.
fn legend_svg(entries: &[Entry], w: u32, h: u32, note: &str) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (w, h)).into_drawing_area();
        area.fill(&WHITE).map_err(backend_err)?;
        let font = ("sans-serif", 12.0).into_font().color(&TEXT);
        let mut y = 28i32;
        for e in entries {
            let c = RGBColor(e.color.0, e.color.1, e.color.2);
            let style = c.stroke_width(2);
            match e.sample {
                Sample::Line => area.draw(&PathElement::new(vec![(8, y), (34, y)], style)).map_err(backend_err)?,
                Sample::Dashed => {
                    for x in [8, 20] {
                        area.draw(&PathElement::new(vec![(x, y), (x + 8, y)], style)).map_err(backend_err)?;
                    }
                }
            }
            for (k, line) in wrap(&e.label, 27).iter().enumerate() {
                let pos = Pos::new(HPos::Left, VPos::Center);
                area.draw(&Text::new(line.clone(), (42, y + 15 * k as i32), font.clone().pos(pos)))
                    .map_err(backend_err)?;
                if k > 0 {
                    y += 15;
                }
            }
            y += 22;
        }
        for line in wrap(note, 31) {
            y += 15;
            area.draw(&Text::new(line, (8, y), ("sans-serif", 11.0).into_font().color(&TEXT))).map_err(backend_err)?;
        }
        area.present().map_err(backend_err)?;
    }
    Ok(svg)
}

/// A title strip of `w` px.
fn title_svg(title: &str, w: u32) -> Result<String, AnalysisError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (w, TITLE_H)).into_drawing_area();
        area.fill(&WHITE).map_err(backend_err)?;
        let pos = Pos::new(HPos::Center, VPos::Center);
        area.draw(&Text::new(
            title.to_string(),
            (w as i32 / 2, TITLE_H as i32 / 2 + 2),
            ("sans-serif", 15.0).into_font().color(&TEXT).pos(pos),
        ))
        .map_err(backend_err)?;
        area.present().map_err(backend_err)?;
    }
    Ok(svg)
}

/// The legend entries of `series`, and the series with their labels taken
/// off (the chart then draws no legend of its own).
fn take_legend(series: &mut [LineSeries]) -> Vec<Entry> {
    series
        .iter_mut()
        .filter(|s| !s.label.is_empty())
        .map(|s| Entry {
            label: std::mem::take(&mut s.label),
            color: s.color,
            sample: if s.dashed { Sample::Dashed } else { Sample::Line },
        })
        .collect()
}

/// Charts stacked top to bottom (each [`PANEL_H`] high, or [`H`] alone),
/// with one legend strip on the right for all of them (entries of the first
/// chart; the others repeat its series).
fn charts_with_legend(mut charts: Vec<LineChart>, note: &str) -> Result<String, AnalysisError> {
    let ph = if charts.len() == 1 { H } else { PANEL_H };
    let entries = take_legend(&mut charts[0].series);
    for c in charts.iter_mut().skip(1) {
        take_legend(&mut c.series);
    }
    let h = ph * charts.len() as u32;
    let mut panels = Vec::new();
    for (k, c) in charts.iter().enumerate() {
        panels.push((0, ph * k as u32, line_chart_svg(c, W - LEGEND_W, ph).map_err(plot_err)?));
    }
    panels.push((W - LEGEND_W, 0, legend_svg(&entries, LEGEND_W, h, note)?));
    Ok(compose(W, h, &panels))
}

/// Poles of `m` along its paper sweep, upper half plane, inside the zoom
/// window (`re_min..re_max` 1/s, `0 <= f <= f_max` Hz), and those at the
/// sweep's end. Points outside are left out, which is what a zoom shows.
fn sweep_poles(m: &ModeEvidence, re: (f64, f64), f_max: f64) -> Result<(PoleSeries, PoleSeries), AnalysisError> {
    let params = Params::from_scenario(&m.scenario)?;
    let (from, to) = m.sweep;
    let keep = |l: &&Complex64| l.re >= re.0 && l.re <= re.1 && l.im >= 0.0 && l.im / TAU <= f_max;
    let mut points = Vec::new();
    let mut end = Vec::new();
    let zgs = grid(from, to, POLE_POINTS);
    for (k, &zg) in zgs.iter().enumerate() {
        if let Ok(e) = closed_loop_eigenvalues(&params.with_zg(zg)) {
            let here = e.iter().filter(keep).map(|l| (l.re, l.im));
            if k + 1 == zgs.len() {
                end.extend(here);
            } else {
                points.extend(here);
            }
        }
    }
    let color = mode_color(m.name);
    Ok((
        PoleSeries { label: format!("{}, Zg {from} -> {to} pu", m.name), color, points },
        PoleSeries { label: format!("{} at Zg {to} pu (sweep's end)", m.name), color, points: end },
    ))
}

fn pole_figure(a: &ModeEvidence, b: &ModeEvidence, re: (f64, f64), f_max: f64) -> Result<String, AnalysisError> {
    let (sa, ea) = sweep_poles(a, re, f_max)?;
    let (sb, eb) = sweep_poles(b, re, f_max)?;
    let data = PoleMapData { series: vec![sa, sb], pixel_ratio: 1.0 };
    let extras = PoleMapExtras {
        current: vec![ea, eb],
        view: Some(PoleMapRanges { re, im_hz: (-LEGEND_BAND * f_max, f_max) }),
        ..PoleMapExtras::default()
    };
    let mut map = String::new();
    {
        let area = SVGBackend::with_string(&mut map, (W, H - TITLE_H)).into_drawing_area();
        draw_pole_map_with(&area, &data, &extras).map_err(plot_err)?;
    }
    let (from, to) = a.sweep;
    let title = format!(
        "Poles of {} and {} along Zg {from} -> {to} pu ({} points), {}; filled: Zg {to} pu",
        a.name, b.name, POLE_POINTS, a.preset
    );
    Ok(compose(W, H, &[(0, 0, title_svg(&title, W)?), (0, TITLE_H, map)]))
}

/// P from `t_from` to `t_to` seconds relative to the step.
fn p_after_step(m: &ModeEvidence, t_from: f64, t_to: f64) -> LineSeries {
    let (t_from, t_to) = (m.scenario.step.t + t_from, m.scenario.step.t + t_to);
    let points = m.run.samples.iter().filter(|s| s.t >= t_from && s.t <= t_to).map(|s| (s.t, s.p)).collect();
    let label = match &m.run.diverged {
        Some(d) => format!("{} (diverges at {:.3} s)", m.name, d.t),
        None => m.name.to_string(),
    };
    LineSeries { label, color: mode_color(m.name), points, dashed: false }
}

fn time_figure(a: &ModeEvidence, b: &ModeEvidence, t: (f64, f64), title: &str) -> Result<String, AnalysisError> {
    let chart = LineChart {
        title: title.into(),
        x_label: "t (s)".into(),
        y_label: "P (pu)".into(),
        x_log: false,
        y_log: false,
        series: vec![p_after_step(a, t.0, t.1), p_after_step(b, t.0, t.1)],
        pixel_ratio: 1.0,
    };
    charts_with_legend(vec![chart], "")
}

/// `|Y+|` and `Re Y+` (pu) of a mode at [`FIG2_ZG`] over `freqs`.
fn y_plus_curve(m: &ModeEvidence, freqs: &[f64]) -> Result<Vec<(f64, Complex64)>, AnalysisError> {
    let params = Params::from_scenario(&m.scenario)?.with_zg(FIG2_ZG);
    let dev = device_admittance(&params).map_err(|e| AnalysisError::Failed(e.to_string()))?;
    let curve = dev.curve(freqs).map_err(|e| AnalysisError::Failed(e.to_string()))?;
    let zbase = params.base.zbase;
    Ok(curve.iter().map(|p| (p.f_hz, p.y_plus * zbase)).collect())
}

fn label_of(m: &ModeEvidence, with_preset: bool) -> String {
    if with_preset {
        format!("{} ({})", m.name, m.preset)
    } else {
        m.name.to_string()
    }
}

/// Two series of one curve: `|Y+|` and `Re Y+` clipped to [`RE_CLIP`].
fn mag_and_re(label: String, color: (u8, u8, u8), dashed: bool, c: &[(f64, Complex64)]) -> (LineSeries, LineSeries) {
    (
        LineSeries { label: label.clone(), color, points: c.iter().map(|(f, y)| (*f, y.norm())).collect(), dashed },
        LineSeries {
            label,
            color,
            points: c.iter().map(|(f, y)| (*f, y.re.clamp(-RE_CLIP, RE_CLIP))).collect(),
            dashed,
        },
    )
}

/// The modes of Fig. 2 with paper-demo, the candidate's HYB_PLL dashed.
fn fig2_modes(ev: &Evidence) -> Vec<(&ModeEvidence, bool)> {
    let mut v: Vec<(&ModeEvidence, bool)> =
        crate::model::Mode::PAPER.iter().map(|(n, _)| (ev.get("paper-demo", n), false)).collect();
    v.push((ev.get(CANDIDATE, "HYB_PLL"), true));
    v
}

fn admittance_figure(ev: &Evidence) -> Result<String, AnalysisError> {
    let freqs = log_grid(0.1, 5000.0, 240).map_err(|e| AnalysisError::Failed(e.to_string()))?;
    let (mut mags, mut res) = (Vec::new(), Vec::new());
    for (m, dashed) in fig2_modes(ev) {
        let (a, b) = mag_and_re(label_of(m, dashed), mode_color(m.name), dashed, &y_plus_curve(m, &freqs)?);
        mags.push(a);
        res.push(b);
    }
    // The grid for comparison: the complex-vector admittance 1/Zg+ of the
    // line at the same Zg.
    let params = Params::from_scenario(&ev.get("paper-demo", "GFL").scenario)?.with_zg(FIG2_ZG);
    let zbase = params.base.zbase;
    let grid_points = freqs
        .iter()
        .map(|&f| {
            let z = grid_impedance_dq(&params.line, params.base.w0, Complex64::new(0.0, TAU * f));
            // Zg+ = ((Zdd + Zqq) + j (Zqd - Zdq)) / 2 for this rotation-invariant matrix.
            let zp = (z[(0, 0)] + z[(1, 1)]) * 0.5 + Complex64::i() * (z[(1, 0)] - z[(0, 1)]) * 0.5;
            (f, zbase / zp.norm())
        })
        .collect();
    mags.push(LineSeries {
        label: format!("grid 1/|Zg+| (Zg {FIG2_ZG} pu)"),
        color: GRID,
        points: grid_points,
        dashed: true,
    });
    let top = LineChart {
        title: format!("Port admittance Y+ at Zg {FIG2_ZG} pu, paper-demo and {CANDIDATE}"),
        x_label: String::new(),
        y_label: "|Y+| (pu)".into(),
        x_log: true,
        y_log: true,
        series: mags,
        pixel_ratio: 1.0,
    };
    let bottom = LineChart {
        title: String::new(),
        x_label: "dq-frame frequency f (Hz); natural frame f + 50 Hz".into(),
        y_label: format!("Re Y+ (pu, clipped to +-{RE_CLIP})"),
        x_log: true,
        y_log: false,
        series: res,
        pixel_ratio: 1.0,
    };
    charts_with_legend(vec![top, bottom], "Re Y+ > 0: the port damps (passive) at that frequency.")
}

/// The band the Fig. 2 verdicts use, both sides of 0 Hz, from the evidence:
/// `|Y+|` (log) over `Re Y+`, linear frequency axis with a gap at 0 Hz.
fn band_figure(ev: &Evidence) -> Result<String, AnalysisError> {
    let both = |m: &ModeEvidence| -> Vec<(f64, Complex64)> {
        let gap = std::iter::once((0.0, Complex64::new(f64::NAN, f64::NAN)));
        let side = |b: &[BandPoint]| b.iter().map(|p| (p.f_hz, p.y_plus)).collect::<Vec<_>>();
        side(&m.band_neg).into_iter().chain(gap).chain(side(&m.band)).collect()
    };
    let (mut mags, mut res) = (Vec::new(), Vec::new());
    for (m, dashed) in fig2_modes(ev) {
        let (a, b) = mag_and_re(label_of(m, dashed), mode_color(m.name), dashed, &both(m));
        mags.push(a);
        res.push(b);
    }
    let (b0, b1) = LOW_BAND;
    let top = LineChart {
        title: format!(
            "Y+ near 0 Hz ({b0} to {b1} Hz and -{b1} to -{b0} Hz) at Zg {FIG2_ZG} pu, paper-demo and {CANDIDATE}"
        ),
        x_label: String::new(),
        y_label: "|Y+| (pu)".into(),
        x_log: false,
        y_log: true,
        series: mags,
        pixel_ratio: 1.0,
    };
    let bottom = LineChart {
        title: String::new(),
        x_label: "dq-frame frequency f (Hz); natural frame f + 50 Hz".into(),
        y_label: format!("Re Y+ (pu, clipped to +-{RE_CLIP})"),
        x_log: false,
        y_log: false,
        series: res,
        pixel_ratio: 1.0,
    };
    charts_with_legend(
        vec![top, bottom],
        &format!("The verdicts of section 4 compare these curves on each side of 0 Hz; the gap is |f| < {b0} Hz."),
    )
}

/// Rightmost real part along the paper's sweep of `names` under `preset`
/// (and the candidate's HYB_PLL, dashed, if asked), against Zg.
fn margin_figure(ev: &Evidence, preset: &str, names: [&str; 2], candidate: bool) -> Result<String, AnalysisError> {
    let series_of = |m: &ModeEvidence, dashed: bool| LineSeries {
        label: label_of(m, dashed),
        color: mode_color(m.name),
        points: m.profile.iter().filter_map(|(z, r)| r.map(|r| (*z, r))).collect(),
        dashed,
    };
    let mut series: Vec<LineSeries> = names.iter().map(|n| series_of(ev.get(preset, n), false)).collect();
    if candidate {
        series.push(series_of(ev.get(CANDIDATE, "HYB_PLL"), true));
    }
    let zero = {
        let xs = series.iter().flat_map(|s| s.points.iter().map(|p| p.0));
        let (lo, hi) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)));
        LineSeries {
            label: "stability limit (0 1/s)".into(),
            color: GRID,
            points: vec![(lo, 0.0), (hi, 0.0)],
            dashed: true,
        }
    };
    series.push(zero);
    let (from, to) = ev.get(preset, names[0]).sweep;
    let chart = LineChart {
        title: format!("Rightmost real part along Zg {from} -> {to} pu, {preset}"),
        x_label: "Zg (pu)".into(),
        y_label: "max Re lambda (1/s)".into(),
        x_log: false,
        y_log: false,
        series,
        pixel_ratio: 1.0,
    };
    charts_with_legend(vec![chart], "Above the dashed line the operating point is unstable.")
}

fn title(step: Step, m: &ModeEvidence) -> String {
    format!(
        "P after the grid step Zg {} -> {} pu at t = {} s, {}",
        step.zg_from, step.zg_to, m.scenario.step.t, m.preset
    )
}

/// Every figure, `(path, svg)`, paths relative to the document.
pub fn all(ev: &Evidence) -> Result<Vec<(String, String)>, AnalysisError> {
    let path = |n: &str| format!("{FIGURE_DIR}/{n}");
    let d = |n: &str| ev.get("paper-demo", n);
    let l = |n: &str| ev.get("paper-literal", n);
    Ok(vec![
        (path("poles_pll.svg"), pole_figure(d("GFL"), d("HYB_PLL"), (-80.0, 30.0), 60.0)?),
        (path("poles_droop.svg"), pole_figure(d("GFM"), d("HYB_DROOP"), (-30.0, 10.0), 25.0)?),
        (path("poles_pll_literal.svg"), pole_figure(l("GFL"), l("HYB_PLL"), (-40.0, 30.0), 20.0)?),
        (path("poles_droop_literal.svg"), pole_figure(l("GFM"), l("HYB_DROOP"), (-30.0, 10.0), 25.0)?),
        (path("time_pll.svg"), time_figure(d("GFL"), d("HYB_PLL"), (-0.05, 0.35), &title(PLL_STEP, d("GFL")))?),
        (path("time_droop.svg"), time_figure(d("GFM"), d("HYB_DROOP"), (-0.1, 2.0), &title(DROOP_STEP, d("GFM")))?),
        (path("admittance.svg"), admittance_figure(ev)?),
        (path("admittance_band.svg"), band_figure(ev)?),
        (path("margin_pll.svg"), margin_figure(ev, "paper-demo", ["GFL", "HYB_PLL"], true)?),
        (path("margin_droop.svg"), margin_figure(ev, "paper-demo", ["GFM", "HYB_DROOP"], false)?),
        (path("margin_pll_literal.svg"), margin_figure(ev, "paper-literal", ["GFL", "HYB_PLL"], false)?),
        (path("margin_droop_literal.svg"), margin_figure(ev, "paper-literal", ["GFM", "HYB_DROOP"], false)?),
    ])
}
