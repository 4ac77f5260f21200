//! `hvc reproduce`: the paper's claims, one by one, with the tool's numbers
//! under each preset, a verdict and the figures, written as
//! `REPRODUCTION.md` plus SVG files. What is claimed ([`table`]) is kept apart
//! from what is computed ([`evidence`]), how it is judged ([`verdict`]) and
//! how it is written (`render`); the paper's numbers live in the table
//! only. Every other number comes from the code when it runs. `--check`
//! regenerates in memory and compares.

pub mod evidence;
mod figures;
mod render;
pub mod table;
pub mod verdict;

use crate::analysis::error::AnalysisError;

/// The generated document: the Markdown text and the files it links.
pub struct Reproduction {
    /// `REPRODUCTION.md`.
    pub markdown: String,
    /// `(path relative to the document, text)`: the SVG figures and the
    /// appendix on HYB_PLL's cures (`render::APPENDIX`).
    pub linked: Vec<(String, String)>,
}

/// Where the figures go, relative to the document.
pub const FIGURE_DIR: &str = "docs/figures";

/// Builds the whole document.
pub fn build() -> Result<Reproduction, AnalysisError> {
    let evidence = evidence::gather()?;
    let mut linked = figures::all(&evidence)?;
    let markdown = render::markdown(&evidence, &linked);
    linked.push((render::APPENDIX.to_string(), render::cures_appendix(&evidence)));
    Ok(Reproduction { markdown, linked })
}
