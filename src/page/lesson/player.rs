//! The lesson player's decisions, without the browser: which lesson and
//! step a link opens (`?lesson=NAME&step=K&present=1`), moving between
//! steps (buttons, arrow keys, PageUp/PageDown of presentation clickers),
//! the view state a step applies, the link that keeps the step, importing
//! a lesson file, and the panel's `data-*` attributes and HTML. The web
//! layer only puts these into the DOM.

use super::check::ClaimCheck;
use super::error::{LessonError, LessonProblem};
use super::format::Lesson;
use crate::page::html::esc;
use crate::page::url::query_pairs;

/// Which lesson and step a page link asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonLink {
    pub name: String,
    /// 1-based; 1 when the link gives none.
    pub step: usize,
    /// Presenter mode (`present=1`).
    pub present: bool,
}

impl LessonLink {
    /// Reads `lesson=NAME[&step=K][&present=1]`; `None` when the query
    /// names no lesson (the page's ordinary view link). A bad `step` is a
    /// sentence naming it. Never panics.
    pub fn from_query(query: &str) -> Option<Result<LessonLink, String>> {
        let pairs = query_pairs(query);
        let get = |k: &str| pairs.iter().find(|(a, _)| a == k).map(|(_, b)| b.clone());
        let name = get("lesson")?;
        let step = match get("step") {
            None => 1,
            Some(s) => match s.trim().parse::<usize>() {
                Ok(k) if k >= 1 => k,
                _ => {
                    return Some(Err(format!(
                        "URL parameter step: \u{201c}{s}\u{201d} is not a step number (1, 2, ...)."
                    )))
                }
            },
        };
        let present = get("present").is_some_and(|p| p == "1" || p == "true");
        Some(Ok(LessonLink { name, step, present }))
    }

    /// The link's query (without `?`).
    pub fn to_query(&self) -> String {
        let mut q = format!("lesson={}&step={}", crate::page::network::url::pct_encode(&self.name), self.step);
        if self.present {
            q.push_str("&present=1");
        }
        q
    }
}

/// A key the player answers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Move {
    Next,
    Prev,
}

impl Move {
    /// `KeyboardEvent.key` to a move: ArrowRight and PageDown go on,
    /// ArrowLeft and PageUp back (presentation clickers send PageUp/PageDown).
    pub fn from_key(key: &str) -> Option<Move> {
        match key {
            "ArrowRight" | "PageDown" => Some(Move::Next),
            "ArrowLeft" | "PageUp" => Some(Move::Prev),
            _ => None,
        }
    }
}

/// The lessons on offer and where the class is.
#[derive(Clone, Debug, PartialEq)]
pub struct Player {
    /// Built-in lessons first, then imported ones.
    pub lessons: Vec<Lesson>,
    /// Index into `lessons`.
    pub lesson: usize,
    /// 0-based step.
    pub step: usize,
    pub present: bool,
    /// Whether the view still shows the step's state (a slider moved
    /// afterwards leaves it; "back to the lesson" restores it).
    pub on_state: bool,
}

impl Player {
    /// The player on `lessons` at `link` (the step clamped to the lesson's
    /// last); the error is a sentence naming the lessons there are.
    pub fn open(lessons: Vec<Lesson>, link: &LessonLink) -> Result<Player, String> {
        let Some(k) = lessons.iter().position(|l| l.name == link.name) else {
            let names: Vec<&str> = lessons.iter().map(|l| l.name.as_str()).collect();
            return Err(format!(
                "There is no lesson \u{201c}{}\u{201d}; the page has {}.",
                link.name,
                names.join(", ")
            ));
        };
        let step = link.step.clamp(1, lessons[k].steps.len().max(1)) - 1;
        Ok(Player { lessons, lesson: k, step, present: link.present, on_state: true })
    }

    /// The current lesson.
    pub fn current(&self) -> &Lesson {
        &self.lessons[self.lesson]
    }

    /// The view state of the current step (a "link to this view" query).
    pub fn state_query(&self) -> &str {
        &self.current().steps[self.step].state
    }

    /// Moves one step; `false` at either end (nothing changes).
    pub fn go(&mut self, m: Move) -> bool {
        let n = self.current().steps.len();
        let to = match m {
            Move::Next if self.step + 1 < n => self.step + 1,
            Move::Prev if self.step > 0 => self.step - 1,
            _ => return false,
        };
        self.step = to;
        self.on_state = true;
        true
    }

    /// Opens another lesson (the menu) at its first step.
    pub fn choose(&mut self, name: &str) -> bool {
        match self.lessons.iter().position(|l| l.name == name) {
            Some(k) => {
                self.lesson = k;
                self.step = 0;
                self.on_state = true;
                true
            }
            None => false,
        }
    }

    /// The link that opens this lesson at this step.
    pub fn link(&self) -> LessonLink {
        LessonLink { name: self.current().name.clone(), step: self.step + 1, present: self.present }
    }

    /// Adds a lesson file a user loads and opens it; a name already taken
    /// is an error naming it.
    pub fn import(&mut self, label: &str, text: &str) -> Result<(), LessonError> {
        let l = Lesson::from_json(label, text)?;
        if self.lessons.iter().any(|o| o.name == l.name) {
            return Err(LessonError {
                lesson: l.name.clone(),
                step: None,
                field: "name".into(),
                problem: LessonProblem::Duplicate { name: l.name },
            });
        }
        self.lessons.push(l);
        self.lesson = self.lessons.len() - 1;
        self.step = 0;
        self.on_state = true;
        Ok(())
    }

    /// The `#lesson` panel's attributes: `data-lesson`, `data-step`
    /// (1-based), `data-steps`, `data-claim` (`holds`, `fails`, `none`:
    /// no claim, or its check not in yet).
    pub fn panel_attrs(&self, check: Option<&ClaimCheck>) -> Vec<(&'static str, String)> {
        let claim = match check {
            Some(c) if c.holds => "holds",
            Some(_) => "fails",
            None => "none",
        };
        vec![
            ("data-lesson", self.current().name.clone()),
            ("data-step", (self.step + 1).to_string()),
            ("data-steps", self.current().steps.len().to_string()),
            ("data-claim", claim.to_string()),
            ("data-present", if self.present { "1" } else { "0" }.to_string()),
        ]
    }

    /// The panel's inner HTML: lesson title, step heading, text, the
    /// question with its reveal, the claim's check, and "back to the
    /// lesson" when the view has left the step's state.
    pub fn panel_html(&self, check: Option<&ClaimCheck>) -> String {
        let l = self.current();
        let s = &l.steps[self.step];
        let mut h = format!(
            "<p class=\"lesson-title\">{}</p><h3 id=\"lesson-step-title\">{} / {}: {}</h3><p id=\"lesson-text\">{}</p>",
            esc(&l.title),
            self.step + 1,
            l.steps.len(),
            esc(&s.title),
            esc(&s.text)
        );
        if let Some(q) = &s.question {
            h.push_str(&format!("<p class=\"lesson-question\">{}</p>", esc(q)));
            if let Some(r) = &s.reveal {
                h.push_str(&format!(
                    "<details id=\"lesson-reveal\"><summary>Reveal</summary><p>{}</p></details>",
                    esc(r)
                ));
            }
        }
        match check {
            Some(c) if c.holds => h.push_str(&format!(
                "<p id=\"lesson-check\" class=\"holds\">The tool confirms: {}.</p>",
                esc(&c.computed)
            )),
            Some(c) => h.push_str(&format!(
                "<p id=\"lesson-check\" class=\"fails\">The lesson says {}, but the tool computes: {}.</p>",
                esc(&c.claim),
                esc(&c.computed)
            )),
            None if s.claim.is_some() => h.push_str("<p id=\"lesson-check\">Checking\u{2026}</p>"),
            None => {}
        }
        if !self.on_state {
            h.push_str("<button type=\"button\" id=\"lesson-back\">Back to the lesson</button>");
        }
        h
    }
}
