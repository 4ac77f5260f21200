//! `hvc convert FILE [--out F]`: a SimplusGT `UserData` JSON file as the
//! equivalent network file (MODEL.md section 13; the mapping is
//! [`crate::model::simplus`]). The network is read back and checked before
//! it is written, so what is written opens. Without `--out` the network
//! file is the output; with it, the file is written (pretty JSON) and the
//! output says what it holds.

use super::{Args, CliError};
use crate::model::network::NetworkSpec;
use crate::model::simplus::{is_simplus, refuse_excel, to_network};
use serde_json::{json, Value};

/// Runs `hvc convert`.
pub fn run(argv: &[String]) -> Result<Value, CliError> {
    let args = Args::parse(argv, &["out"], &[])?;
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
    let network = to_network(&v).map_err(|e| CliError(format!("{path}: {e}")))?;
    let pretty = serde_json::to_string_pretty(&network).expect("a JSON value always serialises");
    let spec = NetworkSpec::from_json(&pretty).map_err(|e| CliError(format!("{path}: {e}")))?;
    let Some(out) = args.get("out") else { return Ok(network) };
    std::fs::write(out, format!("{pretty}\n")).map_err(|e| CliError(format!("cannot write {out}: {e}")))?;
    Ok(json!({
        "out": out,
        "buses": spec.buses.iter().map(|b| b.name.clone()).collect::<Vec<_>>(),
        "devices": spec.devices.iter().map(|d| d.name.clone()).collect::<Vec<_>>(),
        "lines": spec.lines.iter().map(|l| l.name.clone()).collect::<Vec<_>>(),
    }))
}
