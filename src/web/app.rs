//! The page: Zg slider and number box, pole map, readouts.

use super::canvas::draw_pole_map_on_canvas;
use super::input::{parse_zg, ZG_DEFAULT, ZG_MAX, ZG_MIN};
use crate::analysis::passive::{paper_network, passive_poles};
use crate::model::passive::PassiveNetwork;
use crate::plot::pole_map::{PoleMapData, PoleSeries};
use num_complex::Complex64;
use std::cell::RefCell;
use std::f64::consts::TAU;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, Event, HtmlCanvasElement, HtmlElement, HtmlInputElement};

/// Colour of the passive-network poles on the map.
const PASSIVE_COLOR: (u8, u8, u8) = (37, 99, 235);

pub struct App {
    slider: HtmlInputElement,
    number: HtmlInputElement,
    canvas: HtmlCanvasElement,
    error: HtmlElement,
    poles_body: Element,
    params: Element,
    scr: Element,
    /// Last successfully computed poles (1/s, rad/s), for redraws on resize.
    poles: RefCell<Vec<Complex64>>,
    draws: RefCell<u64>,
}

fn by_id<T: JsCast>(document: &Document, id: &str) -> Result<T, JsValue> {
    document
        .get_element_by_id(id)
        .ok_or_else(|| JsValue::from_str(&format!("the page has no #{id}")))?
        .dyn_into::<T>()
        .map_err(|_| JsValue::from_str(&format!("#{id} is not the expected kind of element")))
}

impl App {
    /// Finds the page's elements, attaches the event handlers and draws the
    /// default view.
    pub fn mount(document: &Document) -> Result<(), JsValue> {
        let app = Rc::new(App {
            slider: by_id(document, "zg")?,
            number: by_id(document, "zg-number")?,
            canvas: by_id(document, "pole-map")?,
            error: by_id(document, "zg-error")?,
            poles_body: by_id(document, "poles-body")?,
            params: by_id(document, "network-params")?,
            scr: by_id(document, "scr")?,
            poles: RefCell::new(Vec::new()),
            draws: RefCell::new(0),
        });
        app.slider.set_min(&ZG_MIN.to_string());
        app.slider.set_max(&ZG_MAX.to_string());
        let start = if app.slider.value().is_empty() { ZG_DEFAULT.to_string() } else { app.slider.value() };
        app.slider.set_value(&start);
        app.number.set_value(&start);

        let a = app.clone();
        on(&app.slider, "input", move || a.on_slider())?;
        let a = app.clone();
        on(&app.number, "input", move || a.on_number())?;
        let a = app.clone();
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
        on(&window, "resize", move || a.redraw())?;

        app.on_number();
        if let Some(body) = document.body() {
            body.set_attribute("data-ready", "true")?;
        }
        Ok(())
    }

    fn on_slider(&self) {
        let text = self.slider.value();
        self.number.set_value(&text);
        self.update(&text);
    }

    fn on_number(&self) {
        let text = self.number.value();
        if parse_zg(&text).is_ok() {
            self.slider.set_value(text.trim());
        }
        self.update(&text);
    }

    /// Parses `text`, recomputes the poles and redraws; or shows why not.
    fn update(&self, text: &str) {
        let zg = match parse_zg(text) {
            Ok(v) => v,
            Err(msg) => return self.show_error(&msg),
        };
        let net = paper_network(zg);
        let poles = match passive_poles(&net) {
            Ok(p) => p,
            Err(e) => return self.show_error(&format!("The poles could not be computed: {e}.")),
        };
        *self.poles.borrow_mut() = poles;
        self.show_error("");
        self.show_network(zg, &net);
        self.redraw();
        let _ = self.canvas.set_attribute("data-zg", &zg.to_string());
    }

    fn redraw(&self) {
        let poles = self.poles.borrow();
        let data = PoleMapData {
            series: vec![PoleSeries {
                label: "passive network (LC filter + line)".into(),
                color: PASSIVE_COLOR,
                points: poles.iter().map(|p| (p.re, p.im)).collect(),
            }],
            pixel_ratio: 1.0,
        };
        if let Err(e) = draw_pole_map_on_canvas(&self.canvas, &data) {
            let msg = e.as_string().unwrap_or_else(|| "unknown error".into());
            return self.show_error(&format!("The plot could not be drawn: {msg}."));
        }
        let pairs: Vec<[f64; 2]> = poles.iter().map(|p| [p.re, p.im]).collect();
        let json = serde_json::to_string(&pairs).unwrap_or_default();
        let _ = self.canvas.set_attribute("data-poles", &json);
        let mut draws = self.draws.borrow_mut();
        *draws += 1;
        let _ = self.canvas.set_attribute("data-draws", &draws.to_string());
        self.poles_body.set_inner_html(&pole_rows(&poles));
    }

    fn show_error(&self, msg: &str) {
        self.error.set_text_content(Some(msg));
        let invalid = if msg.is_empty() { "false" } else { "true" };
        let _ = self.number.set_attribute("aria-invalid", invalid);
    }

    fn show_network(&self, zg: f64, net: &PassiveNetwork) {
        self.scr.set_text_content(Some(&format!("{:.3}", 1.0 / zg)));
        let f = &net.filter;
        let l = &net.line;
        self.params.set_inner_html(&format!(
            "<dt>L<sub>f</sub></dt><dd>{:.2} mH</dd><dt>R<sub>f</sub></dt><dd>{:.3} Ω</dd>\
             <dt>C<sub>f</sub></dt><dd>{:.1} µF</dd><dt>L<sub>g</sub></dt><dd>{:.2} mH</dd>\
             <dt>R<sub>g</sub></dt><dd>{:.3} Ω</dd><dt>f<sub>0</sub></dt><dd>{:.0} Hz</dd>",
            f.lf * 1e3,
            f.rf,
            f.cf * 1e6,
            l.lg * 1e3,
            l.rg,
            net.w0 / TAU,
        ));
    }
}

/// Table rows, highest frequency first: Re (1/s), damped and natural
/// frequency (Hz), damping ratio.
fn pole_rows(poles: &[Complex64]) -> String {
    let mut sorted: Vec<&Complex64> = poles.iter().collect();
    sorted.sort_by(|a, b| b.im.total_cmp(&a.im));
    sorted
        .iter()
        .map(|p| {
            let mag = p.norm();
            let zeta = if mag > 0.0 { -p.re / mag } else { 1.0 };
            format!(
                "<tr><td>{:.2}</td><td>{:+.1}</td><td>{:.1}</td><td>{:.4}</td></tr>",
                p.re,
                p.im / TAU,
                mag / TAU,
                zeta
            )
        })
        .collect()
}

/// Attaches `f` to `event` on `target` for the life of the page.
fn on(target: &web_sys::EventTarget, event: &str, f: impl Fn() + 'static) -> Result<(), JsValue> {
    let cb = Closure::<dyn FnMut(Event)>::new(move |_: Event| f());
    target.add_event_listener_with_callback(event, cb.as_ref().unchecked_ref())?;
    cb.forget();
    Ok(())
}
