//! Where the walker settles at the current model: θ at the last heel strikes
//! after a transient, and the period of that sequence (period doubling,
//! Garcia et al. 1998; our RESULTS.md: the first doubling at γ ≈ 0.01494 for
//! m_f = 0.001). At the thesis tolerances, as the walker on screen (under a
//! policy checked at tight ones, see [`Attractor::compute_with`]). The passive
//! walk starts as the bifurcation diagram's ([`super::GaitJob`]): from the
//! long-period fixed point with θ̇ × (1 − 10⁻³) (x0 falls beyond γ ≈ 0.01),
//! or from x0 when there is none; under a policy from x0, as the thesis'
//! episodes. Cached and throttled like the cycle.

use super::gait_job::BIFURCATION_TRANSIENT;
use crate::model::State;

/// The periods looked for, smallest first.
pub const PERIODS: [usize; 4] = [1, 2, 4, 8];
/// θ repeats with period p when every |θ_k − θ_{k+p}| ≤ this, rad. The
/// settled thesis-tolerance map repeats to ~10⁻¹³ rad; at γ = 0.0145, close
/// to the first doubling (|λ| = 0.90), 100 strides leave ~10⁻⁷ rad of
/// oscillation; the period-two split at γ = 0.016 is ~10⁻² rad.
pub const PERIOD_TOLERANCE: f64 = 1e-6;
/// When no period shows after [`BIFURCATION_TRANSIENT`] strides (slow
/// convergence next to a bifurcation), the walk goes on in rounds of as many
/// strides until at least this many came before the recorded ones.
pub const MAX_TRANSIENT: usize = 4 * BIFURCATION_TRANSIENT;

/// The attractor at one model and policy.
#[derive(Clone, Debug, PartialEq)]
pub struct Attractor {
    /// θ at the last [`super::BIFURCATION_RECORDED`] heel strikes (start states of
    /// the next stride), rad, in order.
    pub thetas: Vec<f64>,
    /// The smallest p of [`PERIODS`] with which `thetas` repeat within
    /// [`PERIOD_TOLERANCE`]; `None` when chaotic, not settled, or fallen.
    pub period: Option<usize>,
    /// Why the walker fell before the end, if it did.
    pub fall: Option<&'static str>,
    /// Strides walked before the recorded ones.
    pub transient: usize,
    /// Where the walk started.
    pub start: State,
    /// Walked at tight tolerances (see [`Attractor::compute_with`]), else the thesis'.
    pub tight: bool,
}

/// The smallest p of [`PERIODS`] such that `thetas` repeat with period p
/// within `tolerance` (rad), over at least two full periods.
pub fn period_of(thetas: &[f64], tolerance: f64) -> Option<usize> {
    PERIODS.into_iter().find(|&p| {
        thetas.len() >= 2 * p
            && thetas
                .windows(p + 1)
                .all(|w| (w[0] - w[p]).abs() <= tolerance)
    })
}
