use hvc::analysis::eigen::{balance, eigenvalues};
use hvc::analysis::hqr::{hessenberg, hessenberg_eigenvalues};
use hvc::analysis::network::modal::linearise_network;
use hvc::analysis::sweep::grid;
use hvc::model::network::NetworkSpec;
use hvc::model::presets::preset;
use hvc::model::scenario::Scenario;
use hvc::model::Mode;

#[inline(never)]
fn count_balance(a: &mut [f64], n: usize) -> usize {
    let mut passes = 0;
    for _ in 0..100 {
        passes += 1;
        let mut done = true;
        for i in 0..n {
            let mut r = 0.0;
            let mut c = 0.0;
            for j in 0..n {
                if j != i {
                    c += a[j * n + i].abs();
                    r += a[i * n + j].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let g = r / 2.0;
            while c < g { f *= 2.0; c *= 4.0; }
            let g = r * 2.0;
            while c > g { f /= 2.0; c /= 4.0; }
            if (c + r) / f < 0.95 * s {
                done = false;
                let g = 1.0 / f;
                for j in 0..n { a[i * n + j] *= g; }
                for j in 0..n { a[j * n + i] *= f; }
            }
        }
        if done { break; }
    }
    passes
}

#[inline(never)]
fn lib_path(bufs: &[Vec<f64>], n: usize) -> f64 {
    let mut s = 0.0;
    for b in bufs {
        let mut a = b.clone();
        balance(&mut a, n);
        hessenberg(&mut a, n);
        let e = hessenberg_eigenvalues(&mut a, n).unwrap();
        s += e.iter().map(|l| l.re).sum::<f64>();
    }
    s
}


/// Balance with slice iterators (no per-element bounds checks, no j != i branch).
#[inline(never)]
pub fn balance2(a: &mut [f64], n: usize) -> Vec<f64> {
    const RADIX: f64 = 2.0;
    const SQRDX: f64 = RADIX * RADIX;
    let mut d = vec![1.0; n];
    assert_eq!(a.len(), n * n);
    for _ in 0..100 {
        let mut done = true;
        for i in 0..n {
            let diag = a[i * n + i].abs();
            let mut c: f64 = a[i..].iter().step_by(n).map(|v| v.abs()).sum::<f64>() - diag;
            let r: f64 = a[i * n..i * n + n].iter().map(|v| v.abs()).sum::<f64>() - diag;
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let g = r / RADIX;
            while c < g {
                f *= RADIX;
                c *= SQRDX;
            }
            let g = r * RADIX;
            while c > g {
                f /= RADIX;
                c /= SQRDX;
            }
            if (c + r) / f < 0.95 * s {
                done = false;
                d[i] *= f;
                let g = 1.0 / f;
                a[i * n..i * n + n].iter_mut().for_each(|v| *v *= g);
                a[i..].iter_mut().step_by(n).for_each(|v| *v *= f);
            }
        }
        if done {
            break;
        }
    }
    d
}

#[inline(never)]
fn lib_balance(bufs: &[Vec<f64>], n: usize) -> f64 {
    let mut s = 0.0;
    for b in bufs {
        let mut a = b.clone();
        balance(&mut a, n);
        s += a[5];
    }
    s
}
#[inline(never)]
fn new_balance(bufs: &[Vec<f64>], n: usize) -> f64 {
    let mut s = 0.0;
    for b in bufs {
        let mut a = b.clone();
        balance2(&mut a, n);
        s += a[5];
    }
    s
}

use num_complex::Complex64;
#[inline]
fn sign(a: f64, b: f64) -> f64 { if b >= 0.0 { a.abs() } else { -a.abs() } }
pub fn hqr_count(a: &mut [f64], n: usize, hist: &mut Vec<usize>) -> Option<Vec<Complex64>> {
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
                hist.push(its);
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
                hist.push(its);
                nn -= 2;
                break;
            }
            if its >= 30 {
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
    Some(out)
}

fn main() {
    let sc = preset("paper-demo", Mode::GFL).unwrap();
    let spec = NetworkSpec::from_single(&Scenario { lg: None, ..sc });
    let mut bufs = vec![];
    let mut n = 0;
    for &zg in &grid(0.2, 0.9, 10) {
        for &kp in &grid(0.1, 1.0, 10) {
            let s = spec.with_param("Zg", zg).unwrap().with_param("ctrl.kp_pll", kp).unwrap();
            let lin = linearise_network(&s).unwrap();
            n = lin.a_pu.nrows();
            bufs.push(lin.a_pu.as_slice().to_vec());
        }
    }
    let mut passes = vec![];
    for b in &bufs {
        let mut a = b.clone();
        passes.push(count_balance(&mut a, n));
    }
    println!("balance passes {:?}", &passes[..20]);
    println!("lib {}", lib_path(&bufs, n));
    let _ = eigenvalues;
    println!("bal {} {}", lib_balance(&bufs, n), new_balance(&bufs, n));
    let mut worst: f64 = 0.0;
    for b in &bufs {
        let (mut x, mut y) = (b.clone(), b.clone());
        let d1 = balance(&mut x, n);
        let d2 = balance2(&mut y, n);
        if d1 != d2 { println!("scaling differs"); }
        for (p, q) in x.iter().zip(&y) { worst = worst.max((p - q).abs()); }
    }
    println!("balance worst diff {worst:e}");
    for b in bufs.iter().take(5) {
        let mut a = b.clone();
        balance(&mut a, n);
        hessenberg(&mut a, n);
        let mut hist = vec![];
        let e = hqr_count(&mut a, n, &mut hist).unwrap();
        println!("its per deflation {hist:?}");
        let mut e: Vec<_> = e.iter().map(|l| (l.re, l.im)).collect();
        e.sort_by(|a, b| a.0.total_cmp(&b.0));
        println!("{e:?}");
    }
}
