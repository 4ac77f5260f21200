//! SimplusGT's default 4-bus case (preset `simplus-4bus`, MODEL.md section
//! 13) against what SimplusGT's own pole map shows
//! (`tests/fixtures/simplus-4bus/poles_figure100.csv`, digitised from its
//! Figure 100): every zoom-panel pole has an eigenvalue within 0.5 Hz and
//! vice versa, the global panel's clusters are there, 45 states with
//! exactly one reference mode, and the case is stable.

use hvc::analysis::modal::spectrum;
use hvc::analysis::network::modal::linearise_network;
use hvc::model::network::presets::network_preset;
use num_complex::Complex64;
use std::f64::consts::PI;

/// The zoom panel of Figure 100, Hz.
const WINDOW_RE: (f64, f64) = (-80.0, 20.0);
const WINDOW_IM: (f64, f64) = (-150.0, 150.0);

/// `(re, im)` in Hz and whether the row is from the global panel.
fn figure_poles() -> Vec<(f64, f64, bool)> {
    let text = std::fs::read_to_string(figure_file()).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with("re_hz"))
        .filter_map(|l| {
            let mut f = l.splitn(3, ',');
            let re: f64 = f.next()?.trim().parse().ok()?;
            let im: f64 = f.next()?.trim().parse().ok()?;
            let global = f.next().unwrap_or("").starts_with("GLOBAL");
            Some((re, im, global))
        })
        .collect()
}

/// A copy of `reference/simplus-4bus/poles_figure100.csv`.
fn figure_file() -> String {
    format!("{}/tests/fixtures/simplus-4bus/poles_figure100.csv", env!("CARGO_MANIFEST_DIR"))
}

/// The eigenvalues in Hz (`lambda / 2 pi`) and the reference mode's index.
fn poles_hz() -> (Vec<Complex64>, Option<usize>, usize) {
    let spec = network_preset("simplus-4bus").unwrap();
    let lin = linearise_network(&spec).unwrap();
    let sp = spectrum(&lin).unwrap();
    let n = lin.system.n;
    (sp.eigenvalues.iter().map(|l| l / (2.0 * PI)).collect(), sp.reference, n)
}

fn in_window(z: Complex64) -> bool {
    (WINDOW_RE.0..=WINDOW_RE.1).contains(&z.re) && (WINDOW_IM.0..=WINDOW_IM.1).contains(&z.im)
}

#[test]
fn every_zoom_panel_pole_has_an_eigenvalue_within_half_a_hertz_and_back() {
    let (eigs, _, _) = poles_hz();
    let fig: Vec<Complex64> =
        figure_poles().into_iter().filter(|p| !p.2).map(|(re, im, _)| Complex64::new(re, im)).collect();
    assert_eq!(fig.len(), 20, "the zoom panel has 20 markers");
    let nearest = |z: Complex64, set: &[Complex64]| set.iter().map(|w| (z - w).norm()).fold(f64::INFINITY, f64::min);
    for p in &fig {
        let d = nearest(*p, &eigs);
        assert!(d <= 0.5, "figure pole {p:.2} Hz: nearest eigenvalue {d:.3} Hz away");
    }
    let inside: Vec<Complex64> = eigs.iter().copied().filter(|z| in_window(*z)).collect();
    assert!(inside.len() >= 20, "{} eigenvalues in the window", inside.len());
    for z in &inside {
        let d = nearest(*z, &fig);
        assert!(d <= 0.5, "eigenvalue {z:.3} Hz has no figure pole within 0.5 Hz ({d:.3})");
    }
}

#[test]
fn the_global_panel_clusters_are_present() {
    let (eigs, _, _) = poles_hz();
    // Shunt poles (bus C against the lines and machines): Re within 1 %,
    // at the 50 Hz of the rotating frame.
    for (re, count) in [(-3.747e6, 1), (-3.0e6, 2), (-2.055e5, 1)] {
        let found = eigs.iter().filter(|z| z.im > 0.0 && ((z.re - re) / re).abs() < 0.01).count();
        assert!(found >= count, "{count} pole(s) near {re:e} Hz, found {found}");
        let hz = eigs.iter().find(|z| z.im > 0.0 && ((z.re - re) / re).abs() < 0.01).unwrap().im;
        assert!((hz - 50.0).abs() < 2.0, "the cluster at {re:e} Hz sits at {hz} Hz");
    }
    // The GFM's LCL resonances: Re within the figure's 7 kHz of 0.
    for im in [2079.4, 2182.2] {
        let found = eigs.iter().any(|z| (z.im - im).abs() < 5.0 && z.re.abs() < 7e3 && z.re < 0.0);
        assert!(found, "a resonance near +{im} Hz");
    }
}

#[test]
fn forty_five_states_one_reference_mode_and_stable() {
    let spec = network_preset("simplus-4bus").unwrap();
    let lin = linearise_network(&spec).unwrap();
    assert_eq!(lin.system.n, 45);
    let sp = spectrum(&lin).unwrap();
    let k = sp.reference.expect("a network without an infinite bus has a reference mode");
    assert!(sp.eigenvalues[k].norm() < 1e-8, "the reference mode sits at 0: {}", sp.eigenvalues[k]);
    // Exactly one: no other eigenvalue is anywhere near 0.
    let near_zero = sp.eigenvalues.iter().filter(|l| l.norm() < 1e-3).count();
    assert_eq!(near_zero, 1);
    assert_eq!(sp.counted().len(), 44);
    assert!(sp.stable(), "SimplusGT's default case is stable");
    // The modes list marks it, once, and puts it last.
    let modes = hvc::analysis::modal::modes(&lin, &sp.eigenvalues);
    assert_eq!(modes.iter().filter(|m| m.reference).count(), 1);
    assert!(modes.last().unwrap().reference);
    assert!(modes[0].eigenvalue[0] < 0.0, "the rightmost counted mode is in the left half plane");
}

#[test]
fn hvc_eig_reports_the_reference_mode_and_does_not_count_it() {
    let out = hvc::cli::run("eig", &["--preset".into(), "simplus-4bus".into()]).unwrap();
    assert_eq!(out["stable"], serde_json::json!(true));
    let r = out["reference_mode"].as_array().expect("reference_mode [re, im]");
    assert!(r[0].as_f64().unwrap().abs() < 1e-8 && r[1].as_f64().unwrap() == 0.0);
    let marked: Vec<_> = out["modes"].as_array().unwrap().iter().filter(|m| m["reference"] == true).collect();
    assert_eq!(marked.len(), 1);
    assert_eq!(out["states"].as_array().unwrap().len(), 45);
}

/// The numbers of the preset's sentence: the least-damped mode (the two
/// machines against each other) and the GFM droop boundary.
#[test]
fn the_preset_sentence_numbers_hold() {
    use hvc::analysis::network::modal::PathModel;
    use hvc::analysis::sweep::{critical_model, relative_tol};
    let spec = network_preset("simplus-4bus").unwrap();
    let lin = linearise_network(&spec).unwrap();
    let sp = spectrum(&lin).unwrap();
    let modes = hvc::analysis::modal::modes(&lin, &sp.eigenvalues);
    let swing = &modes[0];
    assert!((swing.eigenvalue[0] + 0.049).abs() < 0.001, "{:?}", swing.eigenvalue);
    assert!((swing.freq_hz - 2.75).abs() < 0.01);
    let by: Vec<&str> = swing.participation_by_device.iter().take(2).map(|p| p.0.as_str()).collect();
    assert!(by.contains(&"SG1") && by.contains(&"SG2"), "{by:?}");
    let m = PathModel { spec: &spec, path: "devices.GFM3.Dw" };
    let c = critical_model(&m, 0.01, 0.4, 40, relative_tol(0.01, 0.4)).unwrap().expect("a boundary in the range");
    assert!(c.loses_stability);
    assert!((c.value - 0.212).abs() < 0.001, "critical Dw {}", c.value);
    assert!((c.freq_hz - 21.1).abs() < 0.1, "{} Hz", c.freq_hz);
}
