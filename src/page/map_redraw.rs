//! When a map card redraws while its slices come in (issue 20).
//!
//! A 100x100 map arrives as a coarse grid and then a hundred one-row
//! slices, one every few milliseconds from a pool of workers. Redrawing the
//! card (the bitmap, the boundary, the progress line, the readout) on every
//! slice kept the page's main thread busy for most of the map's time
//! (285 ms of a 357 ms map on two workers, measured by a CPU profile), and
//! on two cores that is time taken from the workers. So the first slice of
//! a job (the coarse grid: what must show at once) and the job's end draw
//! at once; the rows in between are drawn at most every
//! [`MapRedraw::EVERY_MS`], or [`MapRedraw::SHARE`] times the last draw's
//! time if that is longer (a network map's draw takes 10-20 ms: the card
//! keeps its share of the main thread under a twentieth, which on two
//! cores is time the workers get).

/// What to do with a slice that just went into the cells.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Redraw {
    /// Draw now.
    Now,
    /// Set a timer for this many ms and call [`MapRedraw::on_timer`].
    After(i32),
    /// A timer is already set: nothing to do.
    Waiting,
}

/// The redraw state of one map card.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MapRedraw {
    /// When the card was last drawn, ms (`performance.now()`), and how
    /// long it was till the next draw may come.
    last: Option<(f64, f64)>,
    /// Cells came in that are not drawn yet.
    pending: bool,
    /// A timer is set.
    timer: bool,
}

impl MapRedraw {
    /// Rows coming in are drawn at most this often, ms (ten times a second:
    /// the rows still visibly sweep over the map).
    pub const EVERY_MS: f64 = 100.0;
    /// The gap after a draw is at least this many times the draw's time.
    /// (Ten let a net-ring map's main thread draw for ~0.5 s of its ~3.6 s,
    /// a CPU profile showed, while two workers needed both cores.)
    pub const SHARE: f64 = 20.0;

    /// A slice went into the cells at `now`; `first` when it is its job's
    /// first (the coarse grid, or the first rows of a job without one).
    pub fn on_slice(&mut self, now: f64, first: bool) -> Redraw {
        self.pending = true;
        let due = self.last.map_or(0.0, |(t, gap)| t + gap - now);
        if first || due <= 0.0 {
            return Redraw::Now;
        }
        if std::mem::replace(&mut self.timer, true) {
            return Redraw::Waiting;
        }
        Redraw::After(due.ceil() as i32)
    }

    /// The timer fired: whether to draw (cells are waiting).
    pub fn on_timer(&mut self) -> bool {
        self.timer = false;
        self.pending
    }

    /// The job's last slice is in: whether to draw (cells are waiting).
    pub fn on_done(&self) -> bool {
        self.pending
    }

    /// The card was drawn (whatever asked for it), finishing at `now`
    /// after `took` ms.
    pub fn drawn(&mut self, now: f64, took: f64) {
        let gap = if took.is_finite() { Self::EVERY_MS.max(Self::SHARE * took) } else { Self::EVERY_MS };
        self.last = Some((now, gap));
        self.pending = false;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_slice_draws_at_once_and_rows_at_most_every_interval() {
        let mut r = MapRedraw::default();
        assert_eq!(r.on_slice(1000.0, true), Redraw::Now);
        r.drawn(1000.0, 2.0);
        // A row 3 ms later waits for the rest of the interval; more rows
        // while the timer is set add nothing.
        assert_eq!(r.on_slice(1003.0, false), Redraw::After(97));
        assert_eq!(r.on_slice(1006.0, false), Redraw::Waiting);
        assert!(r.on_timer());
        r.drawn(1100.0, 2.0);
        // A timer with nothing new to draw does nothing.
        assert_eq!(r.on_slice(1150.0, false), Redraw::After(50));
        r.drawn(1160.0, 2.0); // something else drew the card meanwhile
        assert!(!r.on_timer());
        // A row after a long quiet draws at once.
        assert_eq!(r.on_slice(1400.0, false), Redraw::Now);
    }

    #[test]
    fn a_dear_draw_spaces_the_next_ones_out() {
        let mut r = MapRedraw::default();
        assert_eq!(r.on_slice(0.0, true), Redraw::Now);
        r.drawn(30.0, 30.0);
        // Twenty times 30 ms: the next draw is due at 630 ms.
        assert_eq!(r.on_slice(40.0, false), Redraw::After(590));
        assert!(r.on_timer());
        r.drawn(631.0, 5.0);
        assert_eq!(r.on_slice(700.0, false), Redraw::After(31));
    }

    #[test]
    fn the_end_of_a_job_draws_what_is_waiting() {
        let mut r = MapRedraw::default();
        assert_eq!(r.on_slice(0.0, true), Redraw::Now);
        r.drawn(0.0, 2.0);
        assert!(!r.on_done());
        assert_eq!(r.on_slice(5.0, false), Redraw::After(95));
        assert!(r.on_done());
        r.drawn(6.0, 2.0);
        assert!(!r.on_timer(), "the end drew it");
    }
}
