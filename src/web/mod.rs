//! The browser front end (wasm32 only): a thin layer that reads the
//! controls, calls [`crate::analysis`] and draws with [`crate::plot`] on
//! canvases. No physics lives here.
//!
//! The page contract (what `www/index.html` provides, [`app`] fills in and
//! the end-to-end tests read):
//! - every numeric control of [`crate::page::catalogue::NUMS`] is a range input `#{id}` with
//!   a text box `#{id}-number` and a message `#{id}-error` (built into the
//!   group containers `#g-grid`, `#g-op`, ...); `#zg` and `#scr` are linked;
//!   an on/off feature (`vff`, `dec`: [`crate::page::switch`]) is instead a
//!   check box `#{id}` (`role="switch"`) with a note `#{id}-note`;
//! - selects of [`crate::page::catalogue::CHOICES`] by id, mode check boxes `#show-gfm`,
//!   `#show-gfl`, `#show-hyb-droop`, `#show-hyb-pll`, `#preset`,
//!   `#full-view`;
//! - canvases `#pole-map` (`data-zg`, `data-poles` = JSON `{mode: [[re, im],
//!   ...]}` in 1/s and rad/s, `data-loci-points`, `data-draws`), `#bode`
//!   (`data-points`, `data-draws`), `#waveforms` (`data-state` pending / running /
//!   done, `data-draws`), `#pf-chart` (`data-bars`);
//! - `#readouts-body` rows with `data-mode`, `data-stable`, `data-crit-zg`,
//!   `data-crit-f` (the first stability change in the sweep);
//! - `#pole-map` also has `data-loci-state` (pending while the worker
//!   computes new loci, done), `data-loci-posted` (the newest loci job's id),
//!   `data-loci-job` (the job whose loci are complete on screen) and
//!   `data-loci-jobs` (`GFM:id,GFL:id,...`: where each mode's locus came
//!   from); `#loci-status` (a progress bar, shown when a loci job runs past
//!   200 ms); readout rows `data-crit-pending` (the boundary shown is for an
//!   older model and is being recomputed);
//! - `document.body` gets `data-ready="true"` once wired up, and
//!   `data-sync-ms` (the last synchronous recompute and redraw, ms),
//!   `data-worker` (starting / ready / inline: the jobs run on the page,
//!   `data-worker-why` says why), `data-stale-dropped`,
//!   `data-jobs-cancelled`, `data-job-results` (counters); tests may set
//!   `data-test-worker-delay` (ms per job slice: a slow worker);
//! - every select and text box with an id has an empty form of its own,
//!   `form="own-form-{id}"`, kept in a hidden `#own-forms` ([`forms`]: the
//!   browser's autofill then reads one field, not the page's hundred);
//!   no form is ever submitted.
//!
//! - the network view (`#view` = `network`, `body[data-view]`): `#net-preset`,
//!   `#locus-param`, `#net-value` (+ `-number`), `#net-from`, `#net-to`,
//!   `#net-bus`, `#net-entry`, `#net-signal`, `#net-step-kind`, the editor
//!   `#net-editor` (fields `#ed-{key}`, errors `#ed-{key}-error`, buttons
//!   with `data-act`; `#net-edit-error` for what names no field); canvases
//!   `#diagram` (`data-devices`, `data-lines`, `data-highlight`),
//!   `#net-pole-map` (`data-poles` = JSON `{device: [[re, im], ...]}`,
//!   `data-param`, `data-value`, `data-loci-state`, `data-loci-job`,
//!   `data-loci-points`), `#net-pf`, `#net-bode` (`data-points`),
//!   `#net-waveforms` (`data-state`); `#net-readouts` (`data-stable`,
//!   `data-crit`, `data-crit-f`, `data-crit-pending`); `body` gets
//!   `data-net-sync-ms` and `data-net-bode-ms`.
//!
//! Heavy work runs in a Web Worker made from the same wasm module
//! ([`worker`], [`jobs`], and `app/offload.rs` for the page's side).

mod app;
mod canvas;
mod dom;
mod forms;
mod jobs;
mod worker;

pub use canvas::{draw_on, draw_pole_map_on_canvas, fit_canvas, forget_canvas_sizes};

use wasm_bindgen::prelude::*;

/// A panic stops the module for good (wasm32 aborts), so the page says so
/// in words where a user sees it (`#fatal`) and keeps the message in
/// `<body data-panic>` (a test harness that cannot hear the console reads
/// it there), besides the console's stack (console_error_panic_hook).
/// Nothing here may panic again: every DOM call's failure is ignored.
fn on_panic(info: &std::panic::PanicHookInfo) {
    console_error_panic_hook::hook(info);
    let msg = info.to_string();
    let Some(doc) = web_sys::window().and_then(|w| w.document()) else { return };
    if let Some(body) = doc.body() {
        let _ = body.set_attribute("data-panic", &msg);
    }
    if let Some(p) = doc.get_element_by_id("fatal") {
        p.set_text_content(Some(&format!(
            "The page stopped on an internal error and no longer answers: {msg}. Reload the page to start again (the address holds your settings); please report this message."
        )));
        let _ = p.remove_attribute("hidden");
    }
}

/// Entry point, run once when the module loads. Wires up the page if it has
/// the controls (`#g-grid`); does nothing elsewhere (e.g. under the
/// wasm-bindgen-test harness).
#[wasm_bindgen(start)]
pub fn start() -> Result<(), JsValue> {
    std::panic::set_hook(Box::new(on_panic));
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return Ok(());
    };
    if document.get_element_by_id("g-grid").is_none() {
        return Ok(());
    }
    app::App::mount(&document)
}
