//! The model core: operating point, Jacobian, closed-form limits and
//! invariances that a wrong model or a wrong solver would break.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::eigen::eigenvalues;
use hvc::analysis::linearise::{jacobian, jacobian_central_difference};
use hvc::analysis::modal::{linearise, scale_to_pu};
use hvc::model::operating_point::{scaled_residual, solve};
use hvc::model::options::{DelayKind, DqKind, PiForm, PowerPoint, Units, VgKind};
use hvc::model::presets::preset;
use hvc::model::scenario::OpSpec;
use hvc::model::{Dynamics, Mode, ModelError, Params, Scalar, Scenario};
use num_complex::Complex64;

/// Every scenario variation the options allow, on every mode of the paper
/// and on the two extra combinations (PLL+V+V, droop+I+I).
fn variants() -> Vec<(String, Scenario)> {
    let extra = [
        ("PLL+V+V", Mode { sync: hvc::model::SyncKind::Pll, ..Mode::GFM }),
        ("DROOP+I+I", Mode { sync: hvc::model::SyncKind::Droop, ..Mode::GFL }),
        ("PLL+I+V", Mode { q_loop: hvc::model::AxisLoop::Voltage, ..Mode::GFL }),
    ];
    let modes: Vec<(String, Mode)> = Mode::PAPER
        .iter()
        .map(|(n, m)| (n.to_string(), *m))
        .chain(extra.iter().map(|(n, m)| (n.to_string(), *m)))
        .collect();
    type Tweak = fn(&mut Scenario);
    let tweaks: Vec<(&str, Tweak)> = vec![
        ("default", |_| {}),
        ("amp dq", |s| s.ctrl.dq = DqKind::Amp),
        ("ph_rms", |s| s.base.vg_kind = VgKind::PhRms),
        ("ph_peak", |s| s.base.vg_kind = VgKind::PhPeak),
        ("p_meas inv", |s| s.ctrl.p_meas = PowerPoint::Inverter),
        ("lag1", |s| s.delay.kind = DelayKind::Lag1),
        ("no delay", |s| s.delay.kind = DelayKind::None),
        ("vff+dec", |s| {
            s.ctrl.vff = 1.0;
            s.ctrl.dec = 1.0
        }),
        ("series PI", |s| s.ctrl.pi_form = PiForm::Series),
        ("pu gains", |s| {
            s.ctrl.loop_units = Units::Pu;
            s.ctrl.pll_units = Units::Pu;
            s.ctrl.droop_units = Units::Pu;
            s.ctrl.kpi = 0.45;
            s.ctrl.kpv = 2.7;
            s.ctrl.mp = 0.01;
        }),
        ("tau_pll", |s| s.ctrl.tau_pll = 0.002),
        ("Q-V droop", |s| {
            s.ctrl.nq = 0.005;
            s.ctrl.nq_modes = vec!["GFM".into(), "HYB_DROOP".into(), "HYB_PLL".into()];
        }),
        ("hpll rv+kqp", |s| {
            s.ctrl.hpll.rv = 30.0;
            s.ctrl.hpll.kqp = 0.002;
        }),
        ("P,Q import", |s| s.op = OpSpec::PQ { p: -0.4, q: 0.2 }),
        ("P,V", |s| s.op = OpSpec::PV { p: 0.5, v: 1.02 }),
        ("Rg_pu", |s| s.rg_pu = Some(0.05)),
        ("Lg given", |s| s.lg = Some(0.02)),
    ];
    let mut out = Vec::new();
    for (mn, m) in &modes {
        for (tn, t) in &tweaks {
            let mut sc = preset("paper-demo", *m).unwrap();
            t(&mut sc);
            out.push((format!("{mn} / {tn}"), sc));
        }
    }
    out
}

#[test]
fn operating_point_satisfies_power_flow_and_equilibrium_for_every_mode_and_option() {
    for (name, sc) in variants() {
        let params = Params::from_scenario(&sc).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (sys, x0, op) = solve(&params).unwrap_or_else(|e| panic!("{name}: {e}"));
        let (res, _) = scaled_residual(&sys, &x0);
        assert!(res < 1e-12, "{name}: residual {res}");
        // Power flow, computed independently from the states: S = kp v_c conj(i_g)
        // in the grid frame, and the line's own equation.
        let b = params.base;
        let l = &sys.layout;
        let (s, c) = x0[l.delta].sin_cos();
        let vc = Complex64::new(x0[l.vc], x0[l.vc + 1]) * Complex64::new(c, s);
        let ig = Complex64::new(x0[l.ig], x0[l.ig + 1]);
        let z = Complex64::new(params.line.rg, b.w0 * params.line.lg);
        assert!((vc - b.vdq - z * ig).norm() < 1e-9 * b.vdq, "{name}: line equation");
        let s_pu = vc * ig.conj() * b.kp / b.sbase;
        match sc.op {
            OpSpec::PQ { p, q } => {
                assert!((s_pu.re - p).abs() < 1e-9 && (s_pu.im - q).abs() < 1e-9, "{name}: S = {s_pu}");
            }
            OpSpec::PV { p, v } => {
                assert!((s_pu.re - p).abs() < 1e-9, "{name}: P = {}", s_pu.re);
                assert!((vc.norm() / b.vdq - v).abs() < 1e-9, "{name}: V = {}", vc.norm() / b.vdq);
            }
        }
        // The controller frame sits on the PCC voltage.
        assert!(x0[l.vc + 1].abs() < 1e-9 * b.vdq, "{name}: v_cq = {}", x0[l.vc + 1]);
        assert!((op.v_pcc - vc.norm() / b.vdq).abs() < 1e-12);
    }
}

#[test]
fn complex_step_jacobian_agrees_with_central_differences() {
    for (name, sc) in variants() {
        let params = Params::from_scenario(&sc).unwrap();
        let (sys, x0, _) = solve(&params).unwrap();
        let a = jacobian(&sys, &x0);
        let fd = jacobian_central_difference(&sys, &x0, 1e-6);
        let scales = sys.layout.scales(&params);
        let (ap, fp) = (scale_to_pu(&a, &scales), scale_to_pu(&fd, &scales));
        let norm = ap.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let err = (&ap - &fp).iter().fold(0.0f64, |m, v| m.max(v.abs()));
        assert!(err < 1e-6 * norm, "{name}: |A - A_fd| = {err:e}, |A| = {norm:e}");
    }
}

#[test]
fn jacobian_is_exact_on_a_known_nonlinear_function() {
    struct Pendulum;
    impl Dynamics for Pendulum {
        fn dim(&self) -> usize {
            2
        }
        fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
            dx[0] = x[1] * x[0];
            dx[1] = -(x[0].sin()) - x[1] * 0.3 + x[0].cos() * x[1];
        }
    }
    let x = [0.7, -1.3];
    let a = jacobian(&Pendulum, &x);
    let exact = [[x[1], x[0]], [-x[0].cos() - x[0].sin() * x[1], -0.3 + x[0].cos()]];
    for i in 0..2 {
        for j in 0..2 {
            assert!((a[(i, j)] - exact[i][j]).abs() <= 1e-15 * exact[i][j].abs().max(1.0));
        }
    }
}

fn spectrum(params: &Params) -> Vec<Complex64> {
    let lin = linearise(params).unwrap();
    eigenvalues(&lin.a_pu).unwrap()
}

fn nearest(eigs: &[Complex64], target: Complex64) -> f64 {
    eigs.iter().map(|l| (l - target).norm()).fold(f64::INFINITY, f64::min)
}

#[test]
fn droop_without_droop_gain_has_the_filter_pole_and_a_neutral_angle() {
    // mp = 0: dw/dt = wf (w0 - w) is decoupled (its row holds only -wf), and
    // delta, driven only by w, has a zero eigenvalue: the angle is free.
    for mode in [Mode::GFM, Mode::HYB_DROOP] {
        let mut sc = preset("paper-demo", mode).unwrap();
        sc.ctrl.mp = 0.0;
        let p = Params::from_scenario(&sc).unwrap();
        let e = spectrum(&p);
        assert!(nearest(&e, Complex64::new(-sc.ctrl.wf, 0.0)) < 1e-8 * sc.ctrl.wf, "{e:?}");
        assert!(nearest(&e, Complex64::new(0.0, 0.0)) < 1e-8, "{e:?}");
    }
}

#[test]
fn pll_with_zero_integral_gain_has_a_zero_eigenvalue_for_its_integrator() {
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.ctrl.ki_pll = 0.0;
    let e = spectrum(&Params::from_scenario(&sc).unwrap());
    assert!(nearest(&e, Complex64::new(0.0, 0.0)) < 1e-8, "{e:?}");
}

#[test]
fn lag_delay_in_the_limit_of_no_current_feedback_gives_minus_one_over_td() {
    // kpi = kii = 0 and no feed-forward: v* = gi (constant), so each delay
    // state obeys du/dt = (gi - u)/Td on its own: two eigenvalues -1/Td.
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.ctrl.kpi = 0.0;
    sc.ctrl.kii = 0.0;
    sc.ctrl.vff = 0.0;
    sc.delay.kind = DelayKind::Lag1;
    let td = sc.delay.td;
    let e = spectrum(&Params::from_scenario(&sc).unwrap());
    let hits = e.iter().filter(|l| (**l - Complex64::new(-1.0 / td, 0.0)).norm() < 1e-6 / td).count();
    assert_eq!(hits, 2, "{e:?}");
}

/// The same system with its states permuted.
struct Permuted<'a> {
    inner: &'a hvc::model::InverterSystem,
    perm: Vec<usize>,
}

impl Dynamics for Permuted<'_> {
    fn dim(&self) -> usize {
        self.inner.dim()
    }
    fn rhs<T: Scalar>(&self, y: &[T], dy: &mut [T]) {
        // y[k] = x[perm[k]]
        let n = self.dim();
        let mut x = vec![T::cst(0.0); n];
        for (k, &i) in self.perm.iter().enumerate() {
            x[i] = y[k];
        }
        let mut dx = vec![T::cst(0.0); n];
        self.inner.rhs(&x, &mut dx);
        for (k, &i) in self.perm.iter().enumerate() {
            dy[k] = dx[i];
        }
    }
}

fn assert_same_spectrum(a: &[Complex64], b: &[Complex64], what: &str) {
    let n = a.len();
    assert_eq!(n, b.len());
    let cost: Vec<f64> = a.iter().flat_map(|x| b.iter().map(move |y| (x - y).norm() / (1.0 + x.norm()))).collect();
    let m = hvc::analysis::assignment::assign(&cost, n);
    let worst = (0..n).map(|i| cost[i * n + m[i]]).fold(0.0, f64::max);
    assert!(worst < 1e-9, "{what}: relative mismatch {worst:e}");
}

#[test]
fn eigenvalues_do_not_depend_on_state_order_or_on_si_vs_per_unit_states() {
    for (name, mode) in Mode::PAPER {
        for pre in ["paper-literal", "paper-demo"] {
            let params = Params::from_scenario(&preset(pre, mode).unwrap()).unwrap();
            let (sys, x0, _) = solve(&params).unwrap();
            let a_si = jacobian(&sys, &x0);
            let reference = eigenvalues(&scale_to_pu(&a_si, &sys.layout.scales(&params))).unwrap();
            assert_same_spectrum(&eigenvalues(&a_si).unwrap(), &reference, &format!("{pre} {name}: SI"));
            let n = sys.dim();
            for shift in [1, 5, n - 1] {
                let perm: Vec<usize> = (0..n).map(|k| (k * 7 + shift) % n).collect();
                let mut sorted = perm.clone();
                sorted.sort_unstable();
                if sorted != (0..n).collect::<Vec<_>>() {
                    continue; // 7 and n not coprime: not a permutation
                }
                let y0: Vec<f64> = perm.iter().map(|&i| x0[i]).collect();
                let ps = Permuted { inner: &sys, perm };
                let e = eigenvalues(&jacobian(&ps, &y0)).unwrap();
                assert_same_spectrum(&e, &reference, &format!("{pre} {name}: permuted"));
            }
        }
    }
}

#[test]
fn infeasible_power_is_a_typed_error_naming_the_transfer_limit() {
    let mut sc = preset("paper-demo", Mode::GFL).unwrap();
    sc.op = OpSpec::PQ { p: 1.0, q: 0.0 };
    sc.zg = 0.7; // P_max ~ 1/(2 Zg) = 0.71 pu
    let err = solve(&Params::from_scenario(&sc).unwrap()).unwrap_err();
    assert!(matches!(err, ModelError::Infeasible { .. }), "{err:?}");
    assert!(err.to_string().contains("static transfer limit"), "{err}");
    sc.op = OpSpec::PV { p: 1.6, v: 1.0 }; // P_max = V E / X = 1.43 pu at V = 1
    assert!(matches!(solve(&Params::from_scenario(&sc).unwrap()), Err(ModelError::Infeasible { .. })));
}

#[test]
fn scenario_errors_name_the_key() {
    let cases = [
        (r#"{"ctrl": {"kpi": "x"}}"#, "ctrl.kpi"),
        (r#"{"ctrl": {"kpz": 1}}"#, "kpz"),
        (r#"{"filter": {"Lf": -0.001}}"#, "filter.Lf"),
        (r#"{"Zg": 0}"#, "Zg"),
        (r#"{"mode": "GFX"}"#, "mode"),
        (r#"{"mode": {"sync": "pll", "d_loop": "voltage"}}"#, "mode"),
        (r#"{"delay": {"type": "pade3"}}"#, "delay.type"),
        (r#"{"op": {"P": 0.5, "Q": 0, "V": 1}}"#, "op"),
        (r#"{"ctrl": {"hpll": {"rv": -1}}}"#, "ctrl.hpll.rv"),
        (r#"{"base": {"Vg_kind": "rms"}}"#, "base.Vg_kind"),
        (r#"{"Zg": 1e999}"#, "Zg"),
        (r#"[1, 2]"#, "expected"),
        (r#"{"Zg": 0.5"#, "EOF"),
    ];
    for (text, key) in cases {
        let err = Scenario::from_json(text).unwrap_err().to_string();
        assert!(err.contains(key), "{text}: \"{err}\" does not name {key}");
    }
}

#[test]
fn scenario_round_trips_through_json() {
    for (_, sc) in variants() {
        let back = Scenario::from_json(&sc.to_json()).unwrap();
        assert_eq!(back, sc);
    }
    let explicit =
        Scenario::from_json(r#"{"mode": {"sync": "droop", "d_loop": "current", "q_loop": "voltage"}}"#).unwrap();
    assert_eq!(explicit.mode.d_loop, hvc::model::AxisLoop::Current);
    assert_eq!(Scenario::from_json(&explicit.to_json()).unwrap(), explicit);
}
