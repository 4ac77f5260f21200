//! What the paper claims: one row per claim, with the figure, the mode, the
//! sweep or step, the paper's value, the tolerance and the kind of check.
//! The paper's numbers live here and nowhere else in `reproduce`; the
//! evidence ([`super::evidence`]) and the Markdown (`super::render`) are
//! driven by these rows.

/// A grid step as the paper describes it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Step {
    /// Zg before and after, pu.
    pub zg_from: f64,
    pub zg_to: f64,
    /// SCR before and after as the figure's caption states them, and whether
    /// the caption calls the change a decrease.
    pub caption_scr: (f64, f64),
    pub caption_says_decrease: bool,
    /// Time of the step in the paper's simulation, s.
    pub t_paper: f64,
}

/// What kind of check a claim needs, with the paper's numbers.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Kind {
    /// Along the Zg sweep `from -> to` (pu) stability is lost, the crossing
    /// mode at `freq_hz` (dq-frame damped frequency).
    LosesStability { sweep: (f64, f64), freq_hz: f64 },
    /// Stable at every point of the sweep.
    StableThroughout { sweep: (f64, f64) },
    /// After the step the oscillation of P grows (`grows`) or decays, at
    /// `freq_hz`.
    Step { step: Step, grows: bool, freq_hz: f64 },
    /// `|Y+|` (and sigma_max of Y_dq) of the claim's mode above that of
    /// `other` over the band (Hz, dq frame), at the evidence's stated Zg.
    AdmittanceAbove { other: &'static str, band: (f64, f64) },
    /// `Re Y+ > 0` over the band.
    PositiveDamping { band: (f64, f64) },
    /// The rightmost real part of the claim's mode is left of `other`'s at
    /// every point of the sweep.
    MarginLarger { other: &'static str, sweep: (f64, f64) },
    /// The stable SCR range is wider than `other`'s.
    WiderScrRange { other: &'static str },
    /// The d axis is voltage-like (Thevenin: `|Ydd|` above the line's
    /// admittance) and the q axis current-like (Norton: `|Yqq|` below it),
    /// over the band.
    AxisCharacter { band: (f64, f64) },
    /// The paper's hardware results: out of scope. `experiment` are the
    /// frequencies the paper reports from the platform, `simulated` the ids of
    /// the claims that give the simulated ones, in the same order.
    Experiment { experiment: [f64; 4], simulated: [&'static str; 4], rating_w: f64 },
    /// Over-current of GFM in strong grids (the introduction): no current
    /// limiter is modelled.
    Overcurrent { step_of: &'static str },
    /// A figure caption's SCR change against the Zg step it shows.
    CaptionScr { step_of: &'static str },
    /// The parameter table's line labels: `(label, Lg in H)`.
    LineLabels { strong_h: f64, weak_h: f64 },
    /// The control table gives a voltage PI for these modes only.
    VoltagePiGiven { modes: [&'static str; 2] },
    /// The paper's simulations step at `t_paper` (read from the step of
    /// claim `step_of`); the tool steps earlier.
    StepTime { step_of: &'static str },
}

/// One claim of the paper.
#[derive(Clone, Copy, Debug)]
pub struct Claim {
    /// Stable id, used by other rows and the tests.
    pub id: &'static str,
    /// Where the paper makes it: "Fig. 5", "Sec. II-A", "Introduction".
    pub figure: &'static str,
    /// The mode the claim is about ("" for claims about the paper itself).
    pub mode: &'static str,
    /// The claim in the paper's words (shortened).
    pub text: &'static str,
    pub kind: Kind,
    /// Relative tolerance on a frequency, or the factor a relation must
    /// clear (1 = any margin).
    pub tolerance: f64,
    /// Presets whose values were chosen to produce this result: their
    /// agreement is "matched by calibration", never "reproduced".
    pub calibrated_by: &'static [&'static str],
}

/// Relative frequency tolerance of the eigenvalue and step claims.
const F_TOL: f64 = 0.05;

/// The sweeps and steps of the paper (Figs. 5-8).
pub const PLL_SWEEP: (f64, f64) = (0.2, 0.9);
pub const DROOP_SWEEP: (f64, f64) = (0.2, 0.14);
pub const PLL_STEP: Step =
    Step { zg_from: 0.7, zg_to: 0.8, caption_scr: (1.4, 1.2), caption_says_decrease: true, t_paper: 5.0 };
pub const DROOP_STEP: Step =
    Step { zg_from: 0.15, zg_to: 0.14, caption_scr: (6.0, 7.0), caption_says_decrease: true, t_paper: 5.0 };

/// "Around 0 Hz" in Fig. 2, read as a band of dq-frame frequencies (Hz).
pub const LOW_BAND: (f64, f64) = (0.1, 5.0);

/// The tool's choice for Fig. 2, which states no Zg: every mode at this one
/// line reactance (pu), the PLL modes' operating point before the step.
pub const FIG2_ZG: f64 = PLL_STEP.zg_from;
/// A second Zg (pu) at which the Fig. 2 verdicts are re-checked.
pub const FIG2_ZG_ALT: f64 = DROOP_STEP.zg_from;

/// The candidate HYB_PLL preset (MODEL.md section 10) and the band where its
/// finder claims `|Y+|` above GFM's.
pub const CANDIDATE: &str = "hyb-pll-fig2";
pub const CANDIDATE_BAND: (f64, f64) = (0.1, 1.0);

/// Every claim, in the order the document discusses them.
pub const CLAIMS: &[Claim] = &[
    // Figs. 5 and 6: eigenvalues along the sweeps.
    Claim {
        id: "fig5-gfl",
        figure: "Fig. 5",
        mode: "GFL",
        text: "the dominant poles enter the right-half plane: oscillatory instability",
        kind: Kind::LosesStability { sweep: PLL_SWEEP, freq_hz: 38.8 },
        tolerance: F_TOL,
        calibrated_by: &["paper-demo"],
    },
    Claim {
        id: "fig5-hyb-pll",
        figure: "Fig. 5",
        mode: "HYB_PLL",
        text: "the poles remain in the left-half plane",
        kind: Kind::StableThroughout { sweep: PLL_SWEEP },
        tolerance: 0.0,
        calibrated_by: &["paper-demo", CANDIDATE],
    },
    Claim {
        id: "fig6-gfm",
        figure: "Fig. 6",
        mode: "GFM",
        text: "the dominant poles cross the imaginary axis: unstable oscillation",
        kind: Kind::LosesStability { sweep: DROOP_SWEEP, freq_hz: 11.29 },
        tolerance: F_TOL,
        calibrated_by: &["paper-demo"],
    },
    Claim {
        id: "fig6-hyb-droop",
        figure: "Fig. 6",
        mode: "HYB_DROOP",
        text: "the poles remain in the left-half plane",
        kind: Kind::StableThroughout { sweep: DROOP_SWEEP },
        tolerance: 0.0,
        calibrated_by: &[],
    },
    // Sec. II-C: margins and SCR ranges.
    Claim {
        id: "margin-pll",
        figure: "Sec. II-C",
        mode: "HYB_PLL",
        text: "the stability margin is increased",
        kind: Kind::MarginLarger { other: "GFL", sweep: PLL_SWEEP },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "margin-droop",
        figure: "Sec. II-C",
        mode: "HYB_DROOP",
        text: "the stability margin is increased",
        kind: Kind::MarginLarger { other: "GFM", sweep: DROOP_SWEEP },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "scr-pll",
        figure: "Sec. II-C",
        mode: "HYB_PLL",
        text: "the stable SCR range is expanded",
        kind: Kind::WiderScrRange { other: "GFL" },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "scr-droop",
        figure: "Sec. II-C",
        mode: "HYB_DROOP",
        text: "the stable SCR range is expanded",
        kind: Kind::WiderScrRange { other: "GFM" },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    // Figs. 7 and 8: the grid steps.
    Claim {
        id: "fig7-gfl",
        figure: "Fig. 7",
        mode: "GFL",
        text: "unstable after the step",
        kind: Kind::Step { step: PLL_STEP, grows: true, freq_hz: 38.1 },
        tolerance: F_TOL,
        calibrated_by: &["paper-demo"],
    },
    Claim {
        id: "fig7-hyb-pll",
        figure: "Fig. 7",
        mode: "HYB_PLL",
        text: "the oscillation is damped, a new steady state",
        kind: Kind::Step { step: PLL_STEP, grows: false, freq_hz: 39.4 },
        tolerance: F_TOL,
        calibrated_by: &["paper-demo", CANDIDATE],
    },
    Claim {
        id: "fig8-gfm",
        figure: "Fig. 8",
        mode: "GFM",
        text: "unstable after the step",
        kind: Kind::Step { step: DROOP_STEP, grows: true, freq_hz: 11.08 },
        tolerance: F_TOL,
        calibrated_by: &["paper-demo"],
    },
    Claim {
        id: "fig8-hyb-droop",
        figure: "Fig. 8",
        mode: "HYB_DROOP",
        text: "the oscillation decays, a new steady state",
        kind: Kind::Step { step: DROOP_STEP, grows: false, freq_hz: 4.4 },
        tolerance: F_TOL,
        calibrated_by: &[],
    },
    // Fig. 2 and Sec. II-A/B: the port.
    Claim {
        id: "fig2-hyb-pll-gfm",
        figure: "Sec. II-B, Fig. 2",
        mode: "HYB_PLL",
        text: "its port admittance is even larger than GFM's",
        kind: Kind::AdmittanceAbove { other: "GFM", band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[CANDIDATE],
    },
    Claim {
        id: "fig2-hyb-droop-gfm",
        figure: "Sec. II-B, Fig. 2",
        mode: "HYB_DROOP",
        text: "GFM lies between HYB_DROOP and GFL",
        kind: Kind::AdmittanceAbove { other: "GFM", band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "fig2-gfm-gfl",
        figure: "Sec. II-B, Fig. 2",
        mode: "GFM",
        text: "GFM lies between HYB_DROOP and GFL",
        kind: Kind::AdmittanceAbove { other: "GFL", band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "fig2-hyb-pll-gfl",
        figure: "Sec. II-B, Fig. 2",
        mode: "HYB_PLL",
        text: "GFL's admittance is much smaller than the others'",
        kind: Kind::AdmittanceAbove { other: "GFL", band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "fig2-hyb-droop-gfl",
        figure: "Sec. II-B, Fig. 2",
        mode: "HYB_DROOP",
        text: "GFL's admittance is much smaller than the others'",
        kind: Kind::AdmittanceAbove { other: "GFL", band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "fig2-hyb-pll-damping",
        figure: "Sec. II-B, Fig. 2",
        mode: "HYB_PLL",
        text: "it introduces positive damping",
        kind: Kind::PositiveDamping { band: LOW_BAND },
        tolerance: 0.0,
        calibrated_by: &[CANDIDATE],
    },
    Claim {
        id: "axes-hyb-droop",
        figure: "Sec. II-A, eqs. (1)-(3)",
        mode: "HYB_DROOP",
        text: "a controlled voltage source (Thevenin) on d, a controlled current source (Norton) on q",
        kind: Kind::AxisCharacter { band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    Claim {
        id: "axes-hyb-pll",
        figure: "Sec. II-A, eqs. (1)-(3)",
        mode: "HYB_PLL",
        text: "a controlled voltage source (Thevenin) on d, a controlled current source (Norton) on q",
        kind: Kind::AxisCharacter { band: LOW_BAND },
        tolerance: 1.0,
        calibrated_by: &[],
    },
    // Claims the tool cannot test, and the paper's own slips.
    Claim {
        id: "experiments",
        figure: "Sec. IV, Figs. 10 and 11",
        mode: "",
        text: "the results are validated by experiments on the hardware platform",
        kind: Kind::Experiment {
            experiment: [38.1, 39.4, 11.08, 4.4],
            simulated: ["fig7-gfl", "fig7-hyb-pll", "fig8-gfm", "fig8-hyb-droop"],
            rating_w: 1500.0,
        },
        tolerance: 0.0,
        calibrated_by: &[],
    },
    Claim {
        id: "overcurrent",
        figure: "Introduction",
        mode: "GFM",
        text: "overcurrent and instability issues may occur under strong-grid conditions",
        kind: Kind::Overcurrent { step_of: "fig8-gfm" },
        tolerance: 0.0,
        calibrated_by: &[],
    },
    Claim {
        id: "fig8-caption",
        figure: "Figs. 8 and 11, captions",
        mode: "",
        text: "the caption of the droop-mode step",
        kind: Kind::CaptionScr { step_of: "fig8-gfm" },
        tolerance: 0.05,
        calibrated_by: &[],
    },
    Claim {
        id: "fig7-caption",
        figure: "Figs. 7 and 10, captions",
        mode: "",
        text: "the caption of the PLL-mode step",
        kind: Kind::CaptionScr { step_of: "fig7-gfl" },
        tolerance: 0.05,
        calibrated_by: &[],
    },
    Claim {
        id: "line-labels",
        figure: "Table II",
        mode: "",
        text: "the line inductances labelled strong-grid and weak-grid cases",
        kind: Kind::LineLabels { strong_h: 0.095, weak_h: 0.011 },
        tolerance: 0.0,
        calibrated_by: &[],
    },
    Claim {
        id: "voltage-pi",
        figure: "Table I",
        mode: "HYB_PLL",
        text: "the voltage PI gains tabulated",
        kind: Kind::VoltagePiGiven { modes: ["GFM", "HYB_DROOP"] },
        tolerance: 0.0,
        calibrated_by: &[],
    },
    Claim {
        id: "step-time",
        figure: "Sec. III-A",
        mode: "",
        text: "the time of the grid step",
        kind: Kind::StepTime { step_of: "fig7-gfl" },
        tolerance: 0.0,
        calibrated_by: &[],
    },
];

/// The claim with this id.
pub fn claim(id: &str) -> &'static Claim {
    CLAIMS.iter().find(|c| c.id == id).unwrap_or_else(|| panic!("no claim {id}"))
}

impl Claim {
    /// The paper's sweep, if the claim has one (directly or via its step).
    pub fn sweep(&self) -> Option<(f64, f64)> {
        match self.kind {
            Kind::LosesStability { sweep, .. }
            | Kind::StableThroughout { sweep }
            | Kind::MarginLarger { sweep, .. } => Some(sweep),
            _ => None,
        }
    }

    /// The paper's step, if the claim has one.
    pub fn step(&self) -> Option<Step> {
        match self.kind {
            Kind::Step { step, .. } => Some(step),
            _ => None,
        }
    }

    /// The paper's frequency, Hz, if the claim gives one.
    pub fn freq_hz(&self) -> Option<f64> {
        match self.kind {
            Kind::LosesStability { freq_hz, .. } | Kind::Step { freq_hz, .. } => Some(freq_hz),
            _ => None,
        }
    }
}
