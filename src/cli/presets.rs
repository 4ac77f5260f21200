//! `hvc presets`: the named presets with their per-mode defaults.

use super::help::CommandHelp;
use super::{Args, CliError};
use crate::model::presets::{paper_sweep, preset, PRESETS};
use crate::model::Mode;
use serde_json::json;

/// `hvc presets`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "presets",
    synopsis: "[options]",
    summary: "The named single-device presets (per mode: Zg, step, run length, sweep range) and the network presets.",
    options: &[],
    example: "hvc presets",
};

pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    if !args.positional.is_empty() {
        return Err(CliError("presets takes no arguments".into()));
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
