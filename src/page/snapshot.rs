//! The four-mode view's `data-*` attributes (what the browser tests read)
//! from one snapshot: built here from the page state, each shown mode's
//! reading and locus, and a record of what the plots on screen were drawn
//! from ([`ModesDrawn`]); written to the DOM in one place (`web/app.rs`)
//! after every redraw. The network view's is
//! [`crate::page::network::snapshot`].

use super::compute::{Locus, Now};
use super::html::fmt_num;
use super::state::PageState;
use num_complex::Complex64;

/// Participation bars shown for the selected pole.
pub const PF_BARS: usize = 8;

/// What the browser layer drew, counted as it draws.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ModesDrawn {
    /// Synchronous redraws (pole map, pole reading, Bode plot, readouts).
    pub pole_draws: u64,
    /// The Bode plot's redraws and points per curve.
    pub bode_draws: u64,
    pub bode_points: usize,
    /// Redraws of the Bode plot's frame (axes, grid, ticks); the others
    /// copy it from its cache.
    pub bode_frame_draws: u64,
    /// Redraws of the waveforms.
    pub td_draws: u64,
}

/// One mode's results as the snapshot reads them.
pub struct ModeResults<'a> {
    pub now: Option<&'a Result<Now, String>>,
    pub locus: Option<&'a Locus>,
}

/// The view's attributes at one moment: `(element id, attribute, value)`.
#[derive(Clone, Debug, PartialEq)]
pub struct PageSnapshot {
    pub attrs: Vec<(&'static str, &'static str, String)>,
}

impl PageSnapshot {
    /// The attributes of the four-mode view:
    ///
    /// - `#pole-map`: `data-zg`, `data-poles` (`{mode: [[re, im], ...]}` of
    ///   the shown modes), `data-loci-points`, `data-view` (`full` or
    ///   `dominant`), `data-draws`;
    /// - `#pf-chart`: `data-bars` (the selected pole's, at most
    ///   [`PF_BARS`]);
    /// - `#bode`: `data-points`, `data-draws`; `#waveforms`: `data-draws`.
    pub fn of(
        st: &PageState,
        results: &[ModeResults<'_>; 4],
        selected: Option<(usize, Complex64)>,
        drawn: &ModesDrawn,
    ) -> PageSnapshot {
        let mut poles = serde_json::Map::new();
        let mut loci = 0;
        for (i, name, _) in st.shown_modes() {
            if let Some(Ok(n)) = results[i].now {
                poles.insert(name.into(), serde_json::json!(n.eigs.iter().map(|z| [z.re, z.im]).collect::<Vec<_>>()));
            }
            if let Some(l) = results[i].locus {
                loci += l.branches.iter().map(|b| b.iter().flatten().count()).sum::<usize>();
            }
        }
        let bars = selected
            .and_then(|(i, z)| match results.get(i)?.now? {
                Ok(n) => n.nearest(z).map(|m| m.participation.len().min(PF_BARS)),
                Err(_) => None,
            })
            .unwrap_or(0);
        let attrs = vec![
            ("pole-map", "data-zg", fmt_num(st.sc.zg)),
            ("pole-map", "data-poles", serde_json::Value::Object(poles).to_string()),
            ("pole-map", "data-loci-points", loci.to_string()),
            ("pole-map", "data-view", if st.full_view { "full" } else { "dominant" }.to_string()),
            ("pole-map", "data-draws", drawn.pole_draws.to_string()),
            ("pf-chart", "data-bars", bars.to_string()),
            ("bode", "data-points", drawn.bode_points.to_string()),
            ("bode", "data-draws", drawn.bode_draws.to_string()),
            ("bode", "data-frame-draws", drawn.bode_frame_draws.to_string()),
            ("waveforms", "data-draws", drawn.td_draws.to_string()),
        ];
        PageSnapshot { attrs }
    }

    /// The value of attribute `name` of element `id`.
    pub fn get(&self, id: &str, name: &str) -> Option<&str> {
        self.attrs.iter().find(|a| a.0 == id && a.1 == name).map(|a| a.2.as_str())
    }
}
