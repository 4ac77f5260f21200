//! Building the controls' DOM from [`super::super::state`]'s tables (one
//! slider, text box and message per numeric control, the selects, the mode
//! check boxes and the preset list) and writing the page state back into
//! them. Kept apart from the event handlers so the page contract's ids live
//! in one place.

use super::{esc, hex, App};
use crate::model::mode::Mode;
use crate::page::catalogue::{Affects, ChoiceSpec, ControlShown, Group, NumSpec, Slider, CHOICES, NUMS};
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
    /// `aria-invalid`, each only if it changes. A message makes what the
    /// control shows unknown to [`Self::refresh_controls`] (it looks again).
    pub(super) fn show_error(&self, id: &str, msg: &str) {
        if !msg.is_empty() {
            if let Some(k) = NUMS.iter().position(|s| s.id == id) {
                self.forget_shown(k);
            }
        }
        if let Some(e) = self.doc.get_element_by_id(&format!("{id}-error")) {
            put_text(&e, msg);
        }
        if let Some(n) = self.input(&format!("{id}-number")) {
            put_attr(&n, "aria-invalid", if msg.is_empty() { "false" } else { "true" });
        }
    }

    /// Control `k` ([`NUMS`]) was edited on the page (or its message set):
    /// the next [`Self::refresh_controls`] compares it with the page
    /// instead of with what it last wrote.
    pub(super) fn forget_shown(&self, k: usize) {
        if let Some(c) = self.inner.borrow_mut().controls.get_mut(k) {
            c.shown = None;
        }
    }

    /// Writes the state into every control (all, or all but `skip`). Only
    /// what differs from what a control shows is written
    /// ([`crate::page::catalogue::ControlShown`], against what this last
    /// wrote, or against the page for a control edited since): a preset
    /// that changes a few parameters rewrites those controls, not the
    /// page's sixty (every write invalidates style, which the next canvas
    /// text then recomputes).
    pub(super) fn refresh_controls(&self, skip: Option<&str>) {
        let mut guard = self.inner.borrow_mut();
        let inner = &mut *guard;
        let st = &inner.st;
        let note = crate::page::preset_notes::preset_note(&st.preset);
        if inner.preset_note_shown != Some(note) {
            self.set_html("preset-note", note);
            inner.preset_note_shown = Some(note);
        }
        if inner.controls.len() != NUMS.len() {
            inner.controls = NUMS.iter().map(|s| ControlEls::of(&self.doc, s)).collect();
        }
        for (s, c) in NUMS.iter().zip(inner.controls.iter_mut()) {
            let shown = s.shown(st);
            let skipped = skip == Some(s.id);
            c.write(&shown, skipped, matches!(s.slider, Slider::Log { .. }));
            c.shown = (!skipped).then_some(shown);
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
        for k in (0..NUMS.len()).filter(|&k| NUMS[k].id == "zg" || NUMS[k].id == "scr") {
            self.forget_shown(k);
        }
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

/// One numeric control's elements (looked up once) and what
/// [`App::refresh_controls`] last wrote into them.
pub(super) struct ControlEls {
    /// The slider, or a switch's check box.
    slider: Option<HtmlInputElement>,
    number: Option<HtmlInputElement>,
    error: Option<Element>,
    unit: Option<Element>,
    note: Option<Element>,
    /// The unit HTML in `unit` (the page serialises `&Omega;` as the
    /// character, so it is not read back).
    unit_shown: &'static str,
    /// What was last written (`None`: unknown, compare with the page).
    shown: Option<ControlShown>,
}

impl ControlEls {
    /// Control `s`'s elements as [`App::build_controls`] made them.
    fn of(doc: &Document, s: &NumSpec) -> ControlEls {
        let input = |id: &str| doc.get_element_by_id(id).and_then(|e| e.dyn_into::<HtmlInputElement>().ok());
        ControlEls {
            slider: input(s.id),
            number: input(&format!("{}-number", s.id)),
            error: doc.get_element_by_id(&format!("{}-error", s.id)),
            unit: doc.get_element_by_id(&format!("{}-unit", s.id)),
            note: doc.get_element_by_id(&format!("{}-note", s.id)),
            unit_shown: s.unit,
            shown: None,
        }
    }

    /// Writes `new` where it differs from what the control shows: from
    /// what was last written when known, else from the page. `skipped`:
    /// the control being typed into (its number box and message stay, a
    /// log slider still follows); `log`: the control has a log slider.
    fn write(&mut self, new: &ControlShown, skipped: bool, log: bool) {
        let old = self.shown.as_ref();
        let differs = |f: fn(&ControlShown) -> &str| old.is_none_or(|o| f(o) != f(new));
        if let Some((on, note)) = &new.switch {
            // A check box: on for any value but 0, a note for a fraction.
            if old.is_none_or(|o| o.switch != new.switch) {
                if let Some(cb) = &self.slider {
                    if cb.checked() != *on {
                        cb.set_checked(*on);
                    }
                }
                if let Some(e) = &self.note {
                    put_text(e, note);
                }
            }
        } else {
            if self.unit_shown != new.unit {
                if let Some(u) = &self.unit {
                    u.set_inner_html(&format!("({})", new.unit));
                    self.unit_shown = new.unit;
                }
            }
            if !skipped && differs(|c| &c.number) {
                if let Some(n) = &self.number {
                    put_value(n, &new.number);
                }
            }
            if let Some(sl) = &self.slider {
                if (!skipped || log) && differs(|c| &c.slider) {
                    put_value(sl, &new.slider);
                }
                if differs(|c| &c.value_text) {
                    put_attr(sl, "aria-valuetext", &new.value_text);
                }
            }
        }
        // A message is set only by an edit, which makes `shown` unknown.
        if !skipped && old.is_none() {
            if let Some(e) = &self.error {
                put_text(e, "");
            }
            if let Some(n) = &self.number {
                put_attr(n, "aria-invalid", "false");
            }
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
