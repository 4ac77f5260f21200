//! Guided lessons (issue 22): the lesson file ([`format`](mod@self::format)), its errors
//! ([`error`]), the check of its claims by the native core ([`check`]) and
//! the built-in lessons, compiled in so the single-file page carries them;
//! the page's player as plain Rust ([`player`]).

pub mod check;
pub mod error;
pub mod format;
pub mod player;

pub use check::{check_step, ClaimCheck};
pub use error::{LessonError, LessonProblem};
pub use format::{Claim, Lesson, Step, StepView};
pub use player::{LessonLink, Move, Player};

/// The built-in lessons' files: `(file name, text)`, in menu order.
pub const BUILTIN_FILES: [(&str, &str); 4] = [
    ("lessons/weak-and-stiff-grids.json", include_str!("../../../lessons/weak-and-stiff-grids.json")),
    ("lessons/reading-a-pole-map.json", include_str!("../../../lessons/reading-a-pole-map.json")),
    ("lessons/gfm-for-a-weak-feeder.json", include_str!("../../../lessons/gfm-for-a-weak-feeder.json")),
    ("lessons/sg-led-grid.json", include_str!("../../../lessons/sg-led-grid.json")),
];

/// The built-in lessons, read. An error here is a bug in a file under
/// `lessons/` (the tests read every one).
pub fn builtin() -> Result<Vec<Lesson>, LessonError> {
    let mut out: Vec<Lesson> = Vec::new();
    for (file, text) in BUILTIN_FILES {
        let l = Lesson::from_json(file, text)?;
        if out.iter().any(|o| o.name == l.name) {
            return Err(LessonError {
                lesson: l.name.clone(),
                step: None,
                field: "name".into(),
                problem: LessonProblem::Duplicate { name: l.name },
            });
        }
        out.push(l);
    }
    Ok(out)
}
