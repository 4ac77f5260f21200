//! `hvc sensitivity FILE|--preset P [--mode M] [--top K] [--only GROUPS |
//! --all]`: the sensitivities of the K least-damped modes (default 3) to
//! the design knobs of the scenario (controller gains and delay, filter,
//! set-points; `--only`/`--all` add the grid, the ratings and the on/off
//! switches, which are marked not continuous), see
//! [`crate::analysis::sensitivity`]. A network file or preset reports
//! network paths (`devices.inv1.ctrl.kpv`, `lines.L1.Zg`), a single-device
//! scenario single-device paths (`Zg`, `ctrl.kpv`, `op.P`); the ranking
//! names each by its page control's label and unit and says which way
//! damps the mode, clamped to the control's range.

use super::help::{CommandHelp, Opt, JSON, MODE, PRESET, TEXT};
use super::input::load_network;
use super::{load_scenario, Args, CliError};
use crate::analysis::modal::{linearise, mode};
use crate::analysis::network::linearise_network;
use crate::analysis::sensitivity::{
    device_key, knob_kind, least_damped_sensitivities, scenario_least_damped_sensitivities, KnobKind, ModeSensitivity,
    RankedParam, SWITCH_KEYS,
};
use crate::model::network::NetworkSpec;
use crate::model::scenario::CtrlSpec;
use crate::model::{Mode, Params, Scenario};
use crate::page::catalogue::{param_by_path, round_sig, PARAM_CONTROLS};
use crate::page::design::knob_label_with;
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
/// `ctrl.*` (the switches included), `delay.*` and a machine's own keys are
/// ctrl, `filter.*` filter, `op.*` op, `S`, `S_ref` and `base.*` rating,
/// lines, buses and the grid grid.
fn group_of(path: &str) -> &'static str {
    match knob_kind(path) {
        KnobKind::Gain | KnobKind::Switch => "ctrl",
        KnobKind::Filter => "filter",
        KnobKind::SetPoint => "op",
        KnobKind::Rating => "rating",
        KnobKind::Grid => "grid",
    }
}

/// Which parameters a run reports.
#[derive(Clone, Debug, PartialEq)]
enum Scope {
    /// The design knobs: gains and delay, filter, set-points (no switch).
    Design,
    /// `--only GROUPS` (a group's switches included, marked).
    Groups(Vec<&'static str>),
    /// `--all`: every parameter.
    All,
}

impl Scope {
    fn keeps(&self, path: &str) -> bool {
        match self {
            Scope::Design => knob_kind(path).is_design(),
            Scope::Groups(g) => g.contains(&group_of(path)),
            Scope::All => true,
        }
    }

    /// The groups it covers, for the output.
    fn groups(&self) -> Vec<&'static str> {
        match self {
            Scope::Design => vec!["ctrl", "filter", "op"],
            Scope::Groups(g) => g.clone(),
            Scope::All => GROUPS.to_vec(),
        }
    }
}

/// `--only GROUPS` or `--all` (not both); the design knobs without either.
fn scope(args: &Args) -> Result<Scope, CliError> {
    let Some(list) = args.get("only") else {
        return Ok(if args.has("all") { Scope::All } else { Scope::Design });
    };
    if args.has("all") {
        return Err(CliError("--only and --all: give one (--all is every group)".into()));
    }
    list.split(',')
        .map(|g| {
            GROUPS.iter().copied().find(|k| *k == g.trim()).ok_or_else(|| {
                CliError(format!("--only: unknown group \"{}\" (groups: {})", g.trim(), GROUPS.join(", ")))
            })
        })
        .collect::<Result<Vec<_>, _>>()
        .map(Scope::Groups)
}

/// Whether `path` is one of the on/off features.
fn is_switch(path: &str) -> bool {
    knob_kind(path) == KnobKind::Switch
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

/// How a ranked parameter is named and which way it damps the mode: the
/// page control's label and unit ("Voltage loop kpv", "A/V"; a network
/// path prefixed by its device, "gfl: PLL kp_pll") with the value in
/// those units, the direction clamped to the control's range ("at its
/// maximum" where raising would damp it and it cannot go higher), a
/// switch marked as not continuous, a path with no page control by its
/// path.
fn ranked_json(
    r: &RankedParam,
    m: &ModeSensitivity,
    network: Option<&NetworkSpec>,
    single: Option<&CtrlSpec>,
) -> Value {
    let (device, key) = device_key(&r.param);
    let ctrl = match (device, network) {
        (Some(name), Some(spec)) => spec.device(name).map(|d| &d.ctrl),
        _ => single,
    };
    let key_path = if network.is_some() && device.is_none() { r.param.as_str() } else { key };
    let control = param_by_path(key_path).filter(|_| network.is_none() || device.is_some());
    let default_ctrl = CtrlSpec::default();
    let (label, unit) = match control {
        Some(_) => {
            let (l, u, _) = knob_label_with(ctrl.unwrap_or(&default_ctrl), key_path);
            (l, u)
        }
        None => (key_path.to_string(), String::new()),
    };
    let label = match device {
        Some(d) => format!("{d}: {label}"),
        None => label,
    };
    let kind = knob_kind(&r.param);
    let value = m.sensitivities.iter().find(|s| s.param == r.param).map(|s| s.value);
    let shown = match (value, control) {
        // Rounded as the page's controls show it (0.0036 H is 3.6 mH).
        (Some(v), Some(p)) => Some(round_sig(p.shown_of(v), 12)),
        (v, _) => v,
    };
    let with_unit = |v: f64| {
        let v = round_sig(v, 4);
        if unit.is_empty() {
            format!("{v}")
        } else {
            format!("{v} {unit}")
        }
    };
    let now = shown.map(|v| format!(", now {}", with_unit(v))).unwrap_or_default();
    let raise = r.re_scaled < 0.0;
    let limit = match (shown, control) {
        (Some(v), Some(p)) => {
            let n = p.num();
            if raise && v >= n.max {
                Some(("maximum", n.max))
            } else if !raise && v <= n.min {
                Some(("minimum", n.min))
            } else {
                None
            }
        }
        _ => None,
    };
    let direction = if kind == KnobKind::Switch {
        format!("{label}: switch, not continuous (on 1, off 0{now}): no gradient step")
    } else if r.re_scaled == 0.0 {
        format!("{label}: does not move this mode")
    } else if let Some((end, at)) = limit {
        format!(
            "{label}: at its {end} ({}): {} it would damp this mode",
            with_unit(at),
            if raise { "raising" } else { "lowering" }
        )
    } else {
        format!("{} {label}{now}: damps this mode", if raise { "raise" } else { "lower" })
    };
    json!({
        "param": r.param,
        "label": label,
        "unit": unit,
        "kind": kind,
        "continuous": kind.is_continuous(),
        "value": shown,
        "re_scaled": r.re_scaled,
        "at_limit": limit.map(|(end, _)| end),
        "direction": direction,
    })
}

/// The leaders of each mode of `lambdas` (1/s): by device on a network,
/// by state for a single device, the largest first (the modal analysis's
/// participation factors, summing to 1); empty where it cannot be read.
fn leaders(lambdas: &[[f64; 2]], network: Option<&NetworkSpec>, single: Option<&Scenario>) -> Vec<Vec<(String, f64)>> {
    let at = |l: &[f64; 2]| num_complex::Complex64::new(l[0], l[1]);
    let top = |v: Vec<(String, f64)>| v.into_iter().take(LEADERS).collect::<Vec<_>>();
    let read: Option<Vec<Vec<(String, f64)>>> = match (network, single) {
        (Some(spec), _) => linearise_network(spec)
            .ok()
            .map(|lin| lambdas.iter().map(|l| top(mode(&lin, at(l)).participation_by_device)).collect()),
        (None, Some(sc)) => Params::from_scenario(sc)
            .ok()
            .and_then(|p| linearise(&p).ok())
            .map(|lin| lambdas.iter().map(|l| top(mode(&lin, at(l)).participation)).collect()),
        (None, None) => None,
    };
    read.unwrap_or_else(|| vec![vec![]; lambdas.len()])
}

/// How many leaders of a mode the output names.
const LEADERS: usize = 4;

fn mode_json(m: &ModeSensitivity, network: Option<&NetworkSpec>, single: Option<&CtrlSpec>) -> Value {
    let mut sens = json!(m.sensitivities);
    for (v, s) in sens.as_array_mut().into_iter().flatten().zip(&m.sensitivities) {
        if let Value::Object(o) = v {
            o.insert("continuous".into(), json!(!is_switch(&s.param)));
        }
    }
    let ranking: Vec<Value> = m.ranked().iter().map(|r| ranked_json(r, m, network, single)).collect();
    json!({
        "lambda": m.lambda,
        "f_hz": m.f_hz,
        "damping": m.damping,
        "condition": m.condition,
        "sensitivities": sens,
        "ranking": ranking,
        "skipped": m.skipped,
    })
}

/// `hvc sensitivity`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "sensitivity",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "d lambda/dp and p d lambda/dp of the K least-damped modes to the design knobs (gains, filter, set-points; --only or --all for the grid, ratings and switches), ranked by |Re| with the direction that damps the mode in the page control's label and unit.",
    options: &[
        PRESET,
        MODE,
        Opt::value("top", "K", "the number of least-damped modes (1..=1000, default 3)"),
        Opt::value(
            "only",
            "GROUPS",
            "only these groups of parameters, comma-separated: ctrl (gains, delay, the vff/dec switches), filter, op (set-points), grid (lines, buses, grid.V), rating (S, S_ref, base); without it (or --all) the design knobs: ctrl without the switches, filter and op",
        ),
        Opt::switch("all", "every parameter: the design knobs, the grid, the ratings and the on/off switches"),
        JSON,
        TEXT,
    ],
    example: "hvc sensitivity --preset paper-demo --mode GFL --top 3",
};

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let k = top(&args)?;
    let scope = scope(&args)?;
    let (spec, sc, mut modes) = match load_network(&args, false)? {
        Some(spec) => {
            let modes = least_damped_sensitivities(&spec, k)?;
            (Some(spec), None, modes)
        }
        None => {
            let sc = load_scenario(&args)?;
            let modes = scenario_least_damped_sensitivities(&sc, k)?;
            (None, Some(sc), modes)
        }
    };
    let mode = sc.as_ref().map(|s| s.mode);
    let mut unused: Vec<String> = vec![];
    for m in &mut modes {
        m.sensitivities.retain(|s| scope.keeps(&s.param));
        m.skipped.retain(|s| scope.keeps(&s.param));
        for s in m.sensitivities.iter().map(|s| &s.param).chain(m.skipped.iter().map(|s| &s.param)) {
            if !used(s, spec.as_ref(), mode) && !unused.contains(s) {
                unused.push(s.clone());
            }
        }
        m.sensitivities.retain(|s| !unused.contains(&s.param));
        m.skipped.retain(|s| !unused.contains(&s.param));
    }
    let ctrl = sc.as_ref().map(|s| &s.ctrl);
    let lambdas: Vec<[f64; 2]> = modes.iter().map(|m| m.lambda).collect();
    let led = leaders(&lambdas, spec.as_ref(), sc.as_ref());
    let key = if spec.is_some() { "participation_by_device" } else { "participation" };
    let modes_json: Vec<Value> = modes
        .iter()
        .zip(led)
        .map(|(m, led)| {
            let mut v = mode_json(m, spec.as_ref(), ctrl);
            v[key] = json!(led);
            v
        })
        .collect();
    Ok(json!({
        "network": spec.is_some(),
        "groups": scope.groups(),
        "design_knobs_only": scope == Scope::Design,
        "design_knobs_why": "by default only what a designer turns: controller gains and delay, the filter, the set-points; --only GROUPS or --all add the grid, the ratings and the on/off switches",
        "hidden_unused": unused,
        "hidden_unused_why": "parameters of parts the device's mode does not have (PLL gains on a droop device, the voltage loop on a current-controlled axis, ...): they cannot move its modes",
        "switches": SWITCH_KEYS,
        "switches_why": "on/off features (1 on, 0 off), marked \"continuous\": false: their derivative is that of a fractional feature, not of a small realisable change",
        "method": METHOD,
        "modes_chosen": "the K least-damped modes: one per conjugate pair (Im >= 0), damping ratio -Re/|lambda| ascending, ties by Re descending",
        "frequency_frame": "dq: f_hz is the damped frequency |Im lambda|/2pi in the rotating dq frame",
        "modes": modes_json,
    }))
}
