//! `hvc presets`: the named presets with their per-mode defaults.

use super::help::{CommandHelp, Opt, MODE};
use super::{parse_mode, Args, CliError};
use crate::model::network::presets::{is_network_preset, network_preset};
use crate::model::presets::{paper_sweep, preset, PRESETS};
use crate::model::Mode;
use serde_json::json;

/// `hvc presets`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "presets",
    synopsis: "[options]",
    summary: "The named single-device presets (per mode: Zg, step, run length, sweep range) and the network presets.",
    options: &[
        Opt::value(
            "export",
            "NAME",
            "the preset NAME as an editable scenario or network file (JSON; every command reads it back)",
        ),
        MODE,
        Opt::value("out", "FILE", "with --export: write the file to FILE instead of stdout"),
    ],
    example: "hvc presets --export net-feeder --out feeder.json",
};

pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    if !args.positional.is_empty() {
        return Err(CliError("presets takes no positional arguments (use --export NAME)".into()));
    }
    if let Some(name) = args.get("export") {
        return export(name, &args);
    }
    if args.get("mode").is_some() || args.get("out").is_some() {
        return Err(CliError("--mode and --out go with --export NAME".into()));
    }
    let list: Vec<_> = PRESETS
        .iter()
        .map(|p| {
            let modes: Vec<_> = Mode::PAPER
                .iter()
                .map(|(name, m)| {
                    let sc = preset(p.name, *m).expect("every listed preset exists");
                    let (from, to) = paper_sweep(*m);
                    json!({"mode": name, "Zg": sc.zg, "step": {"t": sc.step.t, "Zg_to": sc.step.zg_to},
                           "sim": {"T": sc.sim.t}, "sweep": [from, to]})
                })
                .collect();
            json!({"name": p.name, "description": p.description, "modes": modes})
        })
        .collect();
    let networks: Vec<_> = crate::model::network::presets::NETWORK_PRESETS
        .iter()
        .map(|p| {
            json!({"name": p.name, "description": p.description,
                        "locus": {"param": p.locus.0, "from": p.locus.1, "to": p.locus.2}})
        })
        .collect();
    Ok(json!({ "presets": list, "network_presets": networks }))
}

/// `hvc presets --export NAME [--mode MODE] [--out FILE]`: a network
/// preset as its network file, a single-device preset (in `--mode`,
/// default GFL) as its scenario file; on stdout, or written to `--out`
/// (then the answer says where).
fn export(name: &str, args: &Args) -> Result<serde_json::Value, CliError> {
    let file = if is_network_preset(name) {
        if args.get("mode").is_some() {
            return Err(CliError("--mode does not apply to a network preset (each device has its own)".into()));
        }
        serde_json::to_value(network_preset(name)?)
    } else {
        let mode = args.get("mode").map(parse_mode).transpose()?.unwrap_or(Mode::GFL);
        serde_json::to_value(preset(name, mode)?)
    }
    .map_err(|e| CliError(format!("cannot write the preset: {e}")))?;
    let Some(out) = args.get("out") else { return Ok(file) };
    let text = serde_json::to_string_pretty(&file).map_err(|e| CliError(format!("cannot write the preset: {e}")))?;
    std::fs::write(out, format!("{text}\n")).map_err(|e| CliError(format!("cannot write {out}: {e}")))?;
    Ok(json!({"exported": name, "out": out}))
}
