//! Table 1's criteria as the thesis means them: a stable limit cycle of the
//! walker's own stride map, and the energy bound and work of one step on it.
#![cfg(not(target_arch = "wasm32"))]

use std::sync::OnceLock;

use limit_cycle_lab::benchmark::{CycleMethod, criteria, criteria_of, limit_cycle};
use limit_cycle_lab::control::{Policy, PolicyForm, VirtualGravity};
use limit_cycle_lab::integrate::Tolerances;
use limit_cycle_lab::model::{Case, State, Swm, SwmParams};
use limit_cycle_lab::sim::{Passive, StepOptions};
use limit_cycle_lab::synthesis::{FitSettings, TrainingData, fit_policy};

fn data() -> &'static TrainingData {
    static DATA: OnceLock<TrainingData> = OnceLock::new();
    DATA.get_or_init(|| TrainingData::generate().expect("training data"))
}

fn fitted(case: Case, param: PolicyForm) -> (Swm, Policy) {
    let target = case.params().expect("a thesis case");
    let p = fit_policy(data(), &target, param, &FitSettings::default()).expect("fit");
    (Swm::new(target).expect("model"), p.policy)
}

/// Energy balance over a period on flat ground: E at the next start equals E
/// at this start, so W = impact loss. The cycle is solved and stepped at
/// rtol 1e-10: E ≈ 10 J is then integrated to ~1e-9 J, and Newton's accepted
/// residual (≤ 1e-9 in θ, θ̇, φ̇) moves E by ≤ 2e-9 J (|∂E/∂x| < 2 J per
/// unit). So |W − loss| ≤ 1e-8 J, about 1e-6 of the loss itself.
const BALANCE: f64 = 1e-8;

#[test]
fn on_a_flat_ground_limit_cycle_the_work_replaces_the_impact_loss() {
    let options = StepOptions::thesis_with_retry();
    for case in [Case::SlopeModified, Case::MassModified] {
        for param in [PolicyForm::Unconstrained, PolicyForm::Pf] {
            let (model, policy) = fitted(case, param);
            let c = criteria(&model, Some(&policy), 10, &options);
            let lc = c.lc.expect("the fitted policies reach a cycle");
            assert!(c.limit_cycle && lc.method == CycleMethod::Newton);
            assert!(lc.impact_loss > 0.01, "{case:?} {param:?}: {lc:?}");
            assert!(
                (lc.work - lc.impact_loss).abs() < BALANCE,
                "{case:?} {param:?}: work {} J, loss {} J",
                lc.work,
                lc.impact_loss
            );
            assert!(lc.spectral_radius.is_some_and(|r| r < 1.0));
            assert!(lc.energy_bound >= model_energy(&model, lc.fixed_point));
        }
        let model = Swm::new(case.params().expect("case")).expect("model");
        let vg = VirtualGravity::new(&model, 0.004).expect("in range");
        let lc = criteria_of(&model, &vg, None, 10, &options)
            .lc
            .expect("a cycle");
        assert!(
            (lc.work - lc.impact_loss).abs() < BALANCE,
            "{case:?} VG: {lc:?}"
        );
    }
}

fn model_energy(model: &Swm, x: State) -> f64 {
    limit_cycle_lab::model::energy::total(model, x.to_array())
}

#[test]
fn the_old_x0_fields_keep_their_meaning() {
    let (model, policy) = fitted(Case::SlopeModified, PolicyForm::Pf);
    let c = criteria(&model, Some(&policy), 10, &StepOptions::default());
    let w = limit_cycle_lab::sim::walk(
        &model,
        &policy,
        limit_cycle_lab::sim::WalkSpec::new(State::THESIS_X0, 10),
        &StepOptions::default(),
    )
    .expect("valid");
    assert!(c.walks && w.walked());
    assert_eq!(c.energy_bound, Some(w.steps[0].energy_max));
    assert_eq!(c.work, Some(w.steps[0].work));
    assert_eq!(c.retries, 0);
}

#[test]
fn a_walker_without_a_cycle_has_none() {
    // The passive walker on flat ground runs down: it completes 10 steps from
    // x0, shorter each time, but reaches no cycle ("walks 10" is not "walks").
    let flat = Swm::new(SwmParams::with_slope_and_foot_mass(0.0, 0.001)).expect("model");
    let c = criteria(&flat, None, 10, &StepOptions::default());
    assert!(c.walks && !c.limit_cycle && c.lc.is_none(), "{c:?}");
    // From a start it reaches on the reference slope there is one, found by Newton.
    let reference = Swm::reference();
    let opts = StepOptions::default();
    let lc = limit_cycle(&reference, &Passive, State::THESIS_X0, &opts).expect("valid");
    let lc = lc.expect("the passive cycle");
    assert_eq!(lc.work, 0.0);
    // Past period doubling (γ ≈ 0.01494) the period-one cycle is unstable:
    // Newton's cycle is refused and iteration does not settle on one.
    let steep = Swm::new(SwmParams::with_slope_and_foot_mass(0.017, 0.001)).expect("model");
    let guess = State::on_section(0.246, -0.758, -0.090);
    assert_eq!(limit_cycle(&steep, &Passive, guess, &opts), Ok(None));
    let bad = State {
        theta: f64::NAN,
        ..State::THESIS_X0
    };
    assert!(limit_cycle(&reference, &Passive, bad, &opts).is_err());
    let _ = Tolerances::TIGHT;
}
