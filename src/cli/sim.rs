//! `hvc sim`: a nonlinear time-domain run through the scenario's grid step
//! (or a P, Q or V reference step; on a network a step of any parameter
//! path or a line trip), the dominant oscillation of P after it, the linear
//! prediction, and the waveforms as CSV on request. One path for the single
//! device and networks: the options are set up per kind of input, the run
//! and its report are the one generic [`SimRun`] and [`SimReport`], and
//! [`SimOutput`] says how each kind of system is written.

use super::help::{CommandHelp, Opt, MODE, PRESET};
use super::{load_scenario, parse_number, Args, CliError};
use crate::analysis::timedomain::{
    analyse, simulate, Disturbance, SimError, SimInput, SimOptions, SimReport, SimRun, Simulated,
};
use crate::csv::samples_to_csv;
use crate::model::error::{ModelError, NetworkProblem};
use crate::model::network::path::network_path;
use crate::model::network::{NetworkSpec, NetworkSystem};
use crate::model::system::InverterSystem;
use crate::model::Params;
use serde_json::{json, Value};

impl From<SimError> for CliError {
    fn from(e: SimError) -> Self {
        CliError(e.to_string())
    }
}

/// `hvc sim`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "sim",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "A nonlinear time-domain run through one step (the file's step, a grid step, a P, Q or V reference step, a step of any parameter path or a line trip), the dominant oscillation of P after it (dq-frame Hz), divergence, and the linear prediction. The step defaults to t = 1 s and must come before the end of the run.",
    options: &[
        PRESET,
        MODE,
        Opt::value("zg", "ZG", "single device: the grid impedance before the step, pu"),
        Opt::value("zg-to", "ZG", "single device: the grid impedance after the step, pu"),
        Opt::value("power-step", "DP", "single device: a step of the P reference, pu of Sbase"),
        Opt::value("reactive-step", "DQ", "single device: a step of the Q reference, pu"),
        Opt::value("voltage-step", "DV", "single device: a step of the V reference, pu"),
        Opt::value("param", "PATH", "a step of a parameter path (a network, or a single-device file as its one-device network)"),
        Opt::value("to", "V", "--param: the value after the step, in the path's unit"),
        Opt::value("trip", "LINE", "switch line LINE out at the step"),
        Opt::value("t-step", "S", "the step time, s (default: the file's step, else 1 s)"),
        Opt::value("T", "S", "the end of the run, s"),
        Opt::value("dt", "S", "the output sample interval, s"),
        Opt::value("tol", "X", "the integrator's relative tolerance"),
        Opt::value("csv", "OUT", "write the waveforms as CSV to OUT"),
    ],
    example: "hvc sim --preset net-feeder --param devices.gfm.S --to 700 --t-step 1 --T 3",
};

/// Runs `hvc sim` (see the module docs); JSON for stdout.
pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let network_only = args.get("param").is_some() || args.get("trip").is_some();
    match super::input::load_network(&args, network_only)? {
        Some(spec) => {
            let (spec, opts) = network_setup(spec, &args)?;
            let mut out = answer(&spec, &opts, &args, json!({"network": true}))?;
            if let (Some(why), Some(slot)) = (islanded_by_trip(&spec, &opts), out.pointer_mut("/report/after_error")) {
                if let Some(e) = slot.as_str() {
                    *slot = json!(format!("{e}: {why}"));
                }
            }
            Ok(out)
        }
        None => {
            let (mode, params, opts) = single_setup(&args)?;
            answer(&params, &opts, &args, json!({"mode": mode}))
        }
    }
}

/// A number flag, if given.
fn num(args: &Args, name: &str) -> Result<Option<f64>, CliError> {
    args.get(name).map(|v| parse_number(&format!("--{name}"), v)).transpose()
}

/// The single device's parameters and run: the scenario's grid step (with
/// `--zg`, `--zg-to`, `--t-step`, `--T`), or one reference step; and its
/// mode's name.
fn single_setup(args: &Args) -> Result<(String, Params, SimOptions), CliError> {
    let mut sc = load_scenario(args)?;
    if let Some(z) = num(args, "zg")? {
        sc.zg = z;
        sc.lg = None;
    }
    if let Some(z) = num(args, "zg-to")? {
        sc.step.zg_to = z;
    }
    if let Some(t) = num(args, "t-step")? {
        sc.step.t = t;
    }
    if let Some(t) = num(args, "T")? {
        sc.sim.t = t;
    }
    let params = Params::from_scenario(&sc)?;
    let mut opts = SimOptions::from_scenario(&sc);
    grid_and_tolerance(args, &mut opts)?;
    let steps = [
        ("power-step", num(args, "power-step")?.map(|dp_pu| Disturbance::PowerStep { dp_pu })),
        ("reactive-step", num(args, "reactive-step")?.map(|dq_pu| Disturbance::ReactiveStep { dq_pu })),
        ("voltage-step", num(args, "voltage-step")?.map(|dv_pu| Disturbance::VoltageStep { dv_pu })),
    ];
    let given: Vec<_> = steps.iter().filter(|(_, d)| d.is_some()).collect();
    if given.len() > 1 {
        return Err(CliError("give at most one of --power-step, --reactive-step, --voltage-step".into()));
    }
    if let Some((_, Some(d))) = given.first() {
        if args.has("zg-to") {
            return Err(CliError("--zg-to is the grid step; it cannot be combined with a reference step".into()));
        }
        opts.disturbance = d.clone();
    }
    Ok((sc.mode.to_string(), params, opts))
}

/// A network's spec and run: the scenario's step, or `--param PATH --to V`
/// or `--trip LINE`, at `--t-step`, for `--T`.
fn network_setup(mut spec: NetworkSpec, args: &Args) -> Result<(NetworkSpec, SimOptions), CliError> {
    for f in ["zg", "zg-to", "power-step", "reactive-step", "voltage-step"] {
        if args.get(f).is_some() {
            return Err(CliError(format!(
                "--{f} applies to single-device runs; use --param PATH --to V or --trip LINE"
            )));
        }
    }
    if let Some(t) = num(args, "T")? {
        spec.sim.t = t;
    }
    let mut opts = SimOptions::from_spec(&spec);
    let given = match (args.get("param"), num(args, "to")?, args.get("trip")) {
        (Some(p), Some(to), None) => {
            spec.get_param(p)?;
            opts.disturbance = Disturbance::Param { path: network_path(p), to };
            true
        }
        (None, None, Some(l)) => {
            if spec.line(l).is_none() {
                let lines: Vec<&str> = spec.lines.iter().map(|l| l.name.as_str()).collect();
                let e = ModelError::network("--trip", NetworkProblem::UnknownLine { line: l.into() });
                return Err(CliError(format!("{e} (lines: {})", lines.join(", "))));
            }
            opts.disturbance = Disturbance::Trip { line: l.into() };
            true
        }
        (None, None, None) => false,
        _ => return Err(CliError("give --param PATH --to V, or --trip LINE (not both)".into())),
    };
    // A step given on the command line to a file without a `step` block
    // happens at the presets' time, not at the end of the run (where
    // nothing after it would be simulated).
    if given && spec.step.is_none() {
        opts.t_step = DEFAULT_STEP_T;
    }
    if let Some(t) = num(args, "t-step")? {
        opts.t_step = t;
    }
    grid_and_tolerance(args, &mut opts)?;
    Ok((spec, opts))
}

/// The step time of a command-line step on a file without a `step` block,
/// s (the presets' step time).
pub const DEFAULT_STEP_T: f64 = 1.0;

/// Refuses a disturbance at or after the end of the run: nothing after it
/// would be simulated.
fn step_before_end(opts: &SimOptions) -> Result<(), CliError> {
    if !matches!(opts.disturbance, Disturbance::None) && !(opts.t_step < opts.t_end) {
        return Err(CliError(format!(
            "the step at t = {} s is at or after the end of the run (T = {} s): nothing after it would be simulated; give --t-step below T or a longer --T",
            opts.t_step, opts.t_end
        )));
    }
    Ok(())
}

/// Why a trip leaves no equilibrium to linearise about, when it islands
/// part of the network: the buses cut off, their devices, and that their
/// angle is undetermined (nothing ties it to the grid).
fn islanded_by_trip(spec: &NetworkSpec, opts: &SimOptions) -> Option<String> {
    let Disturbance::Trip { line } = &opts.disturbance else { return None };
    let mut after = spec.clone();
    after.lines.iter_mut().filter(|l| &l.name == line).for_each(|l| l.in_service = false);
    let Err(ModelError::Network { problem: NetworkProblem::Island { buses, .. }, .. }) = after.validate_network()
    else {
        return None;
    };
    let devices: Vec<String> = spec
        .devices
        .iter()
        .filter(|d| d.in_service && buses.contains(&d.bus))
        .map(|d| format!("{} ({})", d.name, d.mode))
        .collect();
    let what = if devices.is_empty() { format!("bus {}", buses.join(", ")) } else { devices.join(", ") };
    Some(format!(
        "tripping {line} islands {what}: its angle is undetermined (nothing ties it to the grid), so the network after the trip has no equilibrium to linearise"
    ))
}

/// `--dt` and `--tol`.
fn grid_and_tolerance(args: &Args, opts: &mut SimOptions) -> Result<(), CliError> {
    if let Some(dt) = num(args, "dt")? {
        opts.dt_out = dt;
    }
    if let Some(tol) = num(args, "tol")? {
        opts.tol = tol;
    }
    Ok(())
}

/// The one run of any input, read and written: the CSV on `--csv`, the
/// JSON of its system with `head`'s keys.
fn answer<I: SimInput>(input: &I, opts: &SimOptions, args: &Args, head: Value) -> Result<Value, CliError>
where
    I::System: SimOutput,
{
    step_before_end(opts)?;
    let run = simulate(input, opts)?;
    let rep = analyse(&run, opts);
    let csv = args.get("csv");
    if let Some(path) = csv {
        std::fs::write(path, I::System::csv(&run)).map_err(|e| CliError(format!("cannot write {path}: {e}")))?;
    }
    let mut out = I::System::json(&run, &rep, opts, csv);
    if let (Value::Object(o), Value::Object(h)) = (&mut out, head) {
        o.extend(h);
    }
    Ok(out)
}

/// How `hvc sim` writes the run of each kind of system.
trait SimOutput: Simulated {
    /// The waveforms as CSV.
    fn csv(run: &SimRun<Self>) -> String;
    /// The JSON answer (`csv`: where the waveforms went).
    fn json(run: &SimRun<Self>, rep: &SimReport<Self>, opts: &SimOptions, csv: Option<&str>) -> Value;
}

/// The single device's disturbance as the CLI has always written it: its
/// grid step as `{"kind": "GridStep", "zg_to": Zg}`.
fn single_disturbance_json(d: &Disturbance) -> Value {
    match d.grid_step_to() {
        Some(zg_to) => json!({"kind": "GridStep", "zg_to": zg_to}),
        None => json!(d),
    }
}

impl SimOutput for InverterSystem {
    fn csv(run: &SimRun<Self>) -> String {
        samples_to_csv(&run.samples)
    }

    fn json(run: &SimRun<Self>, rep: &SimReport<Self>, opts: &SimOptions, csv: Option<&str>) -> Value {
        let osc = rep.oscillation();
        let dom = osc.dominant;
        json!({
            "disturbance": single_disturbance_json(&rep.disturbance),
            "t_step": opts.t_step,
            "T": opts.t_end,
            "dominant": dom.map(|d| json!({
                "freq_hz": d.freq_hz, "sigma": d.sigma, "grows": d.grows, "damping": d.damping,
                "amplitude_pu": d.amplitude, "energy_share": d.energy_share,
            })),
            "fft_peak_hz": osc.fft_peak_hz,
            "diverged": rep.diverged.is_some(),
            "diverged_at": rep.diverged.as_ref().map(|d| d.t),
            "reason": rep.diverged.as_ref().map(|d| d.reason.to_string()),
            "divergence": rep.diverged,
            "linear_prediction": rep.linear,
            "operating_point_before": rep.before,
            "operating_point_after": rep.after,
            "operating_point_after_error": rep.after_error,
            "oscillation_window_s": osc.window,
            "fitted_modes": osc.modes.iter().take(8).collect::<Vec<_>>(),
            "samples": run.samples.len(),
            "dt_out": opts.dt_out,
            "tol": opts.tol,
            "integrator": run.stats,
            "csv": csv,
            "units": {"freq_hz": "Hz (dq frame)", "sigma": "1/s", "amplitude_pu": "pu of Sbase (P)", "t": "s"},
        })
    }
}

impl SimOutput for NetworkSystem {
    /// Per device P, Q, |v| and omega.
    fn csv(run: &SimRun<Self>) -> String {
        let mut s = String::from("t_s");
        for d in &run.devices {
            s.push_str(&format!(",{d}.P_pu,{d}.Q_pu,{d}.V_pu,{d}.w_rad_s"));
        }
        s.push('\n');
        for x in &run.samples {
            s.push_str(&format!("{:.9e}", x.t));
            for d in &x.devices {
                s.push_str(&format!(",{:.9e},{:.9e},{:.9e},{:.9e}", d.p, d.q, d.v, d.w));
            }
            s.push('\n');
        }
        s
    }

    /// The options and the report, the report's linear prediction as its
    /// rightmost eigenvalue and verdict (`linear_rightmost`,
    /// `linear_stable`), as the network answer has always been written.
    fn json(run: &SimRun<Self>, rep: &SimReport<Self>, opts: &SimOptions, _csv: Option<&str>) -> Value {
        let mut report = json!(rep);
        if let Value::Object(o) = &mut report {
            o.remove("linear");
            o.insert("linear_rightmost".into(), json!(rep.linear.map(|l| l.rightmost)));
            o.insert("linear_stable".into(), json!(rep.linear.map(|l| l.stable)));
        }
        let diverged_text = run.diverged.as_ref().map(|d| d.to_string());
        json!({"options": opts, "report": report, "diverged_text": diverged_text,
               "samples": run.samples.len(), "t_last": run.t_last})
    }
}
