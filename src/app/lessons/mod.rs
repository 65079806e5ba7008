//! The page's landing experience: a track of short lessons ([`LESSONS`]),
//! each with a scenario, the pictures that matter, a few controls and a task
//! the page checks itself ([`progress`]); and the "Lab" mode with the full
//! dashboard. Lessons are indexed from 0 everywhere (lesson 1 is index 0).

pub mod progress;
mod track;

pub use progress::TaskProgress;
pub use track::LESSONS;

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

/// A picture a lesson (or the lab) shows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Plot {
    /// The phase portrait (θ, θ̇) with its heel-strike jumps.
    Portrait,
    /// θ at one heel strike against the next, with the slope-one line.
    ReturnMap,
    /// The bifurcation diagram over the slope.
    Bifurcation,
    /// The basin of attraction (Fig. 2); clicking starts the walker there.
    Basin,
    /// The (θ, φ) plane with the policy's τ(q) arrows and ψ contours.
    Field,
    /// V, T and E over the current stride.
    Energy,
    /// τ_θ and τ_φ over the current stride.
    Torque,
    /// The learning curve.
    Learning,
}

impl Plot {
    /// The name in `lcl_status().layout`.
    pub fn layout_name(self) -> &'static str {
        match self {
            Self::Portrait => "portrait_plot",
            Self::ReturnMap => "return_map_plot",
            Self::Bifurcation => "bifurcation_plot",
            Self::Basin => "basin_plot",
            Self::Field => "phase_plot",
            Self::Energy => "energy_plot",
            Self::Torque => "torque_plot",
            Self::Learning => "learning_plot",
        }
    }

    /// Whether it draws the period-one cycle or the attractor (kept up to date while shown).
    pub fn needs_cycle(self) -> bool {
        matches!(self, Self::Portrait | Self::ReturnMap)
    }

    /// A short tab label.
    pub fn label(self) -> &'static str {
        match self {
            Self::Portrait => "phase portrait",
            Self::ReturnMap => "return map",
            Self::Bifurcation => "bifurcation",
            Self::Basin => "basin",
            Self::Field => "τ(q) field",
            Self::Energy => "energy",
            Self::Torque => "torques",
            Self::Learning => "learning",
        }
    }
}

/// The pictures of the lab, in order.
pub const LAB_PLOTS: [Plot; 6] = [
    Plot::Field,
    Plot::Energy,
    Plot::Torque,
    Plot::Learning,
    Plot::Portrait,
    Plot::ReturnMap,
];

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

/// What a lesson sets up when it opens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Scenario {
    /// The model.
    pub case: Case,
    /// The controller.
    pub start: Start,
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
    /// The "try this" task.
    pub task: &'static str,
    /// The pictures that matter, most important first.
    pub plots: &'static [Plot],
    /// The controls it offers.
    pub controls: &'static [Control],
    /// What it sets up.
    pub scenario: Scenario,
}

/// Where the student is: the mode, the lesson, and which tasks are done.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LessonState {
    /// Lessons or lab.
    pub mode: Mode,
    /// The open lesson.
    pub index: usize,
    /// Tasks done, by lesson index.
    pub done: Vec<bool>,
    /// The open lesson's task in progress (not stored).
    #[serde(skip)]
    pub progress: TaskProgress,
}

impl LessonState {
    /// The open lesson.
    pub fn lesson(&self) -> &'static Lesson {
        &LESSONS[self.index.min(LESSON_COUNT - 1)]
    }

    /// Whether lesson `i`'s task is done.
    pub fn is_done(&self, i: usize) -> bool {
        self.done.get(i).copied().unwrap_or(false)
    }

    /// Marks the open lesson's task done.
    pub fn mark_done(&mut self) {
        self.done.resize(LESSON_COUNT, false);
        self.done[self.index.min(LESSON_COUNT - 1)] = true;
    }

    /// Checks a lesson index from outside (`?lesson=i`, a command): refused, not clamped.
    pub fn check_index(i: usize) -> Result<usize, String> {
        if i < LESSON_COUNT {
            Ok(i)
        } else {
            Err(format!(
                "lesson {i} does not exist: lessons are numbered 0 to {}",
                LESSON_COUNT - 1
            ))
        }
    }
}
