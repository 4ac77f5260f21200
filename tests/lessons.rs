//! Guided lessons (issue 22): the built-in lessons read, every claim in
//! them holds under the native core, a wrong claim fails and is named, and
//! every malformed file is a typed error naming the lesson, the step and
//! the field.

use hvc::page::lesson::format::{is_target, POINT_TARGETS};
use hvc::page::lesson::{builtin, check_step, Claim, Lesson, LessonProblem, BUILTIN_FILES};
use serde_json::{json, Value};
use std::process::Command;

fn feeder() -> Value {
    let text = BUILTIN_FILES.iter().find(|f| f.0.ends_with("gfm-for-a-weak-feeder.json")).unwrap().1;
    serde_json::from_str(text).unwrap()
}

fn read(v: &Value) -> Result<Lesson, hvc::page::lesson::LessonError> {
    Lesson::from_json("test.json", &v.to_string())
}

#[test]
fn at_least_three_builtin_lessons_of_at_least_five_steps_each_with_a_claim_per_step() {
    let all = builtin().expect("the built-in lessons read");
    assert!(all.len() >= 3, "{} lessons", all.len());
    for l in &all {
        assert!(l.steps.len() >= 5, "{} has {} steps", l.name, l.steps.len());
        assert!(l.steps.iter().all(|s| s.claim.is_some()), "{}: a step without a claim", l.name);
    }
    let names: Vec<&str> = all.iter().map(|l| l.name.as_str()).collect();
    for n in ["weak-and-stiff-grids", "reading-a-pole-map", "gfm-for-a-weak-feeder", "sg-led-grid"] {
        assert!(names.contains(&n), "{n} missing from {names:?}");
    }
}

#[test]
fn every_builtin_claim_holds_at_its_state() {
    for l in builtin().unwrap() {
        for (i, s) in l.steps.iter().enumerate() {
            let c = check_step(s).expect("a claim");
            assert!(c.holds, "{} step {}: {} -- computed {}", l.name, i + 1, c.claim, c.computed);
        }
    }
}

#[test]
fn a_claim_moved_to_a_wrong_range_fails_with_the_computed_value() {
    // The GFM rating boundary of net-feeder is 844 VA; claim it at 500-600.
    let mut v = feeder();
    let k = v["steps"].as_array().unwrap().iter().position(|s| s["claim"]["kind"] == "critical").unwrap();
    v["steps"][k]["claim"]["within"] = json!([500.0, 600.0]);
    let l = read(&v).expect("still a valid lesson");
    let c = check_step(&l.steps[k]).unwrap();
    assert!(!c.holds);
    assert!(c.computed.contains("devices.gfm.S = 844.4"), "{}", c.computed);
    // The network stable where the lesson says unstable: fails too.
    v["steps"][0]["claim"] = json!({"kind": "stable"});
    let c = check_step(&read(&v).unwrap().steps[0]).unwrap();
    assert!(!c.holds && c.computed.starts_with("unstable, dominant mode +53.9"), "{}", c.computed);
}

#[test]
fn unknown_keys_and_claim_kinds_name_the_lesson_the_step_and_the_field() {
    let mut v = feeder();
    v["steps"][2]["colour"] = json!("red");
    let e = read(&v).unwrap_err();
    assert_eq!((e.lesson.as_str(), e.step), ("gfm-for-a-weak-feeder", Some(3)));
    assert!(
        matches!(&e.problem, LessonProblem::Syntax { message } if message.contains("unknown field `colour`")),
        "{e}"
    );

    let mut v = feeder();
    v["steps"][1]["claim"] = json!({"kind": "wobbly"});
    let e = read(&v).unwrap_err();
    assert_eq!((e.step, e.field.as_str()), (Some(2), "claim.kind"));
    assert!(e.to_string().contains("unknown variant `wobbly`"), "{e}");

    let mut v = feeder();
    v["steps"][0]["claim"]["within"] = json!([36.0]);
    let e = read(&v).unwrap_err();
    // serde reads an internally tagged claim as a whole: the field is the claim, the message says what.
    assert_eq!((e.step, e.field.as_str()), (Some(1), "claim"), "{e}");
    assert!(e.to_string().contains("expected an array of length 2"), "{e}");

    let mut v = feeder();
    v["audience"] = json!(7);
    let e = read(&v).unwrap_err();
    assert_eq!((e.step, e.field.as_str()), (None, "audience"), "{e}");
}

#[test]
fn a_bad_state_an_unknown_mode_or_target_are_errors_of_their_field() {
    let lesson = |state: &str, claim: Value, point: &str| {
        json!({"name": "t", "title": "T", "audience": "a class", "steps": [
            {"title": "one", "state": "preset=paper-demo", "text": "Fine."},
            {"title": "two", "state": state, "point": point, "text": "Some text.", "claim": claim}]})
    };
    let e =
        read(&lesson("preset=paper-demo&zg=banana", json!({"kind": "stable", "mode": "GFL"}), "pole-map")).unwrap_err();
    assert_eq!((e.step, e.field.as_str()), (Some(2), "state"));
    assert!(matches!(&e.problem, LessonProblem::BadState { why } if why.contains("zg")), "{e}");
    assert_eq!(
        e.to_string(),
        format!(
            "lesson \"t\", step 2, field \"state\": the view state is not usable: {}",
            match e.problem {
                LessonProblem::BadState { ref why } => why.clone(),
                _ => unreachable!(),
            }
        )
    );

    let e = read(&lesson("preset=fig-5-7", json!({"kind": "stable", "mode": "GFM"}), "pole-map")).unwrap_err();
    assert_eq!(e.problem, LessonProblem::ModeNotShown { mode: "GFM".into() });
    let e = read(&lesson("preset=fig-5-7", json!({"kind": "stable", "mode": "XYZ"}), "pole-map")).unwrap_err();
    assert_eq!(e.problem, LessonProblem::UnknownMode { mode: "XYZ".into() });
    let e = read(&lesson("preset=fig-5-7", json!({"kind": "stable"}), "pole-map")).unwrap_err();
    assert_eq!((e.field.as_str(), e.problem), ("claim.mode", LessonProblem::ModeNeeded));
    let e =
        read(&lesson("view=network&net=net-feeder", json!({"kind": "stable", "mode": "GFL"}), "pole-map")).unwrap_err();
    assert_eq!(e.problem, LessonProblem::ModeOnNetwork);
    let e = read(&lesson("view=network&net=net-feeder", json!({"kind": "leading-device", "device": "sg"}), "net-pf"))
        .unwrap_err();
    assert_eq!(e.problem, LessonProblem::UnknownDevice { device: "sg".into() });
    let e = read(&lesson("preset=fig-5-7", json!({"kind": "critical", "mode": "GFL", "within": [0.8, 0.7]}), "bode"))
        .unwrap_err();
    assert_eq!(e.problem, LessonProblem::BadRange { from: 0.8, to: 0.7 });
    let e = read(&lesson("preset=fig-5-7", json!({"kind": "stable", "mode": "GFL"}), "nowhere")).unwrap_err();
    assert_eq!((e.field.as_str(), e.problem), ("point", LessonProblem::UnknownTarget { id: "nowhere".into() }));
    assert!(read(&lesson("preset=fig-5-7", json!({"kind": "stable", "mode": "GFL"}), "row-zg")).is_ok());
}

#[test]
fn every_point_target_is_an_element_of_the_page() {
    let html = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/www/index.html")).unwrap();
    for id in POINT_TARGETS {
        assert!(html.contains(&format!("id=\"{id}\"")), "www/index.html has no #{id}");
    }
    assert!(is_target("row-kpv") && !is_target("row-nothing"));
}

#[test]
fn a_lesson_round_trips_through_its_json() {
    for l in builtin().unwrap() {
        let again = Lesson::from_json("again", &serde_json::to_string(&l).unwrap()).unwrap();
        assert_eq!(again, l);
    }
    assert!(matches!(
        serde_json::from_value::<Claim>(json!({"kind": "decays", "mode": "GFL", "extra": 1})),
        Err(e) if e.to_string().contains("unknown field `extra`")
    ));
}

#[test]
fn hvc_lessons_check_passes_and_fails_naming_the_claim() {
    let hvc = env!("CARGO_BIN_EXE_hvc");
    let ok = Command::new(hvc).args(["lessons", "--check"]).output().unwrap();
    assert_eq!(ok.status.code(), Some(0), "{}", String::from_utf8_lossy(&ok.stderr));
    let out: Value = serde_json::from_slice(&ok.stdout).unwrap();
    assert_eq!(out["failed"], 0);
    assert!(out["lessons"][0]["steps"][0]["computed"].is_string());

    let mut v = feeder();
    v["steps"][4]["claim"]["within"] = json!([500.0, 600.0]);
    let path = std::env::temp_dir().join(format!("hvc-lesson-{}.json", std::process::id()));
    std::fs::write(&path, v.to_string()).unwrap();
    let bad = Command::new(hvc).args(["lessons", "--check"]).arg(&path).output().unwrap();
    let _ = std::fs::remove_file(&path);
    assert_eq!(bad.status.code(), Some(1));
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(
        err.contains("lesson \"gfm-for-a-weak-feeder\", step 5")
            && err.contains("within [500, 600]")
            && err.contains("844.4"),
        "{err}"
    );
    // A file that does not read is exit status 2 with the field named.
    let broken = Command::new(hvc).args(["lessons", "--check", "/nonexistent/lesson.json"]).output().unwrap();
    assert_eq!(broken.status.code(), Some(2));
}
