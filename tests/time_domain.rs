//! Time-domain runs: the integrator against analytic solutions and against
//! itself, nonlinear runs against the linearisation, the paper's step
//! responses, divergence detection, and the oscillation reading.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::integrator::{integrate, Flow, IntegratorOptions};
use hvc::analysis::oscillation::{dominant_oscillation, fft_in_place, fft_peak, matrix_pencil};
use hvc::analysis::timedomain::{
    analyse, simulate, Disturbance, DivergenceReason, SimError, SimOptions, SimReport, SimRun, DEFAULT_TOL,
};
use hvc::model::presets::preset;
use hvc::model::{Dynamics, Mode, Params, Scalar};
use num_complex::Complex64;
use std::f64::consts::PI;

/// `a, b`: a damped rotation with eigenvalues `sigma +- j omega`; `c`: a
/// stiff lag (`-k`) that tracks `a`. Known solution, see `exact`.
struct Linear {
    sigma: f64,
    omega: f64,
    k: f64,
}

impl Dynamics for Linear {
    fn dim(&self) -> usize {
        3
    }
    fn rhs<T: Scalar>(&self, x: &[T], dx: &mut [T]) {
        dx[0] = x[0] * self.sigma - x[1] * self.omega;
        dx[1] = x[0] * self.omega + x[1] * self.sigma;
        dx[2] = (x[0] - x[2]) * self.k;
    }
}

impl Linear {
    /// From `a = 1, b = 0, c = 0` at `t = 0`.
    fn exact(&self, t: f64) -> [f64; 3] {
        let lam = Complex64::new(self.sigma, self.omega);
        let e = (lam * t).exp();
        let c = (Complex64::new(self.k, 0.0) / (lam + self.k) * (e - (-self.k * t).exp())).re;
        [e.re, e.im, c]
    }
}

fn run_linear(sys: &Linear, t_end: f64, opts: &IntegratorOptions) -> Vec<f64> {
    integrate(sys, 0.0, &[1.0, 0.0, 0.0], t_end, opts, |_| Flow::Continue).unwrap().y
}

fn err_vs_exact(sys: &Linear, y: &[f64], t: f64) -> f64 {
    let ex = sys.exact(t);
    y.iter().zip(ex).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max)
}

#[test]
fn adaptive_run_of_a_stiff_linear_system_matches_its_analytic_solution() {
    let sys = Linear { sigma: -0.5, omega: 2.0 * PI * 10.0, k: 1e5 };
    for (tol, bound) in [(1e-6, 1e-4), (1e-9, 1e-7)] {
        let opts = IntegratorOptions::with_scales(tol, &[1.0; 3]);
        let y = run_linear(&sys, 2.0, &opts);
        let e = err_vs_exact(&sys, &y, 2.0);
        assert!(e < bound, "tol {tol}: error {e:.2e}");
    }
}

#[test]
fn fixed_steps_converge_at_third_order() {
    // Huge tolerances accept every step, h_init = h_max fixes the step.
    let sys = Linear { sigma: -0.5, omega: 2.0 * PI * 5.0, k: 1e4 };
    let errs: Vec<f64> = [4e-3, 2e-3, 1e-3]
        .iter()
        .map(|&h| {
            let mut o = IntegratorOptions::with_scales(0.5, &[1e9; 3]);
            o.h_init = h;
            o.h_max = h;
            let y = run_linear(&sys, 1.0, &o);
            err_vs_exact(&sys, &y, 1.0)
        })
        .collect();
    for w in errs.windows(2) {
        let order = (w[0] / w[1]).log2();
        assert!((2.7..3.5).contains(&order), "observed order {order:.2} from {errs:?}");
    }
}

#[test]
fn stiff_mode_is_damped_at_steps_far_beyond_its_time_constant() {
    // L-stability: with h k = 1e4 the stiff component follows a instead of
    // ringing or blowing up.
    let sys = Linear { sigma: -0.5, omega: 2.0 * PI * 1.0, k: 1e7 };
    let mut o = IntegratorOptions::with_scales(0.5, &[1e9; 3]);
    o.h_init = 1e-3;
    o.h_max = 1e-3;
    let y = run_linear(&sys, 1.0, &o);
    assert!((y[2] - y[0]).abs() < 1e-3, "stiff state {} vs {}", y[2], y[0]);
}

fn demo(mode: Mode, zg: f64, zg_to: f64) -> (Params, SimOptions) {
    let mut sc = preset("paper-demo", mode).unwrap();
    sc.zg = zg;
    sc.step.zg_to = zg_to;
    (Params::from_scenario(&sc).unwrap(), SimOptions::from_scenario(&sc))
}

fn run(p: &Params, o: &SimOptions) -> (SimRun, SimReport) {
    let r = simulate(p, o).unwrap();
    let rep = analyse(&r, o);
    (r, rep)
}

/// Largest difference between two runs over every pu waveform (and w in pu).
fn max_waveform_diff(a: &SimRun, b: &SimRun, w0: f64) -> f64 {
    assert_eq!(a.samples.len(), b.samples.len());
    let mut m: f64 = 0.0;
    for (x, y) in a.samples.iter().zip(&b.samples) {
        let mut d = vec![x.p - y.p, x.q - y.q, x.v_pcc - y.v_pcc, (x.w - y.w) / w0];
        for k in 0..2 {
            d.extend([x.il_dq[k] - y.il_dq[k], x.ig_dq[k] - y.ig_dq[k], x.vc_dq[k] - y.vc_dq[k]]);
        }
        for k in 0..3 {
            d.extend([x.il_abc[k] - y.il_abc[k], x.ig_abc[k] - y.ig_abc[k], x.vc_abc[k] - y.vc_abc[k]]);
        }
        m = d.iter().fold(m, |m, v| m.max(v.abs()));
    }
    m
}

#[test]
fn default_tolerance_waveforms_match_a_tight_tolerance_run_to_1e_4_pu() {
    for (mode, z0, z1) in [(Mode::GFM, 0.15, 0.14), (Mode::HYB_PLL, 0.7, 0.8), (Mode::GFL, 0.72, 0.735)] {
        let (p, o) = demo(mode, z0, z1);
        assert_eq!(o.tol, DEFAULT_TOL);
        let (a, _) = run(&p, &o);
        let (b, _) = run(&p, &SimOptions { tol: 1e-9, ..o.clone() });
        let d = max_waveform_diff(&a, &b, p.base.w0);
        assert!(d < 1e-4, "{mode}: {d:.2e} pu");
    }
}

/// The nonlinear run's dominant mode against the least-damped oscillatory
/// eigenvalue at the post-step equilibrium (references frozen). Frequency
/// within 1 %. Growth rates here are 0.1-2.3 1/s, where 1 % of sigma alone
/// would be a few 1e-3 1/s; the bound is `1 % |sigma| + 2e-5 |lambda|` and
/// the sign must agree.
fn assert_matches_linearisation(mode: Mode, z0: f64, z1: f64, t_end: f64, grows: bool) {
    let (p, mut o) = demo(mode, z0, z1);
    o.t_end = t_end;
    let (r, rep) = run(&p, &o);
    assert!(r.diverged.is_none(), "{mode} {z0}->{z1} diverged: {:?}", r.diverged);
    let d = rep.oscillation().dominant.expect("an oscillation");
    let lin = rep.linear.expect("a linearisation");
    let (f, s) = (lin.freq_hz.unwrap(), lin.sigma.unwrap());
    let mag = s.hypot(2.0 * PI * f);
    assert!((d.freq_hz - f).abs() <= 0.01 * f, "{mode} {z0}->{z1}: {} Hz vs {f} Hz", d.freq_hz);
    assert!((d.sigma - s).abs() <= 0.01 * s.abs() + 2e-5 * mag, "{mode} {z0}->{z1}: sigma {} vs {s} 1/s", d.sigma);
    assert_eq!(d.grows, grows, "{mode} {z0}->{z1}");
    assert_eq!(lin.stable, !grows, "{mode} {z0}->{z1}");
    let fft = rep.oscillation().fft_peak_hz.unwrap();
    assert!((fft - f).abs() < 0.02 * f, "{mode}: FFT peak {fft} Hz vs {f} Hz");
}

#[test]
fn droop_small_step_to_the_stable_side_matches_the_linearisation() {
    assert_matches_linearisation(Mode::GFM, 0.15, 0.147, 3.0, false);
}

#[test]
fn droop_small_step_to_the_unstable_side_matches_the_linearisation() {
    assert_matches_linearisation(Mode::GFM, 0.15, 0.143, 3.0, true);
}

#[test]
fn pll_small_step_to_the_stable_side_matches_the_linearisation() {
    assert_matches_linearisation(Mode::GFL, 0.735, 0.742, 2.0, false);
}

#[test]
fn pll_small_step_to_the_unstable_side_matches_the_linearisation() {
    assert_matches_linearisation(Mode::GFL, 0.74, 0.745, 2.0, true);
}

#[test]
fn paper_demo_grid_steps_grow_or_decay_as_the_paper_describes() {
    let (p, o) = demo(Mode::GFM, 0.15, 0.14);
    let d = run(&p, &o).1.oscillation().dominant.unwrap();
    assert!(d.grows && (d.freq_hz - 11.5).abs() < 0.3, "GFM: {d:?}");

    let (p, o) = demo(Mode::GFL, 0.7, 0.8);
    let (r, rep) = run(&p, &o);
    let d = rep.oscillation().dominant.unwrap();
    assert!(d.grows, "GFL: {d:?}");
    // It grows into loss of synchronism within a fraction of a second.
    assert!(r.diverged.is_some());

    for (mode, z0, z1) in [(Mode::HYB_PLL, 0.7, 0.8), (Mode::HYB_DROOP, 0.15, 0.14)] {
        let (p, o) = demo(mode, z0, z1);
        let (r, rep) = run(&p, &o);
        assert!(r.diverged.is_none());
        let d = rep.oscillation().dominant.unwrap();
        assert!(!d.grows, "{mode}: {d:?}");
        let lin = rep.linear.unwrap();
        assert!(lin.stable);
        assert!((d.freq_hz - lin.freq_hz.unwrap()).abs() < 0.01 * lin.freq_hz.unwrap(), "{mode}: {d:?} {lin:?}");
    }
}

#[test]
fn loss_of_synchronism_is_reported_with_time_and_reason_and_no_nan() {
    // P = 0.5 pu is beyond the transfer limit of Zg = 1.5 pu (P_max ~ 0.33).
    let (p, o) = demo(Mode::GFL, 0.7, 1.5);
    let (r, rep) = run(&p, &o);
    let d = r.diverged.expect("diverged");
    assert!(d.t > 1.0 && d.t < 3.0, "at {}", d.t);
    assert!(matches!(d.reason, DivergenceReason::FrequencyExcursion { .. } | DivergenceReason::PoleSlip { .. }));
    // With Id, Iq frozen an equilibrium exists (the PCC voltage rises), but
    // it is unstable.
    assert!(rep.linear.is_none_or(|l| !l.stable), "{:?}", rep.linear);
    let last = r.samples.last().unwrap();
    assert!(last.t <= d.t + 1e-12 && last.t > 1.0);
    assert!(r.samples.iter().all(|s| [s.p, s.q, s.v_pcc, s.w, s.il_abc[0], s.vc_abc[2]].iter().all(|v| v.is_finite())));
}

#[test]
fn without_a_disturbance_the_run_stays_at_its_equilibrium() {
    let (p, mut o) = demo(Mode::HYB_DROOP, 0.15, 0.14);
    o.disturbance = Disturbance::None;
    let (r, _) = run(&p, &o);
    let p0 = r.before.p;
    assert!(r.samples.iter().all(|s| (s.p - p0).abs() < 1e-8 && (s.w - p.base.w0).abs() < 1e-6));
    // Before a grid step nothing moves either.
    let (p, o) = demo(Mode::GFM, 0.15, 0.14);
    let (r, _) = run(&p, &o);
    assert!(r.samples.iter().filter(|s| s.t < 1.0).all(|s| (s.p - r.before.p).abs() < 1e-8));
}

#[test]
fn grid_step_freezes_the_references_and_switches_only_the_line() {
    let (p, o) = demo(Mode::GFL, 0.7, 0.72);
    let (r, rep) = run(&p, &o);
    assert_eq!(r.pre_system.setpoints, r.post_system.setpoints);
    assert!((r.post_system.params.zg() - 0.72).abs() < 1e-12);
    assert_eq!(r.post_system.params.line.rg, r.pre_system.params.line.rg);
    // With Id, Iq frozen the new equilibrium is not the re-solved P = 0.5 one.
    let after = rep.after.unwrap();
    assert!((after.zg - 0.72).abs() < 1e-12 && after.residual < 1e-9);
    let end = r.samples.last().unwrap();
    assert!((end.p - after.p).abs() < 1e-4, "{} vs {}", end.p, after.p);
}

#[test]
fn setpoint_steps_end_at_the_redispatched_operating_point() {
    for mode in [Mode::GFM, Mode::GFL, Mode::HYB_DROOP, Mode::HYB_PLL] {
        let (z, _) = if mode.sync == hvc::model::SyncKind::Pll { (0.5, 0.0) } else { (0.2, 0.0) };
        let (p, mut o) = demo(mode, z, z);
        o.t_end = 4.0;
        o.disturbance = Disturbance::PowerStep { dp_pu: 0.05 };
        let (r, rep) = run(&p, &o);
        assert!(r.diverged.is_none(), "{mode}: {:?}", r.diverged);
        let end = r.samples.last().unwrap();
        assert!((end.p - 0.55).abs() < 1e-3, "{mode} P step: P = {}", end.p);
        assert!((rep.after.unwrap().p - 0.55).abs() < 1e-9);

        o.disturbance = Disturbance::VoltageStep { dv_pu: 0.01 };
        let (r, _) = run(&p, &o);
        let end = r.samples.last().unwrap();
        assert!((end.v_pcc - (r.before.v_pcc + 0.01)).abs() < 1e-3, "{mode} V step: V = {}", end.v_pcc);
        assert!((end.p - 0.5).abs() < 1e-3);

        o.disturbance = Disturbance::ReactiveStep { dq_pu: 0.05 };
        let (r, _) = run(&p, &o);
        let end = r.samples.last().unwrap();
        assert!((end.q - 0.05).abs() < 1e-3, "{mode} Q step: Q = {}", end.q);
    }
}

#[test]
fn bad_settings_are_typed_errors_not_panics() {
    let (p, o) = demo(Mode::GFM, 0.15, 0.14);
    for bad in [
        SimOptions { dt_out: 0.0, ..o.clone() },
        SimOptions { dt_out: f64::NAN, ..o.clone() },
        SimOptions { tol: -1.0, ..o.clone() },
        SimOptions { t_end: f64::INFINITY, ..o.clone() },
        SimOptions { t_step: -1.0, ..o.clone() },
        SimOptions { disturbance: Disturbance::grid_step(-0.1), ..o.clone() },
        SimOptions { disturbance: Disturbance::PowerStep { dp_pu: f64::NAN }, ..o.clone() },
    ] {
        assert!(matches!(simulate(&p, &bad), Err(SimError::BadOption { .. })), "{bad:?}");
    }
    // A re-dispatch beyond the transfer limit has no operating point.
    let (p, mut o) = demo(Mode::GFL, 0.7, 0.7);
    o.disturbance = Disturbance::PowerStep { dp_pu: 1.0 };
    assert!(matches!(simulate(&p, &o), Err(SimError::Model(_))));
}

#[test]
fn pencil_picks_the_mode_with_the_energy_not_the_rightmost_pole() {
    // A strong decaying 5 Hz mode and a faint growing 30 Hz one.
    let dt = 1e-3;
    let y: Vec<f64> = (0..2000)
        .map(|k| {
            let t = k as f64 * dt;
            (-0.5 * t).exp() * (2.0 * PI * 5.0 * t + 0.3).cos() + 1e-3 * (0.2 * t).exp() * (2.0 * PI * 30.0 * t).cos()
        })
        .collect();
    let modes = matrix_pencil(&y, dt, 8);
    let near =
        |f: f64, s: f64| modes.iter().any(|(p, _)| (p.im.abs() - 2.0 * PI * f).abs() < 1e-6 && (p.re - s).abs() < 1e-6);
    assert!(near(5.0, -0.5) && near(30.0, 0.2), "{modes:?}");
    let rep = dominant_oscillation(&y, dt, 0.0, Some(0.0), 0.2);
    let d = rep.dominant.unwrap();
    assert!((d.freq_hz - 5.0).abs() < 1e-6 && (d.sigma + 0.5).abs() < 1e-6 && !d.grows, "{d:?}");
    assert!((rep.fft_peak_hz.unwrap() - 5.0).abs() < 0.05);
}

#[test]
fn fft_agrees_with_a_direct_dft_and_finds_a_peak() {
    let n = 64;
    let x: Vec<Complex64> = (0..n).map(|k| Complex64::new((k as f64 * 0.37).sin(), (k as f64 * 0.11).cos())).collect();
    let mut f = x.clone();
    fft_in_place(f.as_mut_slice());
    for (k, fk) in f.iter().enumerate() {
        let d: Complex64 = x
            .iter()
            .enumerate()
            .map(|(j, xj)| xj * Complex64::from_polar(1.0, -2.0 * PI * (k * j) as f64 / n as f64))
            .sum();
        assert!((fk - d).norm() < 1e-9);
    }
    let y: Vec<f64> = (0..3000).map(|k| (2.0 * PI * 7.3 * k as f64 * 1e-3).sin() + 0.2).collect();
    assert!((fft_peak(&y, 1e-3, 0.5).unwrap() - 7.3).abs() < 0.02);
    assert!(
        fft_peak(&[1.0; 100], 1e-3, 0.5).is_some_and(|f| f.is_finite()) || fft_peak(&[1.0; 100], 1e-3, 0.5).is_none()
    );
    assert!(fft_peak(&[f64::NAN; 100], 1e-3, 0.5).is_none());
}

#[test]
fn csv_has_a_unit_header_and_one_row_per_sample() {
    let (p, mut o) = demo(Mode::HYB_DROOP, 0.15, 0.14);
    o.t_end = 0.1;
    o.t_step = 0.05;
    let (r, _) = run(&p, &o);
    assert_eq!(r.samples.len(), 201);
    let csv = hvc::csv::samples_to_csv(&r.samples);
    let mut lines = csv.lines();
    let header = lines.next().unwrap();
    assert!(header.starts_with("t_s,P_pu,Q_pu,Vpcc_pu,w_rad_s"));
    let cols = header.split(',').count();
    assert_eq!(lines.clone().count(), 201);
    assert!(lines.all(|l| l.split(',').count() == cols && l.split(',').all(|v| v.parse::<f64>().is_ok())));
}

#[test]
fn sim_command_prints_the_reading_and_writes_the_csv() {
    let out = std::env::temp_dir().join(format!("hvc_sim_test_{}.csv", std::process::id()));
    let argv: Vec<String> =
        ["--preset", "paper-demo", "--mode", "HYB_DROOP", "--T", "1.5", "--csv", out.to_str().unwrap()]
            .iter()
            .map(|s| s.to_string())
            .collect();
    let v = hvc::cli::run("sim", &argv).unwrap();
    assert_eq!(v["diverged"], false);
    assert!(v["diverged_at"].is_null() && v["reason"].is_null());
    assert_eq!(v["dominant"]["grows"], false);
    assert!(v["dominant"]["freq_hz"].as_f64().unwrap() > 1.0);
    assert!(v["fft_peak_hz"].as_f64().is_some());
    assert!(v["linear_prediction"]["stable"].as_bool().unwrap());
    let csv = std::fs::read_to_string(&out).unwrap();
    assert_eq!(csv.lines().count(), 1 + 3001);
    std::fs::remove_file(&out).ok();
    // Two reference steps at once are refused with a message.
    let argv: Vec<String> = ["--preset", "paper-demo", "--power-step", "0.1", "--voltage-step", "0.01"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    assert!(hvc::cli::run("sim", &argv).is_err());
}

#[test]
fn an_oscillation_below_the_noise_floor_of_the_trace_is_not_reported() {
    let dt = 1e-3;
    let trace = |amp: f64| -> Vec<f64> {
        (0..1500)
            .map(|k| {
                let t = k as f64 * dt;
                0.5 + amp * (3.0 * t).exp() * (2.0 * PI * 20.0 * t).cos()
            })
            .collect()
    };
    // Round-off on a trace at 0.5: a "growing" 20 Hz wiggle of 1e-17.
    let quiet = dominant_oscillation(&trace(1e-17), dt, 0.0, Some(0.5), 0.2);
    assert!(quiet.below_noise && quiet.dominant.is_none() && quiet.fft_peak_hz.is_none(), "{quiet:?}");
    assert!(quiet.modes.is_empty() && (quiet.noise_floor - 0.5 * hvc::analysis::oscillation::NOISE_REL).abs() < 1e-20);
    // A small but real one, 1e-6 of the trace, is read.
    let small = dominant_oscillation(&trace(1e-6), dt, 0.0, Some(0.5), 0.2);
    let d = small.dominant.expect("a 1e-6 oscillation is above the floor");
    assert!(!small.below_noise && (d.freq_hz - 20.0).abs() < 1e-3 && (d.sigma - 3.0).abs() < 1e-2, "{d:?}");
}
