//! Building the controls' DOM from [`super::super::state`]'s tables (one
//! slider, text box and message per numeric control, the selects, the mode
//! check boxes and the preset list) and writing the page state back into
//! them. Kept apart from the event handlers so the page contract's ids live
//! in one place.

use super::{esc, hex, App};
use crate::model::mode::Mode;
use crate::page::catalogue::{Affects, ChoiceSpec, Group, NumSpec, Slider, CHOICES, NUMS};
use crate::page::state::PAGE_PRESETS;
use crate::plot::palette::mode_color;
use crate::web::dom::el;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, HtmlInputElement, HtmlSelectElement};

impl App {
    /// Builds the controls into the page's containers (`#g-grid`, ...), the
    /// mode check boxes into `#modes-list` and the presets into `#preset`.
    pub(super) fn build_controls(doc: &Document) -> Result<(), JsValue> {
        for (g, cid, title) in Group::ALL {
            let Some(container) = doc.get_element_by_id(cid) else { continue };
            let mut html = format!("<h3>{title}</h3>");
            for c in CHOICES.iter().filter(|c| c.group == g && c.affects != Affects::View) {
                html.push_str(&choice_html(c));
            }
            for s in NUMS.iter().filter(|s| s.group == g) {
                html.push_str(&control_html(s));
            }
            container.set_inner_html(&html);
        }
        let modes: String = Mode::PAPER
            .iter()
            .enumerate()
            .map(|(i, (n, m))| {
                format!(
                    "<label class=\"mode\"><input type=\"checkbox\" id=\"show-{id}\" data-mode=\"{i}\">\
                     <span class=\"swatch\" style=\"background:{c}\"></span>{n} <small>{parts}</small></label>",
                    id = n.to_ascii_lowercase().replace('_', "-"),
                    c = hex(mode_color(n)),
                    parts = format!("{:?} + {:?} + {:?}", m.sync, m.d_loop, m.q_loop).to_lowercase()
                )
            })
            .collect();
        el(doc, "modes-list")?.set_inner_html(&modes);
        let presets: String = PAGE_PRESETS.iter().map(|(v, l)| format!("<option value=\"{v}\">{l}</option>")).collect();
        el(doc, "preset")?.set_inner_html(&format!("{presets}<option value=\"custom\" disabled>custom</option>"));
        Ok(())
    }

    /// Sets control `id`'s message (empty: none) and its number box's
    /// `aria-invalid`, each only if it changes.
    pub(super) fn show_error(&self, id: &str, msg: &str) {
        if let Some(e) = self.doc.get_element_by_id(&format!("{id}-error")) {
            put_text(&e, msg);
        }
        if let Some(n) = self.input(&format!("{id}-number")) {
            put_attr(&n, "aria-invalid", if msg.is_empty() { "false" } else { "true" });
        }
    }

    /// Writes the state into every control (all, or all but `skip`). Only
    /// what differs from what a control shows is written
    /// ([`crate::page::catalogue::ControlShown`]): a preset that changes a
    /// few parameters rewrites those controls, not the page's sixty (every
    /// write invalidates style, which the next canvas text then recomputes).
    pub(super) fn refresh_controls(&self, skip: Option<&str>) {
        let mut guard = self.inner.borrow_mut();
        let inner = &mut *guard;
        let st = &inner.st;
        let note = crate::page::preset_notes::preset_note(&st.preset);
        if inner.preset_note_shown != Some(note) {
            self.set_html("preset-note", note);
            inner.preset_note_shown = Some(note);
        }
        if inner.units_shown.len() != NUMS.len() {
            // What `build_controls` wrote.
            inner.units_shown = NUMS.iter().map(|s| s.unit).collect();
        }
        for (k, s) in NUMS.iter().enumerate() {
            let shown = s.shown(st);
            if let Some((on, note)) = &shown.switch {
                // A check box: on for any value but 0, a note for a fraction.
                if let Some(cb) = self.input(s.id) {
                    if cb.checked() != *on {
                        cb.set_checked(*on);
                    }
                }
                if let Some(e) = self.doc.get_element_by_id(&format!("{}-note", s.id)) {
                    put_text(&e, note);
                }
                if skip != Some(s.id) {
                    self.show_error(s.id, "");
                }
                continue;
            }
            if inner.units_shown[k] != shown.unit {
                if let Some(u) = self.doc.get_element_by_id(&format!("{}-unit", s.id)) {
                    u.set_inner_html(&format!("({})", shown.unit));
                    inner.units_shown[k] = shown.unit;
                }
            }
            if skip != Some(s.id) {
                if let Some(n) = self.input(&format!("{}-number", s.id)) {
                    put_value(&n, &shown.number);
                }
                self.show_error(s.id, "");
            }
            if let Some(sl) = self.input(s.id) {
                if skip != Some(s.id) || matches!(s.slider, Slider::Log { .. }) {
                    put_value(&sl, &shown.slider);
                }
                put_attr(&sl, "aria-valuetext", &shown.value_text);
            }
        }
        for c in CHOICES {
            if let Some(sel) = self.doc.get_element_by_id(c.id).and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) {
                let v = (c.get)(st);
                if sel.value() != v {
                    sel.set_value(&v);
                }
            }
        }
        for (i, (n, _)) in Mode::PAPER.iter().enumerate() {
            if let Some(cb) = self.input(&format!("show-{}", n.to_ascii_lowercase().replace('_', "-"))) {
                if cb.checked() != st.shown[i] {
                    cb.set_checked(st.shown[i]);
                }
            }
        }
        if let Some(cb) = self.input("full-view") {
            if cb.checked() != st.full_view {
                cb.set_checked(st.full_view);
            }
        }
        if let Some(sel) = self.doc.get_element_by_id("preset").and_then(|e| e.dyn_into::<HtmlSelectElement>().ok()) {
            if sel.value() != st.preset {
                sel.set_value(&st.preset);
            }
        }
        // Only the operating-point quantity in use is shown; Td only with a delay.
        for (id, hide) in [("row-q", st.op_v), ("row-v", !st.op_v)] {
            if let Some(e) = self.doc.get_element_by_id(id) {
                if e.has_attribute("hidden") != hide {
                    let _ = e.toggle_attribute_with_force("hidden", hide);
                }
            }
        }
        let no_delay = st.sc.delay.kind == crate::model::options::DelayKind::None;
        for id in ["td", "td-number"] {
            if let Some(e) = self.input(id) {
                if e.disabled() != no_delay {
                    e.set_disabled(no_delay);
                }
            }
        }
    }

    /// Writes Zg or SCR (the one not typed into: `from`) from the state.
    pub(super) fn refresh_linked(&self, from: &str) {
        let inner = self.inner.borrow();
        for s in NUMS.iter().filter(|s| (s.id == "zg" || s.id == "scr") && s.id != from) {
            let shown = s.shown(&inner.st);
            if let Some(n) = self.input(&format!("{}-number", s.id)) {
                put_value(&n, &shown.number);
            }
            if let Some(sl) = self.input(s.id) {
                put_value(&sl, &shown.slider);
                put_attr(&sl, "aria-valuetext", &shown.value_text);
            }
            self.show_error(s.id, "");
        }
    }
}

fn control_html(s: &NumSpec) -> String {
    if s.is_switch() {
        return switch_html(s);
    }
    let (min, max, step) = s.slider.attrs();
    let unit = if s.unit.is_empty() {
        String::new()
    } else {
        format!(" <span class=\"u\" id=\"{}-unit\">({})</span>", s.id, s.unit)
    };
    format!(
        "<div class=\"ctl\" id=\"row-{id}\"><label for=\"{id}-number\">{label}{unit}</label>\
         <div class=\"slider-row\"><input type=\"range\" id=\"{id}\" min=\"{min}\" max=\"{max}\" step=\"{step}\" \
         aria-label=\"{name} slider\">\
         <input type=\"text\" class=\"num\" id=\"{id}-number\" inputmode=\"decimal\" spellcheck=\"false\" \
         autocomplete=\"off\" aria-describedby=\"{id}-error\"></div>\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\" aria-live=\"polite\"></p></div>",
        id = s.id,
        label = s.label,
        name = esc(s.name),
    )
}

fn choice_html(c: &ChoiceSpec) -> String {
    let opts: String = c.options.iter().map(|(v, l)| format!("<option value=\"{v}\">{l}</option>")).collect();
    format!(
        "<div class=\"ctl choice\" id=\"row-{id}\"><label for=\"{id}\">{label}</label>\
         <select id=\"{id}\">{opts}</select></div>",
        id = c.id,
        label = c.label
    )
}

/// An on/off control ([`crate::page::switch`]): a check box `#{id}` with
/// `role="switch"`, a note `#{id}-note` (a fraction from a file or link)
/// and a message `#{id}-error`.
fn switch_html(s: &NumSpec) -> String {
    format!(
        "<div class=\"ctl switch\" id=\"row-{id}\"><label class=\"switch-label\" for=\"{id}\">\
         <input type=\"checkbox\" id=\"{id}\" role=\"switch\" aria-describedby=\"{id}-note {id}-error\">\
         <span>{label} <small>({name}: on 1, off 0)</small></span></label>\
         <p class=\"note\" id=\"{id}-note\" aria-live=\"polite\"></p>\
         <p class=\"error\" id=\"{id}-error\" role=\"alert\" aria-live=\"polite\"></p></div>",
        id = s.id,
        label = s.label,
        name = esc(s.name),
    )
}

/// Sets `input`'s value to `v` unless it already is: a write costs a style
/// recalculation even when nothing changes.
fn put_value(input: &HtmlInputElement, v: &str) {
    if input.value() != v {
        input.set_value(v);
    }
}

/// Sets `e`'s text to `text` unless it already is.
fn put_text(e: &Element, text: &str) {
    if e.text_content().unwrap_or_default() != text {
        e.set_text_content(Some(text));
    }
}

/// Sets attribute `name` of `e` to `v` unless it already is.
fn put_attr(e: &Element, name: &str, v: &str) {
    if e.get_attribute(name).as_deref() != Some(v) {
        let _ = e.set_attribute(name, v);
    }
}
