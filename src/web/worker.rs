//! The Web Worker's side: the same wasm module as the page, started by
//! [`hvc_worker_main`] from the worker's bootstrap (see `app/offload.rs` for
//! how the worker is created). Its jobs wait in a
//! [`JobQueue`](crate::page::queue::JobQueue) (the supersede, cancel and
//! priority policy, shared with the page's fallback) and run one slice at a
//! time, yielding to the event loop between slices so that a newer job can
//! arrive.

use super::jobs::{from_worker, read_to_worker};
use crate::page::jobs::{FromWorker, ToWorker};
use crate::page::queue::JobQueue;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{DedicatedWorkerGlobalScope, MessageChannel, MessageEvent, MessagePort};

#[derive(Default)]
struct State {
    queue: JobQueue,
    scheduled: bool,
    /// The port whose message runs the next slice at once (see
    /// [`schedule`]).
    wake: Option<MessagePort>,
}

thread_local! {
    static STATE: RefCell<State> = RefCell::new(State::default());
}

fn scope() -> Option<DedicatedWorkerGlobalScope> {
    js_sys::global().dyn_into::<DedicatedWorkerGlobalScope>().ok()
}

fn now() -> f64 {
    scope().and_then(|s| s.performance()).map(|p| p.now()).unwrap_or(0.0)
}

fn post(m: &FromWorker, data: &[f64]) {
    let Some(s) = scope() else { return };
    match from_worker(m, data) {
        Ok((msg, transfer)) => {
            let _ = s.post_message_with_transfer(&msg, &transfer);
        }
        Err(e) => web_sys::console::warn_1(&format!("HVC explorer worker: {e}").into()),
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
    // The next slice runs on a message to ourselves, not a zero timeout:
    // browsers clamp chained timeouts to 4 ms from the fifth on, an idle
    // gap after every slice (a network map row is ~60 ms: 6 % of its time;
    // the four-mode map's slices are shorter). Messages from the page
    // (cancel, hold, a newer job) queued meanwhile still run first.
    if let Ok(ch) = MessageChannel::new() {
        let wake = Closure::<dyn FnMut(MessageEvent)>::new(|_: MessageEvent| pump());
        ch.port1().set_onmessage(Some(wake.as_ref().unchecked_ref()));
        wake.forget();
        STATE.with(|s| s.borrow_mut().wake = Some(ch.port2()));
    }
    post(&FromWorker::Ready, &[]);
    Ok(())
}

fn on_message(data: JsValue) {
    let msgs = match read_to_worker(data) {
        Ok(m) => m.unbatch(),
        Err(error) => return post(&FromWorker::Rejected { error }, &[]),
    };
    for m in msgs {
        match m {
            ToWorker::Job(job) => STATE.with(|s| s.borrow_mut().queue.push(job)),
            ToWorker::Cancel { kind, id } => STATE.with(|s| s.borrow_mut().queue.cancel(kind, id)),
            ToWorker::Hold { ms, background_only } => STATE.with(|s| {
                let until = now() + ms.clamp(0.0, 1000.0);
                let mut s = s.borrow_mut();
                if background_only {
                    s.queue.hold_background(until)
                } else {
                    s.queue.hold(until)
                }
            }),
            ToWorker::Batch { .. } => {} // flattened by `unbatch`
        }
    }
    schedule(0);
}

/// Pumps again in `ms` (unless a pump is already set).
fn schedule(ms: i32) {
    let Some(s) = scope() else { return };
    if STATE.with(|q| std::mem::replace(&mut q.borrow_mut().scheduled, true)) {
        return;
    }
    let wake = if ms <= 0 { STATE.with(|q| q.borrow().wake.clone()) } else { None };
    if let Some(port) = wake {
        if port.post_message(&JsValue::from(0)).is_ok() {
            return;
        }
    }
    let cb = Closure::once_into_js(pump);
    let _ = s.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), ms);
}

/// The worker's own wasm memory, bytes (the page shows it for the long-use
/// benchmark).
fn memory() -> Option<f64> {
    wasm_bindgen::memory()
        .dyn_into::<js_sys::WebAssembly::Memory>()
        .ok()
        .and_then(|m| m.buffer().dyn_into::<js_sys::ArrayBuffer>().ok())
        .map(|b| b.byte_length() as f64)
}

/// Runs one slice, posts what it did, and comes back on a new task while
/// work is left.
fn pump() {
    let pumped = STATE.with(|s| {
        let mut s = s.borrow_mut();
        s.scheduled = false;
        match s.queue.held_for(now()) {
            Some(ms) => Err(ms),
            None => Ok(s.queue.run_slice(now)),
        }
    });
    let pumped = match pumped {
        Ok(p) => p,
        Err(held_ms) => return schedule(held_ms.ceil() as i32),
    };
    for c in &pumped.cancelled {
        post(c, &[]);
    }
    if let Some(slice) = pumped.slice {
        post(&FromWorker::Result(slice.head), &slice.data);
    }
    if let Some(mut done) = pumped.done {
        if let FromWorker::Done { memory: m, .. } = &mut done {
            *m = memory();
        }
        post(&done, &[]);
    }
    if STATE.with(|s| !s.borrow().queue.is_empty()) {
        schedule(0);
    }
}
