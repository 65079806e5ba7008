//! The app's third controller and its swing-leg push, natively: virtual
//! gravity (Asano & Yamakita 2001) makes the flat-ground walker walk the
//! passive gait of the virtual slope, its Table 1 row says so, a push can
//! scale φ̇ instead of θ̇, and scripts reach both through `lcl_command`.

use limit_cycle_lab::app::jobs::{ControlRef, Cycle};
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::lessons::Plot;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Action, Measured, Resources, command};
use limit_cycle_lab::gait::passive_gait;
use limit_cycle_lab::model::{Case, SwmParams};
use limit_cycle_lab::sim::{DisturbanceKind, StepOptions};

use super::page::still as clock;

fn tight() -> StepOptions {
    StepOptions::with_tolerances(limit_cycle_lab::integrate::Tolerances::TIGHT)
}

fn lab() -> Lab {
    let (res, error) = Resources::new(clock);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, "?mode=lab");
    lab
}

#[test]
fn virtual_gravity_walks_flat_ground_as_the_passive_walker_walks_its_slope() {
    let mut lab = lab();
    assert_eq!(
        lab.state.walker.params().slope,
        0.0,
        "the lab opens on flat ground"
    );
    lab.apply(Action::VirtualGravity);
    assert!(matches!(
        lab.state.walker.control(),
        ControlRef::VirtualGravity(_)
    ));
    for _ in 0..20 {
        lab.apply(Action::OneStride);
    }
    assert!(
        !lab.state.walker.is_fallen(),
        "virtual gravity keeps walking"
    );
    assert_eq!(lab.state.walker.steps(), 20);
    // Its cycle is the passive cycle on the virtual slope (0.004 rad at first).
    let model = *lab.state.walker.model();
    let cycle = Cycle::compute(&model, lab.state.walker.control()).expect("a cycle");
    let downhill = SwmParams {
        slope: 0.004,
        ..*model.params()
    };
    // The page's cycle under a controller is found at tight tolerances.
    let passive = passive_gait(downhill, tight()).expect("passive gait");
    let d = (cycle.fixed_point.state.theta - passive.state.theta).abs();
    assert!(d < 1e-6, "θ* differs by {d} rad");
    assert!((cycle.fixed_point.step_time - passive.step_time).abs() < 1e-6);
}

#[test]
fn the_pictures_show_the_cycle_of_virtual_gravity() {
    let mut lab = lab();
    lab.apply(Action::PlotsShown(vec![Plot::Portrait]));
    lab.apply(Action::VirtualGravity);
    for _ in 0..200 {
        lab.frame(1.0 / 60.0);
        if lab.state.cycle.last().is_some() && !lab.state.cycle.is_working() {
            break;
        }
    }
    let cycle = lab.state.cycle.last().expect("the cycle is drawn");
    let model = *lab.state.walker.model();
    let downhill = SwmParams {
        slope: 0.004,
        ..*model.params()
    };
    let passive = passive_gait(downhill, tight()).expect("passive gait");
    let d = (cycle.fixed_point.state.theta - passive.state.theta).abs();
    assert!(
        d < 1e-6,
        "the drawn cycle is virtual gravity's: θ* differs by {d} rad"
    );
}

#[test]
fn the_virtual_slope_is_checked_and_applied_at_once() {
    let mut lab = lab();
    lab.apply(Action::VirtualGravity);
    lab.apply(Action::SetVirtualSlope(0.01));
    let ControlRef::VirtualGravity(v) = lab.state.walker.control() else {
        panic!("virtual gravity in use");
    };
    assert_eq!(v.virtual_slope(), 0.01);
    lab.apply(Action::SetVirtualSlope(0.9));
    assert_eq!(lab.state.virtual_slope, 0.01, "refused");
    let note = lab.state.notes.error.clone().unwrap_or_default();
    assert!(note.contains("0.9") && note.contains("rad"), "{note}");
    let e = command::parse(r#"{"set":{"virtual_slope":2}}"#).expect_err("out of range");
    assert!(e.contains("virtual slope"), "{e}");
    // A model change keeps the controller, now for the new model.
    lab.apply(Action::Preset(Case::Reference));
    assert!(matches!(
        lab.state.walker.control(),
        ControlRef::VirtualGravity(_)
    ));
    lab.apply(Action::Passive);
    assert!(lab.state.walker.control().is_passive());
}

#[test]
fn a_swing_leg_push_scales_phi_dot_only() {
    let mut lab = lab();
    lab.apply(Action::Preset(Case::Reference));
    lab.apply(Action::ResetWalker);
    lab.apply(Action::OneStride);
    lab.apply(Action::OneStride);
    let unpushed = *lab.state.walker.heel_strikes().last().expect("a start");
    let actions = command::parse(r#"{"set":{"push_kind":"phi-dot"}}"#).expect("valid");
    lab.apply_all(actions);
    assert_eq!(lab.state.push_kind, DisturbanceKind::PhiDot);
    lab.apply(Action::SetPush(-0.2));
    lab.apply(Action::ResetWalker);
    lab.apply(Action::OneStride);
    lab.apply(Action::Push);
    lab.apply(Action::OneStride);
    let pushed = *lab.state.walker.heel_strikes().last().expect("a start");
    assert_eq!(pushed.theta, unpushed.theta);
    assert_eq!(pushed.theta_dot, unpushed.theta_dot, "θ̇ untouched");
    assert_eq!(pushed.phi_dot, unpushed.phi_dot * 1.2, "φ̇ ← φ̇ (1 − mag)");
    assert!(command::parse(r#"{"set":{"push_kind":"knee"}}"#).is_err());
}

#[test]
fn table_one_gets_a_virtual_gravity_row_with_its_limit_cycle() {
    let mut lab = lab();
    lab.apply(Action::VirtualGravity);
    lab.apply(Action::MeasureTable);
    let (_, measured, c) = lab
        .state
        .table
        .rows
        .get(&("slope-modified", "virtual-gravity", "baseline"))
        .expect("a virtual-gravity row");
    assert_eq!(*measured, Measured::VirtualGravity { slope_rad: 0.004 });
    assert!(c.walks && c.limit_cycle, "{c:?}");
    let lc = c.lc.as_ref().expect("its cycle");
    // Flat ground: the work of a step on the cycle pays for the heel strike.
    let rel = (lc.work - lc.impact_loss).abs() / lc.impact_loss;
    assert!(rel < 1e-3, "work {} J, loss {} J", lc.work, lc.impact_loss);
}

#[test]
fn the_push_kind_and_virtual_slope_are_kept_across_reloads() {
    use limit_cycle_lab::app::state::persist::Saved;
    let mut lab = lab();
    lab.apply(Action::SetPushKind(DisturbanceKind::PhiDot));
    lab.apply(Action::SetVirtualSlope(0.01));
    let stored = serde_json::to_string(&Saved::of(&lab.state)).expect("json");
    let mut reloaded = self::lab();
    let saved: Saved = serde_json::from_str(&stored).expect("parses");
    reloaded.apply_all(saved.actions());
    assert_eq!(reloaded.state.push_kind, DisturbanceKind::PhiDot);
    assert_eq!(reloaded.state.virtual_slope, 0.01);
    // Settings stored before these keys existed still load, with the defaults.
    let mut old: serde_json::Value = serde_json::from_str(&stored).expect("json");
    let map = old.as_object_mut().expect("an object");
    map.remove("push_kind");
    map.remove("virtual_slope");
    let saved: Saved = serde_json::from_value(old).expect("old settings load");
    assert_eq!(saved.push_kind, DisturbanceKind::ThetaDot);
    assert_eq!(saved.virtual_slope, 0.004);
}

#[test]
fn choosing_virtual_gravity_during_a_fit_drops_the_fit_and_the_learning_it_waits_for() {
    let mut lab = lab();
    lab.apply(Action::Learn);
    assert!(
        lab.state.policy.fit.is_some(),
        "learning without a policy fits first"
    );
    lab.apply(Action::VirtualGravity);
    for _ in 0..600 {
        lab.frame(1.0 / 60.0);
    }
    assert!(
        matches!(lab.state.walker.control(), ControlRef::VirtualGravity(_)),
        "the fit did not replace the student's choice"
    );
    assert!(lab.state.learning.job.is_none(), "no learning started");
}

/// Frames until the page's cycle verdict is out (at most `frames`).
fn cycle_verdict(lab: &mut Lab, frames: usize) -> Option<limit_cycle_lab::app::state::CycleStatus> {
    for _ in 0..frames {
        lab.frame(1.0 / 60.0);
        if let Some(c) = limit_cycle_lab::app::report::cycle_status(&lab.state) {
            return Some(c);
        }
    }
    None
}

/// The page's verdict on the fitted flat-ground PF policy is what `lcl
/// reproduce` finds for it (the walk of 10 steps from x0, then Newton at
/// tight tolerances): a stable period-one cycle of the same |λ|. At the
/// thesis' tolerances Newton reads |λ| ≈ 1 there, which the page showed as
/// "unstable" before.
#[test]
fn the_pages_cycle_verdict_is_the_clis() {
    use limit_cycle_lab::benchmark::limit_cycle_from_x0;
    let mut lab = lab();
    lab.apply(Action::PlotsShown(vec![Plot::ReturnMap]));
    lab.apply(Action::Fit);
    for _ in 0..200 {
        lab.frame(1.0 / 60.0);
        if lab.state.policy.fit.is_none() && lab.state.walker.policy().is_some() {
            break;
        }
    }
    let policy = lab.state.walker.policy().expect("fitted").clone();
    let page = cycle_verdict(&mut lab, 400).expect("the page's verdict");
    let model = *lab.state.walker.model();
    let cli = limit_cycle_from_x0(&model, &policy, 10, &StepOptions::default())
        .expect("simulates")
        .expect("a stable cycle");
    assert_eq!(page.period, Some(1));
    assert!(page.stable);
    let cli_radius = cli.spectral_radius.expect("Newton's eigenvalues");
    assert_eq!(page.max_abs_eigenvalue, cli_radius, "|λ| page vs CLI");
    // The passive walker's verdict on the reference slope is `lcl gait`'s.
    lab.apply(Action::Preset(Case::Reference));
    lab.apply(Action::Passive);
    let page = cycle_verdict(&mut lab, 400).expect("the passive verdict");
    let gait = passive_gait(*lab.state.walker.params(), StepOptions::default()).expect("gait");
    assert_eq!(page.max_abs_eigenvalue, gait.spectral_radius);
    assert_eq!((page.period, page.stable), (Some(1), true));
}
