//! The few helpers every piece of the page's HTML is written with: text
//! escaped for HTML, numbers as the page shows them, colours as CSS.

/// `s` safe inside HTML text and attribute values.
pub fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// Shortest decimal that reads back as `v`, rounded to 6 significant digits.
pub fn fmt_num(v: f64) -> String {
    format!("{}", crate::page::catalogue::round_sig(v, 6))
}

/// A colour as CSS `#rrggbb`.
pub fn hex((r, g, b): (u8, u8, u8)) -> String {
    format!("#{r:02x}{g:02x}{b:02x}")
}

/// The `<option>`s of `(value, label)` pairs, `selected` selected.
pub fn options(opts: &[(String, String)], selected: &str) -> String {
    opts.iter()
        .map(|(v, l)| {
            let sel = if v == selected { " selected" } else { "" };
            format!("<option value=\"{}\"{sel}>{}</option>", esc(v), esc(l))
        })
        .collect()
}
