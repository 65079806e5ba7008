//! The thesis' benchmarking criteria (Section 5.3) and its Table 1 as printed,
//! for comparing a policy's measurements with the thesis'.

mod criteria;
pub mod limit_cycle;
pub mod retraction;
pub mod thesis_table;

pub use criteria::{Criteria, criteria, criteria_of};
pub use limit_cycle::{CycleMethod, LimitCycle, limit_cycle, limit_cycle_from_x0};
pub use retraction::Retraction;
