//! What the network view shows, as data the browser layer only puts on
//! screen: the pole map's series (poles coloured by the device that takes
//! most part in each) and loci, the selected pole's reading and its
//! participation bars, the Bode curves at the chosen bus, the waveforms per
//! device, the readouts and the ranked parameters of the selected pole.
//! Every function reads a [`NetView`]; the HTML it returns is escaped.

use super::readouts::{stability_of_modes, who};
use super::view::NetView;
use crate::analysis::admittance::complex_vector;
use crate::analysis::modal::ModeInfo;
use crate::analysis::network::bus_sequence::ClosedLoopKind;
use crate::analysis::network::modal::NETWORK_OWNER;
use crate::model::network::NetworkSystem;
use crate::page::catalogue::round_sig;
use crate::page::compute::Now;
use crate::page::html::{esc, fmt_num, hex};
use crate::plot::bus_admittance::{ComplexCurve, TwoSidedBode};
use crate::plot::lines::LineSeries;
use crate::plot::palette::GRID;
use crate::plot::pole_map::{offscale_note, ranges_for, PoleLocus, PoleMapRanges, PoleSeries};
use nalgebra::Matrix2;
use num_complex::Complex64;
use std::f64::consts::PI;

/// The device (or `network`) that takes most part in a mode.
pub fn dominant(m: &ModeInfo) -> &str {
    m.participation_by_device.first().map(|p| p.0.as_str()).unwrap_or(NETWORK_OWNER)
}

impl NetView {
    /// A label for an owner: the device's name and its mode's or SimplusGT
    /// kind's name, or
    /// "lines and buses".
    pub fn owner_label(&self, name: &str) -> String {
        match self.spec().device(name) {
            Some(d) => format!("{name} ({})", super::catalogue::device_kind_name(d)),
            None => "lines and buses".into(),
        }
    }
}

/// The poles now, one series per owner in device order (so the legend
/// reads like the diagram), and the view the pole map asks for.
#[derive(Clone, Debug)]
pub struct PoleMapNow {
    pub series: Vec<PoleSeries>,
    /// The owners of `series`, in order.
    pub owners: Vec<String>,
    /// `{owner: [[re, im], ...]}` (1/s, rad/s).
    pub poles_json: String,
    /// The view: the rightmost control-band modes (below 300 Hz; the lines'
    /// own LC resonances sit far above) and any unstable one, widened to at
    /// least -10..3 1/s and +-5 Hz.
    pub view: PoleMapRanges,
    /// How many poles lie outside `view` ("3 poles left of -2000 1/s"),
    /// as the map notes them; `None` when all are in view.
    pub offscale: Option<String>,
}

/// The poles of the reading on screen (none without one).
pub fn pole_map_now(net: &NetView) -> PoleMapNow {
    let (mut series, mut owners_shown) = (Vec::new(), Vec::new());
    let mut view_pts = Vec::new();
    let mut json = serde_json::Map::new();
    if let Some(Ok(now)) = &net.now {
        let owners: Vec<String> = net
            .spec()
            .devices
            .iter()
            .map(|d| d.name.clone())
            .chain(std::iter::once(NETWORK_OWNER.to_string()))
            .collect();
        let mut per: Vec<Vec<(f64, f64)>> = vec![Vec::new(); owners.len()];
        for z in &now.eigs {
            let o = now.nearest(*z).map(dominant).unwrap_or(NETWORK_OWNER);
            let k = owners.iter().position(|x| x == o).unwrap_or(owners.len() - 1);
            per[k].push((z.re, z.im));
        }
        for (k, pts) in per.into_iter().enumerate() {
            if pts.is_empty() {
                continue;
            }
            json.insert(owners[k].clone(), serde_json::json!(pts.iter().map(|p| [p.0, p.1]).collect::<Vec<_>>()));
            owners_shown.push(owners[k].clone());
            series.push(PoleSeries {
                label: net.owner_label(&owners[k]),
                color: net.color_of(&owners[k]),
                points: pts,
            });
        }
        // The modes that matter: the slow and the unstable ones, not the
        // fast well-damped poles of the filters and delays (Re ~ -1e4 1/s),
        // which would flatten an unstable pair onto the imaginary axis.
        let fast_damped = |m: &&ModeInfo| m.damping > 0.7 && m.eigenvalue[0] < -500.0;
        let wanted = |m: &&ModeInfo| (m.freq_hz < 300.0 || m.eigenvalue[0] >= 0.0) && !fast_damped(m);
        for m in now.modes.iter().filter(wanted).take(6) {
            view_pts.push((m.eigenvalue[0], m.eigenvalue[1]));
            view_pts.push((m.eigenvalue[0], -m.eigenvalue[1]));
        }
    }
    let mut view = ranges_for(view_pts);
    view.re.0 = view.re.0.min(-10.0);
    view.re.1 = view.re.1.max(3.0);
    view.im_hz.1 = view.im_hz.1.max(5.0);
    view.im_hz.0 = -view.im_hz.1;
    let offscale = offscale_note(series.iter().flat_map(|s| s.points.iter().copied()), &view);
    PoleMapNow { series, owners: owners_shown, poles_json: serde_json::Value::Object(json).to_string(), view, offscale }
}

/// Whether the held view `h` still suits the view `r` the poles ask for:
/// `r` inside `h` and spanning at least a quarter of it each way. Looser
/// than the four-mode view's: a network's many poles shift the asked view
/// at every step, and every change of view redraws the loci.
pub fn holds_loosely(h: &PoleMapRanges, r: &PoleMapRanges) -> bool {
    let inside = h.re.0 <= r.re.0 && r.re.1 <= h.re.1 && r.im_hz.1 <= h.im_hz.1;
    let fills = (r.re.1 - r.re.0) >= 0.25 * (h.re.1 - h.re.0) && r.im_hz.1 >= 0.25 * h.im_hz.1;
    inside && fills
}

/// The loci over the locus parameter, each branch in the colour of the
/// device leading the pole it passes nearest to at the current value.
pub fn locus_lines(net: &NetView) -> Vec<PoleLocus> {
    let (Some(Ok(now)), Some((_, l))) = (&net.now, &net.loci) else { return Vec::new() };
    l.branches
        .iter()
        .map(|b| {
            let near = b
                .iter()
                .flatten()
                .flat_map(|z| now.eigs.iter().map(move |e| ((e - z).norm(), *e)))
                .min_by(|a, b| a.0.total_cmp(&b.0))
                .map(|p| p.1);
            let color = near.and_then(|e| now.nearest(e)).map(|m| net.color_of(dominant(m))).unwrap_or(GRID);
            PoleLocus { color, points: b.iter().map(|p| p.map_or((f64::NAN, f64::NAN), |z| (z.re, z.im))).collect() }
        })
        .collect()
}

/// Points of the loci on screen.
pub fn locus_points(net: &NetView) -> usize {
    net.loci.as_ref().map_or(0, |(_, l)| l.branches.iter().map(|b| b.iter().flatten().count()).sum())
}

/// The selected pole's reading: its HTML, its participation by device (as
/// bars), the chart's title and colour.
#[derive(Clone, Debug, PartialEq)]
pub struct PoleInfo {
    pub html: String,
    pub bars: Vec<(String, f64)>,
    pub title: String,
    pub color: (u8, u8, u8),
}

/// The reading of the selected pole (a hint when none is selected).
pub fn pole_info(net: &NetView) -> PoleInfo {
    let mode = match (&net.now, net.selected) {
        (Some(Ok(now)), Some(z)) => now.nearest(z),
        _ => None,
    };
    let Some(m) = mode else {
        return PoleInfo {
            html: "<p class=\"help\">Point at or click a pole on the map.</p>".into(),
            bars: vec![],
            title: String::new(),
            color: GRID,
        };
    };
    let [re, im] = m.eigenvalue;
    let owner = dominant(m);
    let pm = if im.abs() > 0.0 { format!(" &plusmn; j{:.1}", im.abs()) } else { String::new() };
    let verdict = if re < 0.0 { "stable" } else { "<b class=\"bad\">unstable</b>" };
    let states: String = m
        .participation
        .iter()
        .take(5)
        .map(|(s, p)| format!("{} {:.0}&nbsp;%", esc(s), 100.0 * p))
        .collect::<Vec<_>>()
        .join(", ");
    let html = format!(
        "<p><span class=\"swatch\" style=\"background:{c}\"></span>pole led by <b>{o}</b>, {verdict}</p>\
         <dl class=\"params\"><dt>&lambda;</dt><dd>{re:.2}{pm} 1/s</dd>\
         <dt>damped frequency |Im&nbsp;&lambda;|/2&pi;</dt><dd>{f:.2} Hz</dd>\
         <dt>natural frequency |&lambda;|/2&pi;</dt><dd>{fn_:.2} Hz</dd>\
         <dt>damping ratio &zeta;</dt><dd>{z:.4}</dd></dl>\
         <p class=\"help states\">top states: {states}</p>",
        c = hex(net.color_of(owner)),
        o = esc(&net.owner_label(owner)),
        f = m.freq_hz,
        fn_ = m.natural_hz,
        z = m.damping,
    );
    let bars = m
        .participation_by_device
        .iter()
        .filter(|(_, p)| *p > 0.0005)
        .map(|(n, p)| (if n == NETWORK_OWNER { "network".to_string() } else { n.clone() }, *p))
        .collect();
    PoleInfo {
        html,
        bars,
        title: format!("participation by device at {:.2} Hz", m.freq_hz),
        color: net.color_of(owner),
    }
}

/// Entry `which` (`dd`, `dq`, `qd`, `qq`, `ym`, else `yp`) of a 2x2
/// admittance, or of its complex-vector form.
pub fn entry(y: &Matrix2<Complex64>, which: &str) -> Complex64 {
    match which {
        "dd" => y[(0, 0)],
        "dq" => y[(0, 1)],
        "qd" => y[(1, 0)],
        "qq" => y[(1, 1)],
        "ym" => complex_vector(y).1,
        _ => complex_vector(y).0,
    }
}

/// The Bode plot at the chosen bus: the entry's symbol, magnitude (pu) and
/// phase (degrees) curves of the device there and of the rest of the
/// system, and why there are none.
#[derive(Clone, Debug, Default)]
pub struct BodeCurves {
    pub symbol: String,
    pub mag: Vec<LineSeries>,
    pub phase: Vec<LineSeries>,
    pub error: String,
}

/// The admittances on screen as curves.
pub fn bode_curves(net: &NetView) -> BodeCurves {
    let which = net.entry.as_str();
    let symbol = match which {
        "yp" => "Y+".to_string(),
        "ym" => "Y\u{2212}".to_string(),
        w => format!("Y{w}"),
    };
    let mut out = BodeCurves { symbol, ..Default::default() };
    match &net.bode {
        Some(Ok((pts, zbase))) => {
            let zb = Complex64::new(*zbase, 0.0);
            let mut push = |label: String, color, ys: Vec<(f64, Complex64)>| {
                let line = |points| LineSeries { label: String::new(), color, points, dashed: false };
                out.mag.push(LineSeries { label, ..line(ys.iter().map(|(f, v)| (*f, v.norm())).collect()) });
                out.phase.push(line(ys.iter().map(|(f, v)| (*f, v.arg() * 180.0 / PI)).collect()));
            };
            if let Some(d) = net.spec().devices.iter().find(|d| d.bus == net.bus && d.in_service) {
                let ys = pts.iter().filter_map(|p| p.y_device.map(|y| (p.f_hz, entry(&(y * zb), which)))).collect();
                push(format!("{} (device at {})", d.name, net.bus), net.color_of(&d.name), ys);
            }
            let ys = pts.iter().map(|p| (p.f_hz, entry(&(p.y_rest * zb), which))).collect();
            push(format!("rest of the system seen from {}", net.bus), GRID, ys);
            // SimplusGT's bus admittance: the machine with the whole system
            // in its loop (already pu; bus-voltage frame as the others).
            if let Some(cl) = &net.closed_loop {
                let m = net.spec().devices.iter().find(|d| d.bus == net.bus && d.machine.is_some());
                let color = m.map(|d| net.color_of(&d.name)).unwrap_or(GRID);
                let ys = cl.iter().map(|p| (p.f_hz, entry(&p.y_dq_bus, which))).collect();
                push(format!("closed loop at {} (SimplusGT's bus admittance)", net.bus), color, ys);
                if let (Some(a), Some(b)) = (out.mag.last_mut(), out.phase.last_mut()) {
                    a.dashed = true;
                    b.dashed = true;
                }
            }
        }
        Some(Err(e)) => out.error = format!("No admittance at bus {}: {e}.", net.bus),
        None => {}
    }
    out
}

/// The `Y_dq+` plot at the chosen bus as SimplusGT draws it (negative
/// and positive frequency side by side): the device there alone, the rest
/// of the system seen from the bus and the closed loop, and a sentence on
/// what the closed loop is there. `None` until the admittances are
/// computed (or when they failed: [`bode_curves`] says why).
pub fn bus_admittance_plot(net: &NetView) -> Option<(TwoSidedBode, String)> {
    let (kind, pts) = net.sequence.as_ref()?;
    let bus = &net.bus;
    let mut curves = Vec::new();
    let dev = net.spec().devices.iter().find(|d| d.bus == *bus && d.in_service);
    if let (Some(d), true) = (dev, pts.iter().any(|p| p.device.is_some())) {
        curves.push(ComplexCurve {
            label: format!("{} alone (device at {bus})", d.name),
            color: net.color_of(&d.name),
            dashed: false,
            points: pts.iter().filter_map(|p| p.device.map(|y| (p.f_hz, y))).collect(),
        });
    }
    curves.push(ComplexCurve {
        label: format!("rest of the system seen from {bus}"),
        color: GRID,
        dashed: false,
        points: pts.iter().map(|p| (p.f_hz, p.rest)).collect(),
    });
    let (label, note) = match kind {
        ClosedLoopKind::Machine => (
            format!("closed loop at {bus} (SimplusGT's bus admittance)"),
            format!(
                "Closed loop: SimplusGT's bus admittance at {bus}, a voltage perturbation at the machine's terminal with the whole system in the loop."
            ),
        ),
        ClosedLoopKind::Series => (
            format!("closed loop at {bus} (device and rest in series)"),
            format!(
                "Closed loop at {bus}: the device and the rest of the system in series, Y = Y_dev (Y_dev + Y_rest)\u{207b}\u{00b9} Y_rest."
            ),
        ),
        ClosedLoopKind::RestOnly => (
            format!("closed loop at {bus} (the rest: no device)"),
            format!(
                "Bus {bus} holds no device: nothing is in series with the rest, so the closed loop is the rest of the system itself."
            ),
        ),
    };
    curves.push(ComplexCurve {
        label,
        color: dev.map(|d| net.color_of(&d.name)).unwrap_or(GRID),
        dashed: true,
        points: pts.iter().map(|p| (p.f_hz, p.closed_loop)).collect(),
    });
    // Short enough for a phone-wide card; the x axes say which side is which.
    let title = format!("Ydq+ at {bus}, pu of the system base");
    Some((TwoSidedBode { title, symbol: "Ydq+".into(), curves, pixel_ratio: 1.0 }, note))
}

/// The waveforms of the run on screen: the y label of the shown signal and
/// one series per device.
pub fn waveforms(net: &NetView) -> (String, Vec<LineSeries>) {
    let k = match net.signal.as_str() {
        "q" => 1,
        "v" => 2,
        "w" => 3,
        _ => 0,
    };
    // The paper's inverters report on their own rating, SimplusGT's
    // devices on the system base.
    let machines = net.spec().devices.iter().any(|d| d.machine.is_some());
    let inverters = net.spec().devices.iter().any(|d| d.machine.is_none());
    let per = match (inverters, machines) {
        (_, false) => "pu of its rating",
        (false, true) => "pu of the system base",
        (true, true) => "pu: inverters of their rating, machines of the base",
    };
    let y_label = match k {
        0 => format!("P  ({per})"),
        1 => format!("Q  ({per})"),
        2 => "|v|  (pu)".to_string(),
        _ => "\u{03c9}/2\u{03c0}  (Hz)".to_string(),
    };
    let mut series = Vec::new();
    if let Some(Ok(r)) = &net.td {
        for (d, s) in r.devices.iter().zip(&r.series) {
            let pts = r.t.iter().zip(s).map(|(t, x)| (*t, if k == 3 { x[3] / (2.0 * PI) } else { x[k] })).collect();
            series.push(LineSeries { label: d.clone(), color: net.color_of(d), points: pts, dashed: false });
        }
    }
    (y_label, series)
}

/// The readouts card: its HTML and what the tests read of it.
#[derive(Clone, Debug, PartialEq)]
pub struct NetReadouts {
    pub html: String,
    /// Stable now (`None`: no reading).
    pub stable: Option<bool>,
    /// The first boundary's value and frequency (Hz), as shown; empty when
    /// there is none.
    pub crit: String,
    pub crit_f: String,
    /// Whether the loci on screen are for an older network.
    pub pending: bool,
}

/// Stable or not, the least-damped mode, the boundary of the locus
/// parameter in its range.
pub fn readouts(net: &NetView) -> NetReadouts {
    let mut rows = Vec::new();
    let stable = match &net.now {
        Some(Ok(now)) => {
            rows.push(now_html(net, now));
            Some(now.max_re < 0.0)
        }
        Some(Err(e)) => {
            rows.push(format!("<p class=\"bad\">No operating point: {}.</p>", esc(e)));
            None
        }
        None => None,
    };
    let fresh = net.loci.as_ref().is_some_and(|l| l.0 == net.loci_key());
    let (mut crit, mut crit_f) = (String::new(), String::new());
    match &net.loci {
        Some((_, l)) => {
            let pending = if fresh { "" } else { " <span class=\"help\">(updating\u{2026})</span>" };
            let label = net.label();
            let name = esc(&label.text());
            let body = if l.crossings.is_empty() {
                match l.stable_ends {
                    (Some(true), Some(true)) => format!("stable over the whole range of {name}"),
                    (Some(false), Some(false)) => format!("unstable over the whole range of {name}"),
                    _ => match &l.first_error {
                        Some(e) => format!(
                            "no boundary found in the range of {name} ({} points without an operating point: {})",
                            l.failed,
                            esc(e)
                        ),
                        None => format!("no change of stability in the range of {name}"),
                    },
                }
            } else {
                l.crossings
                    .iter()
                    .map(|c| {
                        format!(
                            "<b>{name} = {}</b> (unstable {} it), a {:.1} Hz mode of {}",
                            esc(&label.value_text(c.zg)),
                            if c.unstable_above { "above" } else { "below" },
                            c.freq_hz,
                            esc(&devices_of(&c.states))
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("; ")
            };
            rows.push(format!(
                "<p><b>Boundary</b> of {name} in {} .. {}: {body}{pending}</p>",
                fmt_num(label.shown_of(net.range.0.min(net.range.1))),
                esc(&label.value_text(net.range.0.max(net.range.1)))
            ));
            if let Some(c) = l.crossings.first() {
                (crit, crit_f) = (fmt_num(c.zg), format!("{:.3}", c.freq_hz));
            }
        }
        None => rows.push("<p class=\"help\">Boundary: computing the locus\u{2026}</p>".into()),
    }
    NetReadouts { html: rows.join(""), stable, crit, crit_f, pending: !fresh }
}

/// The verdict at the current value and the least-damped mode.
fn now_html(net: &NetView, now: &Now<NetworkSystem>) -> String {
    let verdict = if now.max_re < 0.0 {
        format!("<b class=\"good\">stable</b> (rightmost real part {:.2} 1/s)", now.max_re)
    } else {
        format!("<b class=\"bad\">unstable</b> (rightmost real part +{:.2} 1/s)", now.max_re)
    };
    let least = stability_of_modes(&now.modes)
        .map(|r| {
            let m = &r.least_damped;
            format!(
                "<p><b>Least-damped mode</b>: &lambda; = {:.2} &plusmn; j{:.1} 1/s, {:.2} Hz, &zeta; = {:.3}; {}</p>",
                m.eigenvalue[0],
                m.eigenvalue[1].abs(),
                m.freq_hz,
                m.damping,
                esc(&who(&m.devices))
            )
        })
        .unwrap_or_default();
    // Without an infinite bus one eigenvalue is the common rotation of
    // every angle: said, and left out of the verdict.
    let reference = if now.modes.iter().any(|m| m.reference) {
        ", one of them the reference mode at 0 (the common rotation of every angle, not counted)"
    } else {
        ""
    };
    let label = net.label();
    format!(
        "<p><b>At {} = {}</b>: {verdict}; {} states{reference}.</p>{least}",
        esc(&label.text()),
        esc(&label.value_text(net.value())),
        now.eigs.len()
    )
}

/// The devices a crossing's top states belong to (`device.state` names),
/// with their summed share.
pub fn devices_of(states: &[(String, f64)]) -> String {
    let mut sums: Vec<(String, f64)> = Vec::new();
    for (s, p) in states {
        let dev = s.split('.').next().unwrap_or(s).to_string();
        match sums.iter_mut().find(|x| x.0 == dev) {
            Some(x) => x.1 += p,
            None => sums.push((dev, *p)),
        }
    }
    sums.sort_by(|a, b| b.1.total_cmp(&a.1));
    sums.truncate(3);
    who(&sums)
}

/// The ranked parameters of the selected pole when the ranking is for it,
/// else "ranking" or nothing (no pole selected).
pub fn ranking_html(net: &NetView) -> String {
    let key = net.sens_key();
    match &net.sens {
        _ if key.is_empty() => String::new(),
        Some((k, Ok(r))) if *k == key => {
            let items: String = r
                .ranked
                .iter()
                .take(6)
                .map(|r| {
                    format!(
                        "<li data-param=\"{}\" data-re=\"{}\">{} <span class=\"sens-v\">{:+} 1/s</span></li>",
                        esc(&r.param),
                        r.re_scaled,
                        esc(&r.direction),
                        round_sig(r.re_scaled, 3)
                    )
                })
                .collect();
            format!(
                "<p class=\"sens-h\"><b>What moves this pole</b> (Re of p d&lambda;/dp: the shift of its real part for a +100 % change)</p><ol class=\"sens-list\">{items}</ol>"
            )
        }
        Some((k, Err(e))) if *k == key => format!("<p class=\"help\">No ranking for this pole: {}.</p>", esc(e)),
        _ => "<p class=\"help\">Ranking the parameters that move this pole\u{2026}</p>".into(),
    }
}
