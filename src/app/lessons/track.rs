//! The lesson track: seven short lessons from the passive walker to learning,
//! in the order of the Underactuated Robotics course's "Simple Models of
//! Walking" (Poincaré map, fixed point and stability, basin, bifurcation) and
//! then the thesis' own story (a controller for flat ground, potential fields,
//! learning). Each lesson sets up its scenario, shows the pictures that matter,
//! and gives one task the page checks itself.

use super::{Control, Lesson, Plot, Scenario, Start};
use crate::model::Case;

/// The lessons, in order (index 0 is lesson 1).
pub const LESSONS: [Lesson; 7] = [
    Lesson {
        id: "passive-walker",
        title: "The passive walker: gravity pays for the heel strike",
        section: "thesis Section 1-1-1 and 4.1; Garcia et al. 1998",
        paragraphs: &[
            "This walker has no motors. Two straight legs hinge at a heavy hip; the feet are \
             tiny. Set on a gentle slope, it falls forward onto its swing leg, again and again: \
             it walks.",
            "Each heel strike is a small collision that throws away a little kinetic energy. \
             Going down the slope gives the same amount back as potential energy. Watch the \
             green line E − E₀ in the energy plot: it stays level through a step, and the \
             impact loss is paid for by the slope.",
            "Too little slope and the collisions win: on flat ground the steps shrink until the \
             walker stands still, and uphill it falls at once. Too much slope and the steps \
             grow wild.",
        ],
        equation: Some("work of gravity per step  =  energy lost at heel strike"),
        task: "Find a slope on which the walker takes 20 steps, then one on which it stops.",
        plots: &[Plot::Energy],
        controls: &[Control::Slope, Control::Speed],
        scenario: Scenario {
            case: Case::Reference,
            start: Start::Passive,
            mark_angles: true,
            exaggerate_slope: true,
        },
    },
    Lesson {
        id: "limit-cycle",
        title: "The limit cycle",
        section: "thesis Section 1-1-1; Underactuated Robotics, ch. 4",
        paragraphs: &[
            "Plot the stance leg's angle θ against its angular velocity dθ/dt. During a step the \
             state glides along a curve; at heel strike it jumps, because the collision changes \
             the velocities at once and the legs swap roles.",
            "After a few steps the curve closes on itself: the walker repeats the same step \
             forever. That closed orbit, with its jump, is the limit cycle.",
            "Predict: if you push the walker, does it keep the new, faster step, or come back?",
        ],
        equation: None,
        task: "Push the walker and watch its orbit return to the cycle.",
        plots: &[Plot::Portrait, Plot::Energy],
        controls: &[Control::Push, Control::Speed],
        scenario: Scenario {
            case: Case::Reference,
            start: Start::Passive,
            mark_angles: true,
            exaggerate_slope: true,
        },
    },
    Lesson {
        id: "stability",
        title: "Stability: the stride map and its fixed point",
        section: "thesis Section 5.3; Garcia et al. 1998",
        paragraphs: &[
            "Look only at the moment of each heel strike. The state then (θ, dθ/dt, dφ/dt with φ = 2θ) \
             fixes the next step, so there is a map P from one heel strike to the next: the \
             stride map.",
            "The limit cycle is a fixed point x* = P(x*). The return map plots θ at one heel \
             strike against θ at the next; the fixed point lies on the slope-one line, and the \
             walker's strides climb to it as a staircase.",
            "It is stable when every eigenvalue of P's Jacobian lies inside the unit circle: \
             small errors shrink each step. Steepen the slope and one eigenvalue reaches −1: \
             the walker starts alternating a long and a short step.",
        ],
        equation: Some("x_{k+1} = P(x_k),   stable if all |λ(∂P/∂x)| < 1"),
        task: "Find the slope where the gait stops being period-one (about 0.015 rad).",
        plots: &[Plot::ReturnMap, Plot::Bifurcation, Plot::Portrait],
        controls: &[Control::Slope, Control::Speed],
        scenario: Scenario {
            case: Case::Reference,
            start: Start::Passive,
            mark_angles: false,
            exaggerate_slope: true,
        },
    },
    Lesson {
        id: "basin",
        title: "The basin of attraction",
        section: "thesis Section 4.2, Figure 2",
        paragraphs: &[
            "Not every start leads to the cycle. Scan start states (θ₀, dθ₀/dt) with φ = 2θ₀ and \
             dφ/dt = 0: green ones reach the cycle within 10 steps, yellow ones keep walking without \
             settling, red ones fall.",
            "The green region is the basin of attraction. It is narrow: the passive walker is \
             sensitive to how it starts. The thesis uses the green runs as examples of good \
             walking, to build a controller from (next lesson).",
            "Click a point in the map and the walker starts from that state.",
        ],
        equation: None,
        task: "Start the walker from a state that falls, and from one that converges.",
        plots: &[Plot::Basin, Plot::Portrait],
        controls: &[Control::ScanBasin, Control::Speed],
        scenario: Scenario {
            case: Case::Reference,
            start: Start::Passive,
            mark_angles: false,
            exaggerate_slope: true,
        },
    },
    Lesson {
        id: "controller",
        title: "Flat ground needs a controller",
        section: "thesis Section 2 and 4.2",
        paragraphs: &[
            "On flat ground nothing pays for the heel strikes: the passive walker slows down \
             and falls.",
            "The thesis builds an impedance controller: torques τ(q) at the ankle and hip that \
             depend only on the configuration q = (θ, φ). It takes the converged passive \
             trajectories of the basin scan and asks, by inverse dynamics, which torques would \
             make the flat-ground walker move exactly like that.",
            "A sum of 50 radial basis functions is fitted to those torques by least squares. \
             The arrows show τ(q) over the (θ, φ) plane, with the walker's path on top.",
        ],
        equation: Some("τ(q) = M(q) d²q/dt²_ref − h(q, dq/dt_ref)   (inverse dynamics, eq. 15)"),
        task: "Fit the controller, and watch the walker take 10 steps on flat ground.",
        plots: &[Plot::Field, Plot::Torque, Plot::Portrait],
        controls: &[Control::Fit, Control::Speed],
        scenario: Scenario {
            case: Case::SlopeModified,
            start: Start::Passive,
            mark_angles: false,
            exaggerate_slope: false,
        },
    },
    Lesson {
        id: "potential-field",
        title: "Potential fields bound the energy",
        section: "thesis Section 2.2 and 1-1-2",
        paragraphs: &[
            "The fitted torques can come in two forms. Unconstrained: each joint's torque is its \
             own sum of basis functions. Potential field (PF): the torques are the downhill \
             slope of one landscape ψ(q), like a virtual gravity.",
            "A potential field cannot add energy around a closed loop: whatever it gives on the \
             way down it takes back on the way up. So the energy it can ever put in is at most \
             max ψ − min ψ, the PF budget: a safety bound you know before the robot moves.",
            "The purple lines are contours of ψ. Compare the highest energy each form reaches \
             in a step.",
        ],
        equation: Some("τ = −∇ψ(q)   ⇒   ∮ τ · dq = 0"),
        task: "Fit both forms and compare their energy bound (energy_max in a step).",
        plots: &[Plot::Field, Plot::Energy],
        controls: &[Control::Form, Control::Fit, Control::Speed],
        scenario: Scenario {
            case: Case::SlopeModified,
            start: Start::Keep,
            mark_angles: false,
            exaggerate_slope: false,
        },
    },
    Lesson {
        id: "learning",
        title: "Learning to walk better",
        section: "thesis Section 3 and 6; Kober & Peters (PoWER)",
        paragraphs: &[
            "The fitted controller is only a first guess. Policy search improves it by trial: \
             PoWER perturbs the basis-function weights with random noise of variance σ², runs \
             100 ten-step episodes, and moves the weights towards the perturbations that \
             earned the most reward.",
            "The reward pays for each step and charges for leaving the reference step, for \
             timing errors and for torque. The learning curve shows the noise-free return after \
             each update.",
            "Here the feet are ten times heavier (mass-modified case), so the first guess is \
             worse and there is more to learn. Too large a σ² wrecks the walk; too small learns \
             nothing.",
        ],
        equation: Some("w ← w + Σ ε_i J_i / Σ J_i   over the 10 best episodes"),
        task: "Raise the return by learning.",
        plots: &[Plot::Learning, Plot::Field],
        controls: &[Control::Learn, Control::Variance, Control::Speed],
        scenario: Scenario {
            case: Case::MassModified,
            start: Start::Passive,
            mark_angles: false,
            exaggerate_slope: false,
        },
    },
];
