//! The generalised Nyquist verdict against the eigenvalue verdict.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::gnc::{gnc, GncError};
use hvc::analysis::modal::closed_loop_eigenvalues;
use hvc::analysis::sweep::{critical, grid};
use hvc::model::presets::{paper_sweep, preset};
use hvc::model::scenario::OpSpec;
use hvc::model::{Mode, Params};

fn rhp_count(p: &Params) -> i64 {
    closed_loop_eigenvalues(p).unwrap().iter().filter(|l| l.re > 0.0).count() as i64
}

/// Every point of the paper sweeps (both presets, all four modes), plus
/// points hugging each critical Zg: same verdict and the same number of
/// right-half-plane closed-loop poles.
#[test]
fn gnc_verdict_equals_the_eigenvalue_verdict_on_every_paper_sweep() {
    let mut checked = 0;
    let mut unstable = 0;
    for name in ["paper-demo", "paper-literal"] {
        for (label, mode) in Mode::PAPER {
            let p = Params::from_scenario(&preset(name, mode).unwrap()).unwrap();
            let (from, to) = paper_sweep(mode);
            let mut zgs = grid(from, to, 120);
            if let Some(c) = critical(&p, from, to, 200).unwrap() {
                let dir = (to - from).signum();
                zgs.extend([-3e-3, -3e-4, 3e-4, 3e-3].map(|d| c.zg + d * dir));
            }
            for zg in zgs {
                let pz = p.with_zg(zg);
                let want = rhp_count(&pz);
                let got = gnc(&pz, 400).unwrap_or_else(|e| panic!("{name} {label} Zg {zg}: {e}"));
                assert_eq!(got.z, want, "{name} {label} Zg {zg}: GNC Z = N + P = {} + {}", got.n, got.p);
                assert_eq!(got.stable, want == 0);
                checked += 1;
                unstable += (want > 0) as usize;
            }
        }
    }
    // The sweeps must exercise both verdicts, or the test proves little.
    assert!(checked > 900 && unstable > 50, "checked {checked}, unstable {unstable}");
}

#[test]
fn open_loop_unstable_devices_are_handled_by_p() {
    // The current-terminated GFL device has a real RHP pole (the PLL fed by
    // a capacitor): stability needs N = -P, i.e. counter-clockwise turns.
    let p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap();
    let r = gnc(&p, 400).unwrap();
    assert!(r.p >= 1, "P = {}", r.p);
    assert_eq!(r.n, -(r.p as i64));
    assert!(r.stable);
    assert!(r.locus.windows(2).all(|w| w[0].w < w[1].w));
}

#[test]
fn hyb_pll_exporting_is_unstable_in_both_views() {
    let p = Params::from_scenario(&preset("paper-literal", Mode::HYB_PLL).unwrap()).unwrap();
    let r = gnc(&p, 400).unwrap();
    assert!(!r.stable && r.z == rhp_count(&p));
}

#[test]
fn coarse_initial_grids_still_count_right() {
    // The adaptive refinement, not the initial grid, carries the count.
    for (name, mode, zg) in [("paper-demo", Mode::GFL, 0.8), ("paper-demo", Mode::GFM, 0.142)] {
        let p = Params::from_scenario(&preset(name, mode).unwrap()).unwrap().with_zg(zg);
        let want = rhp_count(&p);
        for n in [8, 20, 3000] {
            assert_eq!(gnc(&p, n).unwrap().z, want, "{name} {mode} n {n}");
        }
    }
}

#[test]
fn no_operating_point_is_a_typed_error() {
    let mut p = Params::from_scenario(&preset("paper-demo", Mode::GFL).unwrap()).unwrap().with_zg(5.0);
    p.op = OpSpec::PQ { p: 0.9, q: 0.0 };
    assert!(matches!(gnc(&p, 400), Err(GncError::Admittance(_))));
}
