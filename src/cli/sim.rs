//! `hvc sim`: a nonlinear time-domain run through the scenario's grid step
//! (or a P, Q or V reference step; on a network a step of any parameter
//! path or a line trip), the dominant oscillation of P after it, the linear
//! prediction, and the waveforms as CSV on request. One path for the single
//! device and networks: the options are set up per kind of input, the run
//! and its report are the one generic [`SimRun`] and [`SimReport`], and
//! `SimOutput` says how each kind of system is written.

use super::help::{CommandHelp, Opt, JSON, MODE, PRESET, TEXT};
use super::{load_scenario, parse_number, Args, CliError};
use crate::analysis::oscillation::OscillationReport;
use crate::analysis::timedomain::{
    analyse, buses_outside_band, pencil_fft_disagreement, simulate, Disturbance, LinearPrediction, SimError, SimInput,
    SimOptions, SimReport, SimRun, Simulated, BUS_VOLTAGE_BAND, FREQUENCY_DISAGREEMENT,
};
use crate::csv::samples_to_csv;
use crate::model::error::{ModelError, NetworkProblem};
use crate::model::network::path::network_path;
use crate::model::network::{NetworkSpec, NetworkSystem};
use crate::model::system::InverterSystem;
use crate::model::Params;
use crate::page::network::catalogue::device_kind_name;
use crate::plot::lines::LineSeries;
use crate::plot::palette::{device_color, mode_color};
use crate::plot::waveforms::{waveforms_svg, TraceScale, Waveforms};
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
        Opt::value("svg", "OUT", "write the plot of P over time (every device, the page's waveform plot) as SVG to OUT"),
        JSON,
        TEXT,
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
            let colour = |name: &str| (name.to_string(), device_colour(&spec, name));
            let mut out = answer(&spec, &opts, &args, json!({"network": true}), &colour)?;
            name_network_bases(&spec, &opts.disturbance, &mut out);
            if let (Some(why), Some(slot)) = (islanded_by_trip(&spec, &opts), out.pointer_mut("/report/after_error")) {
                if let Some(e) = slot.as_str() {
                    *slot = json!(format!("{e}: {why}"));
                }
            }
            Ok(out)
        }
        None => {
            let (mode, params, opts) = single_setup(&args)?;
            let colour = |_: &str| (mode.clone(), mode_color(&mode));
            let bases = json!({
                "system_S_VA": params.base.sbase,
                "operating_point": "pu of the device's rating, which is the system base Sbase (a single device)",
            });
            answer(&params, &opts, &args, json!({"mode": mode, "bases": bases}), &colour)
        }
    }
}

/// The network's operating points before and after the step written as
/// `hvc eig` writes its one ([`super::bases`]): each number's base, each
/// line's power at both ends and its loss, a scaled design stated; the
/// point after the step against the network after it (the new parameter
/// value, the tripped line out of service).
fn name_network_bases(spec: &NetworkSpec, d: &Disturbance, out: &mut Value) {
    let after = match d {
        Disturbance::Param { path, to } => spec.with_param(path, *to).ok(),
        Disturbance::Trip { line } => {
            let mut s = spec.clone();
            s.lines.iter_mut().filter(|l| &l.name == line).for_each(|l| l.in_service = false);
            Some(s)
        }
        _ => Some(spec.clone()),
    };
    for (key, spec) in [("before", Some(spec)), ("after", after.as_ref())] {
        let (Some(slot), Some(spec)) = (out.pointer_mut(&format!("/report/{key}")), spec) else { continue };
        if !slot.is_null() {
            *slot = super::bases::with_bases(spec, slot.take());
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

/// A device's label and colour in the plot, by the device's name.
type Colour<'a> = &'a dyn Fn(&str) -> (String, (u8, u8, u8));

/// A network device's colour as the page draws it: its kind's colour,
/// shaded by how many devices of that kind come before it.
fn device_colour(spec: &NetworkSpec, name: &str) -> (u8, u8, u8) {
    let Some(k) = spec.devices.iter().position(|d| d.name == name) else { return crate::plot::palette::NETWORK };
    let kind = device_kind_name(&spec.devices[k]);
    device_color(&kind, spec.devices[..k].iter().filter(|d| device_kind_name(d) == kind).count())
}

/// The one run of any input, read and written: the CSV on `--csv`, the
/// plot on `--svg` (each device's trace labelled and coloured by
/// `colour`), the JSON of its system with `head`'s keys.
fn answer<I: SimInput>(
    input: &I,
    opts: &SimOptions,
    args: &Args,
    head: Value,
    colour: Colour<'_>,
) -> Result<Value, CliError>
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
    let svg = args.get("svg");
    if let Some(path) = svg {
        write_svg(path, &p_waveforms(&run, colour))?;
    }
    let mut out = I::System::json(&run, &rep, opts, csv);
    if let (Value::Object(o), Value::Object(h)) = (&mut out, head) {
        o.extend(h);
        o.insert("svg".into(), json!(svg));
    }
    Ok(out)
}

/// Each device's P over the run, as the page's waveform plot draws it
/// (the whole run, one common axis).
fn p_waveforms<S: Simulated>(run: &SimRun<S>, colour: Colour<'_>) -> Waveforms {
    let traces = run
        .devices
        .iter()
        .enumerate()
        .map(|(k, name)| {
            let (label, color) = colour(name);
            let label = match &run.diverged {
                Some(d) => format!("{label} (diverged at {:.3} s)", d.t),
                None => label,
            };
            let points = run.samples.iter().map(|s| (S::sample_time(s), S::sample_p(s, k))).collect();
            LineSeries { label, color, points, dashed: false }
        })
        .collect();
    Waveforms { y_label: "P  (pu)".into(), traces, window: None, scale: TraceScale::Common, pixel_ratio: 1.0 }
}

/// Writes the waveform plot `w` to `path` as SVG (1000 x 500).
fn write_svg(path: &str, w: &Waveforms) -> Result<(), CliError> {
    let svg = waveforms_svg(w, 1000, 500).map_err(|e| CliError(format!("cannot draw {path}: {e}")))?;
    std::fs::write(path, svg).map_err(|e| CliError(format!("cannot write {path}: {e}")))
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
        let diverged = rep.diverged.is_some();
        // A diverged trace is a runaway, not a ringing mode: a fit of it
        // would be read as a frequency the system does not have.
        let dom = osc.dominant.filter(|_| !diverged);
        let mut warnings = oscillation_warnings("P", osc, diverged);
        for (when, op) in [("before", Some(&rep.before)), ("after", rep.after.as_ref())] {
            if let Some(op) = op {
                if let Some(w) = voltage_warning(when, "the PCC", op.v_pcc) {
                    warnings.push(w);
                }
            }
        }
        json!({
            "disturbance": single_disturbance_json(&rep.disturbance),
            "t_step": opts.t_step,
            "T": opts.t_end,
            "dominant": dom.map(|d| json!({
                "freq_hz": d.freq_hz, "f_dq_hz": d.freq_hz, "sigma": d.sigma, "grows": d.grows, "damping": d.damping,
                "amplitude_pu": d.amplitude, "energy_share": d.energy_share,
            })),
            "fft_peak_hz": osc.fft_peak_hz.filter(|_| !diverged),
            "fft_peak_f_dq_hz": osc.fft_peak_hz.filter(|_| !diverged),
            "oscillation_fit": fit_status(diverged, osc.below_noise),
            "frequency_frame": FREQUENCY_FRAME,
            "diverged": diverged,
            "diverged_at": rep.diverged.as_ref().map(|d| d.t),
            "reason": rep.diverged.as_ref().map(|d| d.reason.to_string()),
            "divergence": rep.diverged,
            "linear_prediction": rep.linear.map(linear_json),
            "operating_point_before": rep.before,
            "operating_point_after": rep.after,
            "operating_point_after_error": rep.after_error,
            "oscillation_window_s": osc.window,
            "fitted_modes": if diverged { vec![] } else { osc.modes.iter().take(8).collect::<Vec<_>>() },
            "samples": run.samples.len(),
            "dt_out": opts.dt_out,
            "tol": opts.tol,
            "integrator": run.stats,
            "csv": csv,
            "warnings": warnings,
            "units": {"freq_hz": "Hz (dq frame)", "f_dq_hz": "Hz (dq frame)", "sigma": "1/s", "amplitude_pu": "pu of Sbase (P)", "t": "s"},
        })
    }
}

/// What every frequency in `hvc sim`'s answer is measured in.
pub const FREQUENCY_FRAME: &str =
    "dq: every Hz is the frequency in the rotating dq frame (a dq oscillation at f shows in the abc phase quantities at f0 - f and f0 + f)";

/// Whether the oscillation was fitted: withheld on a diverged trace, and
/// nothing to fit where every trace stays within numerical noise of its
/// steady value (`quiet`: an undisturbed run).
fn fit_status(diverged: bool, quiet: bool) -> String {
    if diverged {
        "withheld: the run diverged, and a runaway trace has no ringing mode to fit".into()
    } else if quiet {
        format!(
            "no oscillation above numerical noise (P never leaves its steady value by more than {:e} of its scale)",
            crate::analysis::oscillation::NOISE_REL
        )
    } else {
        "fitted (matrix pencil, FFT peak as a check)".into()
    }
}

/// The linear prediction with its rightmost oscillatory mode written
/// beside the rightmost eigenvalue (which may be a real pole), its
/// frequency labelled dq-frame.
fn linear_json(l: LinearPrediction) -> Value {
    let mut v = json!(l);
    if let Value::Object(o) = &mut v {
        o.insert("rightmost_oscillatory".into(), json!(l.least_damped_oscillatory));
        o.insert("rightmost_oscillatory_f_dq_hz".into(), json!(l.freq_hz));
        o.insert("rightmost_is_real".into(), json!(l.rightmost[1].abs() < 1e-9));
    }
    v
}

/// The warnings on one oscillation reading (of `what`): the pencil and the
/// FFT disagreeing on its frequency. None on a diverged trace (no fit).
fn oscillation_warnings(what: &str, osc: &OscillationReport, diverged: bool) -> Vec<String> {
    if diverged {
        return vec![];
    }
    pencil_fft_disagreement(osc)
        .map(|[p, f]| {
            format!(
                "{what}: the matrix pencil's dominant frequency {p:.3} Hz and the FFT peak {f:.3} Hz (dq frame) differ by more than {:.0} %: the oscillation is not one clean mode; read the fitted modes and the linear prediction",
                100.0 * FREQUENCY_DISAGREEMENT
            )
        })
        .into_iter()
        .collect()
}

/// A warning when a voltage magnitude `v` (pu) at `place` lies outside
/// [`BUS_VOLTAGE_BAND`] at the operating point `when` the step.
fn voltage_warning(when: &str, place: &str, v: f64) -> Option<String> {
    let [lo, hi] = BUS_VOLTAGE_BAND;
    (!(v >= lo && v <= hi))
        .then(|| format!("{place}: |V| = {v:.3} pu at the operating point {when} the step, outside {lo}-{hi} pu"))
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
        let diverged = rep.diverged.is_some();
        let mut warnings = vec![];
        for d in &rep.oscillations {
            warnings.extend(oscillation_warnings(&format!("{}.P", d.device), &d.oscillation, diverged));
        }
        for (when, op) in [("before", Some(&rep.before)), ("after", rep.after.as_ref())] {
            for (bus, v) in op.map(buses_outside_band).unwrap_or_default() {
                warnings.extend(voltage_warning(when, &format!("bus {bus}"), v));
            }
        }
        let mut report = json!(rep);
        if let Value::Object(o) = &mut report {
            o.remove("linear");
            o.insert("linear_rightmost".into(), json!(rep.linear.map(|l| l.rightmost)));
            o.insert("linear_rightmost_oscillatory".into(), json!(rep.linear.and_then(|l| l.least_damped_oscillatory)));
            o.insert("linear_rightmost_oscillatory_f_dq_hz".into(), json!(rep.linear.and_then(|l| l.freq_hz)));
            o.insert("linear_stable".into(), json!(rep.linear.map(|l| l.stable)));
            let quiet = rep.oscillations.iter().all(|d| d.oscillation.below_noise);
            o.insert("oscillation_fit".into(), json!(fit_status(diverged, quiet)));
            o.insert("frequency_frame".into(), json!(FREQUENCY_FRAME));
        }
        if let Some(Value::Array(oscs)) = report.get_mut("oscillations") {
            oscs.iter_mut().filter_map(|d| d.get_mut("oscillation")).for_each(|o| label_oscillation(o, diverged));
        }
        let diverged_text = run.diverged.as_ref().map(|d| d.to_string());
        json!({"options": opts, "report": report, "diverged_text": diverged_text,
               "samples": run.samples.len(), "t_last": run.t_last, "warnings": warnings})
    }
}

/// One device's serialised oscillation reading, its Hz labelled dq-frame
/// (`f_dq_hz` beside `freq_hz`, `fft_peak_f_dq_hz` beside `fft_peak_hz`),
/// and the fit withheld (no dominant mode, no FFT peak, no modes) on a
/// diverged trace.
fn label_oscillation(o: &mut Value, diverged: bool) {
    let Value::Object(m) = o else { return };
    if diverged {
        m.insert("dominant".into(), Value::Null);
        m.insert("fft_peak_hz".into(), Value::Null);
        m.insert("modes".into(), json!([]));
    }
    let fft = m.get("fft_peak_hz").cloned().unwrap_or(Value::Null);
    m.insert("fft_peak_f_dq_hz".into(), fft);
    if let Some(Value::Object(d)) = m.get_mut("dominant") {
        let f = d.get("freq_hz").cloned().unwrap_or(Value::Null);
        d.insert("f_dq_hz".into(), f);
    }
    if let Some(Value::Array(modes)) = m.get_mut("modes") {
        for md in modes.iter_mut() {
            if let Value::Object(md) = md {
                let f = md.get("freq_hz").cloned().unwrap_or(Value::Null);
                md.insert("f_dq_hz".into(), f);
            }
        }
    }
}
