//! The check of an action's values before it is applied: every setting, from
//! any source, passes through [`check`] with the ranges of [`super::settings`].

use super::action::Action;
use super::settings::{self, SEED_MAX};
use crate::app::lessons::MAX_CHOICES;

/// Whether `a`'s values are in range; the message names the setting and its range.
pub fn check(a: &Action) -> Result<(), String> {
    match a {
        Action::SetModel { slope, foot_mass } => {
            if let Some(v) = slope {
                settings::slope(*v)?;
            }
            if let Some(v) = foot_mass {
                settings::foot_mass(*v)?;
            }
            Ok(())
        }
        Action::SetPush(v) => settings::push(*v).map(drop),
        Action::SetVirtualSlope(v) => settings::virtual_slope(*v).map(drop),
        Action::SetSpeed(v) => settings::speed(*v).map(drop),
        Action::SetVariance(v) => settings::variance(*v).map(drop),
        Action::SetLearnSettings(s) => s.validate(),
        Action::StartFrom(x) | Action::StartFromBasin(x) => start_state(x),
        Action::Predict(i) if *i >= MAX_CHOICES => Err(format!(
            "choice {i} does not exist: a question has at most {MAX_CHOICES} choices, 0 to {}",
            MAX_CHOICES - 1
        )),
        Action::SetLesson(i) => crate::app::lessons::LessonState::check_index(*i).map(drop),
        Action::SetSeed(s) if *s > SEED_MAX => {
            Err(format!("seed {s} is not a whole number in 0..={SEED_MAX}"))
        }
        _ => Ok(()),
    }
}

/// A start state: four finite numbers, the stance leg above the ground.
fn start_state(x: &crate::model::State) -> Result<(), String> {
    if !x.is_finite() {
        return Err("start state: expected four finite numbers θ, φ, dθ/dt, dφ/dt".into());
    }
    if x.theta.abs() >= std::f64::consts::FRAC_PI_2 || x.phi.abs() >= std::f64::consts::PI {
        return Err(format!(
            "start state: θ = {} rad and φ = {} rad must be within (−π/2, π/2) and (−π, π)",
            settings::readable(x.theta),
            settings::readable(x.phi)
        ));
    }
    Ok(())
}
