//! The Simplest Walking Model (Garcia et al. 1998) as specified in the thesis,
//! Section 4.1 and Appendix B: two massless legs of length L, a hip point mass
//! m_h and a point mass m_f at each foot, on a slope γ, actuated at ankle and hip.
//!
//! Coordinates follow eq. B-1/B-5 in the slope frame (x downhill): θ is the
//! stance-leg angle from the slope normal, φ the inter-leg angle.

mod cases;
pub mod dynamics;
pub mod energy;
pub mod impact;
pub mod kinematics;
pub mod limits;
mod params;
mod state;
mod swm;

pub use cases::{Case, UnknownCase};
pub use limits::ModelError;
pub use params::SwmParams;
pub use state::State;
pub use swm::Swm;
