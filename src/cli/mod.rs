//! The `hvc` command line: argument parsing shared by every command, the
//! scenario loader, and one module per command. Every command returns a
//! JSON value (printed on stdout by `main`) or a one-line error.

pub mod admittance;
pub mod bases;
pub mod commands;
pub mod convert;
pub mod eig;
pub mod gnc;
pub mod help;
pub mod input;
pub mod lessons;
pub mod map;
pub mod presets;
pub mod range;
pub mod reproduce;
pub mod scan;
pub mod sensitivity;
pub mod sim;
pub mod sweep;
pub mod text;
pub mod text_sim;

use crate::model::error::ModelError;
use crate::model::presets::preset;
use crate::model::{Mode, Scenario};
use std::collections::BTreeMap;
use std::fmt;

/// A one-line error for the user; `main` prints it and exits non-zero.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl From<crate::analysis::error::AnalysisError> for CliError {
    fn from(e: crate::analysis::error::AnalysisError) -> Self {
        CliError(e.to_string())
    }
}

impl From<ModelError> for CliError {
    fn from(e: ModelError) -> Self {
        CliError(e.to_string())
    }
}

/// Parsed arguments of one command: positionals and `--flag value` pairs
/// (a flag listed in `switches` takes no value).
#[derive(Debug, Default)]
pub struct Args {
    pub positional: Vec<String>,
    pub flags: BTreeMap<String, String>,
}

impl Args {
    /// Parses `argv` (after the command name), accepting only `allowed`
    /// flags (with a value) and `switches` (without).
    pub fn parse(argv: &[String], allowed: &[&str], switches: &[&str]) -> Result<Args, CliError> {
        let mut out = Args::default();
        let mut it = argv.iter();
        while let Some(a) = it.next() {
            if let Some(name) = a.strip_prefix("--") {
                let (name, inline) = match name.split_once('=') {
                    Some((n, v)) => (n, Some(v.to_string())),
                    None => (name, None),
                };
                if switches.contains(&name) {
                    out.flags.insert(name.into(), String::new());
                } else if allowed.contains(&name) {
                    let v = match inline {
                        Some(v) => v,
                        None => it.next().cloned().ok_or_else(|| CliError(format!("--{name} needs a value")))?,
                    };
                    out.flags.insert(name.into(), v);
                } else {
                    let mut all: Vec<&str> = allowed.iter().chain(switches).copied().collect();
                    all.sort_unstable();
                    return Err(CliError(format!(
                        "unknown option --{name} (this command takes: {})",
                        all.iter().map(|s| format!("--{s}")).collect::<Vec<_>>().join(", ")
                    )));
                }
            } else {
                out.positional.push(a.clone());
            }
        }
        Ok(out)
    }

    /// Parses `argv` against a command's option table: the options with a
    /// value and the switches of `help`, the same table its help text lists.
    pub fn parse_for(argv: &[String], help: &help::CommandHelp) -> Result<Args, CliError> {
        let values: Vec<&str> = help.options.iter().filter(|o| o.value.is_some()).map(|o| o.name).collect();
        let switches: Vec<&str> = help.options.iter().filter(|o| o.value.is_none()).map(|o| o.name).collect();
        Args::parse(argv, &values, &switches)
    }

    /// The value of `--name`, if given.
    pub fn get(&self, name: &str) -> Option<&str> {
        self.flags.get(name).map(|s| s.as_str())
    }

    /// Whether switch `--name` was given.
    pub fn has(&self, name: &str) -> bool {
        self.flags.contains_key(name)
    }
}

/// Flags every scenario-reading command accepts.
pub const SCENARIO_FLAGS: [&str; 2] = ["preset", "mode"];

/// The scenario a command works on: a file (`FILE`, or `-` for stdin), or
/// `--preset NAME [--mode MODE]`. `--mode` also overrides a file's mode.
pub fn load_scenario(args: &Args) -> Result<Scenario, CliError> {
    let mode = match args.get("mode") {
        Some(m) => Some(parse_mode(m)?),
        None => None,
    };
    match (args.positional.first(), args.get("preset")) {
        (Some(_), Some(_)) => Err(CliError("give a scenario FILE or --preset NAME, not both".into())),
        (None, Some(name)) => Ok(preset(name, mode.unwrap_or(Mode::GFL))?),
        (Some(path), None) => {
            let text = read_source(path)?;
            let mut sc = Scenario::from_json(&text).map_err(|e| CliError(format!("{path}: {e}")))?;
            if let Some(m) = mode {
                sc.mode = m;
            }
            Ok(sc)
        }
        (None, None) => Err(CliError("no scenario: give a FILE (or - for stdin) or --preset NAME".into())),
    }
}

/// The text of a scenario source: a file, or `-` for stdin. Stdin is read
/// once and kept, so the network and single-device loaders may both look.
pub fn read_source(path: &str) -> Result<String, CliError> {
    static STDIN: std::sync::OnceLock<Result<String, String>> = std::sync::OnceLock::new();
    if path == "-" {
        return STDIN
            .get_or_init(|| {
                let mut s = String::new();
                std::io::Read::read_to_string(&mut std::io::stdin(), &mut s)
                    .map(|_| s)
                    .map_err(|e| format!("cannot read stdin: {e}"))
            })
            .clone()
            .map_err(CliError);
    }
    let bytes = std::fs::read(path).map_err(|e| CliError(format!("cannot read {path}: {e}")))?;
    crate::model::simplus::refuse_excel(path, &bytes)?;
    String::from_utf8(bytes).map_err(|_| CliError(format!("cannot read {path}: not a text (JSON) file")))
}

/// A mode name (`GFM`, `GFL`, `HYB_DROOP`, `HYB_PLL`) or `sync+d+q` such as
/// `pll+voltage+voltage`.
pub fn parse_mode(s: &str) -> Result<Mode, CliError> {
    if let Some(m) = Mode::from_name(s) {
        return Ok(m);
    }
    let parts: Vec<String> = s.split('+').map(|p| p.trim().to_ascii_lowercase()).collect();
    if let [sync, d, q] = parts.as_slice() {
        let json = format!("{{\"sync\":\"{sync}\",\"d_loop\":\"{d}\",\"q_loop\":\"{q}\"}}");
        if let Ok(m) = serde_json::from_str::<Mode>(&json) {
            return Ok(m);
        }
    }
    Err(CliError(format!(
        "--mode: unknown mode \"{s}\" (allowed: {}, or sync+d_loop+q_loop such as pll+voltage+current)",
        Mode::paper_names()
    )))
}

/// Parses a finite number, naming the option on failure: the page's one
/// parser with a decimal point only (a comma separates values on a command
/// line, as in URLs).
pub fn parse_number(what: &str, s: &str) -> Result<f64, CliError> {
    crate::page::input::read_number(s, crate::page::input::Decimal::Point)
        .map_err(|_| CliError(format!("{what}: \"{s}\" is not a finite number")))
}

/// `FROM:TO` or `FROM:TO:N` (2 <= N <= 100000), Zg values in pu, both >
/// 0 (read by the one range parser, [`range::values_range`]).
pub fn parse_range(what: &str, s: &str, default_n: usize) -> Result<(f64, f64, usize), CliError> {
    let points = range::Points { default: Some(default_n), max: 100_000 };
    let range::ValueRange { from, to, n } = range::values_range(what, s, points)?;
    if !(from > 0.0 && to > 0.0 && from <= 100.0 && to <= 100.0) {
        return Err(CliError(format!("{what}: Zg values must be in (0, 100] pu, got {from}:{to}")));
    }
    Ok((from, to, n))
}

/// A complex number as `[re, im]`.
pub fn c2(z: num_complex::Complex64) -> [f64; 2] {
    [z.re, z.im]
}

/// Runs one command by name. `argv` holds the arguments after the name.
pub fn run(command: &str, argv: &[String]) -> Result<serde_json::Value, CliError> {
    match command {
        "eig" => eig::run(argv),
        "sweep" => {
            let mut buf = Vec::new();
            sweep::run_sweep_to(argv, &mut buf)?;
            serde_json::from_slice(&buf).map_err(|e| CliError(format!("sweep output: {e}")))
        }
        "critical" => sweep::run_critical(argv),
        "presets" => presets::run(argv),
        "sim" => sim::run(argv),
        "admittance" => admittance::run(argv),
        "gnc" => gnc::run(argv),
        "map" => map::run(argv),
        "robust" => map::run_robust(argv),
        "scan" => scan::run(argv),
        "sensitivity" => sensitivity::run(argv),
        "reproduce" => reproduce::run(argv),
        "convert" => convert::run(argv),
        "lessons" => lessons::run(argv),
        _ => Err(commands::command_help(command)
            .err()
            .unwrap_or_else(|| CliError(format!("unknown command \"{command}\"")))),
    }
}

/// Runs one command and writes its JSON to `out`: pretty for most
/// commands, streamed compact for `sweep` (its output is large).
pub fn run_to(command: &str, argv: &[String], out: &mut dyn std::io::Write) -> Result<(), CliError> {
    run_to_output(command, argv, out, false)
}

/// [`run_to`], with the text summary in place of JSON for a command that
/// has one ([`text::has_summary`]) when `terminal` (stdout is a terminal)
/// unless `--json` is given, or when `--text` is given.
pub fn run_to_output(
    command: &str,
    argv: &[String],
    out: &mut dyn std::io::Write,
    terminal: bool,
) -> Result<(), CliError> {
    let io = |e: std::io::Error| CliError(format!("cannot write the output: {e}"));
    let flag = |f: &str| argv.iter().any(|a| a == f);
    let wants_text = text::has_summary(command) && (flag("--text") || (terminal && !flag("--json")));
    if command == "sweep" && !wants_text {
        // Streamed: a long sweep's JSON is large.
        sweep::run_sweep_to(argv, out)?;
        return writeln!(out).map_err(io);
    }
    let v = run(command, argv)?;
    if let Some(s) = wants_text.then(|| text::summary(command, &v)).flatten() {
        return writeln!(out, "{s}").map_err(io);
    }
    let text = serde_json::to_string_pretty(&v).map_err(|e| CliError(format!("cannot write the output: {e}")))?;
    writeln!(out, "{text}").map_err(io)
}

/// The help a command line asks for, if it asks: `hvc help` (or
/// `--help`, `-h`) the overview, `hvc help CMD` and `hvc CMD --help` (or
/// `-h`) every option of CMD with an example.
pub fn help_request(argv: &[String]) -> Option<Result<String, CliError>> {
    let first = argv.first()?.as_str();
    if matches!(first, "help" | "--help" | "-h") {
        return Some(match argv.get(1) {
            None => Ok(commands::overview()),
            Some(c) => commands::command_help(c).map(help::help_text),
        });
    }
    if argv[1..].iter().any(|a| a == "--help" || a == "-h") {
        return Some(commands::command_help(first).map(help::help_text));
    }
    None
}
