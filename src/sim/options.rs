//! The settings of one simulated step (Section 5.1; listing D-1).

use crate::integrate::Tolerances;

/// Settings of one step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOptions {
    /// Integrator tolerances.
    pub tolerances: Tolerances,
    /// A step without heel strike for this long, in s, is a fall (`par.dt_I` = 1.6 s).
    pub max_step_time: f64,
    /// Sample the trajectory every this many seconds (for drawing); `None` = no samples.
    pub sample_dt: Option<f64>,
    /// Track E over the step (`energy_start`, `energy_max`, `energy_min`). When
    /// off, those are NaN, and the step skips two torque evaluations and the
    /// energy terms of every accepted integrator step (PoWER's episodes need
    /// no energy).
    pub track_energy: bool,
    /// Where the integrator breaks down, retry the step once at these
    /// tolerances (Section 5.1: atol 1e-8, rtol 1e-5 after an "odezero"
    /// error, [`Tolerances::RETRY`]); `None` (the default) counts the
    /// breakdown as a fall with reason `integrator`.
    pub retry: Option<Tolerances>,
}

impl Default for StepOptions {
    /// Thesis tolerances, 1.6 s limit, no samples, energy tracked, no retry.
    fn default() -> Self {
        Self {
            tolerances: Tolerances::THESIS,
            max_step_time: 1.6,
            sample_dt: None,
            track_energy: true,
            retry: None,
        }
    }
}

impl StepOptions {
    /// Thesis tolerances with the thesis' retry ([`Tolerances::RETRY`]) where
    /// the integrator breaks down: the options of Table 1's criteria.
    pub fn thesis_with_retry() -> Self {
        Self {
            retry: Some(Tolerances::RETRY),
            ..Self::default()
        }
    }

    /// Default options with the given tolerances.
    pub fn with_tolerances(tolerances: Tolerances) -> Self {
        Self {
            tolerances,
            ..Self::default()
        }
    }
}
