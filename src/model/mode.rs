//! Control modes as combinations of parts: a synchronisation method and, per
//! axis, the loop structure. The paper's four modes are named combinations;
//! every other combination is equally valid.

use serde::{Deserialize, Serialize};
use std::fmt;

/// How the controller frame finds its angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum SyncKind {
    /// P-omega droop with a first-order power filter (grid forming).
    Droop,
    /// Synchronous-reference-frame PLL on the capacitor voltage (grid following).
    Pll,
}

/// What controls one dq axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum AxisLoop {
    /// Voltage PI producing the current reference of an inner current PI.
    Voltage,
    /// Current PI alone, the reference fixed by the operating point.
    Current,
}

/// A control mode: `sync x d-axis loop x q-axis loop`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Mode {
    pub sync: SyncKind,
    pub d_loop: AxisLoop,
    pub q_loop: AxisLoop,
}

impl Mode {
    /// Grid forming: droop, voltage loops on both axes.
    pub const GFM: Mode = Mode { sync: SyncKind::Droop, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Voltage };
    /// Grid following: PLL, current loops on both axes.
    pub const GFL: Mode = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Current, q_loop: AxisLoop::Current };
    /// Hybrid with droop: d voltage, q current.
    pub const HYB_DROOP: Mode = Mode { sync: SyncKind::Droop, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Current };
    /// Hybrid with PLL: d voltage, q current.
    pub const HYB_PLL: Mode = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Current };

    /// The four modes of the paper, in the order the tool shows them.
    pub const PAPER: [(&'static str, Mode); 4] =
        [("GFM", Mode::GFM), ("GFL", Mode::GFL), ("HYB_DROOP", Mode::HYB_DROOP), ("HYB_PLL", Mode::HYB_PLL)];

    /// The paper's name for this combination, if it has one.
    pub fn name(&self) -> Option<&'static str> {
        Mode::PAPER.iter().find(|(_, m)| m == self).map(|(n, _)| *n)
    }

    /// Looks a paper mode up by name (case-insensitive; `-` and `_` alike).
    pub fn from_name(name: &str) -> Option<Mode> {
        let key = name.trim().to_ascii_uppercase().replace('-', "_");
        Mode::PAPER.iter().find(|(n, _)| *n == key).map(|(_, m)| *m)
    }
}

impl fmt::Display for Mode {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.name() {
            Some(n) => write!(f, "{n}"),
            None => write!(f, "{:?}+{:?}+{:?}", self.sync, self.d_loop, self.q_loop),
        }
    }
}
