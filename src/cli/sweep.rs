//! `hvc sweep` and `hvc critical`, over Zg (`--zg`) or SCR (`--scr`,
//! SCR = 1/Zg).

use super::{c2, load_scenario, parse_range, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::sweep::{critical, grid, sweep};
use crate::model::Params;
use serde_json::json;

/// Scan density of `hvc critical` before bisection.
const CRITICAL_SCAN_POINTS: usize = 200;

const FLAGS: [&str; 8] = [SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg", "scr", "param", "from", "to", "n"];

/// The network form, when the input is a network or `--param` is given.
fn network_form(args: &Args) -> Result<Option<crate::model::network::NetworkSpec>, CliError> {
    let spec = super::network::load_network(args, args.get("param").is_some())?;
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

pub fn run_sweep(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &FLAGS, &[])?;
    if let Some(spec) = network_form(&args)? {
        return super::network::sweep(&spec, &args);
    }
    let sc = load_scenario(&args)?;
    let zgs = zg_values(&args, "sweep", 100)?;
    let params = Params::from_scenario(&sc)?;
    let s = sweep(&params, &zgs);
    let points: Vec<_> = s
        .points
        .iter()
        .map(|p| match &p.eigenvalues {
            Ok(e) => {
                json!({"zg": p.value, "scr": 1.0 / p.value, "eigenvalues": e.iter().map(|l| c2(*l)).collect::<Vec<_>>()})
            }
            Err(err) => json!({"zg": p.value, "scr": 1.0 / p.value, "eigenvalues": null, "error": err.to_string()}),
        })
        .collect();
    let branches: Vec<Vec<Option<[f64; 2]>>> =
        s.branches.iter().map(|b| b.iter().map(|l| l.map(c2)).collect()).collect();
    let (from, to) = (zgs[0], zgs[zgs.len() - 1]);
    let crit = critical(&params, from, to, zgs.len().max(CRITICAL_SCAN_POINTS))?;
    Ok(json!({"mode": sc.mode.to_string(), "points": points, "branches": branches, "critical": crit}))
}

pub fn run_critical(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &FLAGS, &[])?;
    if let Some(spec) = network_form(&args)? {
        return super::network::critical(&spec, &args);
    }
    let sc = load_scenario(&args)?;
    let zgs = zg_values(&args, "critical", CRITICAL_SCAN_POINTS)?;
    let params = Params::from_scenario(&sc)?;
    let crit = critical(&params, zgs[0], zgs[zgs.len() - 1], zgs.len())?;
    Ok(json!({"mode": sc.mode.to_string(), "critical": crit}))
}
