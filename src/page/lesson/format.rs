//! The lesson file (docs/lessons.md): a title, the audience and steps; a
//! step is a view state (the page's own "link to this view" query, read by
//! [`crate::page::url`] and [`crate::page::network::view`]), the element to
//! point at, one to three sentences, an optional question with its reveal
//! and an optional [`Claim`] the tool checks at that state. Reading is
//! strict (unknown keys are errors) and never panics: every problem is a
//! [`LessonError`] naming the lesson, the step and the field.

use super::error::{LessonError, LessonProblem};
use crate::model::mode::Mode;
use crate::page::network::view::{page_from_query, NetView};
use crate::page::state::PageState;
use serde::{Deserialize, Serialize};

/// One lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Lesson {
    /// The name in links (`?lesson=NAME`): lower-case letters, digits, `-`.
    pub name: String,
    pub title: String,
    /// Who it is written for, e.g. "a power-engineering class".
    pub audience: String,
    pub steps: Vec<Step>,
}

/// One step of a lesson.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Step {
    /// A few words, shown as the step's heading.
    pub title: String,
    /// The view state: the query of "link to this view", e.g.
    /// `preset=weak-grid&zg=0.8` or `view=network&net=net-feeder&svc=devices.gfm:0`.
    pub state: String,
    /// The `id` of the page element to point at (a control, a plot).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub point: Option<String>,
    /// One to three sentences.
    pub text: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub question: Option<String>,
    /// The answer, shown on demand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reveal: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub claim: Option<Claim>,
}

/// What the tool checks at a step's state. On the four-mode view every
/// claim names one of the shown modes (`mode`); on the network view it is
/// about the network. "The dominant mode" is the rightmost one (the mode
/// that decides stability; the reference mode of a network without an
/// infinite bus does not count).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum Claim {
    /// Every mode in the open left half-plane.
    Stable {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
    },
    /// Some mode in the closed right half-plane.
    Unstable {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
    },
    /// A stability boundary of the locus parameter (Zg in pu on the
    /// four-mode view over its sweep range; the locus path in its own unit
    /// on the network view) lies within `[a, b]`.
    Critical {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
        within: [f64; 2],
    },
    /// The dominant mode's damped frequency `|Im lambda| / 2 pi` lies
    /// within `[a, b]` Hz (dq frame).
    Frequency {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
        within: [f64; 2],
    },
    /// The parameter path ranked first for the dominant mode (by
    /// `|Re(p d lambda/dp)|`), e.g. `ctrl.vff` or `devices.gfm.S`.
    TopParameter {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
        param: String,
    },
    /// The device with the largest participation in the dominant mode
    /// (network view only).
    LeadingDevice { device: String },
    /// The time-domain run through the state's step settles: it runs to
    /// its end and its dominant oscillation of P decays.
    Decays {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
    },
    /// The run stops early (loses synchronism, leaves bounds) or its
    /// dominant oscillation of P grows.
    Diverges {
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mode: Option<String>,
    },
}

impl Claim {
    /// The mode the claim names, if any.
    pub fn mode(&self) -> Option<&str> {
        match self {
            Claim::Stable { mode }
            | Claim::Unstable { mode }
            | Claim::Critical { mode, .. }
            | Claim::Frequency { mode, .. }
            | Claim::TopParameter { mode, .. }
            | Claim::Decays { mode }
            | Claim::Diverges { mode } => mode.as_deref(),
            Claim::LeadingDevice { .. } => None,
        }
    }

    /// The claim as the lesson states it, e.g. "GFL: unstable".
    pub fn statement(&self) -> String {
        let who = self.mode().map(|m| format!("{m}: ")).unwrap_or_default();
        let what = match self {
            Claim::Stable { .. } => "stable".to_string(),
            Claim::Unstable { .. } => "unstable".to_string(),
            Claim::Critical { within, .. } => format!("a stability boundary within [{}, {}]", within[0], within[1]),
            Claim::Frequency { within, .. } => {
                format!("the dominant mode within [{}, {}] Hz", within[0], within[1])
            }
            Claim::TopParameter { param, .. } => format!("{param} ranked first for the dominant mode"),
            Claim::LeadingDevice { device } => format!("{device} leads the dominant mode"),
            Claim::Decays { .. } => "the run decays".to_string(),
            Claim::Diverges { .. } => "the run diverges".to_string(),
        };
        format!("{who}{what}")
    }
}

/// A step's view state, decoded by the page's own codecs.
pub enum StepView {
    /// The four-mode view.
    Modes(Box<PageState>),
    /// The network view.
    Network(Box<NetView>),
}

impl StepView {
    /// Decodes `state` (a "link to this view" query); the error lists every
    /// parameter the page could not use.
    pub fn of(state: &str) -> Result<StepView, String> {
        let (is_net, st, net, errors) = page_from_query(state);
        if !errors.is_empty() {
            return Err(errors.join(" "));
        }
        Ok(if is_net { StepView::Network(Box::new(net)) } else { StepView::Modes(Box::new(st)) })
    }
}

impl Lesson {
    /// Reads a lesson file (`label` names it in errors until its `name` is
    /// read) and checks every step's state and claim for consistency. The
    /// claims themselves are checked by [`super::check`].
    pub fn from_json(label: &str, text: &str) -> Result<Lesson, LessonError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let lesson: Lesson = serde_path_to_error::deserialize(de).map_err(|e| {
            let name = serde_json::from_str::<serde_json::Value>(text)
                .ok()
                .and_then(|v| v.get("name").and_then(|n| n.as_str()).map(String::from))
                .unwrap_or_else(|| label.to_string());
            let (step, field) = split_path(&e.path().to_string());
            LessonError { lesson: name, step, field, problem: LessonProblem::Syntax { message: e.inner().to_string() } }
        })?;
        lesson.validate()?;
        Ok(lesson)
    }

    /// Every rule the types do not enforce.
    pub fn validate(&self) -> Result<(), LessonError> {
        let err = |step: Option<usize>, field: &str, problem| LessonError {
            lesson: self.name.clone(),
            step,
            field: field.into(),
            problem,
        };
        let good_name = !self.name.is_empty()
            && self.name.bytes().all(|b| b.is_ascii_lowercase() || b.is_ascii_digit() || b == b'-');
        if !good_name {
            return Err(err(None, "name", LessonProblem::BadName { name: self.name.clone() }));
        }
        for (field, text) in [("title", &self.title), ("audience", &self.audience)] {
            if text.trim().is_empty() {
                return Err(err(None, field, LessonProblem::Empty));
            }
        }
        if self.steps.is_empty() {
            return Err(err(None, "steps", LessonProblem::NoSteps));
        }
        for (i, s) in self.steps.iter().enumerate() {
            s.validate().map_err(|(field, problem)| err(Some(i + 1), field, problem))?;
        }
        Ok(())
    }
}

impl Step {
    /// The step's own rules: texts, its state, and its claim against that
    /// state. The error is the field and the problem.
    fn validate(&self) -> Result<(), (&'static str, LessonProblem)> {
        for (field, text) in
            [("title", Some(&self.title)), ("text", Some(&self.text)), ("question", self.question.as_ref())]
        {
            if text.is_some_and(|t| t.trim().is_empty()) {
                return Err((field, LessonProblem::Empty));
            }
        }
        if self.reveal.is_some() && self.question.is_none() {
            return Err(("reveal", LessonProblem::RevealWithoutQuestion));
        }
        if let Some(p) = &self.point {
            if !is_target(p) {
                return Err(("point", LessonProblem::UnknownTarget { id: p.clone() }));
            }
        }
        let view = StepView::of(&self.state).map_err(|why| ("state", LessonProblem::BadState { why }))?;
        let Some(claim) = &self.claim else { return Ok(()) };
        if let Claim::Critical { within, .. } | Claim::Frequency { within, .. } = claim {
            let [a, b] = *within;
            if !(a.is_finite() && b.is_finite() && a <= b) {
                return Err(("claim.within", LessonProblem::BadRange { from: a, to: b }));
            }
        }
        match (&view, claim.mode()) {
            (StepView::Modes(_), _) if matches!(claim, Claim::LeadingDevice { .. }) => {
                Err(("claim.kind", LessonProblem::NetworkOnly))
            }
            (StepView::Modes(_), None) => Err(("claim.mode", LessonProblem::ModeNeeded)),
            (StepView::Modes(st), Some(m)) => match Mode::from_name(m) {
                None => Err(("claim.mode", LessonProblem::UnknownMode { mode: m.into() })),
                Some(mode) if !st.shown_modes().iter().any(|s| s.2 == mode) => {
                    Err(("claim.mode", LessonProblem::ModeNotShown { mode: m.into() }))
                }
                Some(_) => Ok(()),
            },
            (StepView::Network(_), Some(_)) => Err(("claim.mode", LessonProblem::ModeOnNetwork)),
            (StepView::Network(v), None) => match claim {
                Claim::LeadingDevice { device } if !v.spec().devices.iter().any(|d| d.name == *device) => {
                    Err(("claim.device", LessonProblem::UnknownDevice { device: device.clone() }))
                }
                _ => Ok(()),
            },
        }
    }
}

/// The page's elements a step can point at (ids of www/index.html; a test
/// checks they are there), besides a control's row `row-ID` of the
/// catalogue.
pub const POINT_TARGETS: [&str; 22] = [
    "pole-map",
    "pole-info",
    "pf-chart",
    "pole-sens",
    "map-card",
    "stability-map",
    "readouts-body",
    "bode",
    "waveforms",
    "td-notes",
    "modes-list",
    "diagram",
    "net-pole-map",
    "net-pole-info",
    "net-pf",
    "net-pole-sens",
    "net-readouts",
    "net-bode",
    "net-waveforms",
    "net-td-notes",
    "locus-param",
    "row-net-value",
];

/// Whether `id` is a [`POINT_TARGETS`] element or a catalogue control's row.
pub fn is_target(id: &str) -> bool {
    use crate::page::catalogue::{CHOICES, NUMS};
    POINT_TARGETS.contains(&id)
        || id.strip_prefix("row-").is_some_and(|c| NUMS.iter().any(|n| n.id == c) || CHOICES.iter().any(|n| n.id == c))
}

/// `steps[2].claim.within` as step 3 and `claim.within`.
fn split_path(path: &str) -> (Option<usize>, String) {
    let Some(rest) = path.strip_prefix("steps[") else {
        return (None, if path == "." { String::new() } else { path.to_string() });
    };
    let Some((k, field)) = rest.split_once(']') else { return (None, path.to_string()) };
    let step = k.parse::<usize>().ok().map(|k| k + 1);
    (step, field.trim_start_matches('.').to_string())
}
