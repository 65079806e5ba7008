//! The two impedance-controller forms of Section 2, as policies for learning:
//! unconstrained, τ_i = gᵀ w_i with 2N weights (eq. 4), and potential-field
//! constrained, ψ = gᵀ w and τ = −∇ψ = −(∂g/∂q)ᵀ w with N weights (eq. 7–9).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use crate::control::rbf::{PackedWeights, RbfBasis};
use crate::sim::Controller;

/// Which parameterization.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum PolicyForm {
    /// Potential-field constrained: τ = −∇ψ.
    #[serde(rename = "pf")]
    Pf,
    /// Unconstrained: one weight vector per joint.
    #[serde(rename = "unconstrained")]
    Unconstrained,
}

impl PolicyForm {
    /// "pf" or "unconstrained".
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Pf => "pf",
            Self::Unconstrained => "unconstrained",
        }
    }

    /// Parses "pf" or "unconstrained".
    pub fn parse(s: &str) -> Result<Self, UnknownForm> {
        match s {
            "pf" => Ok(Self::Pf),
            "unconstrained" => Ok(Self::Unconstrained),
            other => Err(UnknownForm(other.to_owned())),
        }
    }

    /// Weights for N basis functions: N (PF) or 2N (unconstrained).
    pub fn n_weights(&self, n_basis: usize) -> usize {
        match self {
            Self::Pf => n_basis,
            Self::Unconstrained => 2 * n_basis,
        }
    }
}

/// A form name that [`PolicyForm::parse`] does not know.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown parameterization {0:?}: expected \"pf\" or \"unconstrained\"")]
pub struct UnknownForm(pub String);

/// Weights that do not make a policy of a basis.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PolicyError {
    /// The weight count does not fit the form and the basis.
    #[error("{} policy with {n_centers} centres needs {expected} weights, got {got}", .form.as_str())]
    WeightCount {
        /// The form.
        form: PolicyForm,
        /// N, the basis' centres.
        n_centers: usize,
        /// N (PF) or 2N (unconstrained).
        expected: usize,
        /// The weights given.
        got: usize,
    },
    /// Weight `0` is NaN or infinite.
    #[error("weight {0} is not finite")]
    NonFiniteWeight(usize),
}

/// An RBF impedance controller τ(q).
#[derive(Clone, Debug, PartialEq)]
pub struct Policy {
    param: PolicyForm,
    /// Shared: perturbed copies (PoWER) only change the weights.
    basis: Arc<RbfBasis>,
    /// PF: N weights of ψ. Unconstrained: 2N, ankle (τ_θ) first, then hip (τ_φ).
    weights: Vec<f64>,
    /// The weights in the basis' evaluation order (see `RbfBasis::sums`).
    packed: PackedWeights,
}

impl Policy {
    /// Checks that the weight count fits the form and every weight is finite.
    ///
    /// ```
    /// use limit_cycle_lab::control::rbf::RbfBasis;
    /// use limit_cycle_lab::prelude::*;
    ///
    /// // ψ = gᵀw over two centres 0.1 rad apart in θ (support radius 0.2 rad).
    /// let basis = RbfBasis::new(vec![[0.0, 0.0], [0.1, 0.0]], 5.0)?;
    /// let policy = Policy::new(PolicyForm::Pf, basis, vec![0.0, 1.0])?;
    /// // ψ rises towards the second centre, so τ = −∇ψ pushes θ back, and the
    /// // field does nothing to φ on the line between the centres.
    /// let tau = policy.torque([0.05, 0.0]);
    /// assert!(tau[0] < 0.0 && tau[1].abs() < 1e-12, "{tau:?}");
    /// assert_eq!(policy.torque([5.0, 5.0]), [0.0, 0.0]); // outside every support
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(param: PolicyForm, basis: RbfBasis, weights: Vec<f64>) -> Result<Self, PolicyError> {
        Self::with_basis(param, Arc::new(basis), weights)
    }

    fn with_basis(
        param: PolicyForm,
        basis: Arc<RbfBasis>,
        weights: Vec<f64>,
    ) -> Result<Self, PolicyError> {
        Self::check(param, basis.len(), &weights)?;
        let n = basis.len();
        let packed = match param {
            PolicyForm::Pf => basis.pack_weights(|j| [weights[j], 0.0]),
            PolicyForm::Unconstrained => basis.pack_weights(|j| [weights[j], weights[n + j]]),
        };
        Ok(Self {
            param,
            basis,
            weights,
            packed,
        })
    }

    /// Checks that [`new`](Self::new) would accept `weights` for `param` over
    /// a basis of `n_centers` centres (a file reader's validation).
    pub fn check(param: PolicyForm, n_centers: usize, weights: &[f64]) -> Result<(), PolicyError> {
        let expected = param.n_weights(n_centers);
        if weights.len() != expected {
            return Err(PolicyError::WeightCount {
                form: param,
                n_centers,
                expected,
                got: weights.len(),
            });
        }
        if let Some(i) = weights.iter().position(|w| !w.is_finite()) {
            return Err(PolicyError::NonFiniteWeight(i));
        }
        Ok(())
    }

    /// The form.
    pub fn form(&self) -> PolicyForm {
        self.param
    }

    /// The basis.
    pub fn basis(&self) -> &RbfBasis {
        &self.basis
    }

    /// The weights.
    pub fn weights(&self) -> &[f64] {
        &self.weights
    }

    /// The same policy with other weights (e.g. a PoWER perturbation).
    pub fn with_weights(&self, weights: Vec<f64>) -> Result<Self, PolicyError> {
        Self::with_basis(self.param, Arc::clone(&self.basis), weights)
    }

    /// ψ(q) in J for the PF form (eq. 8); `None` for the unconstrained form or outside all supports.
    pub fn potential(&self, q: [f64; 2]) -> Option<f64> {
        if self.param != PolicyForm::Pf {
            return None;
        }
        let sums = self.basis.sums::<false>(q, &self.packed);
        sums.f.is_normal().then(|| sums.wf[0] / sums.f)
    }
}

impl Controller for Policy {
    #[inline(always)]
    fn torque(&self, q: [f64; 2]) -> [f64; 2] {
        let sums = match self.param {
            PolicyForm::Pf => self.basis.sums::<true>(q, &self.packed),
            PolicyForm::Unconstrained => self.basis.sums::<false>(q, &self.packed),
        };
        if !sums.f.is_normal() {
            return [0.0, 0.0];
        }
        match self.param {
            PolicyForm::Pf => {
                // Eq. C-18 summed over j: −∇ψ = 20 s (D − C ψ) / Σf (C, D carry one s).
                let k20 = 20.0 * self.basis.scale() / sums.f;
                let psi = sums.wf[0] / sums.f;
                [
                    k20 * (sums.d[0] - sums.c[0] * psi),
                    k20 * (sums.d[1] - sums.c[1] * psi),
                ]
            }
            PolicyForm::Unconstrained => [sums.wf[0] / sums.f, sums.wf[1] / sums.f],
        }
    }
}
