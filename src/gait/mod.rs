//! Limit-cycle analysis of a walker under any controller: the stride
//! (Poincaré) map on the section φ = 2θ, its fixed point by Newton, the
//! eigenvalues of its Jacobian, continuation of the passive gait in slope and
//! foot mass, and robustness to velocity disturbances (thesis Section 5.3;
//! docs/conventions.md "Analysis").

mod continuation;
mod error;
mod fixed_point;
mod robustness;
mod search;
mod stride_map;

pub use continuation::{GaitTracker, passive_gait};
pub use error::GaitError;
pub use fixed_point::FixedPoint;
pub use robustness::{Robustness, RobustnessError, robustness, robustness_of};
pub use search::{FixedPointSearch, find_fixed_point};
pub use stride_map::{stride_map, stride_map_jacobian};
