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

/// The claims of lessons 1 to 4, one a line.
#[rustfmt::skip]
pub const WALKING_CLAIMS: &[Claim] = &[
    holds(L1, &["a 1 kg hip", "a point mass of 1 g", "0.004 rad here", "legs of 1 m", "1 kg point mass at the hip", "1 g point mass at each foot"], P::Model(Case::Reference, [0.004, 0.001, 1.0, 1.0])),
    value(L1, &["stays level through a step", "less than 1e-5 J a step"], Q::StanceEnergyDrift { slope: 0.004, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["on any slope"], Q::StanceEnergyDrift { slope: 0.0, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["on any slope"], Q::StanceEnergyDrift { slope: 0.008, steps: 40 }, [0.0, 1e-5]),
    value(L1, &["0.0122 J a step on this slope's cycle", "0.0122 J and 1.22 mm are the cycle's values on 0.004 rad"], Q::CycleImpactLoss(0.004), [0.01215, 0.01225]),
    value(L1, &["1.22 mm lower than the last"], Q::CycleDrop(0.004), [1.215e-3, 1.225e-3]),
    value(L1, &["the two are equal in every step", "m g h, equals the kinetic energy lost at heel strike", "m g h = kinetic energy lost at heel strike"], Q::CycleEnergyImbalance(0.004), [0.0, 1e-5]),
    value(L1, &["starts every step at the same value"], Q::CycleStartEnergyChange(0.004), [0.0, 1e-8]),
    value(L1, &["changes by 3.5e-5 J in the first step"], Q::FirstStartEnergyChange(0.004), [3.45e-5, 3.55e-5]),
    holds(L1, &["keeps taking smaller and smaller steps"], P::RunsDown(2000)),
    holds(L1, &["within 20 steps it no longer reaches its next heel strike"], P::FallsFromX0 { slopes: [-0.01, -0.0001, 0.0001], within: 20, reason: "timeout" }),
    holds(L1, &["steeper than 0.0080 rad"], P::WalksFromX0 { slope: 0.008, steps: 200 }),
    holds(L1, &["steeper than 0.0080 rad, started from x0, it falls within five steps", "its stance foot lifts off the ground", "on a grid of 0.0001 rad"], P::FallsFromX0 { slopes: [0.0081, 0.02, 0.0001], within: 5, reason: "liftoff" }),
    holds(L1, &["from x0 on 0.010 rad its stance foot lifts off the ground within four steps"], P::FallsFromX0 { slopes: [0.01, 0.01, 0.0001], within: 4, reason: "liftoff" }),
    holds(L1, &["started near its own cycle, it walks on that slope too", "near its own cycle the walker walks on steeper slopes"], P::WalksNearCycle { slope: 0.01, strides: 200 }),
    holds(L1, &["near its own cycle the walker walks on steeper slopes"], P::StableOn([0.0081, 0.0149, 0.0001])),
    holds(L2, &["positive while the hip is behind the stance foot", "from about +0.15 rad to about −0.15 rad", "dθ/dt is negative all the way", "from about −0.15 back to about +0.15 rad"], P::ThetaSweep { slope: 0.004, steps: 20, start: [0.15, 0.16], end: [-0.16, -0.15] }),
    holds(L2, &["a size of −0.05 makes dθ/dt 5 % larger", "dθ/dt 5 % larger (size −0.05)"], P::PushFactor { size: -0.05, factor: 1.05 }),
    holds(L2, &["+0.05 makes it 5 % smaller"], P::PushFactor { size: 0.05, factor: 0.95 }),
    value(L2, &["pushes from −0.05 to +0.02 still walk 10 steps", "from x0 over 10 steps, on a grid of 0.01"], Q::PushBoundary { negative: true }, [-0.06, -0.05]),
    value(L2, &["pushes from −0.05 to +0.02 still walk 10 steps", "on a grid of 0.01"], Q::PushBoundary { negative: false }, [0.02, 0.03]),
    holds(L2, &["−0.06 and +0.03 make the walker fall"], P::PushedWalks { size: -0.06, walks: false }),
    holds(L2, &["−0.06 and +0.03 make the walker fall"], P::PushedWalks { size: 0.03, walks: false }),
    holds(L2, &["from the 10th step after the push on, the walker's heel strikes are back within 0.002 rad of the cycle's"], P::RecoversFromPush { size: -0.05, from: 10, to: 100 }),
    holds(L2, &["within 0.002 rad in θ and 0.01 rad/s in dθ/dt at a heel strike"], P::OnCycleTolerance([0.002, 0.01])),
    value(L3, &["0.222 ± 0.583i and about 0", "eigenvalues 0.222 ± 0.583i"], eigen(0, Part::Re, false), [0.2215, 0.2225]),
    value(L3, &["0.222 ± 0.583i and about 0", "eigenvalues 0.222 ± 0.583i"], eigen(0, Part::Im, false), [0.5825, 0.5835]),
    value(L3, &["0.222 ± 0.583i and about 0", "below 1e-6 in size"], eigen(2, Part::Abs, false), [0.0, 1e-6]),
    value(L3, &["0.2221 ± 0.5830i"], eigen(0, Part::Re, true), [0.22205, 0.22215]),
    value(L3, &["0.2221 ± 0.5830i"], eigen(0, Part::Im, true), [0.58295, 0.58305]),
    value(L3, &["|λ|max ≈ 0.62 per step", "about 0.62 per step", "inside the unit circle"], eigen(0, Part::Abs, false), [0.615, 0.625]),
    value(L3, &["0.153400, 0.153423"], Q::ThetaAfter { slope: 0.004, steps: 0 }, [0.1533995, 0.1534005]),
    value(L3, &["0.153400, 0.153423"], Q::ThetaAfter { slope: 0.004, steps: 1 }, [0.1534225, 0.1534235]),
    value(L3, &["0.153423, 0.153291"], Q::ThetaAfter { slope: 0.004, steps: 2 }, [0.1532905, 0.1532915]),
    value(L3, &["0.153291, 0.153222"], Q::ThetaAfter { slope: 0.004, steps: 3 }, [0.1532215, 0.1532225]),
    value(L3, &["0.153222, 0.153243 rad"], Q::ThetaAfter { slope: 0.004, steps: 4 }, [0.1532425, 0.1532435]),
    value(L3, &["θ* = 0.153272 rad"], Q::FixedPointTheta(0.004), [0.1532715, 0.1532725]),
    holds(L3, &["θ_k alone does not fix θ_k+1", "the points do not lie on one curve"], P::ThetaDoesNotFixNext(0.004)),
    holds(L3, &["they circle in towards θ*", "turn the error as they shrink it"], P::ThetaErrorTurns { slope: 0.004, strides: 8, n: 2 }),
    value(L3, &["grow from 1.3e-4 to 1.5e-4 rad", "from 1.3e-4 to 1.5e-4 rad in the first step"], Q::ThetaError { slope: 0.004, k: 0 }, [1.25e-4, 1.35e-4]),
    value(L3, &["grow from 1.3e-4 to 1.5e-4 rad", "from 1.3e-4 to 1.5e-4 rad in the first step"], Q::ThetaError { slope: 0.004, k: 1 }, [1.45e-4, 1.55e-4]),
    value(L3, &["on average it shrinks by |λ|max ≈ 0.62 per step", "line of slope log 0.62"], Q::MeanErrorFactor { slope: 0.004, strides: 25 }, [0.57, 0.67]),
    holds(L3, &["between 0.0149 and 0.0150 rad one of them passes −1"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(L3, &["a long and a short step, period two"], P::SettlesWithPeriod { slope: 0.016, period: 2, strides: 3000 }),
    holds(L3, &["period four and eight", "walks of 3000 strides started near the cycle, on a grid of 0.0001 rad"], P::SettlesWithPeriod { slope: 0.0176, period: 4, strides: 3000 }),
    holds(L3, &["period four and eight"], P::SettlesWithPeriod { slope: 0.0181, period: 8, strides: 3000 }),
    holds(L3, &["then irregular steps"], P::NoShortPeriod { slope: 0.0185, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::WalksNearCycle { slope: 0.0189, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::FallsNearCycle { slope: 0.019, strides: 3000 }),
    holds(L3, &["beyond about 0.019 rad it falls even from near the cycle"], P::FallsNearCycle { slope: 0.02, strides: 3000 }),
    holds(L3, &["from x0 it falls already beyond 0.0080 rad"], P::FallsFromX0 { slopes: [0.0081, 0.02, 0.0001], within: 5, reason: "liftoff" }),
    holds(L3, &["the walker restarts near the cycle after a fall"], P::StabilityLessonRestarts),
    holds(L4, &["tries 1281 start states", "θ₀ from 0.1 to 0.2 rad and dθ₀/dt from −0.68 to −0.38 rad/s, in steps of 0.005", "walks 10 steps", "green: after 10 steps, within 0.001 rad and 0.01 rad/s of the cycle", "not converged within 10 steps", "did not converge within 10 steps", "within 0.001 rad and 0.01 rad/s of the cycle after 10 steps", "0.005 rad by 0.005 rad/s"], P::ScanGrid { starts: 1281, theta: [0.1, 0.2, 0.005], theta_dot: [-0.68, -0.38, 0.005], steps: 10, tolerance: [0.001, 0.01] }),
    holds(L4, &["always with φ₀ = 2θ₀ and dφ₀/dt = 0", "2-D slice (φ₀ = 2θ₀, dφ₀/dt = 0)"], P::ScanOnSlice),
    value(L4, &["of the 1281 starts, 82 are green, 11 yellow and 1188 red"], Q::BasinCount(BasinOutcome::Converged), [82.0, 82.0]),
    value(L4, &["of the 1281 starts, 82 are green, 11 yellow and 1188 red"], Q::BasinCount(BasinOutcome::Walked), [11.0, 11.0]),
    value(L4, &["of the 1281 starts, 82 are green, 11 yellow and 1188 red"], Q::BasinCount(BasinOutcome::Fell), [1188.0, 1188.0]),
    value(L4, &["all 11 yellow starts reach the cycle within 20 steps", "all 11 yellow starts of this scan reach the cycle within 20 steps"], Q::YellowConvergedAfter(20), [11.0, 11.0]),
    value(L4, &["dφ/dt = −0.0231 rad/s, is not on it"], Q::X0PhiDot, [-0.02315, -0.02305]),
    holds(L4, &["the walker starts from that cell's scanned state", "a green cell converges on the page exactly as in the scan"], P::GreenCellsConvergeOnPage),
    holds(NOTES, &["stable period-one gait on every slope from 0.0001 to 0.0149 rad (in steps of 0.0001 rad)"], P::StableOn([0.0001, 0.0149, 0.0001])),
    holds(NOTES, &["between 0.0149 and 0.0150 rad an eigenvalue of the stride map passes −1"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(NOTES, &["steeper slopes give period four and eight"], P::SettlesWithPeriod { slope: 0.0176, period: 4, strides: 3000 }),
    holds(NOTES, &["steeper slopes give period four and eight"], P::SettlesWithPeriod { slope: 0.0181, period: 8, strides: 3000 }),
    holds(NOTES, &["then irregular steps"], P::NoShortPeriod { slope: 0.0185, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.019, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.0195, strides: 3000 }),
    holds(NOTES, &["from 0.019 rad falls"], P::FallsNearCycle { slope: 0.02, strides: 3000 }),
    holds(NOTES, &["from x0 the walker falls on any slope steeper than 0.0080 rad"], P::FallsFromX0 { slopes: [0.0081, 0.02, 0.0001], within: 5, reason: "liftoff" }),
    holds(NOTES, &["its steps shrink but it does not fall in 2000 steps"], P::RunsDown(2000)),
    value(HELP, &["survives pushes on dθ/dt from −0.05 to +0.02"], Q::PushBoundary { negative: true }, [-0.06, -0.05]),
    value(HELP, &["survives pushes on dθ/dt from −0.05 to +0.02"], Q::PushBoundary { negative: false }, [0.02, 0.03]),
    holds(HELP, &["−0.05 makes it 5 % larger"], P::PushFactor { size: -0.05, factor: 1.05 }),
    value(HELP, &["the potential energy lost per step equals the kinetic energy the heel strike takes"], Q::CycleEnergyImbalance(0.004), [0.0, 1e-5]),
    holds(HELP, &["passive walker runs down"], P::RunsDown(2000)),
    holds(MAP, &["between 0.0149 and 0.0150 rad"], P::PeriodDoubling { stable: 0.0149, unstable: 0.0150 }),
    holds(MAP, &["θ_k alone does not fix θ_k+1"], P::ThetaDoesNotFixNext(0.004)),
    holds(BASIN_MAP, &["within 0.001 rad and 0.01 rad/s of the limit cycle after 10 steps"], P::ScanGrid { starts: 1281, theta: [0.1, 0.2, 0.005], theta_dot: [-0.68, -0.38, 0.005], steps: 10, tolerance: [0.001, 0.01] }),
];
