//! What the time-domain plot shows, decided natively on real runs: a
//! limit cycle near the boundary (bounded, non-decaying, while the
//! linearisation after the step is unstable), a decaying run and a
//! diverging one, each with its verdict and its note, and the window the
//! plot zooms to around the step or the divergence.
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::mode::Mode;
use hvc::model::presets::preset;
use hvc::page::run::{decode_td, run_scenario, TdResult};
use hvc::page::td_notes::mode_note;
use hvc::page::td_view::{verdict, TdVerdict, TdWindow, AFTER_STEP_S, BEFORE_STEP_S};

/// paper-demo's GFL unit stepped from Zg 0.7 pu to `zg_to` at t = 1 s
/// (its boundary is Zg = 0.7436 pu).
fn gfl_step(zg_to: f64) -> TdResult {
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.step.zg_to = zg_to;
    let (head, data) = run_scenario(&sc).unwrap();
    decode_td(&head, &data).unwrap()
}

#[test]
fn just_past_the_boundary_the_gfl_unit_holds_a_limit_cycle_and_the_note_says_so() {
    let run = gfl_step(0.75);
    assert_eq!(run.diverged_at(), None);
    let (_, stable) = run.note.linear.expect("an equilibrium after the step");
    assert!(!stable, "the linearisation after the step is unstable");
    let TdVerdict::LimitCycle { freq_hz, amplitude } = verdict(&run.note, 0) else {
        panic!("not a limit cycle: {:?}", verdict(&run.note, 0));
    };
    // The swing is near the critical mode (38.9 Hz) and large, not noise.
    assert!((freq_hz - 38.5).abs() < 1.5, "{freq_hz} Hz");
    assert!(amplitude > 0.1 && amplitude < 0.5, "{amplitude} pu");
    // Measured on the waveform: half the swing of P over the last 0.2 s.
    let p: Vec<f64> = run.t.iter().zip(&run.series[0]).filter(|(t, _)| **t > 2.8).map(|(_, x)| x[0]).collect();
    let half = 0.5 * (p.iter().cloned().fold(f64::MIN, f64::max) - p.iter().cloned().fold(f64::MAX, f64::min));
    assert!((amplitude - half).abs() < 0.05 * half, "{amplitude} vs the waveform's {half}");
    let note = mode_note("GFL", (1, 2, 3), &run.note);
    assert!(note.contains(&format!("limit cycle at {freq_hz:.2} Hz, amplitude {amplitude:.3} pu")), "{note}");
    assert!(!note.contains("growing"), "{note}");
}

#[test]
fn inside_the_boundary_the_run_decays_and_is_no_limit_cycle() {
    let run = gfl_step(0.72);
    assert_eq!(run.diverged_at(), None);
    assert_eq!(run.note.after.sustained, vec![None]);
    match verdict(&run.note, 0) {
        TdVerdict::Decaying { sigma, .. } => assert!(sigma < 0.0, "{sigma}"),
        v => panic!("not decaying: {v:?}"),
    }
    let note = mode_note("GFL", (1, 2, 3), &run.note);
    assert!(note.contains("decaying") && !note.contains("limit cycle"), "{note}");
}

#[test]
fn far_past_the_boundary_the_run_diverges_and_the_window_zooms_to_the_runaway() {
    let run = gfl_step(0.8);
    let td = run.diverged_at().expect("diverges");
    assert_eq!(verdict(&run.note, 0), TdVerdict::Diverged { t: td });
    assert_eq!(run.note.after.sustained, vec![None]);
    let (t0, t1) = (run.t[0], *run.t.last().unwrap());
    let t_step = run.note.after.t_step;
    assert_eq!(t_step, 1.0);
    // The runaway is a few tens of ms of a run of seconds ...
    assert!(td - t_step < 0.2 && t1 - t0 > 1.0, "diverged at {td} of {t0}..{t1}");
    // ... the divergence window shows it from just before the step to its end.
    let (lo, hi) = TdWindow::Divergence.range(t0, t1, t_step, Some(td)).unwrap();
    assert_eq!((lo, hi), (t_step - BEFORE_STEP_S, td.min(t1)));
    assert!(hi - lo < 0.25 * (t1 - t0));
    // The step window ends with the run when the run ends first.
    let (slo, shi) = TdWindow::Step.range(t0, t1, t_step, Some(td)).unwrap();
    assert_eq!((slo, shi), (t_step - BEFORE_STEP_S, t1.min(t_step + AFTER_STEP_S)));
}

#[test]
fn the_windows_fall_back_to_the_whole_run_without_their_event() {
    assert_eq!(TdWindow::Whole.range(0.0, 3.0, 1.0, Some(1.1)), None);
    assert_eq!(TdWindow::Divergence.range(0.0, 3.0, 1.0, None), None);
    assert_eq!(TdWindow::Step.range(0.0, 3.0, 1.0, None), Some((0.95, 1.5)));
    // A late divergence: the last 0.3 s before it.
    assert_eq!(TdWindow::Divergence.range(0.0, 3.0, 1.0, Some(2.5)), Some((2.2, 2.5)));
    // A step after the end of the samples has no window.
    assert_eq!(TdWindow::Step.range(0.0, 3.0, 5.0, None), None);
    for w in [TdWindow::Whole, TdWindow::Step, TdWindow::Divergence] {
        assert_eq!(TdWindow::from_value(w.value()), w);
    }
    assert_eq!(TdWindow::from_value("nonsense"), TdWindow::Whole);
}
