//! The lesson player on the page (`?lesson=NAME[&step=K][&present=1]`):
//! the `#lesson` panel, its buttons, keys and menu, applying a step's view
//! state through the page's own query path ([`super::net::from_query`],
//! as at mount), the claim's check by the native core after the step is on
//! screen, the highlight of the element the step points at, and the URL
//! that keeps the step. The decisions are [`crate::page::lesson::Player`]'s;
//! this file only puts them into the DOM.

use super::App;
use crate::page::catalogue::Affects;
use crate::page::lesson::player::IMPORT_OPTION;
use crate::page::lesson::{self, check_step, ClaimCheck, LessonLink, Move, Player};
use crate::web::dom::{el, on, on_event};
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlSelectElement};

/// The CSS class of the element a step points at.
const POINT_CLASS: &str = "lesson-point";

/// The open lesson on the page.
pub(super) struct LessonPage {
    player: Player,
    /// The page's own query right after the step was applied: while the
    /// page's query is still this, the view shows the step's state.
    applied: String,
    /// The current step's claim check (`None`: no claim, or not in yet).
    check: Option<ClaimCheck>,
    /// Bumped on every step change (a pending check for an older step is dropped).
    gen: u64,
    /// The id of the highlighted element.
    pointed: Option<String>,
}

/// The lesson link in `search`, or `None`; a link naming no lesson there
/// is, or a bad step, is a sentence for the URL banner.
pub(super) fn open_from_query(search: &str) -> Option<Result<Player, String>> {
    let link = match LessonLink::from_query(search)? {
        Ok(l) => l,
        Err(e) => return Some(Err(e)),
    };
    let lessons = match lesson::builtin() {
        Ok(l) => l,
        Err(e) => return Some(Err(e.to_string())),
    };
    Some(Player::open(lessons, &link))
}

impl App {
    /// Wires the panel (buttons, menu, keys) and, when the page was opened
    /// on a lesson, shows it. `player` is the lesson the URL opened; its
    /// step's state is already the page's.
    pub(super) fn lesson_wire(app: &Rc<App>, doc: &Document, player: Option<Player>) -> Result<(), JsValue> {
        let menu: HtmlSelectElement = crate::web::dom::by_id(doc, "lesson-menu")?;
        let lessons =
            player.as_ref().map(|p| p.lessons.clone()).unwrap_or_else(|| lesson::builtin().unwrap_or_default());
        menu.set_inner_html(&Player::menu_html(&lessons));
        let a = app.clone();
        on(menu.as_ref(), "change", move || a.on_lesson_menu())?;
        for (id, m) in [("lesson-prev", Move::Prev), ("lesson-next", Move::Next)] {
            let a = app.clone();
            on(el(doc, id)?.as_ref(), "click", move || a.lesson_go(m))?;
        }
        let a = app.clone();
        on(el(doc, "lesson-close")?.as_ref(), "click", move || a.lesson_close())?;
        let a = app.clone();
        on(el(doc, "lesson-import")?.as_ref(), "change", move || a.on_lesson_import())?;
        let a = app.clone();
        on(el(doc, "lesson-share")?.as_ref(), "click", move || a.lesson_share())?;
        let a = app.clone();
        on(el(doc, "lesson-present")?.as_ref(), "click", move || a.lesson_toggle_present())?;
        // "Back to the lesson" is part of the panel's HTML: one handler on the panel.
        let a = app.clone();
        on_event(el(doc, "lesson")?.as_ref(), "click", move |e| {
            let back =
                e.target().and_then(|t| t.dyn_into::<web_sys::Element>().ok()).is_some_and(|t| t.id() == "lesson-back");
            if back {
                a.lesson_apply();
            }
        })?;
        let a = app.clone();
        on_event(doc.as_ref(), "keydown", move |e| a.on_lesson_key(e))?;
        if let Some(p) = player {
            let name = p.current().name.clone();
            menu.set_value(&name);
            let applied = app.page_query();
            app.inner.borrow_mut().lesson = Some(LessonPage { player: p, applied, check: None, gen: 0, pointed: None });
            app.lesson_show();
            app.lesson_check_later();
            app.write_url();
        }
        Ok(())
    }

    /// The page's own query (the "link to this view"), without the lesson.
    fn page_query(&self) -> String {
        let inner = self.inner.borrow();
        if inner.view_network {
            inner.net.to_query()
        } else {
            inner.st.to_query()
        }
    }

    /// The URL's query for the page's query `q`: the lesson link while the
    /// view shows the step's state, else `q` (the view has left the lesson;
    /// the panel then offers "back to the lesson").
    pub(super) fn lesson_url(&self, q: String) -> String {
        let (link, left) = {
            let mut inner = self.inner.borrow_mut();
            let Some(lp) = inner.lesson.as_mut() else { return q };
            let on_state = lp.applied == q;
            let left = lp.player.on_state && !on_state;
            lp.player.on_state = on_state;
            (on_state.then(|| lp.player.link().to_query()), left)
        };
        if left {
            self.lesson_show();
        }
        link.unwrap_or(q)
    }

    fn on_lesson_key(&self, e: web_sys::Event) {
        if self.inner.borrow().lesson.is_none() {
            return;
        }
        // Arrow keys in a slider, a field, a menu or a focused pole map are theirs.
        let in_control = e
            .target()
            .and_then(|t| t.dyn_into::<web_sys::Element>().ok())
            .is_some_and(|t| matches!(t.tag_name().as_str(), "INPUT" | "SELECT" | "TEXTAREA" | "CANVAS"));
        if in_control {
            return;
        }
        let key = js_sys::Reflect::get(&e, &JsValue::from_str("key")).ok().and_then(|k| k.as_string());
        if let Some(m) = key.as_deref().and_then(Move::from_key) {
            e.prevent_default();
            self.lesson_go(m);
        }
    }

    fn on_lesson_menu(&self) {
        let Some(sel) = self.select("lesson-menu") else { return };
        let name = sel.value();
        if name == IMPORT_OPTION {
            // The menu's last entry opens the file chooser; the menu shows the lesson again.
            let current = self.inner.borrow().lesson.as_ref().map(|lp| lp.player.current().name.clone());
            sel.set_value(current.as_deref().unwrap_or(""));
            if let Some(i) = self.input("lesson-import") {
                i.click();
            }
            return;
        }
        if name.is_empty() {
            return;
        }
        let opened = {
            let mut inner = self.inner.borrow_mut();
            match inner.lesson.as_mut() {
                Some(lp) => lp.player.choose(&name),
                None => {
                    let link = LessonLink { name: name.clone(), step: 1, present: false, file: None };
                    match Player::open(lesson::builtin().unwrap_or_default(), &link) {
                        Ok(player) => {
                            inner.lesson =
                                Some(LessonPage { player, applied: String::new(), check: None, gen: 0, pointed: None });
                            true
                        }
                        Err(_) => false,
                    }
                }
            }
        };
        if opened {
            self.lesson_apply();
        }
    }

    /// One step on or back; nothing at either end.
    fn lesson_go(&self, m: Move) {
        let moved = self.inner.borrow_mut().lesson.as_mut().is_some_and(|lp| lp.player.go(m));
        if moved {
            self.set_text("lesson-note", "");
            self.lesson_apply();
        }
    }

    /// Presenter mode on or off (the button); the URL keeps it.
    fn lesson_toggle_present(&self) {
        if let Some(lp) = self.inner.borrow_mut().lesson.as_mut() {
            lp.player.present = !lp.player.present;
        }
        self.lesson_show();
        self.write_url();
    }

    /// Closes the panel; the view stays as it is.
    fn lesson_close(&self) {
        let pointed = self.inner.borrow_mut().lesson.take().and_then(|lp| lp.pointed);
        self.unpoint(pointed.as_deref());
        if let Some(p) = self.doc.get_element_by_id("lesson") {
            let _ = p.toggle_attribute_with_force("hidden", true);
        }
        if let Some(b) = self.doc.body() {
            let _ = b.remove_attribute("data-present");
        }
        if let Some(sel) = self.select("lesson-menu") {
            sel.set_value("");
        }
        self.write_url();
    }

    /// Applies the current step's state through the page's query path (as
    /// a link opening it would), then shows the panel and checks the claim.
    fn lesson_apply(&self) {
        let Some(q) = self.inner.borrow().lesson.as_ref().map(|lp| lp.player.state_query().to_string()) else {
            return;
        };
        let (network_view, st, net_view, errors) = super::net::from_query(&q);
        {
            let mut inner = self.inner.borrow_mut();
            inner.st = st;
            inner.selected = None;
            inner.held_view = None;
            inner.net.view = net_view;
            inner.net.held_view = None;
            inner.net.diagram_key.clear();
            inner.view_network = network_view;
        }
        self.set_text("url-error", &errors.join(" "));
        if let Some(e) = self.doc.get_element_by_id("url-error") {
            let _ = e.toggle_attribute_with_force("hidden", errors.is_empty());
        }
        let applied = self.page_query();
        if let Some(lp) = self.inner.borrow_mut().lesson.as_mut() {
            lp.applied = applied;
            lp.check = None;
            lp.gen += 1;
            lp.player.on_state = true;
        }
        self.refresh_controls(None);
        if !network_view {
            self.recompute(Affects::Model);
            self.schedule_deferred();
        }
        self.set_view(if network_view { "network" } else { "modes" });
        self.lesson_show();
        self.lesson_check_later();
    }

    /// The claim's check in the next task, so the step is on screen first.
    fn lesson_check_later(&self) {
        let Some((gen, step)) =
            self.inner.borrow().lesson.as_ref().map(|lp| (lp.gen, lp.player.current().steps[lp.player.step].clone()))
        else {
            return;
        };
        if step.claim.is_none() {
            return;
        }
        App::later(0, move |app| {
            if app.inner.borrow().lesson.as_ref().is_none_or(|lp| lp.gen != gen) {
                return;
            }
            let check = check_step(&step);
            if let Some(lp) = app.inner.borrow_mut().lesson.as_mut().filter(|lp| lp.gen == gen) {
                lp.check = check;
            }
            app.lesson_show();
        });
    }

    /// Writes the panel: its `data-*` attributes, its HTML, the menu, the
    /// presenter mode and the highlight.
    fn lesson_show(&self) {
        let Some((attrs, html, point, old, present, name)) = self.inner.borrow().lesson.as_ref().map(|lp| {
            let p = &lp.player;
            (
                p.panel_attrs(lp.check.as_ref()),
                p.panel_html(lp.check.as_ref()),
                p.current().steps[p.step].point.clone(),
                lp.pointed.clone(),
                p.present,
                p.current().name.clone(),
            )
        }) else {
            return;
        };
        let Some(panel) = self.doc.get_element_by_id("lesson") else { return };
        for (k, v) in &attrs {
            let _ = panel.set_attribute(k, v);
        }
        let _ = panel.toggle_attribute_with_force("hidden", false);
        self.set_html("lesson-body", &html);
        if let Some(sel) = self.select("lesson-menu") {
            sel.set_value(&name);
        }
        if let Some(b) = self.doc.body() {
            let _ = if present { b.set_attribute("data-present", "1") } else { b.remove_attribute("data-present") };
        }
        if let Some(btn) = self.doc.get_element_by_id("lesson-present") {
            let _ = btn.set_attribute("aria-pressed", if present { "true" } else { "false" });
        }
        if old != point {
            self.unpoint(old.as_deref());
            if let Some(id) = &point {
                if let Some(e) = self.doc.get_element_by_id(id) {
                    let _ = e.class_list().add_1(POINT_CLASS);
                }
            }
            if let Some(lp) = self.inner.borrow_mut().lesson.as_mut() {
                lp.pointed = point;
            }
        }
    }

    fn unpoint(&self, id: Option<&str>) {
        if let Some(e) = id.and_then(|id| self.doc.get_element_by_id(id)) {
            let _ = e.class_list().remove_1(POINT_CLASS);
        }
    }

    fn on_lesson_import(&self) {
        let Some(input) = self.input("lesson-import") else { return };
        let read = crate::web::dom::read_chosen_file(&input, |name, text| {
            if let Some(app) = App::global() {
                app.lesson_import(&name, &text);
            }
        });
        if let Err(msg) = read {
            self.lesson_note(&msg);
        }
        input.set_value("");
    }

    /// Adds a lesson file the user chose, checked as `hvc lessons FILE`
    /// checks it, and opens it at its first step; or says what is wrong
    /// (the lesson, the step and the field, in words).
    pub fn lesson_import(&self, file: &str, text: &str) {
        let res = {
            let mut inner = self.inner.borrow_mut();
            match inner.lesson.as_mut() {
                Some(lp) => lp.player.import(file, text).map(|_| None),
                None => {
                    let builtin = lesson::builtin().unwrap_or_default();
                    let first = builtin.first().map(|l| l.name.clone()).unwrap_or_default();
                    let link = LessonLink { name: first, step: 1, present: false, file: None };
                    match Player::open(builtin, &link) {
                        Ok(mut p) => p.import(file, text).map(|_| Some(p)),
                        Err(e) => return self.lesson_note(&e),
                    }
                }
            }
        };
        match res {
            Ok(opened) => {
                if let Some(player) = opened {
                    self.inner.borrow_mut().lesson =
                        Some(LessonPage { player, applied: String::new(), check: None, gen: 0, pointed: None });
                }
                let lessons =
                    self.inner.borrow().lesson.as_ref().map(|lp| lp.player.lessons.clone()).unwrap_or_default();
                if let Some(sel) = self.select("lesson-menu") {
                    sel.set_inner_html(&Player::menu_html(&lessons));
                }
                self.lesson_apply();
                self.lesson_note(&format!("Imported {file}: every step checked as hvc lessons --check does."));
            }
            Err(e) => self.lesson_note(&format!("The lesson file {file} cannot be used: {e}.")),
        }
    }

    /// A sentence under the lesson's buttons, or in the page's banner when
    /// no lesson is open.
    fn lesson_note(&self, msg: &str) {
        if self.inner.borrow().lesson.is_some() {
            self.set_text("lesson-note", msg);
        } else {
            self.set_text("url-error", msg);
            if let Some(e) = self.doc.get_element_by_id("url-error") {
                let _ = e.toggle_attribute_with_force("hidden", msg.is_empty());
            }
        }
    }

    /// "Share as a link": a link that opens this lesson at this step on
    /// any copy of the page (an imported lesson travels in it), shown and
    /// copied; a lesson too long for a link says so.
    fn lesson_share(&self) {
        let Some(res) = self.inner.borrow().lesson.as_ref().map(|lp| lp.player.share_query()) else { return };
        let q = match res {
            Ok(q) => q,
            Err(msg) => return self.lesson_note(&msg),
        };
        let Some(w) = web_sys::window() else { return };
        // The page's address without its query: a file:// path or a site's URL alike.
        let here = w.location().href().unwrap_or_default();
        let href = format!("{}?{q}", here.split(['?', '#']).next().unwrap_or_default());
        self.set_html(
            "lesson-note",
            &format!(
                "<a id=\"lesson-link\" href=\"{}\">Link to this step</a> ({} characters).",
                super::esc(&href),
                href.len()
            ),
        );
        let clip = js_sys::Reflect::get(&w, &JsValue::from_str("navigator"))
            .and_then(|n| js_sys::Reflect::get(&n, &JsValue::from_str("clipboard")))
            .ok()
            .filter(|c| c.is_object());
        let write = clip.as_ref().and_then(|c| js_sys::Reflect::get(c, &JsValue::from_str("writeText")).ok());
        if let (Some(c), Some(f)) = (clip, write.and_then(|f| f.dyn_into::<js_sys::Function>().ok())) {
            if let Some(p) =
                f.call1(&c, &JsValue::from_str(&href)).ok().and_then(|p| p.dyn_into::<js_sys::Promise>().ok())
            {
                let on_ok: Closure<dyn FnMut(JsValue)> = Closure::once(move |_: JsValue| {
                    if let Some(app) = App::global() {
                        if let Some(n) = app.doc.get_element_by_id("lesson-note") {
                            let _ = n.insert_adjacent_text("beforeend", " Copied.");
                        }
                    }
                });
                let _ = p.then(&on_ok);
                // Runs at most once; the page lives as long as it may.
                on_ok.forget();
            }
        }
    }
}
