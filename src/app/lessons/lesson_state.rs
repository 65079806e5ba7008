//! Where the student is: the mode, the open lesson, the tasks done and the
//! answers given (all kept across reloads), and the open lesson's task in
//! progress (not kept).

use super::prediction::{Answer, PredictionView};
use super::{LESSON_COUNT, LESSONS, Lesson, Mode, TaskProgress};

/// Where the student is: the mode, the lesson, which tasks are done, the answers.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct LessonState {
    /// Lessons or lab.
    pub mode: Mode,
    /// The open lesson.
    pub index: usize,
    /// Tasks done, by lesson index.
    pub done: Vec<bool>,
    /// The answers to the lessons' questions, by lesson index (absent in
    /// older stored progress).
    #[serde(default)]
    pub answers: Vec<Answer>,
    /// The open lesson's task in progress (not stored).
    #[serde(skip)]
    pub progress: TaskProgress,
}

impl LessonState {
    /// The open lesson.
    pub fn lesson(&self) -> &'static Lesson {
        &LESSONS[self.open()]
    }

    fn open(&self) -> usize {
        self.index.min(LESSON_COUNT - 1)
    }

    /// Whether lesson `i`'s task is done.
    pub fn is_done(&self, i: usize) -> bool {
        self.done.get(i).copied().unwrap_or(false)
    }

    /// Marks the open lesson's task done.
    pub fn mark_done(&mut self) {
        self.done.resize(LESSON_COUNT, false);
        let i = self.open();
        self.done[i] = true;
    }

    /// The answer to lesson `i`'s question so far.
    pub fn answer(&self, i: usize) -> Answer {
        self.answers.get(i).copied().unwrap_or_default()
    }

    fn answer_mut(&mut self) -> &mut Answer {
        self.answers.resize(LESSON_COUNT, Answer::default());
        let i = self.open();
        &mut self.answers[i]
    }

    /// Answers the open lesson's question with choice `i`: refused out of
    /// range, and once the run has shown the answer.
    pub fn choose(&mut self, i: usize) -> Result<(), String> {
        let i = self.lesson().prediction.check_choice(i)?;
        let answer = self.answer_mut();
        if answer.revealed {
            return Err("the run has already shown the answer to this question".to_owned());
        }
        answer.chosen = Some(i);
        Ok(())
    }

    /// The run has shown the open lesson's answer: revealed once a choice was made.
    pub fn reveal(&mut self) {
        let answer = self.answer_mut();
        if answer.chosen.is_some() {
            answer.revealed = true;
        }
    }

    /// The open lesson's question as the status reports it.
    pub fn prediction(&self) -> PredictionView {
        self.lesson().prediction.view(self.answer(self.open()))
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
