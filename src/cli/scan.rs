//! `hvc scan`: the admittance measured by a virtual frequency scan of the
//! nonlinear model, next to the state-space admittance at the same
//! frequencies.

use super::admittance::{m2, parse_freqs};
use super::help::{CommandHelp, Opt, MODE, PRESET};
use super::{c2, load_scenario, parse_number, Args, CliError};
use crate::analysis::admittance::device_admittance;
use crate::analysis::scan::{scan, ScanOptions};
use crate::model::Params;
use serde_json::{json, Value};

/// Default scan frequencies, Hz (dq frame).
const DEFAULT_FREQS: &str = "5,20,100,500";

/// `hvc scan`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "scan",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "The admittance measured by a virtual frequency scan of the nonlinear single-device model, beside the state-space admittance at the same frequencies.",
    options: &[
        PRESET,
        MODE,
        Opt::value("freq", "F", "F1,F2,... or FROM:TO:N, dq-frame Hz (default 5,20,100,500; at most 200)"),
        Opt::value("zg", "ZG", "the grid impedance, pu"),
        Opt::value("amplitude", "PU", "the injected voltage amplitude, pu"),
        Opt::value("tol", "X", "the integrator's relative tolerance"),
    ],
    example: "hvc scan --preset paper-demo --mode GFL --freq 5,20,100,500",
};

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let mut sc = load_scenario(&args)?;
    if let Some(z) = args.get("zg") {
        sc.zg = parse_number("--zg", z)?;
        sc.lg = None;
    }
    let freqs = parse_freqs(args.get("freq").unwrap_or(DEFAULT_FREQS))?;
    if freqs.len() > 200 {
        return Err(CliError("--freq: a scan takes at most 200 frequencies (each is two nonlinear runs)".into()));
    }
    let mut opts = ScanOptions::default();
    if let Some(a) = args.get("amplitude") {
        opts.amplitude_pu = parse_number("--amplitude", a)?;
    }
    if let Some(t) = args.get("tol") {
        opts.tol = parse_number("--tol", t)?;
    }
    let params = Params::from_scenario(&sc)?;
    let measured = scan(&params, &freqs, &opts).map_err(|e| CliError(e.to_string()))?;
    let analytic = device_admittance(&params).and_then(|d| d.curve(&freqs)).map_err(|e| CliError(e.to_string()))?;
    let points: Vec<Value> = measured
        .iter()
        .zip(&analytic)
        .map(|(m, a)| {
            let scale = a.y_dq.iter().map(|v| v.norm()).fold(0.0, f64::max);
            let diff = (m.y_dq - a.y_dq).iter().map(|v| v.norm()).fold(0.0, f64::max);
            json!({
                "f_hz": m.f_hz,
                "y_dq": m2(&m.y_dq),
                "y_plus": c2(m.y_plus),
                "y_minus": c2(m.y_minus),
                "analytic": {"y_dq": m2(&a.y_dq), "y_plus": c2(a.y_plus), "y_minus": c2(a.y_minus)},
                "rel_diff": diff / scale,
                "settle_s": m.settle_s,
                "periods": m.periods,
                "steps": m.steps,
            })
        })
        .collect();
    Ok(json!({
        "mode": sc.mode.to_string(),
        "amplitude_pu": opts.amplitude_pu,
        "convention": "load (current into the device), PCC-voltage frame, S; f_hz is the dq-frame frequency",
        "points": points,
    }))
}
