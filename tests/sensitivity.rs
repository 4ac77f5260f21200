//! Eigenvalue sensitivities (issue 14): against central differences of the
//! eigenvalue itself (operating point re-solved, matched by nearest
//! eigenvalue) for every parameter path of every mode and of two network
//! presets, the one-sided stencils at a bound, the scaled form's 1 %
//! prediction, the ranking's direction, bad input, and `hvc sensitivity`.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::network::modal::network_eigenvalues;
use hvc::analysis::sensitivity::{
    least_damped, network_sensitivities, scenario_sensitivities, single_device_path, ModeSensitivity, SkipReason,
    Stencil,
};
use hvc::model::network::path::network_path;
use hvc::model::network::presets::network_preset;
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::{Mode, Scenario};
use num_complex::Complex64;

fn c(z: [f64; 2]) -> Complex64 {
    Complex64::new(z[0], z[1])
}

/// The eigenvalue of `spec` at `path = v` nearest `near` (operating point
/// re-solved).
fn eig_near(spec: &NetworkSpec, path: &str, v: f64, near: Complex64) -> Complex64 {
    let s = spec.with_param(path, v).unwrap();
    let e = network_eigenvalues(&s).unwrap();
    e.into_iter().min_by(|a, b| (a - near).norm().total_cmp(&(b - near).norm())).unwrap()
}

/// `d lambda / dp` from differences of the matched eigenvalue: central,
/// Richardson-extrapolated over `h` and `h/2` (error O(h^4)); one-sided
/// (Richardson over `h`, `h/2`, `h/4`, error O(h^3)) where `p - h` or
/// `p + h` is out of range.
fn fd_derivative(spec: &NetworkSpec, path: &str, lambda: Complex64, h: f64) -> Complex64 {
    let p = spec.get_param(path).unwrap();
    let lo = spec.with_param(path, p - h).is_ok();
    let hi = spec.with_param(path, p + h).is_ok();
    if lo && hi {
        let d = |h: f64| (eig_near(spec, path, p + h, lambda) - eig_near(spec, path, p - h, lambda)) / (2.0 * h);
        return (d(h / 2.0) * 4.0 - d(h)) / 3.0;
    }
    let h = if hi { h } else { -h };
    let l0 = eig_near(spec, path, p, lambda);
    let d = |h: f64| (eig_near(spec, path, p + h, lambda) - l0) / h;
    let (a, b, c) = (d(h), d(h / 2.0), d(h / 4.0));
    let (ab, bc) = (b * 2.0 - a, c * 2.0 - b);
    (bc * 4.0 - ab) / 3.0
}

/// Distance from `l` to the nearest other eigenvalue, relative to `|l|`.
fn separation(spec: &NetworkSpec, l: Complex64) -> f64 {
    let e = network_eigenvalues(spec).unwrap();
    e.iter().filter(|m| (*m - l).norm() > 1e-9 * l.norm()).map(|m| (m - l).norm()).fold(f64::INFINITY, f64::min)
        / l.norm()
}

/// Checks every sensitivity of `m` against [`fd_derivative`]: relative
/// error at most 1e-5 of the difference derivative, measured on the scaled
/// form `p d lambda/dp` (`d lambda/dp` itself for `p = 0`) with an absolute
/// floor of 1e-8 |lambda| for parameters the mode does not use (there both
/// are ~0). Returns the parameters that moved the mode noticeably
/// (|scaled| >= 1e-3 |lambda|), whose check was a relative one.
fn check_against_fd(spec: &NetworkSpec, m: &ModeSensitivity, what: &str) -> Vec<String> {
    let l = c(m.lambda);
    let sep = separation(spec, l);
    assert!(sep > 0.05, "{what}: {l} is within {sep} of another eigenvalue: pick a well-separated mode");
    let mut significant = vec![];
    for s in &m.sensitivities {
        let path = network_path(&s.param);
        let scale = if s.value != 0.0 { s.value.abs() } else { 1.0 };
        // Small enough for vff (strongly nonlinear), large enough that the
        // eigenvalue's rounding does not show.
        let h = 5e-4 * scale;
        let fd = fd_derivative(spec, &path, l, h) * scale;
        let ours = c(s.d_lambda) * scale;
        let err = (ours - fd).norm();
        let tol = 1e-5 * fd.norm() + 1e-8 * l.norm();
        assert!(
            err <= tol,
            "{what}: lambda {l:.4}, {}: ours {ours:.8e}, differences {fd:.8e}, error {err:.2e} > {tol:.2e} ({:?})",
            s.param,
            s.stencil
        );
        if fd.norm() >= 1e-3 * l.norm() {
            significant.push(s.param.clone());
        }
    }
    significant
}

fn single(name: &str, mode: Mode) -> (Scenario, NetworkSpec) {
    let sc = preset(name, mode).unwrap();
    let spec = NetworkSpec::from_single(&sc);
    (sc, spec)
}

/// Every parameter class, and its paths (single-device names).
const CLASSES: [(&str, &[&str]); 13] = [
    ("line", &["Zg", "Rg"]),
    ("filter", &["filter.Lf", "filter.Rf", "filter.Cf"]),
    ("current loop", &["ctrl.kpi", "ctrl.kii"]),
    ("voltage loop", &["ctrl.kpv", "ctrl.kiv"]),
    ("PLL", &["ctrl.kp_pll", "ctrl.ki_pll"]),
    ("droop", &["ctrl.mp", "ctrl.wf", "ctrl.nq"]),
    ("HYB_PLL laws", &["ctrl.hpll.rv", "ctrl.hpll.kqp", "ctrl.hpll.wpf"]),
    ("feedforward", &["ctrl.vff"]),
    ("rating", &["S"]),
    ("set-point", &["op.P"]),
    ("delay", &["delay.Td"]),
    ("grid voltage", &["grid.V"]),
    ("decoupling", &["ctrl.dec"]),
];

#[test]
fn equals_differences_of_the_eigenvalue_for_every_parameter_of_every_mode() {
    let mut covered: Vec<String> = vec![];
    let cases = [
        ("paper-demo", Mode::GFM),
        ("paper-demo", Mode::GFL),
        ("paper-demo", Mode::HYB_DROOP),
        ("paper-demo", Mode::HYB_PLL),
        ("hyb-pll-fig2", Mode::HYB_PLL),
    ];
    for (name, mode) in cases {
        let (sc, spec) = single(name, mode);
        let modes = least_damped(&network_eigenvalues(&spec).unwrap(), 3);
        let ms = scenario_sensitivities(&sc, &modes).unwrap();
        assert_eq!(ms.len(), 3);
        for m in &ms {
            // Every path is there, differentiated or skipped with a reason.
            assert_eq!(m.sensitivities.len() + m.skipped.len(), spec.param_paths().len());
            covered.extend(check_against_fd(&spec, m, &format!("{name} {mode}")));
        }
    }
    // The relative check was exercised in every class that has an effect
    // in these presets.
    for (class, paths) in CLASSES {
        if class == "decoupling" {
            continue; // dec = 0 in every preset: checked at p = 0 only.
        }
        assert!(paths.iter().any(|p| covered.iter().any(|c| c == p)), "no parameter of class {class} moved a mode");
    }
}

#[test]
fn equals_differences_of_the_eigenvalue_on_network_presets() {
    for name in ["net-feeder", "net-ring"] {
        let spec = network_preset(name).unwrap();
        // The two least-damped modes that are well separated from the rest
        // (net-ring's least damped, 1.2 kHz, is within 2.3 % of another).
        let modes: Vec<Complex64> = least_damped(&network_eigenvalues(&spec).unwrap(), 8)
            .into_iter()
            .filter(|l| separation(&spec, *l) > 0.05)
            .take(2)
            .collect();
        assert_eq!(modes.len(), 2, "{name}");
        let ms = network_sensitivities(&spec, &modes).unwrap();
        let mut covered = vec![];
        for m in &ms {
            assert_eq!(m.sensitivities.len() + m.skipped.len(), spec.param_paths().len());
            covered.extend(check_against_fd(&spec, m, name));
        }
        // Network names, and parameters of several devices and of lines
        // and buses moved the modes.
        assert!(covered.iter().any(|p| p.starts_with("lines.")), "{name}: {covered:?}");
        assert!(covered.iter().any(|p| p.starts_with("buses.")), "{name}: {covered:?}");
        let devices: Vec<&str> = spec.devices.iter().filter(|d| d.in_service).map(|d| d.name.as_str()).collect();
        for d in devices {
            assert!(covered.iter().any(|p| p.starts_with(&format!("devices.{d}."))), "{name}: device {d}");
        }
    }
}

#[test]
fn one_sided_stencils_at_a_bound_agree_with_one_sided_differences() {
    // Rf = 0 (>= 0): forward; vff = 10 (<= 10): backward. Both move the
    // mode, so the one-sided derivative is checked, not a zero.
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.filter.rf = 0.0;
    sc.ctrl.vff = 0.9;
    let spec0 = NetworkSpec::from_single(&sc);
    let l0 = least_damped(&network_eigenvalues(&spec0).unwrap(), 1)[0];
    let m = &scenario_sensitivities(&sc, &[l0]).unwrap()[0];
    let rf = m.sensitivities.iter().find(|s| s.param == "filter.Rf").unwrap();
    assert_eq!(rf.stencil, Stencil::Forward);
    assert!(c(rf.d_lambda).norm() > 1e-3 * l0.norm(), "{:?}", rf.d_lambda);
    check_against_fd(&spec0, m, "GFL Rf = 0");

    sc.ctrl.vff = 10.0;
    let spec = NetworkSpec::from_single(&sc);
    let l = least_damped(&network_eigenvalues(&spec).unwrap(), 1)[0];
    let m = &scenario_sensitivities(&sc, &[l]).unwrap()[0];
    let vff = m.sensitivities.iter().find(|s| s.param == "ctrl.vff").unwrap();
    assert_eq!(vff.stencil, Stencil::Backward);
    assert!(c(vff.scaled).norm() > 1e-3 * l.norm(), "{:?}", vff.scaled);
    check_against_fd(&spec, m, "GFL vff = 10");
}

#[test]
fn a_zero_gain_that_switches_a_state_on_is_skipped_with_its_reason() {
    // HYB_PLL paper-demo: kqp = 0 has no power-feedback state; any kqp != 0
    // adds one. tau_pll = 0 likewise (no PLL filter state).
    let (sc, spec) = single("paper-demo", Mode::HYB_PLL);
    let l = least_damped(&network_eigenvalues(&spec).unwrap(), 1);
    let m = &scenario_sensitivities(&sc, &l).unwrap()[0];
    for p in ["ctrl.hpll.kqp", "ctrl.tau_pll"] {
        let s = m.skipped.iter().find(|s| s.param == p).unwrap_or_else(|| panic!("{p} not skipped"));
        assert!(matches!(s.reason, SkipReason::Structure { nominal: 13, perturbed: 14 }), "{p}: {:?}", s.reason);
    }
    assert!(m.sensitivities.iter().all(|s| s.param != "ctrl.hpll.kqp"));
}

/// `lambda(1.01 p)` against `lambda + 0.01 scaled`, for every parameter
/// with `p != 0`.
///
/// Measure: the error relative to the eigenvalue,
/// `|lambda((1 + d) p) - lambda - d scaled| <= 1e-3 |lambda|` with
/// `d = 0.01` ("predicts the eigenvalue after a 1 % change within 1e-3").
/// A first-order prediction leaves the second order, which grows as the
/// square of the move; where 1 % of `p` moves the eigenvalue by more than
/// 2 % of `|lambda|` (only ctrl.vff, on three of the twelve modes; GFL's
/// 320 rad/s mode moves 20 1/s to the right for 1 % of vff, 7 % of
/// `|lambda|`, and bends while doing so, so a 1 % prediction misses by
/// 6e-3 `|lambda|`)
/// the change is reduced to the one that moves it by 1 % of `|lambda|`,
/// `d = 0.01 |lambda| / |scaled|`; those parameters are returned too.
///
/// So that the measure discriminates, for the parameters that the change
/// moves by more than 0.2 % of `|lambda|` the error must also be at most
/// 10 % of the move itself: a wrong sign is then off by about 200 % of the
/// move, and a derivative without the operating-point re-solve misses the
/// part of the move that comes through the operating point (all of it for
/// op.P, most of it for Zg and S).
fn check_one_percent(sc: &Scenario, spec: &NetworkSpec, k: usize, what: &str) -> (usize, Vec<String>) {
    let modes = least_damped(&network_eigenvalues(spec).unwrap(), k);
    let ms = scenario_sensitivities(sc, &modes).unwrap();
    let (mut strong, mut reduced) = (0, vec![]);
    for m in &ms {
        let l = c(m.lambda);
        let bar = 1e-3 * l.norm();
        for s in m.sensitivities.iter().filter(|s| s.value != 0.0) {
            let path = network_path(&s.param);
            let mut d = 0.01;
            if d * c(s.scaled).norm() > 0.02 * l.norm() {
                d = 0.01 * l.norm() / c(s.scaled).norm();
                reduced.push(s.param.clone());
            }
            let step = d * c(s.scaled);
            let after = eig_near(spec, &path, (1.0 + d) * s.value, l + step);
            let err = (after - l - step).norm();
            assert!(
                err <= bar,
                "{what}: {l:.3} {}: lambda after {:.2} %: {after:.6}, predicted {:.6}",
                s.param,
                100.0 * d,
                l + step
            );
            let change = (after - l).norm();
            if change > 2e-3 * l.norm() {
                strong += 1;
                assert!(
                    err <= 0.1 * change,
                    "{what}: {l:.3} {}: {:.2} % moves it by {change:.4}, the prediction is off by {err:.4}",
                    s.param,
                    100.0 * d
                );
            }
        }
    }
    (strong, reduced)
}

#[test]
fn the_scaled_form_predicts_the_eigenvalue_after_a_one_percent_change() {
    let (mut strong, mut reduced) = (0, vec![]);
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let (sc, spec) = single("paper-demo", mode);
        let (s, r) = check_one_percent(&sc, &spec, 3, &mode.to_string());
        strong += s;
        reduced.extend(r);
    }
    assert!(strong >= 40, "only {strong} strong parameters: the discriminating check barely ran");
    // Every other parameter of the 12 modes took the full 1 % change.
    assert!(reduced.len() <= 3 && reduced.iter().all(|p| p == "ctrl.vff"), "{reduced:?}");
}

#[test]
fn the_ranking_orders_by_real_part_and_names_the_damping_direction() {
    let (sc, spec) = single("paper-demo", Mode::GFL);
    let l = least_damped(&network_eigenvalues(&spec).unwrap(), 1);
    let m = &scenario_sensitivities(&sc, &l).unwrap()[0];
    let r = m.ranked();
    assert_eq!(r.len(), m.sensitivities.len());
    assert!(r.windows(2).all(|w| w[0].re_scaled.abs() >= w[1].re_scaled.abs()));
    // The direction sentence follows the sign, and following it damps the
    // mode: move the top parameter 2 % the way it says.
    for top in &r[..3] {
        let s = m.sensitivities.iter().find(|s| s.param == top.param).unwrap();
        let raise = top.direction.starts_with("raise ");
        assert_eq!(raise, top.re_scaled < 0.0, "{}", top.direction);
        assert!(top.direction.ends_with(": damps this mode"), "{}", top.direction);
        let v = s.value * if raise { 1.02 } else { 0.98 };
        let moved = eig_near(&spec, &network_path(&s.param), v, c(m.lambda));
        assert!(moved.re < m.lambda[0], "{}: Re {} -> {}", top.direction, m.lambda[0], moved.re);
    }
}

#[test]
fn least_damped_takes_one_per_pair_by_damping_ratio() {
    let e = [
        Complex64::new(-1.0, 10.0),
        Complex64::new(-1.0, -10.0),
        Complex64::new(-5.0, 0.0),
        Complex64::new(-2.0, 0.0),
        Complex64::new(0.5, 100.0),
        Complex64::new(0.5, -100.0),
        Complex64::new(-3.0, 10.0),
        Complex64::new(-3.0, -10.0),
    ];
    let l = least_damped(&e, 10);
    assert_eq!(
        l,
        vec![
            Complex64::new(0.5, 100.0),
            Complex64::new(-1.0, 10.0),
            Complex64::new(-3.0, 10.0),
            Complex64::new(-2.0, 0.0),
            Complex64::new(-5.0, 0.0)
        ]
    );
    assert_eq!(least_damped(&e, 2).len(), 2);
}

#[test]
fn names_are_single_device_paths_for_a_scenario_and_round_trip() {
    let (sc, spec) = single("paper-demo", Mode::GFM);
    let l = least_damped(&network_eigenvalues(&spec).unwrap(), 1);
    let m = &scenario_sensitivities(&sc, &l).unwrap()[0];
    let names: Vec<&str> = m.sensitivities.iter().map(|s| s.param.as_str()).collect();
    for want in ["Zg", "Rg", "S", "filter.Cf", "ctrl.kpv", "op.P", "delay.Td", "grid.V"] {
        assert!(names.contains(&want), "{want} missing from {names:?}");
    }
    assert!(names.iter().all(|n| !n.starts_with("devices.") && !n.starts_with("lines.")));
    for s in &m.sensitivities {
        assert_eq!(single_device_path(&network_path(&s.param)), s.param);
        assert_eq!(spec.get_param(&s.param).unwrap(), s.value);
    }
    // A line given by Lg and Rg_pu reads the same sensitivities through Zg, Rg.
    let mut sc2 = sc.clone();
    sc2.lg = Some(spec.get_param("Zg").unwrap() * hvc::model::params::Base::from_scenario(&sc).lbase);
    let m2 = &scenario_sensitivities(&sc2, &l).unwrap()[0];
    for (a, b) in m.sensitivities.iter().zip(&m2.sensitivities) {
        assert_eq!(a.param, b.param);
        assert!((c(a.d_lambda) - c(b.d_lambda)).norm() <= 1e-6 * c(a.d_lambda).norm() + 1e-9, "{}", a.param);
    }
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let (sc, spec) = single("paper-demo", Mode::GFL);
    assert!(scenario_sensitivities(&sc, &[Complex64::new(f64::NAN, 0.0)]).is_err());
    // No operating point at all: an error.
    let mut far = sc.clone();
    far.zg = 90.0;
    far.op = hvc::model::scenario::OpSpec::PQ { p: 5.0, q: 0.0 };
    assert!(scenario_sensitivities(&far, &[Complex64::new(-1.0, 1.0)]).is_err());
    // No eigenvalue asked for: nothing to do, no error.
    assert!(network_sensitivities(&spec, &[]).unwrap().is_empty());
    // A value off any eigenvalue snaps to the nearest one.
    let e = network_eigenvalues(&spec).unwrap();
    let m = &network_sensitivities(&spec, &[Complex64::new(1e6, 1e6)]).unwrap()[0];
    assert!(e.iter().any(|l| l.re == m.lambda[0] && l.im == m.lambda[1]));
}

mod cli {
    use std::process::Command;

    fn hvc(args: &[&str]) -> (i32, serde_json::Value, String) {
        let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(args).output().unwrap();
        let stdout = String::from_utf8_lossy(&out.stdout).to_string();
        let v = serde_json::from_str(&stdout).unwrap_or(serde_json::Value::Null);
        (out.status.code().unwrap_or(-1), v, String::from_utf8_lossy(&out.stderr).into())
    }

    #[test]
    fn hvc_sensitivity_writes_the_k_least_damped_modes_with_every_parameter() {
        let (code, v, err) = hvc(&["sensitivity", "--preset", "paper-demo", "--mode", "GFL", "--top", "2", "--all"]);
        assert_eq!(code, 0, "{err}");
        let modes = v["modes"].as_array().unwrap();
        assert_eq!(modes.len(), 2);
        let d0 = modes[0]["damping"].as_f64().unwrap();
        let d1 = modes[1]["damping"].as_f64().unwrap();
        assert!(d0 <= d1);
        for m in modes {
            assert_eq!(m["lambda"].as_array().unwrap().len(), 2);
            let s = m["sensitivities"].as_array().unwrap();
            // Every parameter path is accounted for: shown, or hidden as
            // unused by the GFL mode (the voltage loop, the droops), or skipped.
            let hidden = v["hidden_unused"].as_array().unwrap().len();
            assert!(s.len() + hidden + m["skipped"].as_array().unwrap().len() >= 20);
            for e in s {
                assert!(e["param"].is_string());
                assert_eq!(e["d_lambda"].as_array().unwrap().len(), 2);
                assert_eq!(e["scaled"].as_array().unwrap().len(), 2);
                // scaled = p d lambda/dp.
                let p = e["value"].as_f64().unwrap();
                let d = e["d_lambda"][0].as_f64().unwrap();
                assert!((e["scaled"][0].as_f64().unwrap() - p * d).abs() <= 1e-12 * (p * d).abs() + 1e-300);
            }
            assert!(s.iter().any(|e| e["param"] == "ctrl.kp_pll"));
            // The top continuous knob says which way damps the mode (a switch,
            // ranked with --all, is never told to go up or down).
            let top = m["ranking"].as_array().unwrap().iter().find(|r| r["continuous"] == true).unwrap();
            assert!(top["direction"].as_str().unwrap().ends_with("damps this mode"));
        }
        // Default K = 3; a network preset reports network paths.
        let (code, v, err) = hvc(&["sensitivity", "--preset", "net-feeder", "--all"]);
        assert_eq!(code, 0, "{err}");
        assert_eq!(v["modes"].as_array().unwrap().len(), 3);
        let s = v["modes"][0]["sensitivities"].as_array().unwrap();
        assert!(s.iter().any(|e| e["param"] == "devices.gfm.ctrl.kpv"));
        assert!(s.iter().any(|e| e["param"] == "lines.Lfeed.Zg"));
    }

    #[test]
    fn hvc_sensitivity_rejects_bad_options_in_one_line() {
        for args in [
            &["sensitivity", "--preset", "paper-demo", "--top", "0"][..],
            &["sensitivity", "--preset", "paper-demo", "--top", "x"],
            &["sensitivity", "--preset", "nope"],
            &["sensitivity", "--preset", "net-ring", "--mode", "GFL"],
            &["sensitivity"],
        ] {
            let (code, _, err) = hvc(args);
            assert_eq!(code, 2, "{args:?}");
            assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        }
    }
}

#[test]
fn a_scenario_re_solved_as_itself_equals_its_one_device_network() {
    // scenario_sensitivities re-solves single-device paths with the
    // single-device operating point; network_sensitivities on the same
    // scenario's one-device network re-solves everything by power flow.
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let (sc, spec) = single("paper-demo", mode);
        let l = least_damped(&network_eigenvalues(&spec).unwrap(), 2);
        let a = scenario_sensitivities(&sc, &l).unwrap();
        let b = network_sensitivities(&spec, &l).unwrap();
        for (ma, mb) in a.iter().zip(&b) {
            assert_eq!(ma.lambda, mb.lambda);
            assert_eq!(ma.sensitivities.len(), mb.sensitivities.len());
            for (x, y) in ma.sensitivities.iter().zip(&mb.sensitivities) {
                assert_eq!(x.param, single_device_path(&y.param));
                assert_eq!(x.stencil, y.stencil);
                let (dx, dy) = (c(x.d_lambda), c(y.d_lambda));
                let scale = if x.value != 0.0 { x.value.abs() } else { 1.0 };
                let tol = 1e-7 * dy.norm() + 1e-9 * c(ma.lambda).norm() / scale;
                assert!((dx - dy).norm() <= tol, "{mode} {}: {dx} vs {dy}", x.param);
            }
        }
    }
}
