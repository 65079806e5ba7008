//! "Predict, then see": each lesson asks one question before its run, with
//! two to four choices; the student's choice is kept with the lesson's
//! progress, and the answer is revealed once the run has shown it
//! ([`super::reveal`]).

use serde::{Deserialize, Serialize};

/// Most choices a question has.
pub const MAX_CHOICES: usize = 4;

/// A lesson's question.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prediction {
    /// The question, asked before the run.
    pub question: &'static str,
    /// Two to [`MAX_CHOICES`] answers.
    pub choices: &'static [&'static str],
    /// The index of the right one.
    pub answer: usize,
    /// One sentence on why, shown with the answer.
    pub why: &'static str,
}

/// The student's answer to one lesson's question (stored across reloads).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Answer {
    /// The choice made, if any.
    pub chosen: Option<usize>,
    /// The run has shown the answer since the choice was made.
    pub revealed: bool,
}

/// A question as `lcl_status().lesson.prediction` reports it.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct PredictionView {
    /// The question.
    pub question: String,
    /// Its choices.
    pub choices: Vec<String>,
    /// The choice made (`null`: none yet).
    pub chosen: Option<usize>,
    /// True once the run has shown the answer.
    pub revealed: bool,
    /// The right choice, once revealed.
    pub answer: Option<usize>,
    /// Why, once revealed.
    pub why: Option<String>,
}

impl Prediction {
    /// The view of this question with `answer`; a stored choice out of range
    /// (a stale or edited entry) counts as none.
    pub fn view(&self, answer: Answer) -> PredictionView {
        let chosen = answer.chosen.filter(|&i| i < self.choices.len());
        let revealed = answer.revealed && chosen.is_some();
        PredictionView {
            question: self.question.to_owned(),
            choices: self.choices.iter().map(|c| (*c).to_owned()).collect(),
            chosen,
            revealed,
            answer: revealed.then_some(self.answer),
            why: revealed.then(|| self.why.to_owned()),
        }
    }

    /// Checks choice `i` for this question.
    pub fn check_choice(&self, i: usize) -> Result<usize, String> {
        if i < self.choices.len() {
            Ok(i)
        } else {
            Err(format!(
                "choice {i} does not exist: this question has choices 0 to {}",
                self.choices.len() - 1
            ))
        }
    }
}
