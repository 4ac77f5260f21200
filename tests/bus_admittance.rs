//! The closed-loop bus admittance of SimplusGT's figures (MODEL.md
//! section 13): a voltage perturbation at a machine's input, its drawn
//! current out, everything else in the loop.

mod common;

use common::four_bus::default_case;
use common::{StiffSource, SHUNT, W0};
use hvc::analysis::network::bus_admittance::{
    closed_loop, closed_loop_at_bus, machine_alone, BusAdmittance, BusAdmittanceError, MachineTap,
};
use hvc::analysis::network::linearise_network;
use hvc::analysis::network::port::cut_at_bus;
use hvc::analysis::port::{inverse2, Workspace};
use hvc::model::apparatus::{Apparatus, Gfl, GflParams, Gfm, GfmParams, Machine, Sg, SgParams};
use hvc::model::network::presets::network_preset;
use hvc::model::network::BusKind;
use hvc::model::Dynamics;
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;

/// The default case's line, pu.
const Z_LINE: Complex64 = Complex64::new(0.01, 0.3);

/// Bus voltage and drawn current (global frame, pu, load convention) of
/// a device generating `p + j q` at `v = |v| e^{j theta}`.
fn op(v_mag: f64, theta: f64, p: f64, q: f64) -> (Complex64, Complex64) {
    let v = Complex64::from_polar(v_mag, theta);
    (v, -(Complex64::new(p, q) / v).conj())
}

fn machine(kind: usize, v: Complex64, i: Complex64) -> (Machine, Vec<f64>) {
    match kind {
        0 => {
            let (m, x) = Sg::init(&SgParams::default(), W0, v, i);
            (Machine::Sg(m), x)
        }
        1 => {
            let (m, x) = Gfm::init(&GfmParams::default(), W0, v, i);
            (Machine::Gfm(m), x)
        }
        _ => {
            let (m, x) = Gfl::init(&GflParams::default(), W0, v, i);
            (Machine::Gfl(m), x)
        }
    }
}

/// Each kind at a stiff source behind the default line, its closed loop
/// and the machine alone.
fn setups(theta: f64) -> Vec<(&'static [&'static str], BusAdmittance, BusAdmittance)> {
    let (v, i) = op(1.0, theta, 0.5, -0.1);
    (0..3)
        .map(|kind| {
            let (m, xm) = machine(kind, v, i);
            let nm = m.n();
            let alone = machine_alone(&m, &xm, [v.re, v.im]).expect("machine alone");
            let names = m.names();
            let (sys, x0) = StiffSource::at(m, xm, v, i, Z_LINE, SHUNT);
            let tap = MachineTap { offset: 0, v_state: nm, v_per_pu: 1.0 };
            let cl = closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).expect("closed loop");
            (names, cl, alone)
        })
        .collect()
}

/// `Y_rest` of the harness seen from the bus: the shunt `G || C` and the
/// line to the stiff source, dq frame at `W0` (`J = [[0, -1], [1, 0]]`).
fn y_rest(s: Complex64) -> Matrix2<Complex64> {
    let c = SHUNT.im / W0;
    let l = Z_LINE.im / W0;
    let sym = |a: Complex64, b: f64| Matrix2::new(a, Complex64::new(-b, 0.0), Complex64::new(b, 0.0), a);
    let shunt = sym(Complex64::new(SHUNT.re, 0.0) + s * c, SHUNT.im);
    let line = sym(Complex64::new(Z_LINE.re, 0.0) + s * l, Z_LINE.im);
    shunt + inverse2(&line).unwrap()
}

const FREQS: [f64; 10] = [-700.0, -55.0, -12.0, -1.3, -0.2, 0.2, 2.5, 9.0, 48.0, 1300.0];

/// The machine and the rest of the system are in series for a
/// perturbation at the machine's input: `Y^-1 = Y_dev^-1 + Y_rest^-1`,
/// with `Y_dev` from the machine alone and `Y_rest` written by hand.
#[test]
fn closed_loop_is_the_device_in_series_with_the_rest() {
    let mut ws = Workspace::default();
    for (names, cl, alone) in setups(0.3) {
        for f in FREQS {
            let s = Complex64::new(0.0, 2.0 * PI * f);
            let y = cl.y_global(s, &mut ws).unwrap();
            let yd = alone.y_global(s, &mut ws).unwrap();
            let want = inverse2(&(inverse2(&yd).unwrap() + inverse2(&y_rest(s)).unwrap())).unwrap();
            let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let err = (y - want).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(err < 1e-7 * scale, "{names:?} at {f} Hz: Y {y} vs series {want}");
        }
    }
}

/// A real dq model: `Y_dq+` at `-f` is the conjugate of `Y_dq-` at `+f`.
#[test]
fn y_plus_at_minus_f_is_the_conjugate_of_y_minus_at_f() {
    for (names, cl, _) in setups(-0.4) {
        let pos = cl.curve(&FREQS.map(f64::abs)).unwrap();
        let neg = cl.curve(&FREQS.map(|f| -f.abs())).unwrap();
        for (p, n) in pos.iter().zip(&neg) {
            let d = (n.y_plus - p.y_minus.conj()).norm();
            assert!(d < 1e-9 * p.y_minus.norm().max(1e-3), "{names:?} at {} Hz: {} vs {}", p.f_hz, n.y_plus, p.y_minus);
        }
    }
}

fn rot(a: f64) -> Matrix2<Complex64> {
    let (s, c) = a.sin_cos();
    Matrix2::new(c, -s, s, c).map(|v| Complex64::new(v, 0.0))
}

/// Moving the whole operating point by an angle leaves `Y_dq+`, `Y_dq-`
/// and `Y_dq` in the bus-voltage frame unchanged; the global-frame `Y_dq`
/// turns with it (`R Y R^T`).
#[test]
fn sequence_admittances_do_not_depend_on_the_frame_angle() {
    let a = setups(0.0);
    let b = setups(1.1);
    for ((names, ca, _), (_, cb, _)) in a.iter().zip(&b) {
        let pa = ca.curve(&FREQS).unwrap();
        let pb = cb.curve(&FREQS).unwrap();
        for (x, y) in pa.iter().zip(&pb) {
            let tol = 1e-8 * x.y_plus.norm().max(x.y_minus.norm());
            assert!((x.y_plus - y.y_plus).norm() < tol, "{names:?} at {} Hz", x.f_hz);
            assert!((x.y_minus - y.y_minus).norm() < tol, "{names:?} at {} Hz", x.f_hz);
            let d = (x.y_dq_bus - y.y_dq_bus).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(d < 1e-8 * x.y_dq_bus.iter().map(|z| z.norm()).fold(0.0, f64::max));
            let turned = rot(1.1) * x.y_dq * rot(1.1).transpose();
            let d = (turned - y.y_dq).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(d < 1e-8 * x.y_dq.iter().map(|z| z.norm()).fold(0.0, f64::max), "{names:?} at {} Hz", x.f_hz);
        }
    }
}

/// A tap outside the state vector is a typed error, not a panic.
#[test]
fn a_tap_outside_the_system_is_refused() {
    let (v, i) = op(1.0, 0.0, 0.5, 0.0);
    let (m, xm) = machine(1, v, i);
    let (sys, x0) = StiffSource::at(m, xm, v, i, Z_LINE, SHUNT);
    let tap = MachineTap { offset: 0, v_state: sys.dim() - 1, v_per_pu: 1.0 };
    assert!(closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).is_err());
    let tap = MachineTap { offset: 5, v_state: 12, v_per_pu: 1.0 };
    assert!(closed_loop(&sys, &x0, &sys.scales(), &sys.m, tap).is_err());
}

/// The reference files of SimplusGT's published figures.
const REFERENCE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/simplus-4bus");

/// The rows of a reference CSV (comment lines and the header dropped).
fn rows(file: &str) -> Vec<Vec<String>> {
    let text = std::fs::read_to_string(format!("{REFERENCE}/{file}")).expect("reference file");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .skip(1)
        .map(|l| l.split(',').map(|s| s.trim().to_string()).collect())
        .collect()
}

/// The closed loop at every machine bus of the `simplus-4bus` preset
/// (SimplusGT's default case through the network of the file format),
/// buses B1..B4 as indices 0..4.
fn default_case_closed_loops() -> Vec<BusAdmittance> {
    let lin = linearise_network(&network_preset("simplus-4bus").unwrap()).unwrap();
    (1..=4).map(|b| closed_loop_at_bus(&lin, &format!("B{b}")).expect("closed loop")).collect()
}

/// The same from the pu test harness of `common::four_bus` (its own
/// power flow and state equation).
fn harness_closed_loops() -> Vec<BusAdmittance> {
    let (sys, x0) = default_case();
    (0..4)
        .map(|b| {
            let tap = MachineTap { offset: sys.offsets[b], v_state: sys.v0 + 2 * b, v_per_pu: 1.0 };
            closed_loop(&sys, &x0, &sys.scales, &sys.machines[b], tap).expect("closed loop")
        })
        .collect()
}

/// The network of the file format (SI dq states, its own power flow) and
/// the pu harness give the same closed loop at every bus, in both frames.
#[test]
fn the_preset_and_the_pu_harness_give_the_same_closed_loop() {
    let freqs = [-1000.0, -30.0, -3.0, -0.3, 0.1, 1.0, 10.0, 100.0, 3000.0];
    for (b, (net, pu)) in default_case_closed_loops().iter().zip(harness_closed_loops()).enumerate() {
        for (x, y) in net.curve(&freqs).unwrap().iter().zip(pu.curve(&freqs).unwrap()) {
            for (m, n) in [(x.y_dq, y.y_dq), (x.y_dq_bus, y.y_dq_bus)] {
                let scale = n.iter().map(|z| z.norm()).fold(0.0, f64::max);
                let d = (m - n).iter().map(|z| z.norm()).fold(0.0, f64::max);
                assert!(d < 1e-6 * scale, "B{} at {} Hz: {m} vs {n}", b + 1, x.f_hz);
            }
        }
    }
}

/// On the preset the closed loop at each bus is the machine alone in
/// series with the rest of the system as `cut_at_bus` sees it from that
/// bus, plus the bus's own shunt C (B3 is the from end of L34, ratio 0.99:
/// the rest must count the line's current there as `i / T`).
#[test]
fn on_the_preset_the_closed_loop_is_the_machine_in_series_with_the_rest() {
    let lin = linearise_network(&network_preset("simplus-4bus").unwrap()).unwrap();
    let sys = &lin.system;
    let mut ws = Workspace::default();
    for b in ["B1", "B2", "B3", "B4"] {
        let cl = closed_loop_at_bus(&lin, b).unwrap();
        let cut = cut_at_bus(&lin, b).unwrap();
        let bus = &sys.buses[sys.bus_index(b).unwrap()];
        let (mc, o) = (&sys.machines[bus.machine.unwrap()], bus.offset.unwrap());
        let v = [lin.x0[o] / sys.base.vdq, lin.x0[o + 1] / sys.base.vdq];
        let alone = machine_alone(&mc.m, &lin.x0[mc.offset..mc.offset + mc.n], v).unwrap();
        for f in FREQS {
            let s = Complex64::new(0.0, 2.0 * PI * f);
            let y = cl.y_global(s, &mut ws).unwrap();
            let yd = alone.y_global(s, &mut ws).unwrap();
            // The rest is cut without the bus's own shunt C (its voltage
            // states): it sits beside the rest, (s C) I + W0 C J.
            let (cs, cw) = (s * bus.c * cut.zbase, sys.base.w0 * bus.c * cut.zbase);
            let y_c = Matrix2::new(cs, Complex64::new(-cw, 0.0), Complex64::new(cw, 0.0), cs);
            let yr = cut.y_rest_grid(s, &mut ws).unwrap() * Complex64::new(cut.zbase, 0.0) + y_c;
            let want = inverse2(&(inverse2(&yd).unwrap() + inverse2(&yr).unwrap())).unwrap();
            let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
            let err = (y - want).iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(err < 1e-7 * scale, "{b} at {f} Hz: closed loop {y} vs series {want}");
        }
    }
}

/// At a machine's bus the cut puts the machine on the device side: its
/// admittance there is the machine alone (pu -> S, bus-voltage frame), and
/// the rest holds neither its states nor the bus voltage's, so none of its
/// poles count as the rest's.
#[test]
fn cut_at_a_machine_bus_has_the_machine_alone_as_the_device() {
    let lin = linearise_network(&network_preset("simplus-4bus").unwrap()).unwrap();
    let sys = &lin.system;
    let mut ws = Workspace::default();
    for b in ["B1", "B2", "B3", "B4"] {
        let cut = cut_at_bus(&lin, b).unwrap();
        let bus = &sys.buses[sys.bus_index(b).unwrap()];
        let (mc, o) = (&sys.machines[bus.machine.unwrap()], bus.offset.unwrap());
        assert_eq!(cut.rest.a_scaled.nrows(), sys.n - mc.n - 2, "{b}: the rest keeps the machine's states");
        let v = [lin.x0[o] / sys.base.vdq, lin.x0[o + 1] / sys.base.vdq];
        let alone = machine_alone(&mc.m, &lin.x0[mc.offset..mc.offset + mc.n], v).unwrap();
        let c = cut.angle.cos();
        let sn = cut.angle.sin();
        let r = Matrix2::new(c, -sn, sn, c).map(|x| Complex64::new(x, 0.0));
        for f in FREQS {
            let p = cut.point(f, &mut ws).unwrap();
            let got = p.y_device.expect("a device at a machine's bus") * Complex64::new(cut.zbase, 0.0);
            let want = r.transpose() * alone.y_global(Complex64::new(0.0, 2.0 * PI * f), &mut ws).unwrap() * r;
            let err = (got - want).iter().map(|z| z.norm()).fold(0.0, f64::max);
            let scale = want.iter().map(|z| z.norm()).fold(0.0, f64::max);
            assert!(err <= 1e-9 * scale, "{b} at {f} Hz: {got} vs {want}");
        }
    }
}

/// On the preset too, `Y_dq+(-f) = conj(Y_dq-(f))`.
#[test]
fn on_the_preset_y_plus_at_minus_f_is_the_conjugate_of_y_minus_at_f() {
    for (b, cl) in default_case_closed_loops().iter().enumerate() {
        let pos = cl.curve(&FREQS.map(f64::abs)).unwrap();
        let neg = cl.curve(&FREQS.map(|f| -f.abs())).unwrap();
        for (p, n) in pos.iter().zip(&neg) {
            assert!((n.y_plus - p.y_minus.conj()).norm() < 1e-9 * p.y_minus.norm(), "B{} at {} Hz", b + 1, p.f_hz);
        }
    }
}

/// A bus without a SimplusGT apparatus and an unknown bus are typed
/// errors that name the buses that have one.
#[test]
fn a_bus_without_an_apparatus_is_refused_by_name() {
    let lin = linearise_network(&network_preset("net-ring").unwrap()).unwrap();
    let bus = lin.system.buses.iter().find(|b| b.kind != BusKind::Grid).unwrap().name.clone();
    match closed_loop_at_bus(&lin, &bus) {
        Err(e @ BusAdmittanceError::NoMachine { .. }) => assert!(e.to_string().contains(&bus), "{e}"),
        other => panic!("expected NoMachine, got {other:?}"),
    }
    let lin = linearise_network(&network_preset("simplus-4bus").unwrap()).unwrap();
    match closed_loop_at_bus(&lin, "B9") {
        Err(e @ BusAdmittanceError::UnknownBus { .. }) => assert!(e.to_string().contains("B1, B2, B3, B4"), "{e}"),
        other => panic!("expected UnknownBus, got {other:?}"),
    }
}

fn bus_index(name: &str) -> usize {
    name.trim_start_matches("bus").parse::<usize>().expect("bus name") - 1
}

/// SimplusGT's Figure 201: the closed-loop `|Y_dq+|` at buses 3 and 4
/// lies in the band of the curve's pixels at every tabulated frequency off
/// the steep resonance (bus 3 at -30 Hz), widened by the reading of the
/// frequency axis: 5 % (the one point that needs it is bus 3 at -100 Hz,
/// on the flank rising to the -30 Hz resonance, measured 4.8 % above the
/// band; |Y_dd| there matches Figure 200 to 0.2 %).
#[test]
fn closed_loop_y_plus_at_buses_3_and_4_lies_in_simplus_figure_201() {
    let cls = default_case_closed_loops();
    let mut ws = Workspace::default();
    let mut checked = 0;
    for r in rows("ydqplus_figure201.csv") {
        let (bus, f): (&str, f64) = (&r[0], r[1].parse().unwrap());
        let (lo, hi): (f64, f64) = (r[3].parse().unwrap(), r[4].parse().unwrap());
        if !(bus == "bus3" || bus == "bus4") || (bus == "bus3" && f == -30.0) {
            continue;
        }
        let y = cls[bus_index(bus)].point(f, &mut ws).unwrap().y_plus.norm();
        assert!(y > lo / 1.05 && y < hi * 1.05, "{bus} at {f} Hz: |Y_dq+| {y:.4} outside [{lo}, {hi}]");
        checked += 1;
    }
    assert_eq!(checked, 27);
}

/// The difference of two phases in degrees, folded into (-180, 180].
fn phase_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(360.0);
    if d > 180.0 {
        d - 360.0
    } else {
        d
    }
}

/// SimplusGT's Figure 200: `|Y_dd|` and its phase at buses 2-4 in the
/// global frame (the slack's angle), within the reading precision (a few
/// per cent, a few degrees; steep points, bus 2 at 3 Hz and the notch of
/// bus 4 at 10 Hz, 10 %). Left out: the phases at 3000 Hz of bus 2 (read
/// +64.8 degrees, here -63.9: the figure's sign) and bus 3 (read 2.8, here
/// 13.3, where the phase falls 230 degrees a decade; its |Y_dd| matches to
/// 0.2 %), and bus 2's at 1000 Hz (not readable). In the frame of
/// each bus's own voltage the figure is not matched (bus 3 at 1 Hz is a
/// third off): SimplusGT draws the global frame.
#[test]
fn closed_loop_y_dd_at_buses_2_to_4_is_simplus_figure_200_in_the_global_frame() {
    let cls = default_case_closed_loops();
    let mut ws = Workspace::default();
    let mut worst_bus_frame: f64 = 0.0;
    for r in rows("ydd_figure200.csv") {
        let (bus, f): (&str, f64) = (&r[0], r[1].parse().unwrap());
        let (mag, phase): (f64, f64) = (r[2].parse().unwrap(), r[3].parse().unwrap());
        let p = cls[bus_index(bus)].point(f, &mut ws).unwrap();
        let y = p.y_dq[(0, 0)];
        let steep = (bus == "bus2" && f == 3.0) || (bus == "bus4" && f == 10.0);
        let tol = if steep { 0.10 } else { 0.05 };
        assert!((y.norm() / mag - 1.0).abs() < tol, "{bus} at {f} Hz: |Y_dd| {:.4} vs {mag}", y.norm());
        if phase.is_finite() && !(bus != "bus4" && f == 3000.0) {
            let gap = phase_gap(y.arg().to_degrees(), phase);
            assert!(gap.abs() < 5.0, "{bus} at {f} Hz: phase {:.1} vs {phase} degrees", y.arg().to_degrees());
        }
        worst_bus_frame = worst_bus_frame.max((p.y_dq_bus[(0, 0)].norm() / mag - 1.0).abs());
    }
    assert!(worst_bus_frame > 0.3, "the bus-voltage frame matches too: {worst_bus_frame}");
}

mod cli {
    use std::process::Command;

    fn hvc(args: &[&str]) -> (bool, String, String) {
        let out = Command::new(env!("CARGO_BIN_EXE_hvc")).args(args).output().expect("run hvc");
        (out.status.success(), String::from_utf8_lossy(&out.stdout).into(), String::from_utf8_lossy(&out.stderr).into())
    }

    fn c(v: &serde_json::Value) -> (f64, f64) {
        (v[0].as_f64().unwrap(), v[1].as_f64().unwrap())
    }

    /// `hvc admittance --bus B --closed-loop --freq F --mirror` prints the
    /// closed loop at -F and F: `Y_dq+` of Figure 201's band at bus 4,
    /// 10 Hz, the conjugate identity between the two points, and the 2x2.
    #[test]
    fn closed_loop_admittance_on_the_command_line() {
        let (ok, out, err) = hvc(&[
            "admittance",
            "--preset",
            "simplus-4bus",
            "--bus",
            "B4",
            "--closed-loop",
            "--freq",
            "10",
            "--mirror",
        ]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        let pts = v["points"].as_array().unwrap();
        assert_eq!(pts.len(), 2);
        assert_eq!((pts[0]["f_hz"].as_f64(), pts[1]["f_hz"].as_f64()), (Some(-10.0), Some(10.0)));
        let (re, im) = c(&pts[1]["closed_loop"]["y_plus_pu"]);
        let mag = re.hypot(im);
        assert!(mag > 0.1753 && mag < 0.211, "|Y_dq+| at 10 Hz: {mag}");
        let (pr, pi) = c(&pts[0]["closed_loop"]["y_plus_pu"]);
        let (mr, mi) = c(&pts[1]["closed_loop"]["y_minus_pu"]);
        assert!((pr - mr).abs() < 1e-9 && (pi + mi).abs() < 1e-9);
        assert_eq!(pts[1]["closed_loop"]["y_dq_pu"].as_array().unwrap().len(), 2);
    }

    /// On a bus without SimplusGT apparatus, or on a single-device file,
    /// `--closed-loop` is refused with a sentence that says why.
    #[test]
    fn closed_loop_without_an_apparatus_is_refused() {
        let (ok, _, err) = hvc(&["admittance", "--preset", "net-feeder", "--bus", "B0", "--closed-loop"]);
        assert!(!ok && err.contains("SG, SGT_GFM or SGT_GFL"), "{err}");
        let (ok, _, err) = hvc(&["admittance", "--preset", "paper-demo", "--closed-loop"]);
        assert!(!ok && err.contains("network file"), "{err}");
    }
    /// `hvc gnc` at a machine's bus of a network without an infinite bus:
    /// the eigenvalue verdict leaves the reference mode out (at +6e-13
    /// 1/s on this case, so counting raw eigenvalues would call it
    /// unstable), and the GNC says why it needs one of the paper's
    /// inverters there.
    #[test]
    fn gnc_at_a_machine_bus_does_not_count_the_reference_mode() {
        let (ok, out, err) = hvc(&["gnc", "--preset", "simplus-4bus", "--bus", "B3", "--no-loci"]);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&out).unwrap();
        assert_eq!(v["eigen"]["rhp_poles"].as_u64(), Some(0), "{out}");
        assert_eq!(v["eigen"]["stable"].as_bool(), Some(true), "{out}");
        assert!(v["gnc"]["error"].as_str().unwrap_or_default().contains("paper's inverters"), "{out}");
    }
    /// `--svg OUT` with `--closed-loop` draws Y_dq+ as SimplusGT does:
    /// both sides, the machine alone, the rest and the closed loop.
    #[test]
    fn closed_loop_svg_has_both_sides_and_three_curves() {
        let out = std::env::temp_dir().join(format!("hvc-ydq-plus-{}.svg", std::process::id()));
        let o = out.to_str().unwrap();
        let args = [
            "admittance",
            "--preset",
            "simplus-4bus",
            "--bus",
            "B3",
            "--closed-loop",
            "--freq",
            "0.3:1000:40",
            "--svg",
            o,
        ];
        let (ok, json, err) = hvc(&args);
        assert!(ok, "{err}");
        let v: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(v["svg"].as_str(), Some(o));
        let svg = std::fs::read_to_string(&out).unwrap();
        let _ = std::fs::remove_file(&out);
        for label in ["machine at B3 alone", "rest of the system seen from B3", "closed loop at B3", "f &lt; 0"] {
            assert!(svg.contains(label) || svg.contains(&label.replace("&lt;", "<")), "no {label}");
        }
    }
}
