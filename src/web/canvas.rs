//! Drawing plots onto an HTML canvas, sized in device pixels.

use crate::plot::pole_map::{draw_pole_map, PoleMapData};
use crate::plot::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind};
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

type CanvasErr = <CanvasBackend as DrawingBackend>::ErrorType;

thread_local! {
    /// Text extents by (font, text): plotters asks for the same labels on
    /// every redraw.
    static TEXT_SIZES: RefCell<HashMap<(String, String), (u32, u32)>> = RefCell::new(HashMap::new());
}

/// `plotters_canvas::CanvasBackend` with text measured by the canvas's own
/// `measureText` (cached). Plotters' wasm font code measures text by adding
/// a `<span>` to the page and reading its size, which forces a layout of
/// the whole document for every tick label: that cost most of a redraw.
/// Text is drawn here too, setting the context's `font`, `textAlign` and
/// `textBaseline` only when they change: plotters' canvas backend sets all
/// three for every label, and a `font` assignment parses a CSS font string
/// (about a hundred per redraw of the page).
pub struct FastCanvas {
    inner: CanvasBackend,
    ctx: CanvasRenderingContext2d,
    /// The text state last set on `ctx` by this backend (empty: unknown).
    font: RefCell<String>,
    align: &'static str,
    baseline: &'static str,
    /// The stroke and fill colours and line width last set by this backend
    /// (`None`: unknown). Plotters' canvas backend sets them for every
    /// element, and each colour is a CSS string the browser parses again: a
    /// redraw of the page sets some four hundred, nearly all the same few.
    stroke: Option<BackendColor>,
    fill: Option<BackendColor>,
    line_width: Option<u32>,
}

impl FastCanvas {
    /// The backend for `canvas`, if it has a 2D context.
    pub fn new(canvas: &HtmlCanvasElement) -> Option<FastCanvas> {
        let ctx = canvas.get_context("2d").ok()??.dyn_into::<CanvasRenderingContext2d>().ok()?;
        // Start from the context's actual state (what the last draw left),
        // so a redraw in the same font sets nothing.
        let font = RefCell::new(ctx.font());
        let align = ["start", "end", "center"].into_iter().find(|a| *a == ctx.text_align()).unwrap_or("");
        let baseline = ["top", "middle", "bottom"].into_iter().find(|b| *b == ctx.text_baseline()).unwrap_or("");
        Some(FastCanvas {
            inner: CanvasBackend::with_canvas_object(canvas.clone())?,
            ctx,
            font,
            align,
            baseline,
            stroke: None,
            fill: None,
            line_width: None,
        })
    }

    /// Sets the stroke colour and width unless they are already set.
    fn set_line_style<S: BackendStyle>(&mut self, style: &S) {
        let color = style.color();
        if !same_color(self.stroke, color) {
            self.ctx.set_stroke_style_str(&css_color(color));
            self.stroke = Some(color);
        }
        let width = style.stroke_width();
        if self.line_width != Some(width) {
            self.ctx.set_line_width(f64::from(width));
            self.line_width = Some(width);
        }
    }

    /// Sets the fill colour unless it is already set.
    fn set_fill(&mut self, color: BackendColor) {
        if !same_color(self.fill, color) {
            self.ctx.set_fill_style_str(&css_color(color));
            self.fill = Some(color);
        }
    }

    /// Forgets every cached piece of context state (after a `restore`,
    /// which puts back the state of its `save`, not what was set since).
    fn forget_state(&mut self) {
        self.font.borrow_mut().clear();
        (self.align, self.baseline) = ("", "");
        (self.stroke, self.fill, self.line_width) = (None, None, None);
    }

    /// `fillText` with the state set only where it changed (see the type).
    fn fast_text<S: BackendTextStyle>(&mut self, text: &str, style: &S, pos: BackendCoord) -> Result<(), JsValue> {
        use plotters_backend::text_anchor::{HPos, VPos};
        use plotters_backend::FontTransform;
        let degrees: f64 = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
        };
        let (mut x, mut y) = (f64::from(pos.0), f64::from(pos.1));
        let rotated = degrees != 0.0;
        if rotated {
            self.ctx.save();
        }
        let drawn = (|| {
            if rotated {
                self.ctx.translate(x, y)?;
                self.ctx.rotate(degrees.to_radians())?;
                (x, y) = (0.0, 0.0);
            }
            let baseline = match style.anchor().v_pos {
                VPos::Top => "top",
                VPos::Center => "middle",
                VPos::Bottom => "bottom",
            };
            let align = match style.anchor().h_pos {
                HPos::Left => "start",
                HPos::Right => "end",
                HPos::Center => "center",
            };
            if self.baseline != baseline {
                self.ctx.set_text_baseline(baseline);
                self.baseline = baseline;
            }
            if self.align != align {
                self.ctx.set_text_align(align);
                self.align = align;
            }
            self.set_fill(style.color());
            self.set_font(&css_font(style));
            self.ctx.fill_text(text, x, y)
        })();
        if rotated {
            // `restore` puts back the state of `save`, not what was set
            // since: forget it, the next element sets it again.
            self.ctx.restore();
            self.forget_state();
        }
        drawn
    }

    /// Sets the context's font unless it is already `font` (shared by
    /// drawing and measuring, which take `&self`).
    fn set_font(&self, font: &str) {
        let mut last = self.font.borrow_mut();
        if *last != font {
            self.ctx.set_font(font);
            last.clear();
            last.push_str(font);
        }
    }
}

/// Whether the cached colour `set` is `color`.
fn same_color(set: Option<BackendColor>, color: BackendColor) -> bool {
    set.is_some_and(|c| c.rgb == color.rgb && c.alpha == color.alpha)
}

/// A colour as CSS, as plotters' canvas backend writes it.
fn css_color(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

/// Moves a vertical or horizontal line onto the pixel's centre so it is
/// crisp, as plotters' canvas backend does.
fn fine_hor_ver_lines(from: BackendCoord, to: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let mut from = (f64::from(from.0), f64::from(from.1));
    let mut to = (f64::from(to.0), f64::from(to.1));
    if from.0 == to.0 {
        from.0 -= 0.5;
        to.0 -= 0.5;
    }
    if from.1 == to.1 {
        from.1 -= 0.5;
        to.1 -= 0.5;
    }
    (from, to)
}

/// The CSS font of a plotters text style, written as browsers serialise
/// `ctx.font` ("12px sans-serif": no "normal"), so that it compares equal
/// to what the context reports.
fn css_font<S: BackendTextStyle>(style: &S) -> String {
    match style.style().as_str() {
        "normal" => format!("{}px {}", style.size(), style.family().as_str()),
        st => format!("{st} {}px {}", style.size(), style.family().as_str()),
    }
}

impl DrawingBackend for FastCanvas {
    type ErrorType = CanvasErr;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }
    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<CanvasErr>> {
        self.inner.ensure_prepared()
    }
    fn present(&mut self) -> Result<(), DrawingErrorKind<CanvasErr>> {
        self.inner.present()
    }
    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.set_fill(color);
        self.ctx.fill_rect(f64::from(point.0), f64::from(point.1), 1.0, 1.0);
        Ok(())
    }
    // The elements below draw as plotters' canvas backend does, with the
    // colours and width set only where they change.
    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (from, to) = fine_hor_ver_lines(from, to);
        self.set_line_style(style);
        self.ctx.begin_path();
        self.ctx.move_to(from.0, from.1);
        self.ctx.line_to(to.0, to.1);
        self.ctx.stroke();
        Ok(())
    }
    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (x, y) = (f64::from(upper_left.0), f64::from(upper_left.1));
        let (w, h) = (f64::from(bottom_right.0 - upper_left.0), f64::from(bottom_right.1 - upper_left.1));
        if fill {
            self.set_fill(style.color());
            self.ctx.fill_rect(x, y, w, h);
        } else {
            self.set_line_style(style);
            self.ctx.stroke_rect(x, y, w, h);
        }
        Ok(())
    }
    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        self.ctx.begin_path();
        if let Some(start) = path.next() {
            self.set_line_style(style);
            self.ctx.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.ctx.line_to(f64::from(next.0), f64::from(next.1));
            }
        }
        self.ctx.stroke();
        Ok(())
    }
    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        if fill {
            self.set_fill(style.color());
        } else {
            self.set_line_style(style);
        }
        self.ctx.begin_path();
        let (x, y) = (f64::from(center.0), f64::from(center.1));
        if self.ctx.arc(x, y, f64::from(radius), 0.0, std::f64::consts::TAU).is_err() {
            // Cannot happen with a finite centre and radius: plotters' own
            // path, which turns the exception into its error type.
            self.forget_state();
            return self.inner.draw_circle(center, radius, style, fill);
        }
        if fill {
            self.ctx.fill();
        } else {
            self.ctx.stroke();
        }
        Ok(())
    }
    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = vert.into_iter();
        self.ctx.begin_path();
        if let Some(start) = path.next() {
            self.set_fill(style.color());
            self.ctx.move_to(f64::from(start.0), f64::from(start.1));
            for next in path {
                self.ctx.line_to(f64::from(next.0), f64::from(next.1));
            }
            self.ctx.close_path();
        }
        self.ctx.fill();
        Ok(())
    }
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        if self.fast_text(text, style, pos).is_ok() {
            return Ok(());
        }
        // The context threw (it does not in practice): plotters' own path,
        // which turns the exception into its error type.
        self.forget_state();
        self.inner.draw_text(text, style, pos)
    }
    /// One `putImageData` (plotters' default draws pixel by pixel).
    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (w, h): (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<CanvasErr>> {
        let n = (w as usize) * (h as usize);
        if w == 0 || h == 0 || src.len() < n * 3 {
            return Ok(());
        }
        let mut rgba = Vec::with_capacity(n * 4);
        for p in src[..n * 3].chunks_exact(3) {
            rgba.extend_from_slice(&[p[0], p[1], p[2], 255]);
        }
        let put = web_sys::ImageData::new_with_u8_clamped_array_and_sh(wasm_bindgen::Clamped(&rgba), w, h)
            .and_then(|img| self.ctx.put_image_data(&img, f64::from(pos.0), f64::from(pos.1)));
        match put {
            Ok(()) => Ok(()),
            // Cannot happen with a valid size; plotters' pixel path then
            // (which sets the fill colour behind this backend's back).
            Err(_) => {
                self.forget_state();
                self.inner.blit_bitmap(pos, (w, h), src)
            }
        }
    }
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), DrawingErrorKind<CanvasErr>> {
        let key = (css_font(style), text.to_string());
        if let Some(v) = TEXT_SIZES.with(|c| c.borrow().get(&key).copied()) {
            return Ok(v);
        }
        self.set_font(&key.0);
        let size = match self.ctx.measure_text(text) {
            Ok(m) => {
                let h = m.font_bounding_box_ascent() + m.font_bounding_box_descent();
                let h = if h.is_finite() && h > 0.0 { h } else { style.size() * 1.15 };
                (m.width().ceil().max(0.0) as u32, h.ceil() as u32)
            }
            Err(_) => ((text.chars().count() as f64 * style.size() * 0.55) as u32, (style.size() * 1.15) as u32),
        };
        TEXT_SIZES.with(|c| {
            let mut c = c.borrow_mut();
            if c.len() > 4096 {
                c.clear();
            }
            c.insert(key, size);
        });
        Ok(size)
    }
}

thread_local! {
    /// CSS sizes of the page's canvases by id, read once per layout change:
    /// reading `clientWidth` after a DOM change forces a synchronous layout
    /// of the page, which would cost every redraw.
    static CSS_SIZES: RefCell<HashMap<String, (i32, i32)>> = RefCell::new(HashMap::new());
}

thread_local! {
    /// The page's `--plot-scale` (see [`plot_scale`]), read once per layout.
    static PLOT_SCALE: RefCell<Option<f64>> = const { RefCell::new(None) };
}

/// Forgets the cached canvas sizes and plot scale (call on `resize`).
pub fn forget_canvas_sizes() {
    CSS_SIZES.with(|c| c.borrow_mut().clear());
    PLOT_SCALE.with(|c| *c.borrow_mut() = None);
}

/// How much larger than normal the plots draw their text and lines: the CSS
/// custom property `--plot-scale` of the root element (1 when absent or not
/// a number in 0.5..=3). The stylesheet raises it for the projector layout.
pub fn plot_scale() -> f64 {
    if let Some(v) = PLOT_SCALE.with(|c| *c.borrow()) {
        return v;
    }
    let v = web_sys::window()
        .and_then(|w| {
            let root = w.document()?.document_element()?;
            let css = w.get_computed_style(&root).ok()??;
            css.get_property_value("--plot-scale").ok()
        })
        .and_then(|s| s.trim().parse::<f64>().ok())
        .filter(|v| (0.5..=3.0).contains(v))
        .unwrap_or(1.0);
    PLOT_SCALE.with(|c| *c.borrow_mut() = Some(v));
    v
}

fn css_size(canvas: &HtmlCanvasElement) -> (i32, i32) {
    let id = canvas.id();
    if id.is_empty() {
        return (canvas.client_width(), canvas.client_height());
    }
    if let Some(v) = CSS_SIZES.with(|c| c.borrow().get(&id).copied()) {
        return v;
    }
    let v = (canvas.client_width(), canvas.client_height());
    if v.0 > 0 && v.1 > 0 {
        CSS_SIZES.with(|c| c.borrow_mut().insert(id, v));
    }
    v
}

/// Sizes `canvas` to its CSS box times `devicePixelRatio` (so it is crisp)
/// and returns the ratio. A canvas not laid out (zero CSS size) keeps its
/// `width`/`height` attributes and gets ratio 1. The CSS size of a canvas
/// with an id is cached until [`forget_canvas_sizes`].
pub fn fit_canvas(canvas: &HtmlCanvasElement) -> f64 {
    let (css_w, css_h) = css_size(canvas);
    if css_w > 0 && css_h > 0 {
        let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).unwrap_or(1.0);
        let dpr = if dpr.is_finite() && dpr > 0.0 { dpr.min(4.0) } else { 1.0 };
        let (w, h) = ((css_w as f64 * dpr).round() as u32, (css_h as f64 * dpr).round() as u32);
        if canvas.width() != w || canvas.height() != h {
            canvas.set_width(w);
            canvas.set_height(h);
        }
        dpr
    } else {
        1.0
    }
}

/// Fits `canvas` and runs `draw` on its whole drawing area with the pixel
/// ratio times [`plot_scale`]; the plot error becomes a JS string.
pub fn draw_on<R>(
    canvas: &HtmlCanvasElement,
    draw: impl FnOnce(&DrawingArea<FastCanvas, Shift>, f64) -> Result<R, PlotError>,
) -> Result<R, JsValue> {
    let ratio = fit_canvas(canvas) * plot_scale();
    draw_raw(canvas, ratio, draw)
}

/// Runs `draw` on `canvas` as it is sized, with pixel ratio `ratio`.
pub fn draw_raw<R>(
    canvas: &HtmlCanvasElement,
    ratio: f64,
    draw: impl FnOnce(&DrawingArea<FastCanvas, Shift>, f64) -> Result<R, PlotError>,
) -> Result<R, JsValue> {
    let backend = FastCanvas::new(canvas).ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))?;
    let area = backend.into_drawing_area();
    draw(&area, ratio).map_err(|e| JsValue::from_str(&e.to_string()))
}

/// Copies all of `from` onto `to` at its origin (a cached layer under what
/// is drawn next).
pub fn copy_canvas(to: &HtmlCanvasElement, from: &HtmlCanvasElement) -> Result<(), JsValue> {
    to.get_context("2d")
        .ok()
        .flatten()
        .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
        .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))
        .and_then(|ctx| ctx.draw_image_with_html_canvas_element(from, 0.0, 0.0))
}

/// Sizes `canvas` by `devicePixelRatio` and draws the pole map of `data`.
pub fn draw_pole_map_on_canvas(canvas: &HtmlCanvasElement, data: &PoleMapData) -> Result<(), JsValue> {
    draw_on(canvas, |area, ratio| {
        // `ratio` includes plot_scale().
        let data = PoleMapData { pixel_ratio: ratio * data.pixel_ratio, ..data.clone() };
        draw_pole_map(area, &data)
    })
}
