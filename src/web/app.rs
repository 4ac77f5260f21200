//! The page's core: the [`App`] (the page's canvases, its [`PageState`] and
//! the per-mode results), mounting it on the page, and the synchronous update
//! cycle run on every `input` (recompute what changed, then redraw the pole
//! map, Bode plot and readouts). The time-domain runs follow in timer slices
//! after it (newest request wins).
//!
//! The rest of `App` lives in the child modules, one responsibility each, so
//! that they share the private state without widening its visibility:
//! [`controls`] builds and refreshes the controls' DOM, [`events`] wires the
//! handlers, [`pole_map`], [`bode`] and [`readouts`] render the synchronous
//! views, [`timedomain`] schedules and draws the time-domain runs, and
//! [`export`] holds the downloads and the scenario import.
//!
//! Each synchronous update writes where its time went on the body:
//! `data-perf-compute` (`now+bode`, `loci` (posting the loci job), `map`
//! (asking for the map and drawing its marker), ms) and `data-perf-draw`
//! (`select`, `pole`, `sens` (the ranking), `info`, `bode`,
//! `readouts`, `snapshot`, `controls` (rewriting the controls after a
//! preset or a choice), ms), beside `data-compute-ms`, `data-draw-ms`
//! and `data-sync-ms`. The canvases are drawn before any text is written
//! (see [`App::update`]).

mod bode;
mod controls;
mod design;
mod events;
mod export;
mod lesson;
mod map_image;
mod net;
mod offload;
mod pole_map;
mod readouts;
mod timedomain;

use super::dom::{by_id, el, performance_now};
use crate::analysis::admittance::{log_grid, AdmittancePoint};
use crate::model::mode::Mode;
use crate::model::params::Params;
use crate::page::catalogue::Affects;
#[cfg(doc)]
use crate::page::catalogue::NUMS;
use crate::page::compute::{admittance, locus, now, Locus, Now, Recent};
use crate::page::html::{esc, fmt_num, hex};
use crate::page::readouts::say_once;
use crate::page::run::TdResult;
use crate::page::snapshot::{ModeResults, ModesDrawn, PageSnapshot};
use crate::page::state::{PageState, LOCUS_POINTS};
use crate::plot::pole_map::PlotFrame;
use crate::web::jobs::Offload;
use num_complex::Complex64;
use std::cell::RefCell;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, HtmlCanvasElement, HtmlInputElement, HtmlSelectElement};

/// Frequencies of the Bode plot: 300 log-spaced, 1 Hz to 5 kHz (dq frame).
const BODE_POINTS: usize = 300;

/// How many (mode, parameters) readings and admittance curves the page
/// keeps: the four modes of the last few states (about 100 KB each, the
/// page's wasm memory 1.5-2 MB larger once full).
const RECENT_RESULTS: usize = 16;

/// One mode's reading and admittance curve (with `Zbase`, ohm) at one set
/// of parameters; the errors are sentences.
type Reading = (Result<Now, String>, Result<(Vec<AdmittancePoint>, f64), String>);

/// Per-mode results.
#[derive(Default)]
struct Slot {
    /// `model_key` the locus was computed for.
    key: String,
    locus: Option<Rc<Locus>>,
    /// The worker job the locus came from (0: computed on the page).
    locus_job: f64,
    now: Option<Result<Now, String>>,
    bode: Option<Result<(Vec<AdmittancePoint>, f64), String>>,
    td: Option<Result<TdResult, String>>,
}

struct Inner {
    st: PageState,
    slots: [Slot; 4],
    /// Selected pole: mode index and eigenvalue (1/s).
    selected: Option<(usize, Complex64)>,
    /// The user clicked the selected pole (it stays on its mode as the
    /// model changes); otherwise the selection follows the deciding pole.
    pole_picked: bool,
    frame: Option<PlotFrame>,
    /// The pole map's view while it follows the poles (kept while they fit).
    held_view: Option<crate::plot::pole_map::PoleMapRanges>,
    /// What the plots on screen were drawn from (the `data-*` snapshot's).
    drawn: ModesDrawn,
    /// Bumped whenever a locus is recomputed (the pole map's background).
    loci_gen: u64,
    /// What the cached background shows.
    bg_key: String,
    /// What the Bode plot's cached frame shows.
    bode_frame_key: String,
    /// Last participation chart drawn (skip identical redraws).
    pf_key: String,
    defer_gen: u64,
    /// The worker and its jobs.
    off: Offload,
    freqs: Vec<f64>,
    /// The network view, and whether it is the one shown.
    net: net::NetPage,
    view_network: bool,
    /// The design aids (ranked parameters, stability map, robust range).
    design: design::DesignView,
    /// The open lesson (`?lesson=NAME`), if any.
    lesson: Option<lesson::LessonPage>,
    /// The numeric controls' elements and what was last written into
    /// them (by [`NUMS`] index; empty until the first refresh), and the
    /// preset note shown: written only when they change.
    controls: Vec<controls::ControlEls>,
    preset_note_shown: Option<&'static str>,
    /// The last readings and admittance curves, by the parameters they are
    /// of ([`RECENT_RESULTS`] of them).
    recent: Recent<Reading>,
    /// What [`App::put_html`] last wrote, by element id.
    html_shown: std::collections::HashMap<&'static str, String>,
}

impl Inner {
    /// `e`, a failure of mode `i` in a plot, or a pointer to the readouts
    /// when it is the failure they already give (no operating point), so the
    /// page says it in one place.
    fn seen_in_readouts(&self, i: usize, e: &str) -> String {
        match &self.slots[i].now {
            Some(Err(op)) if op == e => "no operating point here (the readouts say why)".into(),
            _ => e.to_string(),
        }
    }
}

/// What each canvas of a synchronous redraw took, ms.
#[derive(Clone, Copy)]
struct CanvasTimes {
    /// Keeping the selected pole on its mode.
    select: f64,
    pole: f64,
    /// The participation bars (part of the pole reading, `info`).
    bars: f64,
    bode: f64,
}

pub struct App {
    doc: Document,
    pole: HtmlCanvasElement,
    bode: HtmlCanvasElement,
    td: HtmlCanvasElement,
    pf: HtmlCanvasElement,
    /// Off-screen canvas holding the pole map's background (axes, loci).
    pole_bg: HtmlCanvasElement,
    /// Off-screen canvas holding the Bode plot's frame (axes, grid, ticks).
    bode_frame: HtmlCanvasElement,
    inner: RefCell<Inner>,
}

thread_local! {
    /// The page's one app, for timer and file-reader callbacks.
    static APP: RefCell<Option<Rc<App>>> = const { RefCell::new(None) };
}

impl App {
    /// The mounted app, if any.
    fn global() -> Option<Rc<App>> {
        APP.with(|a| a.borrow().clone())
    }

    /// `f` with the app, in a task of its own as soon as possible
    /// ([`crate::web::dom::next_task`]: no 4 ms timer clamp).
    fn next_task(f: impl FnOnce(&App) + 'static) {
        crate::web::dom::next_task(move || {
            if let Some(app) = App::global() {
                f(&app);
            }
        });
    }

    /// Runs `f` on the mounted app after `ms` (on a later task; nothing if
    /// the app is gone by then).
    fn later(ms: i32, f: impl FnOnce(&App) + 'static) {
        crate::web::dom::set_timeout(ms, move || {
            if let Some(app) = App::global() {
                f(&app);
            }
        });
    }

    /// Builds the controls into the page's containers, attaches every event
    /// handler, restores the state from the URL and draws.
    pub fn mount(doc: &Document) -> Result<(), JsValue> {
        // Controls from the tables.
        Self::build_controls(doc)?;
        // Each select and text box its own form, for the browser's autofill.
        if let Some(root) = doc.document_element() {
            crate::web::forms::own_forms(doc, &root)?;
        }
        crate::web::forms::keep_forms_unsent(doc)?;

        let mut search = web_sys::window().and_then(|w| w.location().search().ok()).unwrap_or_default();
        // A lesson link opens its step's state, read as a link to it would be.
        let mut lesson_errors = Vec::new();
        let player = match lesson::open_from_query(&search) {
            Some(Ok(p)) => {
                search = p.state_query().to_string();
                Some(p)
            }
            Some(Err(e)) => {
                lesson_errors.push(e);
                None
            }
            None => None,
        };
        let (network_view, st, net_view, mut url_errors) = net::from_query(&search);
        url_errors.extend(lesson_errors);
        let app = Rc::new(App {
            doc: doc.clone(),
            pole: by_id(doc, "pole-map")?,
            bode: by_id(doc, "bode")?,
            td: by_id(doc, "waveforms")?,
            pf: by_id(doc, "pf-chart")?,
            pole_bg: doc.create_element("canvas")?.dyn_into()?,
            bode_frame: doc.create_element("canvas")?.dyn_into()?,
            inner: RefCell::new(Inner {
                st,
                slots: Default::default(),
                selected: None,
                pole_picked: false,
                frame: None,
                held_view: None,
                drawn: ModesDrawn::default(),
                loci_gen: 0,
                bg_key: String::new(),
                bode_frame_key: String::new(),
                pf_key: String::new(),
                defer_gen: 0,
                off: Offload::default(),
                freqs: log_grid(1.0, 5000.0, BODE_POINTS).unwrap_or_default(),
                net: net::NetPage { view: net_view, ..Default::default() },
                view_network: false,
                design: Default::default(),
                lesson: None,
                controls: Vec::new(),
                preset_note_shown: None,
                html_shown: Default::default(),
                recent: Recent::new(RECENT_RESULTS),
            }),
        });
        APP.with(|a| *a.borrow_mut() = Some(app.clone()));
        if !network_view {
            let (view, errors) = crate::page::view_url::ViewSettings::from_query(&search);
            url_errors.extend(errors);
            app.apply_view_settings(&view);
        }
        let url_error = el(doc, "url-error")?;
        url_error.set_text_content(Some(&url_errors.join(" ")));
        url_error.toggle_attribute_with_force("hidden", url_errors.is_empty())?;

        Self::wire(&app, doc)?;
        Self::net_wire(&app, doc)?;
        Self::design_wire(&app, doc)?;
        Self::td_view_wire(&app, doc)?;

        app.refresh_controls(None);
        // The first loci here, so the first complete draw has them; every
        // later one comes from the worker.
        app.recompute_with(Affects::Model, true);
        let _ = app.pole.set_attribute("data-loci-state", "done");
        app.start_worker();
        app.schedule_deferred();
        if network_view {
            app.set_view("network");
        }
        Self::lesson_wire(&app, doc, player)?;
        if let Some(body) = doc.body() {
            body.set_attribute("data-ready", "true")?;
            body.set_attribute("data-ready-at", &format!("{:.1}", performance_now()))?;
        }
        Ok(())
    }

    fn input(&self, id: &str) -> Option<HtmlInputElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    fn select(&self, id: &str) -> Option<HtmlSelectElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    fn canvas(&self, id: &str) -> Option<HtmlCanvasElement> {
        self.doc.get_element_by_id(id).and_then(|e| e.dyn_into().ok())
    }

    /// Sets `#id`'s text, unless it is that text already (a write
    /// invalidates style even when nothing changes).
    fn set_text(&self, id: &str, text: &str) {
        if let Some(e) = self.doc.get_element_by_id(id) {
            if e.child_element_count() > 0 || e.text_content().unwrap_or_default() != text {
                e.set_text_content(Some(text));
            }
        }
    }

    fn set_html(&self, id: &str, html: &str) {
        if let Some(e) = self.doc.get_element_by_id(id) {
            e.set_inner_html(html);
        }
    }

    /// [`Self::set_html`] unless `html` is what this function last wrote
    /// there: for the elements only the page writes (the readouts, the
    /// pole reading), which a redraw often leaves as they were.
    fn put_html(&self, id: &'static str, html: String) {
        let mut inner = self.inner.borrow_mut();
        if inner.html_shown.get(id) == Some(&html) {
            return;
        }
        self.set_html(id, &html);
        inner.html_shown.insert(id, html);
    }

    /// Recomputes what `affects` invalidates for every shown mode, then
    /// redraws the synchronous plots and readouts; new loci are asked of the
    /// worker (the old ones stay drawn until they arrive).
    fn recompute(&self, affects: Affects) {
        self.recompute_with(affects, false)
    }

    /// [`Self::recompute`], with the loci computed here when `sync_loci`.
    fn recompute_with(&self, affects: Affects, sync_loci: bool) {
        self.update(affects, sync_loci, false)
    }

    /// [`Self::recompute`] after the state was replaced (a preset, a
    /// choice): every control is refreshed too
    /// ([`Self::refresh_controls`], timed as `controls` in the split).
    fn recompute_and_refresh(&self, affects: Affects) {
        self.update(affects, false, true)
    }

    /// The synchronous update: recompute, the canvases, the jobs, then the
    /// text. The canvases are drawn before any element of the page is
    /// rewritten: canvas text brings the page's style up to date first
    /// (`fillText`, `font`), so text written before them would have its
    /// style recalculated inside this handler and again for the frame.
    fn update(&self, affects: Affects, sync_loci: bool, controls: bool) {
        self.hold_helpers();
        let t0 = performance_now();
        if matches!(affects, Affects::Zg | Affects::Model) {
            let mut inner = self.inner.borrow_mut();
            let inner = &mut *inner;
            let key = inner.st.model_key();
            let shown = inner.st.shown;
            for (i, (_, mode)) in Mode::PAPER.iter().enumerate() {
                let slot = &mut inner.slots[i];
                if !shown[i] {
                    continue;
                }
                let params = Params::from_scenario(&inner.st.scenario(*mode)).map_err(|e| e.to_string());
                if slot.key != key && (sync_loci || params.is_err()) {
                    slot.locus = params
                        .as_ref()
                        .ok()
                        .map(|p| Rc::new(locus(p, inner.st.sweep.0, inner.st.sweep.1, LOCUS_POINTS)));
                    slot.key = key.clone();
                    inner.loci_gen += 1;
                }
                // By the parameters, all the reading and the curve are of
                // (`Debug` writes every number exactly).
                let freqs = &inner.freqs;
                let (n, b) = match &params {
                    Ok(p) => inner.recent.get_or_make(&format!("{p:?}"), || (now(p), admittance(p, freqs))),
                    Err(e) => (Err(e.clone()), Err(e.clone())),
                };
                slot.now = Some(n);
                slot.bode = Some(b);
            }
        }
        let tc = performance_now();
        let drawn = (affects != Affects::TimeDomain).then(|| self.draw_canvases());
        let tj = performance_now();
        if affects == Affects::Model && !sync_loci {
            self.request_loci();
        }
        let tl = performance_now();
        if matches!(affects, Affects::Zg | Affects::Model) {
            self.request_map();
        }
        let t1 = performance_now();
        if controls {
            self.refresh_controls(None);
        }
        let tctl = performance_now();
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute(
                "data-perf-compute",
                &format!("now+bode {:.2} loci {:.2} map {:.2}", tc - t0, tl - tj, t1 - tl),
            );
        }
        if let Some(times) = drawn {
            self.write_texts(times, tctl - t1);
        }
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-compute-ms", &format!("{:.3}", (tc - t0) + (t1 - tj)));
        }
        let ms = performance_now() - t0;
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute("data-sync-ms", &format!("{ms:.3}"));
        }
        // The jobs this input asked for, one message per worker, before
        // the handler returns (its time includes them).
        offload::flush_posts();
    }

    fn redraw_all(&self) {
        self.redraw_sync();
        self.draw_td();
    }

    /// Redraws the synchronous plots and rewrites the text beside them.
    fn redraw_sync(&self) {
        let times = self.draw_canvases();
        self.write_texts(times, 0.0);
    }

    /// The canvases of [`Self::redraw_sync`] (after the selection follows
    /// the poles): the pole map, the selected pole's participation bars
    /// and the Bode plot; what each took.
    fn draw_canvases(&self) -> CanvasTimes {
        let t0 = performance_now();
        self.keep_selection();
        let ts = performance_now();
        self.paint_pole_map();
        let tp = performance_now();
        self.draw_pole_bars();
        let tb = performance_now();
        self.draw_bode();
        let t1 = performance_now();
        CanvasTimes { select: ts - t0, pole: tp - ts, bars: tb - tp, bode: t1 - tb }
    }

    /// The text of [`Self::redraw_sync`]: the ranking, the pole reading,
    /// the readouts and the `data-*` snapshot, then where the time went
    /// (`data-draw-ms`, `data-perf-draw`; `controls`: the refresh of the
    /// controls done before, ms).
    fn write_texts(&self, c: CanvasTimes, controls: f64) {
        let t0 = performance_now();
        self.draw_pole_sens();
        let tsens = performance_now();
        self.write_pole_reading();
        let ti = performance_now();
        self.write_readouts();
        let tr = performance_now();
        self.inner.borrow_mut().drawn.pole_draws += 1;
        self.write_snapshot();
        let tsnap = performance_now();
        let (sens, info, readouts) = (tsens - t0, c.bars + (ti - tsens), tr - ti);
        if let Some(body) = self.doc.body() {
            let _ = body.set_attribute(
                "data-draw-ms",
                &format!(
                    "pole {:.2} pf {:.2} bode {:.2} readouts {:.2}",
                    c.select + c.pole,
                    sens + info,
                    c.bode,
                    readouts
                ),
            );
            let _ = body.set_attribute(
                "data-perf-draw",
                &format!(
                    "select {:.2} pole {:.2} sens {sens:.2} info {info:.2} bode {:.2} readouts {readouts:.2} snapshot {:.2} \
                     controls {controls:.2}",
                    c.select,
                    c.pole,
                    c.bode,
                    tsnap - tr
                ),
            );
        }
    }

    /// Writes the view's `data-*` attributes from one snapshot.
    fn write_snapshot(&self) {
        let snap = {
            let inner = self.inner.borrow();
            let results = std::array::from_fn(|i| {
                let s = &inner.slots[i];
                ModeResults { now: s.now.as_ref(), locus: s.locus.as_deref() }
            });
            PageSnapshot::of(&inner.st, &results, inner.selected, &inner.drawn)
        };
        for (id, name, value) in &snap.attrs {
            if let Some(e) = self.doc.get_element_by_id(id) {
                if e.get_attribute(name).as_deref() != Some(value.as_str()) {
                    let _ = e.set_attribute(name, value);
                }
            }
        }
    }
}

fn js_text(e: &JsValue) -> String {
    e.as_string().unwrap_or_else(|| format!("{e:?}"))
}
