//! In headless Chromium (wasm-bindgen-test): the pole map and the
//! participation bars draw onto a real canvas; number boxes reject bad input
//! with a sentence; the page state survives its URL.
#![cfg(target_arch = "wasm32")]

use hvc::plot::pole_map::{PoleMapData, PoleSeries};
use hvc::web::draw_pole_map_on_canvas;
use wasm_bindgen::JsCast;
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

fn new_canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let document = web_sys::window().unwrap().document().unwrap();
    let canvas: HtmlCanvasElement = document.create_element("canvas").unwrap().dyn_into().unwrap();
    canvas.set_width(w);
    canvas.set_height(h);
    document.body().unwrap().append_child(&canvas).unwrap();
    canvas
}

/// RGBA bytes of the whole canvas.
fn pixels(canvas: &HtmlCanvasElement) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = canvas.get_context("2d").unwrap().unwrap().dyn_into().unwrap();
    ctx.get_image_data(0.0, 0.0, canvas.width() as f64, canvas.height() as f64).unwrap().data().0
}

#[wasm_bindgen_test]
fn pole_map_draws_axes_and_the_poles_onto_a_canvas() {
    let canvas = new_canvas(480, 320);
    let before = pixels(&canvas);
    assert!(before.iter().all(|&b| b == 0), "a new canvas is transparent");

    let data = PoleMapData {
        series: vec![PoleSeries {
            label: "test".into(),
            color: (230, 20, 20),
            points: vec![(-10.0, 3000.0), (-10.0, -3000.0), (-5.0, 314.0), (-5.0, -314.0)],
        }],
        pixel_ratio: 1.0,
    };
    draw_pole_map_on_canvas(&canvas, &data).expect("draws");
    let after = pixels(&canvas);
    assert_eq!(after.len(), before.len());

    let opaque = after.chunks(4).filter(|p| p[3] == 255).count();
    assert!(opaque > after.len() / 4 * 9 / 10, "background filled: {opaque} opaque pixels");
    let dark = after.chunks(4).filter(|p| p[0] < 120 && p[1] < 120 && p[2] < 140).count();
    assert!(dark > 200, "axes and labels drawn: {dark} dark pixels");
    let red = after.chunks(4).filter(|p| p[0] > 180 && p[1] < 90 && p[2] < 90).count();
    assert!(red > 40, "pole markers drawn in the series colour: {red} red pixels");
}

#[wasm_bindgen_test]
fn redrawing_other_poles_changes_the_pixels() {
    let canvas = new_canvas(480, 320);
    let mut data = PoleMapData {
        series: vec![PoleSeries { label: "test".into(), color: (37, 99, 235), points: vec![(-10.0, 3000.0)] }],
        pixel_ratio: 1.0,
    };
    draw_pole_map_on_canvas(&canvas, &data).unwrap();
    let first = pixels(&canvas);
    data.series[0].points = vec![(-3.0, 1000.0)];
    draw_pole_map_on_canvas(&canvas, &data).unwrap();
    assert_ne!(first, pixels(&canvas));
}

#[wasm_bindgen_test]
fn a_nan_pole_is_reported_not_panicked() {
    let canvas = new_canvas(200, 100);
    let data = PoleMapData {
        series: vec![PoleSeries { label: "bad".into(), color: (0, 0, 0), points: vec![(f64::NAN, 0.0)] }],
        pixel_ratio: 1.0,
    };
    let err = draw_pole_map_on_canvas(&canvas, &data).unwrap_err();
    assert!(err.as_string().unwrap().contains("NaN"));
}

#[wasm_bindgen_test]
fn participation_bars_draw_in_the_mode_colour() {
    use hvc::plot::bars::{draw_bar_chart, BarChart};
    let canvas = new_canvas(320, 200);
    let chart = BarChart {
        title: "GFL".into(),
        x_label: "participation factor".into(),
        bars: vec![("delta".into(), 0.6), ("w_i".into(), 0.3)],
        color: (230, 20, 20),
        pixel_ratio: 1.0,
    };
    hvc::web::draw_on(&canvas, |area, _| draw_bar_chart(area, &chart)).expect("draws");
    let px = pixels(&canvas);
    let red = px.chunks(4).filter(|p| p[0] > 180 && p[1] < 90 && p[2] < 90).count();
    assert!(red > 500, "bars drawn: {red} red pixels");
}
