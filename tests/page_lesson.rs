//! The lesson player's decisions (src/page/lesson/player.rs): the link
//! opens a lesson at a step and keeps it, keys move through the steps, a
//! step's state is the page's own view query, import adds a lesson, and
//! the panel's attributes say whether the claim holds.

use hvc::page::lesson::{builtin, check_step, LessonLink, LessonProblem, Move, Player};
use hvc::page::network::view::page_from_query;

fn open(q: &str) -> Player {
    let link = LessonLink::from_query(q).expect("a lesson link").expect("readable");
    Player::open(builtin().unwrap(), &link).unwrap()
}

#[test]
fn a_link_opens_the_lesson_at_its_step_and_the_step_survives_the_round_trip() {
    let p = open("?lesson=gfm-for-a-weak-feeder&step=4&present=1");
    assert_eq!((p.current().name.as_str(), p.step, p.present), ("gfm-for-a-weak-feeder", 3, true));
    let again = open(&p.link().to_query());
    assert_eq!((again.lesson, again.step, again.present), (p.lesson, p.step, true));
    // No lesson key: the ordinary view link; a step past the end: the last step.
    assert!(LessonLink::from_query("preset=paper-demo&zg=0.8").is_none());
    let last = open("lesson=sg-led-grid&step=99");
    assert_eq!(last.step + 1, last.current().steps.len());
    assert!(LessonLink::from_query("lesson=sg-led-grid&step=zero").unwrap().unwrap_err().contains("step"));
    let none =
        Player::open(builtin().unwrap(), &LessonLink { name: "nope".into(), step: 1, present: false, file: None });
    assert!(none.unwrap_err().contains("reading-a-pole-map"));
}

#[test]
fn arrows_and_clicker_keys_walk_every_step_and_stop_at_the_ends() {
    let mut p = open("lesson=reading-a-pole-map");
    let n = p.current().steps.len();
    assert!(!p.go(Move::from_key("PageUp").unwrap()), "already at the first step");
    let mut seen = vec![p.state_query().to_string()];
    for _ in 1..n {
        assert!(p.go(Move::from_key("ArrowRight").unwrap()));
        seen.push(p.state_query().to_string());
    }
    assert!(!p.go(Move::from_key("PageDown").unwrap()), "already at the last step");
    assert_eq!(p.step, n - 1);
    assert!(p.go(Move::from_key("ArrowLeft").unwrap()));
    assert_eq!(p.step, n - 2);
    assert_eq!(Move::from_key("Enter"), None);
    // The states change as the lesson moves on (the plots with them).
    assert!(seen.windows(2).any(|w| w[0] != w[1]));
}

#[test]
fn a_steps_state_is_read_by_the_pages_own_codec_exactly() {
    let p = open("lesson=weak-and-stiff-grids&step=3");
    let (is_net, st, _, errors) = page_from_query(p.state_query());
    assert!(!is_net && errors.is_empty(), "{errors:?}");
    assert_eq!((st.preset.as_str(), st.sc.zg), ("fig-5-7", 0.8));
    let p = open("lesson=gfm-for-a-weak-feeder&step=6");
    let (is_net, _, v, errors) = page_from_query(p.state_query());
    assert!(is_net && errors.is_empty(), "{errors:?}");
    assert_eq!(v.spec().get_param("devices.gfm.S").unwrap(), 800.0);
}

#[test]
fn the_panel_says_whether_the_claim_holds_and_offers_the_way_back() {
    let mut p = open("lesson=gfm-for-a-weak-feeder&step=1");
    let check = check_step(&p.current().steps[0]).unwrap();
    let attrs = p.panel_attrs(Some(&check));
    let get = |k: &str| attrs.iter().find(|a| a.0 == k).unwrap().1.clone();
    assert_eq!(
        (get("data-lesson"), get("data-step"), get("data-steps"), get("data-claim")),
        ("gfm-for-a-weak-feeder".into(), "1".into(), "8".into(), "holds".into())
    );
    let html = p.panel_html(Some(&check));
    assert!(
        html.contains("The tool confirms: unstable") || html.contains("The tool confirms: dominant mode +53.9"),
        "{html}"
    );
    assert!(!html.contains("lesson-back"));
    let mut wrong = check.clone();
    wrong.holds = false;
    assert_eq!(p.panel_attrs(Some(&wrong)).iter().find(|a| a.0 == "data-claim").unwrap().1, "fails");
    assert!(p.panel_html(Some(&wrong)).contains("but the tool computes"));
    assert_eq!(p.panel_attrs(None).iter().find(|a| a.0 == "data-claim").unwrap().1, "none");
    p.on_state = false;
    assert!(p.panel_html(None).contains("id=\"lesson-back\""));
    p.go(Move::Next);
    assert!(p.on_state, "a new step applies its state");
}

#[test]
fn an_imported_lesson_opens_and_a_taken_name_is_refused() {
    let mut p = open("lesson=sg-led-grid");
    let text = r#"{"name": "mine", "title": "Mine", "audience": "a class", "steps": [
        {"title": "One", "state": "view=network&net=net-ring", "text": "The ring.", "claim": {"kind": "stable"}}]}"#;
    p.import("mine.json", text).unwrap();
    assert_eq!((p.current().name.as_str(), p.step), ("mine", 0));
    assert!(p.choose("sg-led-grid") && p.current().name == "sg-led-grid");
    let e = p.import("again.json", text).unwrap_err();
    assert_eq!(e.problem, LessonProblem::Duplicate { name: "mine".into() });
    // A file cut short is named by its label; one that reads as JSON by its name.
    let e = p.import("bad.json", "{\"name\": \"x\"").unwrap_err();
    assert_eq!(e.lesson, "bad.json");
    let e = p.import("bad.json", "{\"name\": \"x\", \"steps\": 3}").unwrap_err();
    assert_eq!((e.lesson.as_str(), e.field.as_str()), ("x", "steps"));
    assert_eq!(p.lessons.len(), 5, "nothing was added");
}

/// A user's lesson file: one step on paper-demo (the docs' example shape).
fn user_lesson(name: &str, text: &str, steps: usize) -> String {
    let step = format!(
        r#"{{"title": "Weak grid", "state": "preset=paper-demo&modes=GFL", "point": "pole-map", "text": "{text}", "claim": {{"kind": "stable", "mode": "GFL"}}}}"#
    );
    let steps = vec![step; steps].join(",");
    format!(r#"{{"name": "{name}", "title": "My lesson", "audience": "a class", "steps": [{steps}]}}"#)
}

#[test]
fn a_lesson_links_step_is_its_own_key_and_old_step_links_still_open() {
    let p = open("lesson=reading-a-pole-map&step=2");
    let q = p.link().to_query();
    assert!(q.contains("lesson-step=2") && !q.contains("&step="), "{q}");
    assert_eq!(open(&q).step, 1);
    // The network view's time-domain step is not the lesson's: no error, step 1.
    let link = LessonLink::from_query("lesson=reading-a-pole-map&step=trip:L1").unwrap().unwrap();
    assert_eq!(link.step, 1);
    let link = LessonLink::from_query("lesson=reading-a-pole-map&step=to:0.5&lesson-step=3").unwrap().unwrap();
    assert_eq!(link.step, 3);
    let bad = LessonLink::from_query("lesson=reading-a-pole-map&lesson-step=0").unwrap().unwrap_err();
    assert!(bad.contains("lesson-step"), "{bad}");
}

#[test]
fn an_imported_lesson_travels_in_its_link_and_opens_at_the_same_step() {
    let mut p = open("lesson=reading-a-pole-map");
    assert!(p.link().file.is_none(), "a built-in lesson's link names it only");
    p.import("mine.json", &user_lesson("my-weak-grid", "GFL on a weak grid.", 3)).unwrap();
    assert!(p.go(Move::Next));
    let q = p.share_query().expect("a short lesson fits a link");
    assert!(q.contains("lesson-file="), "{q}");
    // Another copy of the page, with only the built-in lessons, opens it.
    let again = open(&q);
    assert_eq!((again.current().name.as_str(), again.step), ("my-weak-grid", 1));
    assert_eq!(again.current(), p.current());
    // A damaged link is a sentence, not a panic.
    let broken = q.replace("lesson-file=", "lesson-file=%%");
    assert!(LessonLink::from_query(&broken).unwrap().unwrap_err().contains("lesson-file"));
}

#[test]
fn a_lesson_too_long_for_a_link_is_refused_with_a_sentence() {
    let mut p = open("lesson=reading-a-pole-map");
    let long = "A long sentence about the weak grid and its poles, written out in full. ".repeat(3);
    p.import("long.json", &user_lesson("long-one", long.trim(), 40)).unwrap();
    let why = p.share_query().unwrap_err();
    assert!(why.contains("characters") && why.contains("share its file"), "{why}");
}

#[test]
fn importing_a_bad_lesson_file_names_the_lesson_the_step_and_the_field() {
    let mut p = open("lesson=reading-a-pole-map");
    let bad = user_lesson("mine", "Text.", 2).replacen(r#""kind": "stable""#, r#""kind": "stabel""#, 1);
    let e = p.import("mine.json", &bad).unwrap_err().to_string();
    assert!(e.contains("lesson \"mine\"") && e.contains("step 1") && e.contains("claim"), "{e}");
    assert_eq!(p.lessons.len(), builtin().unwrap().len(), "nothing added");
}
