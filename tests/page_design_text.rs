//! What the design aids say natively (`page::design_text`): the ranked
//! list of a pole, the robust range's line, the map card's options and the
//! map's plot.
#![cfg(not(target_arch = "wasm32"))]

use hvc::analysis::sensitivity::KnobKind;
use hvc::page::design::default_request;
use hvc::page::design_text::{map_options, map_plot, ranking_error_html, ranking_html, robust_text};
use hvc::page::design_view::{Advice, MapCells, MapChoice, RankedRow};
use hvc::page::state::PageState;
use hvc::plot::stability_map::{ColourBy, MapCell};

#[test]
fn the_ranked_list_says_what_to_do_with_each_parameter_and_links_its_control() {
    let row = |param: &str, label: &str, control, re_scaled, advice| RankedRow {
        param: param.into(),
        label: label.into(),
        unit: "A/V".into(),
        control,
        kind: KnobKind::Gain,
        value: 0.5,
        re_scaled,
        d_lambda: [re_scaled / 0.5, 0.0],
        advice,
    };
    let rows = vec![
        row("ctrl.kpv", "Voltage loop kpv", Some("kpv"), -12.345, Advice::Step { to: 0.525 }),
        row("filter.<x>", "x", None, 3.0, Advice::NoControl),
    ];
    let h = ranking_html("GFM", &rows);
    assert!(h.contains("What moves this GFM pole"));
    assert!(h.contains("<li data-param=\"ctrl.kpv\" data-control=\"kpv\" data-re=\"-12.345\""), "{h}");
    assert!(
        h.contains("data-focus=\"kpv\"") && h.contains("<b>raise Voltage loop kpv</b>") && h.contains("-12.3 1/s"),
        "{h}"
    );
    // The direction in the control's unit, and the step "try it" makes.
    assert!(h.contains("now 0.5 A/V; dRe/dp -24.7 1/s per A/V"), "{h}");
    assert!(h.contains("data-try=\"0\"") && h.contains("try it: 0.525 A/V"), "{h}");
    assert!(
        h.contains("data-param=\"filter.&lt;x&gt;\"") && h.contains("<b>lower x</b>") && h.contains("+3 1/s"),
        "{h}"
    );
    assert_eq!(h.matches("<li ").count(), 2);
    assert_eq!(h.matches("data-try=").count(), 1, "no step without a control");
    assert!(h.contains("id=\"sens-all\"") && !h.contains("id=\"sens-all\" checked"), "{h}");
    assert!(ranking_error_html("a <bad> pole").contains("a &lt;bad&gt; pole"));
}

#[test]
fn the_map_plot_is_the_request_with_the_current_point() {
    let st = PageState::default_page();
    let req = default_request(&st);
    let plot = map_plot(&st, &MapChoice::default(), &MapCells::default(), &req);
    assert_eq!((plot.xs.len(), plot.ys.len()), (req.x.n, req.y.n));
    assert_eq!(plot.cells.len(), req.y.n);
    assert!(plot.cells.iter().all(|r| r.len() == req.x.n && r.iter().all(|c| matches!(c, MapCell::Pending))));
    assert!(plot.title.contains(&plot.x_label) && plot.title.contains(&plot.y_label), "{}", plot.title);
    assert_eq!(plot.colour_by, ColourBy::MaxRe);
    assert_eq!(plot.current.unwrap().0, st.sc.zg, "x is Zg by default");
    let (modes, axes) = map_options(&st);
    assert_eq!(modes.matches("<option").count(), st.shown_modes().len());
    assert!(axes.contains(&format!("<option value=\"{}\">", req.y.id)), "{axes}");
}

#[test]
fn the_robust_line_reads_its_intervals_or_its_error() {
    let st = PageState::default_page();
    let req = default_request(&st);
    assert_eq!(robust_text(&st, &req, Err("no operating point")), "Robust range: no operating point");
    let t = robust_text(&st, &req, Ok(&[]));
    assert!(t.starts_with("Robust range: ") && t.len() > 20, "{t}");
}

#[test]
fn the_map_plot_labels_are_unicode_not_html_entities() {
    let st = PageState::default_page();
    for (x, y, want) in [("zg", "ki-pll", "rad/s\u{b2} per V"), ("zg", "cf", "Cf (\u{b5}F)"), ("rg", "td", "(\u{3a9})")]
    {
        let req = hvc::page::design::request_for(&st, 1, x, y);
        let plot = map_plot(&st, &MapChoice::default(), &MapCells::default(), &req);
        for text in [&plot.title, &plot.x_label, &plot.y_label] {
            assert!(!text.contains('&') && !text.contains('<'), "{text}");
        }
        assert!(plot.title.contains(want), "{} lacks {want}", plot.title);
    }
    // The page's HTML keeps its entities: the axis select is HTML.
    let (_, axes) = map_options(&st);
    assert!(axes.contains("&micro;F"), "{axes}");
    assert_eq!(hvc::page::html::plain_text("k<sub>p,PLL</sub> &amp; Z&Omega;"), "kp,PLL & Z\u{3a9}");
}
