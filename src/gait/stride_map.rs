//! The stride map P: start state of one step → start state of the next, on the
//! Poincaré section φ = 2θ (double support), with free coordinates (θ, θ̇, φ̇).

use crate::model::{State, Swm};
use crate::sim::{Controller, Fall, HeelStrike, StepOptions, StepOutcome, step};

/// P(x) for x = (θ, θ̇, φ̇) at double support, with the step that produced it.
/// `Err` carries the fall when the walker does not reach the next heel strike.
pub fn stride_map<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    x: [f64; 3],
    options: &StepOptions,
) -> Result<([f64; 3], HeelStrike), Box<Fall>> {
    let start = State::on_section(x[0], x[1], x[2]);
    let outcome = step(model, controller, start, options).map_err(|_| {
        Box::new(Fall {
            reason: crate::sim::FallReason::Integrator,
            start,
            state: start,
            time: 0.0,
            energy_start: f64::NAN,
            energy_max: f64::NAN,
            work: 0.0,
            trajectory: None,
            stats: Default::default(),
            retried: false,
        })
    })?;
    match outcome {
        StepOutcome::HeelStrike(hs) => {
            Ok(([hs.next.theta, hs.next.theta_dot, hs.next.phi_dot], hs))
        }
        StepOutcome::Fall(f) => Err(Box::new(f)),
    }
}

/// ∂P/∂x by central differences (step 1e-6 relative, at least 1e-7).
/// Row i, column j is ∂P_i/∂x_j.
pub fn stride_map_jacobian<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    x: [f64; 3],
    options: &StepOptions,
) -> Result<[[f64; 3]; 3], Box<Fall>> {
    let mut jac = [[0.0; 3]; 3];
    for j in 0..3 {
        let h = (x[j].abs() * 1e-6).max(1e-7);
        let mut plus = x;
        let mut minus = x;
        plus[j] += h;
        minus[j] -= h;
        let (p, _) = stride_map(model, controller, plus, options)?;
        let (m, _) = stride_map(model, controller, minus, options)?;
        for i in 0..3 {
            jac[i][j] = (p[i] - m[i]) / (2.0 * h);
        }
    }
    Ok(jac)
}
