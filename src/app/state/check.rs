//! The check of an action's values before it is applied: every setting, from
//! any source, passes through [`check`] with the ranges of [`super::settings`].

use super::action::Action;
use super::settings::{self, SEED_MAX};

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
        Action::SetSpeed(v) => settings::speed(*v).map(drop),
        Action::SetVariance(v) => settings::variance(*v).map(drop),
        Action::SetLearnSettings(s) => s.validate(),
        Action::SetSeed(s) if *s > SEED_MAX => {
            Err(format!("seed {s} is not a whole number in 0..={SEED_MAX}"))
        }
        _ => Ok(()),
    }
}
