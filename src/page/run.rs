//! A time-domain run as the page carries and shows it: one [`TdResult`]
//! for both views (a network's run, and the single device's as its
//! one-device case with every field of its samples kept for the CSV), its
//! header on the wire ([`TdHead`]) and what the run says beside its
//! samples ([`TdNote`], data; each view writes it as sentences).
//!
//! Two layouts of the numbers travel beside the header ([`TdLayout`]): a
//! single device's run sends every field of each [`Sample`]
//! ([`SAMPLE_F64`] numbers per sample), a network's run `t` and per device
//! `p, q, |v|, omega`.

use crate::analysis::oscillation::{sustained_oscillation, OscillationReport, SustainedOscillation};
use crate::analysis::timedomain::{analyse, simulate, Divergence, Sample, SimOptions};
use crate::model::network::NetworkSpec;
use crate::model::params::Params;
use crate::model::scenario::Scenario;
use serde::{Deserialize, Serialize};

/// Numbers per time-domain sample of a single device's run (every field
/// of [`Sample`]).
pub const SAMPLE_F64: usize = 21;

/// Where and why a run stopped early.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Stopped {
    /// s.
    pub t: f64,
    /// Why (a sentence without the time or the device).
    pub reason: String,
    /// The whole sentence: device, time and reason.
    pub sentence: String,
}

impl From<&Divergence> for Stopped {
    fn from(d: &Divergence) -> Self {
        Stopped { t: d.t, reason: d.reason.to_string(), sentence: d.to_string() }
    }
}

/// The dominant oscillation of one device's P after the step.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Oscillation {
    /// Hz.
    pub freq_hz: f64,
    pub grows: bool,
    /// 1/s.
    pub sigma: f64,
}

/// What a run says beside its samples, as data.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TdNote {
    /// When and why the run stopped early.
    pub diverged: Option<Stopped>,
    /// Per device (in the run's order), the dominant oscillation of its P
    /// after the step, if any.
    pub dominant: Vec<Option<Oscillation>>,
    /// The linearisation after the step: its least-damped oscillatory mode
    /// (Hz, sigma 1/s) where the run reads one (the single device), and
    /// whether it is stable; `None`: no equilibrium after the step
    /// (`after_error` says why).
    pub linear: Option<(Option<(f64, f64)>, bool)>,
    pub after_error: Option<String>,
    /// The step's time and the limit cycles after it (boxed: the note
    /// travels in the worker's messages, kept small).
    pub after: Box<AfterStep>,
}

/// What the plot and the notes read of the run after its step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AfterStep {
    /// The step's time, s.
    pub t_step: f64,
    /// Per device (in the run's order), the oscillation of its P that
    /// neither grows nor decays over the last periods of the run (a limit
    /// cycle), if any; never on a diverged run.
    pub sustained: Vec<Option<SustainedOscillation>>,
}

/// Smallest swing of P (pu) read as an oscillation rather than the
/// integrator's noise on a settled run.
pub const SUSTAINED_MIN_PU: f64 = 1e-3;

/// The limit cycle of one device's P after the step, if its last periods
/// hold one (see [`sustained_oscillation`]): read at the FFT peak of the
/// oscillation window (else the fit's frequency), from the window's start
/// to the end of the run. `None` on a diverged run.
fn sustained_of(
    t: &[f64],
    p: &[f64],
    osc: &OscillationReport,
    dt: f64,
    diverged: bool,
) -> Option<SustainedOscillation> {
    if diverged {
        return None;
    }
    let f = osc.fft_peak_hz.or(osc.dominant.map(|d| d.freq_hz))?;
    let from = t.iter().position(|&x| x >= osc.window[0] - 1e-12)?;
    sustained_oscillation(&p[from..], dt, t[from], f, SUSTAINED_MIN_PU)
}

/// How the numbers of a run travel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TdLayout {
    /// One device, every field of each sample ([`SAMPLE_F64`] numbers).
    Samples,
    /// `[n_devices, then per sample t and per device p, q, |v|, omega]`.
    PerDevice,
}

/// The part of a run that is not its samples.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TdHead {
    /// The devices, in the order of the numbers.
    pub devices: Vec<String>,
    pub layout: TdLayout,
    pub note: TdNote,
}

/// A run as the page shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct TdResult {
    /// The devices, in the order of `series`.
    pub devices: Vec<String>,
    /// Sample times, s.
    pub t: Vec<f64>,
    /// `[device][sample] = [p, q, |v|, omega]` (pu of the device's rating,
    /// rad/s).
    pub series: Vec<Vec<[f64; 4]>>,
    /// A single device's samples with every field (its currents and
    /// voltages in dq and abc, for the CSV); empty for a network's run.
    pub samples: Vec<Sample>,
    pub note: TdNote,
}

impl TdResult {
    /// When the run stopped early, s.
    pub fn diverged_at(&self) -> Option<f64> {
        self.note.diverged.as_ref().map(|d| d.t)
    }
}

/// A scenario's run through its step, as its header and [`SAMPLE_F64`]
/// numbers per sample.
pub fn run_scenario(sc: &Scenario) -> Result<(TdHead, Vec<f64>), String> {
    let p = Params::from_scenario(sc).map_err(|e| e.to_string())?;
    let opts = SimOptions::from_scenario(sc);
    let run = simulate(&p, &opts).map_err(|e| e.to_string())?;
    let rep = analyse(&run, &opts);
    let mut d = Vec::with_capacity(run.samples.len() * SAMPLE_F64);
    for s in &run.samples {
        d.extend_from_slice(&[s.t, s.p, s.q, s.v_pcc, s.w, s.delta]);
        d.extend_from_slice(&s.il_dq);
        d.extend_from_slice(&s.ig_dq);
        d.extend_from_slice(&s.vc_dq);
        d.extend_from_slice(&s.il_abc);
        d.extend_from_slice(&s.ig_abc);
        d.extend_from_slice(&s.vc_abc);
    }
    let note = TdNote {
        diverged: run.diverged.as_ref().map(Stopped::from),
        dominant: vec![rep.oscillation().dominant.as_ref().map(|d| Oscillation {
            freq_hz: d.freq_hz,
            grows: d.grows,
            sigma: d.sigma,
        })],
        linear: rep.linear.as_ref().map(|l| (l.freq_hz.zip(l.sigma), l.stable)),
        after_error: rep.after_error.clone(),
        after: Box::new(AfterStep {
            t_step: opts.t_step,
            sustained: vec![sustained_of(
                &run.samples.iter().map(|s| s.t).collect::<Vec<_>>(),
                &run.samples.iter().map(|s| s.p).collect::<Vec<_>>(),
                rep.oscillation(),
                opts.dt_out,
                run.diverged.is_some(),
            )],
        }),
    };
    Ok((TdHead { devices: run.devices.clone(), layout: TdLayout::Samples, note }, d))
}

/// A network's run through its step, as its header and its numbers
/// ([`TdLayout::PerDevice`]).
pub fn run_network(spec_json: &str) -> Result<(TdHead, Vec<f64>), String> {
    let spec = NetworkSpec::from_json(spec_json).map_err(|e| e.to_string())?;
    let opts = SimOptions::from_spec(&spec);
    let run = simulate(&spec, &opts).map_err(|e| e.to_string())?;
    let rep = analyse(&run, &opts);
    let nd = run.devices.len();
    let mut d = Vec::with_capacity(1 + run.samples.len() * (1 + 4 * nd));
    d.push(nd as f64);
    for s in &run.samples {
        d.push(s.t);
        for x in &s.devices {
            d.extend_from_slice(&[x.p, x.q, x.v, x.w]);
        }
    }
    // The report's oscillations are in the run's device order.
    let dominant = run
        .devices
        .iter()
        .map(|name| {
            rep.oscillations.iter().find(|o| o.device == *name).and_then(|o| {
                o.oscillation.dominant.as_ref().map(|d| Oscillation {
                    freq_hz: d.freq_hz,
                    grows: d.grows,
                    sigma: d.sigma,
                })
            })
        })
        .collect();
    let t: Vec<f64> = run.samples.iter().map(|s| s.t).collect();
    let sustained = (0..nd)
        .map(|k| {
            let p: Vec<f64> = run.samples.iter().map(|s| s.devices.get(k).map_or(f64::NAN, |d| d.p)).collect();
            let osc = rep.oscillations.iter().find(|o| o.device == run.devices[k])?;
            sustained_of(&t, &p, &osc.oscillation, opts.dt_out, run.diverged.is_some())
        })
        .collect();
    let note = TdNote {
        diverged: run.diverged.as_ref().map(Stopped::from),
        dominant,
        linear: rep.linear.as_ref().map(|l| (None, l.stable)),
        after_error: rep.after_error.clone(),
        after: Box::new(AfterStep { t_step: opts.t_step, sustained }),
    };
    Ok((TdHead { devices: run.devices.clone(), layout: TdLayout::PerDevice, note }, d))
}

/// The run of a `td` or `net-td` answer.
pub fn decode_td(head: &TdHead, data: &[f64]) -> Result<TdResult, String> {
    let bad = || "a malformed time-domain run from the worker".to_string();
    let mut r = TdResult {
        devices: head.devices.clone(),
        t: Vec::new(),
        series: Vec::new(),
        samples: Vec::new(),
        note: head.note.clone(),
    };
    match head.layout {
        TdLayout::Samples => {
            if head.devices.len() != 1 || !data.len().is_multiple_of(SAMPLE_F64) {
                return Err(bad());
            }
            r.samples = data.chunks_exact(SAMPLE_F64).map(sample_of).collect();
            r.t = r.samples.iter().map(|s| s.t).collect();
            r.series = vec![r.samples.iter().map(|s| [s.p, s.q, s.v_pcc, s.w]).collect()];
        }
        TdLayout::PerDevice => {
            let nd = data.first().copied().unwrap_or(0.0) as usize;
            if nd != head.devices.len() {
                return Err(bad());
            }
            r.series = vec![Vec::new(); nd];
            for c in data.get(1..).unwrap_or(&[]).chunks_exact(1 + 4 * nd) {
                r.t.push(c[0]);
                for (k, s) in r.series.iter_mut().enumerate() {
                    let b = 1 + 4 * k;
                    s.push([c[b], c[b + 1], c[b + 2], c[b + 3]]);
                }
            }
        }
    }
    Ok(r)
}

/// One sample from its [`SAMPLE_F64`] numbers.
fn sample_of(c: &[f64]) -> Sample {
    Sample {
        t: c[0],
        p: c[1],
        q: c[2],
        v_pcc: c[3],
        w: c[4],
        delta: c[5],
        il_dq: [c[6], c[7]],
        ig_dq: [c[8], c[9]],
        vc_dq: [c[10], c[11]],
        il_abc: [c[12], c[13], c[14]],
        ig_abc: [c[15], c[16], c[17]],
        vc_abc: [c[18], c[19], c[20]],
    }
}
