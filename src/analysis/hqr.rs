//! Eigenvalues only, of a small dense real matrix: reduction to upper
//! Hessenberg form by stabilised elementary similarity transforms, then the
//! Francis double-shift QR iteration on the active block only.
//!
//! Why not nalgebra's Schur: it also accumulates the Schur vectors, which
//! roughly doubles the work, and it iterates without bound unless asked. A
//! sweep needs only the eigenvalues, thousands of times, so this routine does
//! just that (about 10 n^3 flops in total), with a hard iteration cap.
//!
//! A stability map's cell is mostly this routine (issue 20): net-ring's 54
//! states take about 71 sweeps (1.3 per eigenvalue; see
//! [`hessenberg_eigenvalues_counted`]), so the work is the bulge chase's
//! row and column updates, which are already the minimum for eigenvalues
//! only (the active block's columns `k..=nu`, rows `l..=k+3`).

use num_complex::Complex64;

/// QR sweeps allowed per eigenvalue before giving up (EISPACK's choice).
pub const MAX_SWEEPS_PER_EIGENVALUE: usize = 30;

/// Reduces the row-major `n x n` matrix `a` to upper Hessenberg form in
/// place (eigenvalues preserved; entries below the subdiagonal zeroed).
pub fn hessenberg(a: &mut [f64], n: usize) {
    let mut ys: Vec<(usize, f64)> = Vec::with_capacity(n);
    let mut dense: Vec<f64> = Vec::with_capacity(n);
    for m in 1..n.saturating_sub(1) {
        // Pivot: the largest entry of column m-1 at or below row m.
        let mut x: f64 = 0.0;
        let mut piv = m;
        for j in m..n {
            if a[j * n + m - 1].abs() > x.abs() {
                x = a[j * n + m - 1];
                piv = j;
            }
        }
        if piv != m {
            for j in (m - 1)..n {
                a.swap(piv * n + j, m * n + j);
            }
            for j in 0..n {
                a.swap(j * n + piv, j * n + m);
            }
        }
        if x != 0.0 {
            // The similarity L^-1 A L, L = I + sum_i y_i e_i e_m^T: all row
            // operations first (contiguous), then column m gains
            // sum_i y_i a[:, i], one dot product per row (contiguous too).
            // Left and right multiplications commute, so this is the same
            // transform as interleaving them, at a fraction of the strided
            // memory traffic. A state matrix is sparse, so in the first
            // columns many multipliers are zero: only the others are kept.
            ys.clear();
            for i in (m + 1)..n {
                let y = std::mem::replace(&mut a[i * n + m - 1], 0.0);
                if y != 0.0 {
                    let y = y / x;
                    let (top, rest) = a.split_at_mut(i * n);
                    let row_m = &top[m * n + m..m * n + n];
                    for (t, &r) in rest[m..n].iter_mut().zip(row_m) {
                        *t -= y * r;
                    }
                    ys.push((i, y));
                }
            }
            column_update(a, n, m, &ys, &mut dense);
        }
    }
}

/// Column `m` of `a` gains `sum_i y_i a[:, i]` over the nonzero
/// multipliers `ys` (`(i, y_i)`, `i > m`, increasing); `dense` is scratch
/// space. Few multipliers: each row's sum over them alone, in the order of
/// `i`; more: a [`dot`] over the row's whole tail (zeros included), which
/// runs in SIMD lanes.
fn column_update(a: &mut [f64], n: usize, m: usize, ys: &[(usize, f64)], dense: &mut Vec<f64>) {
    if ys.is_empty() {
        return;
    }
    if 3 * ys.len() > 2 * (n - m - 1) {
        dense.clear();
        dense.resize(n - m - 1, 0.0);
        for &(i, y) in ys {
            dense[i - m - 1] = y;
        }
        for row in a.chunks_exact_mut(n) {
            row[m] += dot(&row[m + 1..], dense);
        }
    } else {
        for row in a.chunks_exact_mut(n) {
            let acc: f64 = ys.iter().map(|&(i, y)| row[i] * y).sum();
            row[m] += acc;
        }
    }
}

/// `sum_i u_i v_i` over the shorter length, in four interleaved partial
/// sums (independent, so they run in SIMD lanes; the same order on every
/// target).
#[inline]
fn dot(u: &[f64], v: &[f64]) -> f64 {
    let len = u.len().min(v.len());
    let (u, v) = (&u[..len], &v[..len]);
    let mut acc = [0.0f64; 4];
    let ((uc, ur), (vc, vr)) = (u.as_chunks::<4>(), v.as_chunks::<4>());
    for (x, y) in uc.iter().zip(vc) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut tail = 0.0;
    for (x, y) in ur.iter().zip(vr) {
        tail += x * y;
    }
    ((acc[0] + acc[1]) + (acc[2] + acc[3])) + tail
}

#[inline]
fn sign(a: f64, b: f64) -> f64 {
    if b >= 0.0 {
        a.abs()
    } else {
        -a.abs()
    }
}

/// All eigenvalues of the upper Hessenberg row-major `n x n` matrix `a`
/// (destroyed). `None` if the iteration cap is hit.
pub fn hessenberg_eigenvalues(a: &mut [f64], n: usize) -> Option<Vec<Complex64>> {
    hessenberg_eigenvalues_counted(a, n).map(|(e, _)| e)
}

/// [`hessenberg_eigenvalues`] and the number of double-shift QR sweeps it
/// took (the work is about that many passes over the active block).
pub fn hessenberg_eigenvalues_counted(a: &mut [f64], n: usize) -> Option<(Vec<Complex64>, usize)> {
    let mut sweeps = 0;
    let at = |a: &[f64], i: usize, j: usize| a[i * n + j];
    let mut out = vec![Complex64::new(0.0, 0.0); n];
    let mut anorm = 0.0;
    for i in 0..n {
        for j in i.saturating_sub(1)..n {
            anorm += a[i * n + j].abs();
        }
    }
    let mut nn = n as isize - 1;
    let mut t = 0.0;
    while nn >= 0 {
        let nu = nn as usize;
        let mut its = 0;
        loop {
            // Look for a single small subdiagonal element.
            let mut l = nu;
            while l >= 1 {
                let mut s = at(a, l - 1, l - 1).abs() + at(a, l, l).abs();
                if s == 0.0 {
                    s = anorm;
                }
                if at(a, l, l - 1).abs() + s == s {
                    a[l * n + l - 1] = 0.0;
                    break;
                }
                l -= 1;
            }
            let mut x = at(a, nu, nu);
            if l == nu {
                out[nu] = Complex64::new(x + t, 0.0);
                nn -= 1;
                break;
            }
            let mut y = at(a, nu - 1, nu - 1);
            let mut w = at(a, nu, nu - 1) * at(a, nu - 1, nu);
            if l == nu - 1 {
                // A 2x2 block has converged.
                let p = 0.5 * (y - x);
                let q = p * p + w;
                let mut z = q.abs().sqrt();
                x += t;
                if q >= 0.0 {
                    z = p + sign(z, p);
                    let r1 = x + z;
                    let r2 = if z != 0.0 { x - w / z } else { r1 };
                    out[nu - 1] = Complex64::new(r1, 0.0);
                    out[nu] = Complex64::new(r2, 0.0);
                } else {
                    out[nu - 1] = Complex64::new(x + p, -z);
                    out[nu] = Complex64::new(x + p, z);
                }
                nn -= 2;
                break;
            }
            if its >= MAX_SWEEPS_PER_EIGENVALUE {
                return None;
            }
            if its == 10 || its == 20 {
                // Exceptional shift, to break a cycle.
                t += x;
                for i in 0..=nu {
                    a[i * n + i] -= x;
                }
                let s = at(a, nu, nu - 1).abs() + at(a, nu - 1, nu - 2).abs();
                x = 0.75 * s;
                y = x;
                w = -0.4375 * s * s;
            }
            its += 1;
            sweeps += 1;
            // Form the double shift; look for two consecutive small
            // subdiagonal elements.
            let mut m = nu - 2;
            let (mut p, mut q, mut r);
            loop {
                let z = at(a, m, m);
                let r0 = x - z;
                let s0 = y - z;
                p = (r0 * s0 - w) / at(a, m + 1, m) + at(a, m, m + 1);
                q = at(a, m + 1, m + 1) - z - r0 - s0;
                r = at(a, m + 2, m + 1);
                let s = p.abs() + q.abs() + r.abs();
                p /= s;
                q /= s;
                r /= s;
                if m == l {
                    break;
                }
                let u = at(a, m, m - 1).abs() * (q.abs() + r.abs());
                let v = p.abs() * (at(a, m - 1, m - 1).abs() + z.abs() + at(a, m + 1, m + 1).abs());
                if u + v == v {
                    break;
                }
                m -= 1;
            }
            for i in (m + 2)..=nu {
                a[i * n + i - 2] = 0.0;
                if i != m + 2 {
                    a[i * n + i - 3] = 0.0;
                }
            }
            // Double QR step on rows l..=nu and columns m..=nu.
            let mut k = m;
            while k < nu {
                let mut xk = 0.0;
                if k != m {
                    p = at(a, k, k - 1);
                    q = at(a, k + 1, k - 1);
                    r = if k != nu - 1 { at(a, k + 2, k - 1) } else { 0.0 };
                    xk = p.abs() + q.abs() + r.abs();
                    if xk != 0.0 {
                        p /= xk;
                        q /= xk;
                        r /= xk;
                    }
                }
                let s = sign((p * p + q * q + r * r).sqrt(), p);
                if s != 0.0 {
                    if k == m {
                        if l != m {
                            a[k * n + k - 1] = -a[k * n + k - 1];
                        }
                    } else {
                        a[k * n + k - 1] = -s * xk;
                    }
                    p += s;
                    let (hx, hy, hz) = (p / s, q / s, r / s);
                    q /= p;
                    r /= p;
                    // Row modification, on row slices so the loop runs
                    // without bounds checks.
                    let (row0, rest) = a[k * n..].split_at_mut(n);
                    let (row1, rest) = rest.split_at_mut(n);
                    let (r0, r1) = (&mut row0[k..=nu], &mut row1[k..=nu]);
                    if k != nu - 1 {
                        let r2 = &mut rest[k..=nu];
                        for ((x0, x1), x2) in r0.iter_mut().zip(r1.iter_mut()).zip(r2.iter_mut()) {
                            let pp = *x0 + q * *x1 + r * *x2;
                            *x2 -= pp * hz;
                            *x1 -= pp * hy;
                            *x0 -= pp * hx;
                        }
                    } else {
                        for (x0, x1) in r0.iter_mut().zip(r1.iter_mut()) {
                            let pp = *x0 + q * *x1;
                            *x1 -= pp * hy;
                            *x0 -= pp * hx;
                        }
                    }
                    let mmin = if nu < k + 3 { nu } else { k + 3 };
                    for row in a[l * n..(mmin + 1) * n].chunks_exact_mut(n) {
                        if k != nu - 1 {
                            let c = &mut row[k..k + 3];
                            let pp = hx * c[0] + hy * c[1] + hz * c[2];
                            c[2] -= pp * r;
                            c[1] -= pp * q;
                            c[0] -= pp;
                        } else {
                            let c = &mut row[k..k + 2];
                            let pp = hx * c[0] + hy * c[1];
                            c[1] -= pp * q;
                            c[0] -= pp;
                        }
                    }
                }
                k += 1;
            }
        }
    }
    Some((out, sweeps))
}
