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
}
