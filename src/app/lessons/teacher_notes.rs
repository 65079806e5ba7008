//! A note per lesson for teachers (behind "for teachers"): what the model
//! leaves out, which of the lesson's statements are exact in the model and
//! which are approximate figures, and (from [`super::refuted`]) the
//! misconceptions the lesson's earlier texts taught. Every figure in them is
//! a claim checked by the simulation ([`super::claims`]).

/// What a teacher should know about one lesson.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TeacherNote {
    /// What the model leaves out that matters for this lesson.
    pub leaves_out: &'static str,
    /// Statements that hold exactly in the model.
    pub exact: &'static [&'static str],
    /// Figures that are measured, rounded or tied to a grid or a tolerance.
    pub approximate: &'static [&'static str],
}

/// What every lesson's model leaves out.
pub const THE_MODEL: &str = "The Simplest Walking Model: two rigid, massless legs of 1 m, a \
    1 kg point mass at the hip and a 1 g point mass at each foot. No knees, no feet with size, \
    no sideways motion. The heel strike is an instantaneous, fully inelastic collision, and \
    the swing foot passes through the ground at mid-stance (scuffing is ignored).";

/// Lesson 1.
pub const PASSIVE_WALKER: TeacherNote = TeacherNote {
    leaves_out: "Friction, air drag and any losses other than the heel strike: in stance the \
                 model loses no energy at all.",
    exact: &[
        "Energy is conserved in stance; the page's E − E₀ moves by less than 1e-5 J a step, \
         the integrator's error.",
        "On the limit cycle the potential energy lost per step, m g h, equals the kinetic \
         energy lost at heel strike.",
    ],
    approximate: &[
        "0.0122 J and 1.22 mm are the cycle's values on 0.004 rad, rounded.",
        "\"Steeper than 0.0080 rad it falls\" holds from x0, on a grid of 0.0001 rad; near its \
         own cycle the walker walks on steeper slopes.",
    ],
};

/// Lesson 2.
pub const LIMIT_CYCLE: TeacherNote = TeacherNote {
    leaves_out: "The push is an instantaneous change of one velocity at the start of a step, \
                 as in the thesis' robustness test; a real push acts over time.",
    exact: &[
        "The jump at heel strike is instantaneous in the model: the impact map and the swap \
         of the legs' roles.",
    ],
    approximate: &[
        "\"Back on the cycle\" means within 0.002 rad in θ and 0.01 rad/s in dθ/dt at a heel \
         strike: the orbit approaches the cycle without reaching it exactly.",
        "The robustness range is the thesis' test from x0 over 10 steps, on a grid of 0.01.",
    ],
};

/// Lesson 3.
pub const STABILITY: TeacherNote = TeacherNote {
    leaves_out: "The stride map is taken on the section φ = 2θ (double support); its Jacobian \
                 is found by finite differences of simulated steps.",
    exact: &[
        "A fixed point whose eigenvalues all lie inside the unit circle attracts every small \
         enough error; the decay per step tends to |λ|max.",
    ],
    approximate: &[
        "The eigenvalues are computed at the thesis' tolerances (rtol 1e-3); at tight \
         tolerances they agree to three decimals (0.2221 ± 0.5830i).",
        "The third eigenvalue is below 1e-6 in size: near the cycle one heel strike already \
         leaves the state on an almost two-dimensional surface, so the map is nearly \
         two-dimensional.",
        "The slopes of the cascade are from walks of 3000 strides started near the cycle, on \
         a grid of 0.0001 rad.",
    ],
};

/// Lesson 4.
pub const BASIN: TeacherNote = TeacherNote {
    leaves_out: "The scan covers a 2-D slice (φ₀ = 2θ₀, dφ₀/dt = 0) of the 4-D state space.",
    exact: &[
        "A click starts the walker from the cell's own scanned state, so a green cell \
         converges on the page exactly as in the scan.",
    ],
    approximate: &[
        "The basin's edge is resolved only to the grid's 0.005 rad by 0.005 rad/s, and \
         \"converged\" is a tolerance test after a fixed number of steps.",
    ],
};

/// Lesson 5.
pub const CONTROLLER: TeacherNote = TeacherNote {
    leaves_out: "Impedance control here means torques that depend on the configuration q only, \
                 not on the velocities; no motor dynamics or torque limits.",
    exact: &[
        "In the slope-modified case the inverse-dynamics torques equal virtual gravity towards \
         0.004 rad to round-off (below 1e-12 N·m): a function of q alone, which is why a τ(q) \
         fit can reproduce the passive gait.",
    ],
    approximate: &[
        "The fit leaves an RMS torque error below 3e-4 N·m; at the thesis' tolerances the \
         fitted walker's heel strikes wander by a few 1e-3 rad in θ around its cycle.",
    ],
};

/// Lesson 6.
pub const POTENTIAL_FIELD: TeacherNote = TeacherNote {
    leaves_out: "ψ is a normalized sum of 50 basis functions of compact support: it is defined \
                 only where a support reaches, and outside all of them there is no torque at \
                 all.",
    exact: &[
        "Within a stance phase that stays inside the supports, as every step of these walks \
         does, the field's work is ψ(q₀) − ψ(q); the page's integrated work agrees with it to \
         2e-5 J at the thesis' tolerances.",
        "On the controlled cycle the field's work per step equals the impact loss.",
    ],
    approximate: &[
        "min ψ and max ψ are sampled on a grid of 40 nodes per support radius, so the bound is \
         known to that grid's resolution.",
        "In the slope-modified case both forms fit nearly the same conservative torque \
         (virtual gravity): their highest energies in the first step from x0 differ by less \
         than 0.001 J. The PF's bound is a guarantee by construction, not a better walk.",
    ],
};

/// Lesson 7.
pub const LEARNING: TeacherNote = TeacherNote {
    leaves_out: "Every episode starts from x0 on the same model, with no noise in the model or \
                 the ground: learning tunes the controller for that start.",
    exact: &[
        "For a given seed the learning curve is reproducible: the same seed gives the same \
         returns.",
    ],
    approximate: &[
        "The returns quoted are for the page's seed 1; another seed gives another curve.",
    ],
};
