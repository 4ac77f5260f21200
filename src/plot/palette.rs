//! One colour per control mode, shared by the page, the CLI figures and the
//! reproduction document (colour-blind-safe Okabe-Ito hues).

/// sRGB colour of a mode by its paper name, or of a SimplusGT device kind
/// by its word in the file; grey for anything else.
pub fn mode_color(name: &str) -> (u8, u8, u8) {
    match name {
        "GFM" => (0, 114, 178),
        "GFL" => (213, 94, 0),
        "HYB_DROOP" => (0, 158, 115),
        "HYB_PLL" => (204, 121, 167),
        // SimplusGT's device kinds (MODEL.md section 13): their own hues.
        "SG" => (140, 86, 45),
        "SGT_GFM" => (86, 150, 200),
        "SGT_GFL" => (200, 140, 0),
        "SGT_GFL_NO_DC" => (170, 120, 20),
        _ => (110, 110, 110),
    }
}

/// Colour of the grid-impedance overlay.
pub const GRID: (u8, u8, u8) = (90, 90, 90);

/// Colour of the `nth` device (0-based) of a mode on one network: the
/// mode's hue, then darker and lighter shades of it, so that devices stay
/// recognisable by mode and distinguishable from each other.
pub fn device_color(mode: &str, nth: usize) -> (u8, u8, u8) {
    let (r, g, b) = mode_color(mode);
    let shade = |f: f64, toward: f64| {
        let m = |c: u8| (c as f64 + (toward - c as f64) * f).round().clamp(0.0, 255.0) as u8;
        (m(r), m(g), m(b))
    };
    match nth % 4 {
        0 => (r, g, b),
        1 => shade(0.45, 0.0),
        2 => shade(0.45, 255.0),
        _ => shade(0.7, 0.0),
    }
}

/// Colour of what no device owns (lines, floating buses) in a network's
/// participation.
pub const NETWORK: (u8, u8, u8) = (120, 120, 120);
