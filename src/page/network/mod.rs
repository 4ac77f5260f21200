//! The network view of the page: the editing model ([`editor`]) and its
//! forms ([`editor_form`]), its CSV downloads ([`csv`]), the
//! one-line diagram's data ([`diagram_data`]), the URL codec ([`url`]),
//! the catalogue of locus parameters ([`catalogue`]), the one label table
//! of parameter paths ([`labels`]), the readouts
//! ([`readouts`]), what the view shows as data ([`present`]), its `data-*`
//! attributes from one snapshot ([`snapshot`]) the view-model that holds
//! them together ([`view`]) and what its own controls show and ask for
//! ([`view_controls`]).
//! Everything here is plain Rust over the model and the analyses; nothing
//! touches the DOM.

pub mod a11y;
pub mod catalogue;
pub mod csv;
pub mod diagram_data;
pub mod editor;
pub mod editor_form;
pub mod labels;
pub mod map_card;
pub mod map_request;
pub mod present;
pub mod readouts;
pub mod snapshot;
pub mod url;
pub mod view;
pub mod view_controls;
