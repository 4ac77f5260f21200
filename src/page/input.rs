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
    /// A comma that reads both ways: `1,500` is 1.5 with a decimal comma
    /// and 1500 with a thousands separator, so it is refused rather than
    /// guessed (a rating typed as `1,500` must not become 1.5 VA).
    Ambiguous,
}

impl BadNumber {
    /// The sentence for an [`BadNumber::Ambiguous`] text `t`.
    pub fn ambiguous_sentence(t: &str) -> String {
        let point = t.replace(',', ".");
        let none = t.replace(',', "");
        format!("\u{201c}{t}\u{201d} could be {point} or {none}: write {point} or {none}.")
    }
}

/// Reads a number: surrounding blanks ignored, then decimal or exponent
/// notation (`0.05`, `-3`, `+2`, `.5`, `1e-3`, `2E6`), finite. With
/// [`Decimal::PointOrComma`] one `,` stands for the decimal point when the
/// text has no `.`: `0,5` is 0.5 and `2,25` is 2.25, while `1,000.5` and
/// `1,5,0` are not numbers and `1,500` (one to three digits, not starting
/// with 0, then exactly three: a thousands separator as much as a decimal
/// comma) is [`BadNumber::Ambiguous`]. No
/// thousands separators, hex, units or blanks inside.
pub fn read_number(text: &str, decimal: Decimal) -> Result<f64, BadNumber> {
    let t = text.trim();
    if t.is_empty() {
        return Err(BadNumber::Empty);
    }
    let commas = t.matches(',').count();
    let t = match (decimal, commas) {
        (_, 0) => t.to_string(),
        (Decimal::PointOrComma, 1) if !t.contains('.') => {
            if looks_grouped(t) {
                return Err(BadNumber::Ambiguous);
            }
            t.replace(',', ".")
        }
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

/// `1,500` or `-12,000`: an optional sign, one to three digits not
/// starting with 0, a comma, exactly three digits, nothing else.
fn looks_grouped(t: &str) -> bool {
    let t = t.strip_prefix(['+', '-']).unwrap_or(t);
    let Some((a, b)) = t.split_once(',') else { return false };
    let digits = |s: &str| s.bytes().all(|c| c.is_ascii_digit());
    (1..=3).contains(&a.len()) && !a.starts_with('0') && digits(a) && b.len() == 3 && digits(b)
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
        Err(BadNumber::Ambiguous) => return Err(BadNumber::ambiguous_sentence(t)),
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
        Err(BadNumber::Ambiguous) => return Err(BadNumber::ambiguous_sentence(t)),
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
        assert_eq!(box_("2,250"), Err(BadNumber::Ambiguous), "1 to 3 digits, comma, 3 digits: refused, not guessed");
        assert_eq!(box_("-1,500"), Err(BadNumber::Ambiguous));
        assert_eq!(box_("0,500"), Ok(0.5), "a leading 0 is no thousands group");
        assert_eq!(box_("1,5"), Ok(1.5));
        assert_eq!(box_("1500,25"), Ok(1500.25));
        assert!(BadNumber::ambiguous_sentence("1,500").contains("1.500 or 1500"));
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
