//! `hvc gnc`: the generalised Nyquist verdict (loop `L = Z Zg^-1`) next to
//! the eigenvalue verdict, at one Zg or over a sweep.

use super::input::param_range;
use super::{c2, load_scenario, parse_number, parse_range, Args, CliError, SCENARIO_FLAGS};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::gnc::{gnc, GncResult, DEFAULT_POINTS};
use crate::analysis::modal::closed_loop_eigenvalues;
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

fn loci(r: &GncResult) -> Value {
    // w >= 0 as computed, mirrored to w < 0 by conjugation (real dq model).
    let neg = r.locus.iter().rev().filter(|p| p.w > 0.0).map(|p| (-p.w, p.eig.map(|e| e.conj()), p.f.conj()));
    let pos = r.locus.iter().map(|p| (p.w, p.eig, p.f));
    neg.chain(pos)
        .map(|(w, e, f)| json!({"f_hz": w / (2.0 * PI), "eig": [c2(e[0]), c2(e[1])], "det_i_plus_l": c2(f)}))
        .collect()
}

pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse(
        argv,
        &[SCENARIO_FLAGS[0], SCENARIO_FLAGS[1], "zg", "points", "bus", "param", "from", "to", "n"],
        &["no-loci"],
    )?;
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
    if let Some(spec) = super::input::load_network(&args, network_only)? {
        return network(&spec, &args, n);
    }
    let sc = load_scenario(&args)?;
    let params = Params::from_scenario(&sc)?;
    let loop_doc = "L(s) = Z(s) Zg(s)^-1; det(sI - A_cl) = det(sI - A) det(sI - A_g) det(I + L); Z = N + P, N = clockwise encirclements of -1 by eig L (of 0 by det(I + L)), P = RHP eigenvalues of the current-terminated device A";
    if let Some(range) = args.get("zg") {
        let (from, to, k) = parse_range("--zg", range, 50)?;
        let points: Vec<Value> = grid(from, to, k).into_iter().map(|z| summary(z, &params.with_zg(z), n)).collect();
        let all_agree = points.iter().all(|p| p["agree"] == json!(true));
        return Ok(json!({"mode": sc.mode.to_string(), "loop": loop_doc, "points": points, "all_agree": all_agree}));
    }
    let mut out = summary(params.zg(), &params, n);
    out["mode"] = json!(sc.mode.to_string());
    out["loop"] = json!(loop_doc);
    if !args.has("no-loci") {
        let r = gnc(&params, n).map_err(|e| CliError(e.to_string()))?;
        out["w_max"] = json!(r.w_max);
        out["loci"] = loci(&r);
    }
    Ok(out)
}

/// `hvc gnc --bus B` on a network, at one point or over `--param`.
fn network(spec: &NetworkSpec, args: &Args, n_points: usize) -> Result<Value, CliError> {
    let bus = args.get("bus").ok_or_else(|| CliError("a network GNC needs --bus B (a device bus)".into()))?;
    let summary = |s: &NetworkSpec| -> Value {
        let lin = match linearise_network(s) {
            Ok(l) => l,
            Err(e) => return json!({"error": e.to_string()}),
        };
        let eig = eigenvalues(&lin.a_pu).map(|e| e.iter().filter(|l| l.re > 0.0).count()).map_err(|e| e.to_string());
        let g =
            cut_at_bus(&lin, bus).map_err(|e| e.to_string()).and_then(|c| c.gnc(n_points).map_err(|e| e.to_string()));
        let (eig_json, gnc_json) = verdicts_json(&eig, &g);
        let agree = match (&eig, &g) {
            (Ok(k), Ok(r)) => json!(r.stable == (*k == 0) && r.z == *k as i64),
            _ => Value::Null,
        };
        json!({"gnc": gnc_json, "eigen": eig_json, "agree": agree})
    };
    let doc = "L(s) = Z_device(s) Y_rest(s) at the bus; det(sI - A) = det(sI - A_dev) det(sI - A_rest) det(I + L); Z = N + P, P = RHP eigenvalues of A_dev and A_rest";
    if args.get("param").is_some() {
        let (path, from, to, n) = param_range(args, 50)?;
        let points: Vec<Value> = grid(from, to, n)
            .into_iter()
            .map(|v| {
                let mut o = match spec.with_param(&path, v) {
                    Ok(s) => summary(&s),
                    Err(e) => json!({"error": e.to_string()}),
                };
                o["value"] = json!(v);
                o
            })
            .collect();
        let all_agree = points.iter().all(|p| p["agree"] == json!(true));
        return Ok(json!({"bus": bus, "loop": doc, "param": path, "points": points, "all_agree": all_agree}));
    }
    let mut out = summary(spec);
    out["bus"] = json!(bus);
    out["loop"] = json!(doc);
    Ok(out)
}
