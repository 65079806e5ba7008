//! Grazing heel strikes: from x0 on γ = 0.0082 and 0.0185 rad, at the thesis'
//! tolerances, the swing foot of the last step comes above ground in front
//! and strikes it within one integrator step (the guard θ − φ/2 is negative
//! at both ends of that step). The step's dense output must still show that
//! heel strike, as tight tolerances do.
#![cfg(not(target_arch = "wasm32"))]

use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{State, Swm, SwmParams};
use limit_cycle_lab::sim::{
    HeelStrike, Passive, StepOptions, StepOutcome, Walk, WalkSpec, step, walk,
};

/// The slopes, rad, and the heel strikes (steps) tight tolerances find from x0.
const CASES: [(f64, usize); 2] = [(0.0082, 4), (0.0185, 1)];

fn model(slope: f64) -> Swm {
    Swm::new(SwmParams {
        slope,
        ..*Swm::reference().params()
    })
    .expect("a valid slope")
}

fn walk_x0(slope: f64, tolerances: Tolerances) -> Walk {
    let spec = WalkSpec::new(State::THESIS_X0, 5);
    let options = StepOptions::with_tolerances(tolerances);
    walk(&model(slope), &Passive, spec, &options).expect("valid input")
}

#[test]
fn the_walk_takes_as_many_steps_as_at_tight_tolerances() {
    for (slope, steps) in CASES {
        let (page, exact) = (
            walk_x0(slope, Tolerances::THESIS),
            walk_x0(slope, Tolerances::TIGHT),
        );
        assert_eq!(exact.steps.len(), steps, "γ = {slope}: tight");
        assert_eq!(page.steps.len(), steps, "γ = {slope}: thesis tolerances");
        assert!(page.fall.is_some() && exact.fall.is_some());
        // The same event: the foot's rise in front and its strike are about
        // 0.09 s apart, the page's samples 0.01 s.
        let (a, b) = (
            page.steps[steps - 1].step_time,
            exact.steps[steps - 1].step_time,
        );
        assert!((a - b).abs() < 0.01, "γ = {slope}: {a} s against {b} s");
    }
}

/// From the tight walk's start of the grazing step (so that only this
/// step's integration error counts), the thesis' tolerances find the heel
/// strike to their own accuracy: each state component to rtol times its
/// size, and the time to the guard's error rtol |θ| over its rate |dg/dt|
/// at the strike (small at a graze, so the time is the less certain).
#[test]
fn the_grazing_heel_strike_is_located_to_the_tolerances() {
    let rtol = Tolerances::THESIS.rtol;
    for (slope, steps) in CASES {
        let exact = walk_x0(slope, Tolerances::TIGHT);
        let start = match steps {
            1 => State::THESIS_X0,
            k => exact.steps[k - 2].next,
        };
        let want: &HeelStrike = &exact.steps[steps - 1];
        let options = StepOptions::with_tolerances(Tolerances::THESIS);
        let got = match step(&model(slope), &Passive, start, &options).expect("valid") {
            StepOutcome::HeelStrike(h) => h,
            StepOutcome::Fall(f) => panic!("γ = {slope}: falls ({})", f.reason.as_str()),
        };
        let (x, y) = (got.end.to_array(), want.end.to_array());
        for i in 0..4 {
            assert!(
                (x[i] - y[i]).abs() <= rtol * y[i].abs(),
                "γ = {slope}: component {i}: {} against {}",
                x[i],
                y[i]
            );
        }
        let rate = (want.end.theta_dot - 0.5 * want.end.phi_dot).abs();
        let dt = (got.step_time - want.step_time).abs();
        assert!(
            dt <= rtol * want.end.theta.abs() / rate,
            "γ = {slope}: {dt} s off, guard rate {rate} rad/s"
        );
    }
}
