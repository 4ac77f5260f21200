//! Event wiring: attaching every handler of the page (controls, mode check
//! boxes, presets, pole-map pointer, readout and export buttons, file import,
//! window resize) and the input handlers that update the page state and
//! start the recompute. Parsing and validation of what is typed is here; the
//! drawing it triggers is not.

use super::fmt_num;
use super::App;
use crate::model::mode::Mode;
use crate::page::catalogue::{Affects, Slider, CHOICES, NUMS};
use crate::page::input::parse_number;
use crate::page::selection::{next_in_direction, pole_map_label, Direction};
use crate::page::state::PageState;
use crate::page::switch::{switch_note, switch_on, switch_value};
use crate::web::canvas::forget_canvas_sizes;
use crate::web::dom::{by_id, el, on, on_event};
use num_complex::Complex64;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlInputElement, HtmlSelectElement, MouseEvent};

impl App {
    /// Attaches every event handler of the page to `app`.
    pub(super) fn wire(app: &Rc<App>, doc: &Document) -> Result<(), JsValue> {
        for (k, s) in NUMS.iter().enumerate() {
            if s.is_switch() {
                let cb: HtmlInputElement = by_id(doc, s.id)?;
                let a = app.clone();
                on(&cb, "change", move || a.on_switch(k))?;
                continue;
            }
            let slider: HtmlInputElement = by_id(doc, s.id)?;
            let a = app.clone();
            on(&slider, "input", move || a.on_slider(k))?;
            let number: HtmlInputElement = by_id(doc, &format!("{}-number", s.id))?;
            let a = app.clone();
            on(&number, "input", move || a.on_number(k))?;
        }
        for (k, c) in CHOICES.iter().enumerate() {
            let sel: HtmlSelectElement = by_id(doc, c.id)?;
            let a = app.clone();
            on(&sel, "change", move || a.on_choice(k))?;
        }
        for i in 0..4 {
            let id = format!("show-{}", Mode::PAPER[i].0.to_ascii_lowercase().replace('_', "-"));
            let cb: HtmlInputElement = by_id(doc, &id)?;
            let a = app.clone();
            on(&cb, "change", move || a.on_mode_toggle(i))?;
        }
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "full-view")?.as_ref(), "change", move || a.on_full_view())?;
        let a = app.clone();
        on_event(el(doc, "share-link")?.as_ref(), "click", move |e| a.on_share(e))?;
        let a = app.clone();
        on(by_id::<HtmlSelectElement>(doc, "preset")?.as_ref(), "change", move || a.on_preset())?;
        // Pointer events cover mouse, pen and touch alike: a press picks the
        // nearest pole, hovering (or dragging a finger across) reads the pole
        // under it.
        let a = app.clone();
        on_event(&app.pole, "pointermove", move |e| a.on_pointer(e, false))?;
        let a = app.clone();
        on_event(&app.pole, "pointerdown", move |e| a.on_pointer(e, true))?;
        // The keyboard's way to the same: arrow keys move the selected pole.
        let a = app.clone();
        on_event(&app.pole, "keydown", move |e| a.on_pole_key(e))?;
        // The controls drawer of the narrow layouts (the stylesheet shows the
        // button only there).
        for id in ["controls-toggle", "controls-close"] {
            let a = app.clone();
            let toggle = id == "controls-toggle";
            on(el(doc, id)?.as_ref(), "click", move || a.set_drawer(toggle && !a.drawer_open()))?;
        }
        let a = app.clone();
        on_event(doc.as_ref(), "keydown", move |e| {
            let key = js_sys::Reflect::get(&e, &JsValue::from_str("key")).ok().and_then(|k| k.as_string());
            if key.as_deref() == Some("Escape") && a.drawer_open() {
                a.set_drawer(false);
            }
        })?;
        let a = app.clone();
        on_event(el(doc, "readouts-body")?.as_ref(), "click", move |e| a.on_readout_click(e))?;
        for (id, what) in [
            ("csv-pole", "pole"),
            ("csv-bode", "bode"),
            ("csv-td", "td"),
            ("csv-pf", "pf"),
            ("png-pole", "png-pole"),
            ("png-bode", "png-bode"),
            ("png-td", "png-td"),
            ("png-pf", "png-pf"),
            ("export-json", "json"),
        ] {
            let a = app.clone();
            on(el(doc, id)?.as_ref(), "click", move || a.export(what))?;
        }
        let a = app.clone();
        on(by_id::<HtmlInputElement>(doc, "import-file")?.as_ref(), "change", move || a.on_import())?;
        let a = app.clone();
        let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
        on(&window, "resize", move || {
            forget_canvas_sizes();
            a.inner.borrow_mut().pf_key.clear();
            if a.inner.borrow().view_network {
                a.net_redraw_everything();
            } else {
                a.redraw_all()
            }
        })?;
        Ok(())
    }

    fn on_slider(&self, k: usize) {
        // The page now shows what the user did, not what was last written.
        self.forget_shown(k);
        let s = &NUMS[k];
        let Some(sl) = self.input(s.id) else { return };
        let pos: f64 = sl.value().parse().unwrap_or(0.0);
        let v = match s.slider {
            Slider::Lin { .. } => pos,
            Slider::Log { .. } => s.slider.value_at(pos),
        };
        if let Some(n) = self.input(&format!("{}-number", s.id)) {
            n.set_value(&fmt_num(v));
        }
        self.apply(k, v);
    }

    /// A switch's check box: 1 when checked, 0 when not; a refused value
    /// puts the box back.
    fn on_switch(&self, k: usize) {
        // The page now shows what the user did, not what was last written.
        self.forget_shown(k);
        let s = &NUMS[k];
        let Some(cb) = self.input(s.id) else { return };
        self.apply(k, switch_value(cb.checked()));
        let v = (s.get)(&self.inner.borrow().st);
        cb.set_checked(switch_on(v));
        self.set_text(&format!("{}-note", s.id), &switch_note(s.name, v));
    }

    /// Toggles the switch of control `id` (a ranking row's action on a
    /// switch); false when `id` is no switch of the page.
    pub(super) fn toggle_switch(&self, id: &str) -> bool {
        let Some(k) = NUMS.iter().position(|s| s.id == id && s.is_switch()) else { return false };
        let Some(cb) = self.input(id) else { return false };
        cb.set_checked(!switch_on((NUMS[k].get)(&self.inner.borrow().st)));
        self.on_switch(k);
        if let Ok(Some(d)) = cb.closest("details") {
            let _ = d.set_attribute("open", "");
        }
        cb.scroll_into_view();
        let _ = cb.focus();
        true
    }

    fn on_number(&self, k: usize) {
        // The page now shows what the user did, not what was last written.
        self.forget_shown(k);
        let s = &NUMS[k];
        let Some(n) = self.input(&format!("{}-number", s.id)) else { return };
        match parse_number(&n.value(), s) {
            Ok(v) => {
                if let Some(sl) = self.input(s.id) {
                    sl.set_value(&fmt_num(s.slider.pos_of(v)));
                }
                self.apply(k, v);
            }
            Err(msg) => self.show_error(s.id, &msg),
        }
    }

    /// Sets control `k` to `v` if the scenario stays valid, then updates.
    fn apply(&self, k: usize, v: f64) {
        let s = &NUMS[k];
        {
            let mut inner = self.inner.borrow_mut();
            let mut st = inner.st.clone();
            (s.set)(&mut st, v);
            if let Err(e) = st.scenario(Mode::GFL).validate() {
                drop(inner);
                return self.show_error(s.id, &format!("Not applied: {e}."));
            }
            st.preset = if inner.st.preset == "custom" { "custom".into() } else { inner.st.preset.clone() };
            inner.st = st;
        }
        self.show_error(s.id, "");
        if let Some(sl) = self.input(s.id).filter(|_| !s.is_switch()) {
            // What a screen reader says: the value with its unit, not the slider position.
            let _ = sl.set_attribute("aria-valuetext", &s.value_text(&self.inner.borrow().st, v));
        }
        if s.id == "zg" || s.id == "scr" {
            // Linked: write the other one.
            self.refresh_linked(s.id);
        }
        self.recompute(s.affects);
        self.schedule_deferred();
    }

    fn on_choice(&self, k: usize) {
        let c = &CHOICES[k];
        let Some(sel) = self.doc.get_element_by_id(c.id).and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) else {
            return;
        };
        (c.set)(&mut self.inner.borrow_mut().st, &sel.value());
        self.recompute_and_refresh(c.affects);
        self.schedule_deferred();
    }

    fn on_mode_toggle(&self, i: usize) {
        let id = format!("show-{}", Mode::PAPER[i].0.to_ascii_lowercase().replace('_', "-"));
        let checked = self.input(&id).map(|c| c.checked()).unwrap_or(false);
        self.inner.borrow_mut().st.shown[i] = checked;
        self.recompute(Affects::Model);
        self.schedule_deferred();
    }

    fn on_full_view(&self) {
        let checked = self.input("full-view").map(|c| c.checked()).unwrap_or(false);
        self.inner.borrow_mut().st.full_view = checked;
        self.recompute(Affects::View);
        self.schedule_deferred();
    }

    fn on_preset(&self) {
        let Some(sel) = self.doc.get_element_by_id("preset").and_then(|e| e.dyn_into::<HtmlSelectElement>().ok())
        else {
            return;
        };
        match PageState::from_preset(&sel.value()) {
            Ok(st) => {
                let mut inner = self.inner.borrow_mut();
                inner.st = st;
                inner.selected = None;
                inner.pole_picked = false;
            }
            Err(msg) => return self.set_text("preset-error", &msg),
        }
        self.set_text("preset-error", "");
        self.recompute_and_refresh(Affects::Model);
        self.schedule_deferred();
    }

    fn drawer_open(&self) -> bool {
        self.doc.body().is_some_and(|b| b.class_list().contains("drawer-open"))
    }

    /// Opens or closes the controls drawer (narrow layouts).
    fn set_drawer(&self, open: bool) {
        if let Some(b) = self.doc.body() {
            let _ = b.class_list().toggle_with_force("drawer-open", open);
        }
        if let Some(t) = self.doc.get_element_by_id("controls-toggle") {
            let _ = t.set_attribute("aria-expanded", if open { "true" } else { "false" });
        }
        // On a phone the drawer is a bottom sheet over the lower half: bring
        // the pole map up under the header so a slider and the poles it moves
        // are both in sight (the stylesheet sets the pole map's scroll margin).
        let phone =
            web_sys::window().and_then(|w| w.inner_width().ok()).and_then(|v| v.as_f64()).is_some_and(|w| w <= 600.0);
        if open && phone {
            self.pole.scroll_into_view();
        }
    }

    fn on_pointer(&self, e: web_sys::Event, click: bool) {
        // A finger covers more than a mouse pointer: a wider catch radius.
        let touch = js_sys::Reflect::get(&e, &JsValue::from_str("pointerType"))
            .ok()
            .and_then(|v| v.as_string())
            .is_some_and(|t| t == "touch" || t == "pen");
        let Ok(me) = e.dyn_into::<MouseEvent>() else { return };
        let reach = match (touch, click) {
            (true, _) => 36.0,
            (false, true) => 24.0,
            (false, false) => 12.0,
        };
        let ratio =
            if self.pole.client_width() > 0 { self.pole.width() as f64 / self.pole.client_width() as f64 } else { 1.0 };
        let (x, y) = (me.offset_x() as f64 * ratio, me.offset_y() as f64 * ratio);
        let hit = {
            let inner = self.inner.borrow();
            let Some(frame) = inner.frame else { return };
            let mut best: Option<(f64, usize, Complex64)> = None;
            for (i, _, _) in inner.st.shown_modes() {
                if let Some(Ok(n)) = &inner.slots[i].now {
                    for z in &n.eigs {
                        let (px, py) = frame.to_px(z.re, z.im);
                        let d = (px - x).hypot(py - y);
                        if best.is_none_or(|b| d < b.0) {
                            best = Some((d, i, *z));
                        }
                    }
                }
            }
            best.filter(|b| b.0 <= reach * ratio)
        };
        if let Some((_, i, z)) = hit {
            let same = self.inner.borrow().selected == Some((i, z));
            let pin = click && !self.inner.borrow().pole_picked;
            if click {
                // A click pins the pole: it stays on its mode as the model
                // changes (a hover only reads it); the URL holds it.
                self.inner.borrow_mut().pole_picked = true;
            }
            if !same {
                self.inner.borrow_mut().selected = Some((i, z));
                self.draw_pole_map();
                self.draw_pole_info();
            }
            if click && (pin || !same) {
                self.write_url();
            }
        }
    }
}

/// `KeyboardEvent.key` of `e`, if it is a keyboard event.
pub(super) fn event_key(e: &web_sys::Event) -> Option<String> {
    js_sys::Reflect::get(e, &JsValue::from_str("key")).ok().and_then(|k| k.as_string())
}

/// Where the map draws each of `poles` (backend pixels); a pole outside
/// the plotting area is NaN (an arrow key does not select what is not in sight).
pub(super) fn drawn_at(frame: &crate::plot::pole_map::PlotFrame, poles: &[Complex64]) -> Vec<(f64, f64)> {
    let (x0, x1) = (frame.x_px.0.min(frame.x_px.1) as f64, frame.x_px.0.max(frame.x_px.1) as f64);
    let (y0, y1) = (frame.y_px.0.min(frame.y_px.1) as f64, frame.y_px.0.max(frame.y_px.1) as f64);
    poles
        .iter()
        .map(|z| {
            let (x, y) = frame.to_px(z.re, z.im);
            if (x0..=x1).contains(&x) && (y0..=y1).contains(&y) {
                (x, y)
            } else {
                (f64::NAN, f64::NAN)
            }
        })
        .collect()
}

impl App {
    /// An arrow key on the focused pole map: the next pole that way is
    /// selected and pinned, as a click pins it ([`next_in_direction`]);
    /// with none selected, the first shown. The key is the map's, not
    /// the lesson's.
    fn on_pole_key(&self, e: web_sys::Event) {
        let Some(dir) = event_key(&e).as_deref().and_then(Direction::from_key) else { return };
        e.prevent_default();
        e.stop_propagation();
        let pick = {
            let inner = self.inner.borrow();
            let Some(frame) = inner.frame else { return };
            let mut cands: Vec<(usize, Complex64)> = Vec::new();
            for (i, _, _) in inner.st.shown_modes() {
                if let Some(Ok(n)) = &inner.slots[i].now {
                    cands.extend(n.eigs.iter().map(|z| (i, *z)));
                }
            }
            let poles: Vec<Complex64> = cands.iter().map(|c| c.1).collect();
            let px = drawn_at(&frame, &poles);
            match inner.selected.and_then(|s| cands.iter().position(|c| *c == s)) {
                Some(from) => next_in_direction(&px, from, dir).map(|k| cands[k]),
                None => cands.iter().zip(&px).find(|(_, p)| p.0.is_finite()).map(|(c, _)| *c),
            }
        };
        let Some(sel) = pick else { return };
        {
            let mut inner = self.inner.borrow_mut();
            inner.selected = Some(sel);
            inner.pole_picked = true;
        }
        self.draw_pole_map();
        self.draw_pole_info();
        self.write_url();
    }

    /// The pole map's accessible name with the selected pole in it.
    pub(super) fn pole_label(&self) {
        let label = {
            let inner = self.inner.borrow();
            match inner.selected {
                Some((i, z)) => pole_map_label(Mode::PAPER[i].0, Some(z)),
                None => pole_map_label("", None),
            }
        };
        let _ = self.pole.set_attribute("aria-label", &label);
    }
}
