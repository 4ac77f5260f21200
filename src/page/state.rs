//! The page state of the four-mode view: every control's value as plain
//! data. Its URL form is in [`super::url`], the controls that edit it in
//! [`super::catalogue`].

use crate::model::mode::Mode;
use crate::model::presets::preset;
use crate::model::scenario::{OpSpec, Scenario};

/// Everything the page's controls hold.
#[derive(Clone, Debug, PartialEq)]
pub struct PageState {
    /// The preset the state started from (URL keys are differences from it).
    pub preset: String,
    /// Model parameters; `mode` is ignored (each shown mode gets its own
    /// copy), `zg` is the current grid reactance.
    pub sc: Scenario,
    /// Whether the operating point gives Q (`false`) or V (`true`).
    pub op_v: bool,
    /// Remembered Q and V (pu), so switching between them keeps both.
    pub q: f64,
    pub v: f64,
    /// Which of [`Mode::PAPER`] are shown.
    pub shown: [bool; 4],
    /// Zg sweep range, pu (any order).
    pub sweep: (f64, f64),
    /// Bode entry: `dd`, `dq`, `qd`, `qq`, `yp` (Y+), `ym` (Y-).
    pub bode: String,
    /// Time-domain signal: `p`, `q`, `v`, `w`.
    pub signal: String,
    /// Pole map shows everything instead of following the dominant modes.
    pub full_view: bool,
}

/// Points of every locus.
pub const LOCUS_POINTS: usize = 100;

/// Presets the page offers: `(value, label)`. The `fig-*` ones open the
/// views of the paper's figures that REPRODUCTION.md discusses.
pub const PAGE_PRESETS: [(&str, &str); 8] = [
    ("paper-demo", "paper-demo: the paper's phenomena"),
    ("paper-literal", "paper-literal: the table read literally"),
    ("weak-grid", "weak grid (SCR 1.25): GFL fails, hybrid holds"),
    ("strong-grid", "strong grid (SCR 7.7): GFM fails, hybrid holds"),
    ("fig-5-7", "Figs. 5 and 7: GFL vs HYB_PLL, Zg 0.2 -> 0.9, step 0.7 -> 0.8"),
    ("fig-6-8", "Figs. 6 and 8: GFM vs HYB_DROOP, Zg 0.2 -> 0.14, step 0.15 -> 0.14"),
    ("fig-2", "Fig. 2: port admittance Y+ of the four modes"),
    ("hyb-pll-fig2", "hyb-pll-fig2: HYB_PLL stable over 0.2 -> 0.9 with |Y+| above GFM's at 0.1-5 Hz (PLL modes)"),
];

impl PageState {
    /// The state of a named page preset.
    pub fn from_preset(name: &str) -> Result<PageState, String> {
        const ALL: [bool; 4] = [true; 4];
        const PLL: [bool; 4] = [false, true, false, true];
        const DROOP: [bool; 4] = [true, false, true, false];
        const WIDE: (f64, f64) = (0.05, 0.95);
        #[allow(clippy::type_complexity)]
        let (base, zg, zg_to, shown, sweep, bode): (&str, f64, f64, [bool; 4], (f64, f64), &str) = match name {
            "paper-demo" => ("paper-demo", 0.7, 0.8, ALL, WIDE, "dd"),
            "paper-literal" => ("paper-literal", 0.7, 0.8, ALL, WIDE, "dd"),
            "weak-grid" => ("paper-demo", 0.8, 0.85, PLL, WIDE, "dd"),
            "strong-grid" => ("paper-demo", 0.13, 0.12, DROOP, WIDE, "dd"),
            "fig-5-7" => ("paper-demo", 0.7, 0.8, PLL, (0.2, 0.9), "yp"),
            "fig-6-8" => ("paper-demo", 0.15, 0.14, DROOP, (0.2, 0.14), "yp"),
            "fig-2" => ("paper-demo", 0.7, 0.8, ALL, WIDE, "yp"),
            // HYB_PLL's own voltage PI: only the PLL modes are shown (GFL has
            // no voltage loop, so it is paper-demo's GFL). A droop mode ticked
            // here takes HYB_PLL's voltage PI; paper-demo's GFM is the one
            // REPRODUCTION.md compares against.
            "hyb-pll-fig2" => ("hyb-pll-fig2", 0.7, 0.8, PLL, (0.2, 0.9), "yp"),
            _ => {
                let names: Vec<&str> = PAGE_PRESETS.iter().map(|p| p.0).collect();
                return Err(format!("Unknown preset \u{201c}{name}\u{201d}; the page knows {}.", names.join(", ")));
            }
        };
        // The page holds one parameter set for every shown mode; a preset
        // with per-mode values is read as HYB_PLL's.
        let seed = if base == "hyb-pll-fig2" { Mode::HYB_PLL } else { Mode::GFL };
        let mut sc = preset(base, seed).map_err(|e| e.to_string())?;
        sc.zg = zg;
        sc.step.zg_to = zg_to;
        let (q, v, op_v) = match sc.op {
            OpSpec::PQ { q, .. } => (q, 1.0, false),
            OpSpec::PV { v, .. } => (0.0, v, true),
        };
        Ok(PageState {
            preset: name.into(),
            sc,
            op_v,
            q,
            v,
            shown,
            sweep,
            bode: bode.into(),
            signal: "p".into(),
            full_view: false,
        })
    }

    /// The default page: paper-demo, all four modes.
    pub fn default_page() -> PageState {
        PageState::from_preset("paper-demo").expect("the default preset exists")
    }

    /// The modes shown, with their names.
    pub fn shown_modes(&self) -> Vec<(usize, &'static str, Mode)> {
        Mode::PAPER.iter().enumerate().filter(|(i, _)| self.shown[*i]).map(|(i, (n, m))| (i, *n, *m)).collect()
    }

    /// The scenario of one mode (what the CLI would read).
    pub fn scenario(&self, mode: Mode) -> Scenario {
        Scenario { mode, ..self.sc.clone() }
    }

    /// Rebuilds `sc.op` from P and the remembered Q or V.
    pub fn set_op(&mut self, p: f64) {
        self.sc.op = if self.op_v { OpSpec::PV { p, v: self.v } } else { OpSpec::PQ { p, q: self.q } };
    }

    /// Applies a scenario read from a file: every model value, the mode
    /// shown (added to those shown).
    pub fn apply_scenario(&mut self, sc: &Scenario) {
        self.sc = sc.clone();
        if let Some(lg) = sc.lg {
            self.sc.zg = crate::model::params::Base::from_scenario(sc).zg_from_lg(lg);
            self.sc.lg = None;
        }
        match sc.op {
            OpSpec::PQ { q, .. } => {
                self.q = q;
                self.op_v = false;
            }
            OpSpec::PV { v, .. } => {
                self.v = v;
                self.op_v = true;
            }
        }
        if let Some(i) = sc.mode.paper_index() {
            self.shown[i] = true;
        }
        self.preset = "custom".into();
    }

    /// A fingerprint of everything the loci depend on (all but Zg and the
    /// time-domain settings).
    pub fn model_key(&self) -> String {
        let mut sc = self.sc.clone();
        sc.zg = 1.0;
        sc.step = Default::default();
        sc.sim = Default::default();
        format!("{}|{}|{}", sc.compact_json(), self.sweep.0, self.sweep.1)
    }
}
