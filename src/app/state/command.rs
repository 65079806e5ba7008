//! Commands from scripts (`lcl_command(json)`): `{"action": …}` or
//! `{"set": {…}}`, parsed and checked at once into [`Action`]s (the caller
//! gets "ok" or the reason); the page applies them on its next frame.

use serde_json::{Map, Value};

use super::action::Action;
use super::keys;
use super::settings;
use super::view::Theme;
use crate::app::lessons::{LessonState, Mode};
use crate::control::PolicyForm;
use crate::model::{Case, State};
use crate::sim::DisturbanceKind;

/// `"lesson": i`, a lesson index (0-based); out of range is refused, not clamped.
fn lesson(set: &Map<String, Value>) -> Result<Option<usize>, String> {
    match set.get("lesson") {
        None => Ok(None),
        Some(v) => {
            let i = v
                .as_u64()
                .ok_or_else(|| format!("lesson: expected a whole number, got {}", short_json(v)))?;
            LessonState::check_index(usize::try_from(i).unwrap_or(usize::MAX)).map(Some)
        }
    }
}

/// Settings to change; `None` leaves one as it is.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SetRequest {
    /// Slope γ, rad.
    pub slope: Option<f64>,
    /// Foot mass, kg.
    pub foot_mass: Option<f64>,
    /// σ²_start of the next learning run.
    pub variance: Option<f64>,
    /// Form of the next fit.
    pub param: Option<PolicyForm>,
    /// A thesis case (applied before slope and foot mass).
    pub case: Option<Case>,
    /// "Learn fast, draw less".
    pub fast: Option<bool>,
    /// Open this lesson (0-based).
    pub lesson: Option<usize>,
    /// Lessons or lab.
    pub mode: Option<Mode>,
    /// The virtual-gravity slope γ_v, rad.
    pub virtual_slope: Option<f64>,
    /// Which velocity a push scales.
    pub push_kind: Option<DisturbanceKind>,
    /// Dark or light.
    pub theme: Option<Theme>,
}

/// Longest command accepted, bytes.
pub const MAX_COMMAND_BYTES: usize = 64 * 1024;

/// Parses one command: `{"action": …}` or `{"set": {…}}`, into the actions it asks for.
pub fn parse(json: &str) -> Result<Vec<Action>, String> {
    if json.len() > MAX_COMMAND_BYTES {
        return Err(format!(
            "command of {} bytes refused: at most {MAX_COMMAND_BYTES}",
            json.len()
        ));
    }
    let value: Value = serde_json::from_str(json).map_err(|e| format!("bad JSON: {e}"))?;
    let Value::Object(obj) = value else {
        return Err("expected a JSON object".to_owned());
    };
    match obj.get("action").and_then(Value::as_str) {
        Some(name) if name == keys::START_FROM.0 => return parse_start_from(&obj),
        Some(name) if name == keys::PREDICT.0 => return parse_predict(&obj),
        Some(_) | None => {}
    }
    if obj.len() != 1 {
        return Err(r#"expected exactly one key, "action" or "set""#.to_owned());
    }
    if let Some(a) = obj.get("action") {
        return parse_action(a);
    }
    if let Some(Value::Object(set)) = obj.get("set") {
        return parse_set(set).map(|r| r.actions());
    }
    Err(r#"expected {"action": …} or {"set": {…}}"#.to_owned())
}

fn parse_action(a: &Value) -> Result<Vec<Action>, String> {
    match a.as_str().and_then(keys::command_action) {
        Some(action) => Ok(vec![action]),
        None => Err(format!(
            "unknown action {}: expected {}",
            short_json(a),
            keys::listed(keys::command_action_names())
        )),
    }
}

/// `v` as JSON, at most 60 characters.
fn short_json(v: &Value) -> String {
    settings::short(&v.to_string())
}

fn number(set: &Map<String, Value>, key: &str) -> Result<Option<f64>, String> {
    match set.get(key) {
        None => Ok(None),
        Some(v) => v
            .as_f64()
            .map(Some)
            .ok_or_else(|| format!("{key}: expected a number, got {}", short_json(v))),
    }
}

fn text<'a>(set: &'a Map<String, Value>, key: &str) -> Result<Option<&'a str>, String> {
    match set.get(key) {
        None => Ok(None),
        Some(v) => v
            .as_str()
            .map(Some)
            .ok_or_else(|| format!("{key}: expected a string, got {}", short_json(v))),
    }
}

/// `{"action":"start_from","state":[θ, φ, θ̇, φ̇]}` (rad, rad/s).
fn parse_start_from(obj: &Map<String, Value>) -> Result<Vec<Action>, String> {
    if let Some(k) = obj
        .keys()
        .find(|k| !matches!(k.as_str(), "action" | "state"))
    {
        return Err(format!(
            "start_from: unknown key {:?}: expected \"state\"",
            settings::short(k)
        ));
    }
    let Some(Value::Array(xs)) = obj.get("state") else {
        return Err("start_from needs \"state\": [θ, φ, θ̇, φ̇] (rad, rad/s)".to_owned());
    };
    let v: Vec<f64> = xs.iter().filter_map(Value::as_f64).collect();
    let [theta, phi, theta_dot, phi_dot] = v[..] else {
        return Err(format!(
            "start_from: state must be four numbers θ, φ, θ̇, φ̇, got {}",
            short_json(&Value::Array(xs.clone()))
        ));
    };
    let a = Action::StartFrom(State {
        theta,
        phi,
        theta_dot,
        phi_dot,
    });
    super::check::check(&a)?;
    Ok(vec![a])
}

/// `{"action":"predict","choice":i}`: answer the open lesson's question (0-based).
fn parse_predict(obj: &Map<String, Value>) -> Result<Vec<Action>, String> {
    if let Some(k) = obj
        .keys()
        .find(|k| !matches!(k.as_str(), "action" | "choice"))
    {
        return Err(format!(
            "predict: unknown key {:?}: expected \"choice\"",
            settings::short(k)
        ));
    }
    let Some(v) = obj.get("choice") else {
        return Err("predict needs \"choice\": the index of an answer, from 0".to_owned());
    };
    let i = v.as_u64().ok_or_else(|| {
        format!(
            "choice: expected a whole number from 0, got {}",
            short_json(v)
        )
    })?;
    let a = Action::Predict(usize::try_from(i).unwrap_or(usize::MAX));
    super::check::check(&a)?;
    Ok(vec![a])
}

fn parse_set(set: &Map<String, Value>) -> Result<SetRequest, String> {
    if let Some(k) = set.keys().find(|k| !keys::SET_KEYS.contains(&k.as_str())) {
        return Err(format!(
            "unknown setting {:?}: expected {}",
            settings::short(k),
            keys::listed(keys::SET_KEYS)
        ));
    }
    let fast = match set.get("fast") {
        None => None,
        Some(Value::Bool(b)) => Some(*b),
        Some(v) => return Err(format!("fast must be true or false, got {}", short_json(v))),
    };
    if set.is_empty() {
        return Err("set: nothing to set".to_owned());
    }
    Ok(SetRequest {
        slope: number(set, "slope")?.map(settings::slope).transpose()?,
        foot_mass: number(set, "foot_mass")?
            .map(settings::foot_mass)
            .transpose()?,
        variance: number(set, "variance")?
            .map(settings::variance)
            .transpose()?,
        param: text(set, "param")?.map(settings::form).transpose()?,
        case: text(set, "case")?.map(settings::case).transpose()?,
        fast,
        lesson: lesson(set)?,
        mode: text(set, "mode")?.map(Mode::parse).transpose()?,
        virtual_slope: number(set, "virtual_slope")?
            .map(settings::virtual_slope)
            .transpose()?,
        push_kind: text(set, "push_kind")?
            .map(settings::push_kind)
            .transpose()?,
        theme: text(set, "theme")?.map(Theme::parse).transpose()?,
    })
}

impl SetRequest {
    /// The actions that apply these settings: the case first, then slope and
    /// foot mass, then the rest.
    pub fn actions(&self) -> Vec<Action> {
        let mut out = Vec::new();
        if let Some(case) = self.case {
            out.push(Action::Preset(case));
        }
        if self.slope.is_some() || self.foot_mass.is_some() {
            out.push(Action::SetModel {
                slope: self.slope,
                foot_mass: self.foot_mass,
            });
        }
        if let Some(v) = self.variance {
            out.push(Action::SetVariance(v));
        }
        if let Some(form) = self.param {
            out.push(Action::SetForm(form));
        }
        if let Some(fast) = self.fast {
            out.push(Action::SetFast(fast));
        }
        if let Some(mode) = self.mode {
            out.push(Action::SetMode(mode));
        }
        if let Some(v) = self.virtual_slope {
            out.push(Action::SetVirtualSlope(v));
        }
        if let Some(kind) = self.push_kind {
            out.push(Action::SetPushKind(kind));
        }
        if let Some(theme) = self.theme {
            out.push(Action::SetTheme(theme));
        }
        if let Some(i) = self.lesson {
            out.push(Action::SetMode(Mode::Lessons));
            out.push(Action::SetLesson(i));
        }
        out
    }
}
