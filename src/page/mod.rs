//! What the page holds and how it reads and writes it, without the browser:
//! the control catalogue, the page state, its URL form and the parsing of
//! typed numbers for the four-mode view, and the network view's editor,
//! URL form, locus catalogue, readouts and diagram data ([`network`]); the
//! analyses the page runs ([`compute`]), the worker protocol ([`jobs`]), the time-domain
//! runs it carries ([`run`]) and its queue ([`queue`]); the four-mode view's `data-*` attributes from one
//! snapshot ([`snapshot`]). Compiled and unit-tested natively; `web/` only
//! wires these to the DOM and carries the jobs to and from the worker.

pub mod catalogue;
pub mod compute;
pub mod design;
pub mod design_text;
pub mod design_view;
pub mod html;
pub mod input;
pub mod jobs;
pub mod lesson;
pub mod map_redraw;
pub mod network;
pub mod pool;
pub mod preset_notes;
pub mod queue;
pub mod readouts;
pub mod run;
pub mod selection;
pub mod snapshot;
pub mod state;
pub mod switch;
pub mod td_notes;
pub mod td_view;
pub mod url;
pub mod view_url;
