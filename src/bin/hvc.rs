//! `hvc`: the command-line front end. JSON on stdout (a text summary for
//! the commands that have one when stdout is a terminal), one-line errors
//! on stderr with exit status 2; `hvc help [COMMAND]` and `hvc COMMAND --help`
//! print the help.

use std::process::ExitCode;

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let Some(command) = argv.first() else {
        eprintln!("{}", hvc::cli::commands::overview());
        return ExitCode::from(2);
    };
    match hvc::cli::help_request(&argv) {
        Some(Ok(text)) => {
            println!("{text}");
            return ExitCode::SUCCESS;
        }
        Some(Err(e)) => {
            eprintln!("hvc help: {e}");
            return ExitCode::from(2);
        }
        None => {}
    }
    let stdout = std::io::stdout();
    if command == "lessons" {
        return match hvc::cli::lessons::run_main(&argv[1..], &mut stdout.lock()) {
            Ok(true) => ExitCode::SUCCESS,
            Ok(false) => ExitCode::from(1),
            Err(e) => {
                eprintln!("hvc lessons: {e}");
                ExitCode::from(2)
            }
        };
    }
    let terminal = std::io::IsTerminal::is_terminal(&stdout);
    match hvc::cli::run_to_output(command, &argv[1..], &mut stdout.lock(), terminal) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("hvc {command}: {e}");
            ExitCode::from(2)
        }
    }
}
