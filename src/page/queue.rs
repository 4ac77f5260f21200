//! The job queue and the page's view of its jobs, without the browser.
//!
//! [`JobQueue`] is where jobs wait to run, in the worker or (when no worker
//! could be made) on the page: a job superseded by a newer one of the same
//! [`JobKind`], or cancelled, is dropped at the next slice boundary; the most
//! urgent kind ([`JobKind::rank`]) runs first, one slice at a time, and a
//! job keeps running until it is finished or superseded.
//!
//! [`Posted`] is the page's side: the current job of each kind, the ids it
//! hands out and the staleness check (a result is used only when it is of
//! the kind's current job and its key is the key of the page's state now;
//! anything else is counted and dropped).

use super::jobs::{FromWorker, Job, JobKind, JobSpec, Slice};
use std::collections::BTreeMap;

/// Jobs waiting to run.
#[derive(Debug, Default)]
pub struct JobQueue {
    jobs: Vec<Job>,
    /// Per kind, the id below which jobs are dropped (the newest job's id,
    /// or just above a cancelled one).
    latest: BTreeMap<JobKind, f64>,
    /// No slice runs before this time (ms on the queue's clock): see
    /// [`Self::hold`].
    held_until: f64,
    /// No slice of a kind that waits for the input to stop
    /// ([`JobKind::waits_for_input`]) runs before this time: see
    /// [`Self::hold_background`].
    background_held_until: f64,
}

/// What one [`JobQueue::run_slice`] did.
#[derive(Debug, Default)]
pub struct Pumped {
    /// One [`FromWorker::Cancelled`] per job dropped.
    pub cancelled: Vec<FromWorker>,
    /// The slice run, if any job was left.
    pub slice: Option<Slice>,
    /// [`FromWorker::Done`] when that slice was its job's last.
    pub done: Option<FromWorker>,
}

impl JobQueue {
    /// Queues `job`; it supersedes every older job of its kind.
    pub fn push(&mut self, job: Job) {
        let l = self.latest.entry(job.kind()).or_insert(f64::NEG_INFINITY);
        *l = l.max(job.id);
        self.jobs.push(job);
    }

    /// Drops every job of `kind` up to and including `id`.
    pub fn cancel(&mut self, kind: JobKind, id: f64) {
        let l = self.latest.entry(kind).or_insert(f64::NEG_INFINITY);
        *l = l.max(id + 0.5);
    }

    /// Runs no slice before `until` (ms on the queue's clock; a later hold
    /// extends it). The page holds its pool's helpers while the user moves
    /// a control: two workers computing a map beside the page's main thread
    /// on two cores doubled the inputs' time (measured: kpi drag p95 13.5
    /// -> 38.5 ms), so the map's other parts wait for the moves to stop.
    pub fn hold(&mut self, until: f64) {
        self.held_until = self.held_until.max(until);
    }

    /// Runs no slice of a map or robust range (the kinds that
    /// [`JobKind::waits_for_input`]) before `until`; loci and runs go on.
    /// The page's first worker holds so during a run of inputs
    /// ([`HelperHold::continues_a_run`]): its map part beside the loci, the
    /// page and the browser's compositor asked more of two cores than they
    /// have (a trace of fifty preset changes, one a frame: the workers' CPU
    /// 1.3 s of 2 s, 0.25 s with the hold).
    pub fn hold_background(&mut self, until: f64) {
        self.background_held_until = self.background_held_until.max(until);
    }

    /// Whether the background hold lets `job` run a slice at `now` (the
    /// whole-queue hold is the pump's to check, through [`Self::held_for`]).
    fn may_run(&self, job: &Job, now: f64) -> bool {
        now >= self.background_held_until || !job.kind().waits_for_input()
    }

    /// How much longer the queue is held at `now`, ms (`None`: it is not,
    /// or a job it holds no more is waiting).
    pub fn held_for(&self, now: f64) -> Option<f64> {
        if now < self.held_until {
            return Some(self.held_until - now);
        }
        let only_background = !self.jobs.is_empty() && self.jobs.iter().all(|j| !self.may_run(j, now));
        only_background.then_some(self.background_held_until - now)
    }

    /// Whether no job waits.
    pub fn is_empty(&self) -> bool {
        self.jobs.is_empty()
    }

    /// Drops the superseded and cancelled jobs, then runs one slice of the
    /// most urgent job left (the first queued among equals; a job under way
    /// stays first); `now` is a clock in ms.
    pub fn run_slice(&mut self, now: impl Fn() -> f64) -> Pumped {
        let latest = &self.latest;
        let (keep, gone): (Vec<Job>, Vec<Job>) =
            std::mem::take(&mut self.jobs).into_iter().partition(|j| latest.get(&j.kind()).is_none_or(|&l| j.id >= l));
        self.jobs = keep;
        let cancelled =
            gone.into_iter().map(|j| FromWorker::Cancelled { kind: j.kind(), id: j.id, key: j.key }).collect();
        let t = now();
        let runnable = (0..self.jobs.len()).filter(|&i| self.may_run(&self.jobs[i], t));
        let Some(best) = runnable.min_by_key(|&i| self.jobs[i].kind().rank()) else {
            return Pumped { cancelled, ..Default::default() };
        };
        let mut job = self.jobs.remove(best);
        let t0 = now();
        let slice = job.step(&now);
        let done = job.finished().then(|| FromWorker::Done {
            kind: job.kind(),
            id: job.id,
            key: job.key.clone(),
            ms: now() - t0,
            memory: None,
        });
        if done.is_none() {
            self.jobs.insert(0, job);
        }
        Pumped { cancelled, slice, done }
    }
}

/// When the page tells its workers to hold: the helpers wholly
/// ([`JobQueue::hold`]) on every input, the first worker its maps
/// ([`JobQueue::hold_background`]) on an input that continues a run, each
/// for [`Self::HOLD_MS`] from it but not more often than every
/// [`Self::EVERY_MS`] (a drag at 60 inputs a second sends one in three);
/// and whether the inputs are in a run now (the page's map posts wait).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct HelperHold {
    last_sent: Option<f64>,
    /// When the last input came, ms.
    last_input: Option<f64>,
    /// Whether that input continued a run ([`Self::continues_a_run`]).
    in_run: bool,
}

impl HelperHold {
    /// How long a hold lasts after the input that sent it, ms: the gap
    /// between a drag's inputs (16 ms a frame) and then some, so that a
    /// drag holds throughout while a lone move costs the map little.
    pub const HOLD_MS: f64 = 150.0;
    /// Least time between two holds sent, ms.
    pub const EVERY_MS: f64 = 50.0;

    /// An input at `now` (ms): whether it continues a run of inputs (the
    /// one before came less than [`Self::HOLD_MS`] ago: a drag, keys held,
    /// presets stepped through). Only then does the first worker hold its
    /// map and robust parts ([`JobQueue::hold_background`]): a lone move
    /// gets its map at once, a drag leaves the cores to the page.
    pub fn continues_a_run(&mut self, now: f64) -> bool {
        let run = self.last_input.is_some_and(|t| now - t < Self::HOLD_MS);
        self.last_input = Some(now);
        self.in_run = run;
        run
    }

    /// Whether the latest input continued a run: the page then waits to
    /// post the map and robust jobs it calls for until the run ends
    /// ([`Self::quiet_for`]), since the workers would hold them anyway and
    /// the next input supersedes them.
    pub fn in_run(&self) -> bool {
        self.in_run
    }

    /// How long until the run of inputs counts as ended at `now`, ms
    /// (`None`: it has: no input for [`Self::HOLD_MS`]).
    pub fn quiet_for(&self, now: f64) -> Option<f64> {
        let left = self.last_input.map_or(0.0, |t| t + Self::HOLD_MS - now);
        (left > 0.0).then_some(left)
    }

    /// An input at `now` (ms): whether to send a hold of [`Self::HOLD_MS`].
    pub fn on_input(&mut self, now: f64) -> bool {
        let due = self.last_sent.is_none_or(|t| now - t >= Self::EVERY_MS);
        if due {
            self.last_sent = Some(now);
        }
        due
    }
}

/// The page's newest job of one kind and how far it got.
#[derive(Clone, Debug)]
pub struct Current {
    pub job: Job,
    /// When it was posted, ms on the page's clock.
    pub posted_at: f64,
    /// Fresh slices taken.
    pub got: usize,
    pub done: bool,
}

/// The page's jobs: ids, the current job per kind, and counters.
#[derive(Debug)]
pub struct Posted {
    next_id: f64,
    current: BTreeMap<JobKind, Current>,
    /// Results dropped as stale.
    pub stale_dropped: u64,
    /// Jobs the worker dropped unfinished.
    pub cancelled: u64,
    /// Fresh results taken.
    pub results: u64,
}

impl Default for Posted {
    fn default() -> Self {
        Posted { next_id: 1.0, current: BTreeMap::new(), stale_dropped: 0, cancelled: 0, results: 0 }
    }
}

impl Posted {
    /// A new job, the current one of its kind from now on (posted at `now`,
    /// ms).
    pub fn post(&mut self, key: String, spec: JobSpec, modes: Vec<(usize, String)>, delay_ms: f64, now: f64) -> Job {
        let id = self.next_id;
        self.next_id += 1.0;
        let job = Job { id, key, spec, modes, delay_ms, share: Default::default(), next: 0 };
        self.current.insert(job.kind(), Current { job: job.clone(), posted_at: now, got: 0, done: false });
        job
    }

    /// Forgets the current job of `kind`; its id when it was unfinished
    /// (the worker is to drop it).
    pub fn cancel(&mut self, kind: JobKind) -> Option<f64> {
        self.current.remove(&kind).filter(|c| !c.done).map(|c| c.job.id)
    }

    /// The current job of `kind`.
    pub fn current(&self, kind: JobKind) -> Option<&Current> {
        self.current.get(&kind)
    }

    /// Whether job `id` is the current one of `kind` and unfinished.
    pub fn running(&self, kind: JobKind, id: f64) -> bool {
        self.current.get(&kind).is_some_and(|c| c.job.id == id && !c.done)
    }

    /// Whether the current job of `kind` is for `key` and still running
    /// (asking again would only repeat it).
    pub fn on_its_way(&self, kind: JobKind, key: &str) -> bool {
        self.current.get(&kind).is_some_and(|c| c.job.key == key && !c.done)
    }

    /// Whether the current job of `kind` is for `key` and finished.
    pub fn done_for(&self, kind: JobKind, key: &str) -> bool {
        self.current.get(&kind).is_some_and(|c| c.job.key == key && c.done)
    }

    /// The unfinished current jobs (to hand to a worker that just became
    /// ready, or to the page when there is none).
    pub fn unfinished(&self) -> Vec<Job> {
        self.current.values().filter(|c| !c.done).map(|c| c.job.clone()).collect()
    }

    /// Whether an answer of job `id` of `kind` for `key` is what the page
    /// shows now (`key_now`: the key of the page's state for `kind`, asked
    /// only when the job is current). A stale `result` is counted.
    pub fn fresh(&mut self, kind: JobKind, id: f64, key: &str, result: bool, key_now: impl FnOnce() -> String) -> bool {
        let fresh = self.running(kind, id) && key == key_now();
        if !fresh && result {
            self.stale_dropped += 1;
        }
        fresh
    }

    /// A fresh result of `kind` taken.
    pub fn took(&mut self, kind: JobKind) {
        self.results += 1;
        if let Some(c) = self.current.get_mut(&kind) {
            c.got += 1;
        }
    }

    /// The current job of `kind` finished at `now` (ms): how long it took
    /// since it was posted, its slices and its id.
    pub fn finish(&mut self, kind: JobKind, now: f64) -> Option<(f64, usize, f64)> {
        let c = self.current.get_mut(&kind)?;
        c.done = true;
        Some((now - c.posted_at, c.job.slices(), c.job.id))
    }
}
