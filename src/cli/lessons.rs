//! `hvc lessons [--check] [FILE]`: the built-in lessons (or the lesson
//! file FILE) read and validated; with `--check` every step's claim is
//! checked by the native core at the step's state and printed with its
//! computed value. A failing claim is named on stderr and makes the exit
//! status 1 (a lesson that cannot be read: 2, as every command's error).

use super::help::{CommandHelp, Opt};
use super::{read_source, Args, CliError};
use crate::page::lesson::{builtin, check_step, Lesson};
use serde_json::{json, Value};

/// `hvc lessons`: its options, read by its parser and by `hvc help lessons`.
pub const HELP: CommandHelp = CommandHelp {
    name: "lessons",
    synopsis: "[FILE] [options]",
    summary: "The built-in guided lessons (or the lesson FILE) read and validated; with --check every step's claim is checked by the native core and a failing one makes the exit status 1.",
    options: &[Opt::switch("check", "check every step's claim at the step's state and print its computed value")],
    example: "hvc lessons --check",
};

/// The lessons a run works on: FILE, or every built-in one.
fn lessons(args: &Args) -> Result<Vec<Lesson>, CliError> {
    match args.positional.as_slice() {
        [] => builtin().map_err(|e| CliError(e.to_string())),
        [path] => Ok(vec![Lesson::from_json(path, &read_source(path)?).map_err(|e| CliError(e.to_string()))?]),
        _ => Err(CliError("give at most one lesson FILE".into())),
    }
}

/// The report (JSON) and the failing claims, one sentence each.
pub fn report(argv: &[String]) -> Result<(Value, Vec<String>), CliError> {
    let args = Args::parse_for(argv, &HELP)?;
    let check = args.has("check");
    let mut failures = Vec::new();
    let mut out = Vec::new();
    for l in lessons(&args)? {
        let mut steps = Vec::new();
        for (i, s) in l.steps.iter().enumerate() {
            let mut st = json!({ "step": i + 1, "title": s.title, "state": s.state });
            if let Some(c) = &s.claim {
                st["claim"] = json!(c.statement());
            }
            if let Some(c) = check.then(|| check_step(s)).flatten() {
                if !c.holds {
                    failures.push(format!(
                        "lesson \"{}\", step {} ({}): the claim \u{201c}{}\u{201d} fails; the tool computes: {}",
                        l.name,
                        i + 1,
                        s.title,
                        c.claim,
                        c.computed
                    ));
                }
                st["computed"] = json!(c.computed);
                st["holds"] = json!(c.holds);
            }
            steps.push(st);
        }
        out.push(json!({ "name": l.name, "title": l.title, "audience": l.audience, "steps": steps }));
    }
    Ok((json!({ "checked": check, "failed": failures.len(), "lessons": out }), failures))
}

/// `hvc lessons` as a JSON value (the failures are in `failed`).
pub fn run(argv: &[String]) -> Result<Value, CliError> {
    report(argv).map(|r| r.0)
}

/// The command for `main`: the report on `out`, each failing claim on
/// stderr; `Ok(false)` when a claim fails.
pub fn run_main(argv: &[String], out: &mut dyn std::io::Write) -> Result<bool, CliError> {
    let (v, failures) = report(argv)?;
    let text = serde_json::to_string_pretty(&v).map_err(|e| CliError(format!("cannot write the output: {e}")))?;
    writeln!(out, "{text}").map_err(|e| CliError(format!("cannot write the output: {e}")))?;
    for f in &failures {
        eprintln!("hvc lessons: {f}");
    }
    Ok(failures.is_empty())
}
