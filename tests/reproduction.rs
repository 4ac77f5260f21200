#![cfg(not(target_arch = "wasm32"))]
//! The reproduction (issue 11): the claim table, the verdict rules, and the
//! physics behind the new verdicts (the HYB_PLL candidate, the cures that
//! hold only locally, the virtual resistance making the d axis current-like).

use hvc::analysis::modal::{closed_loop_eigenvalues, rightmost};
use hvc::analysis::sweep::{critical, grid};
use hvc::model::presets::{paper_sweep, preset};
use hvc::model::scenario::OpSpec;
use hvc::model::{Mode, Params};
use hvc::reproduce::evidence::{band, gather, variant, BandPoint, PRESETS};
use hvc::reproduce::table::{claim, Kind, CANDIDATE, CLAIMS, FIG2_ZG, LOW_BAND};
use hvc::reproduce::verdict::{applies, judge, relation_verdict, Verdict};
use num_complex::Complex64;
use std::sync::OnceLock;

fn evidence() -> &'static hvc::reproduce::evidence::Evidence {
    static EV: OnceLock<hvc::reproduce::evidence::Evidence> = OnceLock::new();
    EV.get_or_init(|| gather().expect("the reproduction's evidence computes"))
}

fn max_re(params: &Params, zg: f64) -> f64 {
    rightmost(&closed_loop_eigenvalues(&params.with_zg(zg)).unwrap()).unwrap().re
}

#[test]
fn the_table_agrees_with_the_presets_and_references_only_its_own_rows() {
    let mut ids: Vec<&str> = CLAIMS.iter().map(|c| c.id).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), CLAIMS.len(), "claim ids are unique");
    for c in CLAIMS {
        if let Some(m) = Mode::from_name(c.mode) {
            if let Some(sweep) = c.sweep() {
                assert_eq!(sweep, paper_sweep(m), "{}: the table's sweep is the presets' sweep", c.id);
            }
            if let Some(step) = c.step() {
                let sc = preset("paper-demo", m).unwrap();
                assert_eq!((step.zg_from, step.zg_to), (sc.zg, sc.step.zg_to), "{}: the presets' step", c.id);
            }
        }
        match c.kind {
            Kind::Experiment { simulated, .. } => {
                for id in simulated {
                    assert!(claim(id).freq_hz().is_some(), "{id} gives a frequency");
                }
            }
            Kind::Overcurrent { step_of } | Kind::CaptionScr { step_of } | Kind::StepTime { step_of } => {
                assert!(claim(step_of).step().is_some(), "{step_of} has a step");
            }
            _ => {}
        }
    }
}

#[test]
fn the_paper_numbers_appear_in_the_table_only() {
    // Every number of the paper the table holds, as it would be typed.
    let paper = [
        "38.8", "11.29", "38.1", "39.4", "11.08", "4.4", "95", "0.095", "0.011", "1500", "1.5 kW", "0.7", "0.8", "0.9",
        "0.15", "0.14",
    ];
    for (name, src) in [
        ("render.rs", include_str!("../src/reproduce/render.rs")),
        ("verdict.rs", include_str!("../src/reproduce/verdict.rs")),
        ("evidence.rs", include_str!("../src/reproduce/evidence.rs")),
        ("figures.rs", include_str!("../src/reproduce/figures.rs")),
    ] {
        for n in paper {
            let hit = src.match_indices(n).any(|(i, _)| {
                let before = src[..i].chars().last().unwrap_or(' ');
                let after = src[i + n.len()..].chars().next().unwrap_or(' ');
                !before.is_ascii_digit() && before != '.' && !after.is_ascii_digit()
            });
            assert!(!hit, "{name} writes the paper's number {n}; it belongs in table.rs");
        }
    }
}

fn flat_band(values: &[(f64, f64)]) -> Vec<BandPoint> {
    values
        .iter()
        .enumerate()
        .map(|(k, &(yp, sg))| BandPoint {
            f_hz: 0.1 * (k + 1) as f64,
            y_plus: Complex64::new(yp, 0.0),
            sigma: sg,
            ydd: sg,
            yqq: yp,
        })
        .collect()
}

#[test]
fn an_admittance_relation_names_the_metric_and_the_part_of_the_band_where_it_holds() {
    let b = flat_band(&[(1.0, 1.0); 4]);
    let (v, _, _) = relation_verdict(&flat_band(&[(2.0, 2.0); 4]), &b, 1.0);
    assert_eq!(v, Verdict::Reproduced);
    let (v, _, _) = relation_verdict(&flat_band(&[(0.5, 2.0); 4]), &b, 1.0);
    assert_eq!(v, Verdict::MetricDependent, "above in sigma_max only");
    let (v, yp, _) = relation_verdict(&flat_band(&[(0.5, 0.5), (2.0, 2.0), (2.0, 2.0), (0.5, 0.5)]), &b, 1.0);
    assert_eq!(v, Verdict::HoldsInPart);
    assert_eq!(yp.len(), 1);
    assert!((yp[0].0 - 0.2).abs() < 1e-12 && (yp[0].1 - 0.3).abs() < 1e-12, "{yp:?}");
    let (v, _, _) = relation_verdict(&flat_band(&[(0.5, 0.5); 4]), &b, 1.0);
    assert_eq!(v, Verdict::NotReproduced);
}

#[test]
fn no_verdict_says_reproduced_where_the_preset_was_tuned_to_the_claim() {
    let ev = evidence();
    let mut calibrated_seen = 0;
    for c in CLAIMS {
        for p in PRESETS {
            if !applies(c, p) {
                continue;
            }
            let o = judge(c, p, ev);
            if c.calibrated_by.contains(&p) {
                calibrated_seen += 1;
                assert_ne!(o.verdict, Verdict::Reproduced, "{} under {p}: {}", c.id, o.measured);
                assert_ne!(o.verdict, Verdict::FrequencyDiffers { calibrated: false }, "{} under {p}", c.id);
            }
            if c.mode == "HYB_PLL" && p != "paper-literal" && !matches!(c.kind, Kind::VoltagePiGiven { .. }) {
                assert!(o.label().contains("a law the paper does not have"), "{} under {p}: {}", c.id, o.label());
            }
        }
    }
    assert!(calibrated_seen >= 6, "the GFL and GFM boundaries and steps are calibrated");
    // The calibrated boundaries do match: paper-demo's GFL and GFM.
    for id in ["fig5-gfl", "fig6-gfm"] {
        assert_eq!(judge(claim(id), "paper-demo", ev).verdict, Verdict::MatchedByCalibration, "{id}");
    }
}

#[test]
fn every_claim_has_a_row_in_the_document() {
    let doc = hvc::reproduce::build().unwrap();
    for c in CLAIMS {
        assert!(doc.markdown.contains(c.text), "{} has no row", c.id);
    }
    assert!(!doc.markdown.contains("****"), "an empty bold mode");
}

#[test]
fn the_candidate_is_stable_over_the_sweep_and_above_gfm_with_positive_damping_at_low_frequency() {
    let cand = Params::from_scenario(&preset(CANDIDATE, Mode::HYB_PLL).unwrap()).unwrap();
    let (from, to) = paper_sweep(Mode::HYB_PLL);
    for zg in grid(from, to, 36) {
        assert!(max_re(&cand, zg) < -10.0, "candidate at Zg {zg}: {}", max_re(&cand, zg));
    }
    let gfm_sc = preset(CANDIDATE, Mode::GFM).unwrap();
    assert_eq!(gfm_sc.to_json(), preset("paper-demo", Mode::GFM).unwrap().to_json(), "GFM stays paper-demo");
    let gfm = Params::from_scenario(&gfm_sc).unwrap();
    let (c, g) = (band(&cand, FIG2_ZG, (0.1, 1.0)).unwrap(), band(&gfm, FIG2_ZG, (0.1, 1.0)).unwrap());
    for (a, b) in c.iter().zip(&g) {
        assert!(a.y_plus.norm() > 1.3 * b.y_plus.norm(), "at {} Hz: {} vs {}", a.f_hz, a.y_plus, b.y_plus);
        assert!(a.y_plus.re > 0.0, "positive damping at {} Hz: {}", a.f_hz, a.y_plus);
    }
    // Its limit: the ordering does not last; by 20 Hz GFM is above again.
    let (c, g) = (band(&cand, FIG2_ZG, (10.0, 20.0)).unwrap(), band(&gfm, FIG2_ZG, (10.0, 20.0)).unwrap());
    assert!(c.last().unwrap().y_plus.norm() < g.last().unwrap().y_plus.norm());
}

#[test]
fn a_virtual_resistance_makes_the_hybrid_d_axis_a_resistor_not_a_voltage_source() {
    // With rv, Vd_ref = Vd - rv (i_ld - Id0): where the voltage loop is stiff
    // the d axis is a resistance rv, |Ydd| = Zbase / rv in pu.
    let sc = preset("paper-demo", Mode::HYB_PLL).unwrap();
    let p = Params::from_scenario(&sc).unwrap();
    let b = band(&p, FIG2_ZG, LOW_BAND).unwrap();
    let expected = p.base.zbase / sc.ctrl.hpll.rv;
    for pt in &b {
        assert!((pt.ydd / expected - 1.0).abs() < 0.02, "at {} Hz |Ydd| {} vs Zbase/rv {}", pt.f_hz, pt.ydd, expected);
    }
    // Without rv (the literal gains) the d axis is stiff: far above 1/rv.
    let lit = Params::from_scenario(&preset("paper-literal", Mode::HYB_PLL).unwrap()).unwrap();
    assert!(band(&lit, FIG2_ZG, LOW_BAND).unwrap().iter().all(|pt| pt.ydd > 5.0));
}

#[test]
fn a_cure_that_is_stable_at_the_start_only_is_not_a_cure() {
    let mut sc = preset("paper-demo", Mode::HYB_PLL).unwrap();
    sc.ctrl.hpll.rv = 0.0;
    sc.ctrl.hpll.kqp = -0.02;
    let v = variant("kqp -0.02", sc).unwrap();
    assert!(v.at_from.as_ref().unwrap().re < 0.0, "stable at Zg 0.7");
    assert!(v.at_to.as_ref().unwrap().re > 0.0, "unstable at Zg 0.8");
    assert!(!v.stable_throughout && !v.is_cure());
    let c = v.critical.expect("a crossing in the sweep");
    assert!(c.loses_stability && c.zg > 0.7 && c.zg < 0.8, "{c:?}");
    // The paper-demo rv = 30 ohm holds over the sweep and the step.
    let v = variant("rv 30", preset("paper-demo", Mode::HYB_PLL).unwrap()).unwrap();
    assert!(v.is_cure(), "{}", v.step_text);
}

#[test]
fn hyb_pll_without_rv_is_unstable_when_importing_with_the_demo_gains_but_not_with_the_literal_ones() {
    let import = |name: &str, rv: Option<f64>| {
        let mut sc = preset(name, Mode::HYB_PLL).unwrap();
        if let Some(rv) = rv {
            sc.ctrl.hpll.rv = rv;
        }
        sc.op = OpSpec::PQ { p: -0.5, q: 0.0 };
        Params::from_scenario(&sc).unwrap()
    };
    let lit = import("paper-literal", None);
    assert!(critical(&lit, 0.2, 0.9, 141).unwrap().is_none() && max_re(&lit, 0.2) < 0.0);
    // MODEL.md section 11 (independent implementation): 0.648 pu, 108.7 Hz.
    let c = critical(&import("paper-demo", Some(0.0)), 0.2, 0.9, 141).unwrap().expect("a crossing");
    assert!((c.zg - 0.648).abs() < 2e-3 && (c.freq_hz / 108.7 - 1.0).abs() < 0.01, "{c:?}");
}

#[test]
fn an_unstable_starting_equilibrium_drifts_before_the_step_and_is_not_read_as_a_decay() {
    let ev = evidence();
    let v = ev.variants.iter().find(|v| v.label == "demo gains without rv").unwrap();
    assert!(v.at_from.as_ref().unwrap().re > 10.0);
    assert_eq!(v.step_fails, Some(true), "{}", v.step_text);
    assert!(v.step_text.contains("drifts"), "{}", v.step_text);
    assert!(!v.step_text.contains("decays"), "{}", v.step_text);
    // The stable paper-demo modes stay at rest before their step.
    for name in ["GFM", "GFL", "HYB_DROOP", "HYB_PLL"] {
        assert!(ev.get("paper-demo", name).step.pre_drift < 1e-6, "{name}");
    }
}

#[test]
fn the_smallest_rv_that_holds_over_the_sweep_is_a_boundary_of_the_sweep_verdict() {
    let ev = evidence();
    let rv = ev.rv_min.expect("paper-demo's rv holds");
    let mut sc = preset("paper-demo", Mode::HYB_PLL).unwrap();
    assert!(rv > 11.0 && rv < sc.ctrl.hpll.rv, "{rv}");
    let (from, to) = paper_sweep(Mode::HYB_PLL);
    let holds = |sc: &hvc::model::Scenario| {
        let p = Params::from_scenario(sc).unwrap();
        max_re(&p, from) < 0.0 && critical(&p, from, to, 141).unwrap().is_none()
    };
    sc.ctrl.hpll.rv = rv + 0.1;
    assert!(holds(&sc), "just above rv_min");
    sc.ctrl.hpll.rv = rv - 0.5;
    assert!(!holds(&sc), "below rv_min");
    // Below it the system is still stable where the step starts: a local cure.
    assert!(max_re(&Params::from_scenario(&sc).unwrap(), 0.7) < 0.0);
}

#[test]
fn hyb_pll_as_written_is_stable_on_a_strong_grid_and_unstable_across_the_papers_sweep() {
    // Issue 23 item 1: not "unstable whenever it exports", but a strong-grid
    // scheme: stable at Zg 0.1 pu, unstable at every point of 0.2-0.9 pu.
    let lit = preset("paper-literal", Mode::HYB_PLL).unwrap();
    assert!(lit.op.p() > 0.0, "exporting");
    assert_eq!((lit.ctrl.hpll.rv, lit.ctrl.hpll.kqp), (0.0, 0.0), "as written");
    let p = Params::from_scenario(&lit).unwrap();
    assert!(max_re(&p, 0.1) < 0.0, "stable at Zg 0.1: {}", max_re(&p, 0.1));
    let (from, to) = paper_sweep(Mode::HYB_PLL);
    for zg in grid(from, to, 15) {
        assert!(max_re(&p, zg) > 0.0, "unstable at Zg {zg}: {}", max_re(&p, zg));
    }
    // The document says so, and no longer says the general statement.
    let ev = evidence();
    let strong = &ev.hyb_pll_strong[0];
    assert!(strong.stable_at);
    let edge = strong.weaker.as_ref().expect("stability is lost before the sweep");
    assert!(edge.loses_stability && edge.zg > 0.1 && edge.zg < from, "{edge:?}");
    let doc = hvc::reproduce::build().unwrap().markdown;
    assert!(!doc.contains("whenever it exports"), "the false general statement is gone");
    assert!(doc.contains("strong-grid scheme"));
}

#[test]
fn a_verdict_names_the_added_law_it_rests_on_because_the_judge_takes_the_law_out() {
    let ev = evidence();
    // Without vff (eq. (3) as written) paper-demo's GFL crosses far earlier
    // on the sweep, at a lower frequency: the calibrated match rests on vff.
    let w = ev.without.iter().find(|w| w.preset == "paper-demo" && w.law == "vff").expect("vff taken out");
    let gfl = w.modes.iter().find(|m| m.name == "GFL").unwrap();
    assert_eq!(gfl.scenario.ctrl.vff, 0.0);
    let c = gfl.critical.as_ref().expect("GFL still crosses without vff");
    assert!(c.zg < 0.3 && c.freq_hz < 30.0, "{c:?}");
    let o = judge(claim("fig5-gfl"), "paper-demo", ev);
    assert_eq!(o.verdict, Verdict::MatchedByCalibration);
    assert!(o.rests_on_law("vff") && o.label().contains("rests on `vff`"), "{}", o.label());
    // Without the Q-V droop GFM no longer crosses on its sweep.
    let w = ev.without.iter().find(|w| w.preset == "paper-demo" && w.law == "nq").expect("nq taken out");
    let gfm = w.modes.iter().find(|m| m.name == "GFM").unwrap();
    assert!(gfm.critical.is_none() && gfm.start_rightmost.re < 0.0, "{:?}", gfm.critical);
    let o = judge(claim("fig6-gfm"), "paper-demo", ev);
    assert!(o.rests_on_law("nq") && o.rests_on_law("vff"), "{}", o.label());
    // Not a list: a verdict the law does not change carries no tag, and the
    // literal preset (no such law) is never re-judged.
    let o = judge(claim("fig6-hyb-droop"), "paper-demo", ev);
    assert!(o.rests_on.is_empty(), "{}", o.label());
    assert!(ev.without.iter().all(|w| w.preset != "paper-literal"));
    assert!(CLAIMS.iter().all(|c| judge(c, "paper-literal", ev).rests_on.is_empty()));
}

#[test]
fn a_comparison_that_follows_from_calibrated_claims_is_not_called_reproduced() {
    use hvc::reproduce::table::Claim;
    use hvc::reproduce::verdict::{dependencies, judge_in};
    let ids = |v: Vec<&Claim>| v.iter().map(|c| c.id).collect::<Vec<_>>();
    assert_eq!(ids(dependencies(claim("scr-pll"), CLAIMS)), ["fig5-hyb-pll", "fig5-gfl"]);
    assert_eq!(ids(dependencies(claim("margin-droop"), CLAIMS)), ["fig6-hyb-droop", "fig6-gfm"]);
    assert_eq!(ids(dependencies(claim("fig2-hyb-pll-gfl"), CLAIMS)), ["fig2-hyb-pll-gfm", "fig2-gfm-gfl"]);
    assert!(dependencies(claim("fig5-gfl"), CLAIMS).is_empty());
    let ev = evidence();
    let o = judge(claim("scr-pll"), "paper-demo", ev);
    assert_eq!(o.verdict, Verdict::FollowsFromCalibrated, "{}", o.label());
    assert_eq!(o.follows_from, ["fig5-hyb-pll", "fig5-gfl"]);
    let o = judge(claim("fig2-hyb-pll-gfl"), CANDIDATE, ev);
    assert_eq!(o.verdict, Verdict::FollowsFromCalibrated, "{}", o.label());
    // The same numbers with no preset marked as tuned: then it is reproduced.
    let untuned: &'static [Claim] =
        Box::leak(CLAIMS.iter().map(|c| Claim { calibrated_by: &[], ..*c }).collect::<Vec<_>>().into_boxed_slice());
    assert_eq!(judge_in(claim("scr-pll"), "paper-demo", ev, untuned).verdict, Verdict::Reproduced);
}

#[test]
fn scr_edges_are_bisected_and_name_the_mode_that_bounds_them() {
    let ev = evidence();
    // paper-demo's GFM: the SCR edge is the sweep's bisected crossing.
    let gfm = ev.get("paper-demo", "GFM");
    let c = gfm.critical.as_ref().unwrap();
    let top = gfm.scr_ranges.iter().find(|r| r.hi_hz.is_some()).expect("a bisected edge");
    assert!((top.hi * c.zg - 1.0).abs() < 2e-3, "edge SCR {} vs 1/{}", top.hi, c.zg);
    assert!((top.hi_hz.unwrap() / c.freq_hz - 1.0).abs() < 0.02);
    // Literal GFM's range ends on a ~1 kHz mode, not the paper's droop mode:
    // HYB_DROOP's wider SCR range says so.
    let lit = ev.get("paper-literal", "GFM");
    assert!(lit.scr_ranges.iter().any(|r| r.hi_hz.is_some_and(|f| f > 500.0)), "{:?}", lit.scr_ranges);
    let o = judge(claim("scr-droop"), "paper-literal", ev);
    assert_eq!(o.verdict, Verdict::Reproduced);
    assert!(o.caveat.is_some() && o.label().contains("another mode"), "{}", o.label());
}

#[test]
fn fig2_is_judged_in_the_papers_metric_y_plus() {
    let ev = evidence();
    let (a, b) = (ev.get("paper-demo", "HYB_PLL"), ev.get("paper-demo", "GFL"));
    assert!(a.band.iter().zip(&b.band).all(|(x, y)| x.y_plus.norm() < y.y_plus.norm()), "below in |Y+|");
    assert!(a.band.iter().zip(&b.band).all(|(x, y)| x.sigma > y.sigma), "above in sigma_max");
    let o = judge(claim("fig2-hyb-pll-gfl"), "paper-demo", ev);
    assert_eq!(o.verdict, Verdict::MetricDependent);
    assert!(!o.verdict.supports());
    assert!(o.verdict.to_string().contains("not reproduced in Y+"));
}
