//! A map job split over the pool of workers (issue 20): which worker runs
//! which part, when every part is done, and the rows a helper sends before
//! the first worker's coarse grid. The web layer (`web::app::offload`)
//! only carries the messages; the bookkeeping is here, native and tested
//! (`tests/page_pool.rs`).

use crate::page::design::MapSlice;
use crate::page::jobs::{Job, JobKind, Share};

/// The parts of a map job under way: its id, and per part the job copy
/// and the helper it went to (`None`: the first worker), done or not.
pub struct MapParts {
    pub id: f64,
    pub parts: Vec<(Job, Option<usize>, bool)>,
}

impl MapParts {
    /// `job` split over the first worker and the ready helpers `helpers`
    /// (their indices in the pool): part 0 (with the coarse grid) on the
    /// first worker, part `p` on `helpers[p - 1]`.
    pub fn split(job: &Job, helpers: &[usize]) -> MapParts {
        let parts = 1 + helpers.len();
        let parts = (0..parts)
            .map(|part| {
                let j = Job { share: Share { part, parts }, ..job.clone() };
                (j, part.checked_sub(1).map(|h| helpers[h]), false)
            })
            .collect();
        MapParts { id: job.id, parts }
    }

    /// A part of job `id` said done on helper `from` (`None`: the first
    /// worker); whether every part is now done.
    pub fn done(&mut self, id: f64, from: Option<usize>) -> bool {
        if id != self.id {
            return true;
        }
        if let Some(p) = self.parts.iter_mut().find(|p| p.1 == from && !p.2) {
            p.2 = true;
        }
        self.parts.iter().all(|p| p.2)
    }
}

/// The split of the map job under way, per kind that runs on the pool
/// ([`JobKind::on_pool`]: the four-mode map and the network's, which can
/// both be under way when the user switches views).
#[derive(Default)]
pub struct PoolSplits(Vec<(JobKind, MapParts)>);

impl PoolSplits {
    /// The split of `kind`'s job, if one was made.
    pub fn of(&self, kind: JobKind) -> Option<&MapParts> {
        self.0.iter().find(|(k, _)| *k == kind).map(|(_, p)| p)
    }

    /// `kind`'s split from now on.
    pub fn set(&mut self, kind: JobKind, parts: MapParts) {
        self.0.retain(|(k, _)| *k != kind);
        self.0.push((kind, parts));
    }

    /// A part of `kind`'s job `id` said done on helper `from` (`None`: the
    /// first worker); whether every part is now done (true for a job that
    /// was not split).
    pub fn done(&mut self, kind: JobKind, id: f64, from: Option<usize>) -> bool {
        self.0.iter_mut().find(|(k, _)| *k == kind).is_none_or(|(_, p)| p.done(id, from))
    }

    /// Every split's parts (to hand a failed helper's on).
    pub fn parts_mut(&mut self) -> impl Iterator<Item = &mut (Job, Option<usize>, bool)> {
        self.0.iter_mut().flat_map(|(_, p)| p.parts.iter_mut())
    }

    pub fn clear(&mut self) {
        self.0.clear();
    }
}

/// Rows of a map job that a helper sent before the first worker's coarse
/// grid: they wait for it, as the coarse grid is what shows first.
#[derive(Default)]
pub struct EarlyRows(Vec<(JobKind, f64, MapSlice)>);

impl EarlyRows {
    /// Keeps `slice` of `kind`'s job `id` (and drops any older job's).
    pub fn keep(&mut self, kind: JobKind, id: f64, slice: MapSlice) {
        self.0.retain(|(k, j, _)| *k != kind || *j == id);
        self.0.push((kind, id, slice));
    }

    /// Whether rows of `kind` wait.
    pub fn any(&self, kind: JobKind) -> bool {
        self.0.iter().any(|(k, _, _)| *k == kind)
    }

    /// The rows of `kind`'s job `id`, taken (an older job's are dropped).
    pub fn take(&mut self, kind: JobKind, id: f64) -> Vec<MapSlice> {
        let (mine, rest): (Vec<_>, Vec<_>) = std::mem::take(&mut self.0).into_iter().partition(|(k, _, _)| *k == kind);
        self.0 = rest;
        mine.into_iter().filter(|(_, j, _)| *j == id).map(|(_, _, s)| s).collect()
    }
}
