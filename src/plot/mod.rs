//! Plots written once against plotters' `DrawingBackend`: canvas in the page
//! (`plotters-canvas`, wasm32), SVG natively (tests, CLI, README figures).
//!
//! Plots take plain data (numbers and labels) and know nothing of the model.

pub mod bars;
pub mod bus_admittance;
pub mod diagram;
pub mod legend;
pub mod lines;
pub mod palette;
pub mod pole_map;
pub mod stability_map;
pub mod style;
pub mod waveforms;

use std::fmt;

/// Why a plot could not be drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum PlotError {
    /// A point to plot has a NaN or infinite coordinate.
    NotFinite {
        /// Label of the series holding the point.
        series: String,
    },
    /// The drawing backend (canvas, SVG) reported an error.
    Backend(String),
}

impl fmt::Display for PlotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PlotError::NotFinite { series } => {
                write!(f, "series \"{series}\" has a NaN or infinite point")
            }
            PlotError::Backend(msg) => write!(f, "the plot could not be drawn: {msg}"),
        }
    }
}

impl std::error::Error for PlotError {}
