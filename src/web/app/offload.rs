//! The page's side of the Web Worker: creating it, handing it jobs, and
//! taking its results only when they are still what the page shows.
//!
//! **Creating it, in both builds.** The worker runs the page's own wasm
//! module: the page posts `wasm_bindgen::module()` (the compiled
//! `WebAssembly.Module`, nothing is fetched or compiled again) and the worker
//! instantiates it with the wasm-bindgen glue. The worker is a classic
//! worker made from a Blob URL (module workers from `blob:` are refused on
//! `file://` pages): its script is the glue with its `export`s turned into
//! plain declarations, followed by [`BOOTSTRAP`]. The glue's text comes from
//! the page: the single file (`site/hvc-explorer.html`) has it inline in its
//! `<script type="module" data-hvc-glue>`, between markers `scripts/site.mjs`
//! writes, so nothing is fetched; `dist/` has it as the file its
//! `<link rel="modulepreload">` names, fetched once from the same origin.
//! If no worker can be made (a CSP without `worker-src blob:`, an old
//! browser), the same jobs run on the page in timer slices ([`Backend::Inline`]).
//!
//! **Staleness.** Every job has an id (increasing) and the key of the state
//! it is for (`PageState::model_key` for loci; the whole scenario and the
//! shown modes for runs). Posting a job of a kind makes it the page's
//! current one and supersedes the older ones (the worker drops them at its
//! next slice boundary and says `cancelled`). A result is used only if its id
//! is the current job's and its key is the key of the page's state *now*;
//! anything else is counted in `data-stale-dropped` and never drawn.
//!
//! **Progress.** A loci job still running after [`PROGRESS_AFTER_MS`] shows
//! `#loci-status` with a progress bar (modes done of shown); the time-domain
//! runs report in `#td-status`/`#td-progress` as before.

use super::{fmt_num, App};
use crate::model::mode::Mode;
use crate::web::dom::{performance_now, set_timeout};
use crate::web::jobs::{decode_locus, decode_td, get_f64, get_str, result_data, Job, Spec};
use std::collections::BTreeMap;
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Blob, BlobPropertyBag, Url, Worker};

/// A loci job still running after this long shows its progress, ms.
const PROGRESS_AFTER_MS: i32 = 200;

/// Runs after the glue in the worker: the first message brings the module.
const BOOTSTRAP: &str = r#"
self.onmessage = (e) => {
  self.onmessage = null;
  try {
    initSync({ module: e.data.module });
    hvc_worker_main();
  } catch (err) {
    self.postMessage({ type: 'failed', error: String((err && err.message) || err) });
  }
};
"#;

const GLUE_BEGIN: &str = "//@hvc-glue-begin\n";
const GLUE_END: &str = "//@hvc-glue-end";

/// Where the jobs run.
pub(super) enum Backend {
    /// The worker is being made (the glue is being fetched, or it has not
    /// said `ready` yet); jobs wait and the newest of each kind is posted
    /// when it is ready.
    Starting(Option<Worker>),
    Worker(Worker),
    /// On the page, in timer slices (no worker could be made: why).
    Inline(String),
}

/// The page's newest job of one kind and how far it got.
pub(super) struct Current {
    pub job: Job,
    pub posted_at: f64,
    pub got: usize,
    pub done: bool,
}

pub(super) struct Offload {
    pub backend: Backend,
    next_id: f64,
    /// The page's current job of each kind (`loci`, `td`, ...).
    pub current: BTreeMap<String, Current>,
    /// Jobs waiting to run on the page ([`Backend::Inline`]).
    inline: Vec<Job>,
    inline_scheduled: bool,
    pub stale_dropped: u64,
    pub cancelled: u64,
    pub results: u64,
}

impl Default for Offload {
    fn default() -> Self {
        Offload {
            backend: Backend::Starting(None),
            next_id: 1.0,
            current: BTreeMap::new(),
            inline: Vec::new(),
            inline_scheduled: false,
            stale_dropped: 0,
            cancelled: 0,
            results: 0,
        }
    }
}

/// The glue as a classic script: `export` keywords dropped, `import.meta`
/// replaced (it is only used to find the `.wasm` when none is given).
fn classic_glue(text: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len() + BOOTSTRAP.len());
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("export {") || t.starts_with("export default") {
            continue;
        }
        let line = line.strip_prefix("export ").unwrap_or(line);
        out.push_str(&line.replace("import.meta.url", "self.location.href"));
        out.push('\n');
    }
    if out.contains("import.meta") || out.lines().any(|l| l.starts_with("import ") || l.starts_with("export ")) {
        return Err("the wasm-bindgen glue has imports or exports this page cannot turn into a worker".into());
    }
    if !out.contains("function initSync") || !out.contains("function hvc_worker_main") {
        return Err("the wasm-bindgen glue has no initSync or hvc_worker_main".into());
    }
    out.push_str(BOOTSTRAP);
    Ok(out)
}

impl App {
    /// Starts making the worker (see the module docs for where the glue
    /// comes from); jobs posted meanwhile wait for it.
    pub(super) fn start_worker(&self) {
        let inline_glue =
            self.doc.query_selector("script[data-hvc-glue]").ok().flatten().and_then(|s| s.text_content()).and_then(
                |t| {
                    let a = t.find(GLUE_BEGIN)? + GLUE_BEGIN.len();
                    let b = a + t[a..].find(GLUE_END)?;
                    Some(t[a..b].to_string())
                },
            );
        if let Some(glue) = inline_glue {
            return self.spawn_worker(&glue);
        }
        let href = self
            .doc
            .query_selector("link[rel=modulepreload][href$='.js']")
            .ok()
            .flatten()
            .and_then(|l| l.get_attribute("href"));
        let (Some(href), Some(w)) = (href, web_sys::window()) else {
            return self.worker_failed("the page names no wasm-bindgen glue to start a worker from");
        };
        let on_fail = || {
            Closure::<dyn FnMut(JsValue)>::new(|e: JsValue| {
                if let Some(app) = App::global() {
                    app.worker_failed(&format!("the wasm-bindgen glue could not be loaded: {}", super::js_text(&e)));
                }
            })
        };
        let on_text = Closure::<dyn FnMut(JsValue)>::new(|text: JsValue| {
            if let Some(app) = App::global() {
                match text.as_string() {
                    Some(t) => app.spawn_worker(&t),
                    None => app.worker_failed("the wasm-bindgen glue could not be read"),
                }
            }
        });
        let fail_text = on_fail();
        let on_resp = Closure::<dyn FnMut(JsValue)>::new(move |resp: JsValue| {
            let text = js_sys::Reflect::get(&resp, &"text".into())
                .ok()
                .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
                .and_then(|f| f.call0(&resp).ok())
                .and_then(|p| p.dyn_into::<js_sys::Promise>().ok());
            match text {
                Some(p) => {
                    let _ = p.then2(&on_text, &fail_text);
                }
                None => {
                    if let Some(app) = App::global() {
                        app.worker_failed("the wasm-bindgen glue could not be read");
                    }
                }
            }
        });
        let fail_fetch = on_fail();
        let _ = w.fetch_with_str(&href).then2(&on_resp, &fail_fetch);
        on_resp.forget();
        fail_fetch.forget();
    }

    fn spawn_worker(&self, glue: &str) {
        let made = classic_glue(glue).map_err(JsValue::from).and_then(|src| {
            let opts = BlobPropertyBag::new();
            opts.set_type("text/javascript");
            let blob = Blob::new_with_str_sequence_and_options(&js_sys::Array::of1(&JsValue::from_str(&src)), &opts)?;
            let url = Url::create_object_url_with_blob(&blob)?;
            let w = Worker::new(&url);
            // The worker has read its script once it answers (or fails).
            set_timeout(10_000, move || {
                let _ = Url::revoke_object_url(&url);
            });
            let w = w?;
            let on_msg = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(|e: web_sys::MessageEvent| {
                if let Some(app) = App::global() {
                    app.on_job_message(e.data());
                }
            });
            w.set_onmessage(Some(on_msg.as_ref().unchecked_ref()));
            on_msg.forget();
            let on_err = Closure::<dyn FnMut(JsValue)>::new(|e: JsValue| {
                if let Some(app) = App::global() {
                    let msg = get_str(&e, "message");
                    app.worker_failed(&format!("the worker stopped: {}", if msg.is_empty() { "error" } else { &msg }));
                }
            });
            w.set_onerror(Some(on_err.as_ref().unchecked_ref()));
            on_err.forget();
            let init = js_sys::Object::new();
            js_sys::Reflect::set(&init, &"module".into(), &wasm_bindgen::module())?;
            w.post_message(&init)?;
            Ok(w)
        });
        match made {
            Ok(w) => {
                self.inner.borrow_mut().off.backend = Backend::Starting(Some(w));
                self.set_worker_attr("starting");
            }
            Err(e) => {
                let msg = get_str(&e, "message");
                self.worker_failed(&format!("no worker: {}", if msg.is_empty() { super::js_text(&e) } else { msg }))
            }
        }
    }

    /// No worker: run the jobs here, in timer slices.
    fn worker_failed(&self, why: &str) {
        let pending: Vec<Job> = {
            let mut inner = self.inner.borrow_mut();
            let off = &mut inner.off;
            if let Backend::Worker(w) | Backend::Starting(Some(w)) = &off.backend {
                w.terminate();
            }
            off.backend = Backend::Inline(why.to_string());
            off.current.values().filter(|c| !c.done).map(|c| c.job.clone()).collect()
        };
        web_sys::console::warn_1(&format!("HVC explorer: {why}; computing on the page instead.").into());
        self.set_worker_attr("inline");
        if let (Some(b), Backend::Inline(why)) = (self.doc.body(), &self.inner.borrow().off.backend) {
            let _ = b.set_attribute("data-worker-why", why);
        }
        for job in pending {
            self.submit(job);
        }
    }

    fn set_worker_attr(&self, state: &str) {
        if let Some(b) = self.doc.body() {
            let _ = b.set_attribute("data-worker", state);
        }
    }

    /// Test hook: `<body data-test-worker-delay="MS">` makes every slice of
    /// every job take at least that long (a slow worker).
    fn test_delay(&self) -> f64 {
        self.doc
            .body()
            .and_then(|b| b.get_attribute("data-test-worker-delay"))
            .and_then(|v| v.parse().ok())
            .unwrap_or(0.0)
    }

    /// A new job of `kind` for `modes` (index, scenario JSON), the page's
    /// current one from now on.
    pub(super) fn post_job(&self, kind: &str, key: String, spec: Spec, modes: Vec<(usize, String)>) -> f64 {
        let id = {
            let mut inner = self.inner.borrow_mut();
            let id = inner.off.next_id;
            inner.off.next_id += 1.0;
            id
        };
        let job = Job { kind: kind.into(), id, key, spec, modes, delay_ms: self.test_delay(), next: 0 };
        let cur = Current { job: job.clone(), posted_at: performance_now(), got: 0, done: false };
        self.inner.borrow_mut().off.current.insert(kind.to_string(), cur);
        self.submit(job);
        id
    }

    /// Tells the worker the current job of `kind` is no longer wanted.
    pub(super) fn cancel_job(&self, kind: &str) {
        let mut inner = self.inner.borrow_mut();
        let off = &mut inner.off;
        let Some(cur) = off.current.remove(kind) else { return };
        if cur.done {
            return;
        }
        match &off.backend {
            Backend::Worker(w) => {
                let _ = w.post_message(&crate::web::jobs::message("cancel", kind, cur.job.id, "").into());
            }
            Backend::Inline(_) => off.inline.retain(|j| j.kind != kind),
            Backend::Starting(_) => {}
        }
    }

    fn submit(&self, job: Job) {
        let mut inner = self.inner.borrow_mut();
        let off = &mut inner.off;
        match &off.backend {
            Backend::Worker(w) => {
                let _ = w.post_message(&job.to_js());
            }
            // Posted when the worker is ready (the newest of each kind).
            Backend::Starting(_) => {}
            Backend::Inline(_) => {
                off.inline.retain(|j| j.kind != job.kind);
                off.inline.push(job);
                if !std::mem::replace(&mut off.inline_scheduled, true) {
                    drop(inner);
                    set_timeout(0, || {
                        if let Some(app) = App::global() {
                            app.inline_slice();
                        }
                    });
                }
            }
        }
    }

    /// One slice of the most urgent job, on the page.
    fn inline_slice(&self) {
        let job = {
            let mut inner = self.inner.borrow_mut();
            inner.off.inline_scheduled = false;
            let q = &mut inner.off.inline;
            let best = (0..q.len()).min_by_key(|&i| crate::web::jobs::rank(&q[i].kind));
            best.map(|i| q.remove(i))
        };
        let Some(mut job) = job else { return };
        let msg = job.step(performance_now).map(|m| m.0);
        let done = job.finished().then(|| crate::web::jobs::message("done", &job.kind, job.id, &job.key));
        if !job.finished() {
            self.inner.borrow_mut().off.inline.insert(0, job);
        }
        if let Some(m) = msg {
            self.on_job_message(m);
        }
        if let Some(d) = done {
            self.on_job_message(d.into());
        }
        let more = {
            let mut inner = self.inner.borrow_mut();
            let more = !inner.off.inline.is_empty() && !inner.off.inline_scheduled;
            if more {
                inner.off.inline_scheduled = true;
            }
            more
        };
        if more {
            set_timeout(0, || {
                if let Some(app) = App::global() {
                    app.inline_slice();
                }
            });
        }
    }

    /// The key the page's state has now for `kind`.
    pub(super) fn key_now(&self, kind: &str) -> String {
        let inner = self.inner.borrow();
        match kind {
            "loci" => inner.st.model_key(),
            "td" => td_key(&inner.st),
            _ => self.other_key_now(&inner, kind),
        }
    }

    /// A message from the worker (or from an inline slice).
    fn on_job_message(&self, msg: JsValue) {
        let ty = get_str(&msg, "type");
        let kind = get_str(&msg, "kind");
        let id = get_f64(&msg, "id");
        let mem = get_f64(&msg, "memory");
        if mem.is_finite() {
            if let Some(b) = self.doc.body() {
                let _ = b.set_attribute("data-worker-memory", &mem.to_string());
            }
        }
        match ty.as_str() {
            "ready" => {
                let jobs: Vec<Job> = {
                    let mut inner = self.inner.borrow_mut();
                    let off = &mut inner.off;
                    if let Backend::Starting(Some(w)) = &off.backend {
                        off.backend = Backend::Worker(w.clone());
                    }
                    off.current.values().filter(|c| !c.done).map(|c| c.job.clone()).collect()
                };
                self.set_worker_attr("ready");
                for j in jobs {
                    self.submit(j);
                }
            }
            "failed" => self.worker_failed(&format!("the worker could not start: {}", get_str(&msg, "error"))),
            "cancelled" => {
                self.inner.borrow_mut().off.cancelled += 1;
                self.write_job_stats();
            }
            "result" | "done" => {
                let fresh = {
                    let inner = self.inner.borrow();
                    inner.off.current.get(&kind).is_some_and(|c| c.job.id == id && !c.done)
                } && get_str(&msg, "key") == self.key_now(&kind);
                if !fresh {
                    if ty == "result" {
                        self.inner.borrow_mut().off.stale_dropped += 1;
                        self.write_job_stats();
                    }
                    return;
                }
                if ty == "result" {
                    self.take_result(&kind, &msg);
                } else {
                    self.job_done(&kind);
                }
            }
            "error" => web_sys::console::warn_1(&format!("HVC explorer worker: {}", get_str(&msg, "error")).into()),
            _ => {}
        }
    }

    fn write_job_stats(&self) {
        let inner = self.inner.borrow();
        if let Some(b) = self.doc.body() {
            let _ = b.set_attribute("data-stale-dropped", &inner.off.stale_dropped.to_string());
            let _ = b.set_attribute("data-jobs-cancelled", &inner.off.cancelled.to_string());
            let _ = b.set_attribute("data-job-results", &inner.off.results.to_string());
        }
    }

    /// A fresh result: into its mode's slot, then redraw what shows it.
    fn take_result(&self, kind: &str, msg: &JsValue) {
        if let Some(c) = self.inner.borrow_mut().off.current.get_mut(kind) {
            c.got += 1;
        }
        if kind != "loci" && kind != "td" {
            self.inner.borrow_mut().off.results += 1;
            self.write_job_stats();
            return self.other_result(kind, msg);
        }
        let i = get_f64(msg, "mode") as usize;
        if i >= Mode::PAPER.len() {
            return;
        }
        let data = result_data(msg);
        let meta = get_str(msg, "meta");
        let (k, n) = (get_f64(msg, "k"), get_f64(msg, "n"));
        {
            let mut inner = self.inner.borrow_mut();
            inner.off.results += 1;
            let key = get_str(msg, "key");
            match kind {
                "loci" => {
                    let slot = &mut inner.slots[i];
                    slot.locus = decode_locus(&data, &meta).ok().map(Rc::new);
                    slot.key = key;
                    slot.locus_job = get_f64(msg, "id");
                    inner.loci_gen += 1;
                }
                _ => inner.slots[i].td = Some(decode_td(&data, &meta)),
            }
        }
        self.write_job_stats();
        match kind {
            "loci" => {
                // Which job each mode's locus on screen came from (the tests
                // watch this: a stale job's never shows up).
                let jobs: Vec<String> = {
                    let inner = self.inner.borrow();
                    Mode::PAPER
                        .iter()
                        .enumerate()
                        .map(|(i, m)| format!("{}:{}", m.0, inner.slots[i].locus_job))
                        .collect()
                };
                let _ = self.pole.set_attribute("data-loci-jobs", &jobs.join(","));
                self.set_loci_progress(k, n);
                self.draw_pole_map();
                self.write_readouts();
            }
            _ => {
                if let Some(p) = self.doc.get_element_by_id("td-progress") {
                    let _ = p.set_attribute("max", &n.max(1.0).to_string());
                    let _ = p.set_attribute("value", &k.to_string());
                }
                let next =
                    self.inner.borrow().off.current.get("td").and_then(|c| c.job.modes.get(k as usize).map(|m| m.0));
                if let Some(j) = next {
                    self.set_text("td-status", &format!("running {} ({} of {n})\u{2026}", Mode::PAPER[j].0, k + 1.0));
                }
                self.draw_td();
            }
        }
    }

    fn job_done(&self, kind: &str) {
        let (ms, n, id) = {
            let mut inner = self.inner.borrow_mut();
            let Some(c) = inner.off.current.get_mut(kind) else { return };
            c.done = true;
            (performance_now() - c.posted_at, c.job.slices(), c.job.id)
        };
        match kind {
            "loci" => {
                if let Some(s) = self.doc.get_element_by_id("loci-status") {
                    let _ = s.toggle_attribute_with_force("hidden", true);
                }
                let _ = self.pole.set_attribute("data-loci-state", "done");
                let _ = self.pole.set_attribute("data-loci-job", &id.to_string());
                let _ = self.pole.set_attribute("data-loci-ms", &format!("{ms:.1}"));
                // The background now shows the final loci; readouts too.
                self.write_readouts();
            }
            "td" => self.td_finished(n, ms),
            _ => self.other_done(kind, ms),
        }
    }

    /// `#loci-status`: shown once a loci job has run for
    /// [`PROGRESS_AFTER_MS`], with modes done of all.
    fn set_loci_progress(&self, k: f64, n: f64) {
        if let Some(p) = self.doc.get_element_by_id("loci-progress") {
            let _ = p.set_attribute("max", &n.max(1.0).to_string());
            let _ = p.set_attribute("value", &k.to_string());
        }
        self.set_text("loci-status-text", &format!("loci and boundaries: {k} of {n} modes\u{2026}"));
    }

    /// Recomputes, in the background, the loci of the shown modes whose locus
    /// is not for the current model; the old ones stay drawn until replaced.
    pub(super) fn request_loci(&self) {
        let (key, modes, sweep) = {
            let inner = self.inner.borrow();
            let key = inner.st.model_key();
            let modes: Vec<(usize, String)> = inner
                .st
                .shown_modes()
                .into_iter()
                .filter(|&(i, _, _)| inner.slots[i].key != key)
                .map(|(i, _, m)| (i, serde_json::to_string(&inner.st.scenario(m)).unwrap_or_default()))
                .collect();
            if let Some(c) = inner.off.current.get("loci") {
                if c.job.key == key && modes.iter().all(|m| c.job.modes.iter().any(|j| j.0 == m.0)) {
                    return; // already on its way
                }
            }
            (key, modes, inner.st.sweep)
        };
        if modes.is_empty() {
            self.cancel_job("loci");
            let _ = self.pole.set_attribute("data-loci-state", "done");
            return;
        }
        let n = modes.len();
        let id = self.post_job(
            "loci",
            key,
            Spec::Loci { from: sweep.0, to: sweep.1, n: crate::page::state::LOCUS_POINTS },
            modes,
        );
        let _ = self.pole.set_attribute("data-loci-state", "pending");
        let _ = self.pole.set_attribute("data-loci-posted", &id.to_string());
        self.set_loci_progress(0.0, n as f64);
        set_timeout(PROGRESS_AFTER_MS, move || {
            let Some(app) = App::global() else { return };
            let running = app.inner.borrow().off.current.get("loci").is_some_and(|c| c.job.id == id && !c.done);
            if running {
                if let Some(s) = app.doc.get_element_by_id("loci-status") {
                    let _ = s.toggle_attribute_with_force("hidden", false);
                }
            }
        });
    }

    /// Starts the time-domain runs of the shown modes in the background,
    /// unless the runs on screen are already for this state.
    pub(super) fn request_td(&self) {
        let key = self.key_now("td");
        let same = self.inner.borrow().off.current.get("td").is_some_and(|c| c.job.key == key && c.done);
        let modes: Vec<(usize, String)> = {
            let inner = self.inner.borrow();
            let _ = self.td.set_attribute("data-zg", &fmt_num(inner.st.sc.zg));
            inner
                .st
                .shown_modes()
                .into_iter()
                .map(|(i, _, m)| (i, serde_json::to_string(&inner.st.scenario(m)).unwrap_or_default()))
                .collect()
        };
        if same {
            let (n, ms) = {
                let inner = self.inner.borrow();
                let c = inner.off.current.get("td").expect("checked");
                (c.job.slices(), f64::NAN)
            };
            return self.td_finished(n, ms);
        }
        {
            let mut inner = self.inner.borrow_mut();
            for s in inner.slots.iter_mut() {
                s.td = None;
            }
        }
        self.draw_td();
        if modes.is_empty() {
            self.cancel_job("td");
            return self.td_finished(0, 0.0);
        }
        let n = modes.len();
        if let Some(p) = self.doc.get_element_by_id("td-progress") {
            let _ = p.set_attribute("max", &n.to_string());
            let _ = p.set_attribute("value", "0");
        }
        self.set_text("td-status", &format!("running {} (1 of {n})\u{2026}", Mode::PAPER[modes[0].0].0));
        let _ = self.td.set_attribute("data-state", "running");
        self.post_job("td", key, Spec::Td, modes);
    }

    pub(super) fn td_finished(&self, n: usize, ms: f64) {
        if let Some(p) = self.doc.get_element_by_id("td-progress") {
            let _ = p.set_attribute("max", &n.max(1).to_string());
            let _ = p.set_attribute("value", &n.to_string());
        }
        let text = match (n, ms.is_finite()) {
            (0, _) => "no mode shown".to_string(),
            (_, true) => format!("{n} runs done in {ms:.0} ms"),
            (_, false) => format!("{n} runs done (unchanged)"),
        };
        self.set_text("td-status", &text);
        let _ = self.td.set_attribute("data-state", "done");
        if ms.is_finite() {
            let _ = self.td.set_attribute("data-ms", &format!("{ms:.1}"));
        }
        let _ = self.td.set_attribute("data-done-at", &format!("{:.1}", performance_now()));
    }
}

/// The state a time-domain run is for: the whole scenario (Zg, step, run
/// length included) and the shown modes.
fn td_key(st: &crate::page::state::PageState) -> String {
    format!("{}|{:?}", serde_json::to_string(&st.sc).unwrap_or_default(), st.shown)
}

/// Kinds other than the four-mode view's `loci` and `td` belong to the
/// other views; these route them.
impl App {
    fn other_key_now(&self, inner: &super::Inner, kind: &str) -> String {
        match kind {
            "net-loci" | "net-td" | "net-sens" => inner.net.key_now(kind),
            "map" | "robust" => self.design_key_now(inner, kind),
            _ => String::new(),
        }
    }

    fn other_result(&self, kind: &str, msg: &JsValue) {
        if kind.starts_with("net-") {
            self.net_result(kind, msg);
        }
        match kind {
            "map" => self.map_result(msg),
            "robust" => self.robust_result(msg),
            _ => {}
        }
    }

    fn other_done(&self, kind: &str, ms: f64) {
        if kind.starts_with("net-") {
            self.net_done(kind, ms);
        }
        if kind == "map" {
            self.map_done(ms);
        }
    }
}
