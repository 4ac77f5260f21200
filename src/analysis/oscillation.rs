//! The dominant oscillation in a sampled signal: matrix pencil (Hua &
//! Sarkar 1990) for frequency and growth rate, picked by energy, and an FFT
//! peak as an independent cross-check.
//!
//! The pencil fits `y_k = sum_i c_i z_i^k` (noise-free sums of damped
//! exponentials are recovered exactly). Each fitted mode is weighted by the
//! energy it carries over the window, `|c_i|^2 sum_k |z_i|^2k`, and the
//! dominant oscillation is the oscillatory mode of largest energy, not the
//! rightmost pole: a spurious, barely excited pole can sit to the right of
//! the mode that is actually seen.

// `!(x > 0.0)` is meant: it rejects NaN as well as the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

use super::eigen::eigenvalues;
use nalgebra::DMatrix;
use num_complex::Complex64;
use serde::Serialize;
use std::f64::consts::PI;

/// One fitted exponential mode.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FittedMode {
    /// Frequency `|Im s| / 2 pi`, Hz (0 for a real mode).
    pub freq_hz: f64,
    /// Growth rate `Re s`, 1/s (positive: grows).
    pub sigma: f64,
    /// Amplitude at the start of the window, signal units (a pair's two
    /// halves added: the peak of the real cosine).
    pub amplitude: f64,
    /// Share of the fitted signal energy over the window, 0..1.
    pub energy_share: f64,
}

/// The dominant oscillation.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Dominant {
    /// Damped frequency, Hz.
    pub freq_hz: f64,
    /// Growth rate, 1/s.
    pub sigma: f64,
    /// `sigma > 0`.
    pub grows: bool,
    /// Damping ratio `-sigma / |s|`.
    pub damping: f64,
    /// Amplitude at the window start, signal units.
    pub amplitude: f64,
    /// Share of the fitted energy, 0..1.
    pub energy_share: f64,
}

/// The full reading of one window.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OscillationReport {
    /// The oscillatory mode of largest energy, if any.
    pub dominant: Option<Dominant>,
    /// Peak of the FFT magnitude of the detrended, Hann-windowed signal, Hz.
    pub fft_peak_hz: Option<f64>,
    /// Every fitted mode (pairs once), largest energy first.
    pub modes: Vec<FittedMode>,
    /// Sample rate the pencil worked at (after decimation), Hz.
    pub pencil_rate_hz: f64,
    /// Window analysed, s.
    pub window: [f64; 2],
    /// The amplitude below which a fitted mode is numerical noise and is
    /// not reported, signal units ([`NOISE_REL`] of the trace's scale).
    pub noise_floor: f64,
    /// The signal's deviation from its baseline never rises above
    /// `noise_floor`: there is no oscillation above numerical noise to fit
    /// (an undisturbed run), so `dominant`, `fft_peak_hz` and `modes` are empty.
    pub below_noise: bool,
}

/// Largest number of samples handed to the pencil (it costs `O(N L^2)`).
const PENCIL_SAMPLES: usize = 420;
/// Largest model order.
const MAX_ORDER: usize = 24;
/// Singular values below this fraction of the largest are noise.
const SV_REL: f64 = 1e-7;
/// The window ends where the detrended signal has decayed below this
/// fraction of its peak for good.
const FLOOR: f64 = 1e-3;

/// The fraction of a trace's scale below which an oscillation amplitude is
/// numerical noise: round-off of an undisturbed run is ~1e-16 of the
/// signal, the smallest step a user makes ~1e-6.
pub const NOISE_REL: f64 = 1e-9;

/// Fits `y` (uniform samples `dt` s apart) with at most `max_order`
/// exponential modes; returns the continuous-time poles (1/s) and the
/// complex amplitudes at sample 0. Empty if the signal is too short or flat.
pub fn matrix_pencil(y: &[f64], dt: f64, max_order: usize) -> Vec<(Complex64, Complex64)> {
    let n = y.len();
    if n < 8 || !(dt > 0.0) || !y.iter().all(|v| v.is_finite()) {
        return Vec::new();
    }
    let l = n / 3;
    let rows = n - l;
    let hankel = DMatrix::from_fn(rows, l + 1, |i, j| y[i + j]);
    let Some(svd) = nalgebra::linalg::SVD::try_new(hankel, false, true, 1e-14, 2000) else {
        return Vec::new();
    };
    let Some(vt) = svd.v_t.as_ref() else {
        return Vec::new();
    };
    let sv = &svd.singular_values;
    let mut order: Vec<usize> = (0..sv.len()).collect();
    order.sort_by(|a, b| sv[*b].total_cmp(&sv[*a]));
    let smax = sv[order[0]];
    if !(smax > 0.0) {
        return Vec::new();
    }
    let m = order.iter().take_while(|&&k| sv[k] > SV_REL * smax).count().min(max_order).min(l / 2).max(1);
    // V (l+1) x m from the dominant right singular vectors; shift invariance
    // V2 = V1 Phi, Phi = V1^+ V2.
    let v = DMatrix::from_fn(l + 1, m, |i, j| vt[(order[j], i)]);
    let v1 = v.rows(0, l).into_owned();
    let v2 = v.rows(1, l).into_owned();
    let Some(phi) = least_squares(&v1, &v2) else {
        return Vec::new();
    };
    let Ok(zs) = eigenvalues(&phi) else {
        return Vec::new();
    };
    let zs: Vec<Complex64> = zs.into_iter().filter(|z| z.norm() > 1e-12 && z.is_finite()).collect();
    if zs.is_empty() {
        return Vec::new();
    }
    let Some(c) = residues(y, &zs) else {
        return Vec::new();
    };
    zs.iter().zip(c).map(|(z, c)| (z.ln() / dt, c)).collect()
}

/// `argmin ||A X - B||` for a tall real `A`, by QR.
fn least_squares(a: &DMatrix<f64>, b: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let qr = a.clone().qr();
    let r = qr.r();
    let qtb = qr.q().transpose() * b;
    r.solve_upper_triangular(&qtb)
}

/// Complex amplitudes `c` of `y_k = sum c_i z_i^k`, least squares by QR.
fn residues(y: &[f64], zs: &[Complex64]) -> Option<Vec<Complex64>> {
    let n = y.len();
    let m = zs.len();
    let mut vand = DMatrix::<Complex64>::zeros(n, m);
    for (j, z) in zs.iter().enumerate() {
        let mut p = Complex64::new(1.0, 0.0);
        for i in 0..n {
            vand[(i, j)] = p;
            p *= z;
        }
    }
    if !vand.iter().all(|v| v.is_finite()) {
        return None;
    }
    let yc = nalgebra::DVector::from_iterator(n, y.iter().map(|v| Complex64::new(*v, 0.0)));
    let qr = vand.qr();
    let qty = qr.q().adjoint() * yc;
    let c = qr.r().solve_upper_triangular(&qty)?;
    Some(c.iter().copied().collect())
}

/// Energy of `c z^k` over `n` samples.
fn energy(c: Complex64, z: Complex64, n: usize) -> f64 {
    let r2 = z.norm_sqr();
    let sum = if (r2 - 1.0).abs() < 1e-12 { n as f64 } else { (r2.powi(n as i32) - 1.0) / (r2 - 1.0) };
    c.norm_sqr() * sum
}

/// Reads the dominant oscillation of `y` (uniform samples `dt` s apart,
/// starting at `t0` s) after removing `baseline` (or the mean). Modes below
/// `f_min` Hz count as non-oscillatory; `f_min` is raised to 1.5 cycles per
/// window if the window is short. The trace's scale is its largest
/// magnitude (see [`dominant_oscillation_at_scale`]).
pub fn dominant_oscillation(y: &[f64], dt: f64, t0: f64, baseline: Option<f64>, f_min: f64) -> OscillationReport {
    let scale = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    dominant_oscillation_at_scale(y, dt, t0, baseline, f_min, scale)
}

/// [`dominant_oscillation`] of a trace whose scale (signal units) is
/// `scale`: a mode of amplitude below [`NOISE_REL`] of it is numerical
/// noise and not reported, and a deviation from the baseline that never
/// rises above that floor is no oscillation at all (`below_noise`).
pub fn dominant_oscillation_at_scale(
    y: &[f64],
    dt: f64,
    t0: f64,
    baseline: Option<f64>,
    f_min: f64,
    scale: f64,
) -> OscillationReport {
    let n = y.len();
    let window = [t0, t0 + dt * n.saturating_sub(1) as f64];
    let noise_floor = if scale.is_finite() { NOISE_REL * scale.abs() } else { 0.0 };
    let empty = |rate, below_noise| OscillationReport {
        dominant: None,
        fft_peak_hz: None,
        modes: Vec::new(),
        pencil_rate_hz: rate,
        window,
        noise_floor,
        below_noise,
    };
    if n < 16 || !(dt > 0.0) || !y.iter().all(|v| v.is_finite()) {
        return empty(0.0, false);
    }
    let base = baseline.unwrap_or_else(|| y.iter().sum::<f64>() / n as f64);
    let mut yd: Vec<f64> = y.iter().map(|v| v - base).collect();
    let peak = yd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if !(peak > noise_floor) {
        return empty(0.0, true);
    }
    // A decaying signal ends in integration noise: stop the window where it
    // has decayed below FLOOR of its peak for good.
    if let Some(last) = yd.iter().rposition(|v| v.abs() > FLOOR * peak) {
        yd.truncate((last + 1).max(16.min(n)));
    }
    let n = yd.len();
    let window = [t0, t0 + dt * n.saturating_sub(1) as f64];
    let f_min = f_min.max(1.5 / (dt * n as f64));

    // Decimate by a boxcar average: an FIR filter keeps every pole of a sum
    // of exponentials where it was, and it suppresses aliasing.
    let dec = n.div_ceil(PENCIL_SAMPLES).max(1);
    let yp: Vec<f64> = yd.chunks_exact(dec).map(|c| c.iter().sum::<f64>() / dec as f64).collect();
    let dtp = dt * dec as f64;
    let nyquist = 0.5 / dtp;
    let fitted = matrix_pencil(&yp, dtp, MAX_ORDER);
    let ymax = yp.iter().fold(0.0f64, |m, v| m.max(v.abs()));

    let np = yp.len();
    let mut modes: Vec<(FittedMode, bool)> = Vec::new();
    let mut total = 0.0;
    for (s, c) in &fitted {
        if s.im < 0.0 {
            continue;
        }
        let z = (s * dtp).exp();
        let pair = s.im > 1e-9;
        let k = if pair { 2.0 } else { 1.0 };
        let e = k * energy(*c, z, np);
        let amp = k * c.norm();
        // A component that would dwarf the signal itself is a fitting
        // artefact (it cancels against another); it carries no energy.
        let peak = amp * z.norm().powi(np as i32).max(1.0);
        let physical = peak.is_finite() && peak <= 10.0 * ymax.max(f64::MIN_POSITIVE);
        let e = if physical && e.is_finite() { e } else { 0.0 };
        total += e;
        // A mode no larger than round-off is not reported (its energy
        // still counts in the total, so the shares stay honest).
        if !(amp > noise_floor) {
            continue;
        }
        let fm = FittedMode { freq_hz: s.im / (2.0 * PI), sigma: s.re, amplitude: amp, energy_share: e };
        let oscillatory = physical && fm.freq_hz >= f_min && fm.freq_hz <= 0.9 * nyquist;
        modes.push((fm, oscillatory));
    }
    if total > 0.0 {
        for (m, _) in &mut modes {
            m.energy_share /= total;
        }
    }
    modes.sort_by(|a, b| b.0.energy_share.total_cmp(&a.0.energy_share));
    let dominant = modes.iter().find(|(_, osc)| *osc).map(|(m, _)| {
        let w = 2.0 * PI * m.freq_hz;
        let mag = (m.sigma * m.sigma + w * w).sqrt();
        Dominant {
            freq_hz: m.freq_hz,
            sigma: m.sigma,
            grows: m.sigma > 0.0,
            damping: if mag > 0.0 { -m.sigma / mag } else { 1.0 },
            amplitude: m.amplitude,
            energy_share: m.energy_share,
        }
    });
    OscillationReport {
        dominant,
        fft_peak_hz: fft_peak(&yd, dt, f_min),
        modes: modes.into_iter().map(|(m, _)| m).collect(),
        pencil_rate_hz: 1.0 / dtp,
        window,
        noise_floor,
        below_noise: false,
    }
}

/// Frequency (Hz) of the largest FFT magnitude above `f_min` of `y`
/// (uniform samples `dt` s apart), after removing a least-squares line and
/// applying a Hann window; zero-padded to 8x and refined by a parabola
/// through the peak bin and its neighbours. `None` for a flat or short
/// signal.
pub fn fft_peak(y: &[f64], dt: f64, f_min: f64) -> Option<f64> {
    let n = y.len();
    if n < 8 || !(dt > 0.0) || !y.iter().all(|v| v.is_finite()) {
        return None;
    }
    // Remove the least-squares line.
    let nf = n as f64;
    let tm = (nf - 1.0) / 2.0;
    let ym = y.iter().sum::<f64>() / nf;
    let (mut sxy, mut sxx) = (0.0, 0.0);
    for (i, v) in y.iter().enumerate() {
        let x = i as f64 - tm;
        sxy += x * (v - ym);
        sxx += x * x;
    }
    let slope = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let size = (8 * n).next_power_of_two();
    let mut buf = vec![Complex64::new(0.0, 0.0); size];
    for (i, v) in y.iter().enumerate() {
        let hann = 0.5 - 0.5 * (2.0 * PI * i as f64 / (nf - 1.0)).cos();
        buf[i] = Complex64::new((v - ym - slope * (i as f64 - tm)) * hann, 0.0);
    }
    fft_in_place(&mut buf);
    let df = 1.0 / (dt * size as f64);
    let first = ((f_min / df).ceil() as usize).max(1);
    let last = size / 2 - 1;
    if first >= last {
        return None;
    }
    let mag: Vec<f64> = buf[..=last + 1].iter().map(|c| c.norm()).collect();
    let k = (first..=last).max_by(|a, b| mag[*a].total_cmp(&mag[*b]))?;
    if !(mag[k] > 0.0) {
        return None;
    }
    let (a, b, c) = (mag[k - 1], mag[k], mag[k + 1]);
    let den = a - 2.0 * b + c;
    let shift = if den != 0.0 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
    Some((k as f64 + shift) * df)
}

/// In-place radix-2 decimation-in-time FFT, `X_k = sum x_n e^{-2 pi i k n / N}`;
/// the length must be a power of two.
pub fn fft_in_place(x: &mut [Complex64]) {
    let n = x.len();
    if n < 2 || !n.is_power_of_two() {
        return;
    }
    let mut j = 0;
    for i in 1..n {
        let mut bit = n >> 1;
        while j & bit != 0 {
            j ^= bit;
            bit >>= 1;
        }
        j |= bit;
        if i < j {
            x.swap(i, j);
        }
    }
    let mut len = 2;
    while len <= n {
        let ang = -2.0 * PI / len as f64;
        let wl = Complex64::new(ang.cos(), ang.sin());
        for start in (0..n).step_by(len) {
            let mut w = Complex64::new(1.0, 0.0);
            for k in 0..len / 2 {
                let a = x[start + k];
                let b = x[start + k + len / 2] * w;
                x[start + k] = a + b;
                x[start + k + len / 2] = a - b;
                w *= wl;
            }
        }
        len <<= 1;
    }
}

/// A bounded oscillation that neither grows nor decays: a limit cycle
/// (a nonlinearity, such as a saturating limit, holds a linearly unstable
/// mode at a fixed amplitude), or a mode right on the stability boundary.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, serde::Deserialize)]
pub struct SustainedOscillation {
    /// The oscillation's frequency, Hz.
    pub freq_hz: f64,
    /// Its mean amplitude (half the peak-to-peak swing) over the periods
    /// read, signal units.
    pub amplitude: f64,
    /// The envelope's growth rate fitted over those periods, 1/s (near 0).
    pub envelope_sigma: f64,
    /// The span read (the last periods of the window), s.
    pub span: [f64; 2],
}

/// Fewest chunks of whole periods the envelope is read over.
const ENVELOPE_CHUNKS: usize = 6;
/// Largest relative change of the envelope over the span read (as
/// `|ln(a_end / a_start)|` of the fitted envelope) of a sustained
/// oscillation: 10 %.
const ENVELOPE_FLAT: f64 = 0.10;

/// Reads whether `y` (uniform samples `dt` s apart, the first at `t0` s)
/// ends in a sustained oscillation at `freq_hz`: over its last half (at
/// least `ENVELOPE_CHUNKS` periods), cut into `ENVELOPE_CHUNKS` or more
/// chunks of whole periods, the amplitude of each chunk (half its
/// peak-to-peak swing) is fitted by an exponential; the oscillation is
/// sustained when the fitted envelope changes by less than 10 % over the
/// span and every chunk swings by more than `min_amplitude` (signal units:
/// a decayed ringing ends in integration noise, which is not an
/// oscillation). `None` otherwise, or when the tail holds too few periods.
pub fn sustained_oscillation(
    y: &[f64],
    dt: f64,
    t0: f64,
    freq_hz: f64,
    min_amplitude: f64,
) -> Option<SustainedOscillation> {
    if !(dt > 0.0) || !(freq_hz > 0.0) || !freq_hz.is_finite() || !y.iter().all(|v| v.is_finite()) {
        return None;
    }
    let period = 1.0 / (freq_hz * dt);
    let tail = y.len() / 2;
    let periods = (tail as f64 / period).floor() as usize;
    if periods < ENVELOPE_CHUNKS || period < 4.0 {
        return None;
    }
    let per_chunk = periods / ENVELOPE_CHUNKS;
    let chunks = periods / per_chunk;
    let len = (per_chunk as f64 * period).round() as usize;
    let start = y.len() - chunks * len;
    let mut ts = Vec::with_capacity(chunks);
    let mut logs = Vec::with_capacity(chunks);
    let mut sum = 0.0;
    for c in y[start..].chunks_exact(len) {
        let (lo, hi) = c.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)));
        let a = 0.5 * (hi - lo);
        if !(a > min_amplitude) {
            return None;
        }
        ts.push(t0 + dt * (start + ts.len() * len) as f64 + 0.5 * dt * len as f64);
        logs.push(a.ln());
        sum += a;
    }
    let k = ts.len() as f64;
    let (tm, lm) = (ts.iter().sum::<f64>() / k, logs.iter().sum::<f64>() / k);
    let (sxy, sxx) = ts
        .iter()
        .zip(&logs)
        .fold((0.0, 0.0), |(sxy, sxx), (t, l)| (sxy + (t - tm) * (l - lm), sxx + (t - tm) * (t - tm)));
    let sigma = if sxx > 0.0 { sxy / sxx } else { 0.0 };
    let span = [t0 + dt * start as f64, t0 + dt * (y.len() - 1) as f64];
    (sigma.abs() * (span[1] - span[0]) < ENVELOPE_FLAT).then_some(SustainedOscillation {
        freq_hz,
        amplitude: sum / k,
        envelope_sigma: sigma,
        span,
    })
}

#[cfg(test)]
mod sustained_tests {
    use super::*;

    fn wave(sigma: f64, f: f64, a: f64) -> Vec<f64> {
        (0..4000).map(|k| k as f64 * 5e-4).map(|t| 0.4 + a * (sigma * t).exp() * (2.0 * PI * f * t).sin()).collect()
    }

    #[test]
    fn a_constant_amplitude_oscillation_is_sustained_with_its_amplitude() {
        let s = sustained_oscillation(&wave(0.0, 38.5, 0.25), 5e-4, 1.0, 38.5, 1e-3).expect("sustained");
        assert!((s.amplitude - 0.25).abs() < 0.005, "{s:?}");
        assert!(s.envelope_sigma.abs() < 0.02, "{s:?}");
        assert!(s.span[0] >= 1.9 && (s.span[1] - 2.9995).abs() < 1e-9, "{s:?}");
    }

    #[test]
    fn growing_decaying_and_decayed_signals_are_not_sustained() {
        assert_eq!(sustained_oscillation(&wave(1.0, 38.5, 0.25), 5e-4, 0.0, 38.5, 1e-3), None);
        assert_eq!(sustained_oscillation(&wave(-1.0, 38.5, 0.25), 5e-4, 0.0, 38.5, 1e-3), None);
        // Ringing at the noise level is not an oscillation.
        assert_eq!(sustained_oscillation(&wave(0.0, 38.5, 1e-5), 5e-4, 0.0, 38.5, 1e-3), None);
        // Too few periods in the tail.
        assert_eq!(sustained_oscillation(&wave(0.0, 2.0, 0.25), 5e-4, 0.0, 2.0, 1e-3), None);
    }
}
