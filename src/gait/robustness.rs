//! Robustness to a velocity disturbance at step 1 (thesis Section 5.3; docs/conventions.md):
//! θ̇ ← θ̇ (1 − mag), or φ̇ ← φ̇ (1 − mag) (the listing's `disturbance.which = 4`). The most negative and most positive `mag` on a 0.01 grid,
//! contiguous from 0, with which the walker still completes the steps, and each
//! boundary refined by bisection.

use crate::sim::{Push, WalkSpec};
use serde::Serialize;

use crate::model::{State, Swm};
use crate::sim::{Controller, DisturbanceKind, SimError, StepOptions, walk};

/// Grid spacing of the disturbance scan.
pub const GRID: f64 = 0.01;
/// The scan stops at |mag| = 1 (θ̇ reversed or doubled).
const GRID_LIMIT: usize = 100;
/// Bisection steps per boundary (resolution 0.01 / 2^30).
const BISECTIONS: usize = 30;

/// Disturbance range that still walks.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Robustness {
    /// Most negative grid value that walks (≤ 0).
    pub negative: f64,
    /// Most positive grid value that walks (≥ 0).
    pub positive: f64,
    /// Exact negative boundary: walks at this value, falls just beyond it.
    pub negative_boundary: f64,
    /// Exact positive boundary.
    pub positive_boundary: f64,
    /// Steps retried after an integrator breakdown over all the walks
    /// ([`StepOptions::retry`]).
    pub retries: usize,
}

/// Why robustness could not be measured.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RobustnessError {
    /// The undisturbed walk already falls (the fall's reason).
    #[error("the undisturbed walk already falls ({0}), so there is no robustness to measure")]
    FallsUndisturbed(&'static str),
    /// The start state or the step options cannot be simulated.
    #[error(transparent)]
    Sim(#[from] SimError),
}

/// Scans the disturbance of θ̇ on the grid in both directions, then bisects each boundary.
pub fn robustness<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    n_steps: usize,
    options: &StepOptions,
) -> Result<Robustness, RobustnessError> {
    let kind = DisturbanceKind::ThetaDot;
    robustness_of(model, controller, start, (n_steps, kind), options)
}

/// [`robustness`] to a disturbance of `kind` (θ̇ or φ̇), `n_steps` to walk.
pub fn robustness_of<C: Controller + ?Sized>(
    model: &Swm,
    controller: &C,
    start: State,
    (n_steps, kind): (usize, DisturbanceKind),
    options: &StepOptions,
) -> Result<Robustness, RobustnessError> {
    let retries = std::cell::Cell::new(0);
    let walks = |mag: f64| -> Result<bool, RobustnessError> {
        let w = walk(
            model,
            controller,
            WalkSpec::new(start, n_steps).pushed(Push {
                kind,
                fraction: mag,
            }),
            options,
        )?;
        retries.set(retries.get() + w.retries());
        Ok(w.walked())
    };
    let undisturbed = walk(model, controller, WalkSpec::new(start, n_steps), options)?;
    retries.set(undisturbed.retries());
    if let Some(f) = undisturbed.fall {
        return Err(RobustnessError::FallsUndisturbed(f.reason.as_str()));
    }
    let side = |sign: f64| -> Result<(f64, f64), RobustnessError> {
        let mut last_ok = 0usize;
        while last_ok < GRID_LIMIT && walks(sign * GRID * (last_ok + 1) as f64)? {
            last_ok += 1;
        }
        let grid_value = sign * GRID * last_ok as f64;
        if last_ok == GRID_LIMIT {
            return Ok((grid_value, grid_value));
        }
        let (mut ok, mut bad) = (grid_value, sign * GRID * (last_ok + 1) as f64);
        for _ in 0..BISECTIONS {
            let mid = 0.5 * (ok + bad);
            if walks(mid)? { ok = mid } else { bad = mid }
        }
        Ok((grid_value, ok))
    };
    let (negative, negative_boundary) = side(-1.0)?;
    let (positive, positive_boundary) = side(1.0)?;
    Ok(Robustness {
        negative,
        positive,
        negative_boundary,
        positive_boundary,
        retries: retries.get(),
    })
}
