//! `hvc reproduce`: the paper's claims, one by one, with the tool's numbers
//! under both presets, a verdict and the figures, written as
//! `REPRODUCTION.md` plus SVG files. Every number comes from the code; the
//! text around them is fixed. `--check` regenerates in memory and compares.

mod claims;
mod figures;

use crate::model::ModelError;

/// The generated document: the Markdown text and the figures it links.
pub struct Reproduction {
    /// `REPRODUCTION.md`.
    pub markdown: String,
    /// `(path relative to the document, SVG text)`.
    pub figures: Vec<(String, String)>,
}

/// Where the figures go, relative to the document.
pub const FIGURE_DIR: &str = "docs/figures";

/// Builds the whole document.
pub fn build() -> Result<Reproduction, ModelError> {
    let evidence = claims::gather()?;
    let figures = figures::all(&evidence)?;
    let markdown = claims::markdown(&evidence, &figures);
    Ok(Reproduction { markdown, figures })
}
