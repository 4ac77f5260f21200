//! `hvc convert FILE [--out F]`: a SimplusGT `UserData` JSON file as the
//! equivalent network file (MODEL.md section 13; the mapping is
//! [`crate::model::simplus`]). The network is read back and checked before
//! it is written, so what is written opens. Without `--out` the network
//! file is the output; with it, the file is written (pretty JSON) and the
//! output says what it holds. What the conversion added (a shunt at a
//! bus SimplusGT solves algebraically) is a note on stderr, with the
//! fastest pole of the network, which that shunt makes.

use super::help::{CommandHelp, Opt};
use super::{Args, CliError};
use crate::analysis::modal::spectrum;
use crate::analysis::network::modal::linearise_network;
use crate::model::network::NetworkSpec;
use crate::model::simplus::{convert, is_simplus, refuse_excel};
use num_complex::Complex64;
use serde_json::{json, Value};

/// `hvc convert`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "convert",
    synopsis: "FILE [options]",
    summary: "A SimplusGT UserData JSON file as the equivalent network file (every command also opens SimplusGT files directly).",
    options: &[Opt::value("out", "F", "write the network file to F (pretty JSON) and print what it holds")],
    example: "hvc convert UserData.json --out net.json",
};

/// Runs `hvc convert`.
pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let [path] = args.positional.as_slice() else {
        return Err(CliError("give one SimplusGT UserData FILE (JSON; - for stdin)".into()));
    };
    let text = if path == "-" {
        super::read_source(path)?
    } else {
        let bytes = std::fs::read(path).map_err(|e| CliError(format!("cannot read {path}: {e}")))?;
        refuse_excel(path, &bytes)?;
        String::from_utf8(bytes).map_err(|_| CliError(format!("{path}: not a text (JSON) file")))?
    };
    let v: Value = serde_json::from_str(&text).map_err(|e| CliError(format!("{path}: {e}")))?;
    if !is_simplus(&v) {
        return Err(CliError(format!(
            "{path}: not a SimplusGT UserData file (it has no Basic, Bus, NetworkLine and Apparatus)"
        )));
    }
    let (network, notes) = convert(&v).map_err(|e| CliError(format!("{path}: {e}")))?;
    let pretty = serde_json::to_string_pretty(&network).expect("a JSON value always serialises");
    let spec = NetworkSpec::from_json(&pretty).map_err(|e| CliError(format!("{path}: {e}")))?;
    if !notes.is_empty() {
        let pole = fastest_pole_hz(&spec)
            .map(|z| {
                format!(
                    " (its algebraic bus becomes a fast pole pair near {:.3} kHz, Re {:.2} Hz)",
                    z.im.abs() / 1e3,
                    z.re
                )
            })
            .unwrap_or_default();
        for note in &notes {
            eprintln!("note: {path}: {note}{pole}");
        }
    }
    let Some(out) = args.get("out") else { return Ok(network) };
    std::fs::write(out, format!("{pretty}\n")).map_err(|e| CliError(format!("cannot write {out}: {e}")))?;
    Ok(json!({
        "out": out,
        "buses": spec.buses.iter().map(|b| b.name.clone()).collect::<Vec<_>>(),
        "devices": spec.devices.iter().map(|d| d.name.clone()).collect::<Vec<_>>(),
        "lines": spec.lines.iter().map(|l| l.name.clone()).collect::<Vec<_>>(),
    }))
}

/// The eigenvalue of largest modulus, Hz (`lambda / 2 pi`): with a shunt
/// of 1e-5 added, the pair that shunt makes. `None` if the network does
/// not linearise (the commands that analyse it say why).
fn fastest_pole_hz(spec: &NetworkSpec) -> Option<Complex64> {
    let lin = linearise_network(spec).ok()?;
    let sp = spectrum(&lin).ok()?;
    let z = sp.eigenvalues.iter().copied().max_by(|a, b| a.norm().total_cmp(&b.norm()))?;
    Some(z / (2.0 * std::f64::consts::PI))
}
