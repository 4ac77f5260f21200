//! A new equilibrium of a given closed loop, by Newton's method on
//! `f(x) = 0` with the exact complex-step Jacobian (MODEL.md section 5: "in a
//! time-domain step the references stay frozen and the new equilibrium is
//! found by Newton on f(x) = 0").

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::linearise::jacobian;
use crate::model::error::ModelError;
use crate::model::operating_point::{scaled_residual, terminal, OperatingPoint, RESIDUAL_TOL};
use crate::model::system::InverterSystem;
use crate::model::Dynamics;

/// Newton iterations before giving up.
const MAX_ITER: usize = 40;

/// The equilibrium of `sys` nearest (in Newton's sense) to `guess`, checked
/// against the scaled residual [`RESIDUAL_TOL`]. A damped Newton step
/// (halved until the scaled residual falls) keeps it from jumping to a
/// far-away solution.
pub fn find_equilibrium(sys: &InverterSystem, guess: &[f64]) -> Result<Vec<f64>, ModelError> {
    let scales = sys.layout.scales(&sys.params);
    let all: Vec<usize> = (0..sys.dim()).collect();
    let x = damped_newton(sys, &scales, sys.params.base.w0, &all, guess)?;
    let (res, worst) = scaled_residual(sys, &x);
    if !(res <= RESIDUAL_TOL) {
        return Err(ModelError::NoEquilibrium {
            reason: format!(
                "Newton's method stalled with scaled residual {res:.2e} in {} (the disturbed system may have no steady state)",
                sys.layout.names[worst]
            ),
        });
    }
    Ok(x)
}

/// Damped Newton on `f(x) = 0` over the states `active` (the others are
/// held), residuals scaled by `scales_i w0`; stops at `1e-3` of
/// [`RESIDUAL_TOL`] or when a halved step no longer helps. The caller
/// checks the final residual. Shared by the single-device and the network
/// equilibria.
pub fn damped_newton<D: Dynamics>(
    sys: &D,
    scales: &[f64],
    w0: f64,
    active: &[usize],
    guess: &[f64],
) -> Result<Vec<f64>, ModelError> {
    let n = sys.dim();
    if guess.len() != n || !guess.iter().all(|v| v.is_finite()) {
        return Err(ModelError::NoEquilibrium { reason: "the starting state is not finite".into() });
    }
    let norm = |f: &[f64]| active.iter().map(|&i| (f[i] / (scales[i] * w0)).abs()).fold(0.0, f64::max);
    let m = active.len();
    let mut x = guess.to_vec();
    let mut f = vec![0.0; n];
    sys.rhs(&x, &mut f);
    let mut r = norm(&f);
    for _ in 0..MAX_ITER {
        if r <= 1e-3 * RESIDUAL_TOL {
            break;
        }
        let j = jacobian(sys, &x);
        let jr = if m == n { j } else { nalgebra::DMatrix::from_fn(m, m, |a, b| j[(active[a], active[b])]) };
        let rhs = nalgebra::DVector::from_iterator(m, active.iter().map(|&i| -f[i]));
        let Some(dx) = jr.lu().solve(&rhs) else {
            return Err(ModelError::NoEquilibrium { reason: "the Jacobian is singular".into() });
        };
        let mut lambda = 1.0;
        let mut improved = false;
        let mut xt = x.clone();
        for _ in 0..30 {
            for (a, &k) in active.iter().enumerate() {
                xt[k] = x[k] + lambda * dx[a];
            }
            sys.rhs(&xt, &mut f);
            let rt = norm(&f);
            if rt.is_finite() && rt < r {
                x.copy_from_slice(&xt);
                r = rt;
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        if !improved {
            break;
        }
    }
    Ok(x)
}

/// The physical reading of an equilibrium `x` of `sys` (all pu, angle rad),
/// in the same form as the operating-point solver's.
pub fn describe_equilibrium(sys: &InverterSystem, x: &[f64]) -> OperatingPoint {
    OperatingPoint::from_terminal(sys.params.zg(), &terminal(sys, x), scaled_residual(sys, x).0)
}
