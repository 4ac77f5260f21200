//! The Web Worker's side: the same wasm module as the page, started by
//! [`hvc_worker_main`] from the worker's bootstrap (see
//! [`super::app`]'s `offload` for how the worker is created). It keeps a
//! queue of [`Job`]s and runs one slice at a time, yielding to its event loop
//! between slices so that a newer job can arrive: a job superseded by a newer
//! one of the same kind is dropped at the next slice boundary (`cancelled`
//! is posted for it). Loci jobs go before time-domain runs: the pole map is
//! what the user is looking at.

use super::jobs::{get_f64, get_str, message, rank, Job};
use std::cell::RefCell;
use std::collections::HashMap;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageEvent};

#[derive(Default)]
struct Queue {
    jobs: Vec<Job>,
    /// Newest job id seen per kind.
    latest: HashMap<String, f64>,
    scheduled: bool,
}

thread_local! {
    static QUEUE: RefCell<Queue> = RefCell::new(Queue::default());
}

fn scope() -> Option<DedicatedWorkerGlobalScope> {
    js_sys::global().dyn_into::<DedicatedWorkerGlobalScope>().ok()
}

fn now() -> f64 {
    scope().and_then(|s| s.performance()).map(|p| p.now()).unwrap_or(0.0)
}

fn post(msg: &JsValue, transfer: Option<&js_sys::Array>) {
    if let Some(s) = scope() {
        let _ = match transfer {
            Some(t) => s.post_message_with_transfer(msg, t),
            None => s.post_message(msg),
        };
    }
}

/// Called once by the worker's bootstrap after `initSync`: takes over
/// `onmessage` and says `ready`.
#[wasm_bindgen]
pub fn hvc_worker_main() -> Result<(), JsValue> {
    console_error_panic_hook::set_once();
    let scope = scope().ok_or_else(|| JsValue::from_str("hvc_worker_main runs only in a dedicated worker"))?;
    let cb = Closure::<dyn FnMut(MessageEvent)>::new(|e: MessageEvent| on_message(e.data()));
    scope.set_onmessage(Some(cb.as_ref().unchecked_ref()));
    cb.forget();
    post(&message("ready", "", 0.0, "").into(), None);
    Ok(())
}

fn on_message(data: JsValue) {
    match get_str(&data, "type").as_str() {
        "job" => match Job::from_js(&data) {
            Ok(job) => QUEUE.with(|q| {
                let mut q = q.borrow_mut();
                let l = q.latest.entry(job.kind.clone()).or_insert(f64::NEG_INFINITY);
                *l = l.max(job.id);
                q.jobs.push(job);
            }),
            Err(e) => {
                let m = message("error", &get_str(&data, "kind"), get_f64(&data, "id"), "");
                let _ = js_sys::Reflect::set(&m, &"error".into(), &e.into());
                post(&m.into(), None);
            }
        },
        // Cancel every job of `kind` up to `id` (e.g. nothing shown any more).
        "cancel" => QUEUE.with(|q| {
            let mut q = q.borrow_mut();
            let l = q.latest.entry(get_str(&data, "kind")).or_insert(f64::NEG_INFINITY);
            *l = l.max(get_f64(&data, "id") + 0.5);
        }),
        _ => return,
    }
    schedule();
}

fn schedule() {
    let Some(s) = scope() else { return };
    if QUEUE.with(|q| std::mem::replace(&mut q.borrow_mut().scheduled, true)) {
        return;
    }
    let cb = Closure::once_into_js(pump);
    let _ = s.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), 0);
}

/// Drops superseded jobs, runs one slice of the most urgent one, and comes
/// back on a new task while work is left.
fn pump() {
    let job = QUEUE.with(|q| {
        let mut q = q.borrow_mut();
        q.scheduled = false;
        let latest = q.latest.clone();
        let (keep, gone): (Vec<Job>, Vec<Job>) =
            std::mem::take(&mut q.jobs).into_iter().partition(|j| latest.get(&j.kind).is_none_or(|&l| j.id >= l));
        q.jobs = keep;
        for j in gone {
            let m = message("cancelled", &j.kind, j.id, &j.key);
            let _ = js_sys::Reflect::set(&m, &"k".into(), &(j.next as f64).into());
            post(&m.into(), None);
        }
        let best = (0..q.jobs.len()).min_by_key(|&i| rank(&q.jobs[i].kind))?;
        Some(q.jobs.remove(best))
    });
    let Some(mut job) = job else { return };
    let t0 = now();
    if let Some((msg, transfer)) = job.step(now) {
        post(&msg, Some(&transfer));
    }
    if job.finished() {
        let m = message("done", &job.kind, job.id, &job.key);
        let _ = js_sys::Reflect::set(&m, &"ms".into(), &(now() - t0).into());
        // The worker's own wasm memory, bytes (the page shows it for the
        // long-use benchmark).
        let mem = wasm_bindgen::memory()
            .dyn_into::<js_sys::WebAssembly::Memory>()
            .ok()
            .and_then(|m| m.buffer().dyn_into::<js_sys::ArrayBuffer>().ok())
            .map(|b| b.byte_length() as f64);
        if let Some(mem) = mem {
            let _ = js_sys::Reflect::set(&m, &"memory".into(), &mem.into());
        }
        post(&m.into(), None);
    } else {
        QUEUE.with(|q| q.borrow_mut().jobs.insert(0, job));
    }
    if QUEUE.with(|q| !q.borrow().jobs.is_empty()) {
        schedule();
    }
}
