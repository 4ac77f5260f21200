//! `--svg OUT` on `hvc sim`, `hvc sweep` and `hvc map`: the file is
//! written, is an SVG document drawn by the page's plot code, and carries
//! the run's data (its traces, poles and cells follow the input).
#![cfg(not(target_arch = "wasm32"))]

use serde_json::Value;
use std::path::PathBuf;

fn out_file(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("hvc_cli_plots_{}_{name}.svg", std::process::id()))
}

/// Runs `command args --svg FILE`; the answer and the SVG written.
fn with_svg(command: &str, name: &str, args: &[&str]) -> (Value, String) {
    let file = out_file(name);
    let mut argv: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    argv.extend(["--svg".to_string(), file.to_str().unwrap().to_string()]);
    let v = hvc::cli::run(command, &argv).unwrap_or_else(|e| panic!("{command} {argv:?}: {e}"));
    let svg = std::fs::read_to_string(&file).unwrap_or_else(|e| panic!("{command}: no {}: {e}", file.display()));
    std::fs::remove_file(&file).ok();
    assert!(svg.trim_start().starts_with("<svg") && svg.trim_end().ends_with("</svg>"), "not an SVG document");
    (v, svg)
}

/// The texts drawn (labels, ticks, legend entries), trimmed.
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split("</text>").next()?.trim().to_string()))
        .collect()
}

/// The coordinate pairs of every polyline (the drawn curves and legend
/// swatches).
fn polyline_points(svg: &str) -> usize {
    svg.split("<polyline")
        .skip(1)
        .filter_map(|p| p.split("points=\"").nth(1)?.split('"').next())
        .map(|pts| pts.split_whitespace().count())
        .sum()
}

#[test]
fn sim_svg_draws_p_of_every_device_over_the_run() {
    let (v, svg) = with_svg("sim", "sim_gfm", &["--preset", "paper-demo", "--mode", "GFM", "--T", "1.5"]);
    assert_eq!(v["svg"].as_str(), Some(out_file("sim_gfm").to_str().unwrap()));
    let labels = texts(&svg);
    for l in ["t  (s)", "P  (pu)", "GFM"] {
        assert!(labels.iter().any(|t| t == l), "no {l} in {labels:?}");
    }
    let short = polyline_points(&svg);
    let samples = v["samples"].as_u64().unwrap() as usize;
    assert!(short >= samples, "{short} points drawn of {samples} samples");
    // A longer run draws more of its samples.
    let (v2, longer) = with_svg("sim", "sim_gfm_long", &["--preset", "paper-demo", "--mode", "GFM", "--T", "2.5"]);
    assert!(v2["samples"].as_u64().unwrap() as usize > samples);
    assert!(polyline_points(&longer) > short, "{} vs {short}", polyline_points(&longer));

    // A network: one labelled trace per device.
    let (n, svg) = with_svg("sim", "sim_feeder", &["--preset", "net-feeder", "--T", "1.5"]);
    for d in n["report"]["oscillations"].as_array().unwrap() {
        let name = d["device"].as_str().unwrap();
        assert!(texts(&svg).iter().any(|t| t == name), "no trace labelled {name}");
    }
    // A diverged run says where in its legend.
    let (d, svg) = with_svg("sim", "sim_gfl", &["--preset", "paper-demo", "--mode", "GFL"]);
    let t = d["diverged_at"].as_f64().expect("paper-demo GFL diverges after its step");
    assert!(svg.contains(&format!("GFL (diverged at {t:.3} s)")), "no divergence in the legend");
}

#[test]
fn sweep_svg_draws_the_loci_and_the_poles_at_both_ends() {
    let (v, svg) = with_svg("sweep", "sweep_gfm", &["--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:30"]);
    assert!(svg.contains("Zg = 0.2") && svg.contains("Zg = 0.14"), "the ends in the legend");
    let pts = v["points"].as_array().unwrap();
    let ends = [&pts[0], &pts[pts.len() - 1]].iter().map(|p| p["eigenvalues"].as_array().unwrap().len()).sum::<usize>();
    let discs = svg.matches("<circle").count();
    assert!(discs >= ends, "{discs} discs for {ends} poles at the ends");
    // The loci: one curve per branch, as many points as the sweep has.
    let loci = polyline_points(&svg);
    assert!(loci >= pts.len(), "{loci} locus points for {} sweep points", pts.len());
    let (_, denser) =
        with_svg("sweep", "sweep_gfm_dense", &["--preset", "paper-demo", "--mode", "GFM", "--zg", "0.2:0.14:60"]);
    assert!(polyline_points(&denser) > loci);

    // Over a network path, the path names the ends.
    let (_, svg) = with_svg(
        "sweep",
        "sweep_feeder",
        &["--preset", "net-feeder", "--param", "devices.gfm.S", "--from", "600", "--to", "1200", "--n", "8"],
    );
    assert!(svg.contains("devices.gfm.S = 600") && svg.contains("devices.gfm.S = 1200"), "path ends in the legend");
}

#[test]
fn map_svg_draws_every_cell_with_both_axes() {
    let args = |nx: &'static str| -> Vec<String> {
        ["--preset", "paper-demo", "--mode", "GFL", "--x", nx, "--y", "ctrl.kp_pll:0.1:1.0:4"]
            .iter()
            .map(|s| s.to_string())
            .collect()
    };
    let small: Vec<String> = args("Zg:0.2:0.9:5");
    let small: Vec<&str> = small.iter().map(String::as_str).collect();
    let (v, svg) = with_svg("map", "map_small", &small);
    assert!(svg.contains("Zg") && svg.contains("kp_pll"), "axis labels");
    assert_eq!(v["max_re"].as_array().unwrap().len(), 4);
    let cells = svg.matches("<rect").count();
    assert!(cells >= 20, "{cells} rectangles for 20 cells");
    let wide: Vec<String> = args("Zg:0.2:0.9:9");
    let wide: Vec<&str> = wide.iter().map(String::as_str).collect();
    let (_, svg9) = with_svg("map", "map_wide", &wide);
    assert!(svg9.matches("<rect").count() >= cells + 16, "a wider map draws its extra 16 cells");
}
