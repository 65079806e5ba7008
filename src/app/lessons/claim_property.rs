//! The properties a lesson claim asserts ([`Property`]), on the core or on
//! the page's own logic.

use crate::app::palette::Marker;
use crate::model::Case;
use crate::synthesis::training::BasinOutcome;

/// A property the simulation or the page must show.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Property {
    /// The case's model: slope (rad), foot mass (kg), hip mass (kg), leg length (m), g (m/s²).
    Model(Case, [f64; 5]),
    /// The mass-modified feet are `ratio` times the reference's.
    FootMassRatio(f64),
    /// On every slope of `[lo, hi, step]` (rad), the passive walker from x0
    /// falls within `within` steps by toppling forward: in the step that
    /// falls there is no heel strike; after mid-stance, before θ reaches a
    /// step's heel-strike angle (−0.15 rad), the swing foot goes below ground
    /// level and stays below it to the end (it never gets back in front); and
    /// the step ends with the stance foot leaving the ground ("liftoff") at
    /// θ < −0.5 rad.
    TopplesFromX0 {
        /// `[lo, hi, step]`, rad.
        slopes: [f64; 3],
        /// Steps, the falling one included.
        within: usize,
        /// Tight tolerances (rtol 1e-10) instead of the page's (the thesis').
        tight: bool,
    },
    /// On every slope of `[lo, hi, step]` (rad) the passive walker from x0
    /// falls within `within` steps at the page's tolerances, whatever the cause.
    FallsFromX0 {
        /// `[lo, hi, step]`, rad.
        slopes: [f64; 3],
        /// Steps, the falling one included.
        within: usize,
    },
    /// On every slope of `[lo, hi, step]` (rad), the passive walker from
    /// x0 takes as many steps at the page's tolerances as at tight ones
    /// (rtol 1e-10) before it falls, within `within` steps: no heel strike
    /// is missed or added, grazing ones included.
    SameStepsAsTight {
        /// `[lo, hi, step]`, rad.
        slopes: [f64; 3],
        /// Most steps walked.
        within: usize,
    },
    /// On every slope of `[lo, hi, step]` (rad, uphill), the passive walker
    /// from x0 falls back within `within` steps: in the step that falls θ
    /// stays positive (the hip never passes over the stance foot), no heel
    /// strike comes within the step time limit, and at that limit the
    /// walker moves backwards (dθ/dt > 0).
    FallsBackFromX0 {
        /// `[lo, hi, step]`, rad.
        slopes: [f64; 3],
        /// Steps, the falling one included.
        within: usize,
    },
    /// The thesis' start state x0 (θ, φ rad; dθ/dt, dφ/dt rad/s), each rounded to 4 decimals.
    StartState([f64; 4]),
    /// The page's step time limit: a step without a heel strike within it is a fall, s.
    StepTimeLimit(f64),
    /// The page's largest integrator step (its tolerances' `max_step`), s.
    LargestIntegratorStep(f64),
    /// The passive walker from x0 at `slope` walks `steps` steps.
    WalksFromX0 {
        /// Slope γ, rad.
        slope: f64,
        /// Steps.
        steps: usize,
    },
    /// From the cycle at `slope` with θ̇ × (1 − 1e-3), the walker walks `strides` strides.
    WalksNearCycle {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// From the cycle at `slope` with θ̇ × (1 − 1e-3), it falls within `strides` strides.
    FallsNearCycle {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// From near the cycle at `slope`, after `strides` strides the last 64 θ at heel strike
    /// repeat with period `period` (to 1e-9 rad) and not with period `period / 2` (by more than 1e-4 rad).
    SettlesWithPeriod {
        /// Slope γ, rad.
        slope: f64,
        /// The period.
        period: usize,
        /// Strides walked.
        strides: usize,
    },
    /// As [`Self::SettlesWithPeriod`], but no period of 1, 2, 4, 8, 16 or 32 (all differ by
    /// more than 1e-4 rad).
    NoShortPeriod {
        /// Slope γ, rad.
        slope: f64,
        /// Strides walked.
        strides: usize,
    },
    /// The cycle is stable on every slope of `[lo, hi]` in steps of `step` (continuation).
    StableOn([f64; 3]),
    /// The cycle is stable at `stable` with a real eigenvalue in (−1, −0.98), and
    /// unstable at `unstable` with a real eigenvalue below −1.
    PeriodDoubling {
        /// Slope, rad.
        stable: f64,
        /// Slope, rad.
        unstable: f64,
    },
    /// On the flat ground from x0: `steps` steps without a fall, θ at heel strike and the
    /// impact loss both smaller at every step.
    RunsDown(usize),
    /// From x0 at `slope`, the step times of steps `[from, to)` (0-based) lie in `[lo, hi]` s.
    StepTimes {
        /// Slope γ, rad.
        slope: f64,
        /// `[from, to)`.
        steps: [usize; 2],
        /// `[lo, hi]`, s.
        seconds: [f64; 2],
    },
    /// Over `steps` steps from x0 at `slope`: θ starts in `start` and ends in `end`
    /// (rad), dθ/dt < 0 at every sample, and the hip starts behind the stance foot.
    ThetaSweep {
        /// Slope γ, rad.
        slope: f64,
        /// Steps.
        steps: usize,
        /// `[lo, hi]`, rad.
        start: [f64; 2],
        /// `[lo, hi]`, rad.
        end: [f64; 2],
    },
    /// A push of `size` multiplies dθ/dt by `factor`.
    PushFactor {
        /// The push.
        size: f64,
        /// dθ/dt after over before.
        factor: f64,
    },
    /// From x0 at γ = 0.004, the passive walker pushed by `size` at step 1 walks 10 steps (or falls).
    PushedWalks {
        /// The push.
        size: f64,
        /// Whether it walks 10 steps.
        walks: bool,
    },
    /// From x0 at γ = 0.004 pushed by `size` at step 1, every heel strike
    /// from the `from`-th after the push to the `to`-th is on the cycle by
    /// the page's test ([`super::progress::ON_CYCLE`]).
    RecoversFromPush {
        /// The push.
        size: f64,
        /// First heel strike counted.
        from: usize,
        /// Last one.
        to: usize,
    },
    /// The page's "on the cycle" test: within `[θ rad, θ̇ rad/s]` at a heel strike.
    OnCycleTolerance([f64; 2]),
    /// On the return map's points (θ_k, θ_k+1) of the first `strides`
    /// strides from x0 at `slope` (the page's tolerances), two points whose
    /// θ_k lie on the same side of θ* (both within 2e-4 rad of it) have
    /// θ_k+1 on opposite sides: no curve θ_k+1 = f(θ_k) through (θ*, θ*)
    /// that is monotone near θ* passes through both.
    ThetaDoesNotFixNext {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// Over the first `strides` strides from x0 at `slope` (tight tolerances),
    /// the convergence plot's distance has the average rate
    /// (|x_n − x*| / |x_0 − x*|)^{1/n} within 0.01 of |λ|max, while its
    /// per-step ratio keeps oscillating: in the last half of the walk it is
    /// above 1 in some step and below 0.5 in another.
    RateIsLambdaMax {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// At `slope` the cycle's two largest eigenvalues are a complex pair
    /// (|Im| > 0.05), or (`complex` false) all three are real.
    ComplexPair {
        /// Slope γ, rad.
        slope: f64,
        /// Whether they are complex.
        complex: bool,
    },
    /// [`super::convergence::TIME_SCALE_S`] is √(L/g) of every thesis case (to 1e-12 s).
    TimeScaleIsLegOverGravity,
    /// The basin key's entry for `outcome` is named `name` and drawn with
    /// `marker` ([`crate::app::palette::basin`]).
    BasinKey {
        /// The outcome.
        outcome: BasinOutcome,
        /// Its name in the key.
        name: &'static str,
        /// Its marker.
        marker: Marker,
    },
    /// θ − θ* at heel strike changes sign at least `n` times over the first `strides` from x0.
    ThetaErrorTurns {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
        /// Sign changes.
        n: usize,
    },
    /// In the stability lesson, a fall restarts the walker near the cycle (the page's logic).
    StabilityLessonRestarts,
    /// The basin scan's grid: the number of starts, θ₀ `[lo, hi, step]` rad, dθ₀/dt
    /// `[lo, hi, step]` rad/s, steps walked, and the convergence test `[θ rad, θ̇ rad/s]`.
    ScanGrid {
        /// Starts.
        starts: usize,
        /// θ₀ grid.
        theta: [f64; 3],
        /// dθ₀/dt grid.
        theta_dot: [f64; 3],
        /// Steps each start walks.
        steps: usize,
        /// The convergence tolerance.
        tolerance: [f64; 2],
    },
    /// Every start of the scan lies on φ₀ = 2θ₀, dφ₀/dt = 0.
    ScanOnSlice,
    /// Clicking a cell of the basin map starts the walker from that cell's scanned state,
    /// and a green cell then converges on the page (the page's logic, on every green cell).
    GreenCellsConvergeOnPage,
    /// The inverse-dynamics torques at one configuration depend on the velocities (more than
    /// 1e-6 N·m apart for two velocities) for `case`, or not (within 1e-12 N·m).
    TargetDependsOnVelocity {
        /// The case.
        case: Case,
        /// Whether it does.
        depends: bool,
    },
    /// The fitted policies have `n` basis functions.
    BasisSize(usize),
    /// Slope-modified PF from x0, `steps` steps: every sample lies inside the supports
    /// (ψ defined), and in every step W ≤ ψ(q₀) − min ψ and E max − E(step start) ≤ ψ(q₀) − min ψ.
    PfStepBound(usize),
    /// The slope-modified PF has no ψ and no torque outside its supports (at q = (1, 2) rad).
    PfZeroFarAway,
    /// The page's step-work log samples ψ at `n` nodes per support radius.
    StepWorkResolution(usize),
    /// The page's PoWER settings: batch, elite, episode steps, σ²_start and σ²_end.
    PowerDefaults {
        /// Episodes per iteration.
        batch: usize,
        /// Best kept.
        elite: usize,
        /// Steps per episode.
        horizon: usize,
        /// σ²_start.
        variance: f64,
        /// σ²_end.
        variance_end: f64,
    },
    /// The page's reward pays `step` per step and charges for change, time and torque.
    RewardPaysPerStep(f64),
    /// The page's learning seed.
    PageSeed(u64),
    /// The same seed gives the same returns over 3 iterations; seed + 1 others.
    LearningReproducible,
    /// Every PoWER episode starts from x0.
    EpisodesStartFromX0,
}
