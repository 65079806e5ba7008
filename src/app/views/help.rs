//! Tooltip texts of the plots: one or two sentences each, citing the thesis.

/// Phase plot.
pub const PHASE: &str = "The walker's configuration (θ, φ) over the last strides. A limit cycle \
    traces the same curve every stride (Section 1-1-1); the line named reference is the passive \
    walker's cycle.";
/// Energy plot.
pub const ENERGY: &str = "Potential V, kinetic T and total E = V + T during the current stride, \
    V and E relative to the stride's start energy E₀. Without torques E − E₀ stays level; under a \
    potential field E ≤ E₀ + ψ(q₀) − min ψ within the stride (Section 2.2). The heel strike at \
    the end of the stride removes the impact loss.";
/// Torque plot.
pub const TORQUE: &str = "Controller torques τ_θ (ankle) and τ_φ (hip) during the current stride \
    (thesis Section 2).";
/// Learning curve.
pub const CURVE: &str = "Noise-free return after each PoWER iteration, the batch mean, and the best \
    so far (thesis Section 3).";
