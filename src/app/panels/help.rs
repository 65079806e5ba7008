//! Tooltip texts: one or two sentences per control, citing the thesis.

/// The slope slider.
pub const SLOPE: &str = "Slope γ of the ground in rad (downhill to the right). On the limit cycle \
    of the reference slope 0.004 rad the potential energy lost per step equals the kinetic energy \
    the heel strike takes (thesis Section 1-1-1); on flat ground nothing pays for it and the \
    passive walker runs down, so walking on at a steady pace needs a controller.";
/// The foot-mass slider.
pub const FOOT_MASS: &str = "Foot mass m_f in kg, relative to the hip mass m_h = 1 kg (logarithmic). \
    The Simplest Walking Model takes m_f → 0; heavier feet change the passive gait, and the \
    mass-modified case (0.01 kg) is the thesis' harder control problem (Section 5.2).";
/// The preset buttons.
pub const PRESETS: &str = "The thesis' three cases (Section 5.2): the passive reference walker \
    (γ = 0.004, m_f = 0.001), the slope-modified walker on flat ground, and the mass-modified walker \
    on flat ground with ten times heavier feet. Choosing one resets the walker.";
/// The speed slider.
pub const SPEED: &str = "Playback speed, × real time. The physics does not change: each stride is \
    integrated once by the core and its samples are played back at this rate.";
/// Play/pause.
pub const PLAY: &str = "Starts or pauses the animation (key: space). A limit cycle is an isolated \
    closed orbit of the gait; a stable one is what nearby gaits approach stride after stride \
    (thesis Section 1-1-1).";
/// One stride.
pub const ONE_STRIDE: &str = "Skips to the start of the next stride (key: S). The stride map takes one \
    heel strike's state to the next; a fixed point of it is a period-one limit cycle (Section \
    1-1-1).";
/// Reset.
pub const RESET: &str = "Puts the walker back at the thesis' start state x0 = (0.1534, 0.3068, −0.4942, \
    −0.0231), step 0, whatever start was chosen before, and keeps the model and the controller.";
/// Push button and slider.
pub const PUSH: &str = "Disturbs the next stride's start velocity, dθ/dt ← dθ/dt(1 − mag) (or dφ/dt, \
    see the push kind), as in the thesis' robustness test (Section 5.3). dθ/dt is negative while \
    the walker walks forward, so −0.05 makes |dθ/dt| 5 % larger (faster), a shove forward. Within \
    the basin of attraction the walker returns to its limit cycle (Section 1-1-1); from x0 the \
    passive walker survives pushes on dθ/dt from −0.05 (the thesis' Table 1) to +0.02 (our own \
    test), and −0.052 already falls.";
/// Which velocity a push scales.
pub const PUSH_KIND: &str = "Push the stance leg (dθ/dt, the thesis' Section 5.3 disturbance) or the \
    swing leg (dφ/dt, the other disturbance of the thesis' MATLAB code, Appendix D).";
/// The virtual-gravity button and slider.
pub const VIRTUAL_GRAVITY: &str = "The classic baseline (Asano & Yamakita 2001; the thesis' MATLAB \
    code): hip and ankle torques that turn gravity's pull on this slope into its pull on a virtual \
    slope γ_v, so on any ground the walker walks exactly as the passive walker does down γ_v. No \
    fit and no learning: compare its Table 1 row with the learned policies'. The γ_v slider acts \
    while virtual gravity drives the walker, from its next stride.";
/// The fit form radio.
pub const FORM_PF: &str = "Potential-field form: τ = −∇ψ with ψ a weighted sum of RBFs. Within one \
    step its work is ψ(q₀) − ψ(q), so E ≤ E(step start) + ψ(q₀) − min ψ (thesis Section 2.2); \
    the leg swap at heel strike starts each step again from the same place in ψ, so over a walk \
    it can pay each step's impact loss, like a slope.";
/// The unconstrained form radio.
pub const FORM_UNCONSTRAINED: &str = "Unconstrained form: each joint torque is its own RBF sum \
    (thesis Section 2, eq. 4). It has no potential ψ: its work depends on the path, and no \
    path-independent bound on it is known, even within one step (Section 2.2).";
/// The fit button.
pub const FIT: &str = "Fits the initial impedance controller: scans the passive walker's basin, \
    computes the torques that make the current model follow those trajectories, and fits the RBF \
    weights by least squares (thesis Section 2 and 4.2). The walker then uses the fitted policy.";
/// Passive button.
pub const PASSIVE: &str = "Removes the controller: the walker is passive again and only gravity \
    drives it (Section 1-1-1).";
/// Learn/pause.
pub const LEARN: &str = "Runs PoWER policy search (thesis Section 3) in web workers beside the \
    page (or, with ?workers=0, in slices of each frame): 100 perturbed 10-step episodes per iteration, the 10 best weighted by return, \
    σ² from 1e-8 down to 1e-13. The walker takes the updated policy after each iteration. \
    Without a policy it fits one first; after a finished run, \"learn more\" starts a new run \
    from the learned policy (the finished one is kept under earlier runs).";
/// Shown when a whole batch earned 0.
pub const BATCH_EARNED_NOTHING: &str = "Every episode of the last batch earned 0, so PoWER had \
    nothing to weight and the policy did not change. An episode earns 0 when the walker falls at \
    once, or when the torque penalty outweighs R_step on every step (heavy feet: from about \
    m_f = 0.04 kg on flat ground the fitted controllers walk all 10 steps and earn 0): try a \
    lighter foot, or smaller torque weights under \"advanced\".";
/// Reset policy.
pub const RESET_POLICY: &str = "Puts the walker back on the policy of the last fit or import, \
    before any learning (Section 2). A learning run is kept under \"earlier runs\".";
/// Reset all.
pub const RESET_ALL: &str = "Starts over as a fresh page: the reference model, the passive \
    walker, default settings, and no policy, runs or analysis results.";
/// Reset all, asked again.
pub const RESET_ALL_CONFIRM: &str = "Reset everything? The policy, the learning runs (export \
    them first to keep them) and the analysis results are dropped.";
/// One iteration.
pub const ONE_ITERATION: &str = "Finishes the current PoWER iteration at once (thesis Section 3, \
    Algorithm 2) and gives the walker the updated policy.";
/// Shown on the reference case, where learning cannot help.
pub const NOTHING_TO_LEARN: &str = "On the reference slope the passive walker already walks its \
    limit cycle: the fitted torques are round-off, below 1e-9 N·m, and there is nothing for \
    learning to improve (thesis Section 6.1). Choose slope-modified or mass-modified to see learning work.";
