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

/// Parses the text of a control's number box: a finite number within the
/// control's range. The error is a sentence naming the control and its unit.
pub fn parse_number(text: &str, spec: &super::catalogue::NumSpec) -> Result<f64, String> {
    let t = text.trim();
    let unit = if spec.unit_text.is_empty() { String::new() } else { format!(" {}", spec.unit_text) };
    let example = (spec.get)(&super::state::PageState::default_page());
    if t.is_empty() {
        return Err(format!("Enter a value for {}{}, for example {example}.", spec.name, in_unit(&unit)));
    }
    let v: f64 = t.parse().map_err(|_| {
        format!("\u{201c}{t}\u{201d} is not a number. Enter {}{}, for example {example}.", spec.name, in_unit(&unit))
    })?;
    if !v.is_finite() {
        return Err(format!("\u{201c}{t}\u{201d} is not a finite number. Enter {}{}.", spec.name, in_unit(&unit)));
    }
    if v < spec.min || v > spec.max {
        let why = if v < 0.0 && spec.min >= 0.0 { " It cannot be negative." } else { "" };
        return Err(format!(
            "{} = {t}{unit} is out of range: enter {} to {}{unit}.{why}",
            spec.name, spec.min, spec.max
        ));
    }
    Ok(v)
}

fn in_unit(unit: &str) -> String {
    if unit.is_empty() {
        String::new()
    } else {
        format!(" in{unit}")
    }
}
