//! What every plot shares: text and axis colours, grid-line colours, and
//! the mapping of backend errors to [`PlotError`].

use super::PlotError;
use plotters::prelude::{DrawingAreaErrorKind, RGBColor};

/// Labels and titles.
pub const TEXT: RGBColor = RGBColor(40, 44, 52);
/// Axis lines.
pub const AXIS: RGBColor = RGBColor(90, 96, 110);
/// Major and minor grid lines.
pub const GRID_BOLD: RGBColor = RGBColor(222, 225, 232);
pub const GRID_LIGHT: RGBColor = RGBColor(241, 242, 246);
/// Legend frame.
pub const LEGEND_BORDER: RGBColor = RGBColor(210, 214, 222);

/// A drawing-backend error as a [`PlotError`].
pub fn backend<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    PlotError::Backend(e.to_string())
}
