//! The four-mode view's `data-*` attributes from one snapshot
//! (`page::snapshot`): the shown modes' poles, the loci's points, the
//! selected pole's bars and the draw counters.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::params::Params;
use hvc::page::compute::{locus, now, Locus, Now};
use hvc::page::snapshot::{ModeResults, ModesDrawn, PageSnapshot, PF_BARS};
use hvc::page::state::PageState;

#[test]
fn the_snapshot_holds_the_shown_modes_poles_loci_and_the_selected_bars() {
    let st = PageState::default_page();
    let nows: Vec<Result<Now, String>> =
        Mode::PAPER.iter().map(|(_, m)| now(&Params::from_scenario(&st.scenario(*m)).unwrap())).collect();
    let gfm = Mode::GFM.paper_index().unwrap();
    let l: Locus = locus(&Params::from_scenario(&st.scenario(Mode::GFM)).unwrap(), 0.1, 0.5, 6);
    let results: [ModeResults<'_>; 4] =
        std::array::from_fn(|i| ModeResults { now: Some(&nows[i]), locus: (i == gfm).then_some(&l) });
    let Ok(n) = &nows[gfm] else { panic!("GFM has an operating point") };
    let z = n.eigs[0];
    let drawn = ModesDrawn { pole_draws: 7, bode_points: 300, ..Default::default() };
    let s = PageSnapshot::of(&st, &results, Some((gfm, z)), &drawn);
    let poles: serde_json::Value = serde_json::from_str(s.get("pole-map", "data-poles").unwrap()).unwrap();
    let poles = poles.as_object().unwrap();
    let shown = st.shown_modes();
    assert_eq!(poles.len(), shown.len(), "one entry per shown mode");
    for (i, name, _) in shown {
        let Ok(n) = &nows[i] else { continue };
        assert_eq!(poles[name].as_array().unwrap().len(), n.eigs.len(), "{name}");
    }
    let points: usize = l.branches.iter().map(|b| b.iter().flatten().count()).sum();
    let shown_gfm = st.shown[gfm];
    assert_eq!(s.get("pole-map", "data-loci-points").unwrap(), if shown_gfm { points } else { 0 }.to_string());
    let bars = n.nearest(z).unwrap().participation.len().min(PF_BARS);
    assert_eq!(s.get("pf-chart", "data-bars").unwrap(), bars.to_string());
    assert_eq!(s.get("pole-map", "data-draws"), Some("7"));
    assert_eq!(s.get("bode", "data-points"), Some("300"));
    assert_eq!(s.get("pole-map", "data-view"), Some(if st.full_view { "full" } else { "dominant" }));
    let unselected = PageSnapshot::of(&st, &results, None, &drawn);
    assert_eq!(unselected.get("pf-chart", "data-bars"), Some("0"));
}
