//! What each numeric control shows for a page state
//! (`hvc::page::catalogue::ControlShown`): the page rewrites a control on a
//! preset or choice change only where this differs, so it must differ
//! exactly where the control's text, slider, unit or switch changes.

use hvc::model::options::Units;
use hvc::page::catalogue::{ControlShown, NUMS};
use hvc::page::html::fmt_num;
use hvc::page::state::PageState;

/// Ids of the controls whose shown texts differ between `a` and `b`.
fn rewritten(a: &PageState, b: &PageState) -> Vec<&'static str> {
    NUMS.iter().filter(|s| s.shown(a) != s.shown(b)).map(|s| s.id).collect()
}

fn control(id: &str) -> &'static hvc::page::catalogue::NumSpec {
    NUMS.iter().find(|s| s.id == id).unwrap()
}

#[test]
fn a_state_shows_what_the_page_writes_into_each_control() {
    let st = PageState::from_preset("paper-demo").unwrap();
    for s in NUMS.iter().filter(|s| !s.is_switch()) {
        let v = (s.get)(&st);
        let shown = s.shown(&st);
        assert_eq!(shown.number, fmt_num(v), "{}", s.id);
        assert_eq!(shown.slider, fmt_num(s.slider.pos_of(v)), "{}", s.id);
        assert_eq!(shown.value_text, s.value_text(&st, v), "{}", s.id);
        assert_eq!(shown.unit, s.unit_in(&st), "{}", s.id);
        assert!(shown.switch.is_none(), "{}", s.id);
    }
    // A log slider's position is not its value.
    let kpi = control("kpi").shown(&st);
    assert_ne!(kpi.slider, kpi.number);
}

#[test]
fn one_changed_gain_rewrites_only_its_own_control() {
    let a = PageState::from_preset("paper-demo").unwrap();
    let mut b = a.clone();
    b.sc.ctrl.kpi *= 2.0;
    assert_eq!(rewritten(&a, &b), ["kpi"]);
    assert_eq!(rewritten(&a, &a.clone()), Vec::<&str>::new(), "an unchanged state rewrites nothing");
}

#[test]
fn gain_units_in_pu_rewrite_the_loop_gains_units_and_screen_reader_texts() {
    let a = PageState::from_preset("paper-demo").unwrap();
    let mut b = a.clone();
    b.sc.ctrl.loop_units = Units::Pu;
    assert_eq!(rewritten(&a, &b), ["kpi", "kii", "kpv", "kiv"]);
    let kpi = control("kpi");
    let (si, pu) = (kpi.shown(&a), kpi.shown(&b));
    assert_eq!((si.unit, pu.unit), ("V/A", "pu"));
    assert!(pu.value_text.ends_with(" pu") && !si.value_text.ends_with(" pu"), "{si:?} {pu:?}");
}

#[test]
fn a_switch_shows_its_box_and_a_note_only_for_a_fraction() {
    let mut st = PageState::from_preset("paper-demo").unwrap();
    let s = NUMS.iter().find(|s| s.is_switch()).expect("the page has switches");
    (s.set)(&mut st, 1.0);
    let on = s.shown(&st);
    assert_eq!(on.switch, Some((true, String::new())));
    let texts = ControlShown {
        number: String::new(),
        slider: String::new(),
        value_text: String::new(),
        unit: "",
        switch: on.switch.clone(),
    };
    assert_eq!(on, texts, "a switch has no number box, slider or unit");
    (s.set)(&mut st, 0.0);
    assert_eq!(s.shown(&st).switch, Some((false, String::new())));
    (s.set)(&mut st, 0.5);
    let half = s.shown(&st);
    let (checked, note) = half.switch.unwrap();
    assert!(checked && note.contains("0.5"), "{note}");
}

#[test]
fn a_preset_change_rewrites_the_controls_its_values_change_and_no_other() {
    let a = PageState::from_preset("paper-demo").unwrap();
    let b = PageState::from_preset("strong-grid").unwrap();
    let ids = rewritten(&a, &b);
    // strong-grid is paper-demo at a stronger grid: Zg and its SCR move
    // (and the step's target Zg), the gains stay.
    for id in ["zg", "scr"] {
        assert!(ids.contains(&id), "{id} not rewritten: {ids:?}");
    }
    for id in ["kpi", "kii", "kp-pll", "mp"] {
        assert!(!ids.contains(&id), "{id} rewritten: {ids:?}");
    }
    for s in NUMS {
        assert_eq!(ids.contains(&s.id), (s.get)(&a) != (s.get)(&b), "{}", s.id);
    }
}
