//! The check of an action's values before it is applied: every setting, from
//! any source, passes through [`check`] with the ranges of [`super::settings`].
//! One arm per action, no catch-all: a new action must say what it checks.

use super::action::Action;
use super::settings::{self, SEED_MAX};
use crate::app::lessons::MAX_CHOICES;

/// Whether `a`'s values are in range; the message names the setting and its range.
pub fn check(a: &Action) -> Result<(), String> {
    match a {
        Action::SetModel { slope, foot_mass } => {
            slope.map_or(Ok(()), |v| settings::slope(v).map(drop))?;
            foot_mass.map_or(Ok(()), |v| settings::foot_mass(v).map(drop))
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
        Action::FileNote(note) if note.chars().count() > settings::MAX_NOTICE_CHARS => Err(
            format!("a note of {} characters is too long", note.chars().count()),
        ),
        // Values every source gives in range: enums, flags, indices the
        // handlers look up (a missing earlier run is ignored), files (decoded
        // and checked when applied), and actions without values.
        Action::SetSeed(_)
        | Action::Predict(_)
        | Action::FileNote(_)
        | Action::Preset(_)
        | Action::TogglePlay
        | Action::OneStride
        | Action::ResetWalker
        | Action::Push
        | Action::SetPushKind(_)
        | Action::VirtualGravity
        | Action::SetForm(_)
        | Action::Fit
        | Action::Passive
        | Action::ResetPolicy
        | Action::Learn
        | Action::Pause
        | Action::ToggleLearn
        | Action::OneIteration
        | Action::SetFast(_)
        | Action::Refit
        | Action::LearnHere
        | Action::DismissModelChange
        | Action::DismissNotice
        | Action::ExportPolicy
        | Action::ExportCurve { .. }
        | Action::Import(_)
        | Action::FileOpened { .. }
        | Action::ExportRunCurve { .. }
        | Action::ExportRunPolicy(_)
        | Action::UseRunPolicy(_)
        | Action::RemoveRun(_)
        | Action::CopyShareLink
        | Action::AnalyseGait
        | Action::StartBifurcation
        | Action::MeasureTable
        | Action::SetLayers(_)
        | Action::ResetAll
        | Action::SetMode(_)
        | Action::LessonNext
        | Action::LessonPrev
        | Action::ScanBasin
        | Action::SetWalkerView(_)
        | Action::SetPortraitSwing(_)
        | Action::PlotsShown(_)
        | Action::SetTheme(_)
        | Action::SetReducedMotion(_)
        | Action::ExportPlotData(_) => Ok(()),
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
