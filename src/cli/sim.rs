//! `hvc sim`: a nonlinear time-domain run through the scenario's grid step
//! (or a P, Q or V reference step), the dominant oscillation of P after it,
//! the linear prediction, and the waveforms as CSV on request.

use super::{load_scenario, parse_number, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::timedomain::{analyse, simulate, Disturbance, SimError, SimOptions};
use crate::csv::samples_to_csv;
use crate::model::network::path::network_path;
use crate::model::network::NetworkSpec;
use crate::model::Params;
use serde_json::{json, Value};

impl From<SimError> for CliError {
    fn from(e: SimError) -> Self {
        CliError(e.to_string())
    }
}

/// Flags of `hvc sim` besides the scenario ones.
const FLAGS: [&str; 13] = [
    "csv",
    "zg",
    "zg-to",
    "t-step",
    "T",
    "dt",
    "tol",
    "power-step",
    "reactive-step",
    "voltage-step",
    "param",
    "to",
    "trip",
];

/// Runs `hvc sim` (see the module docs); JSON for stdout.
pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let allowed: Vec<&str> = SCENARIO_FLAGS.iter().chain(FLAGS.iter()).copied().collect();
    let args = Args::parse(argv, &allowed, &[])?;
    let network_only = args.get("param").is_some() || args.get("trip").is_some();
    if let Some(spec) = super::input::load_network(&args, network_only)? {
        for f in ["zg", "zg-to", "power-step", "reactive-step", "voltage-step"] {
            if args.get(f).is_some() {
                return Err(CliError(format!(
                    "--{f} applies to single-device runs; use --param PATH --to V or --trip LINE"
                )));
            }
        }
        return network(&spec, &args);
    }
    let mut sc = load_scenario(&args)?;
    let num = |name: &str| -> Result<Option<f64>, CliError> {
        args.get(name).map(|v| parse_number(&format!("--{name}"), v)).transpose()
    };
    if let Some(z) = num("zg")? {
        sc.zg = z;
        sc.lg = None;
    }
    if let Some(z) = num("zg-to")? {
        sc.step.zg_to = z;
    }
    if let Some(t) = num("t-step")? {
        sc.step.t = t;
    }
    if let Some(t) = num("T")? {
        sc.sim.t = t;
    }
    let params = Params::from_scenario(&sc)?;
    let mut opts = SimOptions::from_scenario(&sc);
    if let Some(dt) = num("dt")? {
        opts.dt_out = dt;
    }
    if let Some(tol) = num("tol")? {
        opts.tol = tol;
    }
    let steps = [
        ("power-step", num("power-step")?.map(|dp_pu| Disturbance::PowerStep { dp_pu })),
        ("reactive-step", num("reactive-step")?.map(|dq_pu| Disturbance::ReactiveStep { dq_pu })),
        ("voltage-step", num("voltage-step")?.map(|dv_pu| Disturbance::VoltageStep { dv_pu })),
    ];
    let given: Vec<_> = steps.iter().filter(|(_, d)| d.is_some()).collect();
    if given.len() > 1 {
        return Err(CliError("give at most one of --power-step, --reactive-step, --voltage-step".into()));
    }
    if let Some((_, Some(d))) = given.first() {
        if args.has("zg-to") {
            return Err(CliError("--zg-to is the grid step; it cannot be combined with a reference step".into()));
        }
        opts.disturbance = *d;
    }

    let run = simulate(&params, &opts)?;
    let rep = analyse(&run, &opts);
    if let Some(path) = args.get("csv") {
        std::fs::write(path, samples_to_csv(&run.samples))
            .map_err(|e| CliError(format!("cannot write {path}: {e}")))?;
    }
    let dom = rep.oscillation.dominant;
    Ok(json!({
        "mode": sc.mode.to_string(),
        "disturbance": rep.disturbance,
        "t_step": opts.t_step,
        "T": opts.t_end,
        "dominant": dom.map(|d| json!({
            "freq_hz": d.freq_hz, "sigma": d.sigma, "grows": d.grows, "damping": d.damping,
            "amplitude_pu": d.amplitude, "energy_share": d.energy_share,
        })),
        "fft_peak_hz": rep.oscillation.fft_peak_hz,
        "diverged": rep.diverged.is_some(),
        "diverged_at": rep.diverged.as_ref().map(|d| d.t),
        "reason": rep.diverged.as_ref().map(|d| d.reason.to_string()),
        "divergence": rep.diverged,
        "linear_prediction": rep.linear,
        "operating_point_before": rep.before,
        "operating_point_after": rep.after,
        "operating_point_after_error": rep.after_error,
        "oscillation_window_s": rep.oscillation.window,
        "fitted_modes": rep.oscillation.modes.iter().take(8).collect::<Vec<_>>(),
        "samples": run.samples.len(),
        "dt_out": opts.dt_out,
        "tol": opts.tol,
        "integrator": run.stats,
        "csv": args.get("csv"),
        "units": {"freq_hz": "Hz (dq frame)", "sigma": "1/s", "amplitude_pu": "pu of Sbase (P)", "t": "s"},
    }))
}

/// `hvc sim` on a network: the scenario's step (or `--param PATH --to V`,
/// `--trip LINE`, at `--t-step`), the report, and per-device waveforms as
/// CSV on request.
fn network(spec: &NetworkSpec, args: &Args) -> Result<Value, CliError> {
    use crate::analysis::timedomain::network::{analyse_network, simulate_network, NetDisturbance};
    let num = |name: &str| -> Result<Option<f64>, CliError> {
        args.get(name).map(|v| parse_number(&format!("--{name}"), v)).transpose()
    };
    let mut spec = spec.clone();
    if let Some(t) = num("T")? {
        spec.sim.t = t;
    }
    let mut opts = SimOptions::from_spec(&spec);
    match (args.get("param"), num("to")?, args.get("trip")) {
        (Some(p), Some(to), None) => {
            spec.get_param(p)?;
            opts.disturbance = NetDisturbance::Param { path: network_path(p), to };
        }
        (None, None, Some(l)) => opts.disturbance = NetDisturbance::Trip { line: l.into() },
        (None, None, None) => {}
        _ => return Err(CliError("give --param PATH --to V, or --trip LINE (not both)".into())),
    }
    if let Some(t) = num("t-step")? {
        opts.t_step = t;
    }
    if let Some(dt) = num("dt")? {
        opts.dt_out = dt;
    }
    if let Some(tol) = num("tol")? {
        opts.tol = tol;
    }
    let run = simulate_network(&spec, &opts)?;
    let report = analyse_network(&run, &opts);
    if let Some(path) = args.get("csv") {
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
        std::fs::write(path, s).map_err(|e| CliError(format!("cannot write {path}: {e}")))?;
    }
    let diverged_text = run.diverged.as_ref().map(|d| d.to_string());
    Ok(json!({"network": true, "options": opts, "report": report, "diverged_text": diverged_text,
              "samples": run.samples.len(), "t_last": run.t_last}))
}
