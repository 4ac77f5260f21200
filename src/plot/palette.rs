//! One colour per control mode, shared by the page, the CLI figures and the
//! reproduction document (colour-blind-safe Okabe-Ito hues).

/// sRGB colour of a mode by its paper name; grey for anything else.
pub fn mode_color(name: &str) -> (u8, u8, u8) {
    match name {
        "GFM" => (0, 114, 178),
        "GFL" => (213, 94, 0),
        "HYB_DROOP" => (0, 158, 115),
        "HYB_PLL" => (204, 121, 167),
        _ => (110, 110, 110),
    }
}

/// Colour of the grid-impedance overlay.
pub const GRID: (u8, u8, u8) = (90, 90, 90);
