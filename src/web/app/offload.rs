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
//! **A pool.** Beside that first worker the page makes
//! `min(navigator.hardwareConcurrency, 8) - 1` helpers from the same script
//! and the same compiled module (no second fetch or compile). A map job is
//! split over the first worker and the ready helpers ([`Share`]: the coarse
//! grid on the first worker, the slices of rows dealt out so that the parts
//! finish together); it is done when every part is. Helpers run map parts
//! only: the interactive jobs (loci, runs, rankings, robust ranges) stay on
//! the first worker, whose queue runs them ahead of its map slices. A newer
//! map job or a cancel reaches every worker; a helper that fails hands its
//! unfinished part to the first worker. While the user moves a control
//! the helpers hold ([`App::hold_helpers`]): the main thread keeps a core.
//! So a map uses every core at rest, and the inputs are as fast while a
//! map computes as with one worker.
//!
//! **Staleness.** Every job has an id (increasing) and the key of the state
//! it is for (`PageState::model_key` for loci; the whole scenario and the
//! shown modes for runs). Posting a job of a kind makes it the page's
//! current one and supersedes the older ones (the worker drops them at its
//! next slice boundary and says `cancelled`). A result is used only if its id
//! is the current job's and its key is the key of the page's state *now*;
//! anything else is counted in `data-stale-dropped` and never drawn. The
//! policy is native: [`Posted`] (ids, the current job per kind, staleness)
//! here and [`JobQueue`] (supersede, cancel, priority) in the worker and in
//! the inline fallback alike; this file only carries the messages.
//!
//! **Progress.** A loci job still running after [`PROGRESS_AFTER_MS`] shows
//! `#loci-status` with a progress bar (modes done of shown); the time-domain
//! runs report in `#td-status`/`#td-progress` as before.

use super::{fmt_num, App};
use crate::model::mode::Mode;
use crate::page::jobs::{decode_locus, FromWorker, Job, JobKind, JobResult, JobSpec, SliceHead, ToWorker};
use crate::page::pool::MapParts;
use crate::page::queue::HelperHold;
use crate::page::run::{decode_td, TdResult};
use crate::web::dom::{performance_now, set_timeout};
use crate::web::jobs::{read_from_worker, to_worker};
use crate::web::jobs::{Backend, Helper};
use std::rc::Rc;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Blob, BlobPropertyBag, Url, Worker};

/// A loci job still running after this long shows its progress, ms.
const PROGRESS_AFTER_MS: i32 = 200;

/// Most workers in the pool.
const MAX_WORKERS: usize = 8;

/// A helper that has not said `ready` this long after the first worker did
/// is given up (the map goes ahead without it), ms.
const HELPER_WAIT_MS: i32 = 2000;

/// Workers in the pool: `min(navigator.hardwareConcurrency, 8)`, at least
/// one. On the 2-core test machine a second worker takes the 100x100 map
/// from 326 to 173 ms (medians; it did not pay while every slice redrew
/// the map: [`crate::page::map_redraw`]); the inputs keep their core
/// because the helpers hold while the user moves a control
/// ([`App::hold_helpers`]).
fn pool_size() -> usize {
    let cores = js_sys::Reflect::get(&js_sys::global(), &"navigator".into())
        .and_then(|n| js_sys::Reflect::get(&n, &"hardwareConcurrency".into()))
        .ok()
        .and_then(|c| c.as_f64())
        .filter(|c| c.is_finite() && *c >= 1.0)
        .map_or(1, |c| c as usize);
    cores.clamp(1, MAX_WORKERS)
}

/// Runs after the glue in the worker: the first message brings the module.
/// Its one message of its own is written as [`FromWorker::Failed`] in the
/// transport's form (`{h: {type, error}}`, see `web/jobs.rs`).
const BOOTSTRAP: &str = r#"
self.onmessage = (e) => {
  self.onmessage = null;
  try {
    initSync({ module: e.data.module });
    hvc_worker_main();
  } catch (err) {
    self.postMessage({ h: { type: 'failed', error: String((err && err.message) || err) } });
  }
};
"#;

const GLUE_BEGIN: &str = "//@hvc-glue-begin\n";
const GLUE_END: &str = "//@hvc-glue-end";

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
            let w = make_worker(&url, None);
            let helpers: Vec<Helper> = match &w {
                Ok(_) => (0..pool_size() - 1)
                    .filter_map(|i| make_worker(&url, Some(i)).ok())
                    .map(|worker| Helper { worker, ready: false, failed: false })
                    .collect(),
                Err(_) => vec![],
            };
            // The workers have read their script once they answer (or fail).
            set_timeout(10_000, move || {
                let _ = Url::revoke_object_url(&url);
            });
            Ok((w?, helpers))
        });
        match made {
            Ok((w, helpers)) => {
                let n = helpers.len() + 1;
                {
                    let mut inner = self.inner.borrow_mut();
                    inner.off.backend = Backend::Starting(Some(w));
                    inner.off.helpers = helpers;
                }
                if let Some(b) = self.doc.body() {
                    let _ = b.set_attribute("data-workers", &n.to_string());
                }
                self.set_worker_attr("starting");
            }
            Err(e) => {
                let msg = error_message(&e);
                self.worker_failed(&format!("no worker: {}", if msg.is_empty() { super::js_text(&e) } else { msg }))
            }
        }
    }

    /// A message from helper `i`: its readiness, its failure, or a map
    /// part's answer (its cancellations are the first worker's to count,
    /// its memory is not the one the page shows).
    fn on_helper_message(&self, i: usize, msg: FromWorker, data: Vec<f64>) {
        match msg {
            FromWorker::Ready => {
                if let Some(h) = self.inner.borrow_mut().off.helpers.get_mut(i) {
                    h.ready = !h.failed;
                }
                self.pool_settled();
            }
            FromWorker::Failed { error } => self.helper_failed(i, &format!("could not start: {error}")),
            FromWorker::Cancelled { .. } => {}
            FromWorker::Done { kind, id, key, .. } => self.on_done(kind, id, key, None, Some(i)),
            m => {
                if matches!(m, FromWorker::Result(_)) {
                    // Counted for the tests: a drag must hold the helpers.
                    let n = {
                        let mut inner = self.inner.borrow_mut();
                        inner.off.helper_slices += 1;
                        inner.off.helper_slices
                    };
                    if let Some(b) = self.doc.body() {
                        let _ = b.set_attribute("data-helper-slices", &n.to_string());
                    }
                }
                self.on_job_message(m, data)
            }
        }
    }

    /// Helper `i` failed: it is stopped, and its unfinished map part goes
    /// to the first worker.
    fn helper_failed(&self, i: usize, why: &str) {
        web_sys::console::warn_1(&format!("HVC explorer: a helper worker {why}; the others go on.").into());
        {
            let mut inner = self.inner.borrow_mut();
            let off = &mut inner.off;
            let Some(h) = off.helpers.get_mut(i) else { return };
            if h.failed {
                return;
            }
            h.failed = true;
            h.ready = false;
            h.worker.terminate();
            if let Backend::Worker(w) = &off.backend {
                for part in off.map_parts.parts_mut().filter(|p| p.1 == Some(i) && !p.2) {
                    part.1 = None;
                    post_to(w, ToWorker::Job(part.0.clone()));
                }
            }
        }
        self.pool_settled();
    }

    /// Once every helper has answered (ready or failed), the map jobs that
    /// waited for the pool go out.
    fn pool_settled(&self) {
        let jobs: Vec<Job> = {
            let inner = self.inner.borrow();
            let off = &inner.off;
            let settled = off.helpers.iter().all(|h| h.ready || h.failed);
            if !settled || !matches!(off.backend, Backend::Worker(_)) {
                return;
            }
            JobKind::ALL
                .into_iter()
                .filter(|k| k.on_pool())
                .filter_map(|k| off.posted.current(k).filter(|c| !c.done).map(|c| c.job.clone()))
                .filter(|j| off.map_parts.of(j.kind()).is_none_or(|p| p.id != j.id))
                .collect()
        };
        for j in jobs {
            self.submit(j);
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
            for h in off.helpers.drain(..) {
                h.worker.terminate();
            }
            off.map_parts.clear();
            off.backend = Backend::Inline(why.to_string());
            off.posted.unfinished()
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

    /// A new job for `modes` (index, scenario JSON), the page's current one
    /// of its kind from now on; its id.
    pub(super) fn post_job(&self, key: String, spec: JobSpec, modes: Vec<(usize, String)>) -> f64 {
        let delay = self.test_delay();
        let job = self.inner.borrow_mut().off.posted.post(key, spec, modes, delay, performance_now());
        let id = job.id;
        self.submit(job);
        id
    }

    /// The user moved a control: for [`HelperHold::HOLD_MS`] the pool's
    /// helpers hold their map parts, and, when the move continues a run of
    /// inputs, the first worker its map and robust parts while it goes on
    /// with the loci (the runs wait for the input to stop anyway).
    pub(super) fn hold_helpers(&self) {
        let mut inner = self.inner.borrow_mut();
        let off = &mut inner.off;
        let Backend::Worker(first) = &off.backend else { return };
        let now = performance_now();
        let run = off.hold.continues_a_run(now);
        if !off.hold.on_input(now) {
            return;
        }
        if run {
            post_to(first, ToWorker::Hold { ms: HelperHold::HOLD_MS, background_only: true });
        }
        for h in off.helpers.iter().filter(|h| h.ready) {
            post_to(&h.worker, ToWorker::Hold { ms: HelperHold::HOLD_MS, background_only: false });
        }
    }

    /// Tells the worker the current job of `kind` is no longer wanted.
    pub(super) fn cancel_job(&self, kind: JobKind) {
        let mut inner = self.inner.borrow_mut();
        let off = &mut inner.off;
        let Some(id) = off.posted.cancel(kind) else { return };
        match &off.backend {
            Backend::Worker(w) => {
                post_to(w, ToWorker::Cancel { kind, id });
                if kind.on_pool() {
                    for h in off.helpers.iter().filter(|h| h.ready) {
                        post_to(&h.worker, ToWorker::Cancel { kind, id });
                    }
                }
            }
            Backend::Inline(_) => off.inline.cancel(kind, id),
            Backend::Starting(_) => {}
        }
    }

    fn submit(&self, job: Job) {
        let mut inner = self.inner.borrow_mut();
        let off = &mut inner.off;
        match &off.backend {
            Backend::Worker(w) if job.kind().on_pool() => {
                // Split over the first worker and the ready helpers.
                let ready: Vec<usize> = (0..off.helpers.len()).filter(|&i| off.helpers[i].ready).collect();
                let split = MapParts::split(&job, &ready);
                for (j, to, _) in &split.parts {
                    post_to(to.map_or(w, |h| &off.helpers[h].worker), ToWorker::Job(j.clone()));
                }
                off.map_parts.set(job.kind(), split);
            }
            Backend::Worker(w) => post_to(w, ToWorker::Job(job)),
            // Posted when the worker is ready (the newest of each kind).
            Backend::Starting(_) => {}
            Backend::Inline(_) => {
                off.inline.push(job);
                if !std::mem::replace(&mut off.inline_scheduled, true) {
                    drop(inner);
                    App::next_task(|app| app.inline_slice());
                }
            }
        }
    }

    /// One slice of the most urgent job, on the page (what the worker's
    /// queue would do; the jobs it drops are not counted, as the page
    /// dropped them itself).
    fn inline_slice(&self) {
        let pumped = {
            let mut inner = self.inner.borrow_mut();
            inner.off.inline_scheduled = false;
            inner.off.inline.run_slice(performance_now)
        };
        if let Some(s) = pumped.slice {
            self.on_job_message(FromWorker::Result(s.head), s.data);
        }
        if let Some(d) = pumped.done {
            self.on_job_message(d, Vec::new());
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
            App::next_task(|app| app.inline_slice());
        }
    }

    /// The key the page's state has now for `kind`.
    pub(super) fn key_now(&self, kind: JobKind) -> String {
        let inner = self.inner.borrow();
        match kind {
            JobKind::Loci => inner.st.model_key(),
            JobKind::Td => td_key(&inner.st),
            JobKind::NetLoci => inner.net.loci_key(),
            JobKind::NetTd => inner.net.td_key(),
            JobKind::NetSens => inner.net.sens_key(),
            JobKind::Map => self.design_key_now(&inner, false),
            JobKind::Robust => self.design_key_now(&inner, true),
            JobKind::NetMap => {
                drop(inner);
                self.net_map_key_now(false)
            }
            JobKind::NetRobust => {
                drop(inner);
                self.net_map_key_now(true)
            }
            JobKind::Sens => {
                inner.selected.map(|(i, z)| crate::page::design_view::ranking_key(&inner.st, i, z)).unwrap_or_default()
            }
        }
    }

    /// A message from the worker (or from an inline slice).
    fn on_job_message(&self, msg: FromWorker, data: Vec<f64>) {
        match msg {
            FromWorker::Ready => {
                let jobs = {
                    let mut inner = self.inner.borrow_mut();
                    let off = &mut inner.off;
                    if let Backend::Starting(Some(w)) = &off.backend {
                        off.backend = Backend::Worker(w.clone());
                    }
                    off.posted.unfinished()
                };
                self.set_worker_attr("ready");
                let settled = self.inner.borrow().off.helpers.iter().all(|h| h.ready || h.failed);
                for j in jobs {
                    // A map waits (briefly) for the pool to be ready.
                    if settled || !j.kind().on_pool() {
                        self.submit(j);
                    }
                }
                if !settled {
                    App::later(HELPER_WAIT_MS, |app| {
                        let late: Vec<usize> = {
                            let inner = app.inner.borrow();
                            let h = &inner.off.helpers;
                            (0..h.len()).filter(|&i| !h[i].ready && !h[i].failed).collect()
                        };
                        for i in late {
                            app.helper_failed(i, "did not start in time");
                        }
                    });
                }
            }
            FromWorker::Failed { error } => self.worker_failed(&format!("the worker could not start: {error}")),
            FromWorker::Cancelled { .. } => {
                self.inner.borrow_mut().off.posted.cancelled += 1;
                self.write_job_stats();
            }
            FromWorker::Result(head) => {
                let kind = head.result.kind();
                if self.fresh(kind, head.id, &head.key, true) {
                    self.take_result(head, data);
                }
            }
            FromWorker::Done { kind, id, key, memory, .. } => self.on_done(kind, id, key, memory, None),
            FromWorker::Rejected { error } => web_sys::console::warn_1(&format!("HVC explorer worker: {error}").into()),
        }
    }

    /// Job `id` is done on the first worker (`from` `None`) or on helper
    /// `from`: a map is done once every part of it is.
    fn on_done(&self, kind: JobKind, id: f64, key: String, memory: Option<f64>, from: Option<usize>) {
        if let (Some(mem), Some(b)) = (memory, self.doc.body()) {
            let _ = b.set_attribute("data-worker-memory", &mem.to_string());
        }
        if kind.on_pool() && !self.inner.borrow_mut().off.map_parts.done(kind, id, from) {
            return;
        }
        if self.fresh(kind, id, &key, false) {
            self.job_done(kind);
        }
    }

    /// Whether an answer is of the current job of `kind` and for the page's
    /// state now (a stale result is counted).
    fn fresh(&self, kind: JobKind, id: f64, key: &str, result: bool) -> bool {
        // The key is asked only of the current job (it costs a scenario's
        // JSON), and outside the borrow `fresh` takes.
        let running = self.inner.borrow().off.posted.running(kind, id);
        let key_now = if running { self.key_now(kind) } else { String::new() };
        let fresh = self.inner.borrow_mut().off.posted.fresh(kind, id, key, result, || key_now);
        if !fresh && result {
            self.write_job_stats();
        }
        fresh
    }

    fn write_job_stats(&self) {
        let inner = self.inner.borrow();
        let p = &inner.off.posted;
        if let Some(b) = self.doc.body() {
            let _ = b.set_attribute("data-stale-dropped", &p.stale_dropped.to_string());
            let _ = b.set_attribute("data-jobs-cancelled", &p.cancelled.to_string());
            let _ = b.set_attribute("data-job-results", &p.results.to_string());
        }
    }

    /// A fresh result: into what shows it, then redraw that.
    fn take_result(&self, head: SliceHead, data: Vec<f64>) {
        self.inner.borrow_mut().off.posted.took(head.result.kind());
        self.write_job_stats();
        let SliceHead { id, key, mode, k, n, ms, result } = head;
        match result {
            JobResult::Loci { locus } => {
                self.loci_result(mode, id, key, locus.and_then(|h| decode_locus(&h, &data)), k, n)
            }
            JobResult::Td { run } => self.td_result(mode, run.and_then(|h| decode_td(&h, &data)), k, n),
            JobResult::NetLoci { locus } => self.net_loci_result(id, key, locus.and_then(|h| decode_locus(&h, &data))),
            JobResult::NetTd { run } => self.net_td_result(run.and_then(|h| decode_td(&h, &data))),
            JobResult::NetSens { ranking } => self.net_sens_result(key, ranking, ms),
            JobResult::Map { error } => self.map_result(id, error, &data),
            JobResult::Robust { error } => self.robust_result(error, &data),
            JobResult::NetMap { error } => self.net_map_result(id, key, error, &data),
            JobResult::NetRobust { error } => self.net_robust_result(key, error, &data),
            JobResult::Sens { sens } => self.sens_result(key, sens, ms),
        }
    }

    /// A mode's fresh locus (slice `k` of `n`).
    fn loci_result(
        &self,
        i: usize,
        id: f64,
        key: String,
        locus: Result<crate::page::compute::Locus, String>,
        k: usize,
        n: usize,
    ) {
        if i >= Mode::PAPER.len() {
            return;
        }
        let jobs: Vec<String> = {
            let mut inner = self.inner.borrow_mut();
            let slot = &mut inner.slots[i];
            slot.locus = locus.ok().map(Rc::new);
            slot.key = key;
            slot.locus_job = id;
            inner.loci_gen += 1;
            // Which job each mode's locus on screen came from (the tests
            // watch this: a stale job's never shows up).
            Mode::PAPER.iter().enumerate().map(|(i, m)| format!("{}:{}", m.0, inner.slots[i].locus_job)).collect()
        };
        let _ = self.pole.set_attribute("data-loci-jobs", &jobs.join(","));
        self.set_loci_progress(k, n);
        self.draw_pole_map();
        self.write_readouts();
    }

    /// A mode's fresh run (slice `k` of `n`).
    fn td_result(&self, i: usize, run: Result<TdResult, String>, k: usize, n: usize) {
        if i >= Mode::PAPER.len() {
            return;
        }
        self.inner.borrow_mut().slots[i].td = Some(run);
        if let Some(p) = self.doc.get_element_by_id("td-progress") {
            let _ = p.set_attribute("max", &n.max(1).to_string());
            let _ = p.set_attribute("value", &k.to_string());
        }
        let next = self.inner.borrow().off.posted.current(JobKind::Td).and_then(|c| c.job.modes.get(k).map(|m| m.0));
        if let Some(j) = next {
            self.set_text("td-status", &format!("running {} ({} of {n})\u{2026}", Mode::PAPER[j].0, k + 1));
        }
        self.draw_td();
    }

    fn job_done(&self, kind: JobKind) {
        let Some((ms, n, id)) = self.inner.borrow_mut().off.posted.finish(kind, performance_now()) else { return };
        match kind {
            JobKind::Loci => {
                if let Some(s) = self.doc.get_element_by_id("loci-status") {
                    let _ = s.toggle_attribute_with_force("hidden", true);
                }
                let _ = self.pole.set_attribute("data-loci-state", "done");
                let _ = self.pole.set_attribute("data-loci-job", &id.to_string());
                let _ = self.pole.set_attribute("data-loci-ms", &format!("{ms:.1}"));
                // The background now shows the final loci; readouts too.
                self.write_readouts();
            }
            JobKind::Td => self.td_finished(n, ms),
            JobKind::NetLoci => self.net_loci_done(ms),
            JobKind::NetTd => self.net_td_done(ms),
            JobKind::NetSens => self.net_sens_done(ms),
            JobKind::Map => self.map_done(ms),
            // A robust range is one slice: its result says it all.
            JobKind::Robust | JobKind::NetRobust | JobKind::Sens => {}
            JobKind::NetMap => self.net_map_done(ms),
        }
    }

    /// `#loci-status`: shown once a loci job has run for
    /// [`PROGRESS_AFTER_MS`], with modes done of all.
    fn set_loci_progress(&self, k: usize, n: usize) {
        if let Some(p) = self.doc.get_element_by_id("loci-progress") {
            let _ = p.set_attribute("max", &n.max(1).to_string());
            let _ = p.set_attribute("value", &k.to_string());
        }
        self.set_text("loci-status-text", &format!("loci and boundaries: {k} of {n} modes\u{2026}"));
    }

    /// Shows `#{status}` once job `id` of `kind` has run for
    /// [`PROGRESS_AFTER_MS`] (the progress of a long job).
    pub(super) fn show_progress_later(&self, kind: JobKind, id: f64, status: &'static str) {
        App::later(PROGRESS_AFTER_MS, move |app| {
            let running = app.inner.borrow().off.posted.running(kind, id);
            if running {
                if let Some(s) = app.doc.get_element_by_id(status) {
                    let _ = s.toggle_attribute_with_force("hidden", false);
                }
            }
        });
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
            if let Some(c) = inner.off.posted.current(JobKind::Loci) {
                if c.job.key == key && modes.iter().all(|m| c.job.modes.iter().any(|j| j.0 == m.0)) {
                    return; // already on its way
                }
            }
            (key, modes, inner.st.sweep)
        };
        if modes.is_empty() {
            self.cancel_job(JobKind::Loci);
            let _ = self.pole.set_attribute("data-loci-state", "done");
            return;
        }
        let n = modes.len();
        let spec = JobSpec::Loci { from: sweep.0, to: sweep.1, n: crate::page::state::LOCUS_POINTS };
        let id = self.post_job(key, spec, modes);
        let _ = self.pole.set_attribute("data-loci-state", "pending");
        let _ = self.pole.set_attribute("data-loci-posted", &id.to_string());
        self.set_loci_progress(0, n);
        self.show_progress_later(JobKind::Loci, id, "loci-status");
    }

    /// Starts the time-domain runs of the shown modes in the background,
    /// unless the runs on screen are already for this state.
    pub(super) fn request_td(&self) {
        let key = self.key_now(JobKind::Td);
        let same = self.inner.borrow().off.posted.done_for(JobKind::Td, &key);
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
            let n = self.inner.borrow().off.posted.current(JobKind::Td).map_or(0, |c| c.job.slices());
            return self.td_finished(n, f64::NAN);
        }
        {
            let mut inner = self.inner.borrow_mut();
            for s in inner.slots.iter_mut() {
                s.td = None;
            }
        }
        self.draw_td();
        if modes.is_empty() {
            self.cancel_job(JobKind::Td);
            return self.td_finished(0, 0.0);
        }
        let n = modes.len();
        if let Some(p) = self.doc.get_element_by_id("td-progress") {
            let _ = p.set_attribute("max", &n.to_string());
            let _ = p.set_attribute("value", "0");
        }
        self.set_text("td-status", &format!("running {} (1 of {n})\u{2026}", Mode::PAPER[modes[0].0].0));
        let _ = self.td.set_attribute("data-state", "running");
        self.post_job(key, JobSpec::Td, modes);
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

/// A worker from the script at `url`, its messages going to the first
/// worker's handler (`helper` `None`) or to helper `helper`'s; it is sent
/// the page's compiled module at once.
fn make_worker(url: &str, helper: Option<usize>) -> Result<Worker, JsValue> {
    let w = Worker::new(url)?;
    let on_msg = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(move |e: web_sys::MessageEvent| {
        if let Some(app) = App::global() {
            match (read_from_worker(&e.data()), helper) {
                (Ok((m, data)), None) => app.on_job_message(m, data),
                (Ok((m, data)), Some(i)) => app.on_helper_message(i, m, data),
                (Err(e), _) => web_sys::console::warn_1(&format!("HVC explorer: {e}").into()),
            }
        }
    });
    w.set_onmessage(Some(on_msg.as_ref().unchecked_ref()));
    on_msg.forget();
    let on_err = Closure::<dyn FnMut(JsValue)>::new(move |e: JsValue| {
        if let Some(app) = App::global() {
            let msg = error_message(&e);
            let msg = if msg.is_empty() { "error".to_string() } else { msg };
            match helper {
                None => app.worker_failed(&format!("the worker stopped: {msg}")),
                Some(i) => app.helper_failed(i, &format!("stopped: {msg}")),
            }
        }
    });
    w.set_onerror(Some(on_err.as_ref().unchecked_ref()));
    on_err.forget();
    let init = js_sys::Object::new();
    js_sys::Reflect::set(&init, &"module".into(), &wasm_bindgen::module())?;
    w.post_message(&init)?;
    Ok(w)
}

thread_local! {
    /// Messages for the workers not yet posted, per worker in order
    /// ([`post_to`], [`flush_posts`]).
    static OUTBOX: std::cell::RefCell<Vec<(Worker, Vec<ToWorker>)>> = const { std::cell::RefCell::new(Vec::new()) };
}

/// Queues `m` for worker `w`; the queue goes out at the end of the input
/// being handled ([`flush_posts`], called by `App::update`) or, for the
/// other callers, at the end of the current task (a microtask). One input
/// used to post three or four messages to the first worker (a hold, the
/// loci, the ranking, cancels), each waking it; each `postMessage` then
/// took 0-2.5 ms of the handler's wall time on the 2-core machine.
fn post_to(w: &Worker, m: ToWorker) {
    let first = OUTBOX.with(|o| {
        let mut o = o.borrow_mut();
        let first = o.is_empty();
        match o.iter_mut().find(|(x, _)| x == w) {
            Some((_, msgs)) => msgs.push(m),
            None => o.push((w.clone(), vec![m])),
        }
        first
    });
    if first {
        let flush = Closure::once_into_js(flush_posts);
        match web_sys::window() {
            Some(w) => w.queue_microtask(flush.unchecked_ref()),
            None => flush_posts(),
        }
    }
}

/// Posts every queued message: one `postMessage` per worker
/// ([`ToWorker::batch`]).
pub(super) fn flush_posts() {
    let out = OUTBOX.with(|o| std::mem::take(&mut *o.borrow_mut()));
    for (w, msgs) in out {
        let Some(m) = ToWorker::batch(msgs) else { continue };
        match to_worker(&m) {
            Ok(v) => {
                let _ = w.post_message(&v);
            }
            Err(e) => web_sys::console::warn_1(&format!("HVC explorer: a job could not be posted: {e}").into()),
        }
    }
}

/// The `message` of a JS error or error event ("" if none).
fn error_message(e: &JsValue) -> String {
    js_sys::Reflect::get(e, &"message".into()).ok().and_then(|m| m.as_string()).unwrap_or_default()
}

/// The state a time-domain run is for: the whole scenario (Zg, step, run
/// length included) and the shown modes.
fn td_key(st: &crate::page::state::PageState) -> String {
    format!("{}|{:?}", serde_json::to_string(&st.sc).unwrap_or_default(), st.shown)
}
