//! The Markdown of REPRODUCTION.md: fixed sentences around the numbers of
//! [`super::evidence`] and the verdicts of [`super::verdict`], in the order
//! of [`super::table::CLAIMS`]. No number of the paper is written here; they
//! come from the table.

use super::evidence::{Evidence, ModeEvidence, Variant, PRESETS};
use super::table::{self, claim, Claim, Kind, CLAIMS};
use super::verdict::{applies, crit_text, hz, independent, judge, resonance, y_plus_abs, Outcome, Verdict};
use crate::model::presets::preset;
use crate::model::{Mode, Scenario};
use num_complex::Complex64;
use serde_json::Value;
use std::fmt::Write;

/// Every verdict with what it means, for the key.
const KEY: [(Verdict, &str); 14] = [
    (Verdict::Reproduced, "the tool finds it with a preset that was not tuned to it"),
    (
        Verdict::FollowsFromCalibrated,
        "the tool finds it, but it follows from other claims (named) of which at least one was calibrated: the \
         judge derives this from the claims' dependencies (a margin or SCR-range comparison from the two modes' \
         sweep claims, an admittance ordering A > B from A > X and X > B)",
    ),
    (
        Verdict::MatchedByCalibration,
        "the tool finds it, but the preset was chosen to produce it: agreement by construction, not a prediction",
    ),
    (
        Verdict::FrequencyDiffers { calibrated: false },
        "the instability or the decay is there, its frequency is outside the tolerance",
    ),
    (Verdict::FrequencyDiffers { calibrated: true }, "the same, for a behaviour the preset was tuned to produce"),
    (Verdict::HoldsInPart, "holds for part of the sweep, the band or the modes only (which part is given)"),
    (
        Verdict::MetricDependent,
        "fails in \\|Y+\\| (the complex-vector dq admittance of the paper's Fig. 2) everywhere in the band, holds in \
         the largest singular value sigma_max of Y_dq (a metric the paper does not use)",
    ),
    (Verdict::NotReproduced, "the tool's numbers contradict it"),
    (Verdict::OutOfScope, "a hardware result the tool cannot test"),
    (Verdict::NotModelled, "the model has no part for it; what the tool reports instead is given"),
    (Verdict::PaperInconsistent, "the paper contradicts itself"),
    (Verdict::PaperOmits, "the paper does not give what the model needs"),
    (Verdict::NoEffect, "a difference of set-up that the tool shows to have no effect"),
    (Verdict::PaperConsistent, "a statement of the paper about its own numbers that checks out against them"),
];

/// Where the appendix goes, relative to the document.
pub const APPENDIX: &str = "docs/reproduction-cures.md";

/// HYB_PLL without `hpll.rv` and `hpll.kqp`, in one clause from the
/// evidence: where it is stable and where not.
fn hyb_pll_as_written(ev: &Evidence) -> String {
    let sweep = table::PLL_SWEEP;
    let in_sweep: Vec<&(f64, Complex64)> =
        ev.hyb_pll_rhp.iter().filter(|(z, _)| *z >= sweep.0 - 1e-9 && *z <= sweep.1 + 1e-9).collect();
    let all_unstable = in_sweep.iter().all(|(_, l)| l.re > 0.0);
    let mut t = String::new();
    let limits: Vec<String> = ev.hyb_pll_strong.iter().map(strong_text).collect();
    t.push_str(&limits.join("; "));
    let _ = write!(
        t,
        "; on the paper's sweep Zg {} -> {} pu, exporting, it is {} at the {} points checked (literal gains)",
        sweep.0,
        sweep.1,
        if all_unstable { "unstable" } else { "not unstable" },
        in_sweep.len()
    );
    t
}

/// HYB_PLL as written around [`super::evidence::STRONG_GRID_ZG`], in words.
fn strong_text(g: &super::evidence::StrongGrid) -> String {
    let (lo, hi) = super::evidence::STRONG_SCAN;
    let edge = |c: &Option<crate::analysis::sweep::Critical>, end: f64| match c {
        Some(c) => (c.zg, format!("{:.4}", c.zg)),
        None => (end, format!("{end} (the end of the scan)")),
    };
    let (z0, t0) = edge(&g.stronger, lo);
    let (z1, t1) = edge(&g.weaker, hi);
    if g.stable_at {
        format!(
            "with the {} it is stable for Zg {t0} to {t1} pu (SCR {:.2} to {:.2}) and unstable beyond",
            g.label,
            1.0 / z1,
            1.0 / z0
        )
    } else {
        format!("with the {} it is unstable at Zg {} pu", g.label, super::evidence::STRONG_GRID_ZG)
    }
}

/// The five-line bottom line, computed from the verdicts.
fn bottom_line(s: &mut String, ev: &Evidence) {
    let v = |id: &str, p: &str| judge(claim(id), p, ev);
    let headline = ["fig5-gfl", "fig6-gfm", "fig7-gfl", "fig8-gfm"];
    let appears = |p: &str| headline.iter().filter(|id| v(id, p).verdict.class() <= 1).count();
    let lit_n = appears("paper-literal");
    let matched = headline.iter().filter(|id| v(id, "paper-demo").verdict == Verdict::MatchedByCalibration).count();
    let resting: Vec<String> = super::evidence::REMOVABLE_LAWS
        .iter()
        .filter_map(|law| {
            let ids: Vec<String> = headline
                .iter()
                .filter(|id| {
                    let o = v(id, "paper-demo");
                    o.rests_on.iter().any(|(k, w)| *k == law.key && w.class() > o.verdict.class())
                })
                .map(|id| format!("{} {}", claim(id).mode, claim(id).figure))
                .collect();
            (!ids.is_empty()).then(|| format!("without `{}` {} fail", law.key, ids.join(", ")))
        })
        .collect();
    let laws: Vec<String> = {
        let mut l: Vec<String> = super::evidence::REMOVABLE_LAWS
            .iter()
            .filter(|law| Mode::PAPER.iter().any(|(_, m)| (law.present)(&preset("paper-demo", *m).expect("preset"))))
            .map(|law| format!("`{}`", law.key))
            .collect();
        if let Some(x) = super::verdict::laws_not_in_paper(ev.get("paper-demo", "HYB_PLL")) {
            l.extend(x.split(", ").filter_map(|x| x.split(" = ").next()).map(|k| format!("`{k}`")));
        }
        l
    };
    let gains = departures_all("paper-literal", "paper-demo").len().saturating_sub(laws.len());
    let fig2: Vec<&Claim> = CLAIMS
        .iter()
        .filter(|c| matches!(c.kind, Kind::AdmittanceAbove { .. } | Kind::PositiveDamping { .. }))
        .collect();
    let fig2_hold = |p: &str| fig2.iter().filter(|c| applies(c, p) && v(c.id, p).verdict.supports()).count();
    let fig2_n = |p: &str| fig2.iter().filter(|c| applies(c, p)).count();
    let fig2_neg =
        |p: &str| fig2.iter().filter(|c| applies(c, p) && v(c.id, p).other_side.is_some_and(|x| x.supports())).count();
    let fig2_calibrated = |p: &str| {
        fig2.iter()
            .filter(|c| applies(c, p) && v(c.id, p).verdict.supports() && v(c.id, p).verdict != Verdict::Reproduced)
            .count()
    };
    let exp = v("experiments", "paper-demo");
    let _ = writeln!(
        s,
        "**Bottom line.**\n\n\
         1. With the paper's tables read literally (paper-literal), {lit_n} of the four headline instabilities \
         (GFL and GFM losing stability along the sweeps, Figs. 5 and 6, and after the steps, Figs. 7 and 8) appear.\n\
         2. With {gains} retuned values and {} laws the paper does not have ({}), paper-demo matches {matched} of the \
         4 by calibration, not prediction; {}.\n\
         3. The hybrids' stability over their sweeps: HYB_DROOP's is {} with the literal gains and {} with \
         paper-demo's. HYB_PLL as written is a strong-grid scheme ({}); it is stable on the paper's sweep only with \
         `hpll.rv` (paper-demo: {}) or `hpll.kqp` ({}: {}).\n\
         4. Fig. 2 (port admittance, judged in \\|Y+\\|): of its relations, {} of {} hold with paper-literal, {} of {} \
         with paper-demo, {} of {} of HYB_PLL's with {} ({} of them by calibration or following from it); on the \
         negative side of 0 Hz (-{} to -{} Hz) {} of them hold with paper-literal, {} with paper-demo, {} with {}.\n\
         5. The experiments (Sec. IV): {}; the tool is an averaged model of the simulated system, not the platform.\n",
        laws.len(),
        laws.join(", "),
        if resting.is_empty() { "none rests on the added laws".to_string() } else { resting.join("; ") },
        v("fig6-hyb-droop", "paper-literal").verdict,
        v("fig6-hyb-droop", "paper-demo").verdict,
        hyb_pll_as_written(ev),
        v("fig5-hyb-pll", "paper-demo").verdict,
        table::CANDIDATE,
        v("fig5-hyb-pll", table::CANDIDATE).verdict,
        fig2_hold("paper-literal"),
        fig2_n("paper-literal"),
        fig2_hold("paper-demo"),
        fig2_n("paper-demo"),
        fig2_hold(table::CANDIDATE),
        fig2_n(table::CANDIDATE),
        table::CANDIDATE,
        fig2_calibrated(table::CANDIDATE),
        table::LOW_BAND.1,
        table::LOW_BAND.0,
        fig2_neg("paper-literal"),
        fig2_neg("paper-demo"),
        fig2_neg(table::CANDIDATE),
        table::CANDIDATE,
        exp.verdict,
    );
}

/// The sampling frequency assumed to read the delay, kHz (the paper gives
/// none).
const ASSUMED_FS_KHZ: f64 = 10.0;

/// Table II's two line inductances (H), from the claim table.
fn line_labels_h() -> Option<(f64, f64)> {
    CLAIMS.iter().find_map(|c| match c.kind {
        Kind::LineLabels { strong_h, weak_h } => Some((strong_h, weak_h)),
        _ => None,
    })
}

/// What the model leaves out (fixed: a property of the model, not a result).
fn cannot_model(s: &mut String) {
    let rating = CLAIMS
        .iter()
        .find_map(|c| match c.kind {
            Kind::Experiment { rating_w, .. } => Some(format!("{:.1} kW ", rating_w / 1000.0)),
            _ => None,
        })
        .unwrap_or_default();
    let _ = writeln!(
        s,
        "**What the tool cannot model.** It is an averaged model of the paper's single inverter on an infinite \
         bus: no PWM or switching ripple, no sensors or their filters (the computation and PWM delay is one \
         rational approximation), no current limiter, an ideal DC link (no DC-link voltage dynamics), and no \
         model of the {rating}hardware platform, so the experiments cannot be tested.\n"
    );
}

/// A scenario value by its JSON path, as the document prints it.
fn json_at(sc: &Scenario, path: &str) -> String {
    let v = serde_json::from_str::<Value>(&sc.to_json()).expect("scenario JSON");
    let found = path.split('.').try_fold(&v, |v, k| v.get(k));
    match found {
        Some(Value::String(x)) => x.clone(),
        Some(x) => x.to_string(),
        None => "-".into(),
    }
}

/// What the paper leaves open, and what the tool chose: read from the
/// paper-literal scenarios, so the list cannot drift from the code.
fn left_open(s: &mut String, ev: &Evidence) {
    let lit = &ev.get("paper-literal", "GFL").scenario;
    let (q, p) = match lit.op {
        crate::model::scenario::OpSpec::PQ { p, q } => (format!("Q = {q} pu"), p),
        crate::model::scenario::OpSpec::PV { p, v } => (format!("|V_pcc| = {v} pu"), p),
    };
    let labels = ev.line_labels.zip(ev.line_labels_phase_peak);
    let _ = writeln!(
        s,
        "**What the paper leaves open, and what the tool chose** (paper-literal reads the tables literally, but \
         needs these choices too; they are the tool's, not the paper's):\n\n\
         - operating point: P = {p} pu, {q} (the paper states neither);\n\
         - delay: `delay.type` = {}, `delay.Td` = {} s (the paper gives no delay and no switching frequency; this is \
         {:.1} sampling periods at an assumed {ASSUMED_FS_KHZ} kHz);\n\
         - grid voltage: {} V read as `base.Vg_kind` = {} on S = {} W; the pu Zg of every inductance depends on this \
         unstated base{};\n\
         - dq transform: `ctrl.dq` = {}; gain units: `ctrl.loop_units` = {}, `ctrl.pll_units` = {}, \
         `ctrl.droop_units` = {} (the tables give no units);\n\
         - P and Q measured at `ctrl.p_meas` = {};\n\
         - the frame of the quoted frequencies: read as dq-frame damped frequencies (below).\n",
        json_at(lit, "delay.type"),
        json_at(lit, "delay.Td"),
        lit.delay.td * ASSUMED_FS_KHZ * 1e3,
        lit.base.vg,
        json_at(lit, "base.Vg_kind"),
        lit.base.sbase,
        labels
            .zip(line_labels_h())
            .map(|(([(zs, _), (zw, _)], [(ps, _), (pw, _)]), (hs, hw))| format!(
                " (Table II's {:.0} mH and {:.0} mH are Zg {zs:.3} and {zw:.3} pu on this base, {ps:.3} and {pw:.3} pu if \
                 the voltage were a phase peak)",
                hs * 1e3,
                hw * 1e3
            ))
            .unwrap_or_default(),
        json_at(lit, "ctrl.dq"),
        json_at(lit, "ctrl.loop_units"),
        json_at(lit, "ctrl.pll_units"),
        json_at(lit, "ctrl.droop_units"),
        json_at(lit, "ctrl.p_meas"),
    );
}

fn esc(s: &str) -> String {
    s.replace('|', "\\|")
}

/// Leaves of a JSON value as `path = value`.
fn leaves(v: &Value, path: &str, out: &mut Vec<(String, Value)>) {
    match v {
        Value::Object(m) => {
            for (k, x) in m {
                leaves(x, &if path.is_empty() { k.clone() } else { format!("{path}.{k}") }, out);
            }
        }
        _ => out.push((path.to_string(), v.clone())),
    }
}

/// Every key where `b` differs from `a`, as `key a -> b`; the mode and the
/// per-mode Zg/step defaults are left out.
fn departures(a: &Scenario, b: &Scenario) -> Vec<String> {
    let parse = |s: &Scenario| serde_json::from_str::<Value>(&s.to_json()).expect("scenario JSON");
    let (mut la, mut lb) = (Vec::new(), Vec::new());
    leaves(&parse(a), "", &mut la);
    leaves(&parse(b), "", &mut lb);
    lb.iter()
        .filter(|(k, _)| k != "mode")
        .filter_map(|(k, vb)| {
            let va = la.iter().find(|(ka, _)| ka == k).map(|x| &x.1);
            (va != Some(vb)).then(|| {
                let show = |v: Option<&Value>| v.map(|v| v.to_string()).unwrap_or_else(|| "-".into());
                format!("`{k}` {} -> {}", show(va), show(Some(vb)))
            })
        })
        .collect()
}

/// The union of the departures over the four modes, in first-seen order.
fn departures_all(a: &str, b: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for (_, mode) in Mode::PAPER {
        let (sa, sb) = (preset(a, mode).expect("preset"), preset(b, mode).expect("preset"));
        for d in departures(&sa, &sb) {
            if !out.contains(&d) {
                out.push(d);
            }
        }
    }
    out
}

fn outcomes(c: &Claim, ev: &Evidence) -> Vec<(&'static str, Option<Outcome>)> {
    PRESETS.iter().map(|p| (*p, applies(c, p).then(|| judge(c, p, ev)))).collect()
}

fn paper_value(c: &Claim) -> String {
    let sweep = |s: (f64, f64)| format!("Zg {} -> {} pu", s.0, s.1);
    match c.kind {
        Kind::LosesStability { sweep: s, freq_hz } => format!("{}: unstable, about {freq_hz} Hz", sweep(s)),
        Kind::StableThroughout { sweep: s } => format!("{}: stable throughout", sweep(s)),
        Kind::Step { step, grows, freq_hz } => format!(
            "Zg {} -> {} pu: {}, about {freq_hz} Hz",
            step.zg_from,
            step.zg_to,
            if grows { "grows" } else { "decays" }
        ),
        Kind::AdmittanceAbove { other, band } => {
            format!("{} above {other} near 0 Hz (read as {}-{} Hz)", c.mode, band.0, band.1)
        }
        Kind::PositiveDamping { band } => format!("Re Y+ > 0 near 0 Hz (read as {}-{} Hz)", band.0, band.1),
        Kind::MarginLarger { other, sweep: s } => format!("margin larger than {other}'s, {}", sweep(s)),
        Kind::WiderScrRange { other } => format!("stable SCR range wider than {other}'s"),
        Kind::AxisCharacter { band } => format!("d voltage-like, q current-like ({}-{} Hz)", band.0, band.1),
        Kind::Experiment { experiment, rating_w, .. } => format!(
            "{:.1} kW platform: {} Hz",
            rating_w / 1000.0,
            experiment.iter().map(|f| f.to_string()).collect::<Vec<_>>().join(", ")
        ),
        Kind::CaptionScr { step_of } => {
            let st = claim(step_of).step().expect("a step claim");
            format!(
                "SCR {} from {} to {}",
                if st.caption_says_decrease { "decreases" } else { "increases" },
                st.caption_scr.0,
                st.caption_scr.1
            )
        }
        Kind::LineLabels { strong_h, weak_h } => {
            format!("strong grid Lg = {:.0} mH, weak grid Lg = {:.0} mH", strong_h * 1e3, weak_h * 1e3)
        }
        Kind::VoltagePiGiven { modes } => format!("kpv, kiv given for {} only", modes.join(" and ")),
        Kind::StepTime { step_of } => format!("step at t = {} s", claim(step_of).step().expect("a step claim").t_paper),
        Kind::Overcurrent { .. } => String::new(),
    }
}

/// A detail table: one row per claim and preset judged.
fn claims_table(s: &mut String, ids: &[&str], ev: &Evidence) {
    let _ = writeln!(s, "| claim (paper) | preset | the tool's numbers | verdict |\n|---|---|---|---|");
    for id in ids {
        let c = claim(id);
        let mut first = true;
        for (p, o) in outcomes(c, ev) {
            let Some(o) = o else { continue };
            let head = if first {
                let who = if c.mode.is_empty() { String::new() } else { format!("**{}**, ", c.mode) };
                let value = paper_value(c);
                let value = if value.is_empty() { String::new() } else { format!(" ({})", esc(&value)) };
                format!("{who}{}: {}{value}", c.figure, esc(c.text))
            } else {
                String::new()
            };
            first = false;
            let _ = writeln!(s, "| {head} | {p} | {} | **{}** |", o.measured, esc(&o.label()));
        }
    }
    s.push('\n');
}

fn eig_text(l: Complex64, digits: usize) -> String {
    if l.im == 0.0 {
        format!("{:.3} (real)", l.re)
    } else {
        format!("{:.3} +- j{:.digits$} ({:.2} Hz)", l.re, l.im.abs(), hz(l))
    }
}

fn variant_row(s: &mut String, v: &Variant) {
    let e = |r: &Result<Complex64, String>| r.as_ref().map(|l| eig_text(*l, 1)).unwrap_or_else(|e| e.clone());
    let sweep = if v.stable_throughout {
        format!("stable throughout (rightmost real part at most {:.2} 1/s)", v.worst.map(|w| w.1).unwrap_or(f64::NAN))
    } else {
        let w = v.worst.map(|(z, r)| format!("; worst {r:+.2} 1/s at Zg {z:.3}")).unwrap_or_default();
        match &v.critical {
            Some(c) => format!(
                "{} at Zg {:.4} pu, {:.2} Hz{w}",
                if c.loses_stability { "loses stability" } else { "regains stability" },
                c.zg,
                c.freq_hz
            ),
            None => format!("unstable throughout{w}"),
        }
    };
    let _ = writeln!(
        s,
        "| {} | {} | {} | {} | {} | **{}** |",
        v.label,
        e(&v.at_from),
        e(&v.at_to),
        sweep,
        v.step_text,
        if v.is_cure() { "yes" } else { "no" }
    );
}

fn band_row(s: &mut String, m: &ModeEvidence) {
    let span = |f: &dyn Fn(&super::evidence::BandPoint) -> f64| {
        m.band.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
    };
    let yp = span(&|p| p.y_plus.norm());
    let sg = span(&|p| p.sigma);
    let re = span(&|p| p.y_plus.re);
    let neg = |f: &dyn Fn(&super::evidence::BandPoint) -> f64| {
        m.band_neg.iter().map(f).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
    };
    let (yn, rn) = (neg(&|p| p.y_plus.norm()), neg(&|p| p.y_plus.re));
    let res = resonance(&m.band)
        .map(|(f, peak, med)| format!("peak {peak:.1} pu at {f:.2} Hz (median {med:.2})"))
        .unwrap_or_else(|| "none".into());
    let _ = writeln!(
        s,
        "| {} | {} | {:.3}-{:.3} | {:.3}-{:.3} | {:+.3} to {:+.3} | {res} | {:.3}-{:.3} | {:+.3} to {:+.3} |",
        m.name, m.preset, yp.0, yp.1, sg.0, sg.1, re.0, re.1, yn.0, yn.1, rn.0, rn.1
    );
}

/// Writes the document.
pub fn markdown(ev: &Evidence, figures: &[(String, String)]) -> String {
    let mut s = String::new();
    let fig = |name: &str| figures.iter().find(|(p, _)| p.ends_with(name)).map(|(p, _)| p.clone()).unwrap_or_default();
    let demo = |n: &str| ev.get("paper-demo", n);
    let lit = |n: &str| ev.get("paper-literal", n);
    let cand = table::CANDIDATE;
    let (pll, droop) = (table::PLL_STEP, table::DROOP_STEP);

    let _ = writeln!(s, "# Reproducing the paper\n");
    bottom_line(&mut s, ev);
    let _ = writeln!(
        s,
        "Generated by `hvc reproduce` from the model in this repository; `hvc reproduce --check` (run by the test \
         command) fails if this file, its appendix [{APPENDIX}]({APPENDIX}) or its figures no longer match the \
         code. Every number below is computed when the command runs; the paper's own numbers come from one table \
         of claims in `src/reproduce/table.rs` (figure, mode, sweep or step, the paper's value, tolerance, kind of \
         check), which drives both the computations and this text.\n"
    );
    cannot_model(&mut s);
    left_open(&mut s, ev);
    let _ = writeln!(
        s,
        "Frequencies of eigenvalues are dq-frame damped frequencies `|Im lambda|/2pi` (dq 0 Hz is the {} Hz \
         fundamental). The PLL modes run the paper's step Zg {} -> {} pu, the droop modes {} -> {} pu, at \
         t = {} s of a {} s run. Frequencies are compared with a tolerance of {:.0} %.\n",
        demo("GFL").scenario.base.f0,
        pll.zg_from,
        pll.zg_to,
        droop.zg_from,
        droop.zg_to,
        demo("GFL").scenario.step.t,
        demo("GFL").scenario.sim.t,
        100.0 * claim("fig5-gfl").tolerance
    );

    // Presets.
    let _ = writeln!(s, "## The parameter sets\n");
    let calibrated_for = |p: &str| -> String {
        let ids: Vec<String> = CLAIMS
            .iter()
            .filter(|c| c.calibrated_by.contains(&p))
            .map(|c| format!("{} {} ({})", c.mode, c.figure, c.id))
            .collect();
        ids.join(", ")
    };
    let _ = writeln!(
        s,
        "- **paper-literal**: the paper's tables read literally (MODEL.md section 9 defaults). The table gives no \
         voltage PI for HYB_PLL, so HYB_PLL uses GFM's.\n\
         - **paper-demo**: gains chosen so that the phenomena the paper describes appear. It departs from the \
         paper's text in every one of these keys (paper-literal -> paper-demo, SI units): {}. That is: every \
         tabulated gain but kpi, a voltage feed-forward `vff = 1` where eq. (3) has none, a shorter delay, a Q-V \
         droop on the droop modes (the paper tabulates none) and a d-axis virtual resistance `hpll.rv` on HYB_PLL, \
         a law the paper does not have (MODEL.md section 10). Its values were tuned to: {}. Agreement there is \
         **matched by calibration**, not predicted. Its droop and voltage gains are shared with HYB_DROOP, which \
         they were not tuned for.\n\
         - **{cand}**: paper-demo with HYB_PLL's own voltage PI (the paper gives none for HYB_PLL, so a per-mode \
         value is legitimate) and two laws the paper does not have, found by an independent calculation to meet \
         HYB_PLL's stability claim and its Fig. 2 ordering together (MODEL.md section 10). Its keys on HYB_PLL \
         (paper-demo -> {cand}): {}. The other modes are paper-demo's, so this column is shown for HYB_PLL's claims \
         only. Tuned to: {}.\n",
        departures_all("paper-literal", "paper-demo").join(", "),
        calibrated_for("paper-demo"),
        departures(
            &preset("paper-demo", Mode::HYB_PLL).expect("preset"),
            &preset(cand, Mode::HYB_PLL).expect("preset")
        )
        .join(", "),
        calibrated_for(cand),
    );

    // Key and summary.
    let _ = writeln!(s, "## Verdicts\n");
    for (v, meaning) in KEY {
        let _ = writeln!(s, "- **{v}**: {meaning}.");
    }
    let _ = writeln!(
        s,
        "\nA HYB_PLL verdict under a preset with `hpll.rv` or `hpll.kqp` names them: {} (section 6). A verdict \
         that rests on `vff` or `nq` names it too, and so does one they hold back: the judge takes the law out of \
         the preset, judges the claim again, and names the law where the verdict changes, with the verdict \
         without it. \"Follows from calibrated claims\" is derived the same way, from the claims' dependencies.\n\n\
         Every claim, one line each (details in the sections below):\n\n\
         | claim | where | paper-literal | paper-demo | {cand} |\n|---|---|---|---|---|",
        hyb_pll_as_written(ev)
    );
    for c in CLAIMS {
        let cells: Vec<String> = outcomes(c, ev)
            .into_iter()
            .map(|(_, o)| match o {
                Some(o) => esc(&o.short_label()),
                None if independent(c) => "".into(),
                None => "(= paper-demo)".into(),
            })
            .collect();
        let value = paper_value(c);
        let text = if value.is_empty() { c.text.to_string() } else { format!("{} ({value})", c.text) };
        let what = if c.mode.is_empty() { esc(&text) } else { format!("{}: {}", c.mode, esc(&text)) };
        let _ = writeln!(s, "| {what} | {} | {} |", c.figure, cells.join(" | "));
    }
    s.push('\n');

    // 1. Figs. 5 and 6.
    let _ = writeln!(s, "## 1. Small-signal stability along the paper's Zg sweeps (Figs. 5 and 6)\n");
    claims_table(&mut s, &["fig5-gfl", "fig5-hyb-pll", "fig6-gfm", "fig6-hyb-droop"], ev);
    let _ = writeln!(
        s,
        "![PLL modes: pole maps along the sweep, paper-demo]({})\n\n![Droop modes: pole maps along the sweep, \
         paper-demo]({})\n\nWith the paper's gains (paper-literal), the paper-faithful finding: {}.\n\n\
         ![PLL modes: pole maps along the sweep, paper-literal]({})\n\n![Droop modes: pole maps along the sweep, \
         paper-literal]({})\n",
        fig("poles_pll.svg"),
        fig("poles_droop.svg"),
        Mode::PAPER.iter().map(|(n, _)| format!("{n} {}", crit_text(lit(n)))).collect::<Vec<_>>().join("; "),
        fig("poles_pll_literal.svg"),
        fig("poles_droop_literal.svg")
    );

    // 2. Margins and SCR ranges.
    let _ = writeln!(s, "## 2. \"The stability margin is increased and the stable SCR range is expanded\"\n");
    let _ = writeln!(
        s,
        "The margin is read as the rightmost real part of the spectrum at each of {} points of the paper's sweep: \
         the hybrid's margin is larger where its rightmost real part lies left of the conventional mode's.\n",
        demo("GFL").profile.len()
    );
    claims_table(&mut s, &["margin-pll", "margin-droop", "scr-pll", "scr-droop"], ev);
    let _ = writeln!(
        s,
        "![Rightmost real part along the PLL sweep, paper-demo]({})\n\n![Rightmost real part along the droop \
         sweep, paper-demo]({})\n\n![Rightmost real part along the PLL sweep, paper-literal]({})\n\n![Rightmost \
         real part along the droop sweep, paper-literal]({})\n",
        fig("margin_pll.svg"),
        fig("margin_droop.svg"),
        fig("margin_pll_literal.svg"),
        fig("margin_droop_literal.svg")
    );
    let _ = writeln!(
        s,
        "Stable SCR intervals (SCR scanned from {} down to {}, {} log-spaced points; an edge where stability is \
         lost is bisected to the sweep's tolerance and printed to 2 decimals; an edge at the feasibility limit is \
         the last scan point, within {:.1} % of the true limit):\n\n| mode | paper-literal | paper-demo | {cand} |\n|---|---|---|---|",
        super::evidence::SCR_SCAN.0,
        super::evidence::SCR_SCAN.1,
        super::evidence::SCR_POINTS,
        100.0 * ((super::evidence::SCR_SCAN.0 / super::evidence::SCR_SCAN.1).ln() / (super::evidence::SCR_POINTS - 1) as f64).exp_m1()
    );
    for (name, _) in Mode::PAPER {
        let note = |m: &ModeEvidence| {
            let r = if m.scr_ranges.is_empty() {
                "none".to_string()
            } else {
                m.scr_ranges.iter().map(|r| format!("{:.2} to {:.2}", r.lo, r.hi)).collect::<Vec<_>>().join(", ")
            };
            match m.scr_infeasible_below {
                Some(scr) => format!("{r} (no operating point below SCR {scr:.2})"),
                None => r,
            }
        };
        let c = if name == "HYB_PLL" { note(ev.get(cand, name)) } else { "(= paper-demo)".into() };
        let _ = writeln!(s, "| {name} | {} | {} | {c} |", note(lit(name)), note(demo(name)));
    }
    s.push('\n');

    // 3. Steps.
    let _ = writeln!(s, "## 3. Time-domain grid steps (Figs. 7 and 8)\n");
    let _ = writeln!(
        s,
        "The dominant oscillation of P after the step, by matrix pencil on the nonlinear run (FFT peak in brackets). \
         A run that diverges while the linearisation after the step is stable is a large-signal loss of \
         synchronism, not the oscillatory growth the paper shows, and is not counted as reproducing it.\n"
    );
    claims_table(&mut s, &["fig7-gfl", "fig7-hyb-pll", "fig8-gfm", "fig8-hyb-droop"], ev);
    let _ = writeln!(
        s,
        "![PLL modes: P after the grid step]({})\n\n![Droop modes: P after the grid step]({})\n",
        fig("time_pll.svg"),
        fig("time_droop.svg")
    );

    // 4. Fig. 2.
    let (b0, b1) = table::LOW_BAND;
    let _ = writeln!(s, "## 4. Port admittance near 0 Hz (Fig. 2)\n");
    let _ = writeln!(
        s,
        "Fig. 2 states no line impedance; the device admittance depends on it through the operating point. All \
         four modes are compared at one Zg, {} pu, and re-checked at {} pu. \"Around 0 Hz\" is read as the \
         dq-frame band {b0}-{b1} Hz ({} log-spaced frequencies; natural frame {}-{} Hz), and each relation is \
         judged in two metrics, `|Y+|` and the largest singular value sigma_max of Y_dq (pu); where they disagree \
         the verdict says so. In the complex-vector form `Y+(-f)` is not the conjugate of `Y+(f)`, so \
         \"around 0 Hz\" has a negative side too: each relation is checked again on -{b1} to -{b0} Hz (natural \
         frame {}-{} Hz) at the same Zg. The verdict is the positive side's; the cell says whether the negative side \
         agrees, and gives the ratio found on each side (the paper's \"much smaller\" and \"significantly larger\" \
         state no factor, so the check asks for a ratio above {}).\n",
        table::FIG2_ZG,
        table::FIG2_ZG_ALT,
        demo("GFM").band.len(),
        demo("GFM").scenario.base.f0 + b0,
        demo("GFM").scenario.base.f0 + b1,
        demo("GFM").scenario.base.f0 - b1,
        demo("GFM").scenario.base.f0 - b0,
        claim("fig2-hyb-pll-gfl").tolerance
    );
    let _ = writeln!(
        s,
        "| mode | preset | \\|Y+\\| (pu) | sigma_max (pu) | Re Y+ (pu) | resonance in the band | \\|Y+\\|, negative side (pu) | Re Y+, negative side (pu) |\n|---|---|---|---|---|---|---|---|"
    );
    for p in PRESETS {
        for (name, _) in Mode::PAPER {
            if p == cand && name != "HYB_PLL" {
                continue;
            }
            band_row(&mut s, ev.get(p, name));
        }
    }
    s.push('\n');
    claims_table(
        &mut s,
        &[
            "fig2-hyb-pll-gfm",
            "fig2-hyb-droop-gfm",
            "fig2-gfm-gfl",
            "fig2-hyb-pll-gfl",
            "fig2-hyb-droop-gfl",
            "fig2-hyb-pll-damping",
        ],
        ev,
    );
    let _ = writeln!(
        s,
        "![Port admittance Y+ of the four modes, magnitude and real part]({})\n\n![Y+ on both sides of 0 Hz, the \
         band of the verdicts]({})\n",
        fig("admittance.svg"),
        fig("admittance_band.svg")
    );

    // 5. Axes.
    let _ = writeln!(s, "## 5. Thevenin d axis, Norton q axis (eqs. (1)-(3))\n");
    let _ = writeln!(
        s,
        "A voltage-controlled axis should look stiff from the grid (a large admittance), a current-controlled one \
         soft. The test: over {b0}-{b1} Hz at Zg {} pu, `|Ydd|` (PCC-voltage frame) above the line's own admittance \
         `1/|Rg + j Zg|` (d voltage-like), `|Yqq|` below it (q current-like).\n",
        table::FIG2_ZG
    );
    claims_table(&mut s, &["axes-hyb-droop", "axes-hyb-pll"], ev);

    // 6. HYB_PLL as written.
    let _ = writeln!(
        s,
        "## 6. HYB_PLL as written: stable on strong grids, unstable on the paper's weak-grid sweep when exporting\n"
    );
    let _ = writeln!(
        s,
        "HYB_PLL fixes the d-axis voltage and the q-axis current, and its PLL aligns the frame with the PCC \
         voltage. No loop acts on active power, so only the q current and the d voltage, through the line, fix \
         the operating angle. A quasi-static argument (in an earlier MODEL.md section 11) concluded that the \
         exporting equilibrium then has a real right-half-plane eigenvalue whatever the gains and the grid. The \
         tool's eigenvalues refute that generality: {}. Its conclusion holds on the paper's sweep, not on stronger grids: HYB_PLL as written is a \
         strong-grid scheme, not the weak-grid one the paper presents.\n\n\
         Rightmost eigenvalue of HYB_PLL with the literal gains, at Zg {} pu and across the paper's sweep:\n\n\
         | Zg (pu) | rightmost eigenvalue (1/s) |\n|---|---|",
        hyb_pll_as_written(ev),
        super::evidence::STRONG_GRID_ZG
    );
    for (zg, l) in &ev.hyb_pll_rhp {
        let _ = writeln!(s, "| {zg:.1} | {} |", eig_text(*l, 2));
    }
    let cures: Vec<&str> = ev.variants.iter().filter(|v| v.is_cure()).map(|v| v.label.as_str()).collect();
    let _ = writeln!(
        s,
        "\nWhat makes it stable over the whole sweep and the step (the variants, the smallest `hpll.rv`, importing \
         instead of exporting: [{APPENDIX}]({APPENDIX})): {}. Each adds `hpll.rv` or `hpll.kqp`, laws the paper \
         does not have.\n",
        if cures.is_empty() { "nothing tried".into() } else { cures.join("; ") }
    );

    // 7. Candidate.
    let c = ev.get(cand, "HYB_PLL");
    let g = demo("GFM");
    let _ = writeln!(s, "## 7. The {cand} setting: HYB_PLL stable and above GFM in Fig. 2\n");
    let (cb0, cb1) = table::CANDIDATE_BAND;
    let in_band = |m: &ModeEvidence| -> Vec<(f64, f64, f64)> {
        m.band
            .iter()
            .filter(|p| p.f_hz >= cb0 * 0.999 && p.f_hz <= cb1 * 1.001)
            .map(|p| (p.f_hz, y_plus_abs(p), p.y_plus.re))
            .collect()
    };
    let (cy, gy) = (in_band(c), in_band(g));
    let span = |v: &[(f64, f64, f64)], k: usize| {
        v.iter()
            .map(|x| if k == 1 { x.1 } else { x.2 })
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(x), b.max(x)))
    };
    let step_f = super::evidence::dominant(&c.report).map(|d| d.freq_hz);
    let paper_f = claim("fig7-hyb-pll").freq_hz().unwrap_or(f64::NAN);
    let _ = writeln!(
        s,
        "With {cand}, HYB_PLL is {} over Zg {} -> {} pu. At Zg {} pu, over {cb0}-{cb1} Hz, its `|Y+|` is {:.2}-{:.2} pu \
         against GFM's {:.2}-{:.2} pu (paper-demo), with Re Y+ between {:.3} and {:.3} pu. Its limits: the ordering \
         `|Y+|` above GFM's {} (searched from {b0} to 100 Hz); the step oscillation is {} against the \
         paper's {paper_f} Hz, so that frequency is still not matched; and it rests on `hpll.rv` and `hpll.kqp`, \
         laws the paper does not have. Being tuned to these two claims, its agreement with them is matched by \
         calibration.\n",
        crit_text(c),
        table::PLL_SWEEP.0,
        table::PLL_SWEEP.1,
        table::FIG2_ZG,
        span(&cy, 1).0,
        span(&cy, 1).1,
        span(&gy, 1).0,
        span(&gy, 1).1,
        span(&cy, 2).0,
        span(&cy, 2).1,
        ev.candidate_order_fails
            .map(|(a, b)| format!("first fails between {a:.2} and {b:.2} Hz"))
            .unwrap_or_else(|| "holds throughout".into()),
        step_f.map(|f| format!("{f:.2} Hz")).unwrap_or_else(|| "not found".into()),
    );
    let _ = writeln!(
        s,
        "Its robustness (each of its five HYB_PLL parameters moved by -{p:.0} % and +{p:.0} %) is in [{APPENDIX}]({APPENDIX}).\n",
        p = 100.0 * super::evidence::ROBUSTNESS
    );

    // 8. Literal table.
    let l = lit("GFL");
    let cl = &l.scenario.ctrl;
    let _ = writeln!(s, "## 8. Why the literal table does not show the claimed instabilities\n");
    let _ = writeln!(
        s,
        "- The current PI `kpi = {}`, `kii = {}` has its zero at kii/kpi = {:.2} rad/s: over every frequency of \
         interest the current loop acts as a proportional loop only, unlike paper-demo's (kii = {} V/(A s), \
         zero at {:.0} rad/s).\n\
         - The P-w droop `mp = {:.4e}` rad/s per W is {:.3} % of w0 per pu of power, a very stiff droop: GFM stays \
         stable down to Zg = {} ({}).\n\
         - With the literal gains GFL loses stability only at {}, not with the oscillation of the paper; with the \
         paper-demo gains it crosses at {}.\n",
        cl.kpi,
        cl.kii,
        cl.kii / cl.kpi,
        demo("GFL").scenario.ctrl.kii,
        demo("GFL").scenario.ctrl.kii / demo("GFL").scenario.ctrl.kpi,
        cl.mp,
        100.0 * cl.mp * l.scenario.base.sbase / (std::f64::consts::TAU * l.scenario.base.f0),
        table::DROOP_SWEEP.1,
        ev.literal_gfm_crossing
            .as_ref()
            .map(|c| {
                let states: Vec<&str> = c.states.iter().take(4).map(|(n, _)| n.as_str()).collect();
                format!("it first crosses at Zg = {:.4} pu, {:.0} Hz, a mode of {}", c.zg, c.freq_hz, states.join(", "))
            })
            .unwrap_or_else(|| "no crossing above Zg 0.01 pu".into()),
        l.critical
            .as_ref()
            .map(|c| format!("Zg = {:.4} pu, {:.2} Hz", c.zg, c.freq_hz))
            .unwrap_or_else(|| "no Zg of the sweep".into()),
        demo("GFL")
            .critical
            .as_ref()
            .map(|c| format!("Zg = {:.4} pu, {:.2} Hz, by calibration", c.zg, c.freq_hz))
            .unwrap_or_else(|| "no Zg of the sweep".into()),
    );

    // 9. The rest.
    let _ = writeln!(s, "## 9. What the tool cannot test, and the paper's own slips\n");
    claims_table(
        &mut s,
        &["experiments", "overcurrent", "fig7-caption", "fig8-caption", "line-labels", "voltage-pi", "step-time"],
        ev,
    );
    let _ = writeln!(
        s,
        "The experiments are out of scope because the tool models the paper's averaged system (ideal DC link, no \
         switching, no sensors, no limiter), not the platform; since the paper reports the same frequencies for \
         its experiments as for its simulations, the simulation rows above carry the comparison.\n"
    );
    s
}

/// The appendix `docs/reproduction-cures.md`: what cures HYB_PLL as written
/// and the robustness of the tool-made candidate preset.
pub fn cures_appendix(ev: &Evidence) -> String {
    let mut s = String::new();
    let pll = table::PLL_STEP;
    let lit = |n: &str| ev.get("paper-literal", n);
    let cand = table::CANDIDATE;
    let (cb0, cb1) = table::CANDIDATE_BAND;
    let _ = writeln!(
        s,
        "# Appendix to REPRODUCTION.md: cures for HYB_PLL, and the robustness of {cand}\n\n\
         Generated by `hvc reproduce` with [REPRODUCTION.md](../REPRODUCTION.md) (section 6 there says why \
         HYB_PLL as written needs a cure on the paper's sweep). Every variant below adds a law the paper does not \
         have or moves a tool-made preset: none of it is the paper's.\n\n## Cures"
    );
    let _ = writeln!(
        s,
        "\nA variant counts as a cure only if it is stable at every point of the sweep Zg {} -> {} pu and its \
         step {} -> {} pu decays:\n\n\
         | variant | rightmost at Zg {} (1/s) | rightmost at Zg {} (1/s) | over the sweep | the step | cure |\n\
         |---|---|---|---|---|---|",
        table::PLL_SWEEP.0,
        table::PLL_SWEEP.1,
        pll.zg_from,
        pll.zg_to,
        pll.zg_from,
        pll.zg_to
    );
    for v in &ev.variants {
        variant_row(&mut s, v);
    }
    let cures: Vec<&str> = ev.variants.iter().filter(|v| v.is_cure()).map(|v| v.label.as_str()).collect();
    let local: Vec<&str> = ev
        .variants
        .iter()
        .filter(|v| !v.is_cure() && v.at_from.as_ref().is_ok_and(|l| l.re < 0.0))
        .map(|v| v.label.as_str())
        .collect();
    let _ = writeln!(
        s,
        "\nCures over the whole sweep and the step: {}. Stable at Zg {} but not over the whole sweep and the step, so \
         not cures: {}.\n",
        if cures.is_empty() { "none".into() } else { cures.join("; ") },
        pll.zg_from,
        if local.is_empty() { "none".into() } else { local.join("; ") }
    );
    if let Some(rv) = ev.rv_min {
        let _ = writeln!(
            s,
            "With the demo gains and no power feedback, `hpll.rv` must be at least {rv:.2} ohm for HYB_PLL to be \
             stable over the whole sweep (bisected, assuming stability does not return below it); a smaller rv can \
             hold at Zg {} pu and still fail further along the sweep (the rv rows of the table above).\n",
            pll.zg_from
        );
    }
    let _ = writeln!(
        s,
        "Importing instead of exporting (P = {:.1} pu), over the same sweep:\n\n| case | over the sweep |\n|---|---|",
        -lit("HYB_PLL").scenario.op.p()
    );
    for (label, crit, starts) in &ev.importing {
        let t = match crit {
            Some(c) => format!(
                "{} at Zg {:.4} pu, {:.2} Hz",
                if c.loses_stability { "loses stability" } else { "regains stability" },
                c.zg,
                c.freq_hz
            ),
            None if *starts => "stable throughout".into(),
            None => "unstable throughout".into(),
        };
        let _ = writeln!(s, "| {label} | {t} |");
    }
    let holds: Vec<&str> =
        ev.importing.iter().filter(|(_, c, st)| c.is_none() && *st).map(|(l, _, _)| l.as_str()).collect();
    let _ = writeln!(
        s,
        "\n\"Stable when importing\" holds for: {}; not for the other gain sets.\n",
        if holds.is_empty() { "none".into() } else { holds.join("; ") }
    );

    let _ = writeln!(s, "## Robustness of {cand}\n");
    let _ = writeln!(
        s,
        "Robustness: each of its five HYB_PLL parameters moved by -20 % and +20 %, the rest kept. Columns as in \
         section 6, then the smallest ratio of its `|Y+|` to GFM's and the smallest Re Y+ over {cb0}-{cb1} Hz at \
         Zg {} pu.\n\n\
         | variant | rightmost at Zg {} (1/s) | rightmost at Zg {} (1/s) | over the sweep | the step | cure | min \\|Y+\\|/\\|Y+ GFM\\| | min Re Y+ (pu) |\n\
         |---|---|---|---|---|---|---|---|",
        table::FIG2_ZG,
        pll.zg_from,
        pll.zg_to
    );
    for r in &ev.robustness {
        let mut row = String::new();
        variant_row(&mut row, &r.variant);
        let _ = writeln!(s, "{} {:.3} | {:+.3} |", row.trim_end(), r.min_ratio, r.min_re);
    }
    let all_hold = ev.robustness.iter().all(|r| r.variant.is_cure() && r.min_ratio > 1.0 && r.min_re > 0.0);
    let failing: Vec<String> = ev
        .robustness
        .iter()
        .filter(|r| !(r.variant.is_cure() && r.min_ratio > 1.0 && r.min_re > 0.0))
        .map(|r| {
            let v = &r.variant;
            let mut lost = Vec::new();
            if !v.stable_throughout {
                lost.push("stability over the sweep");
            }
            if v.step_fails != Some(false) {
                lost.push("the step");
            }
            if r.min_ratio <= 1.0 {
                lost.push("the ordering");
            }
            if r.min_re <= 0.0 {
                lost.push("positive damping");
            }
            format!("{} (loses {})", r.label, lost.join(", "))
        })
        .collect();
    let _ = writeln!(
        s,
        "\n{}\n",
        if all_hold {
            format!(
                "All {} moves keep both claims (stable over the sweep and the step, `|Y+|` above GFM's with Re Y+ > 0 over {cb0}-{cb1} Hz).",
                ev.robustness.len()
            )
        } else {
            format!(
                "{} of the {} moves keep both claims; the others: {}.",
                ev.robustness.len() - failing.len(),
                ev.robustness.len(),
                failing.join(", ")
            )
        }
    );

    s
}
