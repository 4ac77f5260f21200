//! The four-mode view's readouts as data: verdicts, least-damped modes,
//! boundaries and their attributes, pending loci and failures said once.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::params::Params;
use hvc::page::compute::{locus, now, Locus, Now};
use hvc::page::readouts::{readouts, say_once, Boundary, ModeResults, Verdict};
use hvc::page::state::{PageState, LOCUS_POINTS};

#[test]
fn every_shown_mode_has_a_row_with_its_verdict_and_first_boundary() {
    let st = PageState::default_page();
    let results: Vec<(Result<Now, String>, Locus)> = Mode::PAPER
        .iter()
        .map(|(_, m)| {
            let p = Params::from_scenario(&st.scenario(*m)).unwrap();
            (now(&p), locus(&p, st.sweep.0, st.sweep.1, LOCUS_POINTS))
        })
        .collect();
    let key = st.model_key();
    let r = readouts(&st, |i| ModeResults { now: Some(&results[i].0), locus: Some(&results[i].1), key: &key });
    assert_eq!(r.rows.len(), st.shown_modes().len());
    assert!(r.said.is_empty() && !r.one_reason);
    for row in &r.rows {
        let (n, l) = (&results[row.index].0, &results[row.index].1);
        let n = n.as_ref().unwrap();
        assert_eq!(row.name, Mode::PAPER[row.index].0);
        match row.verdict {
            Verdict::Stable(re) => assert!(re < 0.0 && n.stable() && row.verdict.attr() == "true"),
            Verdict::Unstable(re) => assert!(re >= 0.0 && row.verdict.attr() == "false"),
            _ => panic!("{:?}", row.verdict),
        }
        assert!(!row.pending);
        let (zg, f) = row.crit_attrs();
        match &row.boundary {
            Boundary::Crossings(c) => {
                assert_eq!(c, &l.crossings);
                assert_eq!(zg, format!("{:.6}", c[0].zg));
                assert_eq!(f, format!("{:.4}", c[0].freq_hz));
            }
            Boundary::Throughout { points, .. } => assert!(*points == l.zgs.len() && zg.is_empty() && f.is_empty()),
            Boundary::Unknown => panic!("a locus was given"),
        }
    }
    // The paper's demo has a boundary in its sweep for some mode.
    assert!(r.rows.iter().any(|row| matches!(row.boundary, Boundary::Crossings(_))));
    // A locus for another model is shown as being recomputed.
    let r = readouts(&st, |i| ModeResults { now: Some(&results[i].0), locus: Some(&results[i].1), key: "old" });
    assert!(r.rows.iter().all(|row| row.pending));
    let r = readouts(&st, |_| ModeResults { now: None, locus: None, key: "" });
    assert!(r
        .rows
        .iter()
        .all(|row| row.verdict == Verdict::Unknown && row.boundary == Boundary::Unknown && !row.pending));
}

#[test]
fn one_failure_of_every_mode_is_said_once() {
    let st = PageState::default_page();
    let e: Result<Now, String> = Err("no operating point".into());
    let r = readouts(&st, |_| ModeResults { now: Some(&e), locus: None, key: "" });
    assert!(r.one_reason);
    assert_eq!(r.said.len(), 1);
    assert!(r.said[0].0.starts_with("Every shown mode ("), "{:?}", r.said);
    assert!(r.rows.iter().all(|row| row.verdict.attr() == "error"));
    let errs = [("GFM", "a".to_string()), ("GFL", "b".to_string()), ("HYB", "a".to_string())];
    assert_eq!(say_once(&errs, 4), vec![("GFM and HYB".to_string(), "a".to_string()), ("GFL".into(), "b".into())]);
}

#[test]
fn a_dq_frequency_is_tagged_with_its_abc_frame_pair() {
    let t = hvc::page::readouts::hz_dq_abc(22.4, 50.0);
    assert!(t.starts_with("22.40 Hz") && t.contains("dq") && t.contains("abc 27.6 / 72.4 Hz"), "{t}");
    // A dq frequency above the fundamental folds: |50 - 60| = 10.
    assert!(hvc::page::readouts::hz_dq_abc(60.0, 50.0).contains("abc 10.0 / 110.0 Hz"));
    // A non-oscillatory pole has no pair.
    assert!(!hvc::page::readouts::hz_dq_abc(0.0, 50.0).contains("abc"));
}

#[test]
fn the_scr_readout_says_it_ignores_rg_and_gives_the_impedance_form() {
    use hvc::page::readouts::{rg_pu, scr_text};
    assert_eq!(scr_text(0.8, 0.0), "SCR = 1/Zg = 1.250");
    let t = scr_text(0.7, 0.1);
    assert!(t.starts_with("SCR = 1/Zg = 1.429") && t.contains(&format!("{:.3}", 1.0 / 0.1f64.hypot(0.7))), "{t}");
    let mut st = PageState::default_page();
    st.sc.rg_pu = Some(0.05);
    assert_eq!(rg_pu(&st), 0.05);
    st.sc.rg_pu = None;
    let p = Params::from_scenario(&st.scenario(Mode::GFL)).unwrap();
    assert_eq!(rg_pu(&st), p.line.rg / p.base.zbase);
}
