//! The passive network (LC filter + line, inverter and infinite bus
//! shorted) against its closed form.
//!
//! In complex-vector form in the natural frame, with the two sources
//! shorted: `(Lf s + Rf) i_l = -v`, `Cf s v = i_l - i_g`,
//! `(Lg s + Rg) i_g = v`. Eliminating the currents (for v != 0):
//! `Cf s (Lf s + Rf)(Lg s + Rg) + (Lf s + Rf) + (Lg s + Rg) = 0`, a real
//! cubic. Lossless: `s = 0` (current circulating through both inductors)
//! and `s = +-j w_r`, `w_r = sqrt((Lf + Lg)/(Lf Lg Cf))`.
//! In the dq frame rotating at w0 a complex-vector pole `s` appears as
//! `s - j w0`, and the real 6x6 system also has its conjugate: the dq poles
//! are `{s_k - j w0} U {conj(s_k) + j w0}`.
// Native only: the wasm32 build runs the browser tests (web_canvas.rs).
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::assignment::assign;
use hvc::analysis::passive::{paper_network, passive_poles};
use hvc::model::passive::PassiveNetwork;
use num_complex::Complex64;

fn max_matched_distance(a: &[Complex64], b: &[Complex64]) -> f64 {
    let n = a.len();
    assert_eq!(n, b.len());
    let cost: Vec<f64> = a.iter().flat_map(|x| b.iter().map(move |y| (x - y).norm())).collect();
    let m = assign(&cost, n);
    (0..n).map(|i| cost[i * n + m[i]]).fold(0.0, f64::max)
}

fn dq_poles_from_natural(natural: &[Complex64], w0: f64) -> Vec<Complex64> {
    let jw0 = Complex64::new(0.0, w0);
    natural.iter().map(|s| s - jw0).chain(natural.iter().map(|s| s.conj() + jw0)).collect()
}

#[test]
fn lossless_network_poles_are_the_filter_resonance_shifted_by_w0() {
    for zg in [0.05, 0.13, 0.7, 1.12] {
        let mut net: PassiveNetwork = paper_network(zg);
        net.filter.rf = 0.0;
        net.line.rg = 0.0;
        let (lf, lg, cf) = (net.filter.lf, net.line.lg, net.filter.cf);
        let wr = ((lf + lg) / (lf * lg * cf)).sqrt();
        let natural = [Complex64::new(0.0, 0.0), Complex64::new(0.0, wr), Complex64::new(0.0, -wr)];
        let expect = dq_poles_from_natural(&natural, net.w0);
        let got = passive_poles(&net).unwrap();
        let d = max_matched_distance(&got, &expect);
        assert!(d < 1e-6 * wr, "Zg {zg}: {got:?} vs {expect:?}");
    }
}

#[test]
fn lossy_network_poles_are_the_roots_of_the_cubic() {
    for zg in [0.1, 0.7, 2.0] {
        let net = paper_network(zg);
        let (lf, rf, lg, rg, cf) = (net.filter.lf, net.filter.rf, net.line.lg, net.line.rg, net.filter.cf);
        // Cf s (Lf s + Rf)(Lg s + Rg) + (Lf + Lg) s + (Rf + Rg) = a3 s^3 + a2 s^2 + a1 s + a0.
        let a3 = cf * lf * lg;
        let a2 = cf * (lf * rg + rf * lg);
        let a1 = cf * rf * rg + lf + lg;
        let a0 = rf + rg;
        let cubic = |s: Complex64| ((s * a3 + a2) * s + a1) * s + a0;
        let got = passive_poles(&net).unwrap();
        assert_eq!(got.len(), 6);
        // Half of the dq poles, shifted back by +j w0, are the cubic's roots;
        // the other half are their mirror images.
        let jw0 = Complex64::new(0.0, net.w0);
        let mut natural: Vec<Complex64> = got
            .iter()
            .flat_map(|l| [l + jw0, (l - jw0).conj()])
            .filter(|s| cubic(*s).norm() < 1e-8 * (a1 * s.norm() + a0))
            .collect();
        natural.sort_by(|a, b| a.im.total_cmp(&b.im));
        natural.dedup_by(|a, b| (*a - *b).norm() < 1e-6 * (1.0 + b.norm()));
        assert_eq!(natural.len(), 3, "Zg {zg}: roots found {natural:?}");
        // Vieta: the roots sum to -a2/a3 and multiply to -a0/a3.
        let sum: Complex64 = natural.iter().sum();
        let prod: Complex64 = natural.iter().product();
        assert!((sum - Complex64::new(-a2 / a3, 0.0)).norm() < 1e-7 * (a2 / a3), "sum {sum}");
        assert!((prod - Complex64::new(-a0 / a3, 0.0)).norm() < 1e-6 * (a0 / a3), "product {prod}");
        // And the set of six equals the closed-form construction.
        let expect = dq_poles_from_natural(&natural, net.w0);
        assert!(max_matched_distance(&got, &expect) < 1e-6 * a1 / a2);
    }
}
