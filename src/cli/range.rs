//! The one parser of the command line's ranges, in both spellings every
//! command accepts: the range in the option's value (`--zg 0.2:0.9:50`,
//! `--param lines.L1.Zg:0.1:0.6:40`, `--x ctrl.kpv:0.01:0.1:30`) or a path
//! with the range in `--from A --to B [--n N]`
//! (`--param lines.L1.Zg --from 0.1 --to 0.6 --n 40`).

use super::{parse_number, Args, CliError};

/// A range of values: its ends (in the path's or the option's unit, in the
/// order given) and its number of points.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ValueRange {
    pub from: f64,
    pub to: f64,
    pub n: usize,
}

/// How many points a range may have, and how many it has when none is
/// given (`None`: the count must be given).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Points {
    pub default: Option<usize>,
    pub max: usize,
}

impl Points {
    /// `n` checked against `2..=max`.
    fn check(&self, what: &str, n: usize) -> Result<usize, CliError> {
        if (2..=self.max).contains(&n) {
            Ok(n)
        } else {
            Err(CliError(format!("{what}: point count must be between 2 and {}, got {n}", self.max)))
        }
    }

    /// A typed count.
    fn parse(&self, what: &str, s: &str) -> Result<usize, CliError> {
        let n = s
            .trim()
            .parse::<usize>()
            .map_err(|_| CliError(format!("{what}: point count \"{s}\" is not a whole number")))?;
        self.check(what, n)
    }
}

/// `FROM:TO` or `FROM:TO:N` (`FROM:TO:N` only when `points` has no
/// default); `what` names the option in every error.
pub fn values_range(what: &str, s: &str, points: Points) -> Result<ValueRange, CliError> {
    let parts: Vec<&str> = s.split(':').collect();
    let (a, b, n) = match (parts.as_slice(), points.default) {
        ([a, b], Some(d)) => (a, b, d),
        ([a, b, n], _) => (a, b, points.parse(what, n)?),
        _ if points.default.is_some() => {
            return Err(CliError(format!("{what}: expected FROM:TO or FROM:TO:N, got \"{s}\"")))
        }
        _ => return Err(CliError(format!("{what}: expected FROM:TO:N, got \"{s}\""))),
    };
    Ok(ValueRange { from: parse_number(what, a)?, to: parse_number(what, b)?, n })
}

/// A parameter path and its range, either spelling: `PATH:FROM:TO[:N]` in
/// `value`, or `PATH` with `--from A --to B [--n N]` in `args` (`None`:
/// the command takes the range in the value only, as a map's two axes).
/// The path is returned as typed.
pub fn path_range(
    what: &str,
    value: &str,
    args: Option<&Args>,
    points: Points,
) -> Result<(String, ValueRange), CliError> {
    let separate = args.filter(|a| ["from", "to", "n"].iter().any(|k| a.get(k).is_some()));
    match (value.split_once(':'), separate) {
        (Some(_), Some(_)) => {
            Err(CliError(format!("{what}: give the range as PATH:FROM:TO:N or with --from/--to/--n, not both")))
        }
        (Some((path, range)), None) => Ok((path.to_string(), values_range(what, range, points)?)),
        (None, Some(a)) => {
            let from = a.get("from").ok_or_else(|| CliError(format!("{what} needs --from A")))?;
            let to = a.get("to").ok_or_else(|| CliError(format!("{what} needs --to B")))?;
            let n = match (a.get("n"), points.default) {
                (Some(s), _) => points.parse("--n", s)?,
                (None, Some(d)) => d,
                (None, None) => return Err(CliError(format!("{what} needs --n N"))),
            };
            let range = ValueRange { from: parse_number("--from", from)?, to: parse_number("--to", to)?, n };
            Ok((value.to_string(), range))
        }
        (None, None) => Err(CliError(match args {
            Some(_) => format!("{what} {value} needs a range: {value}:FROM:TO:N or --from A --to B --n N"),
            None => format!("{what}: expected PATH:FROM:TO:N, got \"{value}\""),
        })),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(v: &[&str]) -> Args {
        let help = crate::cli::sweep::HELP;
        Args::parse_for(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>(), &help).unwrap()
    }

    const P: Points = Points { default: Some(100), max: 100_000 };

    #[test]
    fn both_spellings_give_the_same_range() {
        let colon = path_range("--param", "lines.L1.Zg:0.1:0.6:40", Some(&args(&[])), P).unwrap();
        let a = args(&["--param", "lines.L1.Zg", "--from", "0.1", "--to", "0.6", "--n", "40"]);
        let split = path_range("--param", "lines.L1.Zg", Some(&a), P).unwrap();
        assert_eq!(colon, split);
        assert_eq!(colon, ("lines.L1.Zg".into(), ValueRange { from: 0.1, to: 0.6, n: 40 }));
        // The default count, negative ends.
        let r = path_range("--param", "devices.gfl.op.P:-1:1", None, P).unwrap();
        assert_eq!(r.1, ValueRange { from: -1.0, to: 1.0, n: 100 });
    }

    #[test]
    fn a_range_given_twice_or_not_at_all_is_refused_with_both_spellings() {
        let a = args(&["--param", "x:1:2", "--from", "1"]);
        assert!(path_range("--param", "x:1:2", Some(&a), P).unwrap_err().0.contains("not both"));
        let e = path_range("--param", "lines.L1.Zg", Some(&args(&[])), P).unwrap_err().0;
        assert!(e.contains("lines.L1.Zg:FROM:TO:N or --from A --to B --n N"), "{e}");
        let strict = Points { default: None, max: 1000 };
        assert!(path_range("--x", "ctrl.kpv:1:2", None, strict).unwrap_err().0.contains("expected FROM:TO:N"));
        assert!(path_range("--x", "ctrl.kpv:1:2:5000", None, strict).unwrap_err().0.contains("between 2 and 1000"));
        assert!(values_range("--zg", "0.2:x", P).unwrap_err().0.contains("not a finite number"));
    }
}
