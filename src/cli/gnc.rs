//! `hvc gnc`: the generalised Nyquist verdict next to the eigenvalue
//! verdict, of the single device at its PCC (loop `L = Z Zg^-1`, at one Zg
//! or over `--zg`) or of any system cut at a bus (`L = Z_device Y_rest`, at
//! one point or over `--param`). One path: `LoopCut` says where the loop
//! is cut and how the answer is written.

use super::help::{CommandHelp, Opt, MODE, PRESET};
use super::input::param_range;
use super::{c2, load_scenario, parse_number, parse_range, Args, CliError};
use crate::analysis::gnc::{gnc, GncResult, DEFAULT_POINTS};
use crate::analysis::modal::{closed_loop_eigenvalues, spectrum};
use crate::analysis::network::{linearise_network, port::cut_at_bus};
use crate::analysis::sweep::grid;
use crate::model::network::NetworkSpec;
use crate::model::Params;
use serde_json::{json, Value};
use std::f64::consts::PI;

/// The eigenvalue verdict (count of RHP eigenvalues) and the GNC verdict
/// as JSON, each or its error.
fn verdicts_json(eig: &Result<usize, String>, g: &Result<GncResult, String>) -> (Value, Value) {
    let eig_json = match eig {
        Ok(k) => json!({"stable": *k == 0, "rhp_poles": k}),
        Err(e) => json!({"error": e}),
    };
    let gnc_json = match g {
        Ok(r) => json!({"stable": r.stable, "P": r.p, "N": r.n, "Z": r.z, "sigma0": r.sigma0}),
        Err(e) => json!({"error": e}),
    };
    (eig_json, gnc_json)
}

fn loci(r: &GncResult) -> Value {
    // w >= 0 as computed, mirrored to w < 0 by conjugation (real dq model).
    let neg = r.locus.iter().rev().filter(|p| p.w > 0.0).map(|p| (-p.w, p.eig.map(|e| e.conj()), p.f.conj()));
    let pos = r.locus.iter().map(|p| (p.w, p.eig, p.f));
    neg.chain(pos)
        .map(|(w, e, f)| json!({"f_hz": w / (2.0 * PI), "eig": [c2(e[0]), c2(e[1])], "det_i_plus_l": c2(f)}))
        .collect()
}

/// `hvc gnc`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "gnc",
    synopsis: "[FILE | --preset NAME] [options]",
    summary: "The generalised Nyquist verdict (L = Z Zg^-1, Z = N + P) beside the eigenvalue verdict, at the input's own point (with the eigenloci) or over a range.",
    options: &[
        PRESET,
        MODE,
        Opt::value("zg", "FROM:TO:N", "single device: the verdicts over Zg, pu"),
        Opt::value("points", "N", "frequency points of the Nyquist contour (8..=100000)"),
        Opt::switch("no-loci", "leave the eigenloci out"),
        Opt::value("bus", "B", "cut the network at bus B (a device bus; pcc on a single-device file)"),
        Opt::value("param", "PATH", "with --bus: the verdicts over a parameter path (PATH:A:B[:N], or PATH with --from/--to/--n)"),
        Opt::value("from", "A", "--param: the first value"),
        Opt::value("to", "B", "--param: the last value"),
        Opt::value("n", "N", "--param: the number of points"),
    ],
    example: "hvc gnc --preset paper-demo --mode GFL --zg 0.2:0.9:50",
};

/// Runs `hvc gnc`: at the input's own point (with the eigenloci of the
/// single device unless `--no-loci`), or over `--zg FROM:TO:N` (the single
/// device) or `--param PATH --from A --to B` (at a bus).
pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let network_only = args.get("bus").is_some() || args.get("param").is_some();
    let n = match args.get("points") {
        Some(s) => {
            let v = parse_number("--points", s)?;
            if !(8.0..=100_000.0).contains(&v) || v.fract() != 0.0 {
                return Err(CliError(format!("--points: a whole number in 8..=100000, got {s}")));
            }
            v as usize
        }
        None => DEFAULT_POINTS,
    };
    match super::input::load_network(&args, network_only)? {
        Some(spec) => {
            let bus = args.get("bus").ok_or_else(|| CliError("a network GNC needs --bus B (a device bus)".into()))?;
            answer(&AtBus { spec, bus: bus.to_string() }, &args, n)
        }
        None => {
            let sc = load_scenario(&args)?;
            answer(&AtPcc { params: Params::from_scenario(&sc)?, mode: sc.mode.to_string() }, &args, n)
        }
    }
}

/// The values of a walk, and the path it walks if it is not the single
/// device's Zg.
struct Walk {
    values: Vec<f64>,
    param: Option<String>,
}

/// Where a command cuts the loop and how it walks and writes it: the single
/// device at its PCC against `Zg` ([`AtPcc`]), or any system at a bus
/// ([`AtBus`]).
trait LoopCut {
    /// What `L` is and how the verdict is counted.
    const DOC: &'static str;
    /// The answer's key naming the input and its value (`mode`, `bus`).
    fn name(&self) -> (&'static str, &str);
    /// The walk the arguments ask for, if any.
    fn walk(&self, args: &Args) -> Result<Option<Walk>, CliError>;
    /// Both verdicts at the input's own point.
    fn verdicts(&self, n_points: usize) -> Value;
    /// Both verdicts at value `v` of `walk`, with the value.
    fn verdicts_at(&self, walk: &Walk, v: f64, n_points: usize) -> Value;
    /// What the answer at the input's own point adds (the eigenloci).
    fn extras(&self, _args: &Args, _n_points: usize, _out: &mut Value) -> Result<(), CliError> {
        Ok(())
    }
}

/// The answer of `hvc gnc` for any cut.
fn answer<C: LoopCut>(cut: &C, args: &Args, n: usize) -> Result<Value, CliError> {
    let mut out = match cut.walk(args)? {
        Some(walk) => {
            let points: Vec<Value> = walk.values.iter().map(|&v| cut.verdicts_at(&walk, v, n)).collect();
            let all_agree = points.iter().all(|p| p["agree"] == json!(true));
            let mut o = json!({"points": points, "all_agree": all_agree});
            if let Some(path) = walk.param {
                o["param"] = json!(path);
            }
            o
        }
        None => {
            let mut o = cut.verdicts(n);
            cut.extras(args, n, &mut o)?;
            o
        }
    };
    let (key, name) = cut.name();
    out[key] = json!(name);
    out["loop"] = json!(C::DOC);
    Ok(out)
}

/// The single device at its PCC, `L = Z Zg^-1`.
struct AtPcc {
    params: Params,
    mode: String,
}

impl AtPcc {
    fn summary(zg: f64, params: &Params, n: usize) -> Value {
        let eig =
            closed_loop_eigenvalues(params).map(|e| e.iter().filter(|l| l.re > 0.0).count()).map_err(|e| e.to_string());
        let g = gnc(params, n).map_err(|e| e.to_string());
        let (eig_json, gnc_json) = verdicts_json(&eig, &g);
        let agree = match (&eig, &g) {
            (Ok(k), Ok(r)) => json!(r.stable == (*k == 0)),
            _ => Value::Null,
        };
        json!({"zg": zg, "gnc": gnc_json, "eigen": eig_json, "agree": agree})
    }
}

impl LoopCut for AtPcc {
    const DOC: &'static str = "L(s) = Z(s) Zg(s)^-1; det(sI - A_cl) = det(sI - A) det(sI - A_g) det(I + L); Z = N + P, N = clockwise encirclements of -1 by eig L (of 0 by det(I + L)), P = RHP eigenvalues of the current-terminated device A";

    fn name(&self) -> (&'static str, &str) {
        ("mode", &self.mode)
    }

    /// `--zg FROM:TO:N`.
    fn walk(&self, args: &Args) -> Result<Option<Walk>, CliError> {
        let Some(range) = args.get("zg") else { return Ok(None) };
        let (from, to, k) = parse_range("--zg", range, 50)?;
        Ok(Some(Walk { values: grid(from, to, k), param: None }))
    }

    fn verdicts(&self, n: usize) -> Value {
        AtPcc::summary(self.params.zg(), &self.params, n)
    }

    fn verdicts_at(&self, _walk: &Walk, zg: f64, n: usize) -> Value {
        AtPcc::summary(zg, &self.params.with_zg(zg), n)
    }

    /// The eigenloci of `L` (unless `--no-loci`).
    fn extras(&self, args: &Args, n: usize, out: &mut Value) -> Result<(), CliError> {
        if !args.has("no-loci") {
            let r = gnc(&self.params, n).map_err(|e| CliError(e.to_string()))?;
            out["w_max"] = json!(r.w_max);
            out["loci"] = loci(&r);
        }
        Ok(())
    }
}

/// Any system cut at a bus, `L = Z_device Y_rest`.
struct AtBus {
    spec: NetworkSpec,
    bus: String,
}

impl AtBus {
    fn summary(&self, s: &NetworkSpec, n_points: usize) -> Value {
        let lin = match linearise_network(s) {
            Ok(l) => l,
            Err(e) => return json!({"error": e.to_string()}),
        };
        // Without an infinite bus one eigenvalue is the common rotation of
        // every angle, at 0 up to rounding: not counted against stability.
        let eig =
            spectrum(&lin).map(|sp| sp.counted().iter().filter(|l| l.re > 0.0).count()).map_err(|e| e.to_string());
        let g = cut_at_bus(&lin, &self.bus)
            .map_err(|e| e.to_string())
            .and_then(|c| c.gnc(n_points).map_err(|e| e.to_string()));
        let (eig_json, gnc_json) = verdicts_json(&eig, &g);
        let agree = match (&eig, &g) {
            (Ok(k), Ok(r)) => json!(r.stable == (*k == 0) && r.z == *k as i64),
            _ => Value::Null,
        };
        json!({"gnc": gnc_json, "eigen": eig_json, "agree": agree})
    }
}

impl LoopCut for AtBus {
    const DOC: &'static str = "L(s) = Z_device(s) Y_rest(s) at the bus; det(sI - A) = det(sI - A_dev) det(sI - A_rest) det(I + L); Z = N + P, P = RHP eigenvalues of A_dev and A_rest";

    fn name(&self) -> (&'static str, &str) {
        ("bus", &self.bus)
    }

    /// `--param PATH --from A --to B [--n N]`.
    fn walk(&self, args: &Args) -> Result<Option<Walk>, CliError> {
        if args.get("param").is_none() {
            return Ok(None);
        }
        let (path, from, to, n) = param_range(args, 50, &self.spec)?;
        Ok(Some(Walk { values: grid(from, to, n), param: Some(path) }))
    }

    fn verdicts(&self, n: usize) -> Value {
        self.summary(&self.spec, n)
    }

    fn verdicts_at(&self, walk: &Walk, v: f64, n: usize) -> Value {
        let spec = match &walk.param {
            Some(path) => self.spec.with_param(path, v),
            None => Ok(self.spec.clone()),
        };
        let mut o = match spec {
            Ok(s) => self.summary(&s, n),
            Err(e) => json!({"error": e.to_string()}),
        };
        o["value"] = json!(v);
        o
    }
}
