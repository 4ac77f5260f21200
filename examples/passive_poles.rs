//! Prints, as JSON, the passive-network poles the page should show:
//! `{"<zg>": [[re, im], ...], ...}` with `re` in 1/s and `im` in rad/s.
//!
//! `cargo run --example passive_poles -- 0.7 1.3` (the end-to-end test uses
//! it as the native reference for what the page computed in WebAssembly).

use hvc::analysis::passive::{paper_network, passive_poles};
use std::process::ExitCode;

fn main() -> ExitCode {
    let mut out = serde_json::Map::new();
    for arg in std::env::args().skip(1) {
        let zg: f64 = match arg.parse() {
            Ok(v) => v,
            Err(_) => {
                eprintln!("passive_poles: \"{arg}\" is not a number (Zg in pu)");
                return ExitCode::FAILURE;
            }
        };
        match passive_poles(&paper_network(zg)) {
            Ok(poles) => {
                let pts: Vec<[f64; 2]> = poles.iter().map(|p| [p.re, p.im]).collect();
                out.insert(arg, serde_json::json!(pts));
            }
            Err(e) => {
                eprintln!("passive_poles: Zg = {zg} pu: {e}");
                return ExitCode::FAILURE;
            }
        }
    }
    println!("{}", serde_json::Value::Object(out));
    ExitCode::SUCCESS
}
