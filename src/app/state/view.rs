//! What the plots show besides their data: the phase plot's optional layers.

/// The phase plot's optional layers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PhaseLayers {
    /// RBF centres and supports.
    pub basis: bool,
    /// ψ as a heatmap (PF form).
    pub heatmap: bool,
}
