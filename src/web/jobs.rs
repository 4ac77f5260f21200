//! The worker transport: [`crate::page::jobs`]'s messages as JS values.
//!
//! A message to the worker is its [`ToWorker`] through `serde-wasm-bindgen`.
//! A message from it is `{h, d}`: `h` the [`FromWorker`] the same way, `d`
//! (results only) the slice's numbers in a `Float64Array` whose buffer is
//! transferred, not copied. The worker's bootstrap (in `app/offload.rs`)
//! writes its one message, `failed`, in the same form.

use crate::page::jobs::{FromWorker, ToWorker};
use crate::page::pool::{EarlyRows, PoolSplits};
use crate::page::queue::{JobQueue, Posted};
use js_sys::{Array, Float64Array, Object, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::Worker;

/// A message for the worker.
pub fn to_worker(m: &ToWorker) -> Result<JsValue, String> {
    serde_wasm_bindgen::to_value(m).map_err(|e| e.to_string())
}

/// A message the page sent.
pub fn read_to_worker(v: JsValue) -> Result<ToWorker, String> {
    serde_wasm_bindgen::from_value(v).map_err(|e| format!("a message the worker cannot read: {e}"))
}

/// A message for the page, and what to transfer with it.
pub fn from_worker(m: &FromWorker, data: &[f64]) -> Result<(JsValue, Array), String> {
    let o = Object::new();
    let h = serde_wasm_bindgen::to_value(m).map_err(|e| e.to_string())?;
    let transfer = Array::new();
    let _ = Reflect::set(&o, &"h".into(), &h);
    if !data.is_empty() {
        let arr = Float64Array::new_with_length(data.len() as u32);
        arr.copy_from(data);
        let _ = Reflect::set(&o, &"d".into(), &arr);
        transfer.push(&arr.buffer());
    }
    Ok((o.into(), transfer))
}

/// A message the worker sent, and its numbers.
pub fn read_from_worker(v: &JsValue) -> Result<(FromWorker, Vec<f64>), String> {
    let h = Reflect::get(v, &"h".into()).map_err(|_| "a worker message without a header".to_string())?;
    let m = serde_wasm_bindgen::from_value(h).map_err(|e| format!("a worker message the page cannot read: {e}"))?;
    let data = Reflect::get(v, &"d".into())
        .ok()
        .and_then(|d| d.dyn_into::<Float64Array>().ok())
        .map(|a| a.to_vec())
        .unwrap_or_default();
    Ok((m, data))
}

/// Where the page's jobs run (the page side of the transport; the
/// handlers that drive it are in `app/offload.rs`).
pub enum Backend {
    /// The worker is being made (the glue is being fetched, or it has not
    /// said `ready` yet); jobs wait and the newest of each kind is posted
    /// when it is ready.
    Starting(Option<Worker>),
    Worker(Worker),
    /// On the page, in timer slices (no worker could be made: why).
    Inline(String),
}

/// One more worker of the pool: it runs only its parts of map jobs, so the
/// interactive jobs (loci, runs, rankings) keep the first worker, where
/// they are ranked ahead of map slices ([`JobKind::rank`](crate::page::jobs::JobKind::rank)).
pub struct Helper {
    pub worker: Worker,
    /// It said `ready` (only then is it dealt parts).
    pub ready: bool,
    /// It failed to start or stopped (terminated; never dealt parts again).
    pub failed: bool,
}

pub struct Offload {
    pub backend: Backend,
    /// The pool's other workers (`min(hardwareConcurrency, 8) - 1` of
    /// them), sharing the first one's compiled module.
    pub helpers: Vec<Helper>,
    /// When the helpers are last told to hold (while the user moves a
    /// control).
    pub hold: crate::page::queue::HelperHold,
    /// Slices the helpers answered (`body[data-helper-slices]`).
    pub helper_slices: u64,
    /// How the current map jobs were split over the pool.
    pub map_parts: PoolSplits,
    /// Map rows that came before their job's coarse grid.
    pub early_map: EarlyRows,
    /// The page's current job of each kind, and the counters.
    pub posted: Posted,
    /// Jobs waiting to run on the page ([`Backend::Inline`]).
    pub inline: JobQueue,
    pub inline_scheduled: bool,
}

impl Default for Offload {
    fn default() -> Self {
        Offload {
            backend: Backend::Starting(None),
            helpers: Vec::new(),
            hold: Default::default(),
            helper_slices: 0,
            map_parts: PoolSplits::default(),
            early_map: EarlyRows::default(),
            posted: Posted::default(),
            inline: JobQueue::default(),
            inline_scheduled: false,
        }
    }
}
