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
    1 kg point mass at the hip and a 1 g point mass at each foot, with g = 10 m/s². No knees, \
    no feet with size, no sideways motion: a point foot cannot transmit an ankle torque. The \
    heel strike is an instantaneous, fully inelastic collision, and the swing foot passes \
    through the ground at mid-stance (scuffing is ignored).";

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
        "The page names such a fall \"liftoff\", its last event: on 0.010 rad the normal force \
         on the stance foot reaches zero near θ = −0.83 rad, where L (dθ/dt)² ≈ g cos θ (the \
         hip needs more centripetal force than gravity gives along the leg); the page checks \
         the force at the integrator's steps, so it records the lift-off later, near \
         θ = −1.16 rad.",
        "At the thesis' tolerances the walker from x0 takes as many steps as at tight \
         tolerances on every slope from 0.0081 to 0.0200 rad (grid 0.0001 rad), though on \
         some its swing foot comes above ground in front only briefly before the heel strike: \
         on 0.0185 rad 0.09 s before it, less than the page's largest integrator step \
         (0.16 s).",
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
        "The robustness range is the thesis' test from x0 over 10 steps, on a grid of 0.01; \
         bisection puts its edges at −0.0515 and +0.0202, and from the cycle the faster edge \
         is at −0.0515 too.",
    ],
};

/// Lesson 3.
pub const STABILITY: TeacherNote = TeacherNote {
    leaves_out: "The stride map is taken on the section φ = 2θ (double support); its Jacobian \
                 is found by finite differences of simulated steps.",
    exact: &[
        "A fixed point whose eigenvalues all lie inside the unit circle attracts every small \
         enough error; the average rate lim |x_k − x*|^{1/k} is |λ|max, while with a complex \
         pair the per-step ratio keeps oscillating (over 25 strides at tight tolerances the \
         average rate is 0.627, against |λ|max = 0.624).",
    ],
    approximate: &[
        "The eigenvalues are computed at the thesis' tolerances (rtol 1e-3); at tight \
         tolerances they agree to three decimals (0.2221 ± 0.5830i).",
        "The third eigenvalue is below 1e-6 in size: near the cycle one heel strike already \
         leaves the state on an almost two-dimensional surface, so the map is nearly \
         two-dimensional.",
        "The slopes of the cascade are from walks of 3000 strides started near the cycle, on \
         a grid of 0.0001 rad.",
        "The six-decimal θ sequence from x0 is at the thesis' tolerances; at tight tolerances \
         it reads 0.153426, 0.153291, 0.153219, 0.153240 rad after x0, and θ's error grows \
         from 1.30e-4 to 1.56e-4 rad in the first step.",
        "Between 0.0135 and 0.0136 rad the complex pair meets the real axis and splits into \
         two real eigenvalues near −0.55; one of them passes −1 between 0.0149 and 0.0150 rad.",
    ],
};

/// Lesson 4.
pub const BASIN: TeacherNote = TeacherNote {
    leaves_out: "The scan covers a 2-D slice (dφ₀/dt = 0) of the 3-D section of heel-strike \
                 states (θ, dθ/dt, dφ/dt with φ = 2θ); the whole state space is 4-D.",
    exact: &[
        "A click starts the walker from the cell's own scanned state, so a converged cell \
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
                 not on the velocities; no motor dynamics or torque limits. The feet are \
                 points, and a point foot cannot transmit an ankle torque: a real foot would \
                 give the 0.04 N·m by moving its centre of pressure by τ/N (N: the normal \
                 force), about 4 mm.",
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
