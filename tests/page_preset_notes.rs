//! The four-mode presets' notes say what the eigenvalues say.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::params::Params;
use hvc::page::compute::now;
use hvc::page::preset_notes::preset_note;
use hvc::page::state::PageState;

/// GFL's largest real part (1/s) on the paper-demo page at power set-point `p` (pu).
fn gfl_max_re(p: f64) -> f64 {
    let mut st = PageState::from_preset("paper-demo").unwrap();
    st.set_op(p);
    now(&Params::from_scenario(&st.scenario(Mode::GFL)).unwrap()).unwrap().max_re
}

#[test]
fn paper_demo_says_gfl_is_stable_only_in_a_narrow_band_of_p() {
    let st = PageState::from_preset("paper-demo").unwrap();
    assert_eq!(st.sc.zg, 0.7, "the note's Zg");
    let note = preset_note("paper-demo");
    for said in ["knife edge", "0.7 pu (SCR 1.43)", "between 0.43 and 0.565 pu", "0.3 pu", "0.6"] {
        assert!(note.contains(said), "{note} lacks {said}");
    }
    assert!(gfl_max_re(0.5) < 0.0, "stable at the preset's P");
    assert!(gfl_max_re(0.3) > 0.0, "P 0.3 makes GFL unstable");
    assert!(gfl_max_re(0.6) > 0.0, "P 0.6 makes GFL unstable");
    // The band's edges to the digits the note gives.
    assert!(gfl_max_re(0.425) > 0.0 && gfl_max_re(0.435) < 0.0);
    assert!(gfl_max_re(0.56) < 0.0 && gfl_max_re(0.57) > 0.0);
    assert_eq!(preset_note("fig-2"), "", "no note where the name says it all");
}
