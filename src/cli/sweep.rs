//! `hvc sweep` and `hvc critical`, over Zg (`--zg`) or SCR (`--scr`,
//! SCR = 1/Zg).

use super::input::param_range;
use super::{load_scenario, parse_range, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::modal::mode;
use crate::analysis::network::{linearise_network, PathModel};
use crate::analysis::sweep::{
    critical, critical_from_sweep, critical_model, crossings_model, grid, relative_tol, sweep, sweep_model, Branch,
    Critical, Crossing, SweepPoint, ZgModel, CRITICAL_TOL,
};
use crate::model::network::NetworkSpec;
use crate::model::Params;
use num_complex::Complex64;
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

/// Scan density of `hvc critical` before bisection.
const CRITICAL_SCAN_POINTS: usize = 200;

const FLAGS: [&str; 8] = [SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg", "scr", "param", "from", "to", "n"];

/// The network form, when the input is a network or `--param` is given.
fn network_form(args: &Args) -> Result<Option<NetworkSpec>, CliError> {
    let spec = super::input::load_network(args, args.get("param").is_some())?;
    if spec.is_some() && args.get("param").is_none() {
        return Err(CliError(
            "a network sweep needs --param PATH --from A --to B [--n N] (e.g. --param lines.L1.Zg)".into(),
        ));
    }
    if spec.is_some() && (args.get("zg").is_some() || args.get("scr").is_some()) {
        return Err(CliError("give --param, or --zg/--scr (single-device sugar), not both".into()));
    }
    Ok(spec)
}

/// The Zg values of the sweep, from `--zg FROM:TO[:N]` or `--scr FROM:TO[:N]`.
fn zg_values(args: &Args, command: &str, default_n: usize) -> Result<Vec<f64>, CliError> {
    match (args.get("zg"), args.get("scr")) {
        (Some(_), Some(_)) => Err(CliError("give --zg or --scr, not both".into())),
        (Some(r), None) => {
            let (from, to, n) = parse_range("--zg", r, default_n)?;
            Ok(grid(from, to, n))
        }
        (None, Some(r)) => {
            let (from, to, n) = parse_range("--scr", r, default_n)?;
            Ok(grid(from, to, n).into_iter().map(|s| 1.0 / s).collect())
        }
        (None, None) => Err(CliError(format!("{command} needs --zg FROM:TO:N (pu) or --scr FROM:TO:N"))),
    }
}

/// `hvc sweep`, written straight to `out` as compact JSON (no `Value`
/// tree: a 4000-point sweep is megabytes). Branches only with
/// `--branches` (they repeat every eigenvalue in another order).
pub fn run_sweep_to(argv: &[String], out: &mut dyn std::io::Write) -> Result<(), CliError> {
    let args = Args::parse(argv, &FLAGS, &["branches"])?;
    if let Some(spec) = network_form(&args)? {
        let text = network_sweep(&spec, &args)?;
        return out.write_all(text.as_bytes()).map_err(|e| CliError(format!("cannot write the output: {e}")));
    }
    let sc = load_scenario(&args)?;
    let zgs = zg_values(&args, "sweep", 100)?;
    let params = Params::from_scenario(&sc)?;
    let s = sweep(&params, &zgs);
    let model = ZgModel(&params);
    // The critical value from the sweep's own points when they are dense
    // enough for the scan rule of `hvc critical`; else that denser scan.
    let crit: Option<Critical> = if zgs.len() >= CRITICAL_SCAN_POINTS {
        critical_from_sweep(&model, &s, CRITICAL_TOL)?.map(Critical::from)
    } else {
        critical(&params, zgs[0], zgs[zgs.len() - 1], CRITICAL_SCAN_POINTS)?
    };
    let out_json = SweepOut {
        mode: sc.mode.to_string(),
        points: s.points.iter().map(PointOut::new).collect(),
        branches: args.has("branches").then_some(Branches(&s.branches)),
        critical: crit,
    };
    let mut w = std::io::BufWriter::new(out);
    serde_json::to_writer(&mut w, &out_json).map_err(|e| CliError(format!("cannot write the output: {e}")))?;
    std::io::Write::flush(&mut w).map_err(|e| CliError(format!("cannot write the output: {e}")))
}

/// A list of eigenvalues written as `[[re, im], ...]` without a copy.
struct Eigs<'a>(&'a [Complex64]);

impl Serialize for Eigs<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|l| [l.re, l.im]))
    }
}

struct Branches<'a>(&'a [Branch]);

impl Serialize for Branches<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|b| b.iter().map(|l| l.map(|l| [l.re, l.im])).collect::<Vec<_>>()))
    }
}

#[derive(Serialize)]
struct PointOut<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    zg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scr: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    eigenvalues: Option<Eigs<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

impl<'a> PointOut<'a> {
    fn new(p: &'a SweepPoint) -> PointOut<'a> {
        let (eigenvalues, error) = match &p.eigenvalues {
            Ok(e) => (Some(Eigs(e)), None),
            Err(e) => (None, Some(e.to_string())),
        };
        PointOut { zg: Some(p.value), scr: Some(1.0 / p.value), value: None, eigenvalues, error }
    }

    /// A point of a parameter-path sweep: `value` instead of `zg`, `scr`.
    fn new_value(p: &'a SweepPoint) -> PointOut<'a> {
        PointOut { zg: None, scr: None, value: Some(p.value), ..PointOut::new(p) }
    }
}

#[derive(Serialize)]
struct SweepOut<'a> {
    mode: String,
    points: Vec<PointOut<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    branches: Option<Branches<'a>>,
    critical: Option<Critical>,
}

pub fn run_critical(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &FLAGS, &[])?;
    if let Some(spec) = network_form(&args)? {
        return network_critical(&spec, &args);
    }
    let sc = load_scenario(&args)?;
    let zgs = zg_values(&args, "critical", CRITICAL_SCAN_POINTS)?;
    let params = Params::from_scenario(&sc)?;
    let crit = critical(&params, zgs[0], zgs[zgs.len() - 1], zgs.len())?;
    Ok(json!({"mode": sc.mode.to_string(), "critical": crit}))
}

/// The crossing with its devices: participation summed per device at the
/// unstable side.
fn crossing_json(spec: &NetworkSpec, path: &str, c: &Crossing) -> Value {
    let by_device = spec
        .with_param(path, c.unstable_value)
        .ok()
        .and_then(|s| linearise_network(&s).ok())
        .map(|lin| mode(&lin, Complex64::new(c.eigenvalue[0], c.eigenvalue[1].abs())).participation_by_device);
    json!({"param": path, "value": c.value, "freq_hz": c.freq_hz, "eigenvalue": c.eigenvalue,
           "loses_stability": c.loses_stability, "states": c.states, "participation_by_device": by_device})
}

/// `hvc sweep --param` on a network, as compact JSON text (a sweep is
/// large: no `Value` tree for the points). Branches with `--branches`.
fn network_sweep(spec: &NetworkSpec, args: &Args) -> Result<String, CliError> {
    let (path, from, to, n) = param_range(args, 100)?;
    spec.get_param(&path)?;
    let model = PathModel { spec, path: &path };
    let s = sweep_model(&model, &grid(from, to, n));
    let cross: Vec<Value> =
        crossings_model(&model, &s, relative_tol(from, to)).iter().map(|c| crossing_json(spec, &path, c)).collect();
    let out = NetSweepOut {
        param: &path,
        points: s.points.iter().map(PointOut::new_value).collect(),
        branches: args.has("branches").then_some(Branches(&s.branches)),
        critical: cross.first().cloned().unwrap_or(Value::Null),
        crossings: cross,
    };
    serde_json::to_string(&out).map_err(|e| CliError(format!("cannot write the output: {e}")))
}

#[derive(serde::Serialize)]
struct NetSweepOut<'a> {
    param: &'a str,
    points: Vec<PointOut<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    branches: Option<Branches<'a>>,
    critical: Value,
    crossings: Vec<Value>,
}

/// `hvc critical --param` on a network.
fn network_critical(spec: &NetworkSpec, args: &Args) -> Result<Value, CliError> {
    let (path, from, to, n) = param_range(args, 200)?;
    spec.get_param(&path)?;
    let model = PathModel { spec, path: &path };
    let c = critical_model(&model, from, to, n, relative_tol(from, to))?;
    Ok(json!({"param": path, "critical": c.map(|c| crossing_json(spec, &path, &c))}))
}
