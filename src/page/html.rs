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

/// The named entities the page's labels and units are written with, and
/// the character each stands for.
const ENTITIES: &[(&str, &str)] = &[
    ("&Omega;", "\u{3a9}"),
    ("&omega;", "\u{3c9}"),
    ("&micro;", "\u{b5}"),
    ("&mu;", "\u{3bc}"),
    ("&sup2;", "\u{b2}"),
    ("&sup3;", "\u{b3}"),
    ("&middot;", "\u{b7}"),
    ("&minus;", "\u{2212}"),
    ("&ndash;", "\u{2013}"),
    ("&pi;", "\u{3c0}"),
    ("&tau;", "\u{3c4}"),
    ("&zeta;", "\u{3b6}"),
    ("&lambda;", "\u{3bb}"),
    ("&plusmn;", "\u{b1}"),
    ("&nbsp;", " "),
    ("&lt;", "<"),
    ("&gt;", ">"),
    ("&quot;", "\""),
    ("&amp;", "&"),
];

/// The plain text (Unicode) of a label or unit written as HTML, for the
/// plots, which draw text, not HTML: tags dropped (`Z<sub>g</sub>` reads
/// `Zg`) and the named entities the page uses replaced by their characters
/// (`rad/s&sup2; per V` reads `rad/s² per V`).
pub fn plain_text(html: &str) -> String {
    let mut out = String::with_capacity(html.len());
    let mut rest = html;
    while let Some(c) = rest.chars().next() {
        if c == '<' {
            if let Some(end) = rest.find('>') {
                rest = &rest[end + 1..];
                continue;
            }
        }
        if c == '&' {
            if let Some((e, ch)) = ENTITIES.iter().find(|(e, _)| rest.starts_with(e)) {
                out.push_str(ch);
                rest = &rest[e.len()..];
                continue;
            }
        }
        out.push(c);
        rest = &rest[c.len_utf8()..];
    }
    out
}
