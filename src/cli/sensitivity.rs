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
use crate::model::network::NetworkSpec;
use crate::model::Mode;
use crate::page::catalogue::PARAM_CONTROLS;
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

/// The device keys that are on/off features rather than tunable gains: the
/// current loop's voltage feed-forward and cross-decoupling, 1 (on) or 0
/// (off) in every design the model is built for. Their derivative is that
/// of a fractional feature, not of a setting one can turn a little.
const SWITCHES: [&str; 2] = ["ctrl.vff", "ctrl.dec"];

/// A parameter path's device key (`devices.inv1.ctrl.kpv` and the single
/// device's `ctrl.kpv` both give `ctrl.kpv`), and its device's name for a
/// network path.
fn device_key(path: &str) -> (Option<&str>, &str) {
    match path.strip_prefix("devices.").and_then(|r| r.split_once('.')) {
        Some((name, key)) => (Some(name), key),
        None => (None, path),
    }
}

/// Whether `path` is one of the [`SWITCHES`].
fn is_switch(path: &str) -> bool {
    SWITCHES.contains(&device_key(path).1)
}

/// Whether a paper-inverter key is used by a device of `mode`: the page's
/// rule ([`crate::page::catalogue::Group::applies_to`], by the mode's
/// parts: no PLL gains on a droop device, no voltage loop on a
/// current-controlled one). Only controller gains depend on the mode (the
/// page's groups of the line and the operating point apply to no device
/// part, yet act in every mode); keys the page does not list are used.
fn key_used_by(key: &str, mode: Mode) -> bool {
    !key.starts_with("ctrl.")
        || PARAM_CONTROLS.iter().find(|c| c.path == key).is_none_or(|c| c.num().group.applies_to(mode))
}

/// Whether parameter `path` acts in the system: a network path by its
/// device's mode (a SimplusGT machine has only its own keys), a single
/// device's by the scenario's mode.
fn used(path: &str, network: Option<&NetworkSpec>, single_mode: Option<Mode>) -> bool {
    match (device_key(path), network, single_mode) {
        ((Some(name), key), Some(spec), _) => {
            spec.device(name).is_none_or(|d| d.machine.is_some() || key_used_by(key, d.mode))
        }
        ((None, key), None, Some(mode)) => key_used_by(key, mode),
        _ => true,
    }
}

fn mode_json(m: &ModeSensitivity) -> Value {
    let mut sens = json!(m.sensitivities);
    for (v, s) in sens.as_array_mut().into_iter().flatten().zip(&m.sensitivities) {
        if let Value::Object(o) = v {
            o.insert("continuous".into(), json!(!is_switch(&s.param)));
        }
    }
    json!({
        "lambda": m.lambda,
        "f_hz": m.f_hz,
        "damping": m.damping,
        "condition": m.condition,
        "sensitivities": sens,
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
    let (spec, mode, mut modes) = match load_network(&args, false)? {
        Some(spec) => {
            let modes = least_damped_sensitivities(&spec, k)?;
            (Some(spec), None, modes)
        }
        None => {
            let sc = load_scenario(&args)?;
            (None, Some(sc.mode), scenario_least_damped_sensitivities(&sc, k)?)
        }
    };
    let mut unused: Vec<String> = vec![];
    for m in &mut modes {
        m.sensitivities.retain(|s| groups.contains(&group_of(&s.param)));
        m.skipped.retain(|s| groups.contains(&group_of(&s.param)));
        for s in m.sensitivities.iter().map(|s| &s.param).chain(m.skipped.iter().map(|s| &s.param)) {
            if !used(s, spec.as_ref(), mode) && !unused.contains(s) {
                unused.push(s.clone());
            }
        }
        m.sensitivities.retain(|s| !unused.contains(&s.param));
        m.skipped.retain(|s| !unused.contains(&s.param));
    }
    Ok(json!({
        "network": spec.is_some(),
        "groups": groups,
        "hidden_unused": unused,
        "hidden_unused_why": "parameters of parts the device's mode does not have (PLL gains on a droop device, the voltage loop on a current-controlled axis, ...): they cannot move its modes",
        "switches": SWITCHES,
        "switches_why": "on/off features (1 on, 0 off), marked \"continuous\": false: their derivative is that of a fractional feature, not of a small realisable change",
        "method": METHOD,
        "modes_chosen": "the K least-damped modes: one per conjugate pair (Im >= 0), damping ratio -Re/|lambda| ascending, ties by Re descending",
        "modes": modes.iter().map(mode_json).collect::<Vec<_>>(),
    }))
}
