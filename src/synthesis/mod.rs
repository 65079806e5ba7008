//! The initial policy of Section 2 and 4.2: the reference walker's basin scan
//! (Fig. 2), inverse-dynamics torques for the target model (eq. 15), the
//! least-squares fit of either form (Appendix C), and the policy file with its
//! provenance.

pub mod design;
pub mod file_text;
pub mod fit;
pub mod least_squares;
pub mod policy_file;
pub mod provenance;
pub mod sliced_fit;
pub mod training;
pub mod training_data;

pub use fit::{FitReport, FitSettings};
pub use sliced_fit::{PolicyFit, fit_policy};
pub use training_data::TrainingData;
