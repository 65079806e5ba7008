//! The lesson track: seven short lessons from the passive walker to learning,
//! in the order of the Underactuated Robotics course's "Simple Models of
//! Walking" (Poincaré map, fixed point and stability, basin, bifurcation) and
//! then the thesis' own story (a controller for flat ground, potential fields,
//! learning). Each lesson sets up its scenario, asks one question before the
//! run, shows the pictures that matter, and gives one task the page checks
//! itself. Every figure in the texts is a claim checked by the simulation
//! ([`super::claims`]).

use super::{Control, Lesson, Plot, Scenario, Start, questions as q, teacher_notes as t};
use crate::control::PolicyForm;
use crate::model::Case;

const fn scenario(case: Case, start: Start, mark_angles: bool, exaggerate: bool) -> Scenario {
    Scenario {
        case,
        start,
        form: None,
        mark_angles,
        exaggerate_slope: exaggerate,
    }
}

/// The lessons, in order (index 0 is lesson 1).
pub const LESSONS: [Lesson; 7] = [
    Lesson {
        id: "passive-walker",
        title: "The passive walker: on its cycle, losing height pays for the heel strike",
        section: "thesis Section 1-1-1 and 4.1; Garcia et al. 1998",
        paragraphs: &[
            "This walker has no motors. Two straight legs of 1 m hinge at a 1 kg hip, each foot \
             is a point mass of 1 g, and gravity is g = 10 m/s². Set on a gentle slope (0.004 rad \
             here), it falls forward onto its swing leg, again and again: it walks. It starts \
             from the thesis' start state x0.",
            "The energy plot shows the potential energy V, the kinetic energy T and their sum \
             E = V + T, with V and E drawn less E₀, the value of E when the step began. V is \
             measured from the stance foot, so the hip's height gives almost all of E: at x0, \
             E = 10.0107 J, of which T is 0.122 J. The line E − E₀ stays level through a step: \
             with no friction and no motors, energy is conserved while one foot stands, on any \
             slope.",
            "Each heel strike is a collision: the swing foot hits the ground and sticks, and \
             kinetic energy is lost: 0.0122 J a step on this slope's cycle, where each new \
             stance foot is also 1.22 mm lower than the last. So the walker loses height, and \
             with it potential energy. On the limit cycle the two are equal in every step: the \
             potential energy lost going down pays for the kinetic energy lost at impact, and \
             E, measured from the new, lower stance foot, starts every step at the same value. \
             From x0, a little off the cycle, they differ: E at the step's start changes by \
             3.5e-5 J in the first step.",
            "On flat ground nothing pays for the collisions, and the walker runs down: its steps \
             shrink stride after stride towards standing, yet it keeps taking smaller and \
             smaller steps. Uphill it falls back: within 20 steps a step no longer carries the \
             hip over the stance foot, and the walker rolls back. Steeper than 0.0080 rad, \
             started from x0, it falls within five steps: its swing foot never gets back in \
             front (in this model it passes through the ground), so no heel strike comes and \
             the walker topples forward until its stance foot leaves the ground.",
        ],
        equation: Some(
            "on the limit cycle:  m g h  =  kinetic energy lost at heel strike   \
             (m: total mass, h: how much lower each new stance foot is)",
        ),
        prediction: &q::PASSIVE_WALKER,
        task: "Find a slope on which the walker takes 20 steps, then one on which it falls or \
               runs down.",
        plots: &[Plot::Energy],
        controls: &[Control::Slope, Control::Speed],
        scenario: scenario(Case::Reference, Start::Passive, true, true),
        teacher: &t::PASSIVE_WALKER,
    },
    Lesson {
        id: "limit-cycle",
        title: "The limit cycle",
        section: "thesis Section 1-1-1 and 5.3; Underactuated Robotics, ch. 4",
        paragraphs: &[
            "Plot the stance leg's angle θ against its rate dθ/dt. θ is measured from the normal \
             to the slope, positive while the hip is behind the stance foot. The hip vaults over \
             the stance foot, so in each step θ runs from about +0.15 rad to about −0.15 rad: \
             dθ/dt is negative all the way while the walker walks forward.",
            "During a step the state glides along a curve. At heel strike it jumps: the \
             collision changes the velocities at once, and the legs swap roles, so θ jumps from \
             about −0.15 back to about +0.15 rad.",
            "After a few steps the curve comes back almost onto itself: the walker repeats \
             nearly the same step, closer each time. The closed orbit it approaches, with its \
             jump, is a limit cycle: an isolated closed orbit, with no other closed orbit \
             right beside it. This one is stable: motions near it approach it.",
            "The push changes dθ/dt at the start of the next step: dθ/dt ← dθ/dt × (1 − size). \
             As dθ/dt is negative, a size of −0.05 makes |dθ/dt| 5 % larger (faster), a shove \
             forward that adds 0.0125 J of kinetic energy, about what one heel strike takes; \
             +0.05 makes |dθ/dt| 5 % smaller. The thesis measures robustness from x0 (its \
             Table 1): −0.05 still walks 10 steps, and it is close to the edge: −0.052 already \
             falls. On the slow side our own test, not the thesis', finds that +0.02 still \
             walks and +0.03 falls.",
        ],
        equation: None,
        prediction: &q::LIMIT_CYCLE,
        task: "Push the walker and watch its orbit return to the cycle.",
        plots: &[Plot::Portrait, Plot::Energy],
        controls: &[Control::Push, Control::Speed],
        scenario: scenario(Case::Reference, Start::Passive, true, true),
        teacher: &t::LIMIT_CYCLE,
    },
    Lesson {
        id: "stability",
        title: "Stability: the stride map and its fixed point",
        section: "thesis Section 5.3; Garcia et al. 1998",
        paragraphs: &[
            "Look only at the moment of each heel strike. The state then (θ with φ = 2θ, and the \
             rates dθ/dt and dφ/dt) fixes the next step: there is a map P from one heel strike \
             to the next, the stride map. It takes three numbers to three numbers.",
            "The limit cycle is its fixed point x* = P(x*). Near it, a small error is multiplied \
             at each step by P's Jacobian, whose eigenvalues on this slope are 0.222 ± 0.583i and about 0. Complex \
             eigenvalues turn the error as they shrink it: from x0, θ at heel strike goes \
             0.153400, 0.153423, 0.153291, 0.153222, 0.153243 rad, around θ* = 0.153272 rad. \
             θ's error even grows in the first step, from 1.3e-4 to 1.5e-4 rad.",
            "The return map draws each stride as a point (θ_k, θ_k+1). As P acts on three \
             numbers, θ_k alone does not fix θ_k+1: the points do not lie on one curve, and \
             they circle in towards θ* on the slope-one line.",
            "The convergence plot shows the distance |x_k − x*| on a log scale against the step \
             k, with x the heel-strike state (θ, dθ/dt, dφ/dt) and both rates multiplied by \
             √(L/g) = 0.32 s, so that all three are angles in rad. The distance does not shrink \
             at every step: it grows in 10 of the first 25 strides, ×3.4 from k = 2 to k = 3. \
             The points zigzag around a line of slope log 0.62: on average the distance shrinks \
             by |λ|max ≈ 0.62 per step. The eigenvalue plot shows why: both complex eigenvalues \
             lie inside the unit circle.",
            "Steepen the slope and the eigenvalues move. Between 0.0149 and 0.0150 rad one of \
             them passes −1: the single step turns unstable, and the walker settles into a long \
             and a short step, period two. Further on come period four and eight, then \
             irregular steps, and beyond about 0.019 rad it falls even from near the cycle. \
             From x0 it falls already beyond 0.0080 rad, so in this lesson the walker restarts \
             near the cycle after a fall.",
        ],
        equation: Some("x_k+1 = P(x_k),   stable if every |λ(∂P/∂x)| < 1"),
        prediction: &q::STABILITY,
        task: "Find a slope on which the gait is no longer period one.",
        plots: &[
            Plot::ReturnMap,
            Plot::Convergence,
            Plot::Eigenvalues,
            Plot::Bifurcation,
        ],
        controls: &[Control::Slope, Control::Speed],
        scenario: scenario(Case::Reference, Start::Passive, false, true),
        teacher: &t::STABILITY,
    },
    Lesson {
        id: "basin",
        title: "The basin of attraction",
        section: "thesis Section 4.2, Figure 2",
        paragraphs: &[
            "Not every start leads to the cycle. The basin scan (the thesis' Fig. 2) tries 1281 \
             start states on a grid: θ₀ from 0.1 to 0.2 rad and dθ₀/dt from −0.68 to \
             −0.38 rad/s, in steps of 0.005, always with φ₀ = 2θ₀ and dφ₀/dt = 0. Each start \
             walks 10 steps.",
            "The key names the three kinds of cell. “Converge”: after 10 steps, within \
             0.001 rad and 0.01 rad/s of the cycle. “Walk”: still walking, but not converged \
             within 10 steps. “Fall”: fell. Of the 1281 starts, 82 converge, 11 walk without converging and 1188 fall.",
            "The converged starts are only part of the basin of attraction: all 11 starts that \
             walk without converging reach the cycle within 20 steps. And the map is a 2-D \
             slice (dφ/dt = 0) of lesson 3's 3-D section of heel-strike states: x0 itself, with \
             dφ/dt = −0.0231 rad/s, is not on it.",
            "The thesis uses the converged runs as its examples of good walking, to build a \
             controller from (next lesson). Click a cell: the walker starts from that cell's \
             scanned state.",
        ],
        equation: None,
        prediction: &q::BASIN,
        task: "Start the walker from a state that falls, and from one that converges.",
        plots: &[Plot::Basin, Plot::Portrait],
        controls: &[Control::ScanBasin, Control::Speed],
        scenario: scenario(Case::Reference, Start::Passive, false, true),
        teacher: &t::BASIN,
    },
    Lesson {
        id: "controller",
        title: "Flat ground needs a controller",
        section: "thesis Section 2 and 4.2",
        paragraphs: &[
            "On flat ground nothing pays for the heel strikes. The passive walker does not fall: \
             it runs down. From x0, θ at heel strike shrinks to 0.010 rad in 200 steps and to \
             0.0034 rad in 2000, while its step time settles near 1.21 s. To walk on at a \
             steady pace, it needs a controller.",
            "The thesis builds an impedance controller: torques τ(q) at the ankle and the hip \
             that depend only on the configuration q = (θ, φ). It takes the 82 converged runs of the \
             basin scan and asks, by inverse dynamics, which torques would make the flat-ground \
             walker move exactly like them.",
            "Here the answer is simple: the torques turn gravity on flat ground into gravity on \
             a 0.004 rad slope, the slope the walker is missing (virtual gravity). They depend \
             on q alone, and reach 0.04 N·m.",
            "A sum of 50 radial basis functions is fitted to those torques by least squares, \
             with an RMS error below 3e-4 N·m. At the ankle that is under 1 % of its nearly \
             constant 0.04 N·m. The hip's torque only tilts the gravity on the 1 g foot and is \
             about 4e-5 N·m, less than the fit's error there (1.4e-4 N·m): one ψ serves both \
             joints, and the unconstrained form, one fit per joint, matches the hip to 1e-7 N·m. \
             Small is relative: the foot's weight gives only m_f g L = 0.01 N·m about the hip, \
             so the hip's 4e-5 N·m is the same share of it as the ankle's 0.04 N·m is of the \
             hip mass's M g L = 10 N·m. This \
             lesson fits the potential-field form: its torques run downhill on a landscape \
             ψ(q), drawn as the ψ contours (next lesson). \
             The arrows show τ(q) over the (θ, φ) plane, with the walker's path on top.",
        ],
        equation: Some(
            "τ₀ = M(q) q̈_ref − h(q, q̇_ref)   (inverse dynamics, eq. 15; M: the mass matrix, \
             h: the gravity and velocity forces, q_ref: a converged run's motion), then \
             τ(q) ≈ τ₀",
        ),
        prediction: &q::CONTROLLER,
        task: "Fit the controller, and watch the walker take 10 steps on flat ground.",
        plots: &[Plot::Field, Plot::Torque, Plot::Portrait],
        controls: &[Control::Fit, Control::Speed],
        scenario: Scenario {
            form: Some(PolicyForm::Pf),
            ..scenario(Case::SlopeModified, Start::Passive, false, false)
        },
        teacher: &t::CONTROLLER,
    },
    Lesson {
        id: "potential-field",
        title: "Potential fields: a bound for every step",
        section: "thesis Section 2.2 and 1-1-2",
        paragraphs: &[
            "The fitted torques come in two forms. Unconstrained: each joint's torque is its own \
             sum of basis functions. Potential field (PF): both torques run downhill on one \
             landscape ψ(q), τ = −∇ψ, like a gravity of its own; the ψ contours are its level \
             lines.",
            "While one foot stands, and inside the region where ψ is defined, the field gives \
             only what ψ drops: its work since the step's start q₀ is ψ(q₀) − ψ(q), so \
             E ≤ E(step start) + ψ(q₀) − min ψ. That bound is known at each step's start (from \
             x0, ψ(q₀) − min ψ = 0.0165 J), and max ψ − min ψ = 0.0224 J bounds every step's \
             field work in advance. The unconstrained form has no ψ: its work depends on the \
             path, and it has no bound of this kind.",
            "At heel strike the legs swap roles, and the new stance leg starts again near the \
             same place in ψ: within a step the motion never returns to q₀, and the leg swap \
             puts it back without the field doing work. So the field pays ψ(q₀) − ψ(q_end) \
             again in every step. On its cycle it acts like a virtual slope: its work in each step \
             equals the impact loss, 0.0122 J. On the page they balance over a walk, not step by \
             step: over 30 steps from x0 a step's work and its impact loss differ by up to \
             6.0e-4 J, their totals by less than 1e-4 J.",
            "The work plot shows each step's work beside its bound ψ(q₀) − min ψ, and the \
             running total. Over 30 steps from x0 the fitted PF does 0.367 J of work, sixteen \
             times max ψ − min ψ = 0.0224 J.",
        ],
        equation: Some("E ≤ E(step start) + ψ(q₀) − min ψ   (within each step)"),
        prediction: &q::POTENTIAL_FIELD,
        task: "Fit the potential field, then watch each step's work stay under its bound while \
               the running total passes max ψ − min ψ.",
        plots: &[Plot::StepWork, Plot::Field, Plot::Energy],
        controls: &[Control::Form, Control::Fit, Control::Speed],
        scenario: scenario(Case::SlopeModified, Start::Keep, false, false),
        teacher: &t::POTENTIAL_FIELD,
    },
    Lesson {
        id: "learning",
        title: "Learning to walk better",
        section: "thesis Section 3 and 6; Kober & Peters (PoWER)",
        paragraphs: &[
            "The fitted controller is only a first guess. Policy search improves it by trial: \
             each iteration, PoWER adds random noise of variance σ² to the weights, runs 100 \
             episodes of 10 steps, and moves the weights towards the perturbations of the 10 \
             episodes that earned the most.",
            "An episode's reward pays 1 for each step and charges for leaving the reference \
             step, for timing errors and for torque. The learning curve shows the return of \
             the noise-free policy after each update.",
            "Here the walker is on flat ground and its feet are ten times heavier (0.01 kg, \
             the mass-modified case). Inverse dynamics then asks for torques that depend on the \
             velocities too, which no τ(q) can match exactly: the potential field's RMS error at \
             the ankle is 5.6e-4 N·m, against 2.3e-4 N·m on the slope-modified walker.",
            "σ² sets how far the trials stray. At the page's σ² = 1e-8 every trial earns a \
             reward: the first iteration raises the potential field's return from 4.60 to 5.15, \
             and the next two move it by a few hundredths. At σ² = 1e-6 about half the trials \
             earn nothing, and the return drops below the first guess; at 1e-3 every trial \
             earns nothing, and the potential field learns nothing.",
        ],
        equation: Some("w ← w + Σ ε_i J_i / Σ J_i   over the 10 best episodes"),
        prediction: &q::LEARNING,
        task: "Raise the return by learning.",
        plots: &[Plot::Learning, Plot::Field],
        controls: &[Control::Learn, Control::Variance, Control::Speed],
        scenario: scenario(Case::MassModified, Start::Passive, false, false),
        teacher: &t::LEARNING,
    },
];
