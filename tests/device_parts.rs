//! The device made of parts reproduces the state equation it replaced:
//! for every part set (every `sync x d loop x q loop`, every delay kind,
//! with and without the PLL output filter, the Q-V droop filter, the
//! power feedback and the virtual resistance, at both power-measurement
//! points), the state names and order, `f(x)` off the operating point and
//! the Jacobian at the operating point match fingerprints recorded from
//! the single ~100-line `device_rhs` the parts replaced (commit 475779e).
//! A dropped part, a part evaluated before the signal it reads is
//! written, a state in the wrong slot or a changed term changes a
//! fingerprint.
//!
//! The fingerprints are weighted sums with weights that differ for every
//! entry, so a swap of two entries shows as well as a changed value.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::model::device::DeviceLayout;
use hvc::model::network::init::solve_network;
use hvc::model::network::{NetworkParams, NetworkSpec};
use hvc::model::operating_point::solve;
use hvc::model::options::{DelayKind, PowerPoint};
use hvc::model::presets::preset;
use hvc::model::system::StateLayout;
use hvc::model::{AxisLoop, Dynamics, Mode, Params, SyncKind};
use num_complex::Complex64;

/// Every part set the mode type and the options allow, named
/// `sync/d/q/delay/tau/nq/kqp/rv/meas`.
fn combos() -> Vec<(String, Params)> {
    let mut out = vec![];
    let base = Params::from_scenario(&preset("paper-demo", Mode::GFM).unwrap()).unwrap();
    let syncs = [SyncKind::Droop, SyncKind::Pll];
    let loops = [AxisLoop::Voltage, AxisLoop::Current];
    let delays = [DelayKind::None, DelayKind::Pade1, DelayKind::Lag1];
    for sync in syncs {
        for d_loop in loops {
            for q_loop in loops {
                for delay in delays {
                    for mask in 0..16u32 {
                        for meas in [PowerPoint::Pcc, PowerPoint::Inverter] {
                            // The inverter-side measurement on the full
                            // option mask only: it changes one signal.
                            if meas == PowerPoint::Inverter && mask != 15 {
                                continue;
                            }
                            let mut p = base.clone();
                            p.mode = Mode { sync, d_loop, q_loop };
                            p.delay = delay;
                            p.p_meas = meas;
                            // Nonzero, non-unit feed-forward and decoupling so
                            // that their terms count.
                            p.gains.vff = 0.7;
                            p.gains.dec = 0.9;
                            p.gains.tau_pll = if mask & 1 != 0 { 2e-3 } else { 0.0 };
                            p.gains.nq = if mask & 2 != 0 { 0.005353 } else { 0.0 };
                            p.gains.kqp = if mask & 4 != 0 { -0.0046 } else { 0.0 };
                            p.gains.rv = if mask & 8 != 0 { 0.86 } else { 0.0 };
                            p.gains.wpf = 390.0;
                            let name = format!(
                                "{sync:?}/{d_loop:?}/{q_loop:?}/{delay:?}/tau{}/nq{}/kqp{}/rv{}/{meas:?}",
                                mask & 1,
                                (mask >> 1) & 1,
                                (mask >> 2) & 1,
                                (mask >> 3) & 1
                            );
                            out.push((name, p));
                        }
                    }
                }
            }
        }
    }
    out
}

/// What a part set computes: its state names in order, `f` at a point
/// off the equilibrium (scaled per state, weighted sum and absolute sum)
/// and the per-unit Jacobian at the equilibrium (weighted and absolute
/// sums).
#[derive(Debug)]
struct Fingerprint {
    names: String,
    f_sum: f64,
    f_abs: f64,
    j_sum: f64,
    j_abs: f64,
}

fn fingerprint(p: &Params) -> Fingerprint {
    let (sys, x0, _) = solve(p).unwrap();
    let n = sys.dim();
    let s = sys.layout.scales(p);
    let w0 = p.base.w0;
    let xp: Vec<f64> = (0..n).map(|i| x0[i] + 0.01 * s[i] * (1.7 * i as f64 + 0.3).sin()).collect();
    let mut f = vec![0.0; n];
    sys.rhs(&xp, &mut f);
    let (mut f_sum, mut f_abs) = (0.0, 0.0);
    for i in 0..n {
        let v = f[i] / (s[i] * w0);
        f_sum += v * (0.9 * i as f64 + 0.1).cos();
        f_abs += v.abs();
    }
    // Complex-step Jacobian: exact to rounding, column by column.
    let h = 1e-30;
    let (mut j_sum, mut j_abs) = (0.0, 0.0);
    let mut xc: Vec<Complex64> = x0.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    let mut fc = vec![Complex64::new(0.0, 0.0); n];
    for j in 0..n {
        xc[j].im = h;
        sys.rhs(&xc, &mut fc);
        xc[j].im = 0.0;
        for i in 0..n {
            let a = fc[i].im / h * s[j] / s[i] / w0;
            j_sum += a * (0.37 * i as f64 + 1.3 * j as f64 + 0.5).cos();
            j_abs += a.abs();
        }
    }
    Fingerprint { names: sys.layout.names.join(" "), f_sum, f_abs, j_sum, j_abs }
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-10 * scale.abs().max(1e-300)
}

#[test]
fn every_part_set_reproduces_the_recorded_state_equation() {
    let combos = combos();
    assert_eq!(combos.len(), RECORDED.len(), "one recorded fingerprint per part set");
    let mut bad = vec![];
    for ((name, p), rec) in combos.iter().zip(RECORDED) {
        assert_eq!(name, rec.0, "recorded table out of step with combos()");
        let fp = fingerprint(p);
        if fp.names != rec.1 {
            bad.push(format!("{name}: states {:?}, recorded {:?}", fp.names, rec.1));
            continue;
        }
        let ok = close(fp.f_sum, rec.2, rec.3)
            && close(fp.f_abs, rec.3, rec.3)
            && close(fp.j_sum, rec.4, rec.5)
            && close(fp.j_abs, rec.5, rec.5);
        if !ok {
            bad.push(format!("{name}: {fp:?}, recorded {rec:?}"));
        }
    }
    assert!(bad.is_empty(), "{} of {} part sets changed:\n{}", bad.len(), combos.len(), bad.join("\n"));
}

/// The index view names the state it points at, for every part set, and
/// the single-device layout is the device's with the line current last.
#[test]
fn the_index_view_points_at_the_named_states() {
    for (name, p) in combos() {
        let l = StateLayout::new(&p);
        let at = |k: usize| l.names[k];
        let pairs = [(l.il, "i_ld"), (l.il + 1, "i_lq"), (l.vc, "v_cd"), (l.vc + 1, "v_cq"), (l.gi, "gi_d")];
        for (k, want) in pairs {
            assert_eq!(at(k), want, "{name}");
        }
        let sync = if p.mode.sync == SyncKind::Droop { "w" } else { "w_i" };
        assert_eq!(at(l.sync), sync, "{name}");
        assert_eq!(at(l.delta), "delta", "{name}");
        assert_eq!((at(l.ig), at(l.ig + 1), l.n), ("i_gD", "i_gQ", l.ig + 2), "{name}");
        let optional =
            [(l.u, "u_d"), (l.gv_d, "gv_d"), (l.gv_q, "gv_q"), (l.w_pll, "w_pll"), (l.qf, "qf"), (l.pf, "pf")];
        for (k, want) in optional {
            assert_eq!(k.map(at), l.names.contains(&want).then_some(want), "{name}: {want}");
        }
        let d = DeviceLayout::new(&p);
        assert_eq!((d.n, &d.names[..]), (l.ig, &l.names[..l.ig]), "{name}");
        assert_eq!(d, l.device, "{name}");
    }
}

/// A network device is the device alone: its states are the single-device
/// layout without the line current, named and ordered the same, and
/// inside a network it computes the same derivatives as on its own, fed
/// the current it sends into the network.
#[test]
fn a_network_device_is_the_device_without_the_line() {
    let spec = NetworkSpec::from_json(MESH).unwrap();
    let np = NetworkParams::from_spec(&spec).unwrap();
    let (net, x, _) = solve_network(&np).unwrap();
    assert_eq!(net.devices.len(), 3);
    for d in &net.devices {
        let (single, _, _) = solve(&d.sys.params).unwrap();
        assert_eq!(d.n, single.dim() - 2, "{}: the device's own count", d.name);
        assert_eq!(d.n, d.sys.layout.n, "{}: n is the device's own layout", d.name);
        let want: Vec<String> = single.layout.names[..d.n].iter().map(|s| format!("{}.{s}", d.name)).collect();
        assert_eq!(&net.names()[d.offset..d.offset + d.n], &want[..], "{}: names and order", d.name);
    }
    let xp: Vec<f64> = x.iter().enumerate().map(|(i, v)| v + 0.01 * net.scales[i] * (1.3 * i as f64).sin()).collect();
    let mut dx = vec![0.0; net.n];
    net.rhs(&xp, &mut dx);
    let (states, _) = net.device_states(&xp);
    for (d, xd) in net.devices.iter().zip(&states) {
        let mut own = vec![0.0; d.n];
        d.sys.rhs(&xd[..d.n], [xd[d.n], xd[d.n + 1]], &mut own);
        assert_eq!(&dx[d.offset..d.offset + d.n], &own[..], "{}: same derivatives inside the network", d.name);
    }
}

/// Three devices of different modes on a meshed network.
const MESH: &str = r#"{
  "buses": [{"name": "B0", "C": 1e-5, "G": 0.001}, {"name": "B2", "G": 0.004}],
  "devices": [
    {"name": "gfl", "bus": "B1", "mode": "GFL", "preset": "paper-demo", "S": 1500, "op": {"P": 0.5, "Q": 0.1}},
    {"name": "gfm", "bus": "B2", "mode": "GFM", "preset": "paper-demo", "S": 1000, "S_ref": 1500, "op": {"P": 0.3, "V": 1.02}},
    {"name": "hyb", "bus": "B3", "mode": "HYB_PLL", "preset": "paper-demo", "S": 2000, "S_ref": 1500, "op": {"P": -0.2, "Q": 0.0}}
  ],
  "lines": [
    {"name": "L1", "from": "B1", "to": "B0", "Zg": 0.1, "Rg": 0.1},
    {"name": "L2", "from": "B2", "to": "B0", "Zg": 0.12, "Rg": 0.1},
    {"name": "L3", "from": "B3", "to": "B1", "Zg": 0.08, "Rg": 0.05},
    {"name": "L4", "from": "B3", "to": "B2", "Zg": 0.09, "Rg": 0.05},
    {"name": "Lf", "from": "B0", "to": "grid", "Zg": 0.3, "Rg": 0.2}
  ]}"#;

/// Prints the table below from the current code. Run only when the model
/// is meant to change (`cargo test --test device_parts -- --ignored
/// --nocapture`), and say why in the commit.
#[test]
#[ignore]
fn print_recorded_fingerprints() {
    println!("const RECORDED: &[(&str, &str, f64, f64, f64, f64)] = &[");
    for (name, p) in combos() {
        let f = fingerprint(&p);
        println!("    ({name:?}, {:?}, {:?}, {:?}, {:?}, {:?}),", f.names, f.f_sum, f.f_abs, f.j_sum, f.j_abs);
    }
    println!("];");
}

/// `(part set, state names, f weighted sum, f absolute sum, J weighted
/// sum, J absolute sum)`, recorded from the code before the parts.
#[rustfmt::skip]
const RECORDED: &[(&str, &str, f64, f64, f64, f64)] = &[
    ("Droop/Voltage/Voltage/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 0.22429267446397796, 0.41094910797169276, 24.993257308735547, 169.6535010575249),
    ("Droop/Voltage/Voltage/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 0.22429267446397796, 0.41094910797169276, 24.993257308735547, 169.6535010575249),
    ("Droop/Voltage/Voltage/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.250766026200935, 0.45242809580781995, 26.11980559655776, 170.9469196542616),
    ("Droop/Voltage/Voltage/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.250766026200935, 0.45242809580781995, 26.11980559655776, 170.9469196542616),
    ("Droop/Voltage/Voltage/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.24988792499551807, 0.4491591514030925, 29.1913867635592, 172.84874175566387),
    ("Droop/Voltage/Voltage/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.24988792499551807, 0.4491591514030925, 29.1913867635592, 172.84874175566387),
    ("Droop/Voltage/Voltage/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 0.10322602595632521, 0.473355660076587, 17.871922818920197, 174.14216035240057),
    ("Droop/Voltage/Voltage/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 0.10322602595632521, 0.473355660076587, 17.871922818920197, 174.14216035240057),
    ("Droop/Voltage/Voltage/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 0.22349263170144165, 0.4100879458492909, 24.859141624652754, 169.9514006070354),
    ("Droop/Voltage/Voltage/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 0.22349263170144165, 0.4100879458492909, 24.859141624652754, 169.9514006070354),
    ("Droop/Voltage/Voltage/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.24996598343839543, 0.45156693368541484, 25.985689912474967, 171.2448192037721),
    ("Droop/Voltage/Voltage/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.24996598343839543, 0.45156693368541484, 25.985689912474967, 171.2448192037721),
    ("Droop/Voltage/Voltage/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.24908788223298176, 0.4482979892806906, 29.057271079476408, 173.1466413051744),
    ("Droop/Voltage/Voltage/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.24908788223298176, 0.4482979892806906, 29.057271079476408, 173.1466413051744),
    ("Droop/Voltage/Voltage/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 0.10242598319378562, 0.4724944979541819, 17.737807134837404, 174.4400599019111),
    ("Droop/Voltage/Voltage/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 0.10242598319378562, 0.4724944979541819, 17.737807134837404, 174.4400599019111),
    ("Droop/Voltage/Voltage/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 0.11362609103170077, 0.4657542270178772, 15.972392156805542, 174.56796159685103),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 2.2222871756978435, 4.296962777655614, 202.4115439974436, 876.2903491077245),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 2.2222871756978435, 4.296962777655614, 202.4115439974436, 876.2903491077245),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 2.185543172048884, 4.289765734330551, 191.55171083064087, 878.595891919982),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 2.185543172048884, 4.289765734330551, 191.55171083064087, 878.595891919982),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 2.1949431357704117, 4.296506533488405, 189.07370251268168, 879.4855898058636),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 2.1949431357704117, 4.296506533488405, 189.07370251268168, 879.4855898058636),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 2.2204488401282854, 4.280447294005851, 197.05080656553503, 881.7911326181209),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 2.2204488401282854, 4.280447294005851, 197.05080656553503, 881.7911326181209),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 2.224875163124061, 4.299819894468264, 203.00153987974423, 877.4012757685257),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 2.224875163124061, 4.299819894468264, 203.00153987974423, 877.4012757685257),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 2.188131159475102, 4.292622851143201, 192.1417067129415, 879.7068185807832),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 2.188131159475102, 4.292622851143201, 192.1417067129415, 879.7068185807832),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 2.197531123196629, 4.299363650301054, 189.6636983949823, 880.5965164666648),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 2.197531123196629, 4.299363650301054, 189.6636983949823, 880.5965164666648),
    ("Droop/Voltage/Voltage/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 2.2230368275545036, 4.283304410818502, 197.64080244783565, 882.902059278922),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 2.2230368275545036, 4.283304410818502, 197.64080244783565, 882.902059278922),
    ("Droop/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 2.2217503987952187, 4.271687872159864, 198.06548764148127, 883.0299609738619),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 1.0211506701367692, 2.207024568920226, 91.98387668400377, 433.5150578099354),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 1.0211506701367692, 2.207024568920226, 91.98387668400377, 433.5150578099354),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.9833441384661777, 2.1986476806254047, 80.8715500767394, 435.03339289901015),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.9833441384661777, 2.1986476806254047, 80.8715500767394, 435.03339289901015),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.9938066302093368, 2.2065683247530177, 78.64603519924191, 436.71029850807435),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.9938066302093368, 2.2065683247530177, 78.64603519924191, 436.71029850807435),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 1.0182498065455803, 2.1893292403007076, 86.3706458116335, 438.2286335971491),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 1.0182498065455803, 2.1893292403007076, 86.3706458116335, 438.2286335971491),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 1.022055738664795, 2.2080129506443718, 92.21393540637817, 433.9936300508438),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w delta i_gD i_gQ", 1.022055738664795, 2.2080129506443718, 92.21393540637817, 433.9936300508438),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.9842492069942034, 2.19963606234955, 81.10160879911379, 435.5119651399186),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf delta i_gD i_gQ", 0.9842492069942034, 2.19963606234955, 81.10160879911379, 435.5119651399186),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.9947116987373624, 2.2075567064771633, 78.87609392161627, 437.18887074898277),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w pf delta i_gD i_gQ", 0.9947116987373624, 2.2075567064771633, 78.87609392161627, 437.18887074898277),
    ("Droop/Voltage/Voltage/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 1.019154875073606, 2.1903176220248524, 86.60070453400789, 438.7072058380575),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 1.019154875073606, 2.1903176220248524, 86.60070453400789, 438.7072058380575),
    ("Droop/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w qf pf delta i_gD i_gQ", 1.0178684463143206, 2.1787010833662133, 87.02538972765346, 438.8351075329974),
    ("Droop/Voltage/Current/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w delta i_gD i_gQ", 0.08828418371877123, 0.40024362410370257, 37.55833986983782, 149.65342617145168),
    ("Droop/Voltage/Current/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w delta i_gD i_gQ", 0.08828418371877123, 0.40024362410370257, 37.55833986983782, 149.65342617145168),
    ("Droop/Voltage/Current/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf delta i_gD i_gQ", 0.18816613757343503, 0.38541514907588315, 37.7794306085716, 150.94684476818838),
    ("Droop/Voltage/Current/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf delta i_gD i_gQ", 0.18816613757343503, 0.38541514907588315, 37.7794306085716, 150.94684476818838),
    ("Droop/Voltage/Current/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w pf delta i_gD i_gQ", 0.1282258140106739, 0.31843074734244375, 34.7404665644733, 162.75051605781087),
    ("Droop/Voltage/Current/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w pf delta i_gD i_gQ", 0.1282258140106739, 0.31843074734244375, 34.7404665644733, 162.75051605781087),
    ("Droop/Voltage/Current/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 0.21414917797787905, 0.3902810185773847, 32.25687971923071, 164.04393465454757),
    ("Droop/Voltage/Current/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 0.21414917797787905, 0.3902810185773847, 32.25687971923071, 164.04393465454757),
    ("Droop/Voltage/Current/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w delta i_gD i_gQ", 0.08748414095623497, 0.39938246198130073, 37.42422418575503, 149.9513257209622),
    ("Droop/Voltage/Current/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w delta i_gD i_gQ", 0.08748414095623497, 0.39938246198130073, 37.42422418575503, 149.9513257209622),
    ("Droop/Voltage/Current/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf delta i_gD i_gQ", 0.1873660948108954, 0.3845539869534779, 37.64531492448881, 151.2447443176989),
    ("Droop/Voltage/Current/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf delta i_gD i_gQ", 0.1873660948108954, 0.3845539869534779, 37.64531492448881, 151.2447443176989),
    ("Droop/Voltage/Current/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w pf delta i_gD i_gQ", 0.12742577124813761, 0.3175695852200419, 34.606350880390515, 163.0484156073214),
    ("Droop/Voltage/Current/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w pf delta i_gD i_gQ", 0.12742577124813761, 0.3175695852200419, 34.606350880390515, 163.0484156073214),
    ("Droop/Voltage/Current/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 0.2133491352153394, 0.3894198564549795, 32.12276403514792, 164.3418342040581),
    ("Droop/Voltage/Current/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 0.2133491352153394, 0.3894198564549795, 32.12276403514792, 164.3418342040581),
    ("Droop/Voltage/Current/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 0.2148511510535541, 0.38871089422018684, 30.495094674027253, 164.46973589899804),
    ("Droop/Voltage/Current/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 2.4254610756641277, 4.523562658410934, 242.65160779705494, 857.3088658574393),
    ("Droop/Voltage/Current/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 2.4254610756641277, 4.523562658410934, 242.65160779705494, 857.3088658574393),
    ("Droop/Voltage/Current/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 2.284447954660836, 4.538169729948946, 234.3317386566023, 859.6144086696968),
    ("Droop/Voltage/Current/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 2.284447954660836, 4.538169729948946, 234.3317386566023, 859.6144086696968),
    ("Droop/Voltage/Current/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 2.1882792135695044, 4.117133408475638, 269.9324755116192, 905.547367178489),
    ("Droop/Voltage/Current/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 2.1882792135695044, 4.117133408475638, 269.9324755116192, 905.547367178489),
    ("Droop/Voltage/Current/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 2.2767881935541086, 4.607270875191767, 233.19244925505987, 907.8529099907465),
    ("Droop/Voltage/Current/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 2.2767881935541086, 4.607270875191767, 233.19244925505987, 907.8529099907465),
    ("Droop/Voltage/Current/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 2.4280490630903446, 4.526419775223584, 243.24160367935556, 858.4197925182405),
    ("Droop/Voltage/Current/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 2.4280490630903446, 4.526419775223584, 243.24160367935556, 858.4197925182405),
    ("Droop/Voltage/Current/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 2.2870359420870536, 4.541026846761596, 234.92173453890294, 860.725335330498),
    ("Droop/Voltage/Current/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 2.2870359420870536, 4.541026846761596, 234.92173453890294, 860.725335330498),
    ("Droop/Voltage/Current/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 2.1908672009957217, 4.119990525288289, 270.5224713939199, 906.6582938392902),
    ("Droop/Voltage/Current/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 2.1908672009957217, 4.119990525288289, 270.5224713939199, 906.6582938392902),
    ("Droop/Voltage/Current/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 2.279376180980327, 4.610127992004418, 233.7824451373605, 908.9638366515477),
    ("Droop/Voltage/Current/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 2.279376180980327, 4.610127992004418, 233.7824451373605, 908.9638366515477),
    ("Droop/Voltage/Current/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 2.2795338298113794, 4.598011224825983, 233.9414882200864, 909.0917383464873),
    ("Droop/Voltage/Current/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 1.1728176686231007, 2.256787782056694, 110.99354782634414, 424.63460828121595),
    ("Droop/Voltage/Current/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 1.1728176686231007, 2.256787782056694, 110.99354782634414, 424.63460828121595),
    ("Droop/Voltage/Current/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 1.038892271969054, 2.2792651551305125, 102.12862825267494, 426.1529433702907),
    ("Droop/Voltage/Current/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 1.038892271969054, 2.2792651551305125, 102.12862825267494, 426.1529433702907),
    ("Droop/Voltage/Current/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 1.0080670818084827, 2.123618968087555, 119.24043885950563, 445.5409007086174),
    ("Droop/Voltage/Current/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 1.0080670818084827, 2.123618968087555, 119.24043885950563, 445.5409007086174),
    ("Droop/Voltage/Current/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 1.02037426414797, 2.307401548344285, 99.03799891144438, 447.05923579769217),
    ("Droop/Voltage/Current/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 1.02037426414797, 2.307401548344285, 99.03799891144438, 447.05923579769217),
    ("Droop/Voltage/Current/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 1.1737227371511263, 2.25777616378084, 111.22360654871854, 425.11318052212437),
    ("Droop/Voltage/Current/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w delta i_gD i_gQ", 1.1737227371511263, 2.25777616378084, 111.22360654871854, 425.11318052212437),
    ("Droop/Voltage/Current/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 1.0397973404970795, 2.2802535368546586, 102.35868697504934, 426.6315156111991),
    ("Droop/Voltage/Current/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf delta i_gD i_gQ", 1.0397973404970795, 2.2802535368546586, 102.35868697504934, 426.6315156111991),
    ("Droop/Voltage/Current/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 1.0089721503365086, 2.1246073498117006, 119.47049758188002, 446.01947294952583),
    ("Droop/Voltage/Current/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w pf delta i_gD i_gQ", 1.0089721503365086, 2.1246073498117006, 119.47049758188002, 446.01947294952583),
    ("Droop/Voltage/Current/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 1.0212793326759955, 2.308389930068431, 99.26805763381874, 447.5378080386006),
    ("Droop/Voltage/Current/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 1.0212793326759955, 2.308389930068431, 99.26805763381874, 447.5378080386006),
    ("Droop/Voltage/Current/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w qf pf delta i_gD i_gQ", 1.0214369815070488, 2.2962731628899964, 99.42710071654463, 447.6657097335405),
    ("Droop/Current/Voltage/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w delta i_gD i_gQ", 0.12609676936593828, 0.42219421486831527, 26.125880378918225, 149.65342617145168),
    ("Droop/Current/Voltage/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w delta i_gD i_gQ", 0.12609676936593828, 0.42219421486831527, 26.125880378918225, 149.65342617145168),
    ("Droop/Current/Voltage/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf delta i_gD i_gQ", 0.2292545763585216, 0.4108918521597722, 26.39698029604893, 150.5759944685303),
    ("Droop/Current/Voltage/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf delta i_gD i_gQ", 0.2292545763585216, 0.4108918521597722, 26.39698029604893, 150.5759944685303),
    ("Droop/Current/Voltage/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w pf delta i_gD i_gQ", 0.21715066095881808, 0.433899707465885, 26.09130409258645, 152.84866686959066),
    ("Droop/Current/Voltage/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w pf delta i_gD i_gQ", 0.21715066095881808, 0.433899707465885, 26.09130409258645, 152.84866686959066),
    ("Droop/Current/Voltage/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 0.26090375907622954, 0.4261248698993694, 30.648086338235533, 153.77123516666927),
    ("Droop/Current/Voltage/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 0.26090375907622954, 0.4261248698993694, 30.648086338235533, 153.77123516666927),
    ("Droop/Current/Voltage/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w delta i_gD i_gQ", 0.12609676936593828, 0.42219421486831527, 26.125880378918225, 149.65342617145168),
    ("Droop/Current/Voltage/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w delta i_gD i_gQ", 0.12609676936593828, 0.42219421486831527, 26.125880378918225, 149.65342617145168),
    ("Droop/Current/Voltage/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf delta i_gD i_gQ", 0.2292545763585216, 0.4108918521597722, 26.39698029604893, 150.5759944685303),
    ("Droop/Current/Voltage/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf delta i_gD i_gQ", 0.2292545763585216, 0.4108918521597722, 26.39698029604893, 150.5759944685303),
    ("Droop/Current/Voltage/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w pf delta i_gD i_gQ", 0.21715066095881808, 0.433899707465885, 26.09130409258645, 152.84866686959066),
    ("Droop/Current/Voltage/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w pf delta i_gD i_gQ", 0.21715066095881808, 0.433899707465885, 26.09130409258645, 152.84866686959066),
    ("Droop/Current/Voltage/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 0.26090375907622954, 0.4261248698993694, 30.648086338235533, 153.77123516666927),
    ("Droop/Current/Voltage/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 0.26090375907622954, 0.4261248698993694, 30.648086338235533, 153.77123516666927),
    ("Droop/Current/Voltage/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 0.2624057749144442, 0.42541590766457676, 29.020416977114873, 153.8991368616092),
    ("Droop/Current/Voltage/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 2.848254866430182, 4.448863548787347, 218.67115552742766, 857.3088658574393),
    ("Droop/Current/Voltage/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 2.848254866430182, 4.448863548787347, 218.67115552742766, 857.3088658574393),
    ("Droop/Current/Voltage/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 2.7181412257976, 4.475503556923438, 209.3618437274524, 858.2314341545181),
    ("Droop/Current/Voltage/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 2.7181412257976, 4.475503556923438, 209.3618437274524, 858.2314341545181),
    ("Droop/Current/Voltage/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 2.7018122440138184, 4.492733281081949, 210.33087815098324, 860.5041065555783),
    ("Droop/Current/Voltage/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 2.7018122440138184, 4.492733281081949, 210.33087815098324, 860.5041065555783),
    ("Droop/Current/Voltage/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 2.6968786522691555, 4.477095120003427, 195.95272394164363, 861.4266748526571),
    ("Droop/Current/Voltage/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 2.6968786522691555, 4.477095120003427, 195.95272394164363, 861.4266748526571),
    ("Droop/Current/Voltage/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 2.848254866430182, 4.448863548787347, 218.67115552742766, 857.3088658574393),
    ("Droop/Current/Voltage/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 2.848254866430182, 4.448863548787347, 218.67115552742766, 857.3088658574393),
    ("Droop/Current/Voltage/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 2.7181412257976, 4.475503556923438, 209.3618437274524, 858.2314341545181),
    ("Droop/Current/Voltage/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 2.7181412257976, 4.475503556923438, 209.3618437274524, 858.2314341545181),
    ("Droop/Current/Voltage/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 2.7018122440138184, 4.492733281081949, 210.33087815098324, 860.5041065555783),
    ("Droop/Current/Voltage/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 2.7018122440138184, 4.492733281081949, 210.33087815098324, 860.5041065555783),
    ("Droop/Current/Voltage/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 2.6968786522691555, 4.477095120003427, 195.95272394164363, 861.4266748526571),
    ("Droop/Current/Voltage/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 2.6968786522691555, 4.477095120003427, 195.95272394164363, 861.4266748526571),
    ("Droop/Current/Voltage/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 2.697036301100208, 4.464978352824993, 196.11176702436953, 861.5545765475968),
    ("Droop/Current/Voltage/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 1.358699104176679, 2.2297217929663615, 97.75339049091643, 424.63460828121595),
    ("Droop/Current/Voltage/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 1.358699104176679, 2.2297217929663615, 97.75339049091643, 424.63460828121595),
    ("Droop/Current/Voltage/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 1.2285854635440976, 2.256361801102451, 88.44407869094111, 425.5571765782946),
    ("Droop/Current/Voltage/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 1.2285854635440976, 2.256361801102451, 88.44407869094111, 425.5571765782946),
    ("Droop/Current/Voltage/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 1.212256481760316, 2.2735915252609624, 89.41311311447194, 427.8298489793549),
    ("Droop/Current/Voltage/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 1.212256481760316, 2.2735915252609624, 89.41311311447194, 427.8298489793549),
    ("Droop/Current/Voltage/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 1.2073228900156523, 2.257953364182442, 75.03495890513238, 428.75241727643356),
    ("Droop/Current/Voltage/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 1.2073228900156523, 2.257953364182442, 75.03495890513238, 428.75241727643356),
    ("Droop/Current/Voltage/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 1.358699104176679, 2.2297217929663615, 97.75339049091643, 424.63460828121595),
    ("Droop/Current/Voltage/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w delta i_gD i_gQ", 1.358699104176679, 2.2297217929663615, 97.75339049091643, 424.63460828121595),
    ("Droop/Current/Voltage/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 1.2285854635440976, 2.256361801102451, 88.44407869094111, 425.5571765782946),
    ("Droop/Current/Voltage/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf delta i_gD i_gQ", 1.2285854635440976, 2.256361801102451, 88.44407869094111, 425.5571765782946),
    ("Droop/Current/Voltage/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 1.212256481760316, 2.2735915252609624, 89.41311311447194, 427.8298489793549),
    ("Droop/Current/Voltage/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w pf delta i_gD i_gQ", 1.212256481760316, 2.2735915252609624, 89.41311311447194, 427.8298489793549),
    ("Droop/Current/Voltage/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 1.2073228900156523, 2.257953364182442, 75.03495890513238, 428.75241727643356),
    ("Droop/Current/Voltage/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 1.2073228900156523, 2.257953364182442, 75.03495890513238, 428.75241727643356),
    ("Droop/Current/Voltage/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w qf pf delta i_gD i_gQ", 1.2074805388467056, 2.2458365970040073, 75.19400198785824, 428.88031897137347),
    ("Droop/Current/Current/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w delta i_gD i_gQ", 0.20907774258627831, 0.48087994815322377, 40.15040554115608, 129.6533512853785),
    ("Droop/Current/Current/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w delta i_gD i_gQ", 0.20907774258627831, 0.48087994815322377, 40.15040554115608, 129.6533512853785),
    ("Droop/Current/Current/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf delta i_gD i_gQ", 0.1330392722213738, 0.460896234334276, 37.08217168250276, 130.57591958245715),
    ("Droop/Current/Current/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf delta i_gD i_gQ", 0.1330392722213738, 0.460896234334276, 37.08217168250276, 130.57591958245715),
    ("Droop/Current/Current/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w pf delta i_gD i_gQ", 0.1490819234356047, 0.4925483027441158, 43.6942309556466, 142.7504411717377),
    ("Droop/Current/Current/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w pf delta i_gD i_gQ", 0.1490819234356047, 0.4925483027441158, 43.6942309556466, 142.7504411717377),
    ("Droop/Current/Current/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf pf delta i_gD i_gQ", 0.17256531513805246, 0.37527374958415305, 34.16141006607559, 143.6730094688163),
    ("Droop/Current/Current/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf pf delta i_gD i_gQ", 0.17256531513805246, 0.37527374958415305, 34.16141006607559, 143.6730094688163),
    ("Droop/Current/Current/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w delta i_gD i_gQ", 0.20907774258627831, 0.48087994815322377, 40.15040554115608, 129.6533512853785),
    ("Droop/Current/Current/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w delta i_gD i_gQ", 0.20907774258627831, 0.48087994815322377, 40.15040554115608, 129.6533512853785),
    ("Droop/Current/Current/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf delta i_gD i_gQ", 0.1330392722213738, 0.460896234334276, 37.08217168250276, 130.57591958245715),
    ("Droop/Current/Current/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf delta i_gD i_gQ", 0.1330392722213738, 0.460896234334276, 37.08217168250276, 130.57591958245715),
    ("Droop/Current/Current/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w pf delta i_gD i_gQ", 0.1490819234356047, 0.4925483027441158, 43.6942309556466, 142.7504411717377),
    ("Droop/Current/Current/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w pf delta i_gD i_gQ", 0.1490819234356047, 0.4925483027441158, 43.6942309556466, 142.7504411717377),
    ("Droop/Current/Current/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf pf delta i_gD i_gQ", 0.17256531513805246, 0.37527374958415305, 34.16141006607559, 143.6730094688163),
    ("Droop/Current/Current/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w qf pf delta i_gD i_gQ", 0.17256531513805246, 0.37527374958415305, 34.16141006607559, 143.6730094688163),
    ("Droop/Current/Current/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q w qf pf delta i_gD i_gQ", 0.17775759895970972, 0.36369842541474706, 34.167918225438854, 143.80091116375627),
    ("Droop/Current/Current/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 2.9636907899227904, 5.129449351177372, 209.67514977349347, 838.3273826071543),
    ("Droop/Current/Current/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 2.9636907899227904, 5.129449351177372, 209.67514977349347, 838.3273826071543),
    ("Droop/Current/Current/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 2.9905272922933612, 5.1713192325819906, 211.042062852772, 839.2499509042328),
    ("Droop/Current/Current/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 2.9905272922933612, 5.1713192325819906, 211.042062852772, 839.2499509042328),
    ("Droop/Current/Current/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 2.999065730930825, 5.216195153044717, 220.6606780162733, 886.5658839282038),
    ("Droop/Current/Current/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 2.999065730930825, 5.216195153044717, 220.6606780162733, 886.5658839282038),
    ("Droop/Current/Current/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 2.7522480523704917, 4.741947814620861, 238.4153251661431, 887.4884522252825),
    ("Droop/Current/Current/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 2.7522480523704917, 4.741947814620861, 238.4153251661431, 887.4884522252825),
    ("Droop/Current/Current/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 2.9636907899227904, 5.129449351177372, 209.67514977349347, 838.3273826071543),
    ("Droop/Current/Current/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 2.9636907899227904, 5.129449351177372, 209.67514977349347, 838.3273826071543),
    ("Droop/Current/Current/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 2.9905272922933612, 5.1713192325819906, 211.042062852772, 839.2499509042328),
    ("Droop/Current/Current/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 2.9905272922933612, 5.1713192325819906, 211.042062852772, 839.2499509042328),
    ("Droop/Current/Current/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 2.999065730930825, 5.216195153044717, 220.6606780162733, 886.5658839282038),
    ("Droop/Current/Current/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 2.999065730930825, 5.216195153044717, 220.6606780162733, 886.5658839282038),
    ("Droop/Current/Current/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 2.7522480523704917, 4.741947814620861, 238.4153251661431, 887.4884522252825),
    ("Droop/Current/Current/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 2.7522480523704917, 4.741947814620861, 238.4153251661431, 887.4884522252825),
    ("Droop/Current/Current/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 2.763448160208407, 4.735207543684556, 236.64991018811116, 887.6163539202223),
    ("Droop/Current/Current/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 1.3551982509788747, 2.475239041177086, 91.86892812196513, 415.7541587524965),
    ("Droop/Current/Current/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 1.3551982509788747, 2.475239041177086, 91.86892812196513, 415.7541587524965),
    ("Droop/Current/Current/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 1.3820347533494457, 2.517108922581706, 93.23584120124377, 416.67672704957516),
    ("Droop/Current/Current/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 1.3820347533494457, 2.517108922581706, 93.23584120124377, 416.67672704957516),
    ("Droop/Current/Current/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 1.3827666966320016, 2.532533389707411, 94.62266337174734, 436.660451179898),
    ("Droop/Current/Current/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 1.3827666966320016, 2.532533389707411, 94.62266337174734, 436.660451179898),
    ("Droop/Current/Current/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 1.216186788706581, 2.3609979405867327, 101.57512683321215, 437.5830194769767),
    ("Droop/Current/Current/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 1.216186788706581, 2.3609979405867327, 101.57512683321215, 437.5830194769767),
    ("Droop/Current/Current/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 1.3551982509788747, 2.475239041177086, 91.86892812196513, 415.7541587524965),
    ("Droop/Current/Current/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w delta i_gD i_gQ", 1.3551982509788747, 2.475239041177086, 91.86892812196513, 415.7541587524965),
    ("Droop/Current/Current/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 1.3820347533494457, 2.517108922581706, 93.23584120124377, 416.67672704957516),
    ("Droop/Current/Current/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf delta i_gD i_gQ", 1.3820347533494457, 2.517108922581706, 93.23584120124377, 416.67672704957516),
    ("Droop/Current/Current/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 1.3827666966320016, 2.532533389707411, 94.62266337174734, 436.660451179898),
    ("Droop/Current/Current/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w pf delta i_gD i_gQ", 1.3827666966320016, 2.532533389707411, 94.62266337174734, 436.660451179898),
    ("Droop/Current/Current/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 1.216186788706581, 2.3609979405867327, 101.57512683321215, 437.5830194769767),
    ("Droop/Current/Current/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 1.216186788706581, 2.3609979405867327, 101.57512683321215, 437.5830194769767),
    ("Droop/Current/Current/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w qf pf delta i_gD i_gQ", 1.227386896544496, 2.354257669650428, 99.80971185518027, 437.7109211719165),
    ("Pll/Voltage/Voltage/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 0.22338582413514146, 0.4103839377822181, 25.052507421715895, 170.19239345716332),
    ("Pll/Voltage/Voltage/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 0.245995892571523, 0.439700419289379, 27.608164778830076, 173.24624291975616),
    ("Pll/Voltage/Voltage/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 0.25112557558228127, 0.44770209463568783, 26.085128026252935, 171.48581205390002),
    ("Pll/Voltage/Voltage/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 0.1192445169672395, 0.4699461337392517, 18.2202635107317, 174.53966151649286),
    ("Pll/Voltage/Voltage/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 0.25024747437686423, 0.44443315023096036, 29.15670919325437, 173.38763415530232),
    ("Pll/Voltage/Voltage/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 0.09954610212605758, 0.48354901661017613, 19.267883356179944, 176.44148361789513),
    ("Pll/Voltage/Voltage/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 0.10337380254944284, 0.47270353124151004, 17.74980093948991, 174.68105275203902),
    ("Pll/Voltage/Voltage/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.09799554541881945, 0.47157780233324087, 4.8077003709521655, 177.73490221463183),
    ("Pll/Voltage/Voltage/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 0.22258578137260512, 0.4095227756598162, 24.9183917376331, 170.49029300667385),
    ("Pll/Voltage/Voltage/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 0.24519584980898665, 0.4388392571669771, 27.474049094747283, 173.54414246926666),
    ("Pll/Voltage/Voltage/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 0.2503255328197416, 0.4468409325132827, 25.95101234217014, 171.78371160341055),
    ("Pll/Voltage/Voltage/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 0.11844447420470325, 0.4690849716168499, 18.086147826648908, 174.83756106600336),
    ("Pll/Voltage/Voltage/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 0.24944743161432795, 0.44357198810855847, 29.022593509171575, 173.68553370481283),
    ("Pll/Voltage/Voltage/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 0.09874605936352124, 0.48268785448777424, 19.13376767209715, 176.73938316740566),
    ("Pll/Voltage/Voltage/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 0.10257375978690322, 0.47184236911910493, 17.615685255407115, 174.97895230154953),
    ("Pll/Voltage/Voltage/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.09719550265628317, 0.47071664021083914, 4.673584686869376, 178.03280176414236),
    ("Pll/Voltage/Voltage/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.09734774174965583, 0.4585839223906691, 4.831578216928801, 178.16018427261812),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 2.225980088747744, 4.302850221744117, 202.15094289697862, 877.8333824193248),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 2.224599176373495, 4.272210055706816, 191.55311443985477, 879.8830909699557),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 2.187748539767435, 4.295644778834238, 191.21958294234128, 880.1389252315821),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 2.27212021834661, 4.253818484925764, 196.10408066072355, 882.1886337822132),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 2.1971485034889633, 4.3023855779920925, 188.74157462438208, 881.0286231174637),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 2.263428437112168, 4.260972686255186, 197.13119394750152, 883.0783316680947),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 2.220990299507543, 4.286315998315405, 196.68006019502135, 883.3341659297212),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.3968823554984544, 4.292251822060503, 210.25513387301618, 885.383874480352),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 2.228568076173961, 4.305707338556767, 202.7409387792793, 878.944309080126),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 2.227187163799712, 4.275067172519465, 192.14311032215545, 880.9940176307568),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 2.190336527193653, 4.298501895646888, 191.80957882464196, 881.2498518923833),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 2.274708205772814, 4.256675601738399, 196.69407654302424, 883.2995604430143),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 2.19973649091518, 4.305242694804742, 189.33157050668277, 882.1395497782648),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 2.266016424538385, 4.263829803067835, 197.7211898298022, 884.1892583288959),
    ("Pll/Voltage/Voltage/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 2.2235782869337606, 4.289173115128055, 197.27005607732204, 884.4450925905223),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.3994703429246584, 4.295108938873137, 210.84512975531686, 886.4948011411532),
    ("Pll/Voltage/Voltage/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.394379857805081, 4.2872320880104855, 209.97658725352645, 886.6221836496288),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 1.0253730537176193, 2.2116712420259503, 91.63421141961575, 434.5560206655547),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 1.020495485141681, 2.189225204459058, 80.57675982415472, 437.1077996721667),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 0.9860789767156789, 2.203285954146314, 80.45035802451679, 436.07435575462944),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 1.0612026045367828, 2.1632673651991357, 85.53769307912223, 438.6261347612415),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 0.996541468458838, 2.2112065982739266, 78.22484314701927, 437.75126136369363),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 1.0593247458803545, 2.177987835007429, 86.15483933180144, 440.30304037030567),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 1.0193207364557872, 2.1939571736274828, 85.91083527719678, 439.2695964527684),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.1859647416886265, 2.201700702333874, 99.68874629141487, 441.8213754593804),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i delta i_gD i_gQ", 1.0262781222456447, 2.212659623750096, 91.86427014199012, 435.0345929064632),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll delta i_gD i_gQ", 1.0214005536697064, 2.1902135861832033, 80.80681854652909, 437.58637191307514),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf delta i_gD i_gQ", 0.9869840452437045, 2.2042743358704593, 80.68041674689115, 436.55292799553797),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf delta i_gD i_gQ", 1.0621076730648034, 2.1642557469232755, 85.7677518014966, 439.1047070021499),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i pf delta i_gD i_gQ", 0.9974465369868636, 2.2121949799980722, 78.45490186939364, 438.22983360460216),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll pf delta i_gD i_gQ", 1.06022981440838, 2.178976216731574, 86.3848980541758, 440.7816126112141),
    ("Pll/Voltage/Voltage/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i qf pf delta i_gD i_gQ", 1.0202258049838127, 2.194945555351628, 86.14089399957118, 439.7481686936769),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.186869810216647, 2.202689084058013, 99.91880501378927, 442.29994770028884),
    ("Pll/Voltage/Voltage/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.18177932509707, 2.1948122331953615, 99.05026251199888, 442.4273302087646),
    ("Pll/Voltage/Current/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i delta i_gD i_gQ", 0.08195878502143036, 0.4055807953116069, 37.99101496268363, 150.1923185710901),
    ("Pll/Voltage/Current/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 0.1856612246934759, 0.4023963320274533, 37.78439874944916, 153.24616803368292),
    ("Pll/Voltage/Current/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 0.18358659091901766, 0.3907229816204035, 38.11836580812658, 151.4857371678268),
    ("Pll/Voltage/Current/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 0.2121525250077664, 0.4438412021209657, 38.91450233196833, 154.53958663041962),
    ("Pll/Voltage/Current/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 0.12364626735625647, 0.32373857988696414, 35.07940176402828, 163.2894084574493),
    ("Pll/Voltage/Current/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 0.20560828148908544, 0.43020510947814256, 32.21242656744226, 166.34325792004213),
    ("Pll/Voltage/Current/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 0.21085196768373782, 0.39149625562447765, 32.50152014847866, 164.582827054186),
    ("Pll/Voltage/Current/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 0.11719600718060011, 0.5609695211183465, 28.22232109596923, 167.63667651677883),
    ("Pll/Voltage/Current/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i delta i_gD i_gQ", 0.08115874225889408, 0.40471963318920495, 37.85689927860083, 150.49021812060062),
    ("Pll/Voltage/Current/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 0.18486118193093956, 0.40153516990505145, 37.65028306536637, 153.54406758319345),
    ("Pll/Voltage/Current/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 0.182786548156478, 0.38986181949799825, 37.98425012404379, 151.78363671733734),
    ("Pll/Voltage/Current/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 0.21135248224522682, 0.44298003999856056, 38.780386647885535, 154.83748617993015),
    ("Pll/Voltage/Current/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 0.12284622459372016, 0.32287741776456225, 34.9452860799455, 163.58730800695983),
    ("Pll/Voltage/Current/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 0.20480823872654916, 0.4293439473557408, 32.078310883359464, 166.64115746955267),
    ("Pll/Voltage/Current/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 0.21005192492119817, 0.3906350935020725, 32.36740446439586, 164.88072660369653),
    ("Pll/Voltage/Current/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 0.11639596441806052, 0.5601083589959415, 28.088205411886438, 167.93457606628937),
    ("Pll/Voltage/Current/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 0.12758336492074276, 0.5533922429318999, 26.317550768866806, 168.06195857476516),
    ("Pll/Voltage/Current/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i delta i_gD i_gQ", 2.425069999343355, 4.525859944329939, 242.316097183506, 858.8518991690396),
    ("Pll/Voltage/Current/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 2.278803570796853, 4.596574370410562, 233.3979137935718, 860.9016077196707),
    ("Pll/Voltage/Current/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 2.2838268188881843, 4.544540888205006, 233.9074916039921, 861.1574419812969),
    ("Pll/Voltage/Current/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 2.2420975760098742, 4.589337221571499, 222.53452613355293, 863.2071505319279),
    ("Pll/Voltage/Current/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 2.187658077796853, 4.123504566731698, 269.508228459009, 907.0904004900892),
    ("Pll/Voltage/Current/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 2.265100352153119, 4.663587602892186, 232.3263481998601, 909.1401090407201),
    ("Pll/Voltage/Current/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 2.2746551055681516, 4.613713844891009, 232.69678655386045, 909.3959433023465),
    ("Pll/Voltage/Current/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 2.364246988417939, 5.012942967734362, 198.97620127082882, 911.4456518529776),
    ("Pll/Voltage/Current/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i delta i_gD i_gQ", 2.427657986769572, 4.528717061142588, 242.90609306580663, 859.9628258298408),
    ("Pll/Voltage/Current/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 2.2813915582230697, 4.599431487223211, 233.98790967587243, 862.0125343804718),
    ("Pll/Voltage/Current/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 2.2864148063144016, 4.547398005017655, 234.49748748629273, 862.268368642098),
    ("Pll/Voltage/Current/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 2.244685563436092, 4.59219433838415, 223.12452201585356, 864.3180771927291),
    ("Pll/Voltage/Current/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 2.1902460652230697, 4.1263616835443475, 270.0982243413097, 908.2013271508904),
    ("Pll/Voltage/Current/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 2.2676883395793364, 4.666444719704835, 232.91634408216072, 910.2510357015212),
    ("Pll/Voltage/Current/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 2.2772430929943694, 4.616570961703659, 233.28678243616108, 910.5068699631477),
    ("Pll/Voltage/Current/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 2.366834975844157, 5.0158000845470125, 199.5661971531295, 912.5565785137787),
    ("Pll/Voltage/Current/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 2.3655236306917806, 5.004209836724244, 199.99190480257752, 912.6839610222544),
    ("Pll/Voltage/Current/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i delta i_gD i_gQ", 1.1729560628332696, 2.2578442969929102, 110.56897304887208, 425.67557113683523),
    ("Pll/Voltage/Current/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 1.0290186309144738, 2.323100909530019, 101.82773035246295, 428.22735014344727),
    ("Pll/Voltage/Current/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 1.0388006067273432, 2.2843955424037845, 101.61531703614163, 427.19390622591),
    ("Pll/Voltage/Current/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 0.991250108105863, 2.3146839157211985, 90.71184925198244, 429.745685232522),
    ("Pll/Voltage/Current/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 1.0079754165667718, 2.128749355360827, 118.72712764297232, 446.5818635642367),
    ("Pll/Voltage/Current/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 1.004457165556383, 2.349149389982593, 98.80482481906311, 449.13364257084874),
    ("Pll/Voltage/Current/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 1.018770646692954, 2.3126037470607392, 98.45327204632179, 448.10019865331145),
    ("Pll/Voltage/Current/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 1.04376629584762, 2.475585391436154, 85.14353877443105, 450.6519776599235),
    ("Pll/Voltage/Current/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i delta i_gD i_gQ", 1.1738611313612952, 2.258832678717056, 110.79903177124648, 426.15414337774365),
    ("Pll/Voltage/Current/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll delta i_gD i_gQ", 1.0299236994424992, 2.3240892912541646, 102.05778907483734, 428.7059223843557),
    ("Pll/Voltage/Current/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf delta i_gD i_gQ", 1.0397056752553686, 2.2853839241279306, 101.84537575851603, 427.6724784668184),
    ("Pll/Voltage/Current/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf delta i_gD i_gQ", 0.9921551766338886, 2.3156722974453436, 90.94190797435684, 430.22425747343044),
    ("Pll/Voltage/Current/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i pf delta i_gD i_gQ", 1.0088804850947972, 2.129737737084972, 118.95718636534671, 447.0604358051451),
    ("Pll/Voltage/Current/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll pf delta i_gD i_gQ", 1.0053622340844086, 2.3501377717067387, 99.03488354143751, 449.61221481175716),
    ("Pll/Voltage/Current/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i qf pf delta i_gD i_gQ", 1.0196757152209794, 2.313592128784885, 98.68333076869618, 448.5787708942199),
    ("Pll/Voltage/Current/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 1.0446713643756456, 2.4765737731602986, 85.37359749680544, 451.1305499008319),
    ("Pll/Voltage/Current/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_d w_i w_pll qf pf delta i_gD i_gQ", 1.043360019223269, 2.4649835253375287, 85.79930514625349, 451.25793240930767),
    ("Pll/Current/Voltage/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i delta i_gD i_gQ", 0.11977137066859739, 0.4275313860762195, 26.558555471764034, 150.1923185710901),
    ("Pll/Current/Voltage/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 0.22347381034064293, 0.424346922792066, 26.35193925852957, 153.24616803368292),
    ("Pll/Current/Voltage/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 0.2246750297041042, 0.4161996847042926, 26.735915495603912, 151.11488686816872),
    ("Pll/Current/Voltage/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 0.25032826128854724, 0.4661826864540708, 27.722407632505078, 154.16873633076153),
    ("Pll/Current/Voltage/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 0.21257111430440068, 0.4392075400104054, 26.430239292141433, 153.38755926922911),
    ("Pll/Current/Voltage/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 0.24908700944951648, 0.4625228484808509, 30.55362400805016, 156.44140873182192),
    ("Pll/Current/Voltage/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 0.25760654878208833, 0.42734010694646235, 30.892726767483467, 154.31012756630773),
    ("Pll/Current/Voltage/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.1027993796784861, 0.4870891157490339, 19.47581293859762, 157.36397702890054),
    ("Pll/Current/Voltage/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i delta i_gD i_gQ", 0.11977137066859739, 0.4275313860762195, 26.558555471764034, 150.1923185710901),
    ("Pll/Current/Voltage/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 0.22347381034064293, 0.424346922792066, 26.35193925852957, 153.24616803368292),
    ("Pll/Current/Voltage/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 0.2246750297041042, 0.4161996847042926, 26.735915495603912, 151.11488686816872),
    ("Pll/Current/Voltage/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 0.25032826128854724, 0.4661826864540708, 27.722407632505078, 154.16873633076153),
    ("Pll/Current/Voltage/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 0.21257111430440068, 0.4392075400104054, 26.430239292141433, 153.38755926922911),
    ("Pll/Current/Voltage/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 0.24908700944951648, 0.4625228484808509, 30.55362400805016, 156.44140873182192),
    ("Pll/Current/Voltage/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 0.25760654878208833, 0.42734010694646235, 30.892726767483467, 154.31012756630773),
    ("Pll/Current/Voltage/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.1027993796784861, 0.4870891157490339, 19.47581293859762, 157.36397702890054),
    ("Pll/Current/Voltage/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 0.1139867801811684, 0.48037299968499236, 17.705158295577988, 157.49135953737633),
    ("Pll/Current/Voltage/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i delta i_gD i_gQ", 2.8478637901094093, 4.451160834706351, 218.33564491387867, 858.8518991690396),
    ("Pll/Current/Voltage/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 2.7015973615629076, 4.521875260786975, 209.41746152394452, 860.9016077196704),
    ("Pll/Current/Voltage/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 2.717520090024948, 4.481874715179496, 208.93759667484213, 859.7744674661184),
    ("Pll/Current/Voltage/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 2.6632574145023287, 4.512834242089552, 197.9147003960965, 861.8241760167492),
    ("Pll/Current/Voltage/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 2.7011911082411664, 4.499104439338008, 209.90663109837303, 862.0471398671787),
    ("Pll/Current/Voltage/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 2.6742913304974567, 4.521378911105767, 196.07606554596651, 864.0968484178095),
    ("Pll/Current/Voltage/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 2.694745564283198, 4.483538089702669, 195.45706124044412, 862.9697081642572),
    ("Pll/Current/Voltage/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.6981728822070807, 4.503505461570718, 203.41319011395382, 865.0194167148883),
    ("Pll/Current/Voltage/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i delta i_gD i_gQ", 2.8478637901094093, 4.451160834706351, 218.33564491387867, 858.8518991690396),
    ("Pll/Current/Voltage/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 2.7015973615629076, 4.521875260786975, 209.41746152394452, 860.9016077196704),
    ("Pll/Current/Voltage/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 2.717520090024948, 4.481874715179496, 208.93759667484213, 859.7744674661184),
    ("Pll/Current/Voltage/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 2.6632574145023287, 4.512834242089552, 197.9147003960965, 861.8241760167492),
    ("Pll/Current/Voltage/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 2.7011911082411664, 4.499104439338008, 209.90663109837303, 862.0471398671787),
    ("Pll/Current/Voltage/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 2.6742913304974567, 4.521378911105767, 196.07606554596651, 864.0968484178095),
    ("Pll/Current/Voltage/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 2.694745564283198, 4.483538089702669, 195.45706124044412, 862.9697081642572),
    ("Pll/Current/Voltage/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.6981728822070807, 4.503505461570718, 203.41319011395382, 865.0194167148883),
    ("Pll/Current/Voltage/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 2.6968615370547044, 4.49191521374795, 203.83889776340183, 865.1467992233639),
    ("Pll/Current/Voltage/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i delta i_gD i_gQ", 1.3588374983868476, 2.230778307902578, 97.32881571344434, 425.67557113683523),
    ("Pll/Current/Voltage/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 1.214900066468052, 2.2960349204396864, 88.58757301703521, 428.22735014344727),
    ("Pll/Current/Voltage/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 1.2284937983023863, 2.261492188375723, 87.9307674744078, 426.5981394339139),
    ("Pll/Current/Voltage/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 1.1765601194074722, 2.286993901742263, 77.08481188918716, 429.14991844052594),
    ("Pll/Current/Voltage/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 1.2121648165186047, 2.2787219125342344, 88.89980189793863, 428.8708118349742),
    ("Pll/Current/Voltage/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 1.1875940354026002, 2.2955385707584792, 75.24617703905723, 431.4225908415862),
    ("Pll/Current/Voltage/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 1.205719272560636, 2.263155562898896, 74.4502320400098, 429.79338013205285),
    ("Pll/Current/Voltage/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.2114755871122256, 2.2776651212234316, 82.58330160704443, 432.3451591386649),
    ("Pll/Current/Voltage/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i delta i_gD i_gQ", 1.3588374983868476, 2.230778307902578, 97.32881571344434, 425.67557113683523),
    ("Pll/Current/Voltage/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll delta i_gD i_gQ", 1.214900066468052, 2.2960349204396864, 88.58757301703521, 428.22735014344727),
    ("Pll/Current/Voltage/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf delta i_gD i_gQ", 1.2284937983023863, 2.261492188375723, 87.9307674744078, 426.5981394339139),
    ("Pll/Current/Voltage/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf delta i_gD i_gQ", 1.1765601194074722, 2.286993901742263, 77.08481188918716, 429.14991844052594),
    ("Pll/Current/Voltage/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i pf delta i_gD i_gQ", 1.2121648165186047, 2.2787219125342344, 88.89980189793863, 428.8708118349742),
    ("Pll/Current/Voltage/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll pf delta i_gD i_gQ", 1.1875940354026002, 2.2955385707584792, 75.24617703905723, 431.4225908415862),
    ("Pll/Current/Voltage/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i qf pf delta i_gD i_gQ", 1.205719272560636, 2.263155562898896, 74.4502320400098, 429.79338013205285),
    ("Pll/Current/Voltage/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.2114755871122256, 2.2776651212234316, 82.58330160704443, 432.3451591386649),
    ("Pll/Current/Voltage/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q gv_q w_i w_pll qf pf delta i_gD i_gQ", 1.210164241959849, 2.2660748734006617, 83.00900925649248, 432.47254164714064),
    ("Pll/Current/Current/None/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i delta i_gD i_gQ", 0.201653580005871, 0.48464748214903675, 40.30003441814895, 130.1922436850169),
    ("Pll/Current/Current/None/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll delta i_gD i_gQ", 0.12138303485868707, 0.45710269301762924, 35.71370567833158, 133.24609314760977),
    ("Pll/Current/Current/None/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i qf delta i_gD i_gQ", 0.1265541203531071, 0.4646683219001953, 37.15238002678196, 131.11481198209555),
    ("Pll/Current/Current/None/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 0.224511703133261, 0.4457709916457023, 35.98410540152357, 134.1686614446884),
    ("Pll/Current/Current/None/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i pf delta i_gD i_gQ", 0.14259677156733808, 0.4963203903100351, 43.764439299925805, 143.2893335713761),
    ("Pll/Current/Current/None/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 0.16129552643258033, 0.37526047759298653, 32.895132179028344, 146.34318303396896),
    ("Pll/Current/Current/None/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i qf pf delta i_gD i_gQ", 0.16783436260676055, 0.37901649848668856, 34.13665910048651, 144.21190186845473),
    ("Pll/Current/Current/None/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 0.25052862876513204, 0.45067097888981866, 30.46474271985774, 147.26575133104757),
    ("Pll/Current/Current/None/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i delta i_gD i_gQ", 0.201653580005871, 0.48464748214903675, 40.30003441814895, 130.1922436850169),
    ("Pll/Current/Current/None/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll delta i_gD i_gQ", 0.12138303485868707, 0.45710269301762924, 35.71370567833158, 133.24609314760977),
    ("Pll/Current/Current/None/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i qf delta i_gD i_gQ", 0.1265541203531071, 0.4646683219001953, 37.15238002678196, 131.11481198209555),
    ("Pll/Current/Current/None/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 0.224511703133261, 0.4457709916457023, 35.98410540152357, 134.1686614446884),
    ("Pll/Current/Current/None/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i pf delta i_gD i_gQ", 0.14259677156733808, 0.4963203903100351, 43.764439299925805, 143.2893335713761),
    ("Pll/Current/Current/None/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 0.16129552643258033, 0.37526047759298653, 32.895132179028344, 146.34318303396896),
    ("Pll/Current/Current/None/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i qf pf delta i_gD i_gQ", 0.16783436260676055, 0.37901649848668856, 34.13665910048651, 144.21190186845473),
    ("Pll/Current/Current/None/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 0.25052862876513204, 0.45067097888981866, 30.46474271985774, 147.26575133104757),
    ("Pll/Current/Current/None/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 0.25202764528574084, 0.44995899675656675, 28.834201977050167, 147.39313383952336),
    ("Pll/Current/Current/Pade1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i delta i_gD i_gQ", 2.961724998532072, 5.131365722953472, 209.91252821432, 839.8704159187544),
    ("Pll/Current/Current/Pade1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll delta i_gD i_gQ", 2.9809328277109235, 5.1686550745271695, 211.09865516413905, 841.9201244693854),
    ("Pll/Current/Current/Pade1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf delta i_gD i_gQ", 2.989827900612825, 5.169074773375433, 211.18551361031336, 840.7929842158331),
    ("Pll/Current/Current/Pade1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 2.850812019049239, 5.195273947689456, 201.78933931795805, 842.842692766464),
    ("Pll/Current/Current/Pade1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i pf delta i_gD i_gQ", 2.998366339250289, 5.21395069383816, 220.80412877381465, 888.108917239804),
    ("Pll/Current/Current/Pade1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 2.7437437975871983, 4.762204689618069, 238.3795188324975, 890.1586257904348),
    ("Pll/Current/Current/Pade1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf pf delta i_gD i_gQ", 2.751336887901728, 4.743777227751358, 238.47133161455895, 889.0314855368829),
    ("Pll/Current/Current/Pade1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 2.8431658599225367, 5.264415198446276, 200.64660656244487, 891.0811940875137),
    ("Pll/Current/Current/Pade1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i delta i_gD i_gQ", 2.961724998532072, 5.131365722953472, 209.91252821432, 839.8704159187544),
    ("Pll/Current/Current/Pade1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll delta i_gD i_gQ", 2.9809328277109235, 5.1686550745271695, 211.09865516413905, 841.9201244693854),
    ("Pll/Current/Current/Pade1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf delta i_gD i_gQ", 2.989827900612825, 5.169074773375433, 211.18551361031336, 840.7929842158331),
    ("Pll/Current/Current/Pade1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 2.850812019049239, 5.195273947689456, 201.78933931795805, 842.842692766464),
    ("Pll/Current/Current/Pade1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i pf delta i_gD i_gQ", 2.998366339250289, 5.21395069383816, 220.80412877381465, 888.108917239804),
    ("Pll/Current/Current/Pade1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 2.7437437975871983, 4.762204689618069, 238.3795188324975, 890.1586257904348),
    ("Pll/Current/Current/Pade1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf pf delta i_gD i_gQ", 2.751336887901728, 4.743777227751358, 238.47133161455895, 889.0314855368829),
    ("Pll/Current/Current/Pade1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 2.8431658599225367, 5.264415198446276, 200.64660656244487, 891.0811940875137),
    ("Pll/Current/Current/Pade1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 2.8433180990159093, 5.252282480626106, 200.8046000925043, 891.2085765959894),
    ("Pll/Current/Current/Lag1/tau0/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i delta i_gD i_gQ", 1.3537619301190975, 2.475914641970398, 92.01724239886858, 416.7951216081158),
    ("Pll/Current/Current/Lag1/tau1/nq0/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll delta i_gD i_gQ", 1.374670878926714, 2.5092175585108283, 93.88813455233525, 419.3469006147278),
    ("Pll/Current/Current/Lag1/tau0/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf delta i_gD i_gQ", 1.381864832199851, 2.5136236923923607, 93.29022779486202, 417.71768990519445),
    ("Pll/Current/Current/Lag1/tau1/nq1/kqp0/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 1.24455007026503, 2.535836431673114, 84.57881870615428, 420.2694689118065),
    ("Pll/Current/Current/Lag1/tau0/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i pf delta i_gD i_gQ", 1.3825967754824067, 2.529048159518066, 94.67704996536558, 437.7014140355173),
    ("Pll/Current/Current/Lag1/tau1/nq0/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 1.2099131240829935, 2.376027609567885, 102.13502153929106, 440.25319304212934),
    ("Pll/Current/Current/Lag1/tau0/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf pf delta i_gD i_gQ", 1.2158050947687578, 2.3615865827344424, 101.54206911770495, 438.623982332596),
    ("Pll/Current/Current/Lag1/tau1/nq1/kqp1/rv0/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 1.2260456644239708, 2.5640129304008847, 81.48474601095293, 441.175761339208),
    ("Pll/Current/Current/Lag1/tau0/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i delta i_gD i_gQ", 1.3537619301190975, 2.475914641970398, 92.01724239886858, 416.7951216081158),
    ("Pll/Current/Current/Lag1/tau1/nq0/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll delta i_gD i_gQ", 1.374670878926714, 2.5092175585108283, 93.88813455233525, 419.3469006147278),
    ("Pll/Current/Current/Lag1/tau0/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf delta i_gD i_gQ", 1.381864832199851, 2.5136236923923607, 93.29022779486202, 417.71768990519445),
    ("Pll/Current/Current/Lag1/tau1/nq1/kqp0/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf delta i_gD i_gQ", 1.24455007026503, 2.535836431673114, 84.57881870615428, 420.2694689118065),
    ("Pll/Current/Current/Lag1/tau0/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i pf delta i_gD i_gQ", 1.3825967754824067, 2.529048159518066, 94.67704996536558, 437.7014140355173),
    ("Pll/Current/Current/Lag1/tau1/nq0/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll pf delta i_gD i_gQ", 1.2099131240829935, 2.376027609567885, 102.13502153929106, 440.25319304212934),
    ("Pll/Current/Current/Lag1/tau0/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i qf pf delta i_gD i_gQ", 1.2158050947687578, 2.3615865827344424, 101.54206911770495, 438.623982332596),
    ("Pll/Current/Current/Lag1/tau1/nq1/kqp1/rv1/Pcc", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 1.2260456644239708, 2.5640129304008847, 81.48474601095293, 441.175761339208),
    ("Pll/Current/Current/Lag1/tau1/nq1/kqp1/rv1/Inverter", "i_ld i_lq v_cd v_cq u_d u_q gi_d gi_q w_i w_pll qf pf delta i_gD i_gQ", 1.2261979035173436, 2.5518802125807145, 81.64273954101233, 441.30314384768366),
];
