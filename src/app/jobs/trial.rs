//! One seeded PoWER trial of the page's learning run and its curve.

use crate::learn::{IterReport, Power};

/// One point of a learning curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CurvePoint {
    /// Iteration (0 = the initial policy).
    pub iteration: usize,
    /// Noise-free return after the update.
    pub noise_free_return: f64,
    /// Mean return of the perturbed batch (`None` for iteration 0).
    pub batch_mean: Option<f64>,
    /// Best noise-free return so far.
    pub best_return: f64,
}

/// One seeded trial and its curve.
#[derive(Debug)]
pub struct Trial {
    pub seed: u64,
    pub power: Power,
    pub curve: Vec<CurvePoint>,
    /// Learning time spent on the current iteration so far, ms.
    pub spent_ms: f64,
}

/// Curve points reserved when a trial starts (its whole curve, up to this
/// many iterations), so the curve is not reallocated as learning goes on.
const CURVE_RESERVE: usize = 1 << 16;

impl Trial {
    /// Trial `seed` starting at `power`'s initial policy (curve point 0).
    pub fn new(seed: u64, power: Power) -> Self {
        let j0 = power.noise_free_return();
        let mut curve = Vec::with_capacity(power.settings().iterations.min(CURVE_RESERVE) + 1);
        curve.push(CurvePoint {
            iteration: 0,
            noise_free_return: j0,
            batch_mean: None,
            best_return: j0,
        });
        Self {
            seed,
            power,
            curve,
            spent_ms: 0.0,
        }
    }

    /// Adds a completed iteration to the curve.
    pub fn record(&mut self, report: Option<IterReport>) -> Option<IterReport> {
        if let Some(r) = &report {
            self.curve.push(CurvePoint {
                iteration: r.iteration,
                noise_free_return: r.noise_free_return,
                batch_mean: Some(r.batch_mean),
                best_return: r.best_return,
            });
        }
        report
    }

    /// Episodes done over the whole run (to keep the trials in step).
    pub fn episodes_done(&self) -> usize {
        let per_iter = self.power.settings().batch + 1;
        self.power.iteration() * per_iter
            + per_iter.saturating_sub(self.power.episodes_left_in_iteration())
    }
}

impl AsMut<Power> for Trial {
    fn as_mut(&mut self) -> &mut Power {
        &mut self.power
    }
}
