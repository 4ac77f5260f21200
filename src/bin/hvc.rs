//! `hvc`: the command-line front end. JSON on stdout, one-line errors on
//! stderr with exit status 2.

use std::process::ExitCode;

fn main() -> ExitCode {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let Some(command) = argv.first() else {
        eprintln!("{}", hvc::cli::USAGE);
        return ExitCode::from(2);
    };
    if matches!(command.as_str(), "help" | "--help" | "-h") {
        println!("{}", hvc::cli::USAGE);
        return ExitCode::SUCCESS;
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
    match hvc::cli::run_to(command, &argv[1..], &mut stdout.lock()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("hvc {command}: {e}");
            ExitCode::from(2)
        }
    }
}
