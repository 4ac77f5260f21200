//! Reading numbers typed by the user. Never panics: every bad input becomes
//! a sentence for the page.

/// Lower end of the Zg slider, pu.
pub const ZG_MIN: f64 = 0.01;
/// Upper end of the Zg slider, pu.
pub const ZG_MAX: f64 = 2.0;
/// Zg shown when the page opens, pu.
pub const ZG_DEFAULT: f64 = 0.7;

/// Parses the text of the Zg box: a finite number of pu in
/// [`ZG_MIN`, `ZG_MAX`]. The error is a sentence for the user.
pub fn parse_zg(text: &str) -> Result<f64, String> {
    let t = text.trim();
    if t.is_empty() {
        return Err("Enter a value for Zg in pu, for example 0.7.".into());
    }
    let v: f64 =
        t.parse().map_err(|_| format!("\u{201c}{t}\u{201d} is not a number. Enter Zg in pu, for example 0.7."))?;
    if !v.is_finite() {
        return Err(format!("\u{201c}{t}\u{201d} is not a finite number. Enter Zg in pu, for example 0.7."));
    }
    if v <= 0.0 {
        return Err(format!(
            "Zg must be positive: {t} pu is not a grid impedance. Enter a value from {ZG_MIN} to {ZG_MAX} pu."
        ));
    }
    if !(ZG_MIN..=ZG_MAX).contains(&v) {
        return Err(format!("Zg = {t} pu is outside the range this page covers, {ZG_MIN} to {ZG_MAX} pu."));
    }
    Ok(v)
}
