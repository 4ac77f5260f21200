//! `hvc sensitivity FILE|--preset P [--mode M] [--top K]`: the
//! sensitivities of the K least-damped modes (default 3) to every parameter
//! path of the scenario (see [`crate::analysis::sensitivity`]). A network
//! file or preset reports network paths (`devices.inv1.ctrl.kpv`,
//! `lines.L1.Zg`), a single-device scenario single-device paths (`Zg`,
//! `ctrl.kpv`, `op.P`).

use super::help::{CommandHelp, Opt, MODE, PRESET};
use super::input::load_network;
use super::{load_scenario, Args, CliError};
use crate::analysis::sensitivity::{least_damped_sensitivities, scenario_least_damped_sensitivities, ModeSensitivity};
use serde_json::{json, Value};

/// The method in one sentence, written into the output.
pub const METHOD: &str = "d lambda/dp = w^H (dA/dp) v / (w^H v) with w, v the left and right eigenvectors at the nominal point, dA/dp by fourth-order differences of the exact (complex-step) Jacobian along the re-solved operating point (power flow and device initialisation at each p); scaled = p d lambda/dp, the change for a 100 % change of p";

/// `--top K`, 1 <= K <= 1000 (default 3).
fn top(args: &Args) -> Result<usize, CliError> {
    match args.get("top") {
        None => Ok(3),
        Some(s) => s
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|k| (1..=1000).contains(k))
            .ok_or_else(|| CliError(format!("--top: a whole number in 1..=1000, got \"{s}\""))),
    }
}

/// The groups `--only` takes.
const GROUPS: [&str; 5] = ["ctrl", "filter", "op", "grid", "rating"];

/// The group of a parameter path: a device's (or a single device's)
/// `ctrl.*` and `delay.*` are ctrl, `filter.*` filter, `op.*` op, `S`,
/// `S_ref` and `base.*` rating, lines, buses and the grid grid.
fn group_of(path: &str) -> &'static str {
    let rest = match path.strip_prefix("devices.") {
        Some(r) => r.split_once('.').map_or(r, |(_, k)| k),
        None => path,
    };
    let head = rest.split('.').next().unwrap_or(rest);
    match head {
        "ctrl" | "delay" => "ctrl",
        "filter" => "filter",
        "op" => "op",
        "S" | "S_ref" | "base" => "rating",
        _ => "grid",
    }
}

/// `--only GROUPS`: the groups asked for (all without it).
fn only(args: &Args) -> Result<Vec<&'static str>, CliError> {
    let Some(list) = args.get("only") else { return Ok(GROUPS.to_vec()) };
    list.split(',')
        .map(|g| {
            GROUPS.iter().copied().find(|k| *k == g.trim()).ok_or_else(|| {
                CliError(format!("--only: unknown group \"{}\" (groups: {})", g.trim(), GROUPS.join(", ")))
            })
        })
        .collect()
}

fn mode_json(m: &ModeSensitivity) -> Value {
    json!({
        "lambda": m.lambda,
        "f_hz": m.f_hz,
        "damping": m.damping,
        "condition": m.condition,
        "sensitivities": m.sensitivities,
        "ranking": m.ranked(),
        "skipped": m.skipped,
    })
}

/// `hvc sensitivity`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "sensitivity",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "d lambda/dp and p d lambda/dp of the K least-damped modes to every parameter path, ranked by |Re| with the direction that damps the mode.",
    options: &[
        PRESET,
        MODE,
        Opt::value("top", "K", "the number of least-damped modes (1..=1000, default 3)"),
        Opt::value(
            "only",
            "GROUPS",
            "only these groups of parameters, comma-separated: ctrl (gains, delay), filter, op (set-points), grid (lines, buses, grid.V), rating (S, S_ref, base)",
        ),
    ],
    example: "hvc sensitivity --preset paper-demo --mode GFL --top 3",
};

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let k = top(&args)?;
    let groups = only(&args)?;
    let (network, mut modes) = match load_network(&args, false)? {
        Some(spec) => (true, least_damped_sensitivities(&spec, k)?),
        None => (false, scenario_least_damped_sensitivities(&load_scenario(&args)?, k)?),
    };
    for m in &mut modes {
        m.sensitivities.retain(|s| groups.contains(&group_of(&s.param)));
    }
    Ok(json!({
        "network": network,
        "groups": groups,
        "method": METHOD,
        "modes_chosen": "the K least-damped modes: one per conjugate pair (Im >= 0), damping ratio -Re/|lambda| ascending, ties by Re descending",
        "modes": modes.iter().map(mode_json).collect::<Vec<_>>(),
    }))
}
