//! The network forms of `hvc eig | sweep | critical | admittance | gnc`:
//! a network file (MODEL.md section 12), a network preset, or a
//! single-device file read as its one-device network when a network-only
//! option (`--param`, `--bus`, `--rest`) is given.

use super::{c2, load_scenario, parse_number, Args, CliError};
use crate::analysis::admittance::{log_grid, AdmittanceError};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::network::modal::{linearise_network, network_mode, network_modes, PathModel};
use crate::analysis::network::port::cut_at_bus;
use crate::analysis::sweep::{crossings_model, grid, relative_tol, sweep_model, Crossing};
use crate::model::network::path::network_path;
use crate::model::network::presets::{is_network_preset, network_preset};
use crate::model::network::NetworkSpec;
use num_complex::Complex64;
use serde_json::{json, Value};

/// The network a command works on, if it works on one: a network file, a
/// network preset, or (when `force`) a single-device scenario as its
/// one-device network. `None`: use the single-device path.
pub fn load_network(args: &Args, force: bool) -> Result<Option<NetworkSpec>, CliError> {
    if let Some(name) = args.get("preset") {
        if is_network_preset(name) {
            if args.get("mode").is_some() {
                return Err(CliError("--mode does not apply to a network preset (each device has its own)".into()));
            }
            return Ok(Some(network_preset(name)?));
        }
    }
    if let (Some(path), None) = (args.positional.first(), args.get("preset")) {
        let text = super::read_source(path)?;
        if NetworkSpec::is_network_json(&text) {
            if args.get("mode").is_some() {
                return Err(CliError("--mode does not apply to a network file (each device has its own)".into()));
            }
            return NetworkSpec::from_json(&text).map(Some).map_err(|e| CliError(format!("{path}: {e}")));
        }
    }
    if force {
        return Ok(Some(NetworkSpec::from_single(&load_scenario(args)?)));
    }
    Ok(None)
}

fn eig_list(e: &[Complex64]) -> Vec<[f64; 2]> {
    e.iter().map(|l| c2(*l)).collect()
}

/// `hvc eig` on a network.
pub fn eig(spec: &NetworkSpec) -> Result<Value, CliError> {
    let lin = linearise_network(spec)?;
    let eigs = eigenvalues(&lin.a_pu).map_err(|e| CliError(e.to_string()))?;
    let modes = network_modes(&lin, &eigs);
    let by_device = modes.first().map(|m| m.participation_by_device.clone()).unwrap_or_default();
    Ok(json!({
        "network": true,
        "operating_point": lin.op,
        "states": lin.system.names,
        "eigenvalues": eig_list(&eigs),
        "stable": eigs.iter().all(|l| l.re < 0.0),
        "participation_by_device": by_device,
        "modes": modes,
    }))
}

/// `--param PATH --from A --to B [--n N]`.
pub fn param_range(args: &Args, default_n: usize) -> Result<(String, f64, f64, usize), CliError> {
    let path = args.get("param").ok_or_else(|| CliError("give --param PATH --from A --to B".into()))?;
    let from = parse_number("--from", args.get("from").ok_or_else(|| CliError("--param needs --from A".into()))?)?;
    let to = parse_number("--to", args.get("to").ok_or_else(|| CliError("--param needs --to B".into()))?)?;
    let n = match args.get("n") {
        Some(s) => s
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|n| (2..=100_000).contains(n))
            .ok_or_else(|| CliError(format!("--n: a whole number in 2..=100000, got \"{s}\"")))?,
        None => default_n,
    };
    Ok((network_path(path), from, to, n))
}

/// The crossing with its devices: participation summed per device at the
/// unstable side.
fn crossing_json(spec: &NetworkSpec, path: &str, c: &Crossing) -> Value {
    let by_device =
        spec.with_param(path, c.unstable_value).ok().and_then(|s| linearise_network(&s).ok()).map(|lin| {
            network_mode(&lin, Complex64::new(c.eigenvalue[0], c.eigenvalue[1].abs())).participation_by_device
        });
    json!({"param": path, "value": c.value, "freq_hz": c.freq_hz, "eigenvalue": c.eigenvalue,
           "loses_stability": c.loses_stability, "states": c.states, "participation_by_device": by_device})
}

/// `hvc sweep --param` on a network, as compact JSON text (a sweep is
/// large: no `Value` tree for the points). Branches with `--branches`.
pub fn sweep(spec: &NetworkSpec, args: &Args) -> Result<String, CliError> {
    let (path, from, to, n) = param_range(args, 100)?;
    spec.get_param(&path)?;
    let model = PathModel { spec, path: &path };
    let s = sweep_model(&model, &grid(from, to, n));
    let cross: Vec<Value> =
        crossings_model(&model, &s, relative_tol(from, to)).iter().map(|c| crossing_json(spec, &path, c)).collect();
    let out = NetSweepOut {
        param: &path,
        points: s.points.iter().map(super::sweep::PointOut::new_value).collect(),
        branches: args.has("branches").then_some(super::sweep::Branches(&s.branches)),
        critical: cross.first().cloned().unwrap_or(Value::Null),
        crossings: cross,
    };
    serde_json::to_string(&out).map_err(|e| CliError(format!("cannot write the output: {e}")))
}

#[derive(serde::Serialize)]
struct NetSweepOut<'a> {
    param: &'a str,
    points: Vec<super::sweep::PointOut<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    branches: Option<super::sweep::Branches<'a>>,
    critical: Value,
    crossings: Vec<Value>,
}

/// `hvc critical --param` on a network.
pub fn critical(spec: &NetworkSpec, args: &Args) -> Result<Value, CliError> {
    let (path, from, to, n) = param_range(args, 200)?;
    spec.get_param(&path)?;
    let model = PathModel { spec, path: &path };
    let c = crate::analysis::sweep::critical_model(&model, from, to, n, relative_tol(from, to))?;
    Ok(json!({"param": path, "critical": c.map(|c| crossing_json(spec, &path, &c))}))
}

fn m2(m: &nalgebra::Matrix2<Complex64>) -> Value {
    json!([[c2(m[(0, 0)]), c2(m[(0, 1)])], [c2(m[(1, 0)]), c2(m[(1, 1)])]])
}

/// `hvc admittance --bus B | --rest B` on a network: the device at bus B
/// at its PCC, or the rest of the system seen from B (or both), in the
/// bus-voltage frame, S and pu of the system base.
pub fn admittance(spec: &NetworkSpec, args: &Args, freqs: &[f64]) -> Result<Value, CliError> {
    let (bus, want_dev, want_rest) = match (args.get("bus"), args.get("rest")) {
        (Some(b), None) => (b, true, false),
        (None, Some(b)) => (b, false, true),
        (Some(a), Some(b)) if a == b => (a, true, true),
        (Some(_), Some(_)) => return Err(CliError("--bus and --rest must name the same bus".into())),
        (None, None) => return Err(CliError("a network admittance needs --bus B (device) or --rest B".into())),
    };
    let lin = linearise_network(spec)?;
    let cut = cut_at_bus(&lin, bus).map_err(|e: AdmittanceError| CliError(e.to_string()))?;
    if want_dev && cut.device.is_none() {
        return Err(CliError(format!("bus {bus} has no device (use --rest {bus} for the rest of the system)")));
    }
    let curve = cut.curve(freqs).map_err(|e| CliError(e.to_string()))?;
    let zb = Complex64::new(cut.zbase, 0.0);
    let points: Vec<Value> = curve
        .iter()
        .map(|p| {
            let mut o = json!({"f_hz": p.f_hz});
            if want_dev {
                let y = p.y_device.expect("device present");
                let (yp, ym) = p.device_pm.expect("device present");
                o["device"] = json!({"y_dq_S": m2(&y), "y_dq_pu": m2(&(y * zb)), "y_plus_pu": c2(yp * zb), "y_minus_pu": c2(ym * zb)});
            }
            if want_rest {
                let (yp, ym) = p.rest_pm;
                o["rest"] = json!({"y_dq_S": m2(&p.y_rest), "y_dq_pu": m2(&(p.y_rest * zb)), "y_plus_pu": c2(yp * zb), "y_minus_pu": c2(ym * zb)});
            }
            o
        })
        .collect();
    Ok(
        json!({"bus": bus, "frame": "steady-state voltage of the bus", "convention": "current into the device (device) or into the rest of the system (rest)", "pu_base": "system Zbase", "points": points}),
    )
}

/// `hvc gnc --bus B` on a network, at one point or over `--param`.
pub fn gnc(spec: &NetworkSpec, args: &Args, n_points: usize) -> Result<Value, CliError> {
    let bus = args.get("bus").ok_or_else(|| CliError("a network GNC needs --bus B (a device bus)".into()))?;
    let summary = |s: &NetworkSpec| -> Value {
        let lin = match linearise_network(s) {
            Ok(l) => l,
            Err(e) => return json!({"error": e.to_string()}),
        };
        let eig = eigenvalues(&lin.a_pu).map(|e| e.iter().filter(|l| l.re > 0.0).count()).map_err(|e| e.to_string());
        let g =
            cut_at_bus(&lin, bus).map_err(|e| e.to_string()).and_then(|c| c.gnc(n_points).map_err(|e| e.to_string()));
        let (eig_json, gnc_json) = super::gnc::verdicts_json(&eig, &g);
        let agree = match (&eig, &g) {
            (Ok(k), Ok(r)) => json!(r.stable == (*k == 0) && r.z == *k as i64),
            _ => Value::Null,
        };
        json!({"gnc": gnc_json, "eigen": eig_json, "agree": agree})
    };
    let doc = "L(s) = Z_device(s) Y_rest(s) at the bus; det(sI - A) = det(sI - A_dev) det(sI - A_rest) det(I + L); Z = N + P, P = RHP eigenvalues of A_dev and A_rest";
    if args.get("param").is_some() {
        let (path, from, to, n) = param_range(args, 50)?;
        let points: Vec<Value> = grid(from, to, n)
            .into_iter()
            .map(|v| {
                let mut o = match spec.with_param(&path, v) {
                    Ok(s) => summary(&s),
                    Err(e) => json!({"error": e.to_string()}),
                };
                o["value"] = json!(v);
                o
            })
            .collect();
        let all_agree = points.iter().all(|p| p["agree"] == json!(true));
        return Ok(json!({"bus": bus, "loop": doc, "param": path, "points": points, "all_agree": all_agree}));
    }
    let mut out = summary(spec);
    out["bus"] = json!(bus);
    out["loop"] = json!(doc);
    Ok(out)
}

/// The default frequencies of a network admittance (dq Hz).
pub fn default_freqs() -> Result<Vec<f64>, CliError> {
    log_grid(0.1, 5000.0, 400).map_err(|e| CliError(e.to_string()))
}

/// `hvc sim` on a network: the scenario's step (or `--param PATH --to V`,
/// `--trip LINE`, at `--t-step`), the report, and per-device waveforms as
/// CSV on request.
pub fn sim(spec: &NetworkSpec, args: &Args) -> Result<Value, CliError> {
    use crate::analysis::timedomain::network::{analyse_network, simulate_network, NetDisturbance, NetSimOptions};
    let num = |name: &str| -> Result<Option<f64>, CliError> {
        args.get(name).map(|v| parse_number(&format!("--{name}"), v)).transpose()
    };
    let mut spec = spec.clone();
    if let Some(t) = num("T")? {
        spec.sim.t = t;
    }
    let mut opts = NetSimOptions::from_spec(&spec);
    match (args.get("param"), num("to")?, args.get("trip")) {
        (Some(p), Some(to), None) => {
            spec.get_param(p)?;
            opts.disturbance = NetDisturbance::Param { path: network_path(p), to };
        }
        (None, None, Some(l)) => opts.disturbance = NetDisturbance::Trip { line: l.into() },
        (None, None, None) => {}
        _ => return Err(CliError("give --param PATH --to V, or --trip LINE (not both)".into())),
    }
    if let Some(t) = num("t-step")? {
        opts.t_step = t;
    }
    if let Some(dt) = num("dt")? {
        opts.dt_out = dt;
    }
    if let Some(tol) = num("tol")? {
        opts.tol = tol;
    }
    let run = simulate_network(&spec, &opts)?;
    let report = analyse_network(&run, &opts);
    if let Some(path) = args.get("csv") {
        let mut s = String::from("t_s");
        for d in &run.devices {
            s.push_str(&format!(",{d}.P_pu,{d}.Q_pu,{d}.V_pu,{d}.w_rad_s"));
        }
        s.push('\n');
        for x in &run.samples {
            s.push_str(&format!("{:.9e}", x.t));
            for d in &x.devices {
                s.push_str(&format!(",{:.9e},{:.9e},{:.9e},{:.9e}", d.p, d.q, d.v, d.w));
            }
            s.push('\n');
        }
        std::fs::write(path, s).map_err(|e| CliError(format!("cannot write {path}: {e}")))?;
    }
    let diverged_text = run.diverged.as_ref().map(|d| d.to_string());
    Ok(json!({"network": true, "options": opts, "report": report, "diverged_text": diverged_text,
              "samples": run.samples.len(), "t_last": run.t_last}))
}
