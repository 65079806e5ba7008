//! How the pictures are drawn, besides their data: the phase plot's optional
//! layers, the walker's marks, and the portrait's variable.

/// The phase plot's optional layers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PhaseLayers {
    /// RBF centres and supports.
    pub basis: bool,
    /// ψ as a heatmap (PF form).
    pub heatmap: bool,
}

/// How the walker is drawn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct WalkerView {
    /// Mark θ and φ on the walker.
    pub mark_angles: bool,
    /// Draw the slope steeper than it is (real slopes of 0.004 rad are invisible).
    pub exaggerate_slope: bool,
}
