//! Statements the page once taught that the simulation refutes (issue 26's
//! table), kept as data with the reason, so that none of them comes back:
//! `tests/app/lesson_claims.rs` checks that no lesson text, question, teacher's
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
    /// Sets of words that, all in one sentence or clause and in any order,
    /// say it again ([`clauses`]).
    pub together: &'static [&'static [&'static str]],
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
        together: &[],
        truth: "Over a walk the potential field's work is not bounded by max ψ − min ψ: the leg \
                swap at heel strike starts each step again from the same place in ψ, and within a \
                step the motion never returns to q₀: the swap puts it back without the field \
                doing work. What holds is a bound per stance phase, E ≤ E(step start) + \
                ψ(q₀) − min ψ; over 30 steps the slope-modified PF does 0.367 J of work against \
                max ψ − min ψ = 0.0224 J.",
    },
    Refuted {
        lessons: &["controller"],
        said: "the passive walker slows down and falls",
        telltales: &["slows down and falls", "falls on flat ground"],
        together: &[],
        truth: "On flat ground the passive walker runs down without falling: from x0 it walks \
                2000 steps while its steps shrink.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "the impact loss is paid for by the slope",
        telltales: &["paid for by the slope", "gives the same amount back"],
        together: &[
            &["slope", "pays for"],
            &["slope", "paid for"],
            &["slope", "pay for"],
            &["slope", "gives", "back"],
        ],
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
        together: &[],
        truth: "The stride map is 3-D, with complex eigenvalues 0.222 ± 0.583i at γ = 0.004: θ_k \
                does not fix θ_k+1, and from x0 θ overshoots its fixed point.",
    },
    Refuted {
        lessons: &["stability"],
        said: "small errors shrink each step",
        telltales: &["shrink each step", "shrinks each step", "shrink every step"],
        together: &[],
        truth: "Errors shrink on average, by about |λ|max = 0.62 per step, not at every step: \
                the first step from x0 grows θ's error from 1.3e-4 to 1.5e-4 rad.",
    },
    Refuted {
        lessons: &["basin"],
        said: "the starts that walk but have not converged keep walking without settling",
        telltales: &["without settling"],
        together: &[],
        truth: "A start that walks 10 steps without converging is only \"not converged within \
                10 steps\": all 11 such starts reach the cycle within 20 steps. The converged \
                starts are a subset of the basin, seen on a 2-D slice of the 3-D section.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "too much slope and the steps grow wild",
        telltales: &["grow wild"],
        together: &[],
        truth: "From x0 the walker falls within five steps on any slope steeper than 0.0080 rad: \
                its swing foot never gets back in front, so no heel strike comes and it topples \
                forward; the period-doubling cascade shows only from near the cycle.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "the steps shrink until the walker stands still",
        telltales: &["stands still"],
        together: &[],
        truth: "On flat ground the walker keeps taking ever smaller steps: it runs down towards \
                standing but does not stop.",
    },
    Refuted {
        lessons: &["potential-field"],
        said: "compare their energy bound (energy_max in a step)",
        telltales: &["compare their energy bound"],
        together: &[],
        truth: "In the slope-modified case both forms fit nearly the same conservative torque, so \
                their highest energies in a step are equal to 0.001 J: the comparison shows \
                nothing.",
    },
    Refuted {
        lessons: &["passive-walker"],
        said: "it falls because its stance foot lifts off: the ground can push on the foot but \
               not pull it",
        telltales: &[
            "can push on the foot but not pull",
            "falls within five steps: its stance foot lifts off",
            "its stance foot lifts off the ground within",
        ],
        together: &[&["falls", "because", "lifts off"]],
        truth: "Lift-off comes last. From x0 on a slope steeper than 0.0080 rad, past \
                mid-stance the swing foot goes below ground level (in this model it passes \
                through the ground) and never gets back in front, so no heel strike comes and \
                the walker topples forward until its stance foot leaves the ground.",
    },
    Refuted {
        lessons: &["limit-cycle"],
        said: "that closed orbit is the limit cycle, and the motions near it approach it",
        telltales: &["is the limit cycle, and the motions near it approach it"],
        together: &[],
        truth: "A limit cycle is an isolated closed orbit; whether nearby motions approach it \
                is a separate question, stability. On 0.004 rad the cycle is stable, while from \
                0.0150 rad the period-one cycle still exists but is unstable (lesson 3).",
    },
    Refuted {
        lessons: &["limit-cycle", "tooltip"],
        said: "a size of −0.05 makes dθ/dt 5 % larger",
        telltales: &[
            "dθ/dt 5 % larger",
            "dθ/dt 5 % smaller",
            "makes it 5 % larger",
            "makes it 5 % smaller",
        ],
        together: &[],
        truth: "dθ/dt is negative while the walker walks forward, so a push of −0.05 makes \
                |dθ/dt| 5 % larger (faster) and dθ/dt itself more negative.",
    },
    Refuted {
        lessons: &["stability"],
        said: "the decay per step tends to |λ|max",
        telltales: &["decay per step tends to", "ratio per step tends to"],
        together: &[],
        truth: "With a complex pair the per-step ratio |x_k+1 − x*| / |x_k − x*| keeps \
                oscillating (from below 0.1 to above 2 over 25 strides); only the average rate \
                lim |x_k − x*|^{1/k} is |λ|max.",
    },
    Refuted {
        lessons: &["basin", "tooltip"],
        said: "the basin map is a 2-D slice of a 4-D state space",
        telltales: &["slice of a 4-d state space", "slice of the 4-d state space"],
        together: &[],
        truth: "The scan's starts are heel-strike states on the section φ = 2θ, where the \
                stride map acts on three numbers (θ, dθ/dt, dφ/dt): the map is a 2-D slice \
                (dφ/dt = 0) of that 3-D section.",
    },
    Refuted {
        lessons: &["potential-field"],
        said: "that bound is known before the walker moves",
        telltales: &["known before the walker moves"],
        together: &[],
        truth: "E(step start) + ψ(q₀) − min ψ needs the step's start q₀, so it is known at each \
                step's start; only max ψ − min ψ = 0.0224 J bounds every step's field work in \
                advance.",
    },
    Refuted {
        lessons: &["potential-field", "tooltip"],
        said: "on flat ground the field's work replaces what the heel-strike impact dissipates, \
               step by step",
        telltales: &["it replaces what the heel-strike impact dissipates"],
        together: &[],
        truth: "The work equals the impact loss in each step only on the controlled cycle. On \
                the page, at the thesis' tolerances, the two differ by up to 6.0e-4 J in a step \
                and balance over a walk.",
    },
    Refuted {
        lessons: &["tooltip"],
        said: "for the unconstrained form no bound on its work is known, even within one step",
        telltales: &["no bound on its work is known"],
        together: &[],
        truth: "Any bounded torque bounds the work along a given path; what the unconstrained \
                form lacks is a path-independent bound, which the potential ψ gives.",
    },
    Refuted {
        lessons: &["learning"],
        said: "three iterations raise the potential field's return from 4.60 to 5.16",
        telltales: &["three iterations raise"],
        together: &[],
        truth: "With the page's seed the first iteration raises it from 4.60 to 5.15, and the \
                next two move it by a few hundredths, not monotonically.",
    },
    Refuted {
        lessons: &["tooltip"],
        said: "the torque penalty outweighs R_step from about m_f = 0.05 kg",
        telltales: &["m_f = 0.05 kg"],
        together: &[],
        truth: "The fitted controllers' noise-free return is already 0 at m_f = 0.04 kg, while \
                they still walk all 10 steps.",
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

/// The sentences and clauses of `text` once [`normalized`]: split after
/// ". ", "; ", ": ", "? " and "! " (a decimal point is not followed by a space).
pub fn clauses(text: &str) -> Vec<String> {
    let text = normalized(text);
    let mut out = vec![String::new()];
    let mut chars = text.chars().peekable();
    while let Some(c) = chars.next() {
        let ends = matches!(c, '.' | ';' | ':' | '?' | '!') && chars.peek() == Some(&' ');
        if let Some(last) = out.last_mut() {
            last.push(c);
        }
        if ends {
            out.push(String::new());
        }
    }
    out.retain(|c| !c.trim().is_empty());
    out
}

/// The refuted statement `text` repeats, and the words it repeats, if any:
/// its statement or a telltale anywhere, or a `together` set in one clause.
pub fn repeated_in(text: &str) -> Option<(&'static Refuted, String)> {
    let whole = normalized(text);
    let parts = clauses(text);
    REFUTED.iter().find_map(|r| {
        let phrase = std::iter::once(r.said)
            .chain(r.telltales.iter().copied())
            .find(|p| whole.contains(&normalized(p)))
            .map(str::to_owned);
        let set = || {
            r.together
                .iter()
                .find(|set| {
                    parts
                        .iter()
                        .any(|c| set.iter().all(|w| c.contains(&normalized(w))))
                })
                .map(|set| set.join(" … "))
        };
        phrase.or_else(set).map(|p| (r, p))
    })
}
