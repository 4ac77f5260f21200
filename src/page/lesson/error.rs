//! Why a lesson file cannot be used: one [`LessonError`] naming the lesson,
//! the step (1-based) and the field, with the cause as a [`LessonProblem`]
//! variant. The sentences live only in `Display`.

use std::fmt;

/// A lesson that cannot be played or checked.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonError {
    /// The lesson's `name`, or the file's label when the name could not be read.
    pub lesson: String,
    /// The step, 1-based; `None` for the lesson's own fields.
    pub step: Option<usize>,
    /// The field, e.g. `claim.within` or `state`.
    pub field: String,
    pub problem: LessonProblem,
}

/// The cause of a [`LessonError`].
#[derive(Clone, Debug, PartialEq)]
pub enum LessonProblem {
    /// The JSON does not read as a lesson: an unknown key, a missing field,
    /// an unknown claim kind, a wrong type (serde's own message).
    Syntax { message: String },
    /// A lesson without a step.
    NoSteps,
    /// A text field that must say something is empty.
    Empty,
    /// The name is not usable in a link (`a-z`, `0-9`, `-` only).
    BadName { name: String },
    /// Two built-in or imported lessons with the same name.
    Duplicate { name: String },
    /// A reveal without a question to answer.
    RevealWithoutQuestion,
    /// The step's view state is not a query the page reads.
    BadState { why: String },
    /// The claim names a mode that is not one of the four.
    UnknownMode { mode: String },
    /// The claim names a mode the step's view does not show.
    ModeNotShown { mode: String },
    /// A claim on the four-mode view must say which mode it is about.
    ModeNeeded,
    /// A claim on the network view is about the network, not a mode.
    ModeOnNetwork,
    /// The claim kind applies only to the network view.
    NetworkOnly,
    /// A range `[a, b]` with `a > b` or a number that is not finite.
    BadRange { from: f64, to: f64 },
    /// `point` names no element a step can point at.
    UnknownTarget { id: String },
    /// The claim names a device the network does not have.
    UnknownDevice { device: String },
}

impl fmt::Display for LessonProblem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LessonProblem::Syntax { message } => write!(f, "{message}"),
            LessonProblem::NoSteps => write!(f, "the lesson has no step; give at least one in \"steps\""),
            LessonProblem::Empty => write!(f, "this text is empty; write one to three sentences"),
            LessonProblem::BadName { name } => {
                write!(f, "\"{name}\" cannot be used in a link; use lower-case letters, digits and -")
            }
            LessonProblem::Duplicate { name } => write!(f, "another lesson is already called \"{name}\"; rename one"),
            LessonProblem::RevealWithoutQuestion => write!(f, "a reveal needs a question to answer; add \"question\""),
            LessonProblem::BadState { why } => write!(f, "the view state is not usable: {why}"),
            LessonProblem::UnknownMode { mode } => {
                write!(f, "\"{mode}\" is not a mode; use {}", crate::model::mode::Mode::paper_names())
            }
            LessonProblem::ModeNotShown { mode } => {
                write!(f, "{mode} is not shown in this step's view; add it to modes= in \"state\"")
            }
            LessonProblem::ModeNeeded => write!(f, "on the four-mode view a claim needs \"mode\" (GFL, GFM, ...)"),
            LessonProblem::ModeOnNetwork => {
                write!(f, "on the network view a claim is about the network; remove \"mode\"")
            }
            LessonProblem::NetworkOnly => write!(f, "this claim applies to the network view only (state view=network)"),
            LessonProblem::BadRange { from, to } => {
                write!(f, "[{from}, {to}] is not a range; give two finite numbers, the smaller first")
            }
            LessonProblem::UnknownTarget { id } => write!(
                f,
                "the page has no element \"{id}\" to point at; use a plot such as pole-map or a control row such as row-zg"
            ),
            LessonProblem::UnknownDevice { device } => write!(f, "the network has no device \"{device}\""),
        }
    }
}

impl fmt::Display for LessonError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "lesson \"{}\"", self.lesson)?;
        if let Some(k) = self.step {
            write!(f, ", step {k}")?;
        }
        if !self.field.is_empty() {
            write!(f, ", field \"{}\"", self.field)?;
        }
        write!(f, ": {}", self.problem)
    }
}

impl std::error::Error for LessonError {}
