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
}

impl Default for StepOptions {
    /// Thesis tolerances, 1.6 s limit, no samples, energy tracked.
    fn default() -> Self {
        Self {
            tolerances: Tolerances::THESIS,
            max_step_time: 1.6,
            sample_dt: None,
            track_energy: true,
        }
    }
}

impl StepOptions {
    /// Default options with the given tolerances.
    pub fn with_tolerances(tolerances: Tolerances) -> Self {
        Self {
            tolerances,
            ..Self::default()
        }
    }
}
