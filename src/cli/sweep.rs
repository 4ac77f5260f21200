//! `hvc sweep` and `hvc critical`.

use super::{c2, load_scenario, parse_range, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::sweep::{critical, grid, sweep};
use crate::model::Params;
use serde_json::json;

/// Scan density of `hvc critical` before bisection.
const CRITICAL_SCAN_POINTS: usize = 200;

pub fn run_sweep(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &[SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg"], &[])?;
    let sc = load_scenario(&args)?;
    let range = args.get("zg").ok_or_else(|| CliError("sweep needs --zg FROM:TO:N".into()))?;
    let (from, to, n) = parse_range("--zg", range, 100)?;
    let params = Params::from_scenario(&sc)?;
    let s = sweep(&params, &grid(from, to, n));
    let points: Vec<_> = s
        .points
        .iter()
        .map(|p| match &p.eigenvalues {
            Ok(e) => json!({"zg": p.zg, "eigenvalues": e.iter().map(|l| c2(*l)).collect::<Vec<_>>()}),
            Err(err) => json!({"zg": p.zg, "eigenvalues": null, "error": err.to_string()}),
        })
        .collect();
    let branches: Vec<Vec<Option<[f64; 2]>>> =
        s.branches.iter().map(|b| b.iter().map(|l| l.map(c2)).collect()).collect();
    let crit = critical(&params, from, to, n.max(CRITICAL_SCAN_POINTS))?;
    Ok(json!({"mode": sc.mode.to_string(), "points": points, "branches": branches, "critical": crit}))
}

pub fn run_critical(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &[SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg"], &[])?;
    let sc = load_scenario(&args)?;
    let range = args.get("zg").ok_or_else(|| CliError("critical needs --zg FROM:TO".into()))?;
    let (from, to, n) = parse_range("--zg", range, CRITICAL_SCAN_POINTS)?;
    let params = Params::from_scenario(&sc)?;
    let crit = critical(&params, from, to, n)?;
    Ok(json!({"mode": sc.mode.to_string(), "critical": crit}))
}
