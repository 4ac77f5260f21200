//! `hvc sweep` and `hvc critical`: the single device over Zg (`--zg`) or
//! SCR (`--scr`, SCR = 1/Zg), or any system over a parameter path
//! (`--param PATH --from A --to B [--n N]`: a network, or a single-device
//! file read as its one-device network). One path per command, generic over
//! what is walked (`Walk`: the sweep model and how its points and
//! crossings are written).

use super::help::{CommandHelp, Opt, JSON, MODE, PRESET, TEXT};
use super::input::param_range;
use super::{load_scenario, parse_range, Args, CliError};
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::{mode, rightmost};
use crate::analysis::network::{linearise_network, PathModel};
use crate::analysis::sweep::{
    critical_from_sweep, critical_model, crossings_model, grid, relative_tol, sweep_model, Branch, Critical, Crossing,
    ModeReading, Sweep, SweepModel, SweepPoint, ZgModel, CRITICAL_TOL,
};
use crate::model::network::NetworkSpec;
use crate::model::Params;
use num_complex::Complex64;
use serde::{Serialize, Serializer};
use serde_json::{json, Value};

/// Scan density of `hvc critical` before bisection.
const CRITICAL_SCAN_POINTS: usize = 200;

/// The options `hvc sweep` and `hvc critical` share.
macro_rules! walk_options {
    ($($extra:expr),*) => {
        &[
            PRESET,
            MODE,
            Opt::value("zg", "FROM:TO[:N]", "the single device over Zg, pu (N points, default 100; 200 for critical)"),
            Opt::value("scr", "FROM:TO[:N]", "the single device over SCR = 1/Zg (|Rg| not counted)"),
            Opt::value("param", "PATH", "any system over a parameter path (lines.L1.Zg, devices.gfm.S, ctrl.kpv; Zg on a single device); PATH:A:B[:N] gives the range in one value"),
            Opt::value("from", "A", "--param: the first value, in the path's unit"),
            Opt::value("to", "B", "--param: the last value"),
            Opt::value("n", "N", "--param: the number of points (2..=100000)"),
            $($extra),*
        ]
    };
}

/// `hvc sweep`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "sweep",
    synopsis: "[FILE | --preset NAME] (--zg FROM:TO:N | --scr FROM:TO:N | --param PATH --from A --to B --n N) [options]",
    summary: "Eigenvalues at every point of a range, and the critical value where stability changes (over a path: every crossing, with the devices that lead it).",
    options: walk_options!(
        Opt::switch("branches", "also the eigenvalues tracked point to point as branches"),
        Opt::value("svg", "OUT", "write the pole map (the page's: loci over the range, the poles at both ends) as SVG to OUT"),
        JSON,
        TEXT
    ),
    example: "hvc sweep --preset paper-demo --mode GFM --zg 0.2:0.14:100",
};

/// `hvc critical`'s options.
pub const CRITICAL_HELP: CommandHelp = CommandHelp {
    name: "critical",
    synopsis: "[FILE | --preset NAME] (--zg FROM:TO[:N] | --scr FROM:TO[:N] | --param PATH --from A --to B) [options]",
    summary: "The first value of the range where stability changes, bisected to 1e-5 pu (Zg) or 1e-5 of the larger end (a path), with its frequency and leading states.",
    options: walk_options!(JSON, TEXT),
    example: "hvc critical --preset paper-demo --mode GFL --zg 0.2:0.9",
};

/// The network form, when the input is a network or `--param` is given.
fn network_form(args: &Args) -> Result<Option<NetworkSpec>, CliError> {
    let spec = super::input::load_network(args, args.get("param").is_some())?;
    if spec.is_some() && args.get("param").is_none() {
        return Err(CliError(
            "a network sweep needs --param PATH --from A --to B [--n N] (e.g. --param lines.L1.Zg)".into(),
        ));
    }
    if spec.is_some() && (args.get("zg").is_some() || args.get("scr").is_some()) {
        return Err(CliError("give --param, or --zg/--scr (single-device sugar), not both".into()));
    }
    Ok(spec)
}

/// The Zg values of the sweep, from `--zg FROM:TO[:N]` or `--scr FROM:TO[:N]`.
fn zg_values(args: &Args, command: &str, default_n: usize) -> Result<Vec<f64>, CliError> {
    match (args.get("zg"), args.get("scr")) {
        (Some(_), Some(_)) => Err(CliError("give --zg or --scr, not both".into())),
        (Some(r), None) => {
            let (from, to, n) = parse_range("--zg", r, default_n)?;
            Ok(grid(from, to, n))
        }
        (None, Some(r)) => {
            let (from, to, n) = parse_range("--scr", r, default_n)?;
            Ok(grid(from, to, n).into_iter().map(|s| 1.0 / s).collect())
        }
        (None, None) => Err(CliError(format!("{command} needs --zg FROM:TO:N (pu) or --scr FROM:TO:N"))),
    }
}

/// `hvc sweep`, written straight to `out` as compact JSON (no `Value`
/// tree: a 4000-point sweep is megabytes). Branches only with
/// `--branches` (they repeat every eigenvalue in another order).
pub fn run_sweep_to(argv: &[String], out: &mut dyn std::io::Write) -> Result<(), CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    match walk(&args, "sweep", 100)? {
        Walked::Zg(w, range) => sweep_to(&w, &range, &args, out),
        Walked::Path(w, range) => sweep_to(&w, &range, &args, out),
    }
}

/// `hvc critical`: the first change of stability over the range, bisected.
pub fn run_critical(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &CRITICAL_HELP)?;
    match walk(&args, "critical", CRITICAL_SCAN_POINTS)? {
        Walked::Zg(w, range) => critical_answer(&w, &range),
        Walked::Path(w, range) => critical_answer(&w, &range),
    }
}

/// The values a command walks, in order, and the ends its scans and
/// tolerances are taken from.
struct Range {
    values: Vec<f64>,
    from: f64,
    to: f64,
}

/// What a command walks, read from its arguments.
enum Walked {
    /// The single device over Zg (`--zg` or `--scr`).
    Zg(OverZg, Range),
    /// Any system over a parameter path (`--param`).
    Path(OverPath, Range),
}

/// The input and its range: a network (or `--param` on a single-device
/// file) walks a path, a single-device file its Zg.
fn walk(args: &Args, command: &str, default_n: usize) -> Result<Walked, CliError> {
    if let Some(spec) = network_form(args)? {
        let (path, from, to, n) = param_range(args, default_n, &spec)?;
        return Ok(Walked::Path(OverPath { spec, path }, Range { values: grid(from, to, n), from, to }));
    }
    let sc = load_scenario(args)?;
    let zgs = zg_values(args, command, default_n)?;
    let params = Params::from_scenario(&sc)?;
    let (from, to) = (zgs[0], zgs[zgs.len() - 1]);
    Ok(Walked::Zg(OverZg { params, mode: sc.mode.to_string() }, Range { values: zgs, from, to }))
}

/// How a command walks one kind of input and writes what it finds.
trait Walk: SweepModel {
    /// The answer's key naming the walk and its value: the single device's
    /// `mode`, or the `param` path.
    fn name(&self) -> (&'static str, &str);
    /// The bisection tolerance of a crossing found between `from` and `to`.
    fn tol(&self, from: f64, to: f64) -> f64;
    /// The name of the walked value in labels (`Zg`, the path) and the
    /// colour of its loci.
    fn plot_style(&self) -> (&str, (u8, u8, u8));
    /// A point as the answer writes it.
    fn point<'a>(&self, p: &'a SweepPoint) -> PointOut<'a>;
    /// A crossing as the answer writes it.
    fn crossing(&self, c: &Crossing) -> Value;
    /// The critical value of a finished sweep and, for a path, every
    /// crossing along it.
    fn sweep_critical(&self, s: &Sweep, range: &Range) -> Result<(CriticalOut, Option<Vec<Value>>), CliError>;
}

/// The single device over Zg, pu (the operating point re-solved at every
/// value).
struct OverZg {
    params: Params,
    mode: String,
}

impl SweepModel for OverZg {
    fn eigenvalues_at(&self, zg: f64) -> Result<Vec<Complex64>, AnalysisError> {
        ZgModel(&self.params).eigenvalues_at(zg)
    }
    fn rightmost_mode_at(&self, zg: f64) -> Result<ModeReading, AnalysisError> {
        ZgModel(&self.params).rightmost_mode_at(zg)
    }
}

impl Walk for OverZg {
    fn name(&self) -> (&'static str, &str) {
        ("mode", &self.mode)
    }

    fn tol(&self, _from: f64, _to: f64) -> f64 {
        CRITICAL_TOL
    }

    fn plot_style(&self) -> (&str, (u8, u8, u8)) {
        ("Zg", crate::plot::palette::mode_color(&self.mode))
    }

    fn point<'a>(&self, p: &'a SweepPoint) -> PointOut<'a> {
        PointOut::new(p)
    }

    fn crossing(&self, c: &Crossing) -> Value {
        json!(Critical::from(c.clone()))
    }

    /// The critical value from the sweep's own points when they are dense
    /// enough for the scan rule of `hvc critical`; else that denser scan.
    fn sweep_critical(&self, s: &Sweep, range: &Range) -> Result<(CriticalOut, Option<Vec<Value>>), CliError> {
        let crit = if range.values.len() >= CRITICAL_SCAN_POINTS {
            critical_from_sweep(self, s, CRITICAL_TOL)?
        } else {
            critical_model(self, range.from, range.to, CRITICAL_SCAN_POINTS, CRITICAL_TOL)?
        };
        Ok((CriticalOut::Zg(crit.map(Critical::from)), None))
    }
}

/// Any system over a parameter path (a network, or a single device as its
/// one-device network), re-solved at every value.
struct OverPath {
    spec: NetworkSpec,
    path: String,
}

impl OverPath {
    fn model(&self) -> PathModel<'_> {
        PathModel { spec: &self.spec, path: &self.path }
    }
}

impl SweepModel for OverPath {
    fn eigenvalues_at(&self, v: f64) -> Result<Vec<Complex64>, AnalysisError> {
        self.model().eigenvalues_at(v)
    }
    fn rightmost_mode_at(&self, v: f64) -> Result<ModeReading, AnalysisError> {
        self.model().rightmost_mode_at(v)
    }
}

impl Walk for OverPath {
    fn name(&self) -> (&'static str, &str) {
        ("param", &self.path)
    }

    fn tol(&self, from: f64, to: f64) -> f64 {
        relative_tol(from, to)
    }

    fn plot_style(&self) -> (&str, (u8, u8, u8)) {
        (&self.path, crate::plot::palette::NETWORK)
    }

    fn point<'a>(&self, p: &'a SweepPoint) -> PointOut<'a> {
        PointOut::new_value(p)
    }

    /// The crossing with its devices: participation summed per device at
    /// the unstable side.
    fn crossing(&self, c: &Crossing) -> Value {
        let by_device = self
            .spec
            .with_param(&self.path, c.unstable_value)
            .ok()
            .and_then(|s| linearise_network(&s).ok())
            .map(|lin| mode(&lin, Complex64::new(c.eigenvalue[0], c.eigenvalue[1].abs())).participation_by_device);
        json!({"param": self.path, "value": c.value, "freq_hz": c.freq_hz, "eigenvalue": c.eigenvalue,
               "loses_stability": c.loses_stability, "states": c.states, "participation_by_device": by_device})
    }

    /// Every crossing along the sweep; the critical value is the first.
    fn sweep_critical(&self, s: &Sweep, range: &Range) -> Result<(CriticalOut, Option<Vec<Value>>), CliError> {
        let cross: Vec<Value> =
            crossings_model(self, s, self.tol(range.from, range.to)).iter().map(|c| self.crossing(c)).collect();
        Ok((CriticalOut::Path(cross.first().cloned().unwrap_or(Value::Null)), Some(cross)))
    }
}

/// The sweep of `w` over `range`, streamed to `out` (with the branches on
/// `--branches`), its pole map written on `--svg`.
fn sweep_to<W: Walk>(w: &W, range: &Range, args: &Args, out: &mut dyn std::io::Write) -> Result<(), CliError> {
    let branches = args.has("branches");
    let s = sweep_model(w, &range.values);
    if let Some(path) = args.get("svg") {
        write_pole_map_svg(path, w, &s, range)?;
    }
    let (critical, crossings) = w.sweep_critical(&s, range)?;
    let (key, name) = w.name();
    let verdict = match s.points.iter().find_map(|p| p.max_re()) {
        _ if crossings.as_ref().is_some_and(|c| !c.is_empty()) || critical.is_some() => None,
        first => Some(no_crossing_verdict(first.map(|r| r < 0.0), range)),
    };
    let out_json = SweepOut {
        mode: (key == "mode").then_some(name),
        param: (key == "param").then_some(name),
        points: s.points.iter().map(|p| w.point(p)).collect(),
        branches: branches.then_some(Branches(&s.branches)),
        critical,
        crossings,
        verdict,
    };
    let mut w = std::io::BufWriter::new(out);
    serde_json::to_writer(&mut w, &out_json).map_err(|e| CliError(format!("cannot write the output: {e}")))?;
    std::io::Write::flush(&mut w).map_err(|e| CliError(format!("cannot write the output: {e}")))
}

/// `--svg OUT`: the sweep's pole map as the page draws it: each branch a
/// locus, the poles at the first and the last value as discs.
fn write_pole_map_svg<W: Walk>(path: &str, w: &W, s: &Sweep, range: &Range) -> Result<(), CliError> {
    use crate::plot::pole_map::{draw_pole_map_with, PoleLocus, PoleMapData, PoleMapExtras, PoleSeries};
    use plotters::prelude::{IntoDrawingArea, SVGBackend};
    let (name, color) = w.plot_style();
    let finite = |l: &Complex64| l.re.is_finite() && l.im.is_finite();
    let loci = s
        .branches
        .iter()
        .map(|b| PoleLocus {
            color,
            points: b.iter().map(|l| l.filter(finite).map_or((f64::NAN, f64::NAN), |l| (l.re, l.im))).collect(),
        })
        .collect();
    let end = |k: usize, at: f64, color| PoleSeries {
        label: format!("{name} = {at}"),
        color,
        points: s
            .points
            .get(k)
            .and_then(|p| p.eigenvalues.as_ref().ok())
            .map_or(vec![], |e| e.iter().filter(|l| finite(l)).map(|l| (l.re, l.im)).collect()),
    };
    let current = vec![end(0, range.from, (90, 90, 90)), end(s.points.len().saturating_sub(1), range.to, color)];
    let extras = PoleMapExtras { loci, current, ..PoleMapExtras::default() };
    let mut svg = String::new();
    {
        let area = SVGBackend::with_string(&mut svg, (900, 700)).into_drawing_area();
        draw_pole_map_with(&area, &PoleMapData { series: vec![], pixel_ratio: 1.0 }, &extras)
            .map_err(|e| CliError(format!("cannot draw {path}: {e}")))?;
    }
    std::fs::write(path, svg).map_err(|e| CliError(format!("cannot write {path}: {e}")))
}

/// The critical value of `w` over `range`: a scan of as many points, then
/// bisection.
fn critical_answer<W: Walk>(w: &W, range: &Range) -> Result<Value, CliError> {
    let c = critical_model(w, range.from, range.to, range.values.len(), w.tol(range.from, range.to))?;
    let verdict = match &c {
        Some(c) => crossing_verdict(c),
        None => {
            let first_feasible = range.values.iter().find_map(|&v| w.eigenvalues_at(v).ok());
            no_crossing_verdict(first_feasible.as_deref().map(is_stable), range)
        }
    };
    let (key, name) = w.name();
    Ok(json!({key: name, "critical": c.map(|c| w.crossing(&c)), "verdict": verdict}))
}

/// Whether every eigenvalue lies in the open left half-plane (the rule of
/// the sweep's crossings).
fn is_stable(eigs: &[Complex64]) -> bool {
    rightmost(eigs).is_some_and(|l| l.re < 0.0)
}

/// What a crossing means, in words: `loses stability at V` or
/// `regains stability at V` (in the walk's direction).
fn crossing_verdict(c: &Crossing) -> String {
    let what = if c.loses_stability { "loses stability" } else { "regains stability" };
    format!("{what} at {}", c.value)
}

/// Why a range has no crossing: stable or unstable at every point with an
/// operating point (`first`: the stability of the first such point), or no
/// operating point anywhere on it.
fn no_crossing_verdict(first: Option<bool>, range: &Range) -> String {
    match first {
        Some(true) => "stable throughout".into(),
        Some(false) => "unstable throughout".into(),
        None => format!("no operating point on {}..{}", range.from, range.to),
    }
}

/// A list of eigenvalues written as `[[re, im], ...]` without a copy.
struct Eigs<'a>(&'a [Complex64]);

impl Serialize for Eigs<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|l| [l.re, l.im]))
    }
}

struct Branches<'a>(&'a [Branch]);

impl Serialize for Branches<'_> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.0.iter().map(|b| b.iter().map(|l| l.map(|l| [l.re, l.im])).collect::<Vec<_>>()))
    }
}

#[derive(Serialize)]
struct PointOut<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    zg: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    scr: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    eigenvalues: Option<Eigs<'a>>,
    /// The largest real part, 1/s (`null` without eigenvalues).
    max_re: Option<f64>,
    /// Every eigenvalue in the open left half-plane (`null` without
    /// eigenvalues).
    stable: Option<bool>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<String>,
}

impl<'a> PointOut<'a> {
    fn new(p: &'a SweepPoint) -> PointOut<'a> {
        let (eigenvalues, error) = match &p.eigenvalues {
            Ok(e) => (Some(Eigs(e)), None),
            Err(e) => (None, Some(e.to_string())),
        };
        let max_re = p.max_re();
        PointOut {
            zg: Some(p.value),
            scr: Some(1.0 / p.value),
            value: None,
            eigenvalues,
            max_re,
            stable: max_re.map(|r| r < 0.0),
            error,
        }
    }

    /// A point of a parameter-path sweep: `value` instead of `zg`, `scr`.
    fn new_value(p: &'a SweepPoint) -> PointOut<'a> {
        PointOut { zg: None, scr: None, value: Some(p.value), ..PointOut::new(p) }
    }
}

/// A sweep's answer: `mode` (over Zg) or `param` (over a path), the points,
/// the branches on request, the critical value and, over a path, every
/// crossing.
#[derive(Serialize)]
struct SweepOut<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    mode: Option<&'a str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    param: Option<&'a str>,
    points: Vec<PointOut<'a>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    branches: Option<Branches<'a>>,
    critical: CriticalOut,
    #[serde(skip_serializing_if = "Option::is_none")]
    crossings: Option<Vec<Value>>,
    /// Without a crossing: why (stable or unstable throughout, or no
    /// operating point on the range).
    #[serde(skip_serializing_if = "Option::is_none")]
    verdict: Option<String>,
}

impl CriticalOut {
    /// Whether a critical value was found.
    fn is_some(&self) -> bool {
        match self {
            CriticalOut::Zg(c) => c.is_some(),
            CriticalOut::Path(v) => !v.is_null(),
        }
    }
}

/// The critical value as each walk writes it: the Zg view ([`Critical`],
/// its fields in order) or the path crossing.
#[derive(Serialize)]
#[serde(untagged)]
enum CriticalOut {
    Zg(Option<Critical>),
    Path(Value),
}
