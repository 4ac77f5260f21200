//! `hvc eig`: operating point, states, eigenvalues and modes, of a single
//! device or a network through the one modal analysis.

use super::help::{CommandHelp, Opt, JSON, MODE, PRESET, TEXT};
use super::{c2, load_scenario, parse_number, Args, CliError};
use crate::analysis::modal::{linearise, modes, spectrum, Linearisation};
use crate::model::network::NetworkSpec;
use crate::model::{Params, SmallSignalSystem};
use serde_json::{json, Value};

/// `hvc eig`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "eig",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "Operating point, states, eigenvalues and modes (frequency in dq-frame Hz, damping ratio, participation; on a network participation by device). A single-device file, a network file or a SimplusGT file.",
    options: &[
        PRESET,
        MODE,
        Opt::value("zg", "ZG", "the grid impedance Zg, pu (single device; replaces the file's Zg and Lg)"),
        Opt::switch("network", "read a single-device file as its one-device network (device inv at bus pcc)"),
        JSON,
        TEXT,
    ],
    example: "hvc eig --preset paper-demo --mode GFL",
};

pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    if let Some(spec) = super::input::load_network(&args, args.has("network"))? {
        if args.get("zg").is_some() {
            return Err(CliError("--zg applies to single-device files; set lines.NAME.Zg in the network file".into()));
        }
        return network(&spec);
    }
    let mut sc = load_scenario(&args)?;
    if let Some(z) = args.get("zg") {
        sc.zg = parse_number("--zg", z)?;
        sc.lg = None;
    }
    let mut out = reading(&linearise(&Params::from_scenario(&sc)?)?)?;
    out["mode"] = json!(sc.mode.to_string());
    out["bases"] = json!({
        "system_S_VA": sc.base.sbase,
        "operating_point": "pu of the device's rating, which is the system base Sbase (a single device)",
    });
    Ok(out)
}

/// `hvc eig` on a network: the reading, flagged as a network, with the
/// rightmost mode's participation by device.
fn network(spec: &NetworkSpec) -> Result<Value, CliError> {
    let lin = crate::analysis::network::linearise_network(spec)?;
    let mut out = reading(&lin)?;
    // Every number with its base; lines at both ends with their loss.
    out["operating_point"] = super::bases::network_op_json(spec, &lin.op);
    let by_device = out["modes"].get(0).map(|m| m["participation_by_device"].clone()).unwrap_or(json!([]));
    out["network"] = json!(true);
    out["participation_by_device"] = by_device;
    Ok(out)
}

/// What `hvc eig` reports of any linearised system: operating point,
/// states, eigenvalues, stability and the modes; without an infinite bus
/// also the reference mode (`[re, im]`, the common rotation at 0, which
/// `stable` does not count).
fn reading<S: SmallSignalSystem>(lin: &Linearisation<S>) -> Result<Value, CliError> {
    let sp = spectrum(lin).map_err(|e| CliError(e.to_string()))?;
    let eigs = &sp.eigenvalues;
    let mut out = json!({
        "operating_point": lin.op,
        "states": lin.system.state_names(),
        "eigenvalues": eigs.iter().map(|l| c2(*l)).collect::<Vec<_>>(),
        "stable": sp.stable(),
        "modes": modes(lin, eigs),
    });
    if let Some(k) = sp.reference {
        out["reference_mode"] = json!(c2(eigs[k]));
    }
    Ok(out)
}
