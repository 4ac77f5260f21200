//! Which pole the four-mode view's pole panel reads: a clicked pole stays
//! on its mode; otherwise the selection follows the pole that decides
//! stability, and a stable pole of an unstable mode says so.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::params::Params;
use hvc::page::compute::{now, Now};
use hvc::page::selection::{
    deciding_pole, follow, next_in_direction, other_pole_note, pole_map_label, Direction, Selection,
};
use hvc::page::state::PageState;
use hvc::plot::pole_map::{ranges_for, PlotFrame};
use num_complex::Complex64;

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

/// Screen points (y down) for the arrow-key tests: a centre and one pole
/// in each direction, plus a far pole off to the lower right.
const CROSS: [(f64, f64); 6] =
    [(100.0, 100.0), (60.0, 100.0), (150.0, 95.0), (100.0, 40.0), (104.0, 160.0), (300.0, 300.0)];

#[test]
fn an_arrow_key_moves_to_the_nearest_pole_that_way() {
    assert_eq!(next_in_direction(&CROSS, 0, Direction::Left), Some(1));
    assert_eq!(next_in_direction(&CROSS, 0, Direction::Right), Some(2));
    assert_eq!(next_in_direction(&CROSS, 0, Direction::Up), Some(3), "up is towards smaller y on screen");
    assert_eq!(next_in_direction(&CROSS, 0, Direction::Down), Some(4));
    // From the leftmost pole, Left has nowhere to go: the selection stays.
    assert_eq!(next_in_direction(&CROSS, 1, Direction::Left), None);
    // A pole out of every 45-degree cone is still reachable: from the
    // upper pole, Right finds the pole to the right of the centre first.
    assert_eq!(next_in_direction(&CROSS, 3, Direction::Right), Some(2));
    // From the far pole, Up goes to the nearest pole above it in the cone.
    assert_eq!(next_in_direction(&CROSS, 5, Direction::Up), Some(2));
}

#[test]
fn an_arrow_key_prefers_a_pole_in_line_over_a_nearer_one_off_to_the_side() {
    // (130, 60) is nearer than (200, 100) but 40 px up for 30 px across:
    // outside the cone of Right; (200, 100) is straight ahead.
    let pts = [(100.0, 100.0), (130.0, 60.0), (200.0, 100.0)];
    assert_eq!(next_in_direction(&pts, 0, Direction::Right), Some(2));
    assert_eq!(next_in_direction(&pts, 0, Direction::Up), Some(1));
}

#[test]
fn an_arrow_key_skips_a_pole_drawn_on_the_same_pixel_and_bad_points() {
    let pts = [(10.0, 10.0), (10.2, 10.0), (f64::NAN, 10.0), (30.0, 10.0)];
    assert_eq!(next_in_direction(&pts, 0, Direction::Right), Some(3));
    assert_eq!(next_in_direction(&pts, 9, Direction::Right), None, "an index past the end is no selection");
}

#[test]
fn up_from_a_pole_on_the_map_reaches_its_conjugate_and_left_a_faster_pole() {
    let gfl = &readings(0.7)[GFL];
    let frame =
        PlotFrame { x_px: (50, 650), y_px: (20, 420), ranges: ranges_for(gfl.eigs.iter().map(|z| (z.re, z.im))) };
    let px: Vec<(f64, f64)> = gfl.eigs.iter().map(|z| frame.to_px(z.re, z.im)).collect();
    let below = gfl.eigs.iter().position(|z| z.im < -1.0).expect("the GFL mode has an oscillatory pole");
    let up = next_in_direction(&px, below, Direction::Up).expect("a pole above");
    assert!(gfl.eigs[up].im > gfl.eigs[below].im, "Up goes to a higher frequency on the map");
    let left = next_in_direction(&px, below, Direction::Left);
    if let Some(l) = left {
        assert!(gfl.eigs[l].re < gfl.eigs[below].re, "Left goes to a more damped pole");
    }
    let right = gfl.eigs.iter().enumerate().max_by(|a, b| a.1.re.total_cmp(&b.1.re)).unwrap().0;
    assert_eq!(next_in_direction(&px, right, Direction::Right), None, "nothing right of the rightmost pole");
}

#[test]
fn the_pole_map_label_says_which_pole_is_selected_and_whether_it_is_stable() {
    let z = Complex64::new(-0.5, 38.9 * std::f64::consts::TAU);
    let l = pole_map_label("GFL", Some(z));
    assert!(l.starts_with("Pole map, selected GFL pole -0.5 1/s \u{b1} 38.9 Hz (stable)"), "{l}");
    assert!(pole_map_label("GFM", Some(Complex64::new(54.0, 0.0))).contains("54.0 1/s (real) (unstable)"));
    assert!(pole_map_label("GFL", None).contains("no pole selected"));
    assert_eq!(Direction::from_key("ArrowUp"), Some(Direction::Up));
    assert_eq!(Direction::from_key("Enter"), None);
}
