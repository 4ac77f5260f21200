//! The network view's pole map frames the modes that matter: an unstable
//! pair is not flattened onto the axis by fast, well-damped poles.
#![cfg(not(target_arch = "wasm32"))]

use hvc::page::network::editor::{Edit, Element};
use hvc::page::network::present::pole_map_now;
use hvc::page::network::view::NetView;

fn view_of(preset: &str, out_of_service: Option<&str>) -> NetView {
    let mut v = NetView::default();
    v.load_preset(preset).unwrap();
    if let Some(name) = out_of_service {
        v.ed.apply(&Edit::InService { element: Element::Device, name: name.into(), on: false }).unwrap();
        v.after_edit();
    }
    v.compute_now(|| 0.0);
    v
}

/// The view around the rightmost modes: within a few hundred 1/s, with the
/// rightmost oscillatory pair clear of the imaginary axis (its distance at
/// least 3 % of the width) and inside the view.
fn assert_frames_the_rightmost_pair(v: &NetView, what: &str) {
    let now = v.now.as_ref().unwrap().as_ref().unwrap();
    let view = pole_map_now(v).view;
    let pair = now.modes.iter().find(|m| !m.reference && m.eigenvalue[1] > 0.0).unwrap();
    let [re, im] = pair.eigenvalue;
    let width = view.re.1 - view.re.0;
    assert!(view.re.0 >= -1000.0, "{what}: the view reaches {:?}", view.re);
    assert!(
        view.re.0 < re && re < view.re.1 && im / std::f64::consts::TAU < view.im_hz.1,
        "{what}: {re} + j{im} outside {view:?}"
    );
    assert!(re.abs() >= 0.03 * width, "{what}: Re {re} is {:.3} of the width {width}", re.abs() / width);
}

#[test]
fn net_single_frames_its_slow_modes_not_the_filter_poles() {
    assert_frames_the_rightmost_pair(&view_of("net-single", None), "net-single");
}

#[test]
fn net_feeder_without_its_gfm_frames_the_unstable_pair() {
    let v = view_of("net-feeder", Some("gfm"));
    let now = v.now.as_ref().unwrap().as_ref().unwrap();
    assert!(!now.stable(), "the GFL alone on the feeder is unstable: max Re {}", now.max_re);
    assert_frames_the_rightmost_pair(&v, "net-feeder, GFM out of service");
}

/// The poles left out of the view are counted in the map's note, with the
/// bound they lie beyond.
fn assert_notes_the_poles_off_scale(v: &NetView, what: &str) {
    let now = v.now.as_ref().unwrap().as_ref().unwrap();
    let pm = pole_map_now(v);
    let left = now.eigs.iter().filter(|z| z.re < pm.view.re.0).count();
    assert!(left > 0, "{what}: the fast filter poles should lie left of {:?}", pm.view.re);
    let note = pm.offscale.unwrap_or_default();
    let bound = format!("{}", pm.view.re.0);
    assert!(note.starts_with(&format!("{left} poles left of {bound} 1/s")), "{what}: {note:?}, {left} left of {bound}");
}

#[test]
fn net_single_notes_its_filter_poles_left_of_the_view() {
    assert_notes_the_poles_off_scale(&view_of("net-single", None), "net-single");
}

#[test]
fn net_feeder_without_its_gfm_notes_the_poles_left_of_the_view() {
    assert_notes_the_poles_off_scale(&view_of("net-feeder", Some("gfm")), "net-feeder, GFM out of service");
}
