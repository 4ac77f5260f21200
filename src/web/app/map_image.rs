//! A stability map on a canvas, the same for both views' map cards: the
//! map but its current-point marker is drawn into a cached off-screen
//! image (redrawn only when what it shows changes), the marker over it, so
//! moving a parameter redraws only the marker.

use crate::plot::stability_map::{draw_stability_map_as, CellsAs, MapFrame, StabilityMapPlot};
use crate::web::canvas::{draw_raw, fit_canvas, plot_scale};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement};

/// One card's cached map images and the frame of the map on screen.
#[derive(Default)]
pub(super) struct MapImage {
    /// The last two images drawn, the newer first: a parameter moving the
    /// current point on and off the map (a Zg jump past the map's range)
    /// switches between two images that differ only in the legend's "now"
    /// entry, and each switch would otherwise redraw the whole map.
    cached: Vec<CachedImage>,
    /// Where the map's plotting area is (for clicks), once drawn.
    pub frame: Option<MapFrame>,
}

/// An off-screen image of a map without its marker, and what it shows.
struct CachedImage {
    key: String,
    canvas: HtmlCanvasElement,
    frame: MapFrame,
}

impl MapImage {
    /// Draws `plot` on `canvas`: the image from the cache unless `cells`
    /// (what identifies the cells drawn: a version and a key), the
    /// colouring, the size or whether the current point is on the map
    /// changed, then the marker.
    pub fn draw(
        &mut self,
        doc: &Document,
        canvas: &HtmlCanvasElement,
        plot: &StabilityMapPlot,
        cells: &str,
    ) -> Result<MapFrame, JsValue> {
        let ratio = fit_canvas(canvas) * plot_scale();
        let (w, h) = (canvas.width(), canvas.height());
        let inside = |f: &MapFrame, (x, y): (f64, f64)| {
            x.is_finite() && y.is_finite() && (f.x.0..=f.x.1).contains(&x) && (f.y.0..=f.y.1).contains(&y)
        };
        let on_map = match (self.frame, plot.current) {
            (Some(f), Some(c)) => inside(&f, c),
            _ => false,
        };
        let key = format!("{cells}|{w}x{h}|{ratio}|{:?}|{on_map}", plot.colour_by);
        let frame = match self.cached.iter().position(|c| c.key == key) {
            Some(i) => {
                let c = self.cached.remove(i);
                let frame = c.frame;
                self.cached.insert(0, c);
                frame
            }
            None => {
                // Reuse the older image's canvas once two are held.
                let canvas_bg = match self.cached.len() {
                    n if n >= 2 => self.cached.pop().map(|c| c.canvas),
                    _ => None,
                };
                let bg: HtmlCanvasElement = match canvas_bg {
                    Some(b) => b,
                    None => doc.create_element("canvas")?.dyn_into()?,
                };
                bg.set_width(w);
                bg.set_height(h);
                let p = StabilityMapPlot { pixel_ratio: ratio, current_legend_only: true, ..plot.clone() };
                let frame = draw_raw(&bg, ratio, |area, _| draw_stability_map_as(area, &p, CellsAs::Bitmap))?;
                self.cached.insert(0, CachedImage { key, canvas: bg, frame });
                frame
            }
        };
        self.frame = Some(frame);
        let bg = &self.cached[0].canvas;
        let ctx = canvas
            .get_context("2d")?
            .and_then(|c| c.dyn_into::<web_sys::CanvasRenderingContext2d>().ok())
            .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))?;
        ctx.clear_rect(0.0, 0.0, w as f64, h as f64);
        ctx.draw_image_with_html_canvas_element(bg, 0.0, 0.0)?;
        if let Some((x, y)) = plot.current.filter(|&c| inside(&frame, c)) {
            let px =
                frame.x_px.0 as f64 + (x - frame.x.0) / (frame.x.1 - frame.x.0) * (frame.x_px.1 - frame.x_px.0) as f64;
            let py =
                frame.y_px.1 as f64 - (y - frame.y.0) / (frame.y.1 - frame.y.0) * (frame.y_px.1 - frame.y_px.0) as f64;
            let k = ratio.clamp(0.5, 4.0);
            let r = (6.0 * k).round();
            ctx.begin_path();
            ctx.arc(px, py, r, 0.0, std::f64::consts::TAU)?;
            ctx.set_fill_style_str("#ffffff");
            ctx.fill();
            ctx.set_line_width((2.0 * k).round());
            ctx.set_stroke_style_str("#000000");
            ctx.stroke();
            ctx.begin_path();
            ctx.arc(px, py, (r / 3.0).max(1.0), 0.0, std::f64::consts::TAU)?;
            ctx.set_fill_style_str("#000000");
            ctx.fill();
        }
        Ok(frame)
    }
}

/// Where pointer event `e` is on `canvas`, backend pixels, and whether a
/// touch made it (a finger or a pen: read, don't set).
pub(super) fn pointer_on(canvas: &HtmlCanvasElement, e: &web_sys::Event) -> Option<((f64, f64), bool)> {
    let me = e.dyn_ref::<web_sys::MouseEvent>()?;
    let ratio = if canvas.client_width() > 0 { canvas.width() as f64 / canvas.client_width() as f64 } else { 1.0 };
    // `pointerType` without web-sys's PointerEvent: "mouse", "touch", "pen".
    let kind = js_sys::Reflect::get(e, &JsValue::from_str("pointerType")).ok().and_then(|v| v.as_string());
    let touch = matches!(kind.as_deref(), Some("touch") | Some("pen"));
    Some(((me.offset_x() as f64 * ratio, me.offset_y() as f64 * ratio), touch))
}

/// Writes a map cell's readout into `#{card}-readout` (its text into
/// `#{card}-readout-text`, its data attributes on the readout; `None`:
/// the hint, the attributes cleared) and shows `#{card}-readout-set`
/// when `touch` (a tap reads a cell; the button sets the point).
pub(super) fn write_readout(
    doc: &Document,
    card: &str,
    readout: Option<&crate::page::design_text::MapReadout>,
    touch: bool,
) {
    let Some(el) = doc.get_element_by_id(&format!("{card}-readout")) else { return };
    if let Some(t) = doc.get_element_by_id(&format!("{card}-readout-text")) {
        let text = readout.map_or(crate::page::design_text::READOUT_HINT, |r| r.text.as_str());
        t.set_text_content(Some(text));
    }
    for a in crate::page::design_text::READOUT_ATTRS {
        let _ = el.remove_attribute(a);
    }
    for (k, v) in readout.map_or(&[][..], |r| &r.attrs[..]) {
        let _ = el.set_attribute(k, v);
    }
    if let Some(b) = doc.get_element_by_id(&format!("{card}-readout-set")) {
        let _ = b.toggle_attribute_with_force("hidden", !(touch && readout.is_some()));
    }
}
