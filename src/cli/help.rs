//! Per-command help: one table of options per command ([`CommandHelp`]),
//! which both the parser ([`super::Args::parse_for`]) and the help text
//! ([`help_text`]) read, so the options a command accepts and the options
//! its help lists cannot drift apart. The list of every command is
//! [`super::commands::COMMANDS`].

/// One `--option` of a command.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Opt {
    /// The name without the leading `--`.
    pub name: &'static str,
    /// The value's placeholder (`PATH`, `FROM:TO:N`); `None` for a switch,
    /// which takes no value.
    pub value: Option<&'static str>,
    /// What the option does, with its unit.
    pub help: &'static str,
}

impl Opt {
    /// An option taking a value.
    pub const fn value(name: &'static str, value: &'static str, help: &'static str) -> Opt {
        Opt { name, value: Some(value), help }
    }

    /// A switch (no value).
    pub const fn switch(name: &'static str, help: &'static str) -> Opt {
        Opt { name, value: None, help }
    }
}

/// `--preset NAME`, shared by every command that reads a scenario.
pub const PRESET: Opt =
    Opt::value("preset", "NAME", "a named preset instead of a FILE (hvc presets lists them; networks too)");
/// `--mode MODE`, shared by every command that reads a scenario.
pub const MODE: Opt = Opt::value(
    "mode",
    "MODE",
    "GFM, GFL, HYB_DROOP, HYB_PLL or sync+d_loop+q_loop (single device; overrides a file's mode)",
);

/// `--json`, on every command with a text summary.
pub const JSON: Opt =
    Opt::switch("json", "JSON even on a terminal (JSON is the default when stdout is not a terminal: pipes, scripts)");
/// `--text`, on every command with a text summary.
pub const TEXT: Opt = Opt::switch("text", "the text summary even when stdout is not a terminal");

/// The help of one command: its synopsis, what it does, every option and
/// one example.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CommandHelp {
    /// The command's name (`hvc NAME`).
    pub name: &'static str,
    /// The positional arguments (`[FILE]`).
    pub synopsis: &'static str,
    /// What the command answers, in a sentence or two.
    pub summary: &'static str,
    /// Every option the command accepts.
    pub options: &'static [Opt],
    /// One example command line.
    pub example: &'static str,
}

impl CommandHelp {
    /// The option named `name`, if the command takes it.
    pub fn option(&self, name: &str) -> Option<&Opt> {
        self.options.iter().find(|o| o.name == name)
    }
}

/// The help text of one command: synopsis, summary, every option with its
/// value placeholder, and an example.
pub fn help_text(c: &CommandHelp) -> String {
    let mut s = format!("usage: hvc {} {}\n\n{}\n", c.name, c.synopsis, c.summary);
    if c.options.is_empty() {
        s.push_str("\noptions: none\n");
    } else {
        s.push_str("\noptions:\n");
        let left: Vec<String> = c
            .options
            .iter()
            .map(|o| match o.value {
                Some(v) => format!("  --{} {v}", o.name),
                None => format!("  --{}", o.name),
            })
            .collect();
        let width = left.iter().map(|l| l.len()).max().unwrap_or(0) + 2;
        for (l, o) in left.iter().zip(c.options) {
            s.push_str(&format!("{l:width$}{}\n", o.help));
        }
    }
    s.push_str(&format!("\nexample:\n  {}\n", c.example));
    s
}
