//! `hvc reproduce [--out DIR] [--check]`: writes REPRODUCTION.md and its
//! figures into DIR (default: the current directory), or with `--check`
//! regenerates them in memory and fails if any differs from the files.

use super::help::{CommandHelp, Opt};
use super::{Args, CliError};
use crate::reproduce::build;
use serde_json::json;
use std::path::Path;

/// `hvc reproduce`'s options.
pub const HELP: CommandHelp = CommandHelp {
    name: "reproduce",
    synopsis: "[options]",
    summary: "Writes REPRODUCTION.md and docs/figures (the paper's figures and numbers), or checks they are current.",
    options: &[
        Opt::value("out", "DIR", "the directory to write into (default: the current directory)"),
        Opt::switch("check", "regenerate in memory and fail if a file differs"),
    ],
    example: "hvc reproduce --check",
};

pub fn run(argv: &[String]) -> Result<serde_json::Value, CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    if !args.positional.is_empty() {
        return Err(CliError("reproduce takes no positional arguments (use --out DIR)".into()));
    }
    let dir = Path::new(args.get("out").unwrap_or("."));
    let doc = build()?;
    let mut files = vec![("REPRODUCTION.md".to_string(), doc.markdown)];
    files.extend(doc.linked);
    if args.has("check") {
        let mut differ = Vec::new();
        for (rel, text) in &files {
            match std::fs::read_to_string(dir.join(rel)) {
                Ok(on_disk) if on_disk == *text => {}
                Ok(_) => differ.push(format!("{rel} differs")),
                Err(e) => differ.push(format!("{rel}: {e}")),
            }
        }
        if !differ.is_empty() {
            return Err(CliError(format!(
                "the committed reproduction is out of date ({}); run `hvc reproduce` and commit",
                differ.join("; ")
            )));
        }
        return Ok(json!({"checked": files.iter().map(|(p, _)| p).collect::<Vec<_>>(), "up_to_date": true}));
    }
    for (rel, text) in &files {
        let path = dir.join(rel);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)
                .map_err(|e| CliError(format!("cannot create {}: {e}", parent.display())))?;
        }
        std::fs::write(&path, text).map_err(|e| CliError(format!("cannot write {}: {e}", path.display())))?;
    }
    Ok(json!({"written": files.iter().map(|(p, _)| p).collect::<Vec<_>>()}))
}
