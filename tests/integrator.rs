//! The Dormand–Prince integrator against closed forms.
#![cfg(not(target_arch = "wasm32"))]

use std::ops::ControlFlow;

use limit_cycle_lab::integrate::{IntegrationError, Outcome, Stats, Tolerances, events, integrate};

fn oscillator(_t: f64, y: &[f64; 2]) -> [f64; 2] {
    [y[1], -y[0]]
}

#[test]
fn harmonic_oscillator_matches_closed_form_in_tight_mode() {
    let mut stats = Stats::default();
    let mut worst: f64 = 0.0;
    let out = integrate(
        oscillator,
        0.0,
        [0.0, 1.0],
        10.0,
        &Tolerances::TIGHT,
        2,
        &mut stats,
        |d| {
            // Dense output inside every step against sin t.
            for k in 0..=4 {
                let t = d.t0 + d.h * k as f64 / 4.0;
                worst = worst.max((d.component(0, t) - t.sin()).abs());
            }
            ControlFlow::<()>::Continue(())
        },
    );
    let Ok(Outcome::ReachedEnd(y)) = out else {
        panic!("expected to reach the end: {out:?}")
    };
    assert!((y[0] - 10f64.sin()).abs() < 1e-9, "y(10) = {}", y[0]);
    assert!((y[1] - 10f64.cos()).abs() < 1e-9);
    assert!(worst < 1e-9, "dense output error {worst}");
    assert!(stats.accepted > 10 && stats.rhs_evals > 6 * stats.accepted);
}

#[test]
fn the_evaluation_count_is_the_number_of_calls() {
    // FSAL: one evaluation at the start, then six per attempted step.
    for tol in [Tolerances::THESIS, Tolerances::TIGHT] {
        let mut stats = Stats::default();
        let mut calls = 0usize;
        let rhs = |t: f64, y: &[f64; 2]| {
            calls += 1;
            // A kink at t = 1 forces rejected steps.
            let k = if t < 1.0 { 1.0 } else { 30.0 };
            [y[1], -k * y[0]]
        };
        let out = integrate(rhs, 0.0, [0.0, 1.0], 3.0, &tol, 2, &mut stats, |_| {
            ControlFlow::<()>::Continue(())
        });
        assert!(matches!(out, Ok(Outcome::ReachedEnd(_))), "{out:?}");
        assert!(stats.rejected > 0, "{stats:?}");
        assert_eq!(stats.rhs_evals, calls, "{stats:?}");
        assert_eq!(
            calls,
            1 + 6 * (stats.accepted + stats.rejected),
            "{stats:?}"
        );
    }
}

#[test]
fn thesis_tolerances_are_looser_but_still_accurate() {
    let mut stats = Stats::default();
    let out = integrate(
        oscillator,
        0.0,
        [0.0, 1.0],
        3.0,
        &Tolerances::THESIS,
        2,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    let Ok(Outcome::ReachedEnd(y)) = out else {
        panic!("{out:?}")
    };
    let err = (y[0] - 3f64.sin()).abs();
    assert!(err < 1e-3 && err > 1e-12, "error {err}");
    assert!(stats.accepted < 40, "{stats:?}");
}

/// y = sin t crosses zero from + to − at t = π; located on the dense output.
#[test]
fn event_time_of_a_known_crossing_to_1e9() {
    let mut stats = Stats::default();
    let out = integrate(
        oscillator,
        0.0,
        [0.0, 1.0],
        5.0,
        &Tolerances::TIGHT,
        2,
        &mut stats,
        |d| {
            let (g0, g1) = (d.y0[0], d.y1[0]);
            if g0 > 0.0 && g1 <= 0.0 {
                let t = events::locate(|t| d.component(0, t), d.t0, d.t1(), g0, g1, 1e-15);
                ControlFlow::Break(t)
            } else {
                ControlFlow::Continue(())
            }
        },
    );
    let Ok(Outcome::Stopped(t)) = out else {
        panic!("{out:?}")
    };
    assert!((t - std::f64::consts::PI).abs() < 1e-9, "event at {t}");
}

#[test]
fn exponential_growth_and_quadrature_components() {
    // y0' = y0 (controlled); y1' = y0 (a quadrature, not error-controlled).
    let mut stats = Stats::default();
    let out = integrate(
        |_t, y: &[f64; 2]| [y[0], y[0]],
        0.0,
        [1.0, 0.0],
        2.0,
        &Tolerances::TIGHT,
        1,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    let Ok(Outcome::ReachedEnd(y)) = out else {
        panic!("{out:?}")
    };
    let e2 = 2f64.exp();
    assert!((y[0] - e2).abs() / e2 < 1e-9);
    assert!((y[1] - (e2 - 1.0)).abs() / e2 < 1e-9, "∫e^t = {}", y[1]);
}

#[test]
fn breakdowns_are_errors_not_hangs() {
    let mut stats = Stats::default();
    let nan = integrate(
        |_t, _y: &[f64; 1]| [f64::NAN],
        0.0,
        [1.0],
        1.0,
        &Tolerances::THESIS,
        1,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    assert_eq!(nan, Err(IntegrationError::NonFiniteDerivative));

    // Finite-time blow-up y' = y², y(0) = 1 at t = 1: the step size collapses.
    let blowup = integrate(
        |_t, y: &[f64; 1]| [y[0] * y[0]],
        0.0,
        [1.0],
        2.0,
        &Tolerances::TIGHT,
        1,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    assert!(
        matches!(
            blowup,
            Err(IntegrationError::StepSizeUnderflow
                | IntegrationError::NonFiniteDerivative
                | IntegrationError::StepLimit)
        ),
        "{blowup:?}"
    );

    let tiny = Tolerances {
        max_steps: 5,
        ..Tolerances::TIGHT
    };
    let limited = integrate(
        oscillator,
        0.0,
        [0.0, 1.0],
        100.0,
        &tiny,
        2,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    assert_eq!(limited, Err(IntegrationError::StepLimit));

    let bad = integrate(
        oscillator,
        0.0,
        [f64::INFINITY, 1.0],
        1.0,
        &Tolerances::TIGHT,
        2,
        &mut stats,
        |_| ControlFlow::<()>::Continue(()),
    );
    assert_eq!(bad, Err(IntegrationError::InvalidInput));
}
