//! The Jacobian `A = df/dx`, by complex step on the one copy of `f`.
//!
//! A state matrix is sparse (a device's states touch only its own rows and
//! its bus's), so the columns are perturbed in groups (Curtis, Powell and
//! Reid): columns no row reads together share one evaluation of `f`. Which
//! rows read which states is not guessed from values: `f` itself is run
//! once on `Traced` numbers, which carry the set of states each value
//! was computed from. A row of a group then sees one perturbed state only,
//! so it computes exactly what perturbing that state alone computes: the
//! grouped Jacobian is the column-by-column one bit for bit.

use crate::model::{Dynamics, Scalar};
use nalgebra::DMatrix;
use num_complex::Complex64;
use std::ops::{Add, Div, Mul, Neg, Sub};

/// Complex-step size. Any tiny value works: there is no subtraction, so the
/// derivative is exact to rounding (the second-order error is `h^2 f'''`).
const H: f64 = 1e-30;

/// Below this many states the tracing run and the grouping cost more than
/// the evaluations they save (a single inverter has 12 states; a
/// three-device ring 54, grouped into 10 evaluations and the tracing run).
const GROUPED_FROM: usize = 24;

/// `A[i][j] = d f_i / d x_j` at `x0`, exact to rounding (the same numbers
/// as perturbing one state at a time, [`jacobian_by_columns`]).
pub fn jacobian<D: Dynamics>(sys: &D, x0: &[f64]) -> DMatrix<f64> {
    let n = sys.dim();
    let pattern = if n < GROUPED_FROM {
        return jacobian_by_columns(sys, x0);
    } else if n <= 64 {
        Pattern::of::<D, 1>(sys, x0)
    } else if n <= 256 {
        Pattern::of::<D, 4>(sys, x0)
    } else {
        return jacobian_by_columns(sys, x0);
    };
    let (group, groups) = pattern.groups();
    let mut a = DMatrix::zeros(n, n);
    let mut xc: Vec<Complex64> = x0.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    let mut fc = vec![Complex64::new(0.0, 0.0); n];
    for g in 0..groups {
        for (x, _) in xc.iter_mut().zip(&group).filter(|(_, &gj)| gj == g) {
            x.im = H;
        }
        sys.rhs(&xc, &mut fc);
        for (j, (x, _)) in xc.iter_mut().zip(&group).enumerate().filter(|(_, (_, &gj))| gj == g) {
            x.im = 0.0;
            for &i in pattern.rows(j) {
                a[(i, j)] = fc[i].im / H;
            }
        }
    }
    a
}

/// The column-by-column complex-step Jacobian (one evaluation of `f` per
/// state): the reference [`jacobian`] is checked against.
pub fn jacobian_by_columns<D: Dynamics>(sys: &D, x0: &[f64]) -> DMatrix<f64> {
    let n = sys.dim();
    let mut a = DMatrix::zeros(n, n);
    let mut xc: Vec<Complex64> = x0.iter().map(|&v| Complex64::new(v, 0.0)).collect();
    let mut fc = vec![Complex64::new(0.0, 0.0); n];
    for j in 0..n {
        xc[j].im = H;
        sys.rhs(&xc, &mut fc);
        xc[j].im = 0.0;
        for i in 0..n {
            a[(i, j)] = fc[i].im / H;
        }
    }
    a
}

/// Which rows read which states: per state `j`, the rows `i` whose `f_i`
/// is computed from `x_j` (by the code of `f` at `x0`, whatever the
/// numbers: a product with a zero gain still counts), by column.
struct Pattern {
    /// Column `j`'s rows are `rows[start[j]..start[j + 1]]`, increasing.
    start: Vec<usize>,
    rows: Vec<usize>,
}

impl Pattern {
    fn of<D: Dynamics, const W: usize>(sys: &D, x0: &[f64]) -> Pattern {
        let n = sys.dim();
        let x: Vec<Traced<W>> = x0.iter().enumerate().map(|(j, &v)| Traced::state(v, j)).collect();
        let mut f = vec![Traced::<W>::cst(0.0); n];
        sys.rhs(&x, &mut f);
        let mut start = vec![0; n + 1];
        for fi in &f {
            fi.each_state(|j| start[j + 1] += 1);
        }
        for j in 0..n {
            start[j + 1] += start[j];
        }
        let mut next = start.clone();
        let mut rows = vec![0; start[n]];
        for (i, fi) in f.iter().enumerate() {
            fi.each_state(|j| {
                rows[next[j]] = i;
                next[j] += 1;
            });
        }
        Pattern { start, rows }
    }

    fn rows(&self, j: usize) -> &[usize] {
        &self.rows[self.start[j]..self.start[j + 1]]
    }

    /// Greedy Curtis-Powell-Reid grouping: each column joins the first
    /// group none of whose columns shares a row with it. Returns each
    /// column's group and the number of groups.
    fn groups(&self) -> (Vec<usize>, usize) {
        let n = self.start.len() - 1;
        let words = n.div_ceil(64);
        // taken[g * words..]: the rows group g's columns read, as bits.
        let mut taken: Vec<u64> = Vec::new();
        let mut group = vec![0; n];
        let mut groups = 0;
        for (j, gj) in group.iter_mut().enumerate() {
            let rows = self.rows(j);
            let free = (0..groups).find(|g| rows.iter().all(|&i| taken[g * words + i / 64] >> (i % 64) & 1 == 0));
            let g = free.unwrap_or_else(|| {
                taken.resize(taken.len() + words, 0);
                groups += 1;
                groups - 1
            });
            *gj = g;
            for &i in rows {
                taken[g * words + i / 64] |= 1 << (i % 64);
            }
        }
        (group, groups)
    }
}

/// A number and the set of states (bits, `64 W` of them) it was computed
/// from: `f` run on these yields its sparsity from its own code. The value
/// is carried so that `f` takes the branches it takes at that point.
#[derive(Clone, Copy, Debug)]
struct Traced<const W: usize> {
    v: f64,
    deps: [u64; W],
}

impl<const W: usize> Traced<W> {
    /// State `j` at value `v`.
    fn state(v: f64, j: usize) -> Self {
        let mut deps = [0; W];
        deps[j / 64] = 1 << (j % 64);
        Traced { v, deps }
    }
    /// Calls `f` on every state this was computed from, increasing.
    fn each_state(&self, mut f: impl FnMut(usize)) {
        for (w, &word) in self.deps.iter().enumerate() {
            let mut bits = word;
            while bits != 0 {
                f(64 * w + bits.trailing_zeros() as usize);
                bits &= bits - 1;
            }
        }
    }
    fn with(v: f64, a: [u64; W], b: [u64; W]) -> Self {
        let mut deps = a;
        for (d, e) in deps.iter_mut().zip(b) {
            *d |= e;
        }
        Traced { v, deps }
    }
}

macro_rules! traced_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const W: usize> $tr for Traced<W> {
            type Output = Self;
            #[inline]
            fn $f(self, o: Self) -> Self {
                Traced::with(self.v $op o.v, self.deps, o.deps)
            }
        }
        impl<const W: usize> $tr<f64> for Traced<W> {
            type Output = Self;
            #[inline]
            fn $f(self, o: f64) -> Self {
                Traced { v: self.v $op o, deps: self.deps }
            }
        }
    };
}
traced_op!(Add, add, +);
traced_op!(Sub, sub, -);
traced_op!(Mul, mul, *);
traced_op!(Div, div, /);

impl<const W: usize> Neg for Traced<W> {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Traced { v: -self.v, deps: self.deps }
    }
}

impl<const W: usize> Scalar for Traced<W> {
    fn cst(x: f64) -> Self {
        Traced { v: x, deps: [0; W] }
    }
    fn sin(self) -> Self {
        Traced { v: self.v.sin(), deps: self.deps }
    }
    fn cos(self) -> Self {
        Traced { v: self.v.cos(), deps: self.deps }
    }
    fn re(self) -> f64 {
        self.v
    }
}

/// Central-difference Jacobian, used only to check [`jacobian`] in tests.
pub fn jacobian_central_difference<D: Dynamics>(sys: &D, x0: &[f64], rel_step: f64) -> DMatrix<f64> {
    let n = sys.dim();
    let mut a = DMatrix::zeros(n, n);
    let mut x = x0.to_vec();
    let mut fp = vec![0.0; n];
    let mut fm = vec![0.0; n];
    for j in 0..n {
        let h = rel_step * x0[j].abs().max(1.0);
        x[j] = x0[j] + h;
        sys.rhs(&x, &mut fp);
        x[j] = x0[j] - h;
        sys.rhs(&x, &mut fm);
        x[j] = x0[j];
        for i in 0..n {
            a[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    a
}
