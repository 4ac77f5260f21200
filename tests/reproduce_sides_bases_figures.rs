#![cfg(not(target_arch = "wasm32"))]
//! The reproduction's issue-23 remnants: Fig. 2 checked on both sides of
//! 0 Hz, Table II read on both voltage bases, and the figures (titles,
//! the paper's literal gains, legends beside the data, not on it).

use hvc::analysis::admittance::device_admittance;
use hvc::model::options::VgKind;
use hvc::model::presets::preset;
use hvc::model::{Mode, Params};
use hvc::reproduce::evidence::{BandPoint, Evidence};
use hvc::reproduce::table::{claim, Kind, CANDIDATE, DROOP_SWEEP, FIG2_ZG, LOW_BAND, PLL_SWEEP};
use hvc::reproduce::verdict::{judge, relation_verdict, sides_caveat, where_in_paper, Verdict};
use hvc::reproduce::{build, Reproduction};
use num_complex::Complex64;
use std::sync::OnceLock;

fn doc() -> &'static Reproduction {
    static DOC: OnceLock<Reproduction> = OnceLock::new();
    DOC.get_or_init(|| build().expect("the reproduction builds"))
}

fn evidence() -> &'static Evidence {
    static EV: OnceLock<Evidence> = OnceLock::new();
    EV.get_or_init(|| hvc::reproduce::evidence::gather().expect("the evidence computes"))
}

fn flat(values: &[f64], sign: f64) -> Vec<BandPoint> {
    values
        .iter()
        .enumerate()
        .map(|(k, &y)| BandPoint {
            f_hz: sign * 0.1 * (k + 1) as f64,
            y_plus: Complex64::new(y, 0.0),
            sigma: y,
            ydd: y,
            yqq: y,
        })
        .collect()
}

#[test]
fn the_cell_says_which_side_of_zero_hz_an_admittance_relation_holds_on() {
    let b = flat(&[1.0; 4], 1.0);
    let (above, below) = (flat(&[2.0; 4], 1.0), flat(&[0.5; 4], 1.0));
    let (v_pos, _, _) = relation_verdict(&above, &b, 1.0);
    let (v_neg, _, _) = relation_verdict(&below, &b, 1.0);
    let (pos, neg) = (flat(&[1.0; 4], 1.0), flat(&[1.0; 4], -1.0));
    let (short, long) = sides_caveat(v_pos, v_neg, &pos, &neg);
    assert!(short.contains("positive side only") && short.contains("not reproduced"), "{short}");
    assert!(long.contains("-0.1 to -0.4 Hz"), "the negative band is named: {long}");
    // The same numbers with the sides swapped: the text follows them.
    let (short, _) = sides_caveat(v_neg, v_pos, &pos, &neg);
    assert!(short.contains("negative side only"), "{short}");
    let (short, _) = sides_caveat(v_pos, v_pos, &pos, &neg);
    assert!(short.contains("both sides"), "{short}");
}

#[test]
fn the_negative_side_is_the_device_admittance_at_negative_dq_frequencies() {
    let ev = evidence();
    let gfm = ev.get("paper-demo", "GFM");
    assert_eq!(gfm.band_neg.len(), gfm.band.len());
    assert!(gfm.band_neg.windows(2).all(|w| w[0].f_hz < w[1].f_hz), "ascending");
    assert!(
        (gfm.band_neg[0].f_hz + LOW_BAND.1).abs() < 1e-9
            && (gfm.band_neg.last().unwrap().f_hz + LOW_BAND.0).abs() < 1e-9
    );
    // Against the admittance computed here, directly.
    let p = Params::from_scenario(&gfm.scenario).unwrap().with_zg(FIG2_ZG);
    let dev = device_admittance(&p).unwrap();
    let pt = &gfm.band_neg[gfm.band_neg.len() / 2];
    let direct = dev.curve(&[pt.f_hz]).unwrap()[0].y_plus * p.base.zbase;
    assert!((direct - pt.y_plus).norm() < 1e-9 * direct.norm().max(1.0), "{direct} vs {}", pt.y_plus);
    // The complex-vector form is not conjugate-symmetric: the side is its own check.
    let mirror = &gfm.band[gfm.band.len() - 1 - gfm.band_neg.len() / 2];
    assert!((mirror.f_hz + pt.f_hz).abs() < 1e-9);
    assert!((mirror.y_plus.conj() - pt.y_plus).norm() > 1e-3, "Y+(-f) differs from conj Y+(f)");
}

#[test]
fn the_candidate_is_above_gfm_on_the_positive_side_only_and_its_verdict_says_so() {
    let ev = evidence();
    let (a, g) = (ev.get(CANDIDATE, "HYB_PLL"), ev.get("paper-demo", "GFM"));
    let below_somewhere = a.band_neg.iter().zip(&g.band_neg).any(|(x, y)| x.y_plus.norm() <= y.y_plus.norm());
    let above_everywhere = a.band.iter().zip(&g.band).all(|(x, y)| x.y_plus.norm() > y.y_plus.norm());
    assert!(below_somewhere && above_everywhere);
    let o = judge(claim("fig2-hyb-pll-gfm"), CANDIDATE, ev);
    assert_eq!(o.verdict, Verdict::MatchedByCalibration);
    assert_eq!(o.other_side, Some(Verdict::HoldsInPart));
    assert!(o.label().contains("positive side only"), "{}", o.label());
    assert!(o.measured.contains("on the negative side"), "{}", o.measured);
    // paper-demo's HYB_PLL lies below GFL in |Y+| on both sides of 0 Hz.
    let o = judge(claim("fig2-hyb-pll-gfl"), "paper-demo", ev);
    assert_eq!(o.other_side, Some(Verdict::MetricDependent));
    assert!(o.label().contains("both sides"), "{}", o.label());
}

#[test]
fn table_two_is_read_on_both_voltage_bases_each_with_its_own_operating_point() {
    let Kind::LineLabels { strong_h, weak_h } = claim("line-labels").kind else { panic!("line-labels kind") };
    let mut sc = preset("paper-demo", Mode::GFM).unwrap();
    let ll = Params::from_scenario(&sc).unwrap();
    sc.base.vg_kind = VgKind::PhPeak;
    let peak = Params::from_scenario(&sc).unwrap();
    let (zs_ll, zs_pk) = (ll.base.zg_from_lg(strong_h), peak.base.zg_from_lg(strong_h));
    // A phase peak V is a line-line rms of V sqrt(3/2): the impedance base is 3/2 times larger.
    assert!((zs_ll / zs_pk - 1.5).abs() < 1e-9);
    let ev = evidence();
    let [(s, s_ok), (w, _)] = ev.line_labels_phase_peak.expect("read on the peak base");
    assert!((s - zs_pk).abs() < 1e-12 && (w - peak.base.zg_from_lg(weak_h)).abs() < 1e-12);
    assert!(s_ok, "on the peak base the 'strong' line has an operating point");
    let o = judge(claim("line-labels"), "paper-demo", ev);
    assert_eq!(o.verdict, Verdict::PaperInconsistent);
    for z in [zs_ll, zs_pk] {
        assert!(o.measured.contains(&format!("Zg {z:.3} pu")), "{z:.3} in {}", o.measured);
    }
    assert!(o.measured.contains("phase peak") && o.measured.contains("depends on a base"), "{}", o.measured);
    // Where the peak-base Zg falls is computed from the claim table's steps and sweeps.
    assert!(o.measured.contains(&where_in_paper(zs_pk)) && where_in_paper(zs_pk).contains("step"));
    assert!(where_in_paper(0.5).contains("sweep"), "{}", where_in_paper(0.5));
    assert!(where_in_paper(0.01).is_empty());
}

fn figure(name: &str) -> &'static str {
    doc().linked.iter().find(|(p, _)| p.ends_with(name)).map(|(_, s)| s.as_str()).unwrap_or_else(|| panic!("{name}"))
}

#[test]
fn every_figure_is_linked_from_the_document_and_is_one_svg() {
    let svgs: Vec<&(String, String)> = doc().linked.iter().filter(|(p, _)| p.ends_with(".svg")).collect();
    assert!(svgs.len() >= 12);
    for (p, s) in svgs {
        assert!(doc().markdown.contains(&format!("]({p})")), "{p} is linked");
        assert!(s.starts_with("<svg ") && s.trim_end().ends_with("</svg>"), "{p}");
        assert_eq!(s.matches("<svg").count(), s.matches("</svg>").count(), "{p}: nested panels closed");
    }
}

#[test]
fn line_chart_legends_sit_in_their_own_strip_beside_the_data() {
    for (name, modes) in [
        ("margin_droop.svg", &["GFM", "HYB_DROOP"][..]),
        ("time_pll.svg", &["HYB_PLL"][..]),
        ("admittance.svg", &["GFM", "HYB_DROOP"][..]),
        ("admittance_band.svg", &["GFM", "HYB_DROOP"][..]),
    ] {
        let s = figure(name);
        // The last nested panel is the legend strip, right of the plots.
        let legend_at = s.rfind("<svg x=\"").expect("panels");
        let (plots, legend) = s.split_at(legend_at);
        let x: u32 = legend[8..].split('"').next().unwrap().parse().unwrap();
        assert!(x > 0, "{name}: the legend strip is offset to the right");
        for mode in modes {
            let label = format!("\n{mode}\n");
            assert!(legend.contains(&label), "{name}: {mode} in the legend strip");
            assert!(!plots.contains(&label), "{name}: no {mode} label on the plots");
        }
    }
}

#[test]
fn pole_maps_and_margins_name_their_preset_and_the_sweeps_direction() {
    for (name, preset, to) in [
        ("poles_pll.svg", "paper-demo", PLL_SWEEP.1),
        ("poles_pll_literal.svg", "paper-literal", PLL_SWEEP.1),
        ("poles_droop_literal.svg", "paper-literal", DROOP_SWEEP.1),
    ] {
        let s = figure(name);
        assert!(s.contains(preset), "{name} names {preset}");
        assert!(s.contains(&format!("filled: Zg {to} pu")), "{name}: the sweep's end is marked");
    }
    // The literal figures are drawn from the literal gains, not copies of the demo ones.
    assert_ne!(figure("poles_pll.svg"), figure("poles_pll_literal.svg"));
    assert_ne!(figure("margin_pll.svg"), figure("margin_pll_literal.svg"));
    assert!(figure("margin_droop.svg").contains("paper-demo"));
}
