//! The figures of the reproduction, drawn by the same plot code as the page.

use super::evidence::{Evidence, ModeEvidence};
use super::table::{Step, CANDIDATE, DROOP_STEP, FIG2_ZG, PLL_STEP};
use super::FIGURE_DIR;
use crate::analysis::admittance::{device_admittance, grid_impedance_dq, log_grid};
use crate::analysis::modal::closed_loop_eigenvalues;
use crate::analysis::sweep::grid;
use crate::model::{ModelError, Params};
use crate::plot::lines::{line_chart_svg, LineChart, LineSeries};
use crate::plot::palette::{mode_color, GRID};
use crate::plot::pole_map::{pole_map_svg, PoleMapData, PoleSeries};
use num_complex::Complex64;
use std::f64::consts::TAU;

const W: u32 = 760;
const H: u32 = 460;

fn plot_err(e: crate::plot::PlotError) -> ModelError {
    ModelError::Eigen(format!("figure: {e}"))
}

/// Poles of `m` along its paper sweep, inside the zoom window
/// (`re_min..re_max` 1/s, `|f| <= f_max` Hz). Points outside are left out,
/// which is what a zoom shows.
fn sweep_poles(m: &ModeEvidence, re: (f64, f64), f_max: f64) -> Result<PoleSeries, ModelError> {
    let params = Params::from_scenario(&m.scenario)?;
    let (from, to) = m.sweep;
    let mut points = Vec::new();
    for zg in grid(from, to, 36) {
        if let Ok(e) = closed_loop_eigenvalues(&params.with_zg(zg)) {
            points.extend(
                e.iter().filter(|l| l.re >= re.0 && l.re <= re.1 && (l.im / TAU).abs() <= f_max).map(|l| (l.re, l.im)),
            );
        }
    }
    Ok(PoleSeries { label: format!("{} (Zg {from} -> {to} pu)", m.name), color: mode_color(m.name), points })
}

fn pole_figure(a: &ModeEvidence, b: &ModeEvidence, re: (f64, f64), f_max: f64) -> Result<String, ModelError> {
    let data = PoleMapData { series: vec![sweep_poles(a, re, f_max)?, sweep_poles(b, re, f_max)?], pixel_ratio: 1.0 };
    pole_map_svg(&data, W, H).map_err(plot_err)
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

fn time_figure(a: &ModeEvidence, b: &ModeEvidence, t: (f64, f64), title: &str) -> Result<String, ModelError> {
    let chart = LineChart {
        title: title.into(),
        x_label: "t (s)".into(),
        y_label: "P (pu)".into(),
        x_log: false,
        y_log: false,
        series: vec![p_after_step(a, t.0, t.1), p_after_step(b, t.0, t.1)],
        pixel_ratio: 1.0,
    };
    line_chart_svg(&chart, W, H).map_err(plot_err)
}

fn admittance_series(m: &ModeEvidence, freqs: &[f64], dashed: bool) -> Result<LineSeries, ModelError> {
    let params = Params::from_scenario(&m.scenario)?.with_zg(FIG2_ZG);
    let dev = device_admittance(&params).map_err(|e| ModelError::Eigen(e.to_string()))?;
    let curve = dev.curve(freqs).map_err(|e| ModelError::Eigen(e.to_string()))?;
    let zbase = params.base.zbase;
    let label = if dashed { format!("{} ({})", m.name, m.preset) } else { m.name.to_string() };
    Ok(LineSeries {
        label,
        color: mode_color(m.name),
        points: curve.iter().map(|p| (p.f_hz, p.y_plus.norm() * zbase)).collect(),
        dashed,
    })
}

fn admittance_figure(ev: &Evidence) -> Result<String, ModelError> {
    let freqs = log_grid(0.1, 5000.0, 240).map_err(|e| ModelError::Eigen(e.to_string()))?;
    let mut series = Vec::new();
    for (name, _) in crate::model::Mode::PAPER {
        series.push(admittance_series(ev.get("paper-demo", name), &freqs, false)?);
    }
    series.push(admittance_series(ev.get(CANDIDATE, "HYB_PLL"), &freqs, true)?);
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
    series.push(LineSeries {
        label: format!("grid 1/|Zg+| (Zg {FIG2_ZG} pu)"),
        color: GRID,
        points: grid_points,
        dashed: true,
    });
    let chart = LineChart {
        title: format!("Port admittance |Y+| at Zg {FIG2_ZG} pu, paper-demo and {CANDIDATE}"),
        x_label: "dq-frame frequency f (Hz); natural frame f + 50 Hz".into(),
        y_label: "|Y+| (pu)".into(),
        x_log: true,
        y_log: true,
        series,
        pixel_ratio: 1.0,
    };
    line_chart_svg(&chart, W, H).map_err(plot_err)
}

/// Rightmost real part along each mode's paper sweep, paper-demo (and the
/// candidate's HYB_PLL), against Zg.
fn margin_figure(ev: &Evidence) -> Result<String, ModelError> {
    let series_of = |m: &ModeEvidence, dashed: bool| LineSeries {
        label: if dashed { format!("{} ({})", m.name, m.preset) } else { m.name.to_string() },
        color: mode_color(m.name),
        points: m.profile.iter().filter_map(|(z, r)| r.map(|r| (*z, r))).collect(),
        dashed,
    };
    let mut series: Vec<LineSeries> =
        crate::model::Mode::PAPER.iter().map(|(n, _)| series_of(ev.get("paper-demo", n), false)).collect();
    series.push(series_of(ev.get(CANDIDATE, "HYB_PLL"), true));
    let chart = LineChart {
        title: "Rightmost real part along the paper's sweeps, paper-demo".into(),
        x_label: "Zg (pu)".into(),
        y_label: "max Re lambda (1/s)".into(),
        x_log: false,
        y_log: false,
        series,
        pixel_ratio: 1.0,
    };
    line_chart_svg(&chart, W, H).map_err(plot_err)
}

fn title(step: Step, m: &ModeEvidence) -> String {
    format!("Zg {} -> {} pu at t = {} s, paper-demo", step.zg_from, step.zg_to, m.scenario.step.t)
}

/// Every figure, `(path, svg)`, paths relative to the document.
pub fn all(ev: &Evidence) -> Result<Vec<(String, String)>, ModelError> {
    let path = |n: &str| format!("{FIGURE_DIR}/{n}");
    let d = |n: &str| ev.get("paper-demo", n);
    Ok(vec![
        (path("poles_pll.svg"), pole_figure(d("GFL"), d("HYB_PLL"), (-80.0, 30.0), 60.0)?),
        (path("poles_droop.svg"), pole_figure(d("GFM"), d("HYB_DROOP"), (-30.0, 10.0), 25.0)?),
        (path("time_pll.svg"), time_figure(d("GFL"), d("HYB_PLL"), (-0.05, 0.35), &title(PLL_STEP, d("GFL")))?),
        (path("time_droop.svg"), time_figure(d("GFM"), d("HYB_DROOP"), (-0.1, 2.0), &title(DROOP_STEP, d("GFM")))?),
        (path("admittance.svg"), admittance_figure(ev)?),
        (path("margin.svg"), margin_figure(ev)?),
    ])
}
