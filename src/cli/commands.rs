//! The list of every `hvc` command's help table, in the order `hvc help`
//! lists them, and the overview `hvc help` prints. (Apart from
//! [`super::help`] so that the commands, which read the help types, do not
//! import the file that imports them.)

use super::help::CommandHelp;
use super::CliError;

/// Every command, in the order `hvc help` lists them.
pub const COMMANDS: &[&CommandHelp] = &[
    &super::eig::HELP,
    &super::sweep::HELP,
    &super::sweep::CRITICAL_HELP,
    &super::presets::HELP,
    &super::sim::HELP,
    &super::admittance::HELP,
    &super::scan::HELP,
    &super::gnc::HELP,
    &super::map::HELP,
    &super::map::ROBUST_HELP,
    &super::sensitivity::HELP,
    &super::reproduce::HELP,
    &super::convert::HELP,
    &super::lessons::HELP,
];

/// The help of command `name`.
pub fn command_help(name: &str) -> Result<&'static CommandHelp, CliError> {
    COMMANDS.iter().copied().find(|c| c.name == name).ok_or_else(|| {
        let names: Vec<&str> = COMMANDS.iter().map(|c| c.name).collect();
        CliError(format!("unknown command \"{name}\" (commands: {})", names.join(", ")))
    })
}

/// The overview: every command with its summary's first sentence.
pub fn overview() -> String {
    let mut s = String::from(
        "hvc: stability of grid-forming, grid-following and hybrid inverters\n\n\
         usage: hvc COMMAND [FILE | --preset NAME [--mode MODE]] [options]\n\
         \x20      hvc help COMMAND   (or hvc COMMAND --help): every option of COMMAND with an example\n\ncommands:\n",
    );
    let width = COMMANDS.iter().map(|c| c.name.len()).max().unwrap_or(0) + 2;
    for c in COMMANDS {
        // The summary up to its first parenthesis or full stop.
        let end = [c.summary.find(" ("), c.summary.find(". "), c.summary.find(':')]
            .into_iter()
            .flatten()
            .min()
            .unwrap_or(c.summary.len());
        let first = &c.summary[..end];
        s.push_str(&format!("  {:width$}{first}\n", c.name));
    }
    s.push_str(
        "\nFILE is a scenario JSON file (MODEL.md section 9), a network file (section 12), a SimplusGT UserData\n\
         file (section 13), or - for stdin. Output is JSON on stdout, except that eig, critical, sweep,\n\
         sim, map, robust and sensitivity print a text summary on a terminal (--json forces JSON, --text the\n\
         summary); errors are one line on stderr with exit status 2.",
    );
    s
}
