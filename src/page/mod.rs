//! What the page holds and how it reads and writes it, without the browser:
//! the control catalogue, the page state, its URL form and the parsing of
//! typed numbers for the four-mode view, and the network view's editor,
//! URL form, locus catalogue, readouts and diagram data ([`network`]).
//! Compiled and unit-tested natively; `web/` only wires these to the DOM.

pub mod catalogue;
pub mod design;
pub mod input;
pub mod network;
pub mod state;
pub mod url;
