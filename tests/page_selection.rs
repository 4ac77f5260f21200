//! Which pole the four-mode view's pole panel reads: a clicked pole stays
//! on its mode; otherwise the selection follows the pole that decides
//! stability, and a stable pole of an unstable mode says so.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::params::Params;
use hvc::page::compute::{now, Now};
use hvc::page::selection::{deciding_pole, follow, other_pole_note, Selection};
use hvc::page::state::PageState;

/// Every paper mode's reading of the default page at grid reactance `zg` (pu).
fn readings(zg: f64) -> Vec<Now> {
    let mut st = PageState::default_page();
    st.sc.zg = zg;
    Mode::PAPER.iter().map(|(_, m)| now(&Params::from_scenario(&st.scenario(*m)).unwrap()).unwrap()).collect()
}

const GFL: usize = 1;

#[test]
fn an_unpicked_selection_moves_to_the_unstable_mode_as_zg_grows() {
    let (before, after) = (readings(0.7), readings(0.9));
    assert!(before.iter().all(|n| n.stable()), "the default page is stable at Zg 0.7");
    assert!(!after[GFL].stable(), "GFL is unstable at Zg 0.9: max Re {}", after[GFL].max_re);
    let shown = [0, 1, 2, 3];
    let first = follow(None, &shown, |i| Some(&before[i])).unwrap();
    assert!(!first.picked && first.pole.re < 0.0);
    let moved = follow(Some(first), &shown, |i| Some(&after[i])).unwrap();
    let worst = (0..4).max_by(|&a, &b| after[a].max_re.total_cmp(&after[b].max_re)).unwrap();
    assert_eq!(moved.mode, worst, "the most unstable mode");
    assert!(
        (moved.pole.re - after[worst].max_re).abs() < 1e-9,
        "its rightmost pole: {} vs {}",
        moved.pole,
        after[worst].max_re
    );
    assert!(moved.pole.re >= 0.0 && !moved.picked);
    assert_eq!(other_pole_note(&after[worst], moved.pole), None, "the selected pole is the unstable one");
}

#[test]
fn a_picked_stable_pole_stays_on_its_mode_and_says_another_is_unstable() {
    let (before, after) = (readings(0.7), readings(0.9));
    // The user clicks GFL's fastest stable oscillatory pole at Zg 0.7.
    let far = before[GFL].eigs.iter().copied().filter(|z| z.im > 0.0).min_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
    let picked = Selection { mode: GFL, pole: far, picked: true };
    let kept = follow(Some(picked), &[0, 1, 2, 3], |i| Some(&after[i])).unwrap();
    assert_eq!((kept.mode, kept.picked), (GFL, true));
    assert!(kept.pole.re < 0.0, "still the stable pole it followed: {}", kept.pole);
    let note = other_pole_note(&after[GFL], kept.pole).expect("a note");
    assert!(note.contains("Another pole of this mode is unstable"), "{note}");
    assert!(other_pole_note(&before[GFL], far).is_none(), "no note while the mode is stable");
    // A hidden mode's pick is dropped for the deciding pole.
    let hidden = follow(Some(picked), &[0], |i| Some(&after[i])).unwrap();
    assert_eq!(hidden.mode, 0);
    assert_eq!(Some(hidden.pole), deciding_pole(&after[0]));
}
