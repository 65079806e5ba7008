//! The initial policy of Section 2 and 4.2: the reference walker's basin scan
//! (Fig. 2), inverse-dynamics torques for the target model (eq. 15), the
//! least-squares fit of either form (Appendix C), and the policy file with its
//! provenance.

pub mod design;
pub mod file_error;
pub mod file_header;
pub mod file_text;
pub mod fit;
mod fit_policy;
pub mod least_squares;
pub mod policy_file;
pub mod provenance;
pub mod sliced_fit;
pub mod training;
pub mod training_data;

pub use fit::{FitError, FitReport, FitSettings};
pub use fit_policy::fit_policy;
pub use sliced_fit::PolicyFit;
pub use training_data::{TrainingData, TrainingError};
