//! An iteration completed by a web worker, taken by the page's copy of the
//! run instead of computing it ([`crate::learn::split`]).

use super::{IterReport, Power};

impl Power {
    /// Takes an iteration completed elsewhere, by a web worker holding an
    /// identical copy ([`crate::learn::split`]): its updated `weights` and
    /// `report` stand in for the batch, the update and the noise-free
    /// episode, and the noise stream moves past the batch this copy did not
    /// draw, so it goes on as the worker's would. Nothing changes on an error.
    pub fn adopt(
        &mut self,
        weights: Vec<f64>,
        report: &IterReport,
    ) -> Result<IterReport, AdoptError> {
        let expected = self.iteration + 1;
        if self.is_finished() || report.iteration != expected {
            return Err(AdoptError::Iteration {
                got: report.iteration,
                expected,
            });
        }
        let (variance, j) = (self.variance(), report.noise_free_return);
        let best = if j > self.best_return {
            j
        } else {
            self.best_return
        };
        if report.variance.to_bits() != variance.to_bits()
            || report.best_return.to_bits() != best.to_bits()
        {
            return Err(AdoptError::Disagrees(expected));
        }
        let policy = self
            .policy
            .with_weights(weights)
            .map_err(|e| AdoptError::Weights(e.to_string()))?;
        if self.perturbations.is_empty() {
            let drawn = self.settings.batch * self.policy.weights().len();
            self.noise.skip(drawn as u64);
        }
        self.perturbations.clear();
        self.batch_returns.clear();
        self.policy = policy;
        Ok(self.record(variance, j, report.batch_mean, report.batch_best))
    }
}

/// Why an iteration completed elsewhere does not fit this copy ([`Power::adopt`]).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum AdoptError {
    /// Not the next iteration (or the run is finished).
    #[error("iteration {got} arrived, expected {expected}")]
    Iteration {
        /// The report's iteration.
        got: usize,
        /// The next one here.
        expected: usize,
    },
    /// Its σ² or best return differs from this copy's.
    #[error("iteration {0} disagrees with this copy's σ² or best return")]
    Disagrees(usize),
    /// Its weights make no policy on this basis.
    #[error("bad weights: {0}")]
    Weights(String),
}
