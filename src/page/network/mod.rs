//! The network view of the page: the editing model ([`editor`]), the
//! one-line diagram's data ([`diagram_data`]), the URL codec ([`url`]),
//! the catalogue of locus parameters ([`catalogue`]), the readouts
//! ([`readouts`]) and the view-model that holds them together ([`view`]).
//! Everything here is plain Rust over the model and the analyses; nothing
//! touches the DOM.

pub mod catalogue;
pub mod diagram_data;
pub mod editor;
pub mod readouts;
pub mod url;
pub mod view;
