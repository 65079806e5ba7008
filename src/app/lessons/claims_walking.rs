//! The claims of lessons 1 to 4 (the passive walker, the limit cycle,
//! stability, the basin), each with its words and its check
//! ([`super::claims`]).

use super::claims::{Check, Claim, Part, Place, Property as P, Quantity as Q};
use crate::model::Case;
use crate::synthesis::training::BasinOutcome;

const L1: Place = Place::Lesson("passive-walker");
const L2: Place = Place::Lesson("limit-cycle");
const L3: Place = Place::Lesson("stability");
const L4: Place = Place::Lesson("basin");
const NOTES: Place = Place::Source("src/app/panels/overlays.rs");
const HELP: Place = Place::Source("src/app/panels/help.rs");
const MAP: Place = Place::Source("src/app/views/return_map.rs");
const BASIN_MAP: Place = Place::Source("src/app/views/basin_plot.rs");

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

/// An eigenvalue of the reference cycle's stride map.
const fn eigen(index: usize, part: Part, tight: bool) -> Q {
    Q::Eigenvalue {
        slope: 0.004,
        index,
        part,
        tight,
    }
}

/// θ at heel strike `steps` from x0 on the reference slope.
const fn theta(steps: usize, tight: bool) -> Q {
    Q::ThetaAfter {
        slope: 0.004,
        steps,
        tight,
    }
}

/// |θ_k − θ*| from x0 on the reference slope.
const fn theta_error(k: usize, tight: bool) -> Q {
    Q::ThetaError {
        slope: 0.004,
        k,
        tight,
    }
}

/// Slopes steeper than 0.0080 rad, on a grid of 0.0001 rad, rad.
const STEEP: [f64; 3] = [0.0081, 0.02, 0.0001];

/// From x0 on those slopes the model topples within five steps (tight tolerances).
const TOPPLES: P = P::TopplesFromX0 {
    slopes: STEEP,
    within: 5,
    tight: true,
};

/// From x0 on those slopes the page's walker falls within five steps.
const FALLS: P = P::FallsFromX0 {
    slopes: STEEP,
    within: 5,
};

/// The claims of lessons 1 to 4, one a line.
#[rustfmt::skip]
pub const WALKING_CLAIMS: &[Claim] = &[
    holds(L1, &["two straight legs of 1 m hinge at a 1 kg hip", "a point mass of 1 g", "gravity is g = 10 m/s²", "0.004 rad here", "legs of 1 m", "1 kg point mass at the hip", "1 g point mass at each foot, with g = 10 m/s²"], P::Model(Case::Reference, [0.004, 0.001, 1.0, 1.0, 10.0])),
    value(L1, &["at x0, E = 10.0107 J"], Q::EnergyAtX0(0.004), [10.01065, 10.01075]),
    value(L1, &["of which T is 0.122 J"], Q::KineticAtX0(0.004), [0.1215, 0.1225]),
    value(L1, &["stays level through a step", "less than 1e-5 J a step"], Q::StanceEnergyDrift { slope: 0.004, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["on any slope"], Q::StanceEnergyDrift { slope: 0.0, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["on any slope"], Q::StanceEnergyDrift { slope: 0.008, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["0.0122 J a step on this slope's cycle", "0.0122 J and 1.22 mm are the cycle's values on 0.004 rad"], Q::CycleImpactLoss(0.004), [0.01215, 0.01225]),
    value(L1, &["1.22 mm lower than the last"], Q::CycleDrop(0.004), [1.215e-3, 1.225e-3]),
    value(L1, &["on its cycle, losing height pays for the heel strike", "the two are equal in every step", "m g h, equals the kinetic energy lost at heel strike", "m g h = kinetic energy lost at heel strike"], Q::CycleEnergyImbalance(0.004), [0.0, 1e-5]),
    value(L1, &["starts every step at the same value"], Q::CycleStartEnergyChange(0.004), [0.0, 1e-8]),
    value(L1, &["changes by 3.5e-5 J in the first step"], Q::FirstStartEnergyChange(0.004), [3.45e-5, 3.55e-5]),
    holds(L1, &["keeps taking smaller and smaller steps"], P::RunsDown(2000)),
    holds(L1, &["uphill it falls back: within 20 steps a step no longer carries the hip over the stance foot, and the walker rolls back"], P::FallsBackFromX0 { slopes: [-0.01, -0.0001, 0.0001], within: 20 }),
    holds(L1, &["steeper than 0.0080 rad"], P::WalksFromX0 { slope: 0.008, steps: 200 }),
    holds(L1, &["steeper than 0.0080 rad, started from x0, it falls within five steps", "its swing foot never gets back in front (in this model it passes through the ground), so no heel strike comes and the walker topples forward until its stance foot leaves the ground", "on a grid of 0.0001 rad"], TOPPLES),
    holds(L1, &["steeper than 0.0080 rad, started from x0, it falls within five steps", "on a grid of 0.0001 rad"], FALLS),
    holds(L1, &["at the thesis' tolerances the walker from x0 takes as many steps as at tight tolerances on every slope from 0.0081 to 0.0200 rad (grid 0.0001 rad)"], P::SameStepsAsTight { slopes: STEEP, within: 5 }),
    value(L1, &["on some its swing foot comes above ground in front only briefly before the heel strike", "on 0.0185 rad 0.09 s before it"], Q::RiseToHeelStrike(0.0185), [0.085, 0.095]),
    holds(L1, &["less than the page's largest integrator step (0.16 s)"], P::LargestIntegratorStep(0.16)),
    holds(L1, &["from x0 on 0.010 rad it falls in its third step", "its swing foot never gets back in front (in this model it passes through the ground), so no heel strike comes and it topples forward"], P::TopplesFromX0 { slopes: [0.01, 0.01, 0.0001], within: 3, tight: false }),
    holds(L1, &["from x0 on 0.010 rad it falls in its third step"], P::TopplesFromX0 { slopes: [0.01, 0.01, 0.0001], within: 3, tight: true }),
    holds(L1, &["from x0 on 0.010 rad it falls in its third step"], P::WalksFromX0 { slope: 0.01, steps: 2 }),
    value(L1, &["on 0.010 rad the normal force on the stance foot reaches zero near θ = −0.83 rad"], Q::NormalForceZeroTheta(0.01), [-0.835, -0.825]),
    value(L1, &["where l (dθ/dt)² ≈ g cos θ", "the hip needs more centripetal force than gravity gives along the leg"], Q::CentripetalOverGravity(0.01), [0.98, 1.0]),
    value(L1, &["it records the lift-off later, near θ = −1.16 rad"], Q::RecordedFallTheta(0.01), [-1.17, -1.155]),
    holds(L1, &["started near its own cycle, it walks on that slope too", "near its own cycle the walker walks on steeper slopes"], P::WalksNearCycle { slope: 0.01, strides: 200 }),
    holds(L1, &["near its own cycle the walker walks on steeper slopes"], P::StableOn([0.0081, 0.0149, 0.0001])),
    holds(L2, &["positive while the hip is behind the stance foot", "from about +0.15 rad to about −0.15 rad", "dθ/dt is negative all the way", "from about −0.15 back to about +0.15 rad"], P::ThetaSweep { slope: 0.004, steps: 20, start: [0.15, 0.16], end: [-0.16, -0.15] }),
    holds(L2, &["this one is stable: motions near it approach it", "this limit cycle is stable: it attracts the motions near it"], P::StableOn([0.004, 0.004, 0.0001])),
    holds(L2, &["a size of −0.05 makes |dθ/dt| 5 % larger (faster)", "size −0.05 makes |dθ/dt| 5 % larger (faster)"], P::PushFactor { size: -0.05, factor: 1.05 }),
    holds(L2, &["+0.05 makes |dθ/dt| 5 % smaller"], P::PushFactor { size: 0.05, factor: 0.95 }),
    value(L2, &["adds 0.0125 J of kinetic energy"], Q::PushEnergy(-0.05), [0.01245, 0.01255]),
    value(L2, &["about what one heel strike takes"], Q::CycleImpactLoss(0.004), [0.0120, 0.0130]),
    holds(L2, &["−0.05 still walks 10 steps", "from x0 over 10 steps, on a grid of 0.01"], P::PushedWalks { size: -0.05, walks: true }),
    holds(L2, &["−0.052 already falls"], P::PushedWalks { size: -0.052, walks: false }),
    value(L2, &["it is close to the edge", "bisection puts its edges at −0.0515 and +0.0202"], Q::PushBoundary { negative: true, from_cycle: false }, [-0.05155, -0.05145]),
    value(L2, &["bisection puts its edges at −0.0515 and +0.0202"], Q::PushBoundary { negative: false, from_cycle: false }, [0.02015, 0.02025]),
    value(L2, &["from the cycle the faster edge is at −0.0515 too"], Q::PushBoundary { negative: true, from_cycle: true }, [-0.05155, -0.05145]),
    holds(L2, &["+0.02 still walks and +0.03 falls"], P::PushedWalks { size: 0.02, walks: true }),
    holds(L2, &["+0.02 still walks and +0.03 falls"], P::PushedWalks { size: 0.03, walks: false }),
    holds(L2, &["from the 10th step after the push on, the walker's heel strikes are back within 0.002 rad of the cycle's"], P::RecoversFromPush { size: -0.05, from: 10, to: 100 }),
    holds(L2, &["within 0.002 rad in θ and 0.01 rad/s in dθ/dt at a heel strike"], P::OnCycleTolerance([0.002, 0.01])),
    value(L3, &["0.222 ± 0.583i and about 0", "eigenvalues 0.222 ± 0.583i"], eigen(0, Part::Re, false), [0.2215, 0.2225]),
    value(L3, &["0.222 ± 0.583i and about 0", "eigenvalues 0.222 ± 0.583i"], eigen(0, Part::Im, false), [0.5825, 0.5835]),
    value(L3, &["0.222 ± 0.583i and about 0", "below 1e-6 in size"], eigen(2, Part::Abs, false), [0.0, 1e-6]),
    value(L3, &["0.2221 ± 0.5830i"], eigen(0, Part::Re, true), [0.22205, 0.22215]),
    value(L3, &["0.2221 ± 0.5830i"], eigen(0, Part::Im, true), [0.58295, 0.58305]),
    value(L3, &["|λ|max ≈ 0.62 per step", "about 0.62 per step", "inside the unit circle"], eigen(0, Part::Abs, false), [0.615, 0.625]),
    value(L3, &["against |λ|max = 0.624"], eigen(0, Part::Abs, true), [0.6235, 0.6245]),
    value(L3, &["over 25 strides at tight tolerances the average rate is 0.627"], Q::AverageErrorRate { slope: 0.004, strides: 25 }, [0.6265, 0.6275]),
    holds(L3, &["the average rate lim |x_k − x*|^{1/k} is |λ|max", "the per-step ratio keeps oscillating"], P::RateIsLambdaMax { slope: 0.004, strides: 25 }),
    value(L3, &["0.153400, 0.153423"], theta(0, false), [0.1533995, 0.1534005]),
    value(L3, &["0.153400, 0.153423"], theta(1, false), [0.1534225, 0.1534235]),
    value(L3, &["0.153423, 0.153291"], theta(2, false), [0.1532905, 0.1532915]),
    value(L3, &["0.153291, 0.153222"], theta(3, false), [0.1532215, 0.1532225]),
    value(L3, &["0.153222, 0.153243 rad"], theta(4, false), [0.1532425, 0.1532435]),
    value(L3, &["it reads 0.153426, 0.153291"], theta(1, true), [0.1534255, 0.1534265]),
    value(L3, &["0.153426, 0.153291, 0.153219"], theta(2, true), [0.1532905, 0.1532915]),
    value(L3, &["0.153291, 0.153219, 0.153240 rad after x0"], theta(3, true), [0.1532185, 0.1532195]),
    value(L3, &["0.153219, 0.153240 rad after x0"], theta(4, true), [0.1532395, 0.1532405]),
    value(L3, &["grows from 1.30e-4 to 1.56e-4 rad in the first step"], theta_error(0, true), [1.295e-4, 1.305e-4]),
    value(L3, &["grows from 1.30e-4 to 1.56e-4 rad in the first step"], theta_error(1, true), [1.555e-4, 1.565e-4]),
    value(L3, &["θ* = 0.153272 rad"], Q::FixedPointTheta(0.004), [0.1532715, 0.1532725]),
    holds(L3, &["θ_k alone does not fix θ_k+1", "the points do not lie on one curve"], P::ThetaDoesNotFixNext { slope: 0.004, strides: 12 }),
    holds(L3, &["they circle in towards θ*", "turn the error as they shrink it"], P::ThetaErrorTurns { slope: 0.004, strides: 8, n: 2 }),
    value(L3, &["from 1.3e-4 to 1.5e-4 rad"], theta_error(0, false), [1.25e-4, 1.35e-4]),
    value(L3, &["from 1.3e-4 to 1.5e-4 rad"], theta_error(1, false), [1.45e-4, 1.55e-4]),
    value(L3, &["both rates multiplied by √(l/g) = 0.32 s, so that all three are angles in rad"], Q::ConvergenceTimeScale, [0.315, 0.325]),
    holds(L3, &["both rates multiplied by √(l/g) = 0.32 s"], P::TimeScaleIsLegOverGravity),
    value(L3, &["it grows in 10 of the first 25 strides"], Q::GrowingStrides { slope: 0.004, strides: 25 }, [10.0, 10.0]),
    value(L3, &["×3.4 from k = 2 to k = 3"], Q::DistanceGrowth { slope: 0.004, k: 2 }, [3.35, 3.45]),
    value(L3, &["the points zigzag around a line of slope log 0.62", "on average the distance shrinks by |λ|max ≈ 0.62 per step", "on average the whole error shrinks by about 0.62 per step"], Q::MeanErrorFactor { slope: 0.004, strides: 25 }, [0.615, 0.625]),
    holds(L3, &["between 0.0135 and 0.0136 rad the complex pair meets the real axis"], P::ComplexPair { slope: 0.0135, complex: true }),
    holds(L3, &["between 0.0135 and 0.0136 rad the complex pair meets the real axis", "splits into two real eigenvalues"], P::ComplexPair { slope: 0.0136, complex: false }),
    value(L3, &["two real eigenvalues near −0.55"], Q::Eigenvalue { slope: 0.0136, index: 0, part: Part::Re, tight: false }, [-0.57, -0.53]),
    value(L3, &["two real eigenvalues near −0.55"], Q::Eigenvalue { slope: 0.0136, index: 1, part: Part::Re, tight: false }, [-0.57, -0.53]),
    holds(L3, &["between 0.0149 and 0.0150 rad one of them passes −1", "one of them passes −1 between 0.0149 and 0.0150 rad"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(L3, &["a long and a short step, period two"], P::SettlesWithPeriod { slope: 0.016, period: 2, strides: 3000 }),
    holds(L3, &["period four and eight", "walks of 3000 strides started near the cycle, on a grid of 0.0001 rad"], P::SettlesWithPeriod { slope: 0.0176, period: 4, strides: 3000 }),
    holds(L3, &["period four and eight"], P::SettlesWithPeriod { slope: 0.0181, period: 8, strides: 3000 }),
    holds(L3, &["then irregular steps"], P::NoShortPeriod { slope: 0.0185, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::WalksNearCycle { slope: 0.0189, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::FallsNearCycle { slope: 0.019, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::FallsNearCycle { slope: 0.02, strides: 3000 }),
    holds(L3, &["from x0 it falls already beyond 0.0080 rad"], TOPPLES),
    holds(L3, &["from x0 it falls already beyond 0.0080 rad"], FALLS),
    holds(L3, &["the walker restarts near the cycle after a fall"], P::StabilityLessonRestarts),
    holds(L4, &["tries 1281 start states", "θ₀ from 0.1 to 0.2 rad and dθ₀/dt from −0.68 to −0.38 rad/s, in steps of 0.005", "walks 10 steps", "after 10 steps, within 0.001 rad and 0.01 rad/s of the cycle", "not converged within 10 steps", "did not converge within 10 steps", "within 0.001 rad and 0.01 rad/s of the cycle after 10 steps", "0.005 rad by 0.005 rad/s"], P::ScanGrid { starts: 1281, theta: [0.1, 0.2, 0.005], theta_dot: [-0.68, -0.38, 0.005], steps: 10, tolerance: [0.001, 0.01] }),
    holds(L4, &["always with φ₀ = 2θ₀ and dφ₀/dt = 0", "2-d slice (dφ₀/dt = 0)", "a 2-d slice (dφ/dt = 0)"], P::ScanOnSlice),
    value(L4, &["of the 1281 starts, 82 converge, 11 walk without converging and 1188 fall"], Q::BasinCount(BasinOutcome::Converged), [82.0, 82.0]),
    value(L4, &["of the 1281 starts, 82 converge, 11 walk without converging and 1188 fall"], Q::BasinCount(BasinOutcome::Walked), [11.0, 11.0]),
    value(L4, &["of the 1281 starts, 82 converge, 11 walk without converging and 1188 fall"], Q::BasinCount(BasinOutcome::Fell), [1188.0, 1188.0]),
    value(L4, &["all 11 starts that walk without converging reach the cycle within 20 steps", "all 11 such starts of this scan reach the cycle within 20 steps"], Q::YellowConvergedAfter(20), [11.0, 11.0]),
    value(L4, &["dφ/dt = −0.0231 rad/s, is not on it"], Q::X0PhiDot, [-0.02315, -0.02305]),
    holds(L4, &["the walker starts from that cell's scanned state", "a converged cell converges on the page exactly as in the scan"], P::GreenCellsConvergeOnPage),
    holds(NOTES, &["stable period-one gait on every slope from 0.0001 to 0.0149 rad (in steps of 0.0001 rad)"], P::StableOn([0.0001, 0.0149, 0.0001])),
    holds(NOTES, &["between 0.0149 and 0.0150 rad an eigenvalue of the stride map passes −1"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(NOTES, &["steeper slopes give period four and eight"], P::SettlesWithPeriod { slope: 0.0176, period: 4, strides: 3000 }),
    holds(NOTES, &["steeper slopes give period four and eight"], P::SettlesWithPeriod { slope: 0.0181, period: 8, strides: 3000 }),
    holds(NOTES, &["then irregular steps"], P::NoShortPeriod { slope: 0.0185, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.019, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.0195, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.02, strides: 3000 }),
    holds(NOTES, &["from x0 the walker falls on any slope steeper than 0.0080 rad"], TOPPLES),
    holds(NOTES, &["from x0 the walker falls on any slope steeper than 0.0080 rad"], FALLS),
    holds(NOTES, &["its steps shrink but it does not fall in 2000 steps"], P::RunsDown(2000)),
    holds(NOTES, &["with m_f = 0.001 kg the passive walker", "two rigid massless legs of length l = 1 m, a point mass m_h = 1 kg at the hip and a point mass m_f at each foot (0.001 kg here", "g = 10 m/s²"], P::Model(Case::Reference, [0.004, 0.001, 1.0, 1.0, 10.0])),
    holds(NOTES, &["a step without a heel strike within 1.6 s"], P::StepTimeLimit(1.6)),
    value(HELP, &["survives pushes on dθ/dt from −0.05 (the thesis' table 1) to +0.02 (our own test)"], Q::PushBoundary { negative: true, from_cycle: false }, [-0.06, -0.05]),
    value(HELP, &["to +0.02 (our own test)"], Q::PushBoundary { negative: false, from_cycle: false }, [0.02, 0.03]),
    holds(HELP, &["and −0.052 already falls"], P::PushedWalks { size: -0.052, walks: false }),
    holds(HELP, &["−0.05 makes |dθ/dt| 5 % larger (faster)"], P::PushFactor { size: -0.05, factor: 1.05 }),
    value(HELP, &["the potential energy lost per step equals the kinetic energy the heel strike takes"], Q::CycleEnergyImbalance(0.004), [0.0, 1e-5]),
    holds(HELP, &["passive walker runs down"], P::RunsDown(2000)),
    holds(HELP, &["reference slope 0.004 rad", "(γ = 0.004, m_f = 0.001)"], P::Model(Case::Reference, [0.004, 0.001, 1.0, 1.0, 10.0])),
    holds(MAP, &["between 0.0149 and 0.0150 rad"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(MAP, &["θ_k alone does not fix θ_k+1"], P::ThetaDoesNotFixNext { slope: 0.004, strides: 12 }),
    holds(BASIN_MAP, &["start states with φ = 2θ₀, dφ/dt = 0"], P::ScanOnSlice),
    holds(HELP, &["x0 = (0.1534, 0.3068, −0.4942, −0.0231)"], P::StartState([0.1534, 0.3068, -0.4942, -0.0231])),
    holds(BASIN_MAP, &["within 0.001 rad and 0.01 rad/s of the limit cycle after 10 steps", "have not converged within 10 steps", "reaches the cycle within 10 steps", "walks, not settled within 10 steps"], P::ScanGrid { starts: 1281, theta: [0.1, 0.2, 0.005], theta_dot: [-0.68, -0.38, 0.005], steps: 10, tolerance: [0.001, 0.01] }),
];
