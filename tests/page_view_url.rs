//! The four-mode view's URL holds the stability map's axes, ranges and
//! metric and the clicked pole besides the model, and the share button's
//! sentence says where a link from a local file works.
#![cfg(not(target_arch = "wasm32"))]

use hvc::page::design::request_for;
use hvc::page::design_view::{MapChoice, MapSelect};
use hvc::page::selection::Selection;
use hvc::page::state::PageState;
use hvc::page::view_url::{share_message, ViewSettings};
use hvc::plot::stability_map::ColourBy;
use num_complex::Complex64;

#[test]
fn the_map_axes_metric_and_clicked_pole_survive_the_link() {
    let st = PageState::default_page();
    let mut choice = MapChoice::default();
    choice.request_now(&st);
    assert!(choice.select(&st, MapSelect::Mode, "0"));
    assert!(choice.select(&st, MapSelect::Y, "kpv"));
    choice.set_ranges(&st, (0.1, 0.6), (0.01, 0.09)).unwrap();
    choice.select(&st, MapSelect::Metric, "zeta");
    let pole = Selection { mode: 0, pole: Complex64::new(-12.5, 140.25), picked: true };
    let q = format!("{}&{}", st.to_query(), ViewSettings::of(&choice, Some(pole)).to_query());
    // The model's codec reads the same URL without complaint.
    let (back, errors) = PageState::from_query(&q);
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(back.to_query(), st.to_query());
    let (view, errors) = ViewSettings::from_query(&q);
    assert!(errors.is_empty(), "{errors:?}");
    let mut restored = MapChoice::default();
    view.apply_to(&mut restored);
    let (a, b) = (restored.request_now(&back), choice.request_now(&st));
    assert_eq!((a.mode, &a.x, &a.y), (b.mode, &b.x, &b.y), "the map's mode, axes and ranges");
    assert_eq!(restored.colour_by, Some(ColourBy::MinDamping));
    assert_eq!(view.pole, Some(pole));
}

#[test]
fn the_defaults_and_a_hovered_pole_add_nothing_to_the_url() {
    let st = PageState::default_page();
    let mut choice = MapChoice::default();
    choice.request_now(&st);
    let hovered = Selection { mode: 1, pole: Complex64::new(-3.0, 20.0), picked: false };
    assert_eq!(ViewSettings::of(&choice, Some(hovered)).to_query(), "");
    assert_eq!(request_for(&st, 1, "zg", "kp-pll").x.id, "zg");
}

#[test]
fn bad_view_values_are_sentences_not_panics() {
    for q in [
        "map=9:zg:0:1:10:kpv:0:1:10",
        "map=1:zg:0.1",
        "map=1:zg:0.1:0.1:10:kpv:0.01:0.05:10",
        "pole=1:x:2",
        "metric=hot",
    ] {
        let (v, errors) = ViewSettings::from_query(q);
        assert_eq!(errors.len(), 1, "{q}: {errors:?}");
        assert!(errors[0].starts_with("URL parameter "), "{}", errors[0]);
        assert_eq!(v, ViewSettings::default(), "{q}");
    }
}

#[test]
fn a_link_copied_from_a_local_file_says_where_it_works() {
    let local = share_message("file:", true);
    assert!(local.starts_with("Link copied.") && local.contains("where the file is hosted"), "{local}");
    assert!(local.contains("docs/publishing.md"), "{local}");
    let hosted = share_message("https:", true);
    assert!(!hosted.contains("file"), "{hosted}");
    assert!(share_message("https:", false).contains("address bar"));
}
