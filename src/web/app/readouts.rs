//! The readouts table (`#readouts-body`), written from
//! [`crate::page::readouts`]: one row per shown mode with its verdict at the
//! current Zg, least-damped mode, the stability changes over the sweep, and
//! the `data-mode`, `data-stable`, `data-crit-zg`, `data-crit-f` and
//! `data-crit-pending` attributes the tests read.

use super::{esc, fmt_num, hex, App};
use crate::page::readouts::{
    hz_dq_abc, readouts, rg_pu, scr_text, Boundary, ModeReadout, ModeResults, Readouts, Verdict,
};
use crate::plot::palette::mode_color;

impl App {
    pub(super) fn write_readouts(&self) {
        let (r, zg) = {
            let inner = self.inner.borrow();
            let r = readouts(&inner.st, |i| {
                let s = &inner.slots[i];
                ModeResults { now: s.now.as_ref(), locus: s.locus.as_deref(), key: &s.key }
            });
            (r, inner.st.sc.zg)
        };
        let (f0, rg) = {
            let inner = self.inner.borrow();
            (inner.st.sc.base.f0, rg_pu(&inner.st))
        };
        let mut rows: String = r.rows.iter().enumerate().map(|(k, row)| readout_row(&r, k, row, f0)).collect();
        if rows.is_empty() {
            rows = "<tr><td colspan=\"6\" class=\"help\">No mode shown: tick one under &ldquo;Modes shown&rdquo;.</td></tr>".into();
        }
        self.put_html("readouts-body", rows);
        self.set_text("readouts-zg", &format!("{} pu ({})", fmt_num(zg), scr_text(zg, rg)));
        let op_text: Vec<String> =
            r.said.iter().map(|(who, msg)| format!("{who} at Zg = {} pu: {msg}.", fmt_num(zg))).collect();
        self.set_text("op-error", &op_text.join(" "));
    }
}

/// Row `k` of the table.
fn readout_row(r: &Readouts, k: usize, row: &ModeReadout, f0: f64) -> String {
    let name = row.name;
    let c = hex(mode_color(name));
    let verdict = match &row.verdict {
        Verdict::Stable(re) => {
            format!("<span class=\"ok\">stable</span><br><small title=\"the rightmost pole decides stability\">rightmost pole: Re &lambda; = {re:.2} 1/s</small>")
        }
        Verdict::Unstable(re) => {
            format!("<span class=\"bad\">unstable</span><br><small title=\"the rightmost pole decides stability\">rightmost pole: Re &lambda; = {re:+.2} 1/s</small>")
        }
        Verdict::Failed(e) => format!("<span class=\"bad\">{}</span>", esc(e)),
        Verdict::Unknown => "&ndash;".into(),
    };
    let (least, states) = match &row.least {
        Some(m) => (
            format!("{}, &zeta; = {:.4}", hz_dq_abc(m.freq_hz, f0), m.damping),
            m.states.iter().map(|(s, f)| format!("{} {:.2}", esc(s), f)).collect::<Vec<_>>().join(", "),
        ),
        None => ("&ndash;".into(), String::new()),
    };
    let crit = match &row.boundary {
        Boundary::Crossings(cs) => cs
            .iter()
            .map(|x| {
                format!(
                    "unstable {} Z<sub>g</sub> = <b>{:.4} pu</b> (SCR {:.3}), {:.2} Hz",
                    if x.unstable_above { "above" } else { "below" },
                    x.zg,
                    1.0 / x.zg,
                    x.freq_hz
                )
            })
            .collect::<Vec<_>>()
            .join("<br>"),
        Boundary::Throughout { stable, lo, hi, failed, points, first_error } => {
            let t = match stable {
                Some(true) => format!("stable throughout {lo:.2}&ndash;{hi:.2} pu"),
                Some(false) => format!("<span class=\"bad\">unstable throughout</span> {lo:.2}&ndash;{hi:.2} pu"),
                None => "no operating point in the range".into(),
            };
            if *failed > 0 {
                format!(
                    "{t}<br><small title=\"{}\">{failed} of {points} points have no operating point</small>",
                    esc(first_error)
                )
            } else {
                t
            }
        }
        Boundary::Unknown => "&ndash;".into(),
    };
    let verdict_cell = match (r.one_reason, k) {
        (false, _) => format!("<td data-label=\"at this Zg\">{verdict}</td>"),
        (true, 0) => format!(
            "<td data-label=\"at this Zg\" rowspan=\"{}\" class=\"one-reason\"><span class=\"bad\">{}: {}</span></td>",
            r.rows.len(),
            esc(&r.said[0].0),
            esc(&r.said[0].1)
        ),
        (true, _) => String::new(),
    };
    let pending = row.pending;
    let crit = if pending { format!("<small class=\"pending\">updating&hellip;</small><br>{crit}") } else { crit };
    let (crit_zg, crit_f) = row.crit_attrs();
    let (stable_attr, i) = (row.verdict.attr(), row.index);
    format!(
        "<tr data-mode=\"{name}\" data-crit-pending=\"{pending}\" data-stable=\"{stable_attr}\" data-crit-zg=\"{crit_zg}\" data-crit-f=\"{crit_f}\">\
         <th scope=\"row\"><span class=\"swatch\" style=\"background:{c}\"></span>{name}</th>\
         {verdict_cell}<td data-label=\"least damped\">{least}</td>\
         <td data-label=\"boundary\">{crit}</td><td data-label=\"top states\"><small>{states}</small></td>\
         <td data-label=\"scenario\"><button type=\"button\" class=\"link\" data-export-mode=\"{i}\">JSON</button></td></tr>"
    )
}
