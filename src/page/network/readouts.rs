//! The network view's readouts, pure functions of the core's results:
//! stable or not, the least-damped mode with the devices that take part,
//! the boundary of the locus parameter in its range, and the element of
//! the diagram that takes most part in a pole.

use crate::analysis::eigen::eigenvalues;
use crate::analysis::error::AnalysisError;
use crate::analysis::modal::{mode, modes, Linearisation, ModeInfo};
use crate::analysis::network::linearise_network;
use crate::analysis::network::modal::{PathModel, NETWORK_OWNER};
use crate::analysis::sweep::{crossings_model, grid, relative_tol, sweep_model};
use crate::model::network::NetworkSpec;
use crate::model::network::NetworkSystem;
use crate::plot::diagram::DiagramHit;
use num_complex::Complex64;

/// A mode as the readout shows it.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeSummary {
    /// `[re, im]`, 1/s (`im >= 0`).
    pub eigenvalue: [f64; 2],
    pub freq_hz: f64,
    pub damping: f64,
    /// Devices (and `network`) with at least 5 % participation, largest
    /// first.
    pub devices: Vec<(String, f64)>,
}

impl ModeSummary {
    fn of(m: &ModeInfo) -> ModeSummary {
        ModeSummary {
            eigenvalue: m.eigenvalue,
            freq_hz: m.freq_hz,
            damping: m.damping,
            devices: top_devices(&m.participation_by_device),
        }
    }
}

fn top_devices(p: &[(String, f64)]) -> Vec<(String, f64)> {
    let mut v: Vec<(String, f64)> = p.iter().filter(|x| x.1 >= 0.05).cloned().collect();
    if v.is_empty() {
        v.extend(p.first().cloned());
    }
    v.truncate(4);
    v
}

/// "gfm 61 %, gfl 30 %".
pub fn who(devices: &[(String, f64)]) -> String {
    devices.iter().map(|(n, p)| format!("{n} {:.0} %", 100.0 * p)).collect::<Vec<_>>().join(", ")
}

fn lambda_text(e: [f64; 2]) -> String {
    if e[1].abs() < 1e-9 {
        format!("{:.3} 1/s", e[0])
    } else {
        format!("{:.3} ± j{:.1} 1/s", e[0], e[1])
    }
}

/// Stable or not, and the modes that say so.
#[derive(Clone, Debug, PartialEq)]
pub struct StabilityReadout {
    pub stable: bool,
    /// The rightmost mode.
    pub rightmost: ModeSummary,
    /// The oscillatory mode of smallest damping ratio (the rightmost if
    /// every mode is real).
    pub least_damped: ModeSummary,
    /// One sentence.
    pub sentence: String,
}

/// The readout of a linearised network.
pub fn stability(lin: &Linearisation<NetworkSystem>) -> Result<StabilityReadout, AnalysisError> {
    let eigs = eigenvalues(&lin.a_pu)?;
    stability_of_modes(&modes(lin, &eigs))
}

/// The readout of modes already read ([`modes`]: rightmost first).
pub fn stability_of_modes(modes: &[ModeInfo]) -> Result<StabilityReadout, AnalysisError> {
    let right = modes.first().ok_or(AnalysisError::NoEigenvalues)?;
    let least =
        modes.iter().filter(|m| m.eigenvalue[1] > 1e-6).min_by(|a, b| a.damping.total_cmp(&b.damping)).unwrap_or(right);
    let stable = right.eigenvalue[0] < 0.0;
    let (rightmost, least_damped) = (ModeSummary::of(right), ModeSummary::of(least));
    let sentence = if stable {
        format!(
            "Stable: the least-damped mode is {} ({:.1} Hz, damping {:.3}), {}.",
            lambda_text(least_damped.eigenvalue),
            least_damped.freq_hz,
            least_damped.damping,
            who(&least_damped.devices)
        )
    } else {
        format!(
            "Unstable: {} ({:.1} Hz) is in the right half plane, {}.",
            lambda_text(rightmost.eigenvalue),
            rightmost.freq_hz,
            who(&rightmost.devices)
        )
    };
    Ok(StabilityReadout { stable, rightmost, least_damped, sentence })
}

/// [`stability`] of a scenario.
pub fn stability_of(spec: &NetworkSpec) -> Result<StabilityReadout, AnalysisError> {
    stability(&linearise_network(spec)?)
}

/// A change of stability of the locus parameter in its range.
#[derive(Clone, Debug, PartialEq)]
pub struct BoundaryReadout {
    pub path: String,
    pub value: f64,
    /// `true`: unstable beyond `value` in the direction from -> to.
    pub loses_stability: bool,
    pub freq_hz: f64,
    /// `[re, im]` 1/s, just on the unstable side.
    pub eigenvalue: [f64; 2],
    /// Devices taking part in the crossing mode (by participation).
    pub devices: Vec<(String, f64)>,
    pub sentence: String,
}

/// Every change of stability of `path` over `from..to` (`n` points, then
/// bisected); an empty list when none.
pub fn boundaries(
    spec: &NetworkSpec,
    path: &str,
    from: f64,
    to: f64,
    n: usize,
) -> Result<Vec<BoundaryReadout>, AnalysisError> {
    if !(from.is_finite() && to.is_finite()) || from == to {
        return Ok(vec![]);
    }
    spec.get_param(path)?;
    let m = PathModel { spec, path };
    let s = sweep_model(&m, &grid(from, to, n.clamp(2, 400)));
    let cs = crossings_model(&m, &s, relative_tol(from, to));
    let mut out = vec![];
    for c in cs {
        let devices = match linearise_network(&m.at(c.unstable_value)?) {
            Ok(lin) => {
                top_devices(&mode(&lin, Complex64::new(c.eigenvalue[0], c.eigenvalue[1])).participation_by_device)
            }
            Err(_) => vec![],
        };
        let side = if (to > from) == c.loses_stability { "above" } else { "below" };
        let sentence = format!(
            "{path}: unstable {side} {} (a {:.1} Hz mode crosses, {}).",
            short(c.value),
            c.freq_hz,
            who(&devices)
        );
        out.push(BoundaryReadout {
            path: path.to_string(),
            value: c.value,
            loses_stability: c.loses_stability,
            freq_hz: c.freq_hz,
            eigenvalue: c.eigenvalue,
            devices,
            sentence,
        });
    }
    Ok(out)
}

/// The sentence when no boundary lies in the range.
pub fn no_boundary_sentence(path: &str, from: f64, to: f64, stable: bool) -> String {
    format!(
        "{path}: {} over {}..{} (no boundary in the range).",
        if stable { "stable" } else { "unstable" },
        short(from),
        short(to)
    )
}

fn short(v: f64) -> String {
    let s = format!("{v:.4}");
    if v.abs() >= 100.0 {
        format!("{v:.1}")
    } else {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}

/// The diagram element that takes most part in pole `lambda` (1/s): the
/// device with the largest share, or when lines and floating buses
/// together take more, the line (or bus) whose own states take most.
pub fn top_element(lin: &Linearisation<NetworkSystem>, lambda: Complex64) -> Option<DiagramHit> {
    let m = mode(lin, lambda);
    let (first, share) = m.participation_by_device.first()?;
    if !share.is_finite() {
        return None;
    }
    if first != NETWORK_OWNER {
        return Some(DiagramHit::Device(first.clone()));
    }
    let sys = &lin.system;
    let by_state: std::collections::HashMap<&str, f64> =
        m.participation.iter().map(|(n, p)| (n.as_str(), *p)).collect();
    let mut best: Option<(DiagramHit, f64)> = None;
    let mut consider = |hit: DiagramHit, states: [String; 2]| {
        let p: f64 = states.iter().map(|s| by_state.get(s.as_str()).copied().unwrap_or(0.0)).sum();
        if best.as_ref().is_none_or(|b| p > b.1) {
            best = Some((hit, p));
        }
    };
    for l in &sys.lines {
        consider(DiagramHit::Line(l.name.clone()), [format!("{}.i_D", l.name), format!("{}.i_Q", l.name)]);
    }
    for b in sys.buses.iter().filter(|b| b.offset.is_some()) {
        consider(DiagramHit::Bus(b.name.clone()), [format!("{}.v_D", b.name), format!("{}.v_Q", b.name)]);
    }
    best.map(|b| b.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::network::presets::network_preset;

    #[test]
    fn the_feeder_is_stable_and_unstable_without_its_gfm_unit() {
        let mut spec = network_preset("net-feeder").unwrap();
        let r = stability_of(&spec).unwrap();
        assert!(r.stable && r.sentence.starts_with("Stable"), "{}", r.sentence);
        assert!(r.least_damped.damping <= r.rightmost.damping + 1e-12 || r.rightmost.eigenvalue[1] == 0.0);
        spec.devices[1].in_service = false;
        let r = stability_of(&spec).unwrap();
        assert!(!r.stable && (r.rightmost.eigenvalue[0] - 53.9).abs() < 0.5, "{r:?}");
        assert_eq!(r.rightmost.devices[0].0, "gfl");
        assert!(r.sentence.contains("gfl") && r.sentence.starts_with("Unstable"), "{}", r.sentence);
    }

    #[test]
    fn the_feeder_boundary_over_the_gfm_rating() {
        let spec = network_preset("net-feeder").unwrap();
        let b = boundaries(&spec, "devices.gfm.S", 200.0, 3000.0, 40).unwrap();
        assert_eq!(b.len(), 1, "{b:?}");
        let b = &b[0];
        assert!(!b.loses_stability && (b.value - 844.4).abs() < 1.0 && (b.freq_hz - 22.7).abs() < 0.1, "{b:?}");
        assert_eq!(b.devices[0].0, "gfm");
        assert!(b.sentence.contains("unstable below 844"), "{}", b.sentence);
        assert!(boundaries(&spec, "devices.nope.S", 1.0, 2.0, 10).is_err());
        assert!(boundaries(&spec, "devices.gfm.S", f64::NAN, 2.0, 10).unwrap().is_empty());
    }

    #[test]
    fn the_top_element_of_each_pole_is_a_device_line_or_bus_of_the_network() {
        let spec = network_preset("net-ring").unwrap();
        let lin = linearise_network(&spec).unwrap();
        let eigs = eigenvalues(&lin.a_pu).unwrap();
        let (mut devices, mut network) = (0, 0);
        for l in eigs.iter().filter(|l| l.im >= 0.0) {
            match top_element(&lin, *l).unwrap() {
                DiagramHit::Device(d) => {
                    assert!(spec.device(&d).is_some());
                    devices += 1
                }
                DiagramHit::Line(n) => {
                    assert!(spec.line(&n).is_some());
                    network += 1
                }
                DiagramHit::Bus(b) => {
                    assert!(spec.buses.iter().any(|x| x.name == b));
                    network += 1
                }
                DiagramHit::Grid => panic!("the grid has no states"),
            }
        }
        assert!(devices > 0 && network > 0, "{devices} {network}");
    }
}
