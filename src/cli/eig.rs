//! `hvc eig`: operating point, states, eigenvalues and modes.

use super::{c2, load_scenario, parse_number, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::modal::{linearise, modes};
use crate::model::Params;
use serde_json::json;

pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse(argv, &[SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg"], &["network"])?;
    if let Some(spec) = super::network::load_network(&args, args.has("network"))? {
        if args.get("zg").is_some() {
            return Err(CliError("--zg applies to single-device files; set lines.NAME.Zg in the network file".into()));
        }
        return super::network::eig(&spec);
    }
    let mut sc = load_scenario(&args)?;
    if let Some(z) = args.get("zg") {
        sc.zg = parse_number("--zg", z)?;
        sc.lg = None;
    }
    let params = Params::from_scenario(&sc)?;
    let lin = linearise(&params)?;
    let eigs = eigenvalues(&lin.a_pu).map_err(|e| CliError(e.to_string()))?;
    let stable = eigs.iter().all(|l| l.re < 0.0);
    Ok(json!({
        "mode": sc.mode.to_string(),
        "operating_point": lin.op,
        "states": lin.system.layout.names,
        "eigenvalues": eigs.iter().map(|l| c2(*l)).collect::<Vec<_>>(),
        "stable": stable,
        "modes": modes(&lin, &eigs),
    }))
}
