//! Where a command's system comes from: a single-device scenario (a file,
//! `-`, or `--preset NAME [--mode MODE]`) or a network (a network file, a
//! network preset, or a single-device file read as its one-device network
//! when a network-only option such as `--param`, `--bus`, `--rest` is
//! given), and the `--param PATH --from A --to B [--n N]` range of the
//! commands that walk a parameter path.

use super::range::{path_range, Points};
use super::{load_scenario, Args, CliError};
use crate::model::network::path::network_path;
use crate::model::network::presets::{is_network_preset, network_preset};
use crate::model::network::NetworkSpec;

/// The network a command works on, if it works on one: a network file, a
/// network preset, or (when `force`) a single-device scenario as its
/// one-device network. `None`: use the single-device path.
pub fn load_network(args: &Args, force: bool) -> Result<Option<NetworkSpec>, CliError> {
    if let Some(name) = args.get("preset") {
        if is_network_preset(name) {
            if args.get("mode").is_some() {
                return Err(CliError("--mode does not apply to a network preset (each device has its own)".into()));
            }
            return Ok(Some(network_preset(name)?));
        }
    }
    if let (Some(path), None) = (args.positional.first(), args.get("preset")) {
        let text = super::read_source(path)?;
        if NetworkSpec::is_network_json(&text) {
            if args.get("mode").is_some() {
                return Err(CliError("--mode does not apply to a network file (each device has its own)".into()));
            }
            return NetworkSpec::from_json(&text).map(Some).map_err(|e| CliError(format!("{path}: {e}")));
        }
    }
    if force {
        return Ok(Some(NetworkSpec::from_single(&load_scenario(args)?)));
    }
    Ok(None)
}

/// `--param PATH --from A --to B [--n N]` or `--param PATH:A:B[:N]` (the
/// one range parser, [`path_range`]), the path checked against `spec` as
/// the user gave it (so an error names what they typed) and returned in
/// its network form.
pub fn param_range(args: &Args, default_n: usize, spec: &NetworkSpec) -> Result<(String, f64, f64, usize), CliError> {
    let value = args.get("param").ok_or_else(|| CliError("give --param PATH --from A --to B".into()))?;
    let (path, r) = path_range("--param", value, Some(args), Points { default: Some(default_n), max: 100_000 })?;
    spec.get_param(&path)?;
    Ok((network_path(&path), r.from, r.to, r.n))
}
