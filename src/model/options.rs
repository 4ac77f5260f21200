//! The conventions a scenario chooses among (MODEL.md's \[OPEN\] options),
//! as enums: validation is deserialisation (an unknown value is an error
//! naming the key and listing the variants), matches are exhaustive, and
//! the page builds its selects from [`Choice::CHOICES`].

use serde::{Deserialize, Serialize};
use std::fmt;

/// A scenario option: its file spelling and a label for each variant.
pub trait Choice: Sized + Copy + 'static {
    /// `(value as written in the file, label for people)`, in order.
    const CHOICES: &'static [(&'static str, &'static str)];
    /// The variants, in the order of [`Choice::CHOICES`].
    const ALL: &'static [Self];
    /// The file spelling.
    fn as_str(&self) -> &'static str;
    /// The variant spelled `s`, if any.
    fn parse(s: &str) -> Option<Self> {
        Self::CHOICES.iter().position(|c| c.0 == s).map(|k| Self::ALL[k])
    }
}

macro_rules! choice_enum {
    ($(#[$doc:meta])* $name:ident { $($(#[$vdoc:meta])* $var:ident = $s:literal : $label:literal),+ $(,)? }) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
        pub enum $name {
            $($(#[$vdoc])* #[serde(rename = $s)] $var),+
        }
        impl Choice for $name {
            const CHOICES: &'static [(&'static str, &'static str)] = &[$(($s, $label)),+];
            const ALL: &'static [Self] = &[$($name::$var),+];
            fn as_str(&self) -> &'static str {
                match self { $($name::$var => $s),+ }
            }
        }
        impl fmt::Display for $name {
            fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

choice_enum! {
    /// How `base.Vg` is read (MODEL.md section 1).
    VgKind {
        /// Line-line RMS (default).
        LlRms = "ll_rms": "line-line RMS",
        /// Phase RMS.
        PhRms = "ph_rms": "phase RMS",
        /// Phase peak.
        PhPeak = "ph_peak": "phase peak",
    }
}

choice_enum! {
    /// The dq transform's scaling.
    DqKind {
        /// Power invariant: `|v_dq|` = line-line RMS, `P = vd id + vq iq`.
        Pow = "pow": "power invariant",
        /// Amplitude invariant: `|v_dq|` = phase peak, `P = 1.5 (vd id + vq iq)`.
        Amp = "amp": "amplitude invariant",
    }
}

choice_enum! {
    /// Units a group of gains is given in.
    Units {
        /// SI (V/A, A/V, rad/s per V, rad/s per W).
        Si = "SI": "SI",
        /// Per unit of the device's base.
        Pu = "pu": "pu",
    }
}

choice_enum! {
    /// The form of the current and voltage PIs.
    PiForm {
        /// `kp + ki/s`.
        Parallel = "parallel": "parallel kp + ki/s",
        /// `kp (1 + ki/s)`.
        Series = "series": "series kp(1 + ki/s)",
    }
}

choice_enum! {
    /// Where the measured power is taken.
    PowerPoint {
        /// With the line current `i_g` (power into the line at the PCC).
        Pcc = "pcc": "line current (PCC)",
        /// With the inverter-side current `i_l`.
        Inverter = "inv": "inverter current",
    }
}

choice_enum! {
    /// Modulation-delay approximation, per axis.
    DelayKind {
        /// First-order Pade: `du/dt = (2/Td)(v* - u)`, `v_i = 2u - v*`.
        Pade1 = "pade1": "first-order Pad\u{e9}",
        /// First-order lag: `du/dt = (v* - u)/Td`, `v_i = u`.
        Lag1 = "lag1": "first-order lag",
        /// No delay: `v_i = v*`.
        None = "none": "none",
    }
}
