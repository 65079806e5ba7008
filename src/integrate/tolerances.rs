//! Integration settings: the thesis' `odeset` (Section 5.1, listing D-1 line 132) and a tight mode.

use serde::{Deserialize, Serialize};

/// Step-size control settings. Errors are measured as in MATLAB's `ode45`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance.
    pub atol: f64,
    /// First trial step, s.
    pub initial_step: f64,
    /// Largest step, s.
    pub max_step: f64,
    /// Accepted plus rejected steps before the integrator gives up.
    pub max_steps: usize,
}

impl Tolerances {
    /// The thesis' settings: rtol 1e-3, atol 1e-6, first step 0.01 s, max step 0.16 s
    /// (`ode45`'s default of a tenth of the 1.6 s span).
    pub const THESIS: Tolerances = Tolerances {
        rtol: 1e-3,
        atol: 1e-6,
        initial_step: 0.01,
        max_step: 0.16,
        max_steps: 20_000,
    };

    /// Tight settings for analysis and tests: rtol 1e-10, atol 1e-12.
    pub const TIGHT: Tolerances = Tolerances {
        rtol: 1e-10,
        atol: 1e-12,
        initial_step: 1e-3,
        max_step: 0.05,
        max_steps: 200_000,
    };

    /// The thesis' fallback where `ode45` failed ("odezero (internal error)",
    /// Section 5.1): rtol 1e-5, atol 1e-8, the other settings as [`THESIS`](Self::THESIS).
    pub const RETRY: Tolerances = Tolerances {
        rtol: 1e-5,
        atol: 1e-8,
        ..Self::THESIS
    };

    /// `THESIS` or `TIGHT`.
    pub fn select(tight: bool) -> Self {
        if tight { Self::TIGHT } else { Self::THESIS }
    }

    /// A short name for reports: "thesis", "tight", "retry" or "custom".
    pub fn name(&self) -> &'static str {
        if *self == Self::THESIS {
            "thesis"
        } else if *self == Self::TIGHT {
            "tight"
        } else if *self == Self::RETRY {
            "retry"
        } else {
            "custom"
        }
    }
}
