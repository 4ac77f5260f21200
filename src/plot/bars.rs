//! Horizontal bar chart: participation factors of one mode (state name,
//! share from 0 to 1), largest on top. Written once against plotters'
//! `DrawingBackend`.

use super::style::{backend, AXIS, GRID_BOLD, GRID_LIGHT, TEXT};
use super::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// A bar chart of named shares.
#[derive(Clone, Debug, PartialEq)]
pub struct BarChart {
    /// Title above the bars (may be empty).
    pub title: String,
    /// Axis description of the values, e.g. "participation factor".
    pub x_label: String,
    /// `(label, value)`, drawn top to bottom in this order. Values are
    /// clamped to `[0, 1]`; non-finite values are drawn as 0.
    pub bars: Vec<(String, f64)>,
    /// sRGB.
    pub color: (u8, u8, u8),
    /// Device pixels per CSS pixel (1 for SVG).
    pub pixel_ratio: f64,
}

/// Draws `chart` onto `area`.
pub fn draw_bar_chart<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, chart: &BarChart) -> Result<(), PlotError> {
    let k = if chart.pixel_ratio.is_finite() { chart.pixel_ratio.clamp(0.5, 4.0) } else { 1.0 };
    let px = |v: f64| (v * k).round().max(1.0) as u32;
    let font = |size: f64| ("sans-serif", size * k).into_font();
    area.fill(&WHITE).map_err(backend)?;
    if chart.bars.is_empty() {
        area.draw(&Text::new("nothing selected", (px(12.0) as i32, px(12.0) as i32), font(13.0).color(&TEXT)))
            .map_err(backend)?;
        return area.present().map_err(backend);
    }
    let n = chart.bars.len();
    let vmax = chart.bars.iter().map(|b| if b.1.is_finite() { b.1.clamp(0.0, 1.0) } else { 0.0 }).fold(0.0, f64::max);
    let xmax = if vmax > 0.5 { 1.0 } else { (vmax * 1.25).max(0.05) };
    let labels: Vec<String> = chart.bars.iter().map(|b| b.0.clone()).collect();
    let mut builder = ChartBuilder::on(area);
    builder.margin(px(10.0)).x_label_area_size(px(36.0)).y_label_area_size(px(64.0));
    if !chart.title.is_empty() {
        builder.caption(chart.title.as_str(), font(13.0).color(&TEXT));
    }
    let mut c = builder.build_cartesian_2d(0.0..xmax, 0.0..n as f64).map_err(backend)?;
    c.configure_mesh()
        .disable_y_mesh()
        .x_desc(chart.x_label.as_str())
        .x_labels(5)
        .y_labels(n * 2 + 1)
        .y_label_formatter(&|v| {
            // Labels at bar centres (k + 0.5), counted from the top.
            let f = v - v.floor();
            let i = v.floor() as usize;
            if (f - 0.5).abs() < 1e-6 && i < n {
                labels[n - 1 - i].clone()
            } else {
                String::new()
            }
        })
        .x_label_formatter(&|v| super::lines::tick(*v))
        .label_style(font(12.0).color(&TEXT))
        .axis_desc_style(font(12.0).color(&TEXT))
        .bold_line_style(GRID_BOLD.stroke_width(px(1.0)))
        .light_line_style(GRID_LIGHT.stroke_width(px(1.0)))
        .axis_style(AXIS.stroke_width(px(1.0)))
        .draw()
        .map_err(backend)?;
    let color = RGBColor(chart.color.0, chart.color.1, chart.color.2);
    c.draw_series(chart.bars.iter().enumerate().map(|(i, (_, v))| {
        let v = if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 };
        let y = (n - 1 - i) as f64;
        Rectangle::new([(0.0, y + 0.18), (v.min(xmax), y + 0.82)], color.mix(0.85).filled())
    }))
    .map_err(backend)?;
    c.draw_series(chart.bars.iter().enumerate().map(|(i, (_, v))| {
        let v = if v.is_finite() { v.clamp(0.0, 1.0) } else { 0.0 };
        let y = (n - 1 - i) as f64 + 0.5;
        EmptyElement::at((v.min(xmax), y))
            + Text::new(
                format!("{v:.2}"),
                (px(4.0) as i32, 0),
                font(11.0).color(&TEXT).pos(Pos::new(HPos::Left, VPos::Center)),
            )
    }))
    .map_err(backend)?;
    area.present().map_err(backend)
}

/// Renders `chart` to an SVG document.
#[cfg(not(target_arch = "wasm32"))]
pub fn bar_chart_svg(chart: &BarChart, width: u32, height: u32) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (width, height)).into_drawing_area();
        draw_bar_chart(&area, chart)?;
    }
    Ok(svg)
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn bars_are_labelled_with_state_names_and_values() {
        let chart = BarChart {
            title: "GFL 38.9 Hz".into(),
            x_label: "participation factor".into(),
            bars: vec![("delta".into(), 0.32), ("w_i".into(), 0.22), ("i_gQ".into(), f64::NAN)],
            color: (213, 94, 0),
            pixel_ratio: 1.0,
        };
        let svg = bar_chart_svg(&chart, 320, 240).unwrap();
        assert!(svg.contains("delta") && svg.contains("w_i") && svg.contains("i_gQ"));
        assert!(svg.contains("0.32") && svg.contains("participation factor"));
    }

    #[test]
    fn no_bars_says_so() {
        let chart =
            BarChart { title: String::new(), x_label: String::new(), bars: vec![], color: (0, 0, 0), pixel_ratio: 1.0 };
        assert!(bar_chart_svg(&chart, 200, 100).unwrap().contains("nothing selected"));
    }
}
