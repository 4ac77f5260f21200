//! MODEL.md section 11: reference values from an independent
//! implementation. Critical Zg within 2e-3 pu, frequency within 1 %.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::modal::{closed_loop_eigenvalues, rightmost};
use hvc::analysis::sweep::{critical, grid, sweep};
use hvc::model::presets::{paper_sweep, preset};
use hvc::model::{Mode, Params};

fn params(pre: &str, mode: Mode) -> Params {
    Params::from_scenario(&preset(pre, mode).unwrap()).unwrap()
}

fn paper_critical(pre: &str, mode: Mode) -> Option<hvc::analysis::sweep::Critical> {
    let (from, to) = paper_sweep(mode);
    critical(&params(pre, mode), from, to, 141).unwrap()
}

#[test]
fn literal_gfl_loses_stability_at_0_8193_pu_near_0_94_hz() {
    let c = paper_critical("paper-literal", Mode::GFL).expect("a crossing");
    assert!((c.zg - 0.8193).abs() < 2e-3, "{c:?}");
    assert!((c.freq_hz - 0.94).abs() < 0.01 * 0.94 + 0.005, "{c:?}");
    assert!(c.loses_stability);
}

#[test]
fn literal_hyb_pll_is_unstable_everywhere_with_a_real_eigenvalue() {
    let p = params("paper-literal", Mode::HYB_PLL);
    for zg in grid(0.2, 0.9, 15) {
        let l = rightmost(&closed_loop_eigenvalues(&p.with_zg(zg)).unwrap()).unwrap();
        assert!(l.re > 0.0 && l.im == 0.0, "Zg {zg}: rightmost {l}");
    }
    assert!(paper_critical("paper-literal", Mode::HYB_PLL).is_none());
}

#[test]
fn literal_gfm_is_stable_over_the_paper_sweep_and_first_crosses_near_0_0314_pu_at_1056_hz() {
    assert!(paper_critical("paper-literal", Mode::GFM).is_none());
    let c = critical(&params("paper-literal", Mode::GFM), 0.2, 0.01, 400).unwrap().expect("a crossing below 0.14");
    assert!((c.zg - 0.0314).abs() < 2e-3, "{c:?}");
    assert!((c.freq_hz - 1056.0).abs() < 0.01 * 1056.0, "{c:?}");
}

#[test]
fn demo_gfl_loses_stability_at_0_7436_pu_near_38_91_hz() {
    let c = paper_critical("paper-demo", Mode::GFL).expect("a crossing");
    assert!((c.zg - 0.7436).abs() < 2e-3, "{c:?}");
    assert!((c.freq_hz - 38.91).abs() < 0.01 * 38.91, "{c:?}");
}

#[test]
fn demo_gfm_loses_stability_at_0_1450_pu_near_11_83_hz() {
    let c = paper_critical("paper-demo", Mode::GFM).expect("a crossing");
    assert!((c.zg - 0.1450).abs() < 2e-3, "{c:?}");
    assert!((c.freq_hz - 11.83).abs() < 0.01 * 11.83, "{c:?}");
    assert!(c.loses_stability, "stability is lost as Zg decreases");
}

#[test]
fn demo_hybrids_are_stable_throughout_the_paper_sweeps() {
    for mode in [Mode::HYB_PLL, Mode::HYB_DROOP] {
        let (from, to) = paper_sweep(mode);
        let s = sweep(&params("paper-demo", mode), &grid(from, to, 141));
        for p in &s.points {
            assert!(p.max_re().unwrap() < 0.0, "{mode} unstable at Zg {}", p.value);
        }
    }
}
