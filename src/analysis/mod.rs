//! Limit-cycle analysis: the stride (Poincaré) map on the section φ = 2θ, its
//! fixed point by Newton, the eigenvalues of its Jacobian, continuation of the
//! passive gait in slope and foot mass, and robustness to velocity disturbances
//! (thesis Section 5.3; NOTES.md "Analysis").

mod continuation;
pub mod contour;
mod criteria;
mod eigen;
mod fixed_point;
mod robustness;
mod stride_map;
pub mod thesis_table;

pub use continuation::{GaitTracker, passive_gait};
pub use criteria::{Criteria, criteria};
pub use eigen::{Complex, eigenvalues_3x3};
pub use fixed_point::{FixedPoint, GaitError, find_fixed_point};
pub use robustness::{Robustness, RobustnessError, robustness};
pub use stride_map::{stride_map, stride_map_jacobian};
