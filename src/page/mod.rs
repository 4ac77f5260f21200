//! The page's native parts: state, editing, URL codec and readouts that
//! compile and are unit-tested natively; the browser layer only wires DOM.

pub mod network;
