//! The network view's view-model natively: the preset's defaults, the
//! cache keys (what the loci, the run and the ranking depend on), the URL
//! form of the view and the selection kept on its pole.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::network::presets::NETWORK_PRESETS;
use hvc::page::network::editor::Edit;
use hvc::page::network::view::{locus_range, page_from_query, NetStep, NetView};
use num_complex::Complex64;

fn clock() -> f64 {
    0.0
}

#[test]
fn the_default_view_is_the_second_preset_with_its_locus_and_a_bus_with_a_device() {
    let v = NetView::default();
    let p = &NETWORK_PRESETS[1];
    assert_eq!(v.preset, p.name);
    assert_eq!((v.path.as_str(), v.range), (p.locus.0, (p.locus.1, p.locus.2)));
    assert!(v.value().is_finite(), "{} has a value", v.path);
    assert!(v.spec().devices.iter().any(|d| d.in_service && d.bus == v.bus), "bus {}", v.bus);
    assert_eq!((v.entry.as_str(), v.signal.as_str()), ("yp", "p"));
    assert!(v.selected.is_none() && v.loci.is_none() && v.td.is_none());
}

#[test]
fn the_loci_key_ignores_the_parameters_own_value_and_the_step_but_not_the_rest() {
    let mut v = NetView::default();
    let key = v.loci_key();
    let td = v.td_key();
    let path = v.path.clone();
    let value = v.value() * 1.05;
    v.ed.apply(&Edit::Set { path, value }).unwrap();
    assert_eq!(v.loci_key(), key, "moving the locus parameter keeps its loci");
    assert_ne!(v.td_key(), td, "but not its run");
    let td = v.td_key();
    v.step = NetStep::Param(0.123);
    assert_eq!(v.loci_key(), key);
    assert_ne!(v.td_key(), td, "the run depends on the step");
    v.range = (v.range.0, v.range.1 * 2.0);
    assert_ne!(v.loci_key(), key, "the loci depend on the range");
    assert!(v.sens_key().is_empty(), "no pole selected: nothing to rank");
    v.selected = Some(Complex64::new(-3.0, -40.0));
    let s = v.sens_key();
    v.selected = Some(Complex64::new(-3.0, 40.0));
    assert_eq!(v.sens_key(), s, "a pole and its conjugate are ranked once");
}

#[test]
fn the_view_survives_its_url() {
    let mut v = NetView::default();
    let other = v.spec().param_paths().into_iter().find(|p| *p != v.path && p.starts_with("lines.")).unwrap();
    v.path = other.clone();
    v.range = locus_range(v.spec(), &other);
    v.signal = "w".into();
    v.entry = "qd".into();
    v.step = NetStep::Param(0.25);
    let q = v.to_query();
    assert!(q.starts_with("view=network&"), "{q}");
    let (network, _, back, errors) = page_from_query(&format!("?{q}"));
    assert!(network && errors.is_empty(), "{errors:?}");
    assert_eq!((back.path.clone(), back.range), (other, v.range));
    assert_eq!((back.signal.as_str(), back.entry.as_str()), ("w", "qd"));
    assert_eq!(back.step, NetStep::Param(0.25));
    assert_eq!(back.bus, v.bus);
    assert_eq!(back.spec().to_json(), v.spec().to_json());
}

#[test]
fn unusable_url_parameters_are_sentences_and_the_rest_is_kept() {
    let q = NetView::default().to_query();
    let q: Vec<String> = q
        .split('&')
        .map(|kv| match kv.split_once('=') {
            Some(("signal", _)) => "signal=zz".to_string(),
            Some(("step", _)) => "step=to:abc".to_string(),
            _ => kv.to_string(),
        })
        .collect();
    let (_, _, v, errors) = page_from_query(&format!("?{}", q.join("&")));
    assert_eq!(errors.len(), 2, "{errors:?}");
    assert!(errors.iter().any(|e| e.contains("signal") && e.contains("p, q, v, w")), "{errors:?}");
    assert!(errors.iter().any(|e| e.contains("step")), "{errors:?}");
    assert_eq!(v.signal, "p");
    let (network, _, _, errors) = page_from_query("?view=nope");
    assert!(!network && errors.len() == 1 && errors[0].contains("not modes or network"), "{errors:?}");
    let (network, _, v, errors) = page_from_query("?view=network&spec=%7Bnot");
    assert!(network && errors.len() == 1, "{errors:?}");
    assert_eq!(v.preset, NETWORK_PRESETS[1].name, "the default network is shown instead");
}

#[test]
fn the_selection_stays_on_the_nearest_pole_and_starts_on_one_of_interest() {
    let mut v = NetView::default();
    v.compute_now(clock);
    let Some(Ok(now)) = &v.now else { panic!("the default network solves") };
    let z = now.eigs[now.eigs.len() / 2];
    let m = now.modes.iter().find(|m| m.freq_hz < 300.0 || m.eigenvalue[0] >= 0.0).or(now.modes.first()).unwrap();
    let want = Complex64::new(m.eigenvalue[0], m.eigenvalue[1]);
    v.keep_selection();
    assert_eq!(v.selected, Some(want), "a pole of interest is selected by default");
    v.selected = Some(z + Complex64::new(1e-3, -1e-3));
    v.keep_selection();
    assert_eq!(v.selected, Some(z));
}
