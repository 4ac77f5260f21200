//! `hvc admittance`: the port admittance of the device at the PCC (or, at
//! a bus of any system, of the device there and of the rest of the system)
//! over a list or log range of dq-frame frequencies. One path: `Port`
//! says where the port is cut and how its curve is written.

use super::help::{CommandHelp, Opt, MODE, PRESET};
use super::{c2, load_scenario, parse_number, Args, CliError};
use crate::analysis::admittance::AdmittanceError;
use crate::analysis::admittance::{
    device_admittance, log_grid, to_pu, AdmittancePoint, DEFAULT_F_MAX, DEFAULT_F_MIN, DEFAULT_POINTS,
};
use crate::analysis::network::bus_admittance::closed_loop_at_bus;
use crate::analysis::network::{linearise_network, port::cut_at_bus};
use crate::model::network::NetworkSpec;
use crate::model::Params;
use nalgebra::Matrix2;
use num_complex::Complex64;
use serde_json::{json, Value};

/// `F1,F2,...` (Hz, any sign) or a log range `FROM:TO[:N]` (Hz, both of one
/// sign: `-5000:-0.1:400` gives negative frequencies).
pub fn parse_freqs(s: &str) -> Result<Vec<f64>, CliError> {
    if s.contains(':') {
        let parts: Vec<&str> = s.split(':').collect();
        let (a, b, n) = match parts.as_slice() {
            [a, b] => (parse_number("--freq", a)?, parse_number("--freq", b)?, DEFAULT_POINTS),
            [a, b, n] => {
                let n: usize = n
                    .trim()
                    .parse()
                    .map_err(|_| CliError(format!("--freq: point count \"{n}\" is not a whole number")))?;
                (parse_number("--freq", a)?, parse_number("--freq", b)?, n)
            }
            _ => return Err(CliError(format!("--freq: expected F1,F2,... or FROM:TO[:N], got \"{s}\""))),
        };
        if !(1..=100_000).contains(&n) {
            return Err(CliError(format!("--freq: point count must be 1..=100000, got {n}")));
        }
        let sign = if a < 0.0 && b < 0.0 { -1.0 } else { 1.0 };
        let g = log_grid(sign * a, sign * b, n).map_err(|e| CliError(format!("--freq: {e}")))?;
        Ok(g.into_iter().map(|f| sign * f).collect())
    } else {
        let f: Result<Vec<f64>, CliError> =
            s.split(',').filter(|t| !t.trim().is_empty()).map(|t| parse_number("--freq", t)).collect();
        let f = f?;
        if f.is_empty() || f.len() > 100_000 {
            return Err(CliError("--freq: give 1 to 100000 frequencies".into()));
        }
        Ok(f)
    }
}

/// The frequencies of `--freq` (default `0.1:5000:400`), mirrored to
/// negative frequencies too with `--mirror`.
pub fn freqs_from_args(args: &Args) -> Result<Vec<f64>, CliError> {
    let mut f = match args.get("freq") {
        Some(s) => parse_freqs(s)?,
        None => log_grid(DEFAULT_F_MIN, DEFAULT_F_MAX, DEFAULT_POINTS).map_err(|e| CliError(e.to_string()))?,
    };
    if args.has("mirror") {
        let neg: Vec<f64> = f.iter().rev().map(|v| -v).collect();
        f = neg.into_iter().chain(f).collect();
    }
    Ok(f)
}

/// A 2x2 complex matrix as `[[[re, im], [re, im]], [[re, im], [re, im]]]`.
pub fn m2(m: &Matrix2<Complex64>) -> Value {
    json!([[c2(m[(0, 0)]), c2(m[(0, 1)])], [c2(m[(1, 0)]), c2(m[(1, 1)])]])
}

fn point_json(pt: &AdmittancePoint, zbase: f64) -> Value {
    let ybase = 1.0 / zbase;
    json!({
        "f_hz": pt.f_hz,
        "f_natural_hz": pt.f_natural_hz,
        "y_dq": m2(&pt.y_dq),
        "y_plus": c2(pt.y_plus),
        "y_minus": c2(pt.y_minus),
        "y_dq_pu": m2(&to_pu(&pt.y_dq, zbase)),
        "y_plus_pu": c2(pt.y_plus / ybase),
        "y_minus_pu": c2(pt.y_minus / ybase),
        "zg_dq": m2(&pt.zg_dq),
    })
}

/// `hvc admittance`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "admittance",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "The port admittance at the PCC (S and pu, load convention, PCC-voltage frame; Y+ and Y-; Zg beside it), or at a bus of a network: the device there or the rest of the system seen from it.",
    options: &[
        PRESET,
        MODE,
        Opt::value("freq", "F", "F1,F2,... or a log range FROM:TO:N, dq-frame Hz (default 0.1:5000:400)"),
        Opt::switch("mirror", "add the negative frequencies"),
        Opt::value("zg", "ZG", "single device: the grid impedance, pu"),
        Opt::value("bus", "B", "the device at bus B of a network (or pcc of a single-device file)"),
        Opt::value("rest", "B", "the rest of the system seen from bus B"),
        Opt::switch("closed-loop", "with --bus: SimplusGT's closed-loop bus admittance (pu)"),
        Opt::value("svg", "FILE", "with --bus B --closed-loop: write Y_dq+ over -f and +f as SimplusGT draws it (SVG)"),
    ],
    example: "hvc admittance --preset net-feeder --bus B1 --freq 0.1:5000:400",
};

/// Runs `hvc admittance`: the single device at its PCC, or at a bus of any
/// system (`--bus B` the device there, `--rest B` the rest of the system
/// seen from it), over the frequencies of `--freq` (and `--mirror`).
pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let wants_bus = args.get("bus").is_some() || args.get("rest").is_some();
    match super::input::load_network(&args, wants_bus)? {
        Some(spec) => {
            if args.get("zg").is_some() {
                return Err(CliError(
                    "--zg applies to single-device files; set lines.NAME.Zg in the network file".into(),
                ));
            }
            answer(&AtBus(spec), &args)
        }
        None => {
            let mut sc = load_scenario(&args)?;
            if let Some(z) = args.get("zg") {
                sc.zg = parse_number("--zg", z)?;
                sc.lg = None;
            }
            answer(&AtPcc(sc), &args)
        }
    }
}

/// Where a port is cut and how its admittance curve is written: the single
/// device at its PCC ([`AtPcc`]) or any system at a bus ([`AtBus`]).
trait Port {
    /// The answer over `freqs` (dq-frame Hz).
    fn curve_json(&self, args: &Args, freqs: &[f64]) -> Result<Value, CliError>;
}

/// The answer of `hvc admittance` for any port: one frequency grid
/// (`--freq`, default `0.1:5000:400`, `--mirror`), one curve.
fn answer<P: Port>(port: &P, args: &Args) -> Result<Value, CliError> {
    let freqs = freqs_from_args(args)?;
    port.curve_json(args, &freqs)
}

/// The single device at its PCC, its scenario.
struct AtPcc(crate::model::Scenario);

impl Port for AtPcc {
    /// The device's `Y_dq` in the PCC-voltage frame, S and pu, `Y+`, `Y-`
    /// and the grid impedance.
    fn curve_json(&self, args: &Args, freqs: &[f64]) -> Result<Value, CliError> {
        if args.has("closed-loop") {
            return Err(CliError(
                "--closed-loop is SimplusGT's bus admittance: give a network file with --bus B".into(),
            ));
        }
        let sc = &self.0;
        let params = Params::from_scenario(sc)?;
        let dev = device_admittance(&params).map_err(|e| CliError(e.to_string()))?;
        let zbase = dev.base().zbase;
        let points = dev.curve(freqs).map_err(|e| CliError(e.to_string()))?;
        Ok(json!({
            "mode": sc.mode.to_string(),
            "operating_point": dev.op,
            "zbase_ohm": zbase,
            "f0_hz": dev.base().f0,
            "convention": "load (current into the device), PCC-voltage frame; y in S, *_pu in 1/Zbase; f_hz is the dq-frame frequency, f_natural_hz = f_hz + f0",
            "points": points.iter().map(|p| point_json(p, zbase)).collect::<Vec<_>>(),
        }))
    }
}

/// Any system at a bus (a network, or a single device as its one-device
/// network).
struct AtBus(NetworkSpec);

impl Port for AtBus {
    fn curve_json(&self, args: &Args, freqs: &[f64]) -> Result<Value, CliError> {
        network(&self.0, args, freqs)
    }
}

/// `hvc admittance --bus B | --rest B` on a network: the device at bus B
/// at its PCC, or the rest of the system seen from B (or both), in the
/// bus-voltage frame, S and pu of the system base.
fn network(spec: &NetworkSpec, args: &Args, freqs: &[f64]) -> Result<Value, CliError> {
    if args.has("closed-loop") {
        return closed_loop(spec, args, freqs);
    }
    let (bus, want_dev, want_rest) = match (args.get("bus"), args.get("rest")) {
        (Some(b), None) => (b, true, false),
        (None, Some(b)) => (b, false, true),
        (Some(a), Some(b)) if a == b => (a, true, true),
        (Some(_), Some(_)) => return Err(CliError("--bus and --rest must name the same bus".into())),
        (None, None) => return Err(CliError("a network admittance needs --bus B (device) or --rest B".into())),
    };
    let lin = linearise_network(spec)?;
    let cut = cut_at_bus(&lin, bus).map_err(|e: AdmittanceError| CliError(e.to_string()))?;
    if want_dev && cut.device.is_none() && cut.machine.is_none() {
        return Err(CliError(format!("bus {bus} has no device (use --rest {bus} for the rest of the system)")));
    }
    let curve = cut.curve(freqs).map_err(|e| CliError(e.to_string()))?;
    let zb = Complex64::new(cut.zbase, 0.0);
    let points: Vec<Value> = curve
        .iter()
        .map(|p| {
            let mut o = json!({"f_hz": p.f_hz});
            if want_dev {
                let y = p.y_device.expect("device present");
                let (yp, ym) = p.device_pm.expect("device present");
                o["device"] = json!({"y_dq_S": m2(&y), "y_dq_pu": m2(&(y * zb)), "y_plus_pu": c2(yp * zb), "y_minus_pu": c2(ym * zb)});
            }
            if want_rest {
                let (yp, ym) = p.rest_pm;
                o["rest"] = json!({"y_dq_S": m2(&p.y_rest), "y_dq_pu": m2(&(p.y_rest * zb)), "y_plus_pu": c2(yp * zb), "y_minus_pu": c2(ym * zb)});
            }
            o
        })
        .collect();
    Ok(
        json!({"bus": bus, "frame": "steady-state voltage of the bus", "convention": "current into the device (device) or into the rest of the system (rest)", "pu_base": "system Zbase", "points": points}),
    )
}

/// `hvc admittance --bus B --closed-loop`: SimplusGT's closed-loop bus
/// admittance at the machine of bus B, pu of the system base.
fn closed_loop(spec: &NetworkSpec, args: &Args, freqs: &[f64]) -> Result<Value, CliError> {
    let bus = match (args.get("bus"), args.get("rest")) {
        (Some(b), None) => b,
        _ => return Err(CliError("--closed-loop needs --bus B (and no --rest)".into())),
    };
    let lin = linearise_network(spec)?;
    let cl = closed_loop_at_bus(&lin, bus).map_err(|e| CliError(e.to_string()))?;
    let curve = cl.curve(freqs).map_err(|e| CliError(e.to_string()))?;
    let svg = match args.get("svg") {
        Some(out) => {
            write_two_sided_svg(&lin, bus, freqs, out)?;
            json!(out)
        }
        None => Value::Null,
    };
    let points: Vec<Value> = curve
        .iter()
        .map(|p| {
            json!({"f_hz": p.f_hz, "closed_loop": {
                "y_plus_pu": c2(p.y_plus), "y_minus_pu": c2(p.y_minus),
                "y_dq_pu": m2(&p.y_dq), "y_dq_bus_pu": m2(&p.y_dq_bus)}})
        })
        .collect();
    Ok(json!({
        "bus": bus,
        "frame": "y_dq_pu in the global frame (SimplusGT's), y_dq_bus_pu in the bus voltage's; y_plus_pu = (T Y T^-1)[0,0], y_minus_pu = (T Y T^-1)[1,1], T = [[1, j], [1, -j]]",
        "convention": "closed loop: a voltage perturbation added at the device's input to the current it draws, the network and every other device in the loop",
        "pu_base": "system base",
        "points": points,
        "svg": svg,
    }))
}

/// `--svg OUT`: `Y_dq+` at the bus as SimplusGT draws it (negative and
/// positive frequency side by side) for the machine alone, the rest of the
/// system and the closed loop, at the `|f|` of `freqs`.
fn write_two_sided_svg(
    lin: &crate::analysis::modal::Linearisation<crate::model::network::NetworkSystem>,
    bus: &str,
    freqs: &[f64],
    out: &str,
) -> Result<(), CliError> {
    use crate::analysis::network::bus_sequence::bus_sequence;
    use crate::plot::bus_admittance::{two_sided_bode_svg, ComplexCurve, TwoSidedBode};
    let mut pos: Vec<f64> = freqs.iter().map(|f| f.abs()).filter(|f| *f > 0.0).collect();
    pos.sort_by(f64::total_cmp);
    pos.dedup();
    let err = |e: &dyn std::fmt::Display| CliError(e.to_string());
    let cut = cut_at_bus(lin, bus).map_err(|e| err(&e))?;
    let pts = cut.curve(&pos).map_err(|e| err(&e))?;
    let cl = closed_loop_at_bus(lin, bus).map_err(|e| err(&e))?.curve(&pos).map_err(|e| err(&e))?;
    let (_, seq) = bus_sequence(&cut, &pts, Some(&cl));
    let curve =
        |label: String,
         color,
         dashed,
         pick: &dyn Fn(&crate::analysis::network::bus_sequence::BusSequencePoint) -> Option<Complex64>| {
            ComplexCurve {
                label,
                color,
                dashed,
                points: seq.iter().filter_map(|p| pick(p).map(|y| (p.f_hz, y))).collect(),
            }
        };
    let plot = TwoSidedBode {
        title: format!("Ydq+ at {bus}, pu of the system base"),
        symbol: "Ydq+".into(),
        curves: vec![
            curve(format!("machine at {bus} alone"), (0, 114, 178), false, &|p| p.device),
            curve(format!("rest of the system seen from {bus}"), crate::plot::palette::GRID, false, &|p| Some(p.rest)),
            curve(format!("closed loop at {bus} (SimplusGT's bus admittance)"), (213, 94, 0), true, &|p| {
                Some(p.closed_loop)
            }),
        ],
        pixel_ratio: 1.0,
    };
    let svg = two_sided_bode_svg(&plot, 1000, 700).map_err(|e| err(&e))?;
    std::fs::write(out, svg).map_err(|e| CliError(format!("cannot write {out}: {e}")))
}
