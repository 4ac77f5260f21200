//! Small DOM helpers: element lookup, event handlers, timers, downloads.

use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::{Document, Element, Event, HtmlAnchorElement};

/// The element `#id` as type `T`, or a message naming it.
pub fn by_id<T: JsCast>(document: &Document, id: &str) -> Result<T, JsValue> {
    document
        .get_element_by_id(id)
        .ok_or_else(|| JsValue::from_str(&format!("the page has no #{id}")))?
        .dyn_into::<T>()
        .map_err(|_| JsValue::from_str(&format!("#{id} is not the expected kind of element")))
}

/// The element `#id`.
pub fn el(document: &Document, id: &str) -> Result<Element, JsValue> {
    by_id(document, id)
}

/// Attaches `f` to `event` on `target` for the life of the page.
pub fn on(target: &web_sys::EventTarget, event: &str, f: impl Fn() + 'static) -> Result<(), JsValue> {
    on_event(target, event, move |_| f())
}

/// Attaches `f(event)` to `event` on `target` for the life of the page.
pub fn on_event(target: &web_sys::EventTarget, event: &str, f: impl Fn(Event) + 'static) -> Result<(), JsValue> {
    let cb = Closure::<dyn FnMut(Event)>::new(f);
    target.add_event_listener_with_callback(event, cb.as_ref().unchecked_ref())?;
    cb.forget();
    Ok(())
}

/// Runs `f` once after `ms` milliseconds.
pub fn set_timeout(ms: i32, f: impl FnOnce() + 'static) {
    let cb = Closure::once_into_js(f);
    if let Some(w) = web_sys::window() {
        let _ = w.set_timeout_with_callback_and_timeout_and_arguments_0(cb.unchecked_ref(), ms);
    }
}

/// The page's channel to itself for [`next_task`], and the callbacks
/// waiting for their message (one message each, run in order).
type TaskChannel = (web_sys::MessagePort, std::collections::VecDeque<Box<dyn FnOnce()>>);

thread_local! {
    static NEXT_TASK: std::cell::RefCell<Option<TaskChannel>> = const { std::cell::RefCell::new(None) };
}

/// Runs `f` in a task of its own, as soon as the page's queued tasks allow:
/// a message the page posts to itself. Not `setTimeout(0)`, which browsers
/// clamp to 4 ms from the fifth nested call on (an idle gap after every
/// slice of the page's own job pump when no worker can be made).
pub fn next_task(f: impl FnOnce() + 'static) {
    let mut f: Option<Box<dyn FnOnce()>> = Some(Box::new(f));
    NEXT_TASK.with(|n| {
        let mut n = n.borrow_mut();
        if n.is_none() {
            let ch = web_sys::MessageChannel::new().ok()?;
            let run = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(|_: web_sys::MessageEvent| {
                let f = NEXT_TASK.with(|n| n.borrow_mut().as_mut().and_then(|(_, q)| q.pop_front()));
                if let Some(f) = f {
                    f();
                }
            });
            ch.port1().set_onmessage(Some(run.as_ref().unchecked_ref()));
            run.forget();
            *n = Some((ch.port2(), Default::default()));
        }
        let (port, queue) = n.as_mut()?;
        port.post_message(&JsValue::from(0)).ok()?;
        queue.push_back(f.take()?);
        Some(())
    });
    // No channel: a zero timeout does the same, later.
    if let Some(f) = f {
        set_timeout(0, f);
    }
}

/// `performance.now()`, ms (0 where there is none).
pub fn performance_now() -> f64 {
    web_sys::window().and_then(|w| w.performance()).map(|p| p.now()).unwrap_or(0.0)
}

/// Offers `url` (a data: or blob: URL) as a download named `name`.
pub fn download_data_url(doc: &Document, name: &str, url: &str) -> Result<(), JsValue> {
    let a: HtmlAnchorElement = doc.create_element("a")?.dyn_into()?;
    a.set_href(url);
    a.set_download(name);
    a.click();
    Ok(())
}

/// Offers `text` as a download named `name` with MIME type `mime`.
pub fn download_text(doc: &Document, name: &str, mime: &str, text: &str) -> Result<(), JsValue> {
    let parts = js_sys::Array::of1(&JsValue::from_str(text));
    let opts = web_sys::BlobPropertyBag::new();
    opts.set_type(mime);
    let blob = web_sys::Blob::new_with_str_sequence_and_options(&parts, &opts)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let res = download_data_url(doc, name, &url);
    // Revoke after the click has been handled.
    set_timeout(1000, move || {
        let _ = web_sys::Url::revoke_object_url(&url);
    });
    res
}

/// Reads the file chosen in `input` as text and hands `(name, text)` to
/// `done`; clears the input so the same file can be chosen again. The error
/// is a sentence.
pub fn read_chosen_file(
    input: &web_sys::HtmlInputElement,
    done: impl FnOnce(String, String) + 'static,
) -> Result<(), String> {
    use wasm_bindgen::JsCast;
    let Some(file) = input.files().and_then(|f| f.get(0)) else { return Ok(()) };
    let reader = web_sys::FileReader::new().map_err(|_| "This browser cannot read files.".to_string())?;
    let r2 = reader.clone();
    let name = file.name();
    let cb = wasm_bindgen::closure::Closure::once_into_js(move || {
        let text = r2.result().ok().and_then(|v| v.as_string()).unwrap_or_default();
        done(name, text);
    });
    reader.set_onload(Some(cb.unchecked_ref()));
    input.set_value("");
    reader.read_as_text(&file).map_err(|_| "The file could not be read.".to_string())
}

/// Replaces the options of `select` by `html` unless they are what was
/// last written there (a hash kept in `data-options`). Compared with what
/// was written, not with `innerHTML`: the browser's serialisation never
/// equals ours, so a comparison with it rebuilt the options on every input.
pub fn set_options(select: &web_sys::HtmlSelectElement, html: &str) {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    html.hash(&mut h);
    let key = format!("{:016x}", h.finish());
    if select.get_attribute("data-options").as_deref() != Some(key.as_str()) {
        select.set_inner_html(html);
        let _ = select.set_attribute("data-options", &key);
    }
}
