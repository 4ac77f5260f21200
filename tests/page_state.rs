//! The page's state, control catalogue, URL form and number parsing,
//! natively (they hold no DOM; the browser layer only wires them).

#[test]
fn number_boxes_explain_letters_negative_and_huge_values() {
    use hvc::page::catalogue::NUMS;
    let kpi = NUMS.iter().find(|s| s.id == "kpi").unwrap();
    assert_eq!(hvc::page::input::parse_number(" 12 ", kpi), Ok(12.0));
    for (bad, want) in [("abc", "not a number"), ("-1", "negative"), ("1e30", "out of range"), ("", "Enter a value")] {
        let msg = hvc::page::input::parse_number(bad, kpi).unwrap_err();
        assert!(msg.contains(want) && msg.contains("kpi"), "{bad:?} -> {msg}");
    }
}

#[test]
fn the_page_state_survives_its_url() {
    use hvc::page::state::PageState;
    let mut st = PageState::from_preset("weak-grid").unwrap();
    st.sc.zg = 0.55;
    st.sc.ctrl.kpi = 10.0;
    st.shown = [true, false, false, true];
    st.bode = "qq".into();
    let q = st.to_query();
    assert!(q.starts_with("preset=weak-grid"), "{q}");
    let (back, errors) = PageState::from_query(&format!("?{q}"));
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(back, st);
    let (_, errors) = PageState::from_query("?zg=abc&nope=1&modes=XYZ&preset=zzz");
    assert_eq!(errors.len(), 4, "{errors:?}");
}

#[test]
fn log_sliders_map_both_ways() {
    use hvc::page::catalogue::Slider;
    let s = Slider::Log { min: 0.1, max: 1e5, zero: true };
    assert_eq!(s.value_at(0.0), 0.0);
    assert_eq!(s.value_at(1000.0), 1e5);
    let pos = s.pos_of(1278.0);
    assert!((s.value_at(pos) / 1278.0 - 1.0).abs() < 0.02);
}

#[test]
fn gain_units_follow_the_unit_choice() {
    use hvc::page::catalogue::NUMS;
    use hvc::page::state::PageState;
    let mut st = PageState::from_preset("paper-demo").unwrap();
    let kpi = NUMS.iter().find(|s| s.id == "kpi").unwrap();
    let mp = NUMS.iter().find(|s| s.id == "mp").unwrap();
    assert_eq!(kpi.unit_in(&st), "V/A");
    st.sc.ctrl.loop_units = hvc::model::options::Units::Pu;
    assert_eq!(kpi.unit_in(&st), "pu");
    assert_ne!(mp.unit_in(&st), "pu", "the droop has its own units choice");
}

#[test]
fn a_slider_reads_its_value_with_its_unit_in_the_units_chosen() {
    use hvc::page::catalogue::NUMS;
    use hvc::page::state::PageState;
    let mut st = PageState::from_preset("paper-demo").unwrap();
    let by = |id: &str| NUMS.iter().find(|s| s.id == id).unwrap();
    assert_eq!(by("zg").value_text(&st, 0.7), "0.7 pu");
    assert_eq!(by("kpi").value_text(&st, 12.0), "12 V/A");
    assert_eq!(by("rg").value_text(&st, 0.5), "0.5 ohm");
    st.sc.ctrl.loop_units = hvc::model::options::Units::Pu;
    assert_eq!(by("kpi").value_text(&st, 0.3), "0.3 pu", "the unit follows the units choice");
    // Every control with a unit says it; none says an HTML entity or tag.
    for s in NUMS {
        let t = s.value_text(&st, 1.5);
        assert!(t.starts_with("1.5"), "{}: {t}", s.id);
        assert!(!t.contains('&') && !t.contains('<'), "{}: {t}", s.id);
        if !s.unit_in(&st).is_empty() {
            assert!(t.len() > "1.5 ".len(), "{} has a unit but reads {t:?}", s.id);
        }
    }
}

#[test]
fn zg_box_accepts_numbers_in_range_and_explains_everything_else() {
    assert_eq!(hvc::page::input::parse_zg(" 0.7 "), Ok(0.7));
    assert_eq!(hvc::page::input::parse_zg("2"), Ok(2.0));
    // A decimal comma is read as in every page box (issue 18).
    assert_eq!(hvc::page::input::parse_zg("0,7"), Ok(0.7));
    for bad in ["", "abc", "0,7,1", "1,000.5", "NaN", "inf", "-0.5", "0", "2.5", "1e9"] {
        let msg = hvc::page::input::parse_zg(bad).unwrap_err();
        assert!(msg.len() > 20 && msg.contains("pu"), "{bad:?} -> {msg}");
    }
}

#[test]
fn every_page_preset_survives_its_url_and_is_a_valid_scenario() {
    use hvc::page::state::{PageState, PAGE_PRESETS};
    for (name, _) in PAGE_PRESETS {
        let st = PageState::from_preset(name).unwrap();
        for (_, _, mode) in st.shown_modes() {
            st.scenario(mode).validate().unwrap_or_else(|e| panic!("{name}: {e}"));
        }
        let (back, errors) = PageState::from_query(&st.to_query());
        assert!(errors.is_empty(), "{name}: {errors:?}");
        assert_eq!(back, st, "{name}");
    }
}

#[test]
fn every_control_reads_back_what_it_sets_and_its_slider_covers_its_default() {
    use hvc::page::catalogue::{Slider, NUMS};
    use hvc::page::state::PageState;
    let st0 = PageState::default_page();
    for s in NUMS {
        let v = (s.get)(&st0);
        assert!(v >= s.min && v <= s.max, "{}: default {v} outside [{}, {}]", s.id, s.min, s.max);
        // A value inside the range, different from the default where possible.
        let target = if v == s.max { s.min } else { (v + s.max) / 2.0 };
        let target =
            if let Slider::Log { .. } = s.slider { hvc::page::catalogue::round_sig(target, 3) } else { target };
        let mut st = st0.clone();
        (s.set)(&mut st, target);
        if s.id != "scr" {
            assert!(
                ((s.get)(&st) - target).abs() <= 1e-12 * target.abs().max(1.0),
                "{}: set {target}, got {}",
                s.id,
                (s.get)(&st)
            );
        }
    }
}

#[test]
fn garbage_urls_never_panic_and_keep_a_valid_scenario() {
    use hvc::model::mode::Mode;
    use hvc::page::state::PageState;
    for q in [
        "",
        "?",
        "&&&",
        "=",
        "preset",
        "zg=%",
        "zg=%zz",
        "kpi=1e400",
        "modes=,,,",
        "full=",
        "%E2%80",
        "preset=%00",
        "zg=0.7&zg=abc",
    ] {
        let (st, _) = PageState::from_query(q);
        st.scenario(Mode::GFL).validate().unwrap_or_else(|e| panic!("{q:?}: {e}"));
    }
}

#[test]
fn sliders_never_panic_on_nan_or_reversed_ranges() {
    use hvc::page::catalogue::Slider;
    for s in [
        Slider::Lin { min: f64::NAN, max: f64::NAN, step: 1.0 },
        Slider::Lin { min: 2.0, max: 1.0, step: 1.0 },
        Slider::Log { min: f64::NAN, max: 1.0, zero: false },
        Slider::Log { min: 0.0, max: -1.0, zero: true },
    ] {
        for v in [f64::NAN, 0.5, -1.0, f64::INFINITY] {
            let p = s.pos_of(v);
            assert!(p.is_finite() || v.is_nan(), "{s:?} {v} -> {p}");
        }
    }
}

#[test]
fn vff_and_dec_are_switches_whose_url_keeps_the_number_a_fraction_included() {
    use hvc::page::catalogue::NUMS;
    use hvc::page::state::PageState;
    use hvc::page::switch::{switch_note, switch_on};
    let switches: Vec<&str> = NUMS.iter().filter(|s| s.is_switch()).map(|s| s.id).collect();
    assert_eq!(switches, ["vff", "dec"], "the on/off features, and no gain");
    // Off round-trips as 0, on as 1.
    let mut st = PageState::from_preset("paper-demo").unwrap();
    assert_eq!(st.sc.ctrl.vff, 1.0, "paper-demo has the feed-forward on");
    st.sc.ctrl.vff = 0.0;
    let (back, errors) = PageState::from_query(&format!("?{}", st.to_query()));
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!((back.sc.ctrl.vff, switch_on(back.sc.ctrl.vff)), (0.0, false));
    // A link with a fraction is accepted and kept, shown as on with a note.
    let (half, errors) = PageState::from_query("?preset=paper-demo&vff=0.5");
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(half.sc.ctrl.vff, 0.5);
    assert!(switch_on(0.5) && switch_note("vff", 0.5).contains("0.5"));
    assert!(switch_note("vff", half.sc.ctrl.dec).is_empty(), "dec is 0 or 1");
}
