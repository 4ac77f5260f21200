//! The worker protocol: what the page hands to its Web Worker and what comes
//! back, as plain Rust (the transport is in `web/worker.rs` and
//! `web/app/offload.rs`), and the code that runs a job, one slice at a time.
//!
//! A job is a [`Job`]: an id (increasing; a newer job of the same
//! [`JobKind`] supersedes every older one, see [`super::queue`]), the key of
//! the page state it is for, a [`JobSpec`] (what to compute, tagged by its
//! kind) and one scenario or network (JSON) per mode index. Each slice
//! answers with a [`Slice`]: a small [`SliceHead`] whose [`JobResult`] is
//! tagged by the same kind, and the slice's numbers (`data`, carried beside
//! the header in one `Float64Array` that is transferred, not copied).
//! Messages between page and worker are [`ToWorker`] and [`FromWorker`]
//! (serde, `type`-tagged); the same [`Job::step`] runs in the worker and, when
//! no worker could be started, in timer slices on the page itself.
//!
//! The kinds: `loci` (the locus and every stability boundary over the Zg
//! sweep, one slice per mode), `td` (the nonlinear run through the grid
//! step, one slice per mode), `net-loci` and `net-td` (the network's locus
//! over one parameter and its run, one slice), `map` (a stability map: a
//! coarse slice, then slices of rows), `robust` (a robust range, one slice)
//! `net-sens` (the parameters ranked by how much they move one
//! eigenvalue, one slice), and `net-map` and `net-robust` (the network
//! view's map, sliced as `map`, and its robust range). A new kind is a new [`JobSpec`] variant with its
//! [`JobResult`]; the compiler then names every place that must handle it.

use super::compute::{locus, locus_model, Crossing, Locus};
use super::design::{MapRequest, MapSlice, RobustRequest};
use super::design_view::{pole_sens, PoleSens};
use super::network::map_request::{NetMapRequest, NetRobustRequest};
use super::run::{run_network, run_scenario, TdHead};
use crate::analysis::network::modal::PathModel;
use crate::analysis::sensitivity::network_sensitivities;
use crate::analysis::sweep::relative_tol;
use crate::model::network::NetworkSpec;
use crate::model::params::Params;
use crate::model::scenario::Scenario;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// Ranked parameters a `net-sens` job returns.
pub const NET_SENS_TOP: usize = 10;

/// The kind of a job: what it computes, which view shows it and how urgent
/// it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum JobKind {
    Loci,
    Td,
    NetLoci,
    NetTd,
    Map,
    Robust,
    NetSens,
    NetMap,
    NetRobust,
    /// The parameters ranked for the four-mode view's selected pole.
    Sens,
}

impl JobKind {
    /// Every kind.
    pub const ALL: [JobKind; 10] = [
        JobKind::Sens,
        JobKind::Loci,
        JobKind::Td,
        JobKind::NetLoci,
        JobKind::NetTd,
        JobKind::Map,
        JobKind::Robust,
        JobKind::NetSens,
        JobKind::NetMap,
        JobKind::NetRobust,
    ];

    /// Priority: lower runs first. What the user is looking at first: the
    /// selected pole's ranking (one slice of a few ms, so it follows a drag
    /// that keeps superseding the loci), the loci (the pole map), then
    /// maps, robust ranges and the network's rankings, the time-domain
    /// runs, and last the network's map and robust range (a network map
    /// takes seconds: it must not hold up the network's run).
    pub fn rank(self) -> u8 {
        match self {
            JobKind::Sens => 0,
            JobKind::Loci | JobKind::NetLoci => 1,
            JobKind::Map | JobKind::Robust | JobKind::NetSens => 2,
            JobKind::Td | JobKind::NetTd => 3,
            JobKind::NetMap | JobKind::NetRobust => 4,
        }
    }

    /// Whether the kind waits while the user moves a control
    /// ([`crate::page::queue::JobQueue::hold_background`]): the maps and
    /// robust ranges, which take hundreds of ms and are restarted by the
    /// next move anyway; loci, runs and rankings do not wait.
    pub fn waits_for_input(self) -> bool {
        matches!(self, JobKind::Map | JobKind::Robust | JobKind::NetMap | JobKind::NetRobust)
    }

    /// Whether a job of the kind is split over the pool's workers (the
    /// maps: thousands of independent cells; everything else runs on the
    /// first worker).
    pub fn on_pool(self) -> bool {
        matches!(self, JobKind::Map | JobKind::NetMap)
    }

    /// The kind's name on the wire (`net-loci`, ...).
    pub fn name(self) -> &'static str {
        match self {
            JobKind::Loci => "loci",
            JobKind::Td => "td",
            JobKind::NetLoci => "net-loci",
            JobKind::NetTd => "net-td",
            JobKind::Map => "map",
            JobKind::Robust => "robust",
            JobKind::NetSens => "net-sens",
            JobKind::NetMap => "net-map",
            JobKind::NetRobust => "net-robust",
            JobKind::Sens => "sens",
        }
    }
}

/// What a job computes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum JobSpec {
    /// The locus over `n` points of Zg `from..to` (pu) and its boundaries.
    Loci { from: f64, to: f64, n: usize },
    /// The time-domain run of each mode's scenario.
    Td,
    /// A network's locus over `n` points of parameter `path` from `from` to
    /// `to` (the parameter's units), and its stability boundaries.
    NetLoci { path: String, from: f64, to: f64, n: usize },
    /// A network's run through its `step`.
    NetTd,
    /// A stability map over the job's one scenario.
    Map { req: MapRequest },
    /// A robust range over the job's one scenario.
    Robust { req: RobustRequest },
    /// The parameters ranked by how much they move the network's eigenvalue
    /// `re + j im` (1/s, rad/s).
    NetSens { re: f64, im: f64 },
    /// A stability map over the job's one network.
    NetMap { req: NetMapRequest },
    /// A robust range over the job's one network.
    NetRobust { req: NetRobustRequest },
    /// The sensitivities of the job's one scenario's eigenvalue nearest
    /// `re + j im` (1/s, rad/s), for the four-mode view's ranking.
    Sens { re: f64, im: f64 },
}

impl JobSpec {
    /// The spec's kind.
    pub fn kind(&self) -> JobKind {
        match self {
            JobSpec::Loci { .. } => JobKind::Loci,
            JobSpec::Td => JobKind::Td,
            JobSpec::NetLoci { .. } => JobKind::NetLoci,
            JobSpec::NetTd => JobKind::NetTd,
            JobSpec::Map { .. } => JobKind::Map,
            JobSpec::Robust { .. } => JobKind::Robust,
            JobSpec::NetSens { .. } => JobKind::NetSens,
            JobSpec::NetMap { .. } => JobKind::NetMap,
            JobSpec::NetRobust { .. } => JobKind::NetRobust,
            JobSpec::Sens { .. } => JobKind::Sens,
        }
    }
}

/// One job: an id (increasing), the key of the page state it is for, what
/// to compute, and one scenario (or network) JSON per mode index.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Job {
    pub id: f64,
    pub key: String,
    pub spec: JobSpec,
    pub modes: Vec<(usize, String)>,
    /// Test hook: extra busy time per slice, ms (a slow worker).
    pub delay_ms: f64,
    /// Which of the job's slices this copy runs (a map split over a pool
    /// of workers); [`Share::WHOLE`] runs them all.
    #[serde(default)]
    pub share: Share,
    /// Slices done (of this share).
    #[serde(skip)]
    pub next: usize,
}

/// A part of a job's slices, for one worker of a pool: part `part` of
/// `parts`. The slices are dealt out in order, each to the part with the
/// least work so far (a map's coarse first slice weighs its cells against a
/// slice of rows), so the parts finish together and every part's slices
/// interleave with the others' across the grid.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Share {
    pub part: usize,
    pub parts: usize,
}

impl Share {
    /// The whole job, on one worker.
    pub const WHOLE: Share = Share { part: 0, parts: 1 };

    /// The slices (indices into `weights`) this part runs, in order.
    pub fn deal(self, weights: &[f64]) -> Vec<usize> {
        let parts = self.parts.max(1);
        let mut load = vec![0.0; parts];
        let mut mine = vec![];
        for (k, &w) in weights.iter().enumerate() {
            // The least-loaded part, the first among equals.
            let p = (0..parts).fold(0, |b, p| if load[p] < load[b] { p } else { b });
            load[p] += w;
            if p == self.part {
                mine.push(k);
            }
        }
        mine
    }
}

impl Default for Share {
    fn default() -> Self {
        Share::WHOLE
    }
}

/// Where a job's slices stopped because the input was unusable, or a
/// result: the model's error as a sentence.
pub type Outcome<T> = Result<T, String>;

/// The part of a locus that is not its numbers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LocusHead {
    pub crossings: Vec<Crossing>,
    pub ends: (Option<bool>, Option<bool>),
    pub failed: usize,
    pub first_error: Option<String>,
}

/// One ranked parameter of a `net-sens` result.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ranked {
    /// The network path.
    pub param: String,
    /// `Re(p d lambda / dp)`, 1/s.
    pub re_scaled: f64,
    /// What to do with it (a sentence).
    pub direction: String,
}

/// The ranking of a `net-sens` job.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Ranking {
    /// The eigenvalue ranked for, `[re, im]` 1/s.
    pub lambda: [f64; 2],
    /// The top [`NET_SENS_TOP`], largest first.
    pub ranked: Vec<Ranked>,
    /// Parameters with no derivative.
    pub skipped: usize,
}

/// What one slice produced, tagged by its job's kind: everything but the
/// slice's numbers (those travel beside it; see each kind's decoder).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum JobResult {
    /// A mode's locus ([`decode_locus`]).
    Loci {
        locus: Outcome<LocusHead>,
    },
    /// A mode's run ([`super::run::decode_td`]).
    Td {
        run: Outcome<TdHead>,
    },
    /// The network's locus ([`decode_locus`]).
    NetLoci {
        locus: Outcome<LocusHead>,
    },
    /// The network's run ([`super::run::decode_td`]).
    NetTd {
        run: Outcome<TdHead>,
    },
    /// A map slice ([`MapSlice::decode`] of the numbers), or why not.
    Map {
        error: Option<String>,
    },
    /// The robust intervals (`[lo, hi, lo, hi, ...]`, control units), or
    /// why not.
    Robust {
        error: Option<String>,
    },
    NetSens {
        ranking: Outcome<Ranking>,
    },
    /// A network map slice ([`MapSlice::decode`] of the numbers), or why
    /// not.
    NetMap {
        error: Option<String>,
    },
    /// The network's robust intervals (`[lo, hi, ...]`, the path's units),
    /// or why not.
    NetRobust {
        error: Option<String>,
    },
    /// The selected pole's sensitivities, or why not.
    Sens {
        sens: Outcome<PoleSens>,
    },
}

impl JobResult {
    /// The kind of the job this came from.
    pub fn kind(&self) -> JobKind {
        match self {
            JobResult::Loci { .. } => JobKind::Loci,
            JobResult::Td { .. } => JobKind::Td,
            JobResult::NetLoci { .. } => JobKind::NetLoci,
            JobResult::NetTd { .. } => JobKind::NetTd,
            JobResult::Map { .. } => JobKind::Map,
            JobResult::Robust { .. } => JobKind::Robust,
            JobResult::NetSens { .. } => JobKind::NetSens,
            JobResult::NetMap { .. } => JobKind::NetMap,
            JobResult::NetRobust { .. } => JobKind::NetRobust,
            JobResult::Sens { .. } => JobKind::Sens,
        }
    }
}

/// The header of one slice's answer.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SliceHead {
    pub id: f64,
    pub key: String,
    /// The mode index the slice is of.
    pub mode: usize,
    /// Slices done, of `n`.
    pub k: usize,
    pub n: usize,
    /// The slice's own time, ms.
    pub ms: f64,
    pub result: JobResult,
}

/// One slice's answer: the header and the numbers.
#[derive(Clone, Debug, PartialEq)]
pub struct Slice {
    pub head: SliceHead,
    pub data: Vec<f64>,
}

/// A message from the page to the worker.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum ToWorker {
    /// Run this job (superseding the older ones of its kind).
    Job(Job),
    /// Drop every job of `kind` up to `id` (nothing shows it any more).
    Cancel { kind: JobKind, id: f64 },
    /// Run no slice for `ms` from now (a pool helper while the user moves
    /// a control: [`crate::page::queue::JobQueue::hold`]); with
    /// `background_only`, no slice of a map or robust range (the first
    /// worker: [`crate::page::queue::JobQueue::hold_background`]).
    Hold {
        ms: f64,
        #[serde(default)]
        background_only: bool,
    },
    /// These messages, in order: what the page had for this worker after
    /// one input (a hold, a loci job, a ranking job...), in one
    /// `postMessage`, so that the worker is woken once per input, not once
    /// per message.
    Batch { all: Vec<ToWorker> },
}

impl ToWorker {
    /// `msgs` as one message (the one itself when alone).
    pub fn batch(mut msgs: Vec<ToWorker>) -> Option<ToWorker> {
        match msgs.len() {
            0 => None,
            1 => msgs.pop(),
            _ => Some(ToWorker::Batch { all: msgs }),
        }
    }

    /// The messages this one carries, in order (a batch's, flattened).
    pub fn unbatch(self) -> Vec<ToWorker> {
        match self {
            ToWorker::Batch { all } => all.into_iter().flat_map(ToWorker::unbatch).collect(),
            m => vec![m],
        }
    }
}

/// A message from the worker to the page (a [`FromWorker::Result`] comes
/// with its numbers).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "kebab-case")]
pub enum FromWorker {
    /// The worker runs and takes jobs.
    Ready,
    /// The worker could not start (its bootstrap says why).
    Failed { error: String },
    /// A message the worker could not read.
    Rejected { error: String },
    /// A job dropped unfinished (superseded or cancelled).
    Cancelled { kind: JobKind, id: f64, key: String },
    /// One slice's answer.
    Result(SliceHead),
    /// The job's last slice is done (`ms`: that slice's time; `memory`: the
    /// worker's wasm memory, bytes).
    Done { kind: JobKind, id: f64, key: String, ms: f64, memory: Option<f64> },
}

impl Job {
    /// The job's kind.
    pub fn kind(&self) -> JobKind {
        self.spec.kind()
    }

    /// Slices of the whole job, in all shares.
    fn all_slices(&self) -> usize {
        match &self.spec {
            JobSpec::Map { req } if !self.modes.is_empty() => req.slices(),
            JobSpec::NetMap { req } if !self.modes.is_empty() => req.slices(),
            _ => self.modes.len(),
        }
    }

    /// The relative cost of each slice of the whole job (cells, for a map).
    fn weights(&self) -> Vec<f64> {
        let n = self.all_slices();
        let plan = match &self.spec {
            JobSpec::Map { req } => req.plan(),
            JobSpec::NetMap { req } => req.plan(),
            _ => return vec![1.0; n],
        };
        (0..n).map(|k| plan.cells(k) as f64).collect()
    }

    /// The slices of the whole job this share runs, in order.
    pub fn plan(&self) -> Vec<usize> {
        if self.share == Share::WHOLE {
            return (0..self.all_slices()).collect();
        }
        self.share.deal(&self.weights())
    }

    /// Slices in all (of this share).
    pub fn slices(&self) -> usize {
        if self.share == Share::WHOLE {
            self.all_slices()
        } else {
            self.plan().len()
        }
    }

    /// Whether every slice is done.
    pub fn finished(&self) -> bool {
        self.next >= self.slices()
    }

    /// Runs the next slice (one mode, or one part of a map) and returns its
    /// answer; `now` is a clock in ms.
    pub fn step(&mut self, now: impl Fn() -> f64) -> Option<Slice> {
        if self.finished() {
            return None;
        }
        // The slice of the whole job this share's next one is.
        let k = if self.share == Share::WHOLE { self.next } else { *self.plan().get(self.next)? };
        // A map's slices are of its one scenario.
        let at = if matches!(self.spec, JobSpec::Map { .. } | JobSpec::NetMap { .. }) { 0 } else { k };
        let (mode, json) = self.modes.get(at)?.clone();
        self.next += 1;
        let t0 = now();
        let (result, data) = match &self.spec {
            JobSpec::Loci { from, to, n } => {
                let l = Scenario::from_json(&json)
                    .map_err(|e| e.to_string())
                    .and_then(|sc| Params::from_scenario(&sc).map_err(|e| e.to_string()))
                    .map(|p| encode_locus(&locus(&p, *from, *to, *n)));
                let (locus, data) = split(l);
                (JobResult::Loci { locus }, data)
            }
            JobSpec::Td => {
                let (run, data) =
                    split(Scenario::from_json(&json).map_err(|e| e.to_string()).and_then(|sc| run_scenario(&sc)));
                (JobResult::Td { run }, data)
            }
            JobSpec::NetLoci { path, from, to, n } => {
                let l = NetworkSpec::from_json(&json).map_err(|e| e.to_string()).map(|spec| {
                    let m = PathModel { spec: &spec, path };
                    encode_locus(&locus_model(&m, *from, *to, *n, relative_tol(*from, *to)))
                });
                let (locus, data) = split(l);
                (JobResult::NetLoci { locus }, data)
            }
            JobSpec::NetTd => {
                let (run, data) = split(run_network(&json));
                (JobResult::NetTd { run }, data)
            }
            JobSpec::Map { req } => {
                match Scenario::from_json(&json).map_err(|e| e.to_string()).and_then(|sc| req.run_slice(&sc, k)) {
                    Ok(s) => (JobResult::Map { error: None }, s.encode()),
                    Err(e) => (JobResult::Map { error: Some(e) }, Vec::new()),
                }
            }
            JobSpec::Robust { req } => {
                match Scenario::from_json(&json).map_err(|e| e.to_string()).and_then(|sc| req.run(&sc)) {
                    Ok(r) => (JobResult::Robust { error: None }, r.into_iter().flatten().collect()),
                    Err(e) => (JobResult::Robust { error: Some(e) }, Vec::new()),
                }
            }
            JobSpec::NetSens { re, im } => {
                (JobResult::NetSens { ranking: net_sens(&json, Complex64::new(*re, *im)) }, Vec::new())
            }
            JobSpec::Sens { re, im } => {
                let sens = Scenario::from_json(&json)
                    .map_err(|e| e.to_string())
                    .and_then(|sc| pole_sens(&sc, Complex64::new(*re, *im)));
                (JobResult::Sens { sens }, Vec::new())
            }
            JobSpec::NetMap { req } => {
                match NetworkSpec::from_json(&json).map_err(|e| e.to_string()).and_then(|s| req.run_slice(&s, k)) {
                    Ok(s) => (JobResult::NetMap { error: None }, s.encode()),
                    Err(e) => (JobResult::NetMap { error: Some(e) }, Vec::new()),
                }
            }
            JobSpec::NetRobust { req } => {
                match NetworkSpec::from_json(&json).map_err(|e| e.to_string()).and_then(|s| req.run(&s)) {
                    Ok(r) => (JobResult::NetRobust { error: None }, r.into_iter().flatten().collect()),
                    Err(e) => (JobResult::NetRobust { error: Some(e) }, Vec::new()),
                }
            }
        };
        // The slow-worker test hook: busy, as a long computation would be.
        while self.delay_ms > 0.0 && now() - t0 < self.delay_ms {}
        let head = SliceHead {
            id: self.id,
            key: self.key.clone(),
            mode,
            k: self.next,
            n: self.slices(),
            ms: now() - t0,
            result,
        };
        Some(Slice { head, data })
    }
}

/// An outcome of a header and numbers as the header's outcome and the
/// numbers (none on an error).
fn split<H>(r: Outcome<(H, Vec<f64>)>) -> (Outcome<H>, Vec<f64>) {
    match r {
        Ok((h, d)) => (Ok(h), d),
        Err(e) => (Err(e), Vec::new()),
    }
}

/// A locus as its header and its numbers: `[n_zg, zg..., n_branches, per
/// branch its n_zg (re, im) pairs, NaN where the point did not solve]`.
pub fn encode_locus(l: &Locus) -> (LocusHead, Vec<f64>) {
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
    let head = LocusHead {
        crossings: l.crossings.clone(),
        ends: l.stable_ends,
        failed: l.failed,
        first_error: l.first_error.clone(),
    };
    (head, d)
}

/// The locus of a `loci` or `net-loci` answer.
pub fn decode_locus(head: &LocusHead, data: &[f64]) -> Outcome<Locus> {
    let bad = || "a malformed locus from the worker".to_string();
    // Counts bounded by the data itself, so a malformed message cannot
    // overflow the index arithmetic (a NaN or inf count casts to 0 or MAX).
    let count = |v: f64| (v >= 0.0 && v <= data.len() as f64).then_some(v as usize).ok_or_else(bad);
    let nz = count(*data.first().ok_or_else(bad)?)?;
    let zgs = data.get(1..1 + nz).ok_or_else(bad)?.to_vec();
    let nb = count(*data.get(1 + nz).ok_or_else(bad)?)?;
    let len = nb.checked_mul(nz).and_then(|k| k.checked_mul(2)).ok_or_else(bad)?;
    let body = data.get(2 + nz..(2 + nz).checked_add(len).ok_or_else(bad)?).ok_or_else(bad)?;
    let branches = body
        .chunks_exact(2 * nz.max(1))
        .map(|b| b.chunks_exact(2).map(|p| (!p[0].is_nan()).then(|| Complex64::new(p[0], p[1]))).collect())
        .collect();
    Ok(Locus {
        zgs,
        branches,
        crossings: head.crossings.clone(),
        stable_ends: head.ends,
        failed: head.failed,
        first_error: head.first_error.clone(),
    })
}

/// The robust intervals of a `robust` answer's numbers.
pub fn decode_robust(data: &[f64]) -> Vec<[f64; 2]> {
    data.chunks_exact(2).map(|c| [c[0], c[1]]).collect()
}

/// The map slice of a `map` answer's numbers.
pub fn decode_map(data: &[f64]) -> Outcome<MapSlice> {
    MapSlice::decode(data)
}

/// The parameters of a network ranked by how much they move eigenvalue
/// `lambda` (the top [`NET_SENS_TOP`]).
fn net_sens(spec_json: &str, lambda: Complex64) -> Outcome<Ranking> {
    let spec = NetworkSpec::from_json(spec_json).map_err(|e| e.to_string())?;
    let m = network_sensitivities(&spec, &[lambda]).map_err(|e| e.to_string())?;
    let m = m.first().ok_or_else(|| "no mode to rank parameters for".to_string())?;
    let ranked = m
        .ranked()
        .into_iter()
        .take(NET_SENS_TOP)
        .map(|r| Ranked { param: r.param, re_scaled: r.re_scaled, direction: r.direction })
        .collect();
    Ok(Ranking { lambda: m.lambda, ranked, skipped: m.skipped.len() })
}
