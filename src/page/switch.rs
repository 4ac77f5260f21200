//! The on/off features of the paper's inverter (`ctrl.vff`, the voltage
//! feed-forward, and `ctrl.dec`, the dq decoupling: eq. (3) has them or
//! not) as the page shows them: a check box in the four-mode view and in
//! the network editor, while the scenario keeps the number (1 on, 0 off),
//! so files, links and the CLI are unchanged.
//!
//! The rule for a number that is neither (a file or link with
//! `vff = 0.5`): it is accepted and kept as it is, the box shows it as on
//! (the feature acts, scaled) with a note saying so, and only a click sets
//! 1 or 0. Nothing the user did not touch changes.

use crate::analysis::sensitivity::SWITCH_KEYS;

/// Whether device key `key` (`ctrl.vff`) is an on/off feature.
pub fn is_switch_key(key: &str) -> bool {
    SWITCH_KEYS.contains(&key)
}

/// The value a switch sets: 1 on, 0 off.
pub fn switch_value(on: bool) -> f64 {
    if on {
        1.0
    } else {
        0.0
    }
}

/// How a switch shows the scenario's value `v`: on for any value but 0.
pub fn switch_on(v: f64) -> bool {
    v != 0.0
}

/// The note beside switch `name` at value `v`: empty at 0 or 1, otherwise
/// that the value is a fraction shown as on and what a click does.
pub fn switch_note(name: &str, v: f64) -> String {
    if v == 0.0 || v == 1.0 {
        return String::new();
    }
    // The number as the file has it (Display is the shortest exact form).
    format!("{name} = {v} (from a file or link): shown as on, and the model uses {v} as it is; a click sets 0 (off) or 1 (on).")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_fraction_shows_as_on_with_a_note_and_0_and_1_have_none() {
        assert!(is_switch_key("ctrl.vff") && is_switch_key("ctrl.dec") && !is_switch_key("ctrl.kpv"));
        assert!(!switch_on(0.0) && switch_on(1.0) && switch_on(0.5) && switch_on(-1.0));
        assert_eq!((switch_value(true), switch_value(false)), (1.0, 0.0));
        assert!(switch_note("vff", 1.0).is_empty() && switch_note("vff", 0.0).is_empty());
        let n = switch_note("vff", 0.5);
        assert!(n.starts_with("vff = 0.5") && n.contains("shown as on"), "{n}");
    }
}
