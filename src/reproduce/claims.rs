//! The numbers behind each claim, and the Markdown that presents them.

use crate::analysis::admittance::{device_admittance, to_pu};
use crate::analysis::modal::{closed_loop_eigenvalues, rightmost};
use crate::analysis::sweep::{critical, grid, Critical};
use crate::analysis::timedomain::{analyse, simulate, SimOptions, SimReport, SimRun};
use crate::model::presets::{paper_sweep, preset};
use crate::model::scenario::OpSpec;
use crate::model::{Mode, ModelError, Params, Scenario};
use num_complex::Complex64;
use std::fmt::Write;

/// The two presets, in column order.
pub const PRESETS: [&str; 2] = ["paper-literal", "paper-demo"];

/// Scan density before the critical bisection.
const SCAN: usize = 141;

/// One mode under one preset.
pub struct ModeEvidence {
    pub name: &'static str,
    pub mode: Mode,
    pub scenario: Scenario,
    /// Critical Zg in the paper's sweep, if stability changes.
    pub critical: Option<Critical>,
    /// Stable at the sweep's start, 1/s of the rightmost eigenvalue.
    pub start_rightmost: Complex64,
    /// The paper's time-domain step.
    pub run: SimRun,
    pub report: SimReport,
    /// |Y+| and largest singular value of Y_dq, pu, at 1 Hz (dq frame).
    pub y_plus_1hz: f64,
    pub y_sigma_1hz: f64,
    /// Stable SCR intervals over SCR 0.5 .. 50.
    pub scr_ranges: Vec<(f64, f64)>,
    /// SCR above which no operating point exists (P too large), if any.
    pub scr_infeasible_below: Option<f64>,
}

/// Everything the document reports.
pub struct Evidence {
    /// `[preset][mode]` in the order of [`PRESETS`] and [`Mode::PAPER`].
    pub modes: Vec<Vec<ModeEvidence>>,
    /// HYB_PLL, literal gains: rightmost eigenvalue across the sweep.
    pub hyb_pll_rhp: Vec<(f64, Complex64)>,
    /// HYB_PLL variants at Zg 0.7: (description, rightmost eigenvalue).
    pub hyb_pll_variants: Vec<(String, Complex64)>,
    /// Literal GFM: the first stability change below the paper's sweep
    /// (Zg 0.2 -> 0.01 pu).
    pub literal_gfm_crossing: Option<Critical>,
}

impl Evidence {
    pub fn get(&self, preset: usize, name: &str) -> &ModeEvidence {
        self.modes[preset].iter().find(|m| m.name == name).expect("every paper mode is gathered")
    }
}

fn largest_singular_value(y: &nalgebra::Matrix2<Complex64>) -> f64 {
    // sigma_max^2 = largest eigenvalue of Y^H Y (2x2 Hermitian).
    let h = y.adjoint() * y;
    let (a, d) = (h[(0, 0)].re, h[(1, 1)].re);
    let b = h[(0, 1)].norm();
    (0.5 * (a + d) + (0.25 * (a - d) * (a - d) + b * b).sqrt()).sqrt()
}

fn stable_scr_ranges(params: &Params) -> (Vec<(f64, f64)>, Option<f64>) {
    // SCR from 50 down to 0.5, log-spaced: Zg from 0.02 to 2 pu.
    let zgs: Vec<f64> = grid(0.02f64.ln(), 2.0f64.ln(), 301).into_iter().map(f64::exp).collect();
    let mut ranges = Vec::new();
    let mut open: Option<f64> = None;
    let mut infeasible = None;
    let mut last_scr = 1.0 / zgs[0];
    for &zg in &zgs {
        let scr = 1.0 / zg;
        let state = closed_loop_eigenvalues(&params.with_zg(zg)).ok().and_then(|e| rightmost(&e)).map(|l| l.re < 0.0);
        match state {
            Some(true) => {
                open.get_or_insert(scr);
            }
            Some(false) => {
                if let Some(hi) = open.take() {
                    ranges.push((last_scr, hi));
                }
            }
            None => {
                if let Some(hi) = open.take() {
                    ranges.push((last_scr, hi));
                }
                infeasible.get_or_insert(scr);
            }
        }
        if state.is_some() {
            last_scr = scr;
        }
    }
    if let Some(hi) = open {
        ranges.push((last_scr, hi));
    }
    (ranges, infeasible)
}

fn gather_mode(preset_name: &str, name: &'static str, mode: Mode) -> Result<ModeEvidence, ModelError> {
    let scenario = preset(preset_name, mode)?;
    let params = Params::from_scenario(&scenario)?;
    let (from, to) = paper_sweep(mode);
    let crit = critical(&params, from, to, SCAN)?;
    let start_rightmost = rightmost(&closed_loop_eigenvalues(&params.with_zg(from))?).expect("a non-empty spectrum");
    let opts = SimOptions::from_scenario(&scenario);
    let run = simulate(&params, &opts).map_err(|e| ModelError::NoEquilibrium { reason: e.to_string() })?;
    let report = analyse(&run, &opts);
    let dev = device_admittance(&params).map_err(|e| ModelError::Eigen(e.to_string()))?;
    let pt = dev.curve(&[1.0]).map_err(|e| ModelError::Eigen(e.to_string()))?.remove(0);
    let zbase = params.base.zbase;
    let y_pu = to_pu(&pt.y_dq, zbase);
    let (scr_ranges, scr_infeasible_below) = stable_scr_ranges(&params);
    Ok(ModeEvidence {
        name,
        mode,
        scenario,
        critical: crit,
        start_rightmost,
        run,
        report,
        y_plus_1hz: pt.y_plus.norm() * zbase,
        y_sigma_1hz: largest_singular_value(&y_pu),
        scr_ranges,
        scr_infeasible_below,
    })
}

/// Runs every analysis the document needs.
pub fn gather() -> Result<Evidence, ModelError> {
    let mut modes = Vec::new();
    for p in PRESETS {
        let mut row = Vec::new();
        for (name, mode) in Mode::PAPER {
            row.push(gather_mode(p, name, mode)?);
        }
        modes.push(row);
    }
    let literal = Params::from_scenario(&preset("paper-literal", Mode::HYB_PLL)?)?;
    let mut hyb_pll_rhp = Vec::new();
    for zg in [0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9] {
        let e = closed_loop_eigenvalues(&literal.with_zg(zg))?;
        hyb_pll_rhp.push((zg, rightmost(&e).expect("non-empty")));
    }
    let mut hyb_pll_variants = Vec::new();
    let variant = |label: &str, edit: &dyn Fn(&mut Scenario)| -> Result<(String, Complex64), ModelError> {
        let mut sc = preset("paper-literal", Mode::HYB_PLL)?;
        edit(&mut sc);
        let e = closed_loop_eigenvalues(&Params::from_scenario(&sc)?)?;
        Ok((label.to_string(), rightmost(&e).expect("non-empty")))
    };
    hyb_pll_variants.push(variant("literal, exporting P = 0.5 pu", &|_| {})?);
    hyb_pll_variants.push(variant("literal, idle P = 0", &|s| s.op = OpSpec::PQ { p: 0.0, q: 0.0 })?);
    hyb_pll_variants.push(variant("literal, importing P = -0.5 pu", &|s| s.op = OpSpec::PQ { p: -0.5, q: 0.0 })?);
    hyb_pll_variants.push(variant("literal + power feedback kqp = -0.005 A/W", &|s| s.ctrl.hpll.kqp = -0.005)?);
    hyb_pll_variants.push(variant("literal + power feedback kqp = +0.005 A/W", &|s| s.ctrl.hpll.kqp = 0.005)?);
    let demo_no_rv = |s: &mut Scenario| {
        let d = preset("paper-demo", Mode::HYB_PLL).expect("preset exists");
        s.ctrl = d.ctrl;
        s.delay = d.delay;
        s.ctrl.hpll.rv = 0.0;
    };
    hyb_pll_variants.push(variant("demo gains without rv", &demo_no_rv)?);
    hyb_pll_variants.push(variant("demo gains with rv = 30 ohm (the paper-demo preset)", &|s| {
        demo_no_rv(s);
        s.ctrl.hpll.rv = 30.0;
    })?);
    hyb_pll_variants.push(variant("demo gains without rv + kqp = -0.02 A/W", &|s| {
        demo_no_rv(s);
        s.ctrl.hpll.kqp = -0.02;
    })?);
    let literal_gfm = Params::from_scenario(&preset("paper-literal", Mode::GFM)?)?;
    let literal_gfm_crossing = critical(&literal_gfm, 0.2, 0.01, 400)?;
    Ok(Evidence { modes, hyb_pll_rhp, hyb_pll_variants, literal_gfm_crossing })
}

fn hz(l: Complex64) -> f64 {
    l.im.abs() / std::f64::consts::TAU
}

fn crit_text(m: &ModeEvidence) -> String {
    match &m.critical {
        Some(c) => format!(
            "{} at Zg = {:.4} pu (SCR {:.2}), {:.2} Hz",
            if c.loses_stability { "loses stability" } else { "regains stability" },
            c.zg,
            c.scr,
            c.freq_hz
        ),
        None if m.start_rightmost.re < 0.0 => "stable throughout".to_string(),
        None => format!(
            "unstable throughout (rightmost eigenvalue {:.2} 1/s, {}, at the sweep's start)",
            m.start_rightmost.re,
            if m.start_rightmost.im == 0.0 { "real".to_string() } else { format!("{:.2} Hz", hz(m.start_rightmost)) }
        ),
    }
}

/// The dominant oscillation of the run, if the fit found one that carries
/// real amplitude (a fit of a run that slides away without oscillating can
/// return a mode of negligible amplitude; that is not a reading).
fn dominant(m: &ModeEvidence) -> Option<&crate::analysis::oscillation::Dominant> {
    m.report.oscillation.dominant.as_ref().filter(|d| d.amplitude.abs() > 1e-6)
}

fn run_text(m: &ModeEvidence) -> String {
    let dom = dominant(m).map(|d| {
        format!("{} at {:.2} Hz (sigma {:+.2} 1/s)", if d.grows { "grows" } else { "decays" }, d.freq_hz, d.sigma)
    });
    let linear = m.report.linear.as_ref().map(|l| {
        if l.stable {
            "the linearisation after the step is stable, so this is a large-signal loss of synchronism".to_string()
        } else {
            format!("the linearisation after the step is unstable (rightmost {:.2} 1/s)", l.rightmost[0])
        }
    });
    match (&m.run.diverged, dom) {
        (Some(d), dom) => {
            let mut t = format!("diverges at t = {:.3} s ({})", d.t, d.reason);
            if let Some(x) = dom {
                t = format!("{x}, then {t}");
            }
            if let Some(l) = linear {
                t = format!("{t}; {l}");
            }
            t
        }
        (None, Some(x)) => x,
        (None, None) => "no oscillation found".to_string(),
    }
}

fn ranges_text(m: &ModeEvidence) -> String {
    if m.scr_ranges.is_empty() {
        return "none".into();
    }
    let parts: Vec<String> = m.scr_ranges.iter().map(|(lo, hi)| format!("{lo:.2} to {hi:.2}")).collect();
    parts.join(", ")
}

fn within(value: f64, paper: f64, rel: f64) -> bool {
    (value - paper).abs() <= rel * paper
}

/// Writes the document.
pub fn markdown(ev: &Evidence, figures: &[(String, String)]) -> String {
    let mut s = String::new();
    let fig = |name: &str| figures.iter().find(|(p, _)| p.ends_with(name)).map(|(p, _)| p.clone()).unwrap_or_default();
    let lit = |n: &str| ev.get(0, n);
    let demo = |n: &str| ev.get(1, n);
    let _ = writeln!(
        s,
        "# Reproducing the paper\n\n\
         Generated by `hvc reproduce` from the model in this repository; `hvc reproduce --check` (run by the test \
         command) fails if this file or its figures no longer match the code. Every number below is computed; \
         the sentences around them are fixed text.\n\n\
         Two parameter sets are compared (MODEL.md section 10):\n\n\
         - **paper-literal**: the paper's tables read literally;\n\
         - **paper-demo**: gains chosen so the phenomena the paper describes appear (current loop ~530 Hz, voltage \
         loop ~131 Hz, PLL ~27 Hz, 0.96 % P-w droop, 4 % Q-V droop on the droop modes, 30 ohm virtual resistance on \
         HYB_PLL).\n\n\
         Frequencies of eigenvalues are dq-frame damped frequencies `|Im lambda|/2pi`. PLL modes start at Zg = 0.7 pu \
         and step to 0.8 pu; droop modes start at 0.15 pu and step to 0.14 pu; the step is at t = 1 s of a 3 s run.\n"
    );

    // 1. Critical boundaries.
    let _ = writeln!(s, "## 1. Small-signal stability along the paper's Zg sweeps (Figs. 5 and 6)\n");
    let _ = writeln!(s, "| mode, sweep | paper | paper-literal | paper-demo | verdict |\n|---|---|---|---|---|");
    let rows = [
        ("GFL", "0.2 -> 0.9 pu", "unstable, ~38.8 Hz", Some(38.8)),
        ("HYB_PLL", "0.2 -> 0.9 pu", "stable throughout", None),
        ("GFM", "0.2 -> 0.14 pu", "unstable, ~11.29 Hz", Some(11.29)),
        ("HYB_DROOP", "0.2 -> 0.14 pu", "stable throughout", None),
    ];
    for (name, sweep, paper, f_paper) in rows {
        let (l, d) = (lit(name), demo(name));
        let verdict = match f_paper {
            Some(fp) => match &d.critical {
                Some(c) if c.loses_stability && within(c.freq_hz, fp, 0.05) => {
                    format!("reproduced by paper-demo ({:+.1} % in frequency)", 100.0 * (c.freq_hz / fp - 1.0))
                }
                Some(c) if c.loses_stability => "instability reproduced, frequency differs".to_string(),
                _ => "not reproduced".to_string(),
            },
            None => {
                if d.critical.is_none() && d.start_rightmost.re < 0.0 {
                    "reproduced by paper-demo".to_string()
                } else {
                    "not reproduced".to_string()
                }
            }
        };
        let _ = writeln!(s, "| {name}, {sweep} | {paper} | {} | {} | {verdict} |", crit_text(l), crit_text(d));
    }
    let _ = writeln!(
        s,
        "\n![PLL modes: pole maps along the sweep]({})\n\n![Droop modes: pole maps along the sweep]({})\n",
        fig("poles_pll.svg"),
        fig("poles_droop.svg")
    );

    // 2. Time domain.
    let _ = writeln!(s, "## 2. Time-domain grid steps (Figs. 7 and 8)\n");
    let _ = writeln!(
        s,
        "The dominant oscillation of P after the step, by matrix pencil on the nonlinear run (FFT peak in brackets).\n"
    );
    let _ = writeln!(s, "| mode, step | paper | paper-literal | paper-demo | verdict |\n|---|---|---|---|---|");
    let rows = [
        ("GFL", "Zg 0.7 -> 0.8", "unstable, ~38.1 Hz", true, 38.1),
        ("HYB_PLL", "Zg 0.7 -> 0.8", "damped, ~39.4 Hz", false, 39.4),
        ("GFM", "Zg 0.15 -> 0.14", "unstable, ~11.08 Hz", true, 11.08),
        ("HYB_DROOP", "Zg 0.15 -> 0.14", "damped, ~4.4 Hz", false, 4.4),
    ];
    for (name, step, paper, grows, fp) in rows {
        let (l, d) = (lit(name), demo(name));
        let fft =
            |m: &ModeEvidence| m.report.oscillation.fft_peak_hz.map(|f| format!(" [{f:.2} Hz]")).unwrap_or_default();
        let d_grows = d.run.diverged.is_some() || dominant(d).is_some_and(|x| x.grows);
        let d_f = dominant(d).map(|x| x.freq_hz);
        let verdict = if d_grows != grows {
            "not reproduced".to_string()
        } else if d_f.is_some_and(|f| within(f, fp, 0.05)) {
            "reproduced by paper-demo".to_string()
        } else {
            format!(
                "{} reproduced by paper-demo; frequency differs ({})",
                if grows { "growth" } else { "decay" },
                d_f.map(|f| format!("{f:.1} Hz vs {fp} Hz")).unwrap_or_else(|| "none found".into())
            )
        };
        let _ = writeln!(
            s,
            "| {name}, {step} | {paper} | {}{} | {}{} | {verdict} |",
            run_text(l),
            fft(l),
            run_text(d),
            fft(d)
        );
    }
    let _ = writeln!(
        s,
        "\n![PLL modes: P after the grid step]({})\n\n![Droop modes: P after the grid step]({})\n",
        fig("time_pll.svg"),
        fig("time_droop.svg")
    );

    // 3. Admittance ordering.
    let _ = writeln!(s, "## 3. Port admittance near 0 Hz (Fig. 2)\n");
    let _ = writeln!(
        s,
        "The paper: near 0 Hz (the fundamental in the natural frame) the hybrids' port admittance is the largest, \
         HYB_PLL above GFM, GFM between HYB_DROOP and GFL, GFL far below the rest. The tool's magnitudes at 1 Hz \
         (dq frame), in pu, as `|Y+|` and as the largest singular value of Y_dq:\n"
    );
    let _ = writeln!(s, "| mode | paper-literal, \\|Y+\\| | paper-literal, sigma_max | paper-demo, \\|Y+\\| | paper-demo, sigma_max |\n|---|---|---|---|---|");
    for (name, _) in Mode::PAPER {
        let (l, d) = (lit(name), demo(name));
        let _ = writeln!(
            s,
            "| {name} | {:.3} | {:.3} | {:.3} | {:.3} |",
            l.y_plus_1hz, l.y_sigma_1hz, d.y_plus_1hz, d.y_sigma_1hz
        );
    }
    let _ = writeln!(s, "\n| relation (sigma_max at 1 Hz) | paper-literal | paper-demo |\n|---|---|---|");
    let rel = [("HYB_PLL", "GFM"), ("HYB_DROOP", "GFM"), ("GFM", "GFL"), ("HYB_PLL", "GFL"), ("HYB_DROOP", "GFL")];
    for (a, b) in rel {
        let yes =
            |p: usize| if ev.get(p, a).y_sigma_1hz > ev.get(p, b).y_sigma_1hz { "holds" } else { "does not hold" };
        let _ = writeln!(s, "| {a} > {b} | {} | {} |", yes(0), yes(1));
    }
    let _ = writeln!(s, "\n![Port admittance |Y+| of the four modes, paper-demo]({})\n", fig("admittance.svg"));

    // 4. SCR ranges.
    let _ = writeln!(s, "## 4. Stable SCR range (SCR scanned from 50 down to 0.5)\n");
    let _ = writeln!(
        s,
        "The paper: the hybrid control extends the stable SCR range of both GFL and GFM.\n\n\
         | mode | paper-literal | paper-demo |\n|---|---|---|"
    );
    for (name, _) in Mode::PAPER {
        let note = |m: &ModeEvidence| {
            let r = ranges_text(m);
            match m.scr_infeasible_below {
                Some(scr) => format!("{r} (no operating point for SCR below {scr:.2})"),
                None => r,
            }
        };
        let _ = writeln!(s, "| {name} | {} | {} |", note(lit(name)), note(demo(name)));
    }
    let width = |m: &ModeEvidence| m.scr_ranges.iter().map(|(lo, hi)| hi.ln() - lo.ln()).sum::<f64>();
    let verdict =
        |p: usize, a: &str, b: &str| if width(ev.get(p, a)) > width(ev.get(p, b)) { "wider" } else { "not wider" };
    let _ = writeln!(
        s,
        "\nMeasured as the total width of the stable SCR intervals (in decades), HYB_PLL's range is {} than \
         GFL's with paper-demo ({} with paper-literal), and HYB_DROOP's is {} than GFM's with paper-demo ({} \
         with paper-literal).\n",
        verdict(1, "HYB_PLL", "GFL"),
        verdict(0, "HYB_PLL", "GFL"),
        verdict(1, "HYB_DROOP", "GFM"),
        verdict(0, "HYB_DROOP", "GFM")
    );

    // 5. Explanations.
    let l = lit("GFL");
    let c = &l.scenario.ctrl;
    let _ = writeln!(s, "## 5. Why the literal table does not show the claimed instabilities\n");
    let _ = writeln!(
        s,
        "- The current PI `kpi = {}`, `kii = {}` has its zero at kii/kpi = {:.2} rad/s: over every frequency of \
         interest the current loop acts as a proportional loop only, unlike paper-demo's (kii = {} V/(A s), \
         zero at {:.0} rad/s).\n\
         - The P-w droop `mp = {:.4e}` rad/s per W is {:.3} % of w0 per pu of power, a very stiff droop: GFM stays \
         stable down to Zg = {} (it first crosses at {}).\n\
         - With the literal gains GFL loses stability only near Zg = {} at {} Hz, a slow PLL mode, not the \
         ~38 Hz oscillation of the paper; with the paper-demo gains it crosses at {} near {} Hz as described.\n",
        c.kpi,
        c.kii,
        c.kii / c.kpi,
        demo("GFL").scenario.ctrl.kii,
        demo("GFL").scenario.ctrl.kii / demo("GFL").scenario.ctrl.kpi,
        c.mp,
        100.0 * c.mp * l.scenario.base.sbase / (std::f64::consts::TAU * l.scenario.base.f0),
        paper_sweep(Mode::GFM).1,
        ev.literal_gfm_crossing
            .as_ref()
            .map(|c| {
                let states: Vec<&str> = c.states.iter().take(4).map(|(n, _)| n.as_str()).collect();
                format!("Zg = {:.4} pu, {:.0} Hz, a mode of {}", c.zg, c.freq_hz, states.join(", "))
            })
            .unwrap_or_else(|| "no Zg above 0.01 pu".into()),
        lit("GFL").critical.as_ref().map(|c| format!("{:.4} pu", c.zg)).unwrap_or_else(|| "(none)".into()),
        lit("GFL").critical.as_ref().map(|c| format!("{:.2}", c.freq_hz)).unwrap_or_else(|| "-".into()),
        demo("GFL").critical.as_ref().map(|c| format!("{:.4} pu", c.zg)).unwrap_or_else(|| "(none)".into()),
        demo("GFL").critical.as_ref().map(|c| format!("{:.1}", c.freq_hz)).unwrap_or_else(|| "-".into()),
    );
    let _ = writeln!(s, "## 6. Why HYB_PLL as written is unstable whenever it exports power\n");
    let _ = writeln!(
        s,
        "HYB_PLL fixes the d-axis voltage and the q-axis current, and its PLL aligns the frame with the PCC \
         voltage. No loop acts on active power, so only the q current and the d voltage, through the line, fix \
         the operating angle. MODEL.md states the consequence from a quasi-static argument: at the exporting \
         solution the equilibrium has a real right-half-plane eigenvalue whatever the gains, and it is stable \
         when importing. The tool's eigenvalues check this claim rather than assume it.\n\n\
         Rightmost eigenvalue of HYB_PLL with the literal gains across the paper's sweep:\n\n\
         | Zg (pu) | rightmost eigenvalue (1/s) |\n|---|---|"
    );
    for (zg, l) in &ev.hyb_pll_rhp {
        let _ = writeln!(
            s,
            "| {zg:.1} | {:.3}{} |",
            l.re,
            if l.im == 0.0 { " (real)".to_string() } else { format!(" +- j{:.2}", l.im.abs()) }
        );
    }
    let _ = writeln!(
        s,
        "\nAt Zg = 0.7 pu, the cases that decide it:\n\n| case | rightmost eigenvalue (1/s) | stable |\n|---|---|---|"
    );
    for (label, l) in &ev.hyb_pll_variants {
        let _ = writeln!(
            s,
            "| {label} | {:.3}{} | {} |",
            l.re,
            if l.im == 0.0 { " (real)".to_string() } else { format!(" +- j{:.1}", l.im.abs()) },
            if l.re < 0.0 { "yes" } else { "no" }
        );
    }
    let _ = writeln!(
        s,
        "\nThe cures are the law variants the tool offers (`ctrl.hpll`): a d-axis virtual resistance `rv` (the \
         paper-demo preset uses 30 ohm) or a power feedback into the q-current reference `kqp` with the sign that \
         opposes the angle drift (negative here). Exporting power with HYB_PLL needs one of them.\n"
    );
    s
}
