//! `hvc map`: a stability map over two parameter paths,
//! `--x PATH:A:B:N --y PATH:A:B:N`, of any scenario (a single-device one is
//! mapped as its one-device network; `Zg`, `ctrl.kpv` are paths). Each
//! cell carries, beside max Re and min damping, the frequency of the mode
//! that decides it and the device and state that lead the rightmost mode
//! (the mode at a map's edge need not be the one ranked first elsewhere).

use super::help::{CommandHelp, Opt, JSON, MODE, PRESET, TEXT};
use super::input::load_network;
use super::range::{path_range, Points};
use super::{Args, CliError};
use crate::analysis::map::{stability_map_leading, MapAxis, StabilityMap};
use crate::analysis::sweep::grid;
use crate::model::network::path::network_path;
use crate::model::network::NetworkSpec;
use crate::plot::stability_map::{stability_map_svg, ColourBy, MapCell, StabilityMapPlot};
use serde_json::{json, Value};

/// `PATH:A:B:N` with 2 <= N <= 1000 (or, where `args` is given, `PATH`
/// with `--from A --to B --n N`: the one range parser, [`path_range`]),
/// the path checked against `spec` as the user gave it.
fn axis(what: &str, s: &str, args: Option<&Args>, spec: &NetworkSpec) -> Result<MapAxis, CliError> {
    let (path, r) = path_range(what, s, args, Points { default: None, max: 1000 })?;
    spec.get_param(&path)?;
    Ok(MapAxis { path: network_path(&path), values: grid(r.from, r.to, r.n) })
}

/// The scenario (as a network) and two different, existing parameter axes
/// given by the flags `names`.
fn scenario_and_axes(
    argv: &[String],
    help: &CommandHelp,
    names: [&str; 2],
) -> Result<(NetworkSpec, MapAxis, MapAxis), CliError> {
    let command = help.name;
    let args = Args::parse_for(argv, help)?;
    let spec = load_network(&args, true)?.expect("forced");
    let mut axes = Vec::with_capacity(2);
    for name in names {
        let flag = format!("--{name}");
        let text = args.get(name).ok_or_else(|| CliError(format!("{command} needs {flag} PATH:FROM:TO:N")))?;
        // The scanned parameter of `robust` also takes --from/--to/--n.
        let a = axis(&flag, text, (name == "param").then_some(&args), &spec)?;
        axes.push(a);
    }
    let (b, a) = (axes.pop().expect("two axes"), axes.pop().expect("two axes"));
    if a.path == b.path {
        return Err(CliError(format!("--{} and --{} must be two different parameters", names[0], names[1])));
    }
    Ok((spec, a, b))
}

/// `hvc map`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "map",
    synopsis: "[FILE | --preset NAME] --x PATH:A:B:N --y PATH:A:B:N [options]",
    summary: "A stability map over two parameter paths: per cell max Re (1/s) and min damping, the frequency (Hz, dq frame) of the mode deciding each, the device and state leading the rightmost mode, and feasibility.",
    options: &[
        PRESET,
        MODE,
        Opt::value("x", "PATH:A:B:N", "the x axis: a parameter path from A to B in N points (2..=1000)"),
        Opt::value("y", "PATH:A:B:N", "the y axis"),
        Opt::value(
            "svg",
            "OUT",
            "write the map (the page's stability map: max Re, the boundary, the file's point) as SVG to OUT",
        ),
        JSON,
        TEXT,
    ],
    example: "hvc map --preset paper-demo --mode GFL --x Zg:0.2:0.9:100 --y ctrl.kp_pll:0.1:1.0:100",
};

/// `--svg OUT`: the map as the page draws it, coloured by max Re, with the
/// file's own values of the two parameters marked.
fn write_map_svg(path: &str, spec: &NetworkSpec, m: &StabilityMap) -> Result<(), CliError> {
    let cells = m
        .max_re
        .iter()
        .zip(&m.min_damping)
        .map(|(re, z)| {
            re.iter()
                .zip(z)
                .map(|(re, z)| match (re, z) {
                    (Some(max_re), Some(min_damping)) => MapCell::Value { max_re: *max_re, min_damping: *min_damping },
                    _ => MapCell::Infeasible,
                })
                .collect()
        })
        .collect();
    let plot = StabilityMapPlot {
        title: format!("max Re (1/s) over {} and {}", m.x.path, m.y.path),
        x_label: m.x.path.clone(),
        y_label: m.y.path.clone(),
        xs: m.x.values.clone(),
        ys: m.y.values.clone(),
        cells,
        colour_by: ColourBy::MaxRe,
        current: spec.get_param(&m.x.path).ok().zip(spec.get_param(&m.y.path).ok()),
        current_legend_only: false,
        previous: vec![],
        pixel_ratio: 1.0,
    };
    let svg = stability_map_svg(&plot, 900, 700).map_err(|e| CliError(format!("cannot draw {path}: {e}")))?;
    std::fs::write(path, svg).map_err(|e| CliError(format!("cannot write {path}: {e}")))
}

/// `hvc robust`'s options.
pub const ROBUST_HELP: CommandHelp = CommandHelp {
    name: "robust",
    synopsis:
        "[FILE | --preset NAME] (--param PATH:A:B:N | --param PATH --from A --to B --n N) --over PATH:C:D:M [options]",
    summary: "The intervals of one parameter that keep the system stable for every value of another.",
    options: &[
        PRESET,
        MODE,
        Opt::value(
            "param",
            "PATH:A:B:N",
            "the parameter whose stable intervals are wanted, scanned in N points (or PATH with --from/--to/--n)",
        ),
        Opt::value("from", "A", "--param PATH: the first value of the scan, in the path's unit"),
        Opt::value("to", "B", "--param PATH: the last value"),
        Opt::value("n", "N", "--param PATH: the number of points (2..=1000)"),
        Opt::value("over", "PATH:C:D:M", "the parameter that must be covered, in M points"),
        JSON,
        TEXT,
    ],
    example: "hvc robust --preset paper-demo --mode GFL --param ctrl.kpi:2:30:29 --over Zg:0.1:0.77:30",
};

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let (spec, x, y) = scenario_and_axes(argv, &HELP, ["x", "y"])?;
    let (m, leading) = stability_map_leading(&spec, x, y);
    let field = |f: fn(&crate::analysis::map::Leading) -> Value| -> Vec<Vec<Value>> {
        leading.iter().map(|row| row.iter().map(|c| c.as_ref().map_or(Value::Null, f)).collect()).collect()
    };
    let svg = Args::parse_for(argv, &HELP)?.get("svg").map(str::to_string);
    if let Some(path) = &svg {
        write_map_svg(path, &spec, &m)?;
    }
    Ok(json!({
        "svg": svg,
        "x_param": m.x.path, "y_param": m.y.path,
        "x": m.x.values, "y": m.y.values,
        "max_re": m.max_re, "min_damping": m.min_damping, "feasible": m.feasible,
        "max_re_hz": m.max_re_hz, "min_damping_hz": m.min_damping_hz,
        "leading_device": field(|l| json!(l.device)),
        "leading_state": field(|l| json!(l.state)),
        "layout": "max_re[iy][ix] at (x[ix], y[iy]); null where infeasible",
        "meaning": "max_re_hz: damped frequency |Im|/2pi (Hz, dq frame) of the rightmost eigenvalue, the mode that decides stability; min_damping_hz: that of the least-damped eigenvalue; leading_device/leading_state: the largest participation in the rightmost mode",
    }))
}

/// What a robust answer means in words: `stable throughout` (one interval
/// covering the whole scan), `stable on part of the scan`, `unstable
/// throughout` (no value of `p` keeps the system stable over all of
/// `over`), or `no operating point on a..b` (no cell of the two ranges has
/// one).
fn robust_verdict(spec: &NetworkSpec, p: &MapAxis, over: &MapAxis, ranges: &[[f64; 2]]) -> String {
    let (a, b) = (p.values[0], p.values[p.values.len() - 1]);
    match ranges {
        [[lo, hi]] if *lo == a && *hi == b => "stable throughout".into(),
        [_, ..] => "stable on part of the scan".into(),
        [] => {
            let feasible = p.values.iter().any(|&vp| {
                spec.with_param(&p.path, vp).is_ok_and(|s| {
                    over.values.iter().any(|&vq| {
                        s.with_param(&over.path, vq)
                            .is_ok_and(|c| crate::analysis::network::modal::network_eigenvalues(&c).is_ok())
                    })
                })
            });
            if feasible {
                "unstable throughout".into()
            } else {
                format!("no operating point on {a}..{b}")
            }
        }
    }
}

/// `hvc robust --param PATH:A:B:N --over PATH:C:D:M`: the intervals of the
/// first parameter over which the system is stable for every value of the
/// second.
pub fn run_robust(argv: &[String]) -> Result<Value, CliError> {
    let (spec, p, over) = scenario_and_axes(argv, &ROBUST_HELP, ["param", "over"])?;
    let (a, b) = (p.values[0], p.values[p.values.len() - 1]);
    let tol = crate::analysis::sweep::relative_tol(a, b).max(1e-12);
    let ranges = crate::analysis::map::robust_range(&spec, &p, &over, tol);
    let verdict = robust_verdict(&spec, &p, &over, &ranges);
    Ok(json!({
        "verdict": verdict,
        "param": p.path, "over": over.path,
        "over_range": [over.values[0], over.values[over.values.len() - 1]], "over_points": over.values.len(),
        "scan": [a, b], "robust_ranges": ranges,
        "meaning": "stable (every eigenvalue in the left half plane) at every value of `over` in its range; an interval at an end of the scan may go on beyond it",
    }))
}
