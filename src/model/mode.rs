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
        // Compared byte by byte (case-insensitive, '-' as '_'), without
        // building the normalised key: every map cell parses its modes.
        let key = name.trim().as_bytes();
        let same = |n: &str| {
            n.len() == key.len()
                && n.bytes().zip(key).all(|(a, &b)| a == if b == b'-' { b'_' } else { b.to_ascii_uppercase() })
        };
        Mode::PAPER.iter().find(|(n, _)| same(n)).map(|(_, m)| *m)
    }

    /// Its place in [`Mode::PAPER`], if it is a paper mode.
    pub fn paper_index(&self) -> Option<usize> {
        Mode::PAPER.iter().position(|(_, m)| m == self)
    }

    /// The paper modes' names for a sentence: "GFM, GFL, HYB_DROOP, HYB_PLL".
    pub fn paper_names() -> String {
        Mode::PAPER.map(|(n, _)| n).join(", ")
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_lookups_agree_for_every_paper_mode() {
        for (i, (name, mode)) in Mode::PAPER.iter().enumerate() {
            assert_eq!(mode.name(), Some(*name));
            assert_eq!(Mode::from_name(name), Some(*mode));
            assert_eq!(Mode::from_name(&name.to_lowercase().replace('_', "-")), Some(*mode));
            assert_eq!(mode.paper_index(), Some(i));
        }
        let pll_vv = Mode { sync: SyncKind::Pll, d_loop: AxisLoop::Voltage, q_loop: AxisLoop::Voltage };
        assert_eq!((pll_vv.name(), pll_vv.paper_index()), (None, None));
        assert_eq!(pll_vv.to_string(), "Pll+Voltage+Voltage");
        assert_eq!(Mode::from_name("PLL_VV"), None);
        assert_eq!(Mode::paper_names(), "GFM, GFL, HYB_DROOP, HYB_PLL");
    }
}
