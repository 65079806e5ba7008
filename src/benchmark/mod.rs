//! The thesis' benchmarking criteria (Section 5.3) and its Table 1 as printed,
//! for comparing a policy's measurements with the thesis'.

mod criteria;
pub mod thesis_table;

pub use criteria::{Criteria, criteria};
