//! Limit-cycle analysis.
