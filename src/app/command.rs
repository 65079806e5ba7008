//! Commands from JavaScript (`lcl_command(json)`): parsed and checked at once
//! (the caller gets "ok" or the reason), queued in a thread-local, and
//! applied by the app at the start of its next frame.

use std::cell::RefCell;
use std::collections::VecDeque;

use serde_json::{Map, Value};

use super::checks;
use crate::control::PolicyForm;
use crate::model::Case;

/// A checked command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Start learning (nothing if it already runs).
    Learn,
    /// Pause learning.
    Pause,
    /// Finish one PoWER iteration now.
    Iterate,
    /// Fit the initial policy of the selected form.
    Fit,
    /// Walker back to x0.
    Reset,
    /// The "reset policy" button.
    ResetPolicy,
    /// The "reset all" button (confirmed).
    ResetAll,
    /// Push the next stride by the panel's magnitude.
    Push,
    /// Skip to the next stride.
    Stride,
    /// Change settings.
    Set(SetRequest),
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
}

thread_local! {
    static QUEUE: RefCell<VecDeque<Command>> = const { RefCell::new(VecDeque::new()) };
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

/// Most queued commands; more are refused.
const MAX_QUEUE: usize = 64;

/// Lets [`submit`] wake the app up when it sleeps between frames.
pub fn set_context(ctx: egui::Context) {
    CONTEXT.with(|c| *c.borrow_mut() = Some(ctx));
}

/// Parses, checks and queues `json`; "ok" or why not.
pub fn submit(json: &str) -> String {
    match parse(json) {
        Ok(cmd) => {
            let queued = QUEUE.with(|q| {
                let mut q = q.borrow_mut();
                if q.len() >= MAX_QUEUE {
                    return false;
                }
                q.push_back(cmd);
                true
            });
            if !queued {
                return "command queue full; wait for the app to draw a frame".to_owned();
            }
            CONTEXT.with(|c| {
                if let Some(ctx) = c.borrow().as_ref() {
                    ctx.request_repaint();
                }
            });
            "ok".to_owned()
        }
        Err(e) => e,
    }
}

/// Takes every queued command, oldest first.
pub fn drain() -> Vec<Command> {
    QUEUE.with(|q| q.borrow_mut().drain(..).collect())
}

/// Parses one command: `{"action": …}` or `{"set": {…}}`.
pub fn parse(json: &str) -> Result<Command, String> {
    let value: Value = serde_json::from_str(json).map_err(|e| format!("bad JSON: {e}"))?;
    let Value::Object(obj) = value else {
        return Err("expected a JSON object".to_owned());
    };
    if obj.len() != 1 {
        return Err(r#"expected exactly one key, "action" or "set""#.to_owned());
    }
    if let Some(a) = obj.get("action") {
        return parse_action(a);
    }
    if let Some(Value::Object(set)) = obj.get("set") {
        return parse_set(set).map(Command::Set);
    }
    Err(r#"expected {"action": …} or {"set": {…}}"#.to_owned())
}

fn parse_action(a: &Value) -> Result<Command, String> {
    match a.as_str() {
        Some("learn") => Ok(Command::Learn),
        Some("pause") => Ok(Command::Pause),
        Some("iterate") => Ok(Command::Iterate),
        Some("fit") => Ok(Command::Fit),
        Some("reset") => Ok(Command::Reset),
        Some("reset_policy") => Ok(Command::ResetPolicy),
        Some("reset_all") => Ok(Command::ResetAll),
        Some("push") => Ok(Command::Push),
        Some("stride") => Ok(Command::Stride),
        _ => Err(format!(
            "unknown action {a}: expected learn, pause, iterate, fit, reset, reset_policy, \
             reset_all, push or stride"
        )),
    }
}

fn number(set: &Map<String, Value>, key: &str) -> Result<Option<f64>, String> {
    match set.get(key) {
        None => Ok(None),
        Some(v) => v
            .as_f64()
            .map(Some)
            .ok_or_else(|| format!("{key}: expected a number, got {v}")),
    }
}

fn text<'a>(set: &'a Map<String, Value>, key: &str) -> Result<Option<&'a str>, String> {
    match set.get(key) {
        None => Ok(None),
        Some(v) => v
            .as_str()
            .map(Some)
            .ok_or_else(|| format!("{key}: expected a string, got {v}")),
    }
}

fn parse_set(set: &Map<String, Value>) -> Result<SetRequest, String> {
    const KEYS: [&str; 6] = ["slope", "foot_mass", "variance", "param", "case", "fast"];
    if let Some(k) = set.keys().find(|k| !KEYS.contains(&k.as_str())) {
        return Err(format!(
            "unknown setting {k:?}: expected slope, foot_mass, variance, param, case or fast"
        ));
    }
    let fast = match set.get("fast") {
        None => None,
        Some(Value::Bool(b)) => Some(*b),
        Some(v) => return Err(format!("fast must be true or false, got {v}")),
    };
    if set.is_empty() {
        return Err("set: nothing to set".to_owned());
    }
    Ok(SetRequest {
        slope: number(set, "slope")?.map(checks::slope).transpose()?,
        foot_mass: number(set, "foot_mass")?
            .map(checks::foot_mass)
            .transpose()?,
        variance: number(set, "variance")?.map(checks::variance).transpose()?,
        param: text(set, "param")?.map(checks::param).transpose()?,
        case: text(set, "case")?.map(checks::case).transpose()?,
        fast,
    })
}
