//! What the polite live region says: the events a student who cannot see
//! the canvas must hear (a fall and why, a task done, a prediction's answer,
//! a learning run's return every few iterations), found by comparing what
//! the lab shows from one frame to the next.

use crate::app::lab::Lab;
use crate::app::lessons::{LESSONS, Mode};
use crate::app::walker::fall_words;

/// A learning run's return is said every this many iterations (and at its end).
pub const ITERATIONS_PER_NOTE: usize = 5;

/// What the last frame showed, of the events that are announced.
#[derive(Debug, Default, PartialEq)]
pub struct Watch {
    fallen: Option<&'static str>,
    done: Vec<bool>,
    revealed: (usize, bool),
    iteration: (usize, usize),
}

impl Watch {
    /// What `lab` shows now.
    pub fn of(lab: &Lab) -> Self {
        let lessons = &lab.lessons;
        let iteration = lab
            .state
            .learning
            .job
            .as_ref()
            .map_or((0, 0), |job| job.iteration());
        Self {
            fallen: lab.state.walker.fallen(),
            done: (0..LESSONS.len()).map(|i| lessons.is_done(i)).collect(),
            revealed: (lessons.index, lessons.prediction().revealed),
            iteration,
        }
    }

    /// The sentences for what changed from `self` to `lab`; `self` becomes `lab`'s.
    pub fn changes(&mut self, lab: &Lab) -> Vec<String> {
        let now = Self::of(lab);
        let mut said = Vec::new();
        if now.fallen.is_some() && self.fallen.is_none() {
            let why = now.fallen.map(fall_words).unwrap_or_default();
            said.push(format!("The walker {why}."));
        }
        let in_lessons = lab.lessons.mode == Mode::Lessons;
        for (i, (&was, &is)) in self.done.iter().zip(&now.done).enumerate() {
            if is && !was && in_lessons {
                said.push(format!("Lesson {}: task done.", i + 1));
            }
        }
        if now.revealed.1 && now.revealed != self.revealed && in_lessons {
            let view = lab.lessons.prediction();
            if let (Some(answer), Some(why)) = (view.answer, view.why) {
                let right = if view.chosen == Some(answer) {
                    "your prediction was right"
                } else {
                    "your prediction was not"
                };
                said.push(format!("Answer: {} ({right}). {why}", view.choices[answer]));
            }
        }
        if let Some(s) = learning_note(lab, self.iteration, now.iteration) {
            said.push(s);
        }
        *self = now;
        said
    }
}

/// A learning run's return, when its iteration count reached a multiple of
/// [`ITERATIONS_PER_NOTE`] or the run's end.
fn learning_note(lab: &Lab, was: (usize, usize), now: (usize, usize)) -> Option<String> {
    let (i, n) = now;
    let job = lab.state.learning.job.as_ref()?;
    let passed = i > was.0 && (i / ITERATIONS_PER_NOTE > was.0 / ITERATIONS_PER_NOTE || i == n);
    if !passed || i == 0 {
        return None;
    }
    let (ret, best) = job.returns();
    Some(format!(
        "Learning: iteration {i} of {n}, return {ret:.2} (best {best:.2})."
    ))
}
