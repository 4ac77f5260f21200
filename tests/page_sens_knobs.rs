//! "What moves this pole" a user can act on (issue 24 items 2 and 17),
//! natively: design knobs by default, named and measured as the sliders
//! show them, steps kept inside the sliders, switches never stepped, and
//! "try it": the step applied, its predicted and actual shift, and a
//! warning for each mode it makes unstable.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::sensitivity::KnobKind;
use hvc::model::mode::Mode;
use hvc::page::catalogue::{param_by_id, round_sig, NUMS};
use hvc::page::compute::now;
use hvc::page::design::slider_range;
use hvc::page::design_text::{ranking_html, try_html};
use hvc::page::design_view::{
    pole_ranking, pole_ranking_in, set_controls, try_step, try_target, Advice, RankedRow, TRY_REL_STEP,
};
use hvc::page::state::PageState;
use num_complex::Complex64;

fn mode_index(m: Mode) -> usize {
    Mode::PAPER.iter().position(|p| p.1 == m).unwrap()
}

/// Device `mode`'s poles with `Im >= 0`, as the page computes them.
fn poles(st: &PageState, mode: usize) -> Vec<Complex64> {
    let p = hvc::model::params::Params::from_scenario(&st.scenario(Mode::PAPER[mode].1)).unwrap();
    now(&p).unwrap().eigs.into_iter().filter(|z| z.im >= 0.0).collect()
}

fn max_re(st: &PageState, mode: usize) -> f64 {
    poles(st, mode).iter().map(|z| z.re).fold(f64::NEG_INFINITY, f64::max)
}

/// The least-damped pole of device `mode` (`Im >= 0`).
fn least_damped(st: &PageState, mode: usize) -> Complex64 {
    let p = hvc::model::params::Params::from_scenario(&st.scenario(Mode::PAPER[mode].1)).unwrap();
    let n = now(&p).unwrap();
    let m = n.least_damped().unwrap();
    Complex64::new(m.eigenvalue[0], m.eigenvalue[1].abs())
}

fn num(id: &str) -> &'static hvc::page::catalogue::NumSpec {
    NUMS.iter().find(|n| n.id == id).unwrap()
}

#[test]
fn the_default_ranking_is_design_knobs_named_and_measured_as_the_sliders_show_them() {
    let st = PageState::default_page();
    let gfl = mode_index(Mode::GFL);
    let z = least_damped(&st, gfl);
    let (rows, top) = pole_ranking(&st, gfl, z).unwrap();
    assert!(!rows.is_empty());
    assert_eq!(top.as_deref(), Some(rows[0].param.as_str()));
    for r in &rows {
        assert!(r.kind.is_design(), "{r:?}");
        assert!(!["Zg", "Rg", "S", "grid.V", "ctrl.vff", "ctrl.dec"].contains(&r.param.as_str()), "{r:?}");
        // The derivative is per unit of the control: p dlambda/dp in either
        // unit is the same shift.
        assert!((r.d_lambda[0] * r.value - r.re_scaled).abs() <= 1e-9 * r.re_scaled.abs().max(1e-9), "{r:?}");
        if let Some(id) = r.control {
            let n = param_by_id(id).unwrap().num();
            assert!((r.value - (n.get)(&st)).abs() <= 1e-12 * r.value.abs().max(1.0), "{r:?}");
        }
    }
    let by = |id: &str| rows.iter().find(|r| r.control == Some(id));
    // The current loop's integral gain, the filter in mH and uF, in the
    // sliders' own names (paper-demo's GFL: all three move its least-damped mode).
    let kii = by("kii").expect("kii ranked");
    assert_eq!((kii.label.as_str(), kii.unit.as_str()), ("Current loop kii", "V/(A\u{b7}s)"));
    let lf = by("lf").expect("Lf ranked");
    assert_eq!((lf.label.as_str(), lf.unit.as_str(), lf.value), ("Lf", "mH", 3.6));
    let cf = by("cf").expect("Cf ranked");
    assert_eq!((cf.label.as_str(), cf.unit.as_str(), cf.value), ("Cf", "\u{b5}F", 30.0));

    // On request: the grid, the ratings and the switches, a switch never stepped.
    let (all, _) = pole_ranking_in(&st, gfl, z, true).unwrap();
    assert!(all.iter().any(|r| !r.kind.is_design()), "{all:?}");
    let vff = all.iter().find(|r| r.param == "ctrl.vff").expect("vff moves this mode");
    assert_eq!((vff.kind, vff.advice), (KnobKind::Switch, Advice::Switch));
    let h = ranking_html(Mode::PAPER[gfl].0, &all);
    let li = h.split("<li ").find(|l| l.starts_with("data-param=\"ctrl.vff\"")).unwrap();
    assert!(li.contains("switch, not continuous") && !li.contains("data-try") && !li.contains("raise"), "{li}");
}

#[test]
fn a_step_stays_inside_its_slider_and_stops_at_its_end() {
    // kpv: a logarithmic slider 1e-4..1 that reaches 0.
    let kpv = num("kpv");
    assert_eq!(slider_range(kpv), (0.0, 1.0));
    assert_eq!(try_target(kpv, 0.5, true), Some(round_sig(0.5 * (1.0 + TRY_REL_STEP), 4)));
    assert_eq!(try_target(kpv, 0.5, false), Some(0.475));
    assert_eq!(try_target(kpv, 0.98, true), Some(1.0), "clamped to the slider's maximum");
    assert_eq!(try_target(kpv, 1.0, true), None, "at its maximum");
    assert_eq!(try_target(kpv, 0.0, false), None, "at its minimum");
    assert_eq!(try_target(kpv, 0.0, true), Some(1e-4), "from 0 to the slider's first position");
    // P: a linear slider -1.5..1.5.
    let p = num("p");
    assert_eq!(try_target(p, 0.0, true), Some(round_sig(TRY_REL_STEP * 3.0, 4)));
    assert_eq!(try_target(p, -1.5, false), None);
    assert_eq!(try_target(p, -1.0, false), Some(-1.05));
}

#[test]
fn a_knob_at_its_sliders_end_says_so_and_offers_no_step() {
    // The modulation delay at its slider's minimum, 5 us: lowering it would
    // still damp the delay's own (Pade) pole, and it cannot go lower.
    let gfl = mode_index(Mode::GFL);
    let (st, _) = set_controls(&PageState::default_page(), &[("td", 5.0)]).unwrap();
    let mut at_min = 0;
    for z in poles(&st, gfl) {
        let Ok((rows, _)) = pole_ranking(&st, gfl, z) else { continue };
        for r in rows.iter().filter(|r| r.control.is_some()) {
            let n = param_by_id(r.control.unwrap()).unwrap().num();
            let (lo, hi) = slider_range(n);
            match r.advice {
                Advice::Step { to } => {
                    assert!((lo..=hi).contains(&to), "{r:?}");
                    assert_eq!(to > r.value, r.raise_damps(), "the step damps: {r:?}");
                }
                Advice::AtLimit { raise } => {
                    assert_eq!(raise, r.raise_damps(), "{r:?}");
                    assert!(if raise { r.value >= hi } else { r.value <= lo }, "{r:?}");
                    let h = ranking_html("GFL", std::slice::from_ref(r));
                    let end = if raise { "maximum" } else { "minimum" };
                    assert!(h.contains(&format!("is at its {end}")) && !h.contains("data-try"), "{h}");
                    if r.control == Some("td") {
                        at_min += 1;
                    }
                }
                Advice::Switch | Advice::NoControl => panic!("not a design knob with a control: {r:?}"),
            }
        }
    }
    assert!(at_min > 0, "no GFL pole says Td is at its minimum");
}

#[test]
fn try_it_moves_the_slider_and_the_pole_lands_near_the_first_order_prediction() {
    let st = PageState::default_page();
    let gfl = mode_index(Mode::GFL);
    let z = least_damped(&st, gfl);
    let (rows, _) = pole_ranking(&st, gfl, z).unwrap();
    let row = rows.iter().find(|r| matches!(r.advice, Advice::Step { .. })).expect("a step to try");
    let Advice::Step { to } = row.advice else { unreachable!() };
    let (after, _, o) = try_step(&st, gfl, z, row).unwrap();
    let n = param_by_id(row.control.unwrap()).unwrap().num();
    assert_eq!(((n.get)(&st), (n.get)(&after)), (o.from, o.to));
    assert_eq!(o.to, to);
    // The actual pole is a pole of the new state, moved left as predicted.
    let new = poles(&after, gfl);
    assert!(new.iter().any(|p| (p - o.actual).norm() <= 1e-9 * p.norm()), "{o:?} not in {new:?}");
    assert!(o.actual.re < o.before.re, "{o:?}");
    let predicted_shift = (o.predicted - o.before).norm();
    assert!(predicted_shift > 0.0 && (o.actual - o.predicted).norm() <= 0.3 * predicted_shift, "{o:?}");
    assert!(o.newly_unstable.is_empty(), "{o:?}");
    let h = try_html(&o);
    assert!(h.contains(&format!("data-actual=\"{},{}\"", o.actual.re, o.actual.im)), "{h}");
    assert!(h.contains(&format!("data-predicted=\"{},{}\"", o.predicted.re, o.predicted.im)), "{h}");
    assert!(h.contains(&format!("Tried {}", row.label)) && !h.contains("sens-warn"), "{h}");

    // Nothing to try on a switch, a path with no control or a blocked knob.
    for advice in [Advice::Switch, Advice::NoControl, Advice::AtLimit { raise: true }] {
        assert!(try_step(&st, gfl, z, &RankedRow { advice, ..row.clone() }).is_err());
    }
}

/// paper-demo with P just above the value below which its GFL device is
/// unstable (at Zg = 0.7: stable at P = 0.5, unstable at 0.3).
fn gfl_on_the_edge_of_p() -> (PageState, f64) {
    let gfl = mode_index(Mode::GFL);
    let st = PageState::default_page();
    let at = |p: f64| set_controls(&st, &[("p", p)]).unwrap().0;
    let (mut stable, mut unstable) = (0.5, 0.3);
    assert!(max_re(&at(stable), gfl) < 0.0 && max_re(&at(unstable), gfl) > 0.0);
    while stable - unstable > 1e-4 {
        let mid = 0.5 * (stable + unstable);
        if max_re(&at(mid), gfl) < 0.0 {
            stable = mid;
        } else {
            unstable = mid;
        }
    }
    let p = round_sig(stable * 1.01, 4);
    let st = at(p);
    assert!(max_re(&st, gfl) < 0.0);
    (st, p)
}

#[test]
fn try_it_warns_when_the_step_makes_another_mode_unstable() {
    let gfl = mode_index(Mode::GFL);
    let gfm = mode_index(Mode::GFM);
    let (st, p) = gfl_on_the_edge_of_p();
    let to = round_sig(p * (1.0 - TRY_REL_STEP), 4);
    let row = |value| RankedRow {
        param: "op.P".into(),
        label: "P".into(),
        unit: "pu".into(),
        control: Some("p"),
        kind: KnobKind::SetPoint,
        value,
        re_scaled: 1.0,
        d_lambda: [1.0 / value, 0.0],
        advice: Advice::Step { to },
    };
    // Another device's pole: lowering P (shared by the four devices) makes
    // GFL unstable.
    let (after, _, o) = try_step(&st, gfm, least_damped(&st, gfm), &row(p)).unwrap();
    assert!(max_re(&after, gfl) > 0.0);
    let u = o.newly_unstable.iter().find(|u| u.mode == gfl).expect("GFL's newly unstable mode reported");
    assert!(u.pole.re > 0.0 && poles(&after, gfl).contains(&u.pole), "{o:?}");
    let h = try_html(&o);
    let f = round_sig(u.pole.im / (2.0 * std::f64::consts::PI), 4);
    assert!(h.contains(&format!("This step makes GFL's {f} Hz mode (dq frame) unstable")), "{h}");

    // A pole of the same device, far from the one that crosses: the
    // warning names the mode of this device that crosses.
    let crossing = poles(&after, gfl).into_iter().max_by(|a, b| a.re.total_cmp(&b.re)).unwrap();
    let far =
        poles(&st, gfl).into_iter().max_by(|a, b| (a - crossing).norm().total_cmp(&(b - crossing).norm())).unwrap();
    let (_, _, o) = try_step(&st, gfl, far, &row(p)).unwrap();
    assert!(o.actual != crossing, "{o:?}");
    assert!(o.newly_unstable.iter().any(|u| u.mode == gfl && u.pole == crossing), "{o:?}");
    assert!(try_html(&o).contains("This step makes ") && !try_html(&o).contains("GFL's"), "{}", try_html(&o));
}
