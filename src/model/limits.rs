//! The one range table of the model's physical parameters, and its check.
//!
//! Every entry point that accepts a model (`Swm::new`, policy and curve files,
//! the CLI's flags, the app's sliders and share links) validates through
//! [`check`] or [`Limit::check`], so a value is refused with the same message
//! everywhere. The ranges are closed and generous: they hold the thesis' cases
//! (Section 5.2: γ ∈ {0, 0.004} rad, m_f ∈ {0.001, 0.01} kg, L = 1 m,
//! m_h = 1 kg, g = 10 m/s²) and Garcia's m_f → 0 limit, and they keep every
//! product in the equations of motion (eq. 14) far from overflow.

/// A physical parameter's closed range of accepted values, in SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// The parameter in messages, e.g. "foot mass".
    pub name: &'static str,
    /// Its field in [`SwmParams`](crate::model::SwmParams) and in files, e.g. "foot_mass".
    pub field: &'static str,
    /// SI unit, e.g. "kg".
    pub unit: &'static str,
    /// Least accepted value.
    pub min: f64,
    /// Greatest accepted value.
    pub max: f64,
}

/// Slope γ, rad: ±0.5 rad (±29°) holds every slope a walker of this model
/// can be asked to walk, and keeps the slope frame meaningful (|γ| < π/4).
pub const SLOPE: Limit = Limit {
    name: "slope",
    field: "slope",
    unit: "rad",
    min: -0.5,
    max: 0.5,
};

/// Foot mass m_f, kg: from 1e-9 kg (Garcia's point-foot limit m_f → 0, where
/// the impact tends to eq. B-19) up to the reference hip mass.
pub const FOOT_MASS: Limit = Limit {
    name: "foot mass",
    field: "foot_mass",
    unit: "kg",
    min: 1e-9,
    max: 1.0,
};

/// Hip mass m_h, kg: a 10 g toy to a 1 t machine.
pub const HIP_MASS: Limit = Limit {
    name: "hip mass",
    field: "hip_mass",
    unit: "kg",
    min: 0.01,
    max: 1000.0,
};

/// Leg length L, m: 1 cm to 100 m.
pub const LEG_LENGTH: Limit = Limit {
    name: "leg length",
    field: "leg_length",
    unit: "m",
    min: 0.01,
    max: 100.0,
};

/// Gravitational acceleration g, m/s²: from small moons to well above Jupiter's 24.8.
pub const GRAVITY: Limit = Limit {
    name: "gravity",
    field: "gravity",
    unit: "m/s²",
    min: 0.1,
    max: 100.0,
};

/// A start state's angles θ and φ, rad: half a turn either way (the gaits
/// stay within ±0.4 rad).
pub const ANGLES: [Limit; 2] = [
    Limit {
        name: "θ",
        field: "theta",
        unit: "rad",
        min: -std::f64::consts::PI,
        max: std::f64::consts::PI,
    },
    Limit {
        name: "φ",
        field: "phi",
        unit: "rad",
        min: -std::f64::consts::PI,
        max: std::f64::consts::PI,
    },
];

/// A start state's rates θ̇ and φ̇, rad/s: the gaits move at about 0.5
/// rad/s; 100 rad/s (16 turns a second) is beyond any walk of this model.
pub const RATES: [Limit; 2] = [
    Limit {
        name: "θ̇",
        field: "theta_dot",
        unit: "rad/s",
        min: -100.0,
        max: 100.0,
    },
    Limit {
        name: "φ̇",
        field: "phi_dot",
        unit: "rad/s",
        min: -100.0,
        max: 100.0,
    },
];

/// The step-1 velocity disturbance `mag` (θ̇ ← θ̇ (1 − mag), or φ̇), a
/// fraction: ten times the robustness scan's [−1, 1] either way.
pub const DISTURBANCE: Limit = Limit {
    name: "disturbance",
    field: "disturbance",
    unit: "",
    min: -10.0,
    max: 10.0,
};

/// Checks a start state `[θ, φ, θ̇, φ̇]` against [`ANGLES`] and [`RATES`].
pub fn check_state(x: [f64; 4]) -> Result<[f64; 4], ModelError> {
    for (limit, v) in ANGLES.iter().chain(&RATES).zip(x) {
        limit.check(v)?;
    }
    Ok(x)
}

/// The table, in the field order of `SwmParams`.
pub const LIMITS: [Limit; 5] = [SLOPE, FOOT_MASS, LEG_LENGTH, HIP_MASS, GRAVITY];

/// A model parameter that cannot be simulated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The value is NaN.
    #[error("{} NaN is not a number", .limit.name)]
    NotANumber {
        /// The parameter's range.
        limit: Limit,
    },
    /// The value (possibly infinite) is outside the closed range.
    #[error("{}", out_of_range(.limit, *.value))]
    OutOfRange {
        /// The parameter's range.
        limit: Limit,
        /// The refused value.
        value: f64,
    },
    /// [`check`] was asked about a parameter the table does not have.
    #[error(
        "unknown model parameter {0:?}: expected slope, foot_mass, leg_length, hip_mass or gravity"
    )]
    UnknownParameter(String),
}

impl ModelError {
    /// The refused parameter's field name ("foot_mass"), for messages that
    /// name a file's field; `None` for an unknown parameter.
    pub fn field(&self) -> Option<&'static str> {
        match self {
            Self::NotANumber { limit } | Self::OutOfRange { limit, .. } => Some(limit.field),
            Self::UnknownParameter(_) => None,
        }
    }
}

impl Limit {
    /// True when `value` is inside the closed range (never for NaN).
    pub fn contains(&self, value: f64) -> bool {
        (self.min..=self.max).contains(&value)
    }

    /// `value` if it is inside the range, else the error naming the range,
    /// e.g. "foot mass 1e308 kg is outside [1e-9, 1] kg".
    pub fn check(&self, value: f64) -> Result<f64, ModelError> {
        if value.is_nan() {
            Err(ModelError::NotANumber { limit: *self })
        } else if self.contains(value) {
            Ok(value)
        } else {
            Err(ModelError::OutOfRange {
                limit: *self,
                value,
            })
        }
    }
}

/// The table's entry for a parameter, by name ("foot mass") or field ("foot_mass").
pub fn limit(name: &str) -> Option<&'static Limit> {
    LIMITS.iter().find(|l| l.name == name || l.field == name)
}

/// Checks `value` of the parameter `name` ("foot mass" or "foot_mass") against the table.
pub fn check(name: &str, value: f64) -> Result<f64, ModelError> {
    limit(name)
        .ok_or_else(|| ModelError::UnknownParameter(name.to_owned()))?
        .check(value)
}

/// A number as people write it: plain between 1e-4 and 1e6, else in
/// scientific notation (Rust's `{}` would print 1e308 with 309 digits).
pub fn format_number(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || a.is_nan() || (1e-4..1e6).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

fn out_of_range(limit: &Limit, value: f64) -> String {
    let unit = if limit.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", limit.unit)
    };
    format!(
        "{} {}{unit} is outside [{}, {}]{unit}",
        limit.name,
        format_number(value),
        format_number(limit.min),
        format_number(limit.max),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_the_range() {
        let e = FOOT_MASS.check(1e308).expect_err("huge");
        assert_eq!(e.to_string(), "foot mass 1e308 kg is outside [1e-9, 1] kg");
        assert_eq!(e.field(), Some("foot_mass"));
        let e = check("gravity", f64::NAN).expect_err("NaN");
        assert_eq!(e.to_string(), "gravity NaN is not a number");
        let e = check("slope", f64::NEG_INFINITY).expect_err("infinite");
        assert_eq!(e.to_string(), "slope -inf rad is outside [-0.5, 0.5] rad");
        assert!(check("mass", 1.0).is_err());
    }

    #[test]
    fn the_ranges_are_closed_and_hold_the_thesis_cases() {
        for l in LIMITS {
            assert_eq!(l.check(l.min), Ok(l.min));
            assert_eq!(l.check(l.max), Ok(l.max));
            assert!(l.check(l.max * (1.0 + 1e-15)).is_err(), "{}", l.name);
            assert!(check(l.field, l.min).is_ok() && check(l.name, l.max).is_ok());
        }
        assert!(
            SLOPE.contains(0.004) && SLOPE.contains(0.0) && SLOPE.max < std::f64::consts::FRAC_PI_4
        );
        assert!(FOOT_MASS.contains(0.001) && FOOT_MASS.contains(0.01) && FOOT_MASS.contains(1e-8));
        assert!(HIP_MASS.contains(1.0) && LEG_LENGTH.contains(1.0) && GRAVITY.contains(10.0));
    }
}
