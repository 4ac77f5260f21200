//! `hvc map`: a stability map over two parameter paths,
//! `--x PATH:A:B:N --y PATH:A:B:N`, of any scenario (a single-device one is
//! mapped as its one-device network; `Zg`, `ctrl.kpv` are paths).

use super::network::load_network;
use super::{parse_number, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::map::{stability_map, MapAxis};
use crate::analysis::sweep::grid;
use crate::model::network::path::network_path;
use serde_json::{json, Value};

/// `PATH:A:B:N` with 2 <= N <= 1000.
fn axis(what: &str, s: &str) -> Result<MapAxis, CliError> {
    let parts: Vec<&str> = s.rsplitn(4, ':').collect();
    let [n, b, a, path] = parts.as_slice() else {
        return Err(CliError(format!("{what}: expected PATH:FROM:TO:N, got \"{s}\"")));
    };
    let n: usize =
        n.trim().parse().ok().filter(|n| (2..=1000).contains(n)).ok_or_else(|| {
            CliError(format!("{what}: the point count must be a whole number in 2..=1000, got \"{n}\""))
        })?;
    let (a, b) = (parse_number(what, a)?, parse_number(what, b)?);
    Ok(MapAxis { path: network_path(path), values: grid(a, b, n) })
}

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse(argv, &[SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "x", "y"], &[])?;
    let spec = load_network(&args, true)?.expect("forced");
    let x = axis("--x", args.get("x").ok_or_else(|| CliError("map needs --x PATH:FROM:TO:N".into()))?)?;
    let y = axis("--y", args.get("y").ok_or_else(|| CliError("map needs --y PATH:FROM:TO:N".into()))?)?;
    if x.path == y.path {
        return Err(CliError("--x and --y must be two different parameters".into()));
    }
    for p in [&x.path, &y.path] {
        spec.get_param(p)?;
    }
    let m = stability_map(&spec, x, y);
    Ok(json!({
        "x_param": m.x.path, "y_param": m.y.path,
        "x": m.x.values, "y": m.y.values,
        "max_re": m.max_re, "min_damping": m.min_damping, "feasible": m.feasible,
        "layout": "max_re[iy][ix] at (x[ix], y[iy]); null where infeasible",
    }))
}
