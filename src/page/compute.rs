//! What the page asks of the core, per shown mode: the locus over the Zg
//! sweep with its stability boundaries, the modal reading at the current Zg
//! and the admittance curve. Only calls into [`crate::analysis`]; the page
//! calls these on its own thread, the worker's jobs ([`super::jobs`]) in
//! theirs.

use crate::analysis::admittance::{device_admittance, AdmittancePoint};
use crate::analysis::eigen::eigenvalues;
use crate::analysis::modal::{linearise, modes, Linearisation, ModeInfo};
use crate::analysis::sweep::{crossings_model, grid, sweep_model, Branch, SweepModel, ZgModel, CRITICAL_TOL};
use crate::model::params::Params;
use crate::model::small_signal::SmallSignalSystem;
use crate::model::system::InverterSystem;
use num_complex::Complex64;
use serde::{Deserialize, Serialize};

/// A change of stability inside the sweep range.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Crossing {
    /// pu.
    pub zg: f64,
    /// Damped frequency of the crossing mode, Hz (dq frame).
    pub freq_hz: f64,
    /// `true`: unstable for Zg above `zg` (weaker grid); `false`: below.
    pub unstable_above: bool,
    /// Top participating states of the crossing mode.
    pub states: Vec<(String, f64)>,
}

/// The locus of one mode over the sweep.
#[derive(Clone, Debug, Default)]
pub struct Locus {
    /// Zg of each sweep point, ascending, pu.
    pub zgs: Vec<f64>,
    /// Eigenvalue branches (1/s), `None` where the point did not solve.
    pub branches: Vec<Branch>,
    /// Every stability change, ascending in Zg.
    pub crossings: Vec<Crossing>,
    /// Stability at each end (`None`: did not solve).
    pub stable_ends: (Option<bool>, Option<bool>),
    /// Sweep points that did not solve, and the first reason.
    pub failed: usize,
    pub first_error: Option<String>,
}

/// The locus over `n` points of `from..to` (any order; swept ascending),
/// with every stability change bisected by the core.
pub fn locus(params: &Params, from: f64, to: f64, n: usize) -> Locus {
    locus_model(&ZgModel(params), from, to, n, CRITICAL_TOL)
}

/// [`locus`] over any swept parameter, crossings bisected to `tol` (`zgs` then holds its values): a
/// network's line reactance, a device gain, a rating.
pub fn locus_model<M: SweepModel>(m: &M, from: f64, to: f64, n: usize, tol: f64) -> Locus {
    let (lo, hi) = if from <= to { (from, to) } else { (to, from) };
    let zgs = grid(lo, hi, n.max(2));
    let sw = sweep_model(m, &zgs);
    let stab: Vec<Option<bool>> = sw.points.iter().map(|p| p.max_re().map(|r| r < 0.0)).collect();
    let failed = stab.iter().filter(|s| s.is_none()).count();
    let first_error = sw.points.iter().find_map(|p| p.eigenvalues.as_ref().err().map(|e| e.to_string()));
    // Ascending, so "loses stability" means unstable above the crossing.
    let crossings = crossings_model(m, &sw, tol)
        .into_iter()
        .map(|c| Crossing { zg: c.value, freq_hz: c.freq_hz, unstable_above: c.loses_stability, states: c.states })
        .collect();
    Locus {
        zgs,
        branches: sw.branches,
        crossings,
        stable_ends: (stab.first().copied().flatten(), stab.last().copied().flatten()),
        failed,
        first_error,
    }
}

/// The modal reading of a system at its operating point: the single
/// device at the parameters' Zg (`S` = [`InverterSystem`], its one-device
/// case) or a network at the current value of its locus parameter.
#[derive(Clone, Debug)]
pub struct Now<S: SmallSignalSystem = InverterSystem> {
    /// The linearisation the reading is of (the network view cuts its
    /// admittances from it).
    pub lin: Linearisation<S>,
    /// Every eigenvalue, 1/s.
    pub eigs: Vec<Complex64>,
    /// One per eigenvalue with `Im >= 0`, rightmost first, with participation.
    pub modes: Vec<ModeInfo>,
    /// Largest real part of the modes that count (not the reference
    /// mode), 1/s (NaN with no state).
    pub max_re: f64,
}

impl<S: SmallSignalSystem> Now<S> {
    /// The reading of `lin`: its eigenvalues and modes; the error is a
    /// sentence.
    pub fn of(lin: Linearisation<S>) -> Result<Self, String> {
        let eigs = eigenvalues(&lin.a_pu).map_err(|e| e.to_string())?;
        let modes = modes(&lin, &eigs);
        let max_re = max_re_counted(&modes);
        Ok(Now { lin, eigs, modes, max_re })
    }

    /// Every eigenvalue in the open left half plane.
    pub fn stable(&self) -> bool {
        self.max_re < 0.0
    }

    /// The least-damped mode: smallest damping ratio (ties: rightmost),
    /// not the reference mode.
    pub fn least_damped(&self) -> Option<&ModeInfo> {
        self.modes
            .iter()
            .filter(|m| !m.reference)
            .min_by(|a, b| a.damping.total_cmp(&b.damping).then(b.eigenvalue[0].total_cmp(&a.eigenvalue[0])))
    }

    /// The mode nearest `z` (either sign of Im).
    pub fn nearest(&self, z: Complex64) -> Option<&ModeInfo> {
        let zc = Complex64::new(z.re, z.im.abs());
        self.modes.iter().min_by(|a, b| {
            let da = (Complex64::new(a.eigenvalue[0], a.eigenvalue[1]) - zc).norm();
            let db = (Complex64::new(b.eigenvalue[0], b.eigenvalue[1]) - zc).norm();
            da.total_cmp(&db)
        })
    }
}

/// The largest real part of the modes that count for stability (all but
/// the reference mode of a network without an infinite bus), 1/s; NaN
/// with none.
pub fn max_re_counted(modes: &[ModeInfo]) -> f64 {
    modes.iter().filter(|m| !m.reference).map(|m| m.eigenvalue[0]).fold(f64::NAN, f64::max)
}

/// Eigenvalues and modes at the parameters' Zg; the error is a sentence.
pub fn now(params: &Params) -> Result<Now, String> {
    Now::of(linearise(params).map_err(|e| e.to_string())?)
}

/// The device admittance over `freqs` (dq-frame Hz) at the parameters' Zg,
/// with `Zbase` (ohm) for per-unit display.
pub fn admittance(params: &Params, freqs: &[f64]) -> Result<(Vec<AdmittancePoint>, f64), String> {
    let dev = device_admittance(params).map_err(|e| e.to_string())?;
    let zbase = dev.base().zbase;
    Ok((dev.curve(freqs).map_err(|e| e.to_string())?, zbase))
}

/// The last few results of an exact computation, by key (most recent
/// first, at most `cap`): the page keeps each mode's reading and
/// admittance by the scenario they are of, so a state seen again (a preset
/// picked again, a slider dragged back over the positions it passed)
/// takes them from here instead of recomputing.
#[derive(Clone, Debug)]
pub struct Recent<V> {
    cap: usize,
    entries: std::collections::VecDeque<(String, V)>,
}

impl<V: Clone> Recent<V> {
    /// An empty cache of at most `cap` entries (0: it keeps nothing).
    pub fn new(cap: usize) -> Self {
        Recent { cap, entries: std::collections::VecDeque::with_capacity(cap) }
    }

    /// The value for `key`: the cached one (made the most recent), or
    /// `make()`'s, cached (the oldest dropped beyond the capacity).
    pub fn get_or_make(&mut self, key: &str, make: impl FnOnce() -> V) -> V {
        if let Some(k) = self.entries.iter().position(|(ek, _)| ek == key) {
            if let Some(e) = self.entries.remove(k) {
                let v = e.1.clone();
                self.entries.push_front(e);
                return v;
            }
        }
        let v = make();
        if self.cap > 0 {
            self.entries.truncate(self.cap - 1);
            self.entries.push_front((key.to_string(), v.clone()));
        }
        v
    }

    /// How many entries it holds.
    pub fn len(&self) -> usize {
        self.entries.len()
    }

    /// Whether it holds none.
    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::Recent;
    use std::cell::Cell;

    #[test]
    fn a_key_seen_again_is_not_recomputed_and_the_oldest_goes_first() {
        let made = Cell::new(0);
        let mut r = Recent::new(2);
        let get = |r: &mut Recent<String>, k: &str| {
            r.get_or_make(k, || {
                made.set(made.get() + 1);
                format!("value of {k}")
            })
        };
        assert_eq!(get(&mut r, "a"), "value of a");
        assert_eq!(get(&mut r, "b"), "value of b");
        assert_eq!(made.get(), 2);
        // "a" again: from the cache, and now the most recent.
        assert_eq!(get(&mut r, "a"), "value of a");
        assert_eq!(made.get(), 2);
        // A third key drops the least recent ("b"), not "a".
        get(&mut r, "c");
        assert_eq!((made.get(), r.len()), (3, 2));
        get(&mut r, "a");
        assert_eq!(made.get(), 3, "a was kept");
        get(&mut r, "b");
        assert_eq!(made.get(), 4, "b was dropped and is made again");
    }

    #[test]
    fn a_cache_of_no_entries_makes_every_value() {
        let mut r: Recent<u32> = Recent::new(0);
        let mut n = 0;
        for _ in 0..3 {
            r.get_or_make("k", || {
                n += 1;
                n
            });
        }
        assert_eq!(n, 3);
        assert!(r.is_empty());
    }

    #[test]
    fn the_readings_of_one_mode_at_equal_parameters_are_equal() {
        // What the page's cache relies on: the reading and the curve are
        // functions of the parameters alone.
        use crate::model::mode::Mode;
        use crate::model::params::Params;
        use crate::page::state::PageState;
        let st = PageState::from_preset("paper-demo").unwrap();
        let p = Params::from_scenario(&st.scenario(Mode::GFL)).unwrap();
        let q = Params::from_scenario(&st.clone().scenario(Mode::GFL)).unwrap();
        assert_eq!(format!("{p:?}"), format!("{q:?}"));
        let (a, b) = (super::now(&p).unwrap(), super::now(&q).unwrap());
        assert_eq!(a.eigs, b.eigs);
        let mut r = st.clone();
        r.sc.zg += 1e-9;
        let p2 = Params::from_scenario(&r.scenario(Mode::GFL)).unwrap();
        assert_ne!(format!("{p:?}"), format!("{p2:?}"), "the key tells a Zg apart by 1e-9 pu");
    }
}
