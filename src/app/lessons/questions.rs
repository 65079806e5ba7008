//! The question each lesson asks before its run ("predict, then see"),
//! with the right choice and one sentence on why. Every figure in them is
//! a claim checked by the simulation ([`super::claims`]).

use super::Prediction;

/// Lesson 1: a steeper slope, from x0.
pub const PASSIVE_WALKER: Prediction = Prediction {
    question: "Set the slope to 0.010 rad, two and a half times steeper, and start from x0. \
               The walker will:",
    choices: &[
        "take longer steps and keep walking",
        "fall within a few steps",
        "alternate a long and a short step",
    ],
    answer: 1,
    why: "From x0 on 0.010 rad its stance foot lifts off the ground within four steps: the \
          ground can push on the foot but not pull it. Started near its own cycle, it walks on \
          that slope too (lesson 3).",
};

/// Lesson 2: a push.
pub const LIMIT_CYCLE: Prediction = Prediction {
    question: "You push the walker forward, dθ/dt 5 % larger (size −0.05). Some steps later \
               it will:",
    choices: &[
        "keep the faster, longer step",
        "come back to the same step as before",
        "fall",
    ],
    answer: 1,
    why: "The limit cycle attracts the motions near it: the push's extra speed dies away, and \
          from the 10th step after the push on, the walker's heel strikes are back within \
          0.002 rad of the cycle's.",
};

/// Lesson 3: the error from one heel strike to the next.
pub const STABILITY: Prediction = Prediction {
    question: "The walker starts from x0, a little off the cycle. From one heel strike to the \
               next, its error in θ will:",
    choices: &[
        "shrink at every step",
        "grow in some steps, but shrink on average",
        "grow until the walker falls",
    ],
    answer: 1,
    why: "The eigenvalues 0.222 ± 0.583i turn the error as they shrink it, so θ's error can \
          grow for a step (from 1.3e-4 to 1.5e-4 rad in the first step from x0), while on \
          average the whole error shrinks by about 0.62 per step.",
};

/// Lesson 4: a yellow cell.
pub const BASIN: Prediction = Prediction {
    question: "A yellow cell's start did not converge within 10 steps. Started there, the \
               walker will:",
    choices: &[
        "fall a few steps later",
        "reach the cycle a few steps later",
        "walk on without ever settling",
    ],
    answer: 1,
    why: "Yellow only means \"not yet within 0.001 rad and 0.01 rad/s of the cycle after 10 \
          steps\": all 11 yellow starts of this scan reach the cycle within 20 steps.",
};

/// Lesson 5: the passive walker on flat ground.
pub const CONTROLLER: Prediction = Prediction {
    question: "Before you fit anything: on flat ground the passive walker will:",
    choices: &[
        "keep walking with the same steps",
        "take ever smaller steps, without falling",
        "fall within a few steps",
    ],
    answer: 1,
    why: "Each heel strike takes kinetic energy and nothing gives it back, so each step is \
          smaller than the last; smaller steps lose less at impact (0.0028 J in the first \
          step, 2.3e-7 J in the 200th), and in 2000 steps it does not fall.",
};

/// Lesson 6: the potential field's work over many steps.
pub const POTENTIAL_FIELD: Prediction = Prediction {
    question: "Over 30 steps on flat ground the potential field does work W. Compared with \
               max ψ − min ψ, W will be:",
    choices: &[
        "at most max ψ − min ψ",
        "about equal to max ψ − min ψ",
        "many times max ψ − min ψ",
    ],
    answer: 2,
    why: "Every step starts again near the same place in ψ, so the field pays again in each \
          step, about the impact loss: 0.367 J over 30 steps, against max ψ − min ψ = 0.0224 J.",
};

/// Lesson 7: the first iterations of learning.
pub const LEARNING: Prediction = Prediction {
    question: "Learning starts from the fitted controller, at σ² = 1e-8. After three \
               iterations, the noise-free return will be:",
    choices: &["lower than the first guess's", "about the same", "higher"],
    answer: 2,
    why: "At σ² = 1e-8 every trial earns a reward, and each update moves the weights towards \
          the 10 best of 100 trials: with the page's seed the potential field's return rises \
          from 4.60 to 5.16 in three iterations, and the unconstrained form's rises too.",
};
