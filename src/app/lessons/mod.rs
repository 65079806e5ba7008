//! The page's landing experience: a track of short lessons ([`LESSONS`]),
//! each with a scenario, the pictures that matter, a few controls, one
//! question to answer before the run ([`Prediction`]), a task the page
//! checks itself ([`progress`]) and a note for teachers ([`TeacherNote`]);
//! and the "Lab" mode with the full dashboard. Every checkable statement of
//! the texts is held as data beside them ([`claims`]), with the statements
//! they replaced ([`refuted`]). Lessons are indexed from 0 everywhere
//! (lesson 1 is index 0).

mod claim_property;
mod claim_quantity;
pub mod claims;
mod claims_control;
mod claims_walking;
pub mod convergence;
pub mod cues;
mod lesson_state;
mod plot;
mod prediction;
pub mod progress;
mod questions;
pub mod refuted;
mod reveal;
pub mod step_work;
mod teacher_notes;
mod track;

pub use lesson_state::LessonState;
pub use plot::{LAB_PLOTS, Plot};
pub use prediction::{Answer, MAX_CHOICES, Prediction, PredictionView};
pub use progress::TaskProgress;
pub use teacher_notes::{THE_MODEL, TeacherNote};
pub use track::LESSONS;

use crate::control::PolicyForm;
use crate::model::Case;

/// The number of lessons.
pub const LESSON_COUNT: usize = LESSONS.len();

/// Which screen the page shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Mode {
    /// The lesson track (a fresh page opens here).
    #[default]
    Lessons,
    /// The full dashboard.
    Lab,
}

impl Mode {
    /// "lessons" or "lab".
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Lessons => "lessons",
            Self::Lab => "lab",
        }
    }

    /// Parses "lessons" or "lab".
    pub fn parse(s: &str) -> Result<Self, String> {
        match s {
            "lessons" => Ok(Self::Lessons),
            "lab" => Ok(Self::Lab),
            other => Err(format!(
                "mode {:?}: expected lessons or lab",
                crate::app::state::settings::short(other)
            )),
        }
    }
}

/// A control a lesson offers.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Control {
    /// The slope slider.
    Slope,
    /// Playback speed (in the playback bar where it has room, else with the lesson).
    Speed,
    /// The push button and its magnitude.
    Push,
    /// "Scan the basin".
    ScanBasin,
    /// The fit button.
    Fit,
    /// The choice of form (PF or unconstrained).
    Form,
    /// Learn / pause.
    Learn,
    /// The σ² slider.
    Variance,
}

/// What the walker starts with when a lesson opens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Start {
    /// The passive walker (the lesson's policy, if any, is dropped).
    Passive,
    /// Keep the walker's policy if it was made for this case.
    Keep,
}

/// What a lesson sets up when it opens. Whatever an earlier lesson left (a
/// fallen walker, a start state clicked in the basin map, a policy, a
/// learning run), the walker starts from x0 on the lesson's model.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scenario {
    /// The model.
    pub case: Case,
    /// The controller.
    pub start: Start,
    /// The form of the next fit, if the lesson's text assumes one.
    pub form: Option<PolicyForm>,
    /// Mark θ and φ on the walker.
    pub mark_angles: bool,
    /// Draw the slope steeper than it is.
    pub exaggerate_slope: bool,
}

/// One lesson.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Lesson {
    /// A stable name (`lcl_status().lesson.id`).
    pub id: &'static str,
    /// The title.
    pub title: &'static str,
    /// What it cites.
    pub section: &'static str,
    /// Two to five short paragraphs.
    pub paragraphs: &'static [&'static str],
    /// At most one equation.
    pub equation: Option<&'static str>,
    /// The question asked before the run.
    pub prediction: &'static Prediction,
    /// The "try this" task.
    pub task: &'static str,
    /// The pictures that matter, most important first.
    pub plots: &'static [Plot],
    /// The controls it offers.
    pub controls: &'static [Control],
    /// What it sets up.
    pub scenario: Scenario,
    /// What a teacher should know (shown behind "for teachers").
    pub teacher: &'static TeacherNote,
}

impl Lesson {
    /// Every text of the lesson a student or teacher reads: title,
    /// paragraphs, equation, task, the question with its choices and why,
    /// and the teacher's note with [`THE_MODEL`] (its misconceptions come
    /// from [`refuted`]).
    pub fn texts(&self) -> Vec<&'static str> {
        let mut out = vec![self.title];
        out.extend(self.paragraphs.iter().copied());
        out.extend(self.equation);
        out.push(self.task);
        let p = self.prediction;
        out.push(p.question);
        out.extend(p.choices.iter().copied());
        out.push(p.why);
        let t = self.teacher;
        out.push(THE_MODEL);
        out.push(t.leaves_out);
        out.extend(t.exact.iter().copied());
        out.extend(t.approximate.iter().copied());
        out
    }
}

/// Every claim of the lessons (and of the tooltips and notes they own).
pub fn all_claims() -> impl Iterator<Item = &'static claims::Claim> {
    claims_walking::WALKING_CLAIMS
        .iter()
        .chain(claims_control::CONTROL_CLAIMS)
}

/// The label of the Next button on lesson `index`: on the last lesson it
/// opens the Lab ([`crate::app::state::Action::LessonNext`] does so there).
pub fn next_label(index: usize) -> &'static str {
    if index + 1 < LESSON_COUNT {
        "Next ▶"
    } else {
        "Open the Lab ▶"
    }
}
