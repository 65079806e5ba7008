//! RBF impedance controllers τ(q): maps from the configuration q = (θ, φ) to
//! the generalized torques (τ_θ, τ_φ) of eq. 12 (thesis Section 2), built from
//! normalized compactly supported RBFs (Appendix C-2), in the unconstrained
//! and the potential-field form, and the centre layout of Section 5.1; and the
//! listing's comparison controller, virtual gravity.

pub mod centers;
pub mod pf_budget;
pub mod policy;
pub mod rbf;
pub mod virtual_gravity;

pub use policy::{Policy, PolicyError, PolicyForm, UnknownForm};
pub use virtual_gravity::VirtualGravity;
