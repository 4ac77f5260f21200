//! What a four-mode preset is for and what to watch in it, shown at the top
//! of the controls: one sentence per page preset that needs one. The
//! numbers are the tool's own (`tests/page_preset_notes.rs` checks them
//! against the eigenvalues).

/// The note shown for page preset `name` (HTML), or `""` for a preset
/// whose name says it all.
pub fn preset_note(name: &str) -> &'static str {
    match name {
        "paper-demo" => {
            "paper-demo sits on a knife edge: at Z<sub>g</sub> 0.7 pu (SCR 1.43) GFL is stable only for P between \
             0.43 and 0.565 pu, so lowering P to 0.3 pu (or raising it to 0.6) makes GFL unstable."
        }
        _ => "",
    }
}
