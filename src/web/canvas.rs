//! Drawing plots onto an HTML canvas, sized in device pixels.

use crate::plot::pole_map::{draw_pole_map, PoleMapData};
use plotters::prelude::*;
use plotters_canvas::CanvasBackend;
use wasm_bindgen::JsValue;
use web_sys::HtmlCanvasElement;

/// Sizes `canvas` to its CSS box times `devicePixelRatio` (so it is crisp)
/// and draws the pole map of `data` on it. A canvas not laid out (zero CSS
/// size) keeps its `width`/`height` attributes and is drawn at ratio 1.
pub fn draw_pole_map_on_canvas(canvas: &HtmlCanvasElement, data: &PoleMapData) -> Result<(), JsValue> {
    let (css_w, css_h) = (canvas.client_width(), canvas.client_height());
    let ratio = if css_w > 0 && css_h > 0 {
        let dpr = web_sys::window().map(|w| w.device_pixel_ratio()).unwrap_or(1.0);
        let dpr = if dpr.is_finite() && dpr > 0.0 { dpr } else { 1.0 };
        let (w, h) = ((css_w as f64 * dpr).round() as u32, (css_h as f64 * dpr).round() as u32);
        if canvas.width() != w || canvas.height() != h {
            canvas.set_width(w);
            canvas.set_height(h);
        }
        dpr
    } else {
        1.0
    };
    let backend = CanvasBackend::with_canvas_object(canvas.clone())
        .ok_or_else(|| JsValue::from_str("the canvas has no 2D context"))?;
    let area = backend.into_drawing_area();
    let data = PoleMapData { pixel_ratio: ratio * data.pixel_ratio, ..data.clone() };
    draw_pole_map(&area, &data).map_err(|e| JsValue::from_str(&e.to_string()))
}
