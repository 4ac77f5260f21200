//! Background jobs: what the page hands to its Web Worker ([`super::worker`])
//! and what comes back, and the code that runs them, one slice at a time.
//!
//! A job is a plain JS object (`{type: "job", kind, id, key, ...}`) so that it
//! crosses `postMessage` as is; its results are JS objects tagged with the
//! job's `kind`, `id` and `key` (the state they were computed for), carrying
//! their numbers in a `Float64Array` (transferred, not copied) and the rest
//! as a small JSON string. The same [`Job::step`] runs in the worker and, when
//! no worker could be started, in timer slices on the page itself: the page
//! decodes the same messages either way.
//!
//! Kinds today: `loci` (locus and every stability boundary over the Zg sweep,
//! one slice per mode) and `td` (the nonlinear run through the grid step, one
//! slice per mode). A new kind (2-D maps, network loci) is a new [`Spec`]
//! variant with its own slices and decoder; the queue, the cancellation and
//! the staleness check do not change.

use super::compute::{locus, locus_model, Crossing, Locus};
use crate::analysis::network::modal::PathModel;
use crate::analysis::sensitivity::network_sensitivities;
use crate::analysis::sweep::relative_tol;
use crate::analysis::timedomain::network::{analyse_network, simulate_network};
use crate::analysis::timedomain::{analyse, simulate, Sample, SimOptions, SimReport, SimRun};
use crate::model::network::NetworkSpec;
use crate::model::params::Params;
use crate::model::scenario::Scenario;
use js_sys::{Array, Float64Array, Object, Reflect};
use num_complex::Complex64;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// Numbers per time-domain sample in a result (every field of [`Sample`]).
const SAMPLE_F64: usize = 21;

/// Priority of a kind: lower runs first (what the user is looking at
/// first: loci, then maps and network work, time-domain runs last).
pub fn rank(kind: &str) -> u8 {
    match kind {
        "loci" | "net-loci" => 0,
        "td" | "net-td" => 2,
        _ => 1,
    }
}

/// What a job computes.
#[derive(Clone, Debug)]
pub enum Spec {
    /// The locus over `n` points of Zg `from..to` and its boundaries.
    Loci { from: f64, to: f64, n: usize },
    /// The time-domain run of each mode's scenario.
    Td,
    /// A network's locus over `n` points of parameter `path` from `from` to
    /// `to`, and its stability boundaries (one slice: the network).
    NetLoci { path: String, from: f64, to: f64, n: usize },
    /// A network's run through its `step` (one slice).
    NetTd,
    /// A stability map (`crate::page::design::MapRequest` as JSON, over the
    /// one scenario in `modes`): a coarse slice, then slices of rows.
    Map(String),
    /// A robust range (`crate::page::design::RobustRequest` as JSON; one
    /// slice).
    Robust(String),
    /// The parameters ranked by how much they move the network's
    /// eigenvalue `(re, im)` (1/s, rad/s) (one slice).
    NetSens { re: f64, im: f64 },
}

/// One job: a kind, an id (increasing; a newer job of the same kind
/// supersedes every older one), the key of the page state it is for, and one
/// scenario (JSON) per mode index.
#[derive(Clone, Debug)]
pub struct Job {
    pub kind: String,
    pub id: f64,
    pub key: String,
    pub spec: Spec,
    pub modes: Vec<(usize, String)>,
    /// Test hook: extra busy time per slice, ms (a slow worker).
    pub delay_ms: f64,
    /// Slices done.
    pub next: usize,
}

fn set(o: &Object, k: &str, v: impl Into<JsValue>) {
    let _ = Reflect::set(o, &JsValue::from_str(k), &v.into());
}

/// Field `k` of a JS object.
pub fn get(o: &JsValue, k: &str) -> JsValue {
    Reflect::get(o, &JsValue::from_str(k)).unwrap_or(JsValue::UNDEFINED)
}

/// String field `k` ("" if absent).
pub fn get_str(o: &JsValue, k: &str) -> String {
    get(o, k).as_string().unwrap_or_default()
}

/// Number field `k` (NaN if absent).
pub fn get_f64(o: &JsValue, k: &str) -> f64 {
    get(o, k).as_f64().unwrap_or(f64::NAN)
}

/// A message `{type, kind, id, key}`.
pub fn message(ty: &str, kind: &str, id: f64, key: &str) -> Object {
    let o = Object::new();
    set(&o, "type", ty);
    set(&o, "kind", kind);
    set(&o, "id", id);
    set(&o, "key", key);
    o
}

impl Job {
    /// The job as a message for the worker.
    pub fn to_js(&self) -> JsValue {
        let o = message("job", &self.kind, self.id, &self.key);
        match self.spec {
            Spec::Loci { from, to, n } => {
                set(&o, "from", from);
                set(&o, "to", to);
                set(&o, "n", n as f64);
            }
            Spec::NetLoci { ref path, from, to, n } => {
                set(&o, "path", path.as_str());
                set(&o, "from", from);
                set(&o, "to", to);
                set(&o, "n", n as f64);
            }
            Spec::Map(ref r) | Spec::Robust(ref r) => set(&o, "req", r.as_str()),
            Spec::NetSens { re, im } => {
                set(&o, "re", re);
                set(&o, "im", im);
            }
            Spec::Td | Spec::NetTd => {}
        }
        let idx = Array::new();
        let scs = Array::new();
        for (i, sc) in &self.modes {
            idx.push(&JsValue::from(*i as f64));
            scs.push(&JsValue::from_str(sc));
        }
        set(&o, "modes", idx);
        set(&o, "scenarios", scs);
        set(&o, "delay", self.delay_ms);
        o.into()
    }

    /// The job from a worker message.
    pub fn from_js(v: &JsValue) -> Result<Job, String> {
        let kind = get_str(v, "kind");
        let spec = match kind.as_str() {
            "loci" => Spec::Loci { from: get_f64(v, "from"), to: get_f64(v, "to"), n: get_f64(v, "n") as usize },
            "td" => Spec::Td,
            "net-loci" => Spec::NetLoci {
                path: get_str(v, "path"),
                from: get_f64(v, "from"),
                to: get_f64(v, "to"),
                n: get_f64(v, "n") as usize,
            },
            "net-td" => Spec::NetTd,
            "net-sens" => Spec::NetSens { re: get_f64(v, "re"), im: get_f64(v, "im") },
            "map" => Spec::Map(get_str(v, "req")),
            "robust" => Spec::Robust(get_str(v, "req")),
            k => return Err(format!("unknown job kind {k:?}")),
        };
        let idx: Array = get(v, "modes").dyn_into().map_err(|_| "job without modes".to_string())?;
        let scs: Array = get(v, "scenarios").dyn_into().map_err(|_| "job without scenarios".to_string())?;
        let modes = idx
            .iter()
            .zip(scs.iter())
            .map(|(i, s)| (i.as_f64().unwrap_or(0.0) as usize, s.as_string().unwrap_or_default()))
            .collect();
        let delay = get_f64(v, "delay");
        Ok(Job {
            kind,
            id: get_f64(v, "id"),
            key: get_str(v, "key"),
            spec,
            modes,
            delay_ms: if delay.is_finite() { delay } else { 0.0 },
            next: 0,
        })
    }

    /// Slices in all.
    pub fn slices(&self) -> usize {
        match &self.spec {
            Spec::Map(r) if !self.modes.is_empty() => crate::page::design::map_job_slices(r),
            _ => self.modes.len(),
        }
    }

    /// Whether every slice is done.
    pub fn finished(&self) -> bool {
        self.next >= self.slices()
    }

    /// Runs the next slice (one mode) and returns its result message:
    /// `{type: "result", kind, id, key, mode, k, n, data: Float64Array, meta}`
    /// with `meta` a JSON string (`{"error": ...}` when the mode failed).
    /// The second value is what to transfer.
    pub fn step(&mut self, now: impl Fn() -> f64) -> Option<(JsValue, Array)> {
        // A map's slices are of its one scenario.
        let at = if matches!(self.spec, Spec::Map(_)) { 0 } else { self.next };
        if self.finished() {
            return None;
        }
        let (i, sc_json) = self.modes.get(at)?.clone();
        self.next += 1;
        let t0 = now();
        let (data, meta) = match &self.spec {
            Spec::NetLoci { path, from, to, n } => net_locus(&sc_json, path, *from, *to, *n),
            Spec::NetTd => net_td(&sc_json),
            Spec::NetSens { re, im } => net_sens(&sc_json, Complex64::new(*re, *im)),
            Spec::Map(r) => crate::page::design::map_job_slice(r, &sc_json, self.next - 1),
            Spec::Robust(r) => crate::page::design::robust_job(r, &sc_json),
            _ => self.mode_slice(&sc_json),
        };
        // The slow-worker test hook: busy, as a long computation would be.
        while self.delay_ms > 0.0 && now() - t0 < self.delay_ms {}
        let o = message("result", &self.kind, self.id, &self.key);
        set(&o, "mode", i as f64);
        set(&o, "k", self.next as f64);
        set(&o, "n", self.slices() as f64);
        let arr = Float64Array::new_with_length(data.len() as u32);
        arr.copy_from(&data);
        set(&o, "data", &arr);
        set(&o, "meta", meta);
        set(&o, "ms", now() - t0);
        Some((o.into(), Array::of1(&arr.buffer())))
    }

    /// One mode's slice of a `loci` or `td` job.
    fn mode_slice(&self, sc_json: &str) -> (Vec<f64>, String) {
        let sc = Scenario::from_json(sc_json).map_err(|e| e.to_string());
        match (&self.spec, sc) {
            (_, Err(e)) => (Vec::new(), serde_json::json!({ "error": e }).to_string()),
            (Spec::Loci { from, to, n }, Ok(sc)) => match Params::from_scenario(&sc) {
                Ok(p) => encode_locus(&locus(&p, *from, *to, *n)),
                Err(e) => (Vec::new(), serde_json::json!({ "error": e.to_string() }).to_string()),
            },
            (Spec::Td, Ok(sc)) => encode_td(&sc),
            (Spec::NetLoci { .. } | Spec::NetTd | Spec::NetSens { .. } | Spec::Map(_) | Spec::Robust(_), Ok(_)) => {
                (Vec::new(), r#"{"error":"not a mode job"}"#.into())
            }
        }
    }
}

/// A network's locus over one parameter path, encoded as a mode's locus
/// (`zgs` holding the parameter's values).
fn net_locus(spec_json: &str, path: &str, from: f64, to: f64, n: usize) -> (Vec<f64>, String) {
    match NetworkSpec::from_json(spec_json) {
        Err(e) => (Vec::new(), serde_json::json!({ "error": e.to_string() }).to_string()),
        Ok(spec) => {
            let m = PathModel { spec: &spec, path };
            encode_locus(&locus_model(&m, from, to, n, relative_tol(from, to)))
        }
    }
}

/// A network run: `[n_devices, then per sample t and per device p, q, |v|,
/// omega]`, the device names, where it stopped and what the run shows as
/// JSON.
fn net_td(spec_json: &str) -> (Vec<f64>, String) {
    let run = NetworkSpec::from_json(spec_json).map_err(|e| e.to_string()).and_then(|spec| {
        let opts = SimOptions::from_spec(&spec);
        simulate_network(&spec, &opts).map_err(|e| e.to_string()).map(|run| {
            let rep = analyse_network(&run, &opts);
            (run, rep)
        })
    });
    match run {
        Err(e) => (Vec::new(), serde_json::json!({ "error": e }).to_string()),
        Ok((run, rep)) => {
            let nd = run.devices.len();
            let mut d = Vec::with_capacity(1 + run.samples.len() * (1 + 4 * nd));
            d.push(nd as f64);
            for s in &run.samples {
                d.push(s.t);
                for x in &s.devices {
                    d.extend_from_slice(&[x.p, x.q, x.v, x.w]);
                }
            }
            let osc: Vec<_> = rep
                .oscillations
                .iter()
                .map(|o| serde_json::json!({"device": o.device, "osc": o.oscillation}))
                .collect();
            let meta = serde_json::json!({
                "devices": run.devices,
                "diverged": run.diverged.as_ref().map(|d| d.to_string()),
                "diverged_at": run.diverged.as_ref().map(|d| d.t),
                "diverged_device": run.diverged.as_ref().and_then(|d| d.device.clone()),
                "linear_stable": rep.linear_stable,
                "linear_rightmost": rep.linear_rightmost,
                "after_error": rep.after_error,
                "oscillations": osc,
                "t_step": rep.t_step,
            });
            (d, meta.to_string())
        }
    }
}

/// The parameters of a network ranked by how much they move eigenvalue
/// `lambda`: `{"lambda": [re, im], "ranked": [{param, re_scaled,
/// direction}], "skipped": n}` (the top ten).
fn net_sens(spec_json: &str, lambda: Complex64) -> (Vec<f64>, String) {
    let res = NetworkSpec::from_json(spec_json)
        .map_err(|e| e.to_string())
        .and_then(|spec| network_sensitivities(&spec, &[lambda]).map_err(|e| e.to_string()));
    let meta = match res.as_ref().map(|m| m.first()) {
        Ok(Some(m)) => {
            let ranked: Vec<_> = m
                .ranked()
                .into_iter()
                .take(10)
                .map(|r| serde_json::json!({"param": r.param, "re_scaled": r.re_scaled, "direction": r.direction}))
                .collect();
            serde_json::json!({"lambda": m.lambda, "ranked": ranked, "skipped": m.skipped.len()})
        }
        Ok(None) => serde_json::json!({"error": "no mode to rank parameters for"}),
        Err(e) => serde_json::json!({ "error": e }),
    };
    (Vec::new(), meta.to_string())
}

/// A network run as the page shows it.
#[derive(Clone, Debug)]
pub struct NetTdResult {
    pub devices: Vec<String>,
    pub t: Vec<f64>,
    /// `[device][sample] = [p, q, |v|, omega]` (pu of the device's rating,
    /// rad/s).
    pub series: Vec<Vec<[f64; 4]>>,
    pub meta: serde_json::Value,
}

/// The run of a `net-td` result, or its error.
pub fn decode_net_td(data: &[f64], meta: &str) -> Result<NetTdResult, String> {
    let m: serde_json::Value = serde_json::from_str(meta).map_err(|e| e.to_string())?;
    if let Some(e) = m.get("error").and_then(|e| e.as_str()) {
        return Err(e.to_string());
    }
    let devices: Vec<String> = serde_json::from_value(m["devices"].clone()).unwrap_or_default();
    let nd = data.first().copied().unwrap_or(0.0) as usize;
    if nd != devices.len() {
        return Err("a malformed network run from the worker".into());
    }
    let mut t = Vec::new();
    let mut series = vec![Vec::new(); nd];
    for c in data.get(1..).unwrap_or(&[]).chunks_exact(1 + 4 * nd) {
        t.push(c[0]);
        for (k, s) in series.iter_mut().enumerate() {
            let b = 1 + 4 * k;
            s.push([c[b], c[b + 1], c[b + 2], c[b + 3]]);
        }
    }
    Ok(NetTdResult { devices, t, series, meta: m })
}

/// A locus as numbers (`[n_zg, zg..., n_branches, per branch its n_zg (re,
/// im) pairs, NaN where the point did not solve]`) and the rest as JSON.
fn encode_locus(l: &Locus) -> (Vec<f64>, String) {
    let mut d = Vec::with_capacity(2 + l.zgs.len() * (1 + 2 * l.branches.len()));
    d.push(l.zgs.len() as f64);
    d.extend_from_slice(&l.zgs);
    d.push(l.branches.len() as f64);
    for b in &l.branches {
        for k in 0..l.zgs.len() {
            match b.get(k).copied().flatten() {
                Some(z) => d.extend_from_slice(&[z.re, z.im]),
                None => d.extend_from_slice(&[f64::NAN, f64::NAN]),
            }
        }
    }
    let crossings: Vec<_> = l
        .crossings
        .iter()
        .map(|c| serde_json::json!({"zg": c.zg, "f": c.freq_hz, "above": c.unstable_above, "states": c.states}))
        .collect();
    let meta = serde_json::json!({
        "crossings": crossings,
        "ends": [l.stable_ends.0, l.stable_ends.1],
        "failed": l.failed,
        "first_error": l.first_error,
    });
    (d, meta.to_string())
}

/// The locus of a result message, or the mode's error.
pub fn decode_locus(data: &[f64], meta: &str) -> Result<Locus, String> {
    let m: serde_json::Value = serde_json::from_str(meta).map_err(|e| e.to_string())?;
    if let Some(e) = m.get("error").and_then(|e| e.as_str()) {
        return Err(e.to_string());
    }
    let bad = || "a malformed locus from the worker".to_string();
    let nz = *data.first().ok_or_else(bad)? as usize;
    let zgs = data.get(1..1 + nz).ok_or_else(bad)?.to_vec();
    let nb = *data.get(1 + nz).ok_or_else(bad)? as usize;
    let body = data.get(2 + nz..2 + nz + nb * nz * 2).ok_or_else(bad)?;
    let branches = body
        .chunks_exact(2 * nz.max(1))
        .map(|b| b.chunks_exact(2).map(|p| (!p[0].is_nan()).then(|| Complex64::new(p[0], p[1]))).collect())
        .collect();
    let crossings = m["crossings"]
        .as_array()
        .map(|cs| {
            cs.iter()
                .map(|c| Crossing {
                    zg: c["zg"].as_f64().unwrap_or(f64::NAN),
                    freq_hz: c["f"].as_f64().unwrap_or(f64::NAN),
                    unstable_above: c["above"].as_bool().unwrap_or(false),
                    states: serde_json::from_value(c["states"].clone()).unwrap_or_default(),
                })
                .collect()
        })
        .unwrap_or_default();
    Ok(Locus {
        zgs,
        branches,
        crossings,
        stable_ends: (m["ends"][0].as_bool(), m["ends"][1].as_bool()),
        failed: m["failed"].as_u64().unwrap_or(0) as usize,
        first_error: m["first_error"].as_str().map(str::to_string),
    })
}

/// A time-domain run as the page shows it: the samples, where it stopped
/// early (s, why), and its note (HTML, from [`super::app`]'s `td_note`).
#[derive(Clone, Debug)]
pub struct TdResult {
    pub samples: Vec<Sample>,
    pub diverged_at: Option<f64>,
    pub note: String,
}

fn encode_td(sc: &Scenario) -> (Vec<f64>, String) {
    let run = Params::from_scenario(sc).map_err(|e| e.to_string()).and_then(|p| {
        let opts = SimOptions::from_scenario(sc);
        simulate(&p, &opts).map_err(|e| e.to_string()).map(|run| {
            let rep = analyse(&run, &opts);
            (run, rep)
        })
    });
    match run {
        Err(e) => (Vec::new(), serde_json::json!({ "error": e }).to_string()),
        Ok((run, rep)) => {
            let mut d = Vec::with_capacity(run.samples.len() * SAMPLE_F64);
            for s in &run.samples {
                d.extend_from_slice(&[s.t, s.p, s.q, s.v_pcc, s.w, s.delta]);
                d.extend_from_slice(&s.il_dq);
                d.extend_from_slice(&s.ig_dq);
                d.extend_from_slice(&s.vc_dq);
                d.extend_from_slice(&s.il_abc);
                d.extend_from_slice(&s.ig_abc);
                d.extend_from_slice(&s.vc_abc);
            }
            let note = td_note_for(sc, &run, &rep);
            (d, serde_json::json!({"diverged_at": run.diverged.as_ref().map(|d| d.t), "note": note}).to_string())
        }
    }
}

fn td_note_for(sc: &Scenario, run: &SimRun, rep: &SimReport) -> String {
    let name = sc.mode.name().unwrap_or("mode");
    super::app::td_note(name, run, rep)
}

/// The run of a result message, or the mode's error.
pub fn decode_td(data: &[f64], meta: &str) -> Result<TdResult, String> {
    let m: serde_json::Value = serde_json::from_str(meta).map_err(|e| e.to_string())?;
    if let Some(e) = m.get("error").and_then(|e| e.as_str()) {
        return Err(e.to_string());
    }
    let samples = data
        .chunks_exact(SAMPLE_F64)
        .map(|c| Sample {
            t: c[0],
            p: c[1],
            q: c[2],
            v_pcc: c[3],
            w: c[4],
            delta: c[5],
            il_dq: [c[6], c[7]],
            ig_dq: [c[8], c[9]],
            vc_dq: [c[10], c[11]],
            il_abc: [c[12], c[13], c[14]],
            ig_abc: [c[15], c[16], c[17]],
            vc_abc: [c[18], c[19], c[20]],
        })
        .collect();
    Ok(TdResult { samples, diverged_at: m["diverged_at"].as_f64(), note: m["note"].as_str().unwrap_or("").to_string() })
}

/// The numbers of a result message.
pub fn result_data(msg: &JsValue) -> Vec<f64> {
    get(msg, "data").dyn_into::<Float64Array>().map(|a| a.to_vec()).unwrap_or_default()
}
