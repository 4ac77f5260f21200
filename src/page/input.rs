//! Reading numbers typed by the user. Never panics: every bad input becomes
//! a sentence for the page. [`read_number`] is the one number parser of the
//! page; the functions here and the network editor's boxes put their
//! sentences around it.

/// Lower end of the Zg slider, pu.
pub const ZG_MIN: f64 = 0.01;
/// Upper end of the Zg slider, pu.
pub const ZG_MAX: f64 = 2.0;
/// Zg shown when the page opens, pu.
pub const ZG_DEFAULT: f64 = 0.7;

/// Which decimal separator a number may use.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decimal {
    /// `.` only: URL parameters (and the CLI), where `,` separates values.
    Point,
    /// `.`, or a single `,` as a decimal comma (`0,5` = 0.5): every number
    /// box of the page, since European users type it.
    PointOrComma,
}

/// Why a text is not a number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BadNumber {
    /// Nothing but blanks.
    Empty,
    /// Not decimal or exponent notation (letters, units, two separators,
    /// a thousands separator).
    NotANumber,
    /// `inf`, `NaN` or beyond the f64 range (`1e999`).
    NotFinite,
}

/// Reads a number: surrounding blanks ignored, then decimal or exponent
/// notation (`0.05`, `-3`, `+2`, `.5`, `1e-3`, `2E6`), finite. With
/// [`Decimal::PointOrComma`] one `,` stands for the decimal point when the
/// text has no `.`: `0,5` is 0.5 and `1,000` is 1 (a decimal comma, not a
/// thousands separator), while `1,000.5` and `1,5,0` are not numbers. No
/// thousands separators, hex, units or blanks inside.
pub fn read_number(text: &str, decimal: Decimal) -> Result<f64, BadNumber> {
    let t = text.trim();
    if t.is_empty() {
        return Err(BadNumber::Empty);
    }
    let commas = t.matches(',').count();
    let t = match (decimal, commas) {
        (_, 0) => t.to_string(),
        (Decimal::PointOrComma, 1) if !t.contains('.') => t.replace(',', "."),
        _ => return Err(BadNumber::NotANumber),
    };
    // `f64::from_str` also reads `inf`, `infinity` and `nan` (any case);
    // those are the non-finite texts, everything else that parses is a
    // finite number or beyond the range.
    match t.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(_) => Err(BadNumber::NotFinite),
        Err(_) => Err(BadNumber::NotANumber),
    }
}

/// Parses the text of the Zg box: a finite number of pu in
/// [`ZG_MIN`, `ZG_MAX`]. The error is a sentence for the user.
pub fn parse_zg(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let v = match read_number(t, Decimal::PointOrComma) {
        Ok(v) => v,
        Err(BadNumber::Empty) => return Err("Enter a value for Zg in pu, for example 0.7.".into()),
        Err(BadNumber::NotANumber) => {
            return Err(format!("\u{201c}{t}\u{201d} is not a number. Enter Zg in pu, for example 0.7."))
        }
        Err(BadNumber::NotFinite) => {
            return Err(format!("\u{201c}{t}\u{201d} is not a finite number. Enter Zg in pu, for example 0.7."))
        }
    };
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
/// control's range, a decimal comma accepted ([`Decimal::PointOrComma`]).
/// The error is a sentence naming the control and its unit.
pub fn parse_number(text: &str, spec: &super::catalogue::NumSpec) -> Result<f64, String> {
    parse_control(text, spec, Decimal::PointOrComma)
}

/// [`parse_number`] with the separators of `decimal` (the URL's
/// parameters are [`Decimal::Point`]).
pub fn parse_control(text: &str, spec: &super::catalogue::NumSpec, decimal: Decimal) -> Result<f64, String> {
    let t = text.trim();
    let unit = if spec.unit_text.is_empty() { String::new() } else { format!(" {}", spec.unit_text) };
    let v = match read_number(t, decimal) {
        Ok(v) => v,
        Err(BadNumber::Empty) => {
            let example = (spec.get)(&super::state::PageState::default_page());
            return Err(format!("Enter a value for {}{}, for example {example}.", spec.name, in_unit(&unit)));
        }
        Err(BadNumber::NotANumber) => {
            let example = (spec.get)(&super::state::PageState::default_page());
            return Err(format!(
                "\u{201c}{t}\u{201d} is not a number. Enter {}{}, for example {example}.",
                spec.name,
                in_unit(&unit)
            ));
        }
        Err(BadNumber::NotFinite) => {
            return Err(format!("\u{201c}{t}\u{201d} is not a finite number. Enter {}{}.", spec.name, in_unit(&unit)))
        }
    };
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_page_box_reads_decimal_and_exponent_notation_and_a_decimal_comma() {
        let box_ = |t| read_number(t, Decimal::PointOrComma);
        assert_eq!(box_("1e-3"), Ok(1e-3));
        assert_eq!(box_(" 0,5 "), Ok(0.5));
        assert_eq!(box_("-2,25e3"), Ok(-2250.0));
        assert_eq!(box_("+.5"), Ok(0.5));
        assert_eq!(box_("1,000"), Ok(1.0), "one comma is a decimal comma");
        assert_eq!(box_("1,000.5"), Err(BadNumber::NotANumber), "no thousands separators");
        assert_eq!(box_("1,5,0"), Err(BadNumber::NotANumber));
        assert_eq!(box_(""), Err(BadNumber::Empty));
        assert_eq!(box_("   "), Err(BadNumber::Empty));
        for t in ["NaN", "inf", "-Infinity", "1e999"] {
            assert_eq!(box_(t), Err(BadNumber::NotFinite), "{t}");
        }
        for t in ["abc", "0x10", "5 kVA", "1.2.3", "1 000", ","] {
            assert_eq!(box_(t), Err(BadNumber::NotANumber), "{t}");
        }
    }

    #[test]
    fn urls_read_a_decimal_point_only() {
        assert_eq!(read_number("0.5", Decimal::Point), Ok(0.5));
        assert_eq!(read_number("0,5", Decimal::Point), Err(BadNumber::NotANumber));
        assert_eq!(read_number("inf", Decimal::Point), Err(BadNumber::NotFinite));
    }

    #[test]
    fn every_page_box_takes_the_decimal_comma_and_the_url_does_not() {
        use crate::page::catalogue::NUMS;
        let kpi = NUMS.iter().find(|s| s.id == "kpi").unwrap();
        assert_eq!(parse_number(" 0,5 ", kpi), Ok(0.5));
        assert!(parse_control("0,5", kpi, Decimal::Point).unwrap_err().contains("is not a number"));
        assert_eq!(parse_zg("0,7"), Ok(0.7));
        assert!(parse_number("inf", kpi).unwrap_err().contains("not a finite number"));
    }
}
