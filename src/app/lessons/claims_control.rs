//! The claims of lessons 5 to 7 (a controller for flat ground, potential
//! fields, learning), each with its words and its check ([`super::claims`]).

use super::claims::{Check, Claim, Place, Property as P, Quantity as Q};
use crate::control::PolicyForm::{Pf, Unconstrained};
use crate::model::Case;
use crate::synthesis::training::BasinOutcome;

const L5: Place = Place::Lesson("controller");
const L6: Place = Place::Lesson("potential-field");
const L7: Place = Place::Lesson("learning");
const HELP: Place = Place::Source("src/app/panels/help.rs");
const ENERGY_FACTS: Place = Place::Source("src/app/views/stride_plots.rs");

const fn value(place: Place, words: &'static [&'static str], q: Q, range: [f64; 2]) -> Claim {
    Claim {
        place,
        words,
        check: Check::Value(q, range),
    }
}

const fn holds(place: Place, words: &'static [&'static str], p: P) -> Claim {
    Claim {
        place,
        words,
        check: Check::Holds(p),
    }
}

/// The noise-free return of the mass-modified PoWER run of `form` at σ² `variance`.
const fn learned(form: crate::control::PolicyForm, variance: f64, iteration: usize) -> Q {
    Q::LearnReturn {
        form,
        variance,
        iteration,
    }
}

/// How much that run's return moved in iteration `iteration`.
const fn moved(variance: f64, iteration: usize) -> Q {
    Q::LearnReturnMove {
        form: Pf,
        variance,
        iteration,
    }
}

/// Zero-return episodes of that run's iteration `iteration`.
const fn zeros(variance: f64, iteration: usize) -> Q {
    Q::LearnZeroTrials {
        form: Pf,
        variance,
        iteration,
    }
}

/// The claims of lessons 5 to 7, one a line.
#[rustfmt::skip]
pub const CONTROL_CLAIMS: &[Claim] = &[
    holds(L5, &["it runs down", "in 2000 steps it does not fall", "smaller steps lose less at impact"], P::RunsDown(2000)),
    value(L5, &["shrinks to 0.010 rad in 200 steps"], Q::ThetaAfter { slope: 0.0, steps: 200, tight: false }, [0.0095, 0.0105]),
    value(L5, &["to 0.0034 rad in 2000"], Q::ThetaAfter { slope: 0.0, steps: 2000, tight: false }, [0.00335, 0.00345]),
    holds(L5, &["its step time settles near 1.21 s"], P::StepTimes { slope: 0.0, steps: [1000, 2000], seconds: [1.205, 1.215] }),
    value(L5, &["0.0028 J in the first step"], Q::ImpactLossOfStep { slope: 0.0, step: 1 }, [0.00275, 0.00285]),
    value(L5, &["2.3e-7 J in the 200th"], Q::ImpactLossOfStep { slope: 0.0, step: 200 }, [2.25e-7, 2.35e-7]),
    value(L5, &["the 82 converged runs"], Q::BasinCount(BasinOutcome::Converged), [82.0, 82.0]),
    value(L5, &["the torques turn gravity on flat ground into gravity on a 0.004 rad slope", "equal virtual gravity towards 0.004 rad to round-off (below 1e-12 N·m)", "the hip's torque only tilts the gravity on the 1 g foot"], Q::VirtualGravityMismatch, [0.0, 1e-12]),
    holds(L5, &["They depend on q alone", "a function of q alone"], P::TargetDependsOnVelocity { case: Case::SlopeModified, depends: false }),
    value(L5, &["reach 0.04 N·m", "give the 0.04 n·m", "its nearly constant 0.04 N·m", "the ankle's 0.04 N·m"], Q::TargetTorqueMax { joint: 0 }, [0.0395, 0.0405]),
    value(L5, &["its nearly constant 0.04 N·m"], Q::TargetTorqueMin { joint: 0 }, [0.039, 0.0405]),
    value(L5, &["at the ankle that is under 1 % of its nearly constant 0.04 N·m"], Q::FitRmsOverTargetMax { joint: 0 }, [0.0, 0.01]),
    value(L5, &["is about 4e-5 N·m", "the hip's 4e-5 N·m"], Q::TargetTorqueMax { joint: 1 }, [3.95e-5, 4.05e-5]),
    value(L5, &["about 4e-5 N·m"], Q::TargetTorqueMin { joint: 1 }, [3.5e-5, 4.05e-5]),
    value(L5, &["less than the fit's error there (1.4e-4 N·m)"], Q::FitRms { case: Case::SlopeModified, form: Pf, joint: 1 }, [1.35e-4, 1.45e-4]),
    value(L5, &["less than the fit's error there"], Q::FitRmsOverTargetMax { joint: 1 }, [1.0, 1e3]),
    value(L5, &["one ψ serves both joints, and the unconstrained form, one fit per joint, matches the hip to 1e-7 N·m"], Q::FitRms { case: Case::SlopeModified, form: Unconstrained, joint: 1 }, [0.0, 1e-7]),
    value(L5, &["the foot's weight gives only m_f g L = 0.01 N·m about the hip"], Q::WeightTorque { hip: true }, [0.00999, 0.01001]),
    value(L5, &["of the hip mass's M g L = 10 N·m"], Q::WeightTorque { hip: false }, [9.99, 10.01]),
    value(L5, &["moving its centre of pressure by τ/n (n: the normal force), about 4 mm"], Q::CentreOfPressureOffset, [0.0035, 0.0045]),
    holds(L5, &["A sum of 50 radial basis functions"], P::BasisSize(50)),
    value(L5, &["an RMS error below 3e-4 N·m", "RMS torque error below 3e-4 N·m"], Q::FitRms { case: Case::SlopeModified, form: Pf, joint: 0 }, [0.0, 3e-4]),
    value(L5, &["an RMS error below 3e-4 N·m", "RMS torque error below 3e-4 N·m"], Q::FitRms { case: Case::SlopeModified, form: Pf, joint: 1 }, [0.0, 3e-4]),
    value(L5, &["wander by a few 1e-3 rad in θ"], Q::PfThetaSpread { from: 10, to: 30 }, [1e-3, 6e-3]),
    value(L6, &["its work since the step's start q₀ is ψ(q₀) − ψ(q)", "agrees with it to 2e-5 J"], Q::PfWorkMinusPotentialDrop(30), [0.0, 2e-5]),
    holds(L6, &["E ≤ E(step start) + ψ(q₀) − min ψ", "each step's work stay under its bound", "as every step of these walks does"], P::PfStepBound(30)),
    value(L6, &["from x0, ψ(q₀) − min ψ = 0.0165 J"], Q::PfStartBound, [0.01645, 0.01655]),
    value(L6, &["max ψ − min ψ = 0.0224 J bounds every step's field work in advance"], Q::PfBudget, [0.02235, 0.02245]),
    value(L6, &["equals the impact loss, 0.0122 J"], Q::PfCycleWork, [0.01215, 0.01225]),
    value(L6, &["over 30 steps from x0 a step's work and its impact loss differ by up to 6.0e-4 j"], Q::PfStepWorkMinusLoss(30), [5.95e-4, 6.05e-4]),
    value(L6, &["on the page they balance over a walk, not step by step", "their totals by less than 1e-4 j"], Q::PfWalkWorkMinusLoss(30), [0.0, 1e-4]),
    value(L6, &["its work in each step equals the impact loss", "the field's work per step equals the impact loss"], Q::PfCycleWorkMinusLoss, [0.0, 1e-6]),
    value(L6, &["over 30 steps from x0 the fitted PF does 0.367 J of work", "0.367 J over 30 steps"], Q::PfWork(30), [0.3665, 0.3675]),
    value(L6, &["max ψ − min ψ = 0.0224 J"], Q::PfBudget, [0.02235, 0.02245]),
    value(L6, &["sixteen times", "the running total passes max ψ − min ψ"], Q::PfWorkOverBudget(30), [16.0, 17.0]),
    holds(L6, &["a normalized sum of 50 basis functions"], P::BasisSize(50)),
    holds(L6, &["it is defined only where a support reaches, and outside all of them there is no torque at all"], P::PfZeroFarAway),
    holds(L6, &["a grid of 40 nodes per support radius"], P::StepWorkResolution(40)),
    value(L6, &["differ by less than 0.001 J"], Q::FormsEnergyMaxDifference, [0.0, 1e-3]),
    holds(L7, &["runs 100 episodes of 10 steps", "the 10 episodes that earned the most", "the page's σ² = 1e-8", "the 10 best of 100 trials", "over the 10 best episodes"], P::PowerDefaults { batch: 100, elite: 10, horizon: 10, variance: 1e-8, variance_end: 1e-13 }),
    holds(L7, &["pays 1 for each step and charges for leaving the reference step, for timing errors and for torque"], P::RewardPaysPerStep(1.0)),
    holds(L7, &["its feet are ten times heavier"], P::FootMassRatio(10.0)),
    holds(L7, &["(0.01 kg, the mass-modified case)"], P::Model(Case::MassModified, [0.0, 0.01, 1.0, 1.0, 10.0])),
    holds(L7, &["torques that depend on the velocities too"], P::TargetDependsOnVelocity { case: Case::MassModified, depends: true }),
    value(L7, &["RMS error at the ankle is 5.6e-4 N·m"], Q::FitRms { case: Case::MassModified, form: Pf, joint: 0 }, [5.55e-4, 5.65e-4]),
    value(L7, &["against 2.3e-4 N·m on the slope-modified walker"], Q::FitRms { case: Case::SlopeModified, form: Pf, joint: 0 }, [2.25e-4, 2.35e-4]),
    value(L7, &["every trial earns a reward"], zeros(1e-8, 1), [0.0, 0.0]),
    value(L7, &["every trial earns a reward"], zeros(1e-8, 2), [0.0, 0.0]),
    value(L7, &["every trial earns a reward"], zeros(1e-8, 3), [0.0, 0.0]),
    holds(L7, &["here the walker is on flat ground and its feet are ten times heavier"], P::Model(Case::MassModified, [0.0, 0.01, 1.0, 1.0, 10.0])),
    value(L7, &["from 4.60 to 5.15"], learned(Pf, 1e-8, 0), [4.595, 4.605]),
    value(L7, &["the first iteration raises the potential field's return from 4.60 to 5.15", "from 4.60 to 5.15 in the first iteration"], learned(Pf, 1e-8, 1), [5.145, 5.155]),
    value(L7, &["the next two move it by a few hundredths"], moved(1e-8, 2), [0.005, 0.05]),
    value(L7, &["the next two move it by a few hundredths"], moved(1e-8, 3), [0.005, 0.05]),
    value(L7, &["stays within a few hundredths of that over the next two"], learned(Pf, 1e-8, 2), [5.10, 5.20]),
    value(L7, &["stays within a few hundredths of that over the next two"], learned(Pf, 1e-8, 3), [5.10, 5.20]),
    value(L7, &["the unconstrained form's rises too"], learned(Unconstrained, 1e-8, 0), [5.17, 5.18]),
    value(L7, &["the unconstrained form's rises too"], learned(Unconstrained, 1e-8, 3), [5.24, 5.25]),
    value(L7, &["at σ² = 1e-6 about half the trials earn nothing"], zeros(1e-6, 1), [40.0, 70.0]),
    value(L7, &["at σ² = 1e-6 about half the trials earn nothing"], zeros(1e-6, 2), [40.0, 70.0]),
    value(L7, &["at σ² = 1e-6 about half the trials earn nothing"], zeros(1e-6, 3), [40.0, 70.0]),
    value(L7, &["the return drops below the first guess"], learned(Pf, 1e-6, 1), [0.0, 4.59]),
    value(L7, &["the return drops below the first guess"], learned(Pf, 1e-6, 2), [0.0, 4.59]),
    value(L7, &["the return drops below the first guess"], learned(Pf, 1e-6, 3), [0.0, 4.59]),
    value(L7, &["at 1e-3 every trial earns nothing"], zeros(1e-3, 1), [100.0, 100.0]),
    value(L7, &["the potential field learns nothing"], learned(Pf, 1e-3, 3), [4.595, 4.605]),
    holds(L7, &["the page's seed 1", "with the page's seed"], P::PageSeed(1)),
    holds(L7, &["the same seed gives the same returns", "another seed gives another curve"], P::LearningReproducible),
    holds(L7, &["Every episode starts from x0 on the same model"], P::EpisodesStartFromX0),
    holds(HELP, &["the mass-modified walker on flat ground with ten times heavier feet", "the mass-modified case (0.01 kg)"], P::Model(Case::MassModified, [0.0, 0.01, 1.0, 1.0, 10.0])),
    holds(HELP, &["the mass-modified walker on flat ground with ten times heavier feet"], P::FootMassRatio(10.0)),
    holds(HELP, &["the slope-modified walker on flat ground"], P::Model(Case::SlopeModified, [0.0, 0.001, 1.0, 1.0, 10.0])),
    value(HELP, &["from about m_f = 0.04 kg on flat ground the fitted controllers walk all 10 steps and earn 0"], Q::FitReturn { form: Pf, foot_mass: 0.04 }, [0.0, 0.0]),
    value(HELP, &["from about m_f = 0.04 kg on flat ground the fitted controllers walk all 10 steps and earn 0"], Q::FitReturn { form: Unconstrained, foot_mass: 0.04 }, [0.0, 0.0]),
    value(HELP, &["from about m_f = 0.04 kg"], Q::FitReturn { form: Pf, foot_mass: 0.03 }, [0.01, 10.0]),
    value(HELP, &["from about m_f = 0.04 kg"], Q::FitReturn { form: Unconstrained, foot_mass: 0.03 }, [0.01, 10.0]),
    value(HELP, &["the fitted torques are round-off, below 1e-9 N·m"], Q::ReferenceFitTorqueMax(Pf), [0.0, 1e-9]),
    value(HELP, &["the fitted torques are round-off, below 1e-9 N·m"], Q::ReferenceFitTorqueMax(Unconstrained), [0.0, 1e-9]),
    holds(HELP, &["100 perturbed 10-step episodes per iteration, the 10 best weighted by return", "σ² from 1e-8 down to 1e-13"], P::PowerDefaults { batch: 100, elite: 10, horizon: 10, variance: 1e-8, variance_end: 1e-13 }),
    value(ENERGY_FACTS, &["on flat ground, over a walk, it replaces what the heel strikes dissipate"], Q::PfWalkWorkMinusLoss(30), [0.0, 1e-4]),
    value(ENERGY_FACTS, &["step by step only on the controlled cycle"], Q::PfCycleWorkMinusLoss, [0.0, 1e-6]),
];
