//! The readouts table (`#readouts-body`): one row per shown mode with its
//! verdict at the current Zg, least-damped mode, the stability changes over
//! the sweep, and the `data-mode`, `data-stable`, `data-crit-zg` and
//! `data-crit-f` attributes the tests read.

use super::{esc, fmt_num, hex, say_once, App};
use crate::plot::palette::mode_color;

impl App {
    pub(super) fn write_readouts(&self) {
        let inner = self.inner.borrow();
        let st = &inner.st;
        let zg = st.sc.zg;
        let mut rows = String::new();
        let shown = st.shown_modes();
        let model_key = st.model_key();
        let op_errors: Vec<(&str, String)> = shown
            .iter()
            .filter_map(|&(i, name, _)| match &inner.slots[i].now {
                Some(Err(e)) => Some((name, e.clone())),
                _ => None,
            })
            .collect();
        let said = say_once(&op_errors, shown.len());
        // Every shown mode failed for one reason: one cell spanning the rows.
        let one_reason = shown.len() > 1 && said.len() == 1 && op_errors.len() == shown.len();
        for (row, &(i, name, _)) in shown.iter().enumerate() {
            let slot = &inner.slots[i];
            let c = hex(mode_color(name));
            let (verdict, stable_attr, least, states) = match &slot.now {
                Some(Ok(n)) => {
                    let v = if n.stable() {
                        format!(
                            "<span class=\"ok\">stable</span><br><small>max Re &lambda; = {:.2} 1/s</small>",
                            n.max_re
                        )
                    } else {
                        format!(
                            "<span class=\"bad\">unstable</span><br><small>max Re &lambda; = {:+.2} 1/s</small>",
                            n.max_re
                        )
                    };
                    let (least, states) = match n.least_damped() {
                        Some(m) => (
                            format!("{:.2} Hz, &zeta; = {:.4}", m.freq_hz, m.damping),
                            m.participation
                                .iter()
                                .take(3)
                                .map(|(s, f)| format!("{} {:.2}", esc(s), f))
                                .collect::<Vec<_>>()
                                .join(", "),
                        ),
                        None => ("&ndash;".into(), String::new()),
                    };
                    (v, if n.stable() { "true" } else { "false" }, least, states)
                }
                Some(Err(e)) => {
                    (format!("<span class=\"bad\">{}</span>", esc(e)), "error", "&ndash;".into(), String::new())
                }
                None => ("&ndash;".into(), "", "&ndash;".into(), String::new()),
            };
            let (crit, crit_zg, crit_f) = match &slot.locus {
                Some(l) if !l.crossings.is_empty() => {
                    let text: Vec<String> = l
                        .crossings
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
                        .collect();
                    (text.join("<br>"), format!("{:.6}", l.crossings[0].zg), format!("{:.4}", l.crossings[0].freq_hz))
                }
                Some(l) => {
                    let (lo, hi) = (l.zgs.first().copied().unwrap_or(0.0), l.zgs.last().copied().unwrap_or(0.0));
                    let t = match l.stable_ends.0.or(l.stable_ends.1) {
                        Some(true) => format!("stable throughout {lo:.2}&ndash;{hi:.2} pu"),
                        Some(false) => {
                            format!("<span class=\"bad\">unstable throughout</span> {lo:.2}&ndash;{hi:.2} pu")
                        }
                        None => "no operating point in the range".into(),
                    };
                    let t = if l.failed > 0 {
                        format!(
                            "{t}<br><small title=\"{}\">{} of {} points have no operating point</small>",
                            esc(l.first_error.as_deref().unwrap_or("")),
                            l.failed,
                            l.zgs.len()
                        )
                    } else {
                        t
                    };
                    (t, String::new(), String::new())
                }
                None => ("&ndash;".into(), String::new(), String::new()),
            };
            let verdict_cell = match (one_reason, row) {
                (false, _) => format!("<td data-label=\"at this Zg\">{verdict}</td>"),
                (true, 0) => format!(
                    "<td data-label=\"at this Zg\" rowspan=\"{}\" class=\"one-reason\"><span class=\"bad\">{}: {}</span></td>",
                    shown.len(),
                    esc(&said[0].0),
                    esc(&said[0].1)
                ),
                (true, _) => String::new(),
            };
            // A locus for an older model stays shown until the worker's new
            // one arrives: say so.
            let pending = slot.locus.is_some() && slot.key != model_key;
            let crit =
                if pending { format!("<small class=\"pending\">updating&hellip;</small><br>{crit}") } else { crit };
            rows.push_str(&format!(
                "<tr data-mode=\"{name}\" data-crit-pending=\"{pending}\" data-stable=\"{stable_attr}\" data-crit-zg=\"{crit_zg}\" data-crit-f=\"{crit_f}\">\
                 <th scope=\"row\"><span class=\"swatch\" style=\"background:{c}\"></span>{name}</th>\
                 {verdict_cell}<td data-label=\"least damped\">{least}</td>\
                 <td data-label=\"boundary\">{crit}</td><td data-label=\"top states\"><small>{states}</small></td>\
                 <td data-label=\"scenario\"><button type=\"button\" class=\"link\" data-export-mode=\"{i}\">JSON</button></td></tr>"
            ));
        }
        if rows.is_empty() {
            rows = "<tr><td colspan=\"6\" class=\"help\">No mode shown: tick one under &ldquo;Modes shown&rdquo;.</td></tr>".into();
        }
        self.set_html("readouts-body", &rows);
        self.set_text("readouts-zg", &format!("{} pu (SCR {:.3})", fmt_num(zg), 1.0 / zg));
        let op_text: Vec<String> =
            said.iter().map(|(who, msg)| format!("{who} at Zg = {} pu: {msg}.", fmt_num(zg))).collect();
        self.set_text("op-error", &op_text.join(" "));
    }
}
