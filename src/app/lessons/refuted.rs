//! Statements the page once taught that the simulation refutes (issue 26's
//! table), kept as data with the reason, so that none of them comes back:
//! `tests/lesson_claims.rs` checks that no lesson text, question, teacher's
//! note, tooltip or doc the lessons own contains a statement's words or its
//! telltale phrases. Each lesson's teacher's note lists its own as the
//! common misconceptions ([`misconceptions`]).

/// A refuted statement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Refuted {
    /// Where it was taught: the lessons' ids (and "tooltip" for the plots' texts).
    pub lessons: &'static [&'static str],
    /// What the page said.
    pub said: &'static str,
    /// Phrases that only a wrong version of it would use.
    pub telltales: &'static [&'static str],
    /// What is true, as measured.
    pub truth: &'static str,
}

/// The refuted statements.
pub const REFUTED: &[Refuted] = &[
    Refuted {
        lessons: &["potential-field", "tooltip"],
        said: "the energy it can ever put in is at most max ψ − min ψ",
        telltales: &[
            "ever put in",
            "can ever do",
            "along any path",
            "⇒ ∮ τ · dq = 0",
            "⇒ ∮ τ·dq = 0",
            "so it bounds the walker's energy",
            "unlike the potential field",
            "the most work ψ can do, max ψ − min ψ",
            "keeps e within bounds",
        ],
        truth: "Over a walk the potential field's work is not bounded by max ψ − min ψ: the leg \
                swap at heel strike starts each step again from the same place in ψ, so the path \
                in q never closes. What holds is a bound per stance phase, E ≤ E(step start) + \
                ψ(q₀) − min ψ; over 30 steps the slope-modified PF does 0.367 J of work against \
                max ψ − min ψ = 0.0224 J.",
    },
    Refuted {
        lessons: &["controller"],
        said: "the passive walker slows down and falls",
        telltales: &["slows down and falls", "falls on flat ground"],
        truth: "On flat ground the passive walker runs down without falling: from x0 it walks \
                2000 steps while its steps shrink.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "the impact loss is paid for by the slope",
        telltales: &["paid for by the slope", "gives the same amount back"],
        truth: "E − E₀ is level through a step on any slope: energy is conserved in stance. The \
                walker loses potential energy going down, and that pays for the kinetic energy \
                lost at impact; E measured from the new, lower stance foot starts every step at \
                the same value only on the limit cycle.",
    },
    Refuted {
        lessons: &["stability", "tooltip"],
        said: "the walker's strides climb to it as a staircase",
        telltales: &[
            "as a staircase",
            "climb to it",
            "where the map meets the slope-one line",
            "staircase (cobweb)",
            "the staircase follows",
            "staircase towards",
        ],
        truth: "The stride map is 3-D, with complex eigenvalues 0.222 ± 0.583i at γ = 0.004: θ_k \
                does not fix θ_k+1, and from x0 θ overshoots its fixed point.",
    },
    Refuted {
        lessons: &["stability"],
        said: "small errors shrink each step",
        telltales: &["shrink each step", "shrinks each step", "shrink every step"],
        truth: "Errors shrink on average, by about |λ|max = 0.62 per step, not at every step: \
                the first step from x0 grows θ's error from 1.3e-4 to 1.5e-4 rad.",
    },
    Refuted {
        lessons: &["basin"],
        said: "yellow ones keep walking without settling",
        telltales: &["without settling"],
        truth: "Yellow means only \"not converged within 10 steps\": all 11 yellow starts reach \
                the cycle within 20 steps. Green is a subset of the basin, seen on a 2-D slice of \
                the 4-D state space.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "too much slope and the steps grow wild",
        telltales: &["grow wild"],
        truth: "From x0 the walker falls within five steps on any slope steeper than 0.0080 rad \
                (its stance foot lifts off); the period-doubling cascade shows only from near the \
                cycle.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "the steps shrink until the walker stands still",
        telltales: &["stands still"],
        truth: "On flat ground the walker keeps taking ever smaller steps: it runs down towards \
                standing but does not stop.",
    },
    Refuted {
        lessons: &["potential-field"],
        said: "compare their energy bound (energy_max in a step)",
        telltales: &["compare their energy bound"],
        truth: "In the slope-modified case both forms fit nearly the same conservative torque, so \
                their highest energies in a step are equal to 0.001 J: the comparison shows \
                nothing.",
    },
];

/// The refuted statements a lesson once taught: its teacher's note's misconceptions.
pub fn misconceptions(lesson_id: &str) -> impl Iterator<Item = &'static Refuted> + '_ {
    REFUTED
        .iter()
        .filter(move |r| r.lessons.contains(&lesson_id))
}

/// `text` with line breaks, continuation escapes and comment markers
/// turned into single spaces, in lower case: the form the check compares.
pub fn normalized(text: &str) -> String {
    let joined = text
        .replace("\\\n", " ")
        .replace("///", " ")
        .replace("//!", " ")
        .replace("//", " ")
        .replace("\\\"", "\"");
    joined
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
        .to_lowercase()
}

/// The refuted statement `text` repeats, and the words it repeats, if any.
pub fn repeated_in(text: &str) -> Option<(&'static Refuted, &'static str)> {
    let text = normalized(text);
    REFUTED.iter().find_map(|r| {
        std::iter::once(r.said)
            .chain(r.telltales.iter().copied())
            .find(|p| text.contains(&normalized(p)))
            .map(|p| (r, p))
    })
}
