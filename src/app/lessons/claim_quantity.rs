//! The numbers a lesson claim measures ([`Quantity`]); a claim gives the
//! range its text's rounded figure stands for ([`super::claims::Check`]).

use crate::control::PolicyForm;
use crate::model::Case;
use crate::synthesis::training::BasinOutcome;

/// A number the simulation measures. "From x0" walks the passive walker
/// from the thesis' start state at the thesis' tolerances; "the cycle" is
/// the passive period-one fixed point at the same tolerances.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Quantity {
    /// The cycle's impact loss at `slope` (rad), J.
    CycleImpactLoss(f64),
    /// How much lower each new stance foot is on the cycle at `slope`: step
    /// length × sin γ, m.
    CycleDrop(f64),
    /// |m g h − impact loss| on the cycle at `slope` (m: total mass), J.
    CycleEnergyImbalance(f64),
    /// The largest |E(k+1) − E(k)| at the steps' starts over 5 steps from the cycle at `slope`, J.
    CycleStartEnergyChange(f64),
    /// |E(2) − E(1)| at the first two steps' starts from x0 at `slope`, J.
    FirstStartEnergyChange(f64),
    /// E = V + T at x0 at `slope`, V measured from the stance foot, J.
    EnergyAtX0(f64),
    /// T at x0 at `slope`, J.
    KineticAtX0(f64),
    /// From x0 at `slope`, in the step that falls: θ where the stance foot's
    /// normal force first reaches 0 (sampled every 0.5 ms), rad.
    NormalForceZeroTheta(f64),
    /// The same point: L θ̇² / (g cos θ), the centripetal acceleration the
    /// hip needs over what gravity gives along the leg.
    CentripetalOverGravity(f64),
    /// From x0 at `slope`: θ of the state the page records the fall at, rad.
    RecordedFallTheta(f64),
    /// From x0 at `slope`, in the last step before the fall (tight
    /// tolerances, sampled every 1 ms): the time from the swing foot's last
    /// coming above ground in front (θ < 0) to the heel strike, s.
    RiseToHeelStrike(f64),
    /// The largest E max − E min within one step over `steps` steps from x0 at `slope`, J.
    StanceEnergyDrift {
        /// Slope γ, rad.
        slope: f64,
        /// Steps walked.
        steps: usize,
    },
    /// θ at the heel strike after `steps` steps from x0 at `slope`, rad (0: x0 itself).
    ThetaAfter {
        /// Slope γ, rad.
        slope: f64,
        /// Steps walked.
        steps: usize,
        /// Tight tolerances (rtol 1e-10) instead of the thesis'.
        tight: bool,
    },
    /// The impact loss of step `step` (1-based) from x0 at `slope`, J.
    ImpactLossOfStep {
        /// Slope γ, rad.
        slope: f64,
        /// The step, 1-based.
        step: usize,
    },
    /// θ* of the cycle at `slope`, rad.
    FixedPointTheta(f64),
    /// An eigenvalue of the cycle's stride map (sorted by size, largest
    /// first; of a pair the one with positive imaginary part first).
    Eigenvalue {
        /// Slope γ, rad.
        slope: f64,
        /// Its index.
        index: usize,
        /// Which number of it.
        part: Part,
        /// Tight tolerances (rtol 1e-10) instead of the thesis'.
        tight: bool,
    },
    /// |θ_k − θ*| at heel strike `k` from x0 at `slope`, rad.
    ThetaError {
        /// Slope γ, rad.
        slope: f64,
        /// The heel strike (0: x0).
        k: usize,
        /// Walk and cycle at tight tolerances (rtol 1e-10) instead of the thesis'.
        tight: bool,
    },
    /// The convergence plot's distance from x0 at `slope`
    /// ([`super::convergence::distance`]): |x_k+1 − x*| over |x_k − x*|.
    DistanceGrowth {
        /// Slope γ, rad.
        slope: f64,
        /// The heel strike k (0: x0).
        k: usize,
    },
    /// The number of the first `strides` strides from x0 at `slope` in
    /// which that distance grows.
    GrowingStrides {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// [`super::convergence::TIME_SCALE_S`], s.
    ConvergenceTimeScale,
    /// The average rate (|x_n − x*| / |x_0 − x*|)^{1/n} of that distance
    /// over `strides` = n strides from x0 at `slope`, tight tolerances.
    AverageErrorRate {
        /// Slope γ, rad.
        slope: f64,
        /// Strides.
        strides: usize,
    },
    /// The mean factor per step of |x_k − x*| over `strides` strides from x0
    /// at `slope` ([`super::convergence::mean_factor`]).
    MeanErrorFactor {
        /// Slope γ, rad.
        slope: f64,
        /// Strides fitted.
        strides: usize,
    },
    /// The θ̇-push boundary of the passive walker from x0 at γ = 0.004 over
    /// 10 steps (the thesis' robustness test): the most negative (true) or
    /// most positive push that still walks.
    PushBoundary {
        /// The negative (faster) side.
        negative: bool,
        /// From the cycle instead of x0.
        from_cycle: bool,
    },
    /// The kinetic energy a push of `size` adds at x0 at γ = 0.004, J.
    PushEnergy(f64),
    /// The number of basin-scan starts with this outcome.
    BasinCount(BasinOutcome),
    /// The number of not-converged ("yellow") starts that are within the
    /// scan's tolerance of the cycle after `steps` steps.
    YellowConvergedAfter(usize),
    /// x0's dφ/dt, rad/s.
    X0PhiDot,
    /// The fit's RMS torque error at a joint (0 ankle, 1 hip), N·m.
    FitRms {
        /// The case fitted for.
        case: Case,
        /// The form.
        form: PolicyForm,
        /// 0 ankle, 1 hip.
        joint: usize,
    },
    /// The largest |τ| at a joint (0 ankle, 1 hip) of the slope-modified
    /// inverse-dynamics torques, N·m.
    TargetTorqueMax {
        /// 0 ankle, 1 hip.
        joint: usize,
    },
    /// The least |τ| at a joint (0 ankle, 1 hip) of the slope-modified
    /// inverse-dynamics torques, N·m.
    TargetTorqueMin {
        /// 0 ankle, 1 hip.
        joint: usize,
    },
    /// The weight's torque about a joint at a leg's length, slope-modified
    /// model: m_f g L about the hip, M g L (the hip mass) about the stance foot, N·m.
    WeightTorque {
        /// About the hip (else the stance foot).
        hip: bool,
    },
    /// The slope-modified PF fit's RMS error at a joint over the largest
    /// |τ| of its target there ([`Self::FitRms`] over [`Self::TargetTorqueMax`]).
    FitRmsOverTargetMax {
        /// 0 ankle, 1 hip.
        joint: usize,
    },
    /// The largest |τ_ankle| / N over the slope-modified training samples
    /// (N: the stance foot's normal force there): how far a foot's centre
    /// of pressure would have to move to give that torque, m.
    CentreOfPressureOffset,
    /// The largest |τ_inverse dynamics − τ_virtual gravity(0.004)| over the
    /// training samples, slope-modified case, N·m.
    VirtualGravityMismatch,
    /// Slope-modified PF from x0, `steps` steps: the total work, J.
    PfWork(usize),
    /// The slope-modified PF's max ψ − min ψ, J.
    PfBudget,
    /// [`Self::PfWork`] over [`Self::PfBudget`].
    PfWorkOverBudget(usize),
    /// The slope-modified PF's ψ(q₀) − min ψ at x0's q₀, J.
    PfStartBound,
    /// Slope-modified PF from x0, `steps` steps: the largest |W − impact loss| of a step, J.
    PfStepWorkMinusLoss(usize),
    /// The same walk: |Σ W − Σ impact loss| over all its steps, J.
    PfWalkWorkMinusLoss(usize),
    /// Slope-modified PF from x0, `steps` steps: the largest |W − (ψ(q₀) − ψ(q_end))| of a step, J.
    PfWorkMinusPotentialDrop(usize),
    /// The slope-modified PF cycle at tight tolerances: its work per step, J.
    PfCycleWork,
    /// The same cycle: |work − impact loss|, J.
    PfCycleWorkMinusLoss,
    /// Slope-modified PF from x0: the spread (max − min) of θ at heel strike over steps `[from, to)`, rad.
    PfThetaSpread {
        /// First step.
        from: usize,
        /// One past the last.
        to: usize,
    },
    /// The largest |τ| of the reference case's fit of `form` over the training samples' q, N·m.
    ReferenceFitTorqueMax(PolicyForm),
    /// |E max of the first step from x0, PF − unconstrained|, slope-modified fits, J.
    FormsEnergyMaxDifference,
    /// PoWER from the mass-modified fit with the page's settings, variance σ² and seed: the
    /// noise-free return after `iteration` iterations (0: the fit).
    LearnReturn {
        /// The form.
        form: PolicyForm,
        /// σ²_start (σ²_end = σ²_start × 1e-5, as the page's slider sets it).
        variance: f64,
        /// Iterations done.
        iteration: usize,
    },
    /// The same run: |return after `iteration` − return after `iteration` − 1|.
    LearnReturnMove {
        /// The form.
        form: PolicyForm,
        /// σ²_start.
        variance: f64,
        /// Iterations done, ≥ 1.
        iteration: usize,
    },
    /// The noise-free return (the page's episode and reward) of the fit of
    /// `form` for flat ground with feet of `foot_mass` kg, whose walker
    /// must complete the episode's 10 steps (else the claim fails).
    FitReturn {
        /// The form.
        form: PolicyForm,
        /// Foot mass m_f, kg.
        foot_mass: f64,
    },
    /// The same run: the number of zero-return episodes in iteration `iteration`'s batch.
    LearnZeroTrials {
        /// The form.
        form: PolicyForm,
        /// σ²_start.
        variance: f64,
        /// The iteration, 1-based.
        iteration: usize,
    },
}

/// A part of a complex number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    /// Real part.
    Re,
    /// Imaginary part.
    Im,
    /// Modulus.
    Abs,
}
