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
use crate::page::network::url::{base64url_decode, base64url_encode};
use crate::page::url::query_pairs;

/// The query key of a lesson link's step, `lesson-step=K` (1-based). It is
/// not `step`, which is the network view's time-domain step (`step=to:X`,
/// `step=trip:L`); old lesson links' `step=K` (a bare number) still open
/// their step.
pub const STEP_KEY: &str = "lesson-step";

/// The query key of a lesson carried in the link itself (an imported
/// lesson shared as a link): its file, compact JSON in base64url.
pub const FILE_KEY: &str = "lesson-file";

/// The longest link query a shared lesson may make, characters: beyond it
/// mail and chat programs cut links, so sharing refuses and says so.
pub const LINK_MAX: usize = 8000;

/// Which lesson and step a page link asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct LessonLink {
    pub name: String,
    /// 1-based; 1 when the link gives none.
    pub step: usize,
    /// Presenter mode (`present=1`).
    pub present: bool,
    /// The lesson itself, when the link carries it ([`FILE_KEY`]).
    pub file: Option<Lesson>,
}

/// Whether a `step` value is the network view's time-domain step
/// (`to:X`, `trip:L`) rather than an old lesson link's step number.
fn is_run_step(s: &str) -> bool {
    s.contains(':')
}

impl LessonLink {
    /// Reads `lesson=NAME[&lesson-step=K][&present=1][&lesson-file=F]`
    /// (and old links' `step=K`); `None` when the query names no lesson
    /// (the page's ordinary view link). A bad step or a lesson file that
    /// cannot be read is a sentence naming it. Never panics.
    pub fn from_query(query: &str) -> Option<Result<LessonLink, String>> {
        let pairs = query_pairs(query);
        let get = |k: &str| pairs.iter().find(|(a, _)| a == k).map(|(_, b)| b.clone());
        let file = match get(FILE_KEY) {
            None => None,
            Some(b) => match read_file_param(&b) {
                Ok(l) => Some(l),
                Err(e) => return Some(Err(e)),
            },
        };
        let name = match (get("lesson"), &file) {
            (Some(n), _) => n,
            (None, Some(l)) => l.name.clone(),
            (None, None) => return None,
        };
        let asked = get(STEP_KEY)
            .map(|s| (STEP_KEY, s))
            .or_else(|| get("step").filter(|s| !is_run_step(s)).map(|s| ("step", s)));
        let step = match asked {
            None => 1,
            Some((key, s)) => match s.trim().parse::<usize>() {
                Ok(k) if k >= 1 => k,
                _ => {
                    return Some(Err(format!(
                        "URL parameter {key}: \u{201c}{s}\u{201d} is not a step number (1, 2, ...)."
                    )))
                }
            },
        };
        let present = get("present").is_some_and(|p| p == "1" || p == "true");
        Some(Ok(LessonLink { name, step, present, file }))
    }

    /// The link's query (without `?`): the lesson's name and step, and the
    /// lesson file when the link carries it.
    pub fn to_query(&self) -> String {
        let mut q = format!("lesson={}&{STEP_KEY}={}", crate::page::network::url::pct_encode(&self.name), self.step);
        if self.present {
            q.push_str("&present=1");
        }
        if let Some(l) = &self.file {
            let json = serde_json::to_string(l).unwrap_or_default();
            q.push_str(&format!("&{FILE_KEY}={}", base64url_encode(json.as_bytes())));
        }
        q
    }
}

/// The lesson of a [`FILE_KEY`] value, read and checked as a file is.
fn read_file_param(b64: &str) -> Result<Lesson, String> {
    let text = base64url_decode(b64).and_then(|v| String::from_utf8(v).ok()).ok_or_else(|| {
        format!("URL parameter {FILE_KEY}: the lesson in the link is damaged (not base64url text); ask for the link again, or for the lesson file.")
    })?;
    Lesson::from_json("the link's lesson", &text).map_err(|e| format!("The lesson in the link cannot be used: {e}."))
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

/// The lesson menu's value that opens the file chooser (no lesson name
/// has a colon).
pub const IMPORT_OPTION: &str = ":import";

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
    /// How many of `lessons` are built in (the rest were imported or came
    /// with the link, and their links carry them).
    pub builtins: usize,
    /// Whether the view still shows the step's state (a slider moved
    /// afterwards leaves it; "back to the lesson" restores it).
    pub on_state: bool,
}

impl Player {
    /// The player on `lessons` at `link` (the step clamped to the lesson's
    /// last); the error is a sentence naming the lessons there are.
    pub fn open(mut lessons: Vec<Lesson>, link: &LessonLink) -> Result<Player, String> {
        let builtins = lessons.len();
        if let Some(l) = &link.file {
            if lessons.iter().any(|o| o.name == l.name) {
                return Err(format!(
                    "The link's lesson is called \u{201c}{}\u{201d}, as a built-in lesson is; rename it in its file.",
                    l.name
                ));
            }
            lessons.push(l.clone());
        }
        let Some(k) = lessons.iter().position(|l| l.name == link.name) else {
            let names: Vec<&str> = lessons.iter().map(|l| l.name.as_str()).collect();
            return Err(format!(
                "There is no lesson \u{201c}{}\u{201d}; the page has {}.",
                link.name,
                names.join(", ")
            ));
        };
        let step = link.step.clamp(1, lessons[k].steps.len().max(1)) - 1;
        Ok(Player { lessons, lesson: k, step, present: link.present, builtins, on_state: true })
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
        LessonLink {
            name: self.current().name.clone(),
            step: self.step + 1,
            present: self.present,
            file: (self.lesson >= self.builtins).then(|| self.current().clone()),
        }
    }

    /// The query of a link that opens this lesson at this step anywhere
    /// (an imported lesson travels in it), or the sentence why not: a
    /// lesson too long for a link is shared as its file.
    pub fn share_query(&self) -> Result<String, String> {
        let q = self.link().to_query();
        if q.len() > LINK_MAX {
            return Err(format!(
                "This lesson makes a link of {} characters, more than the {LINK_MAX} a link can safely carry; share its file instead.",
                q.len()
            ));
        }
        Ok(q)
    }

    /// The lesson menu's options: a prompt, every lesson (imported ones
    /// too), and the entry that imports a file ([`IMPORT_OPTION`]).
    pub fn menu_html(lessons: &[Lesson]) -> String {
        let mut h = String::from("<option value=\"\">a lesson\u{2026}</option>");
        for l in lessons {
            h.push_str(&format!("<option value=\"{}\">{}</option>", esc(&l.name), esc(&l.title)));
        }
        h.push_str(&format!("<option value=\"{IMPORT_OPTION}\">Import a lesson file\u{2026}</option>"));
        h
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
