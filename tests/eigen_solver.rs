//! The eigenvalue solver against matrices with known spectra and against
//! nalgebra's Schur decomposition.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::assignment::assign;
use hvc::analysis::eigen::{eigenvalues, eigenvalues_schur};
use nalgebra::DMatrix;
use num_complex::Complex64;

struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / ((1u64 << 53) as f64) * 2.0 - 1.0
    }
}

/// Largest distance between two spectra after optimal matching, relative to
/// the spectral radius.
fn spectral_distance(a: &[Complex64], b: &[Complex64]) -> f64 {
    assert_eq!(a.len(), b.len());
    let n = a.len();
    let cost: Vec<f64> = a.iter().flat_map(|x| b.iter().map(move |y| (x - y).norm())).collect();
    let m = assign(&cost, n);
    let scale = a.iter().map(|z| z.norm()).fold(1e-300, f64::max);
    (0..n).map(|i| cost[i * n + m[i]]).fold(0.0, f64::max) / scale
}

/// A real matrix with prescribed eigenvalues: block-diagonal (2x2 blocks
/// [[s, w], [-w, s]] for s +- jw) under a random similarity.
fn with_spectrum(rng: &mut Lcg, spectrum: &[(f64, f64)]) -> (DMatrix<f64>, Vec<Complex64>) {
    let n: usize = spectrum.iter().map(|&(_, w)| if w == 0.0 { 1 } else { 2 }).sum();
    let mut d = DMatrix::zeros(n, n);
    let mut eig = Vec::new();
    let mut k = 0;
    for &(s, w) in spectrum {
        if w == 0.0 {
            d[(k, k)] = s;
            eig.push(Complex64::new(s, 0.0));
            k += 1;
        } else {
            d[(k, k)] = s;
            d[(k + 1, k + 1)] = s;
            d[(k, k + 1)] = w;
            d[(k + 1, k)] = -w;
            eig.push(Complex64::new(s, w));
            eig.push(Complex64::new(s, -w));
            k += 2;
        }
    }
    let v = DMatrix::from_fn(n, n, |i, j| rng.next() + if i == j { 3.0 } else { 0.0 });
    let vi = v.clone().try_inverse().expect("diagonally dominated, invertible");
    (&v * d * vi, eig)
}

#[test]
fn prescribed_spectra_are_recovered_including_stiff_ones() {
    let mut rng = Lcg(7);
    // Spread like the inverter model: from 0.1 1/s to 2e4 1/s.
    let spectrum = [
        (-17675.0, 248.0),
        (-4980.0, 614.0),
        (-338.9, 2081.3),
        (-263.4, 1575.0),
        (-0.586, 76.14),
        (-12.0, 0.0),
        (-0.1, 0.0),
        (3.5, 0.0),
        (-40.0, 10.0),
    ];
    let (a, expect) = with_spectrum(&mut rng, &spectrum);
    let got = eigenvalues(&a).unwrap();
    assert!(spectral_distance(&got, &expect) < 1e-9, "{got:?}");
}

#[test]
fn random_matrices_agree_with_nalgebra_schur() {
    let mut rng = Lcg(42);
    for n in [1, 2, 3, 5, 8, 13, 14, 16, 18, 30] {
        for _ in 0..10 {
            let a = DMatrix::from_fn(n, n, |_, _| rng.next() * 10f64.powf(2.0 * rng.next()));
            let ours = eigenvalues(&a).unwrap();
            let theirs = eigenvalues_schur(&a).unwrap();
            let d = spectral_distance(&ours, &theirs);
            assert!(d < 1e-8, "n = {n}: distance {d}");
        }
    }
}

#[test]
fn defective_and_degenerate_matrices_do_not_fail() {
    // A Jordan block, a zero matrix, a nilpotent shift and a permutation.
    let jordan = DMatrix::from_fn(6, 6, |i, j| {
        if i == j {
            -2.0
        } else if j == i + 1 {
            1.0
        } else {
            0.0
        }
    });
    for l in eigenvalues(&jordan).unwrap() {
        assert!((l - Complex64::new(-2.0, 0.0)).norm() < 1e-2);
    }
    assert!(eigenvalues(&DMatrix::zeros(5, 5)).unwrap().iter().all(|l| l.norm() == 0.0));
    let perm = DMatrix::from_fn(4, 4, |i, j| if (i + 1) % 4 == j { 1.0 } else { 0.0 });
    let e = eigenvalues(&perm).unwrap();
    for l in &e {
        assert!((l.norm() - 1.0).abs() < 1e-12, "{e:?}");
    }
}

#[test]
fn non_finite_input_is_an_error_not_a_panic() {
    let mut a = DMatrix::from_element(3, 3, 1.0);
    a[(1, 2)] = f64::NAN;
    assert!(eigenvalues(&a).is_err());
    a[(1, 2)] = f64::INFINITY;
    assert!(eigenvalues(&a).is_err());
}
