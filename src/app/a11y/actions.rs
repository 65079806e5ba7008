//! What a student does to a mirrored element, as the AccessKit action
//! requests egui answers: focus, a click (Enter, Space, a screen reader's
//! double tap), a slider's step.
//!
//! Arrow keys step a slider or number field by egui's own step (its
//! `step_by`, or one point along the rail); PageUp/PageDown by ten of them;
//! Home/End set the least and greatest value. Shift with an arrow key sets
//! the value a tenth of a step away ([`super::Control::fine`]), but not finer
//! than the decimals the field shows (egui rounds to them); a slider with
//! `step_by` takes nothing finer than its step.

use egui::accesskit::{Action, ActionData, ActionRequest, NodeId, TreeId};

use super::Mirror;
use super::roles::Kind;

/// A key that moves a slider or number field.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Step {
    /// ArrowUp, ArrowRight: one step up.
    Up,
    /// ArrowDown, ArrowLeft: one step down.
    Down,
    /// PageUp: ten steps up.
    PageUp,
    /// PageDown: ten steps down.
    PageDown,
    /// Home: the least value.
    Least,
    /// End: the greatest value.
    Greatest,
}

/// What happened to a mirrored element in the page.
#[derive(Clone, Debug, PartialEq)]
pub enum DomInput {
    /// It got the keyboard focus.
    Focus(NodeId),
    /// It was clicked (a button's Enter or Space, or a screen reader's activation).
    Click(NodeId),
    /// A step key on a slider or number field; `fine` with Shift.
    Step {
        /// The node.
        id: NodeId,
        /// Which key.
        step: Step,
        /// Shift was held.
        fine: bool,
    },
    /// A range input's value changed in the page (a phone's screen reader swipes it).
    SetNumber(NodeId, f64),
    /// A text field's text changed.
    SetText(NodeId, String),
    /// A key on a widget that takes its own keys; it goes to egui as a key
    /// press while the widget has egui's focus (no action request).
    Key(NodeId, egui::Key),
}

impl Step {
    /// The step of a key's `KeyboardEvent.key`, if it is one.
    pub fn of_key(key: &str) -> Option<Self> {
        Some(match key {
            "ArrowUp" | "ArrowRight" => Self::Up,
            "ArrowDown" | "ArrowLeft" => Self::Down,
            "PageUp" => Self::PageUp,
            "PageDown" => Self::PageDown,
            "Home" => Self::Least,
            "End" => Self::Greatest,
            _ => return None,
        })
    }
}

/// Steps that PageUp and PageDown take.
pub const PAGE_STEPS: usize = 10;

impl Mirror {
    /// The action requests for `input` (none for a node the mirror does not
    /// hold, or an action it does not take).
    pub fn requests(&self, input: &DomInput) -> Vec<ActionRequest> {
        let id = match input {
            DomInput::Focus(id) | DomInput::Click(id) | DomInput::SetNumber(id, _) => *id,
            DomInput::SetText(id, _) | DomInput::Step { id, .. } | DomInput::Key(id, _) => *id,
        };
        let Some((node, described)) = self.mirrored(id) else {
            return Vec::new();
        };
        let request = |action, data| ActionRequest {
            action,
            target_tree: TreeId::ROOT,
            target_node: id,
            data,
        };
        let takes = |action| node.supports_action(action) && !node.is_disabled();
        match input {
            DomInput::Focus(_) if takes(Action::Focus) => vec![request(Action::Focus, None)],
            DomInput::Click(_) if takes(Action::Click) => vec![request(Action::Click, None)],
            DomInput::SetText(_, text) if takes(Action::SetValue) => {
                vec![request(
                    Action::SetValue,
                    Some(ActionData::Value(text.as_str().into())),
                )]
            }
            DomInput::SetNumber(_, x) if takes(Action::SetValue) && x.is_finite() => {
                let x = described.control.map_or(*x, |c| x.clamp(c.min, c.max));
                vec![request(Action::SetValue, Some(ActionData::NumericValue(x)))]
            }
            DomInput::Step { step, fine, .. } => {
                let Some(c) = described.control.filter(|_| described.kind != Kind::Plain) else {
                    return Vec::new();
                };
                let set = |x: f64| {
                    let x = x.clamp(c.min, c.max);
                    takes(Action::SetValue)
                        .then(|| request(Action::SetValue, Some(ActionData::NumericValue(x))))
                };
                let times = |action, n| {
                    let one = takes(action).then(|| request(action, None));
                    one.map(|r| vec![r; n]).unwrap_or_default()
                };
                match (step, fine) {
                    (Step::Up, true) => set(c.value + c.fine).into_iter().collect(),
                    (Step::Down, true) => set(c.value - c.fine).into_iter().collect(),
                    (Step::Up, false) => times(Action::Increment, 1),
                    (Step::Down, false) => times(Action::Decrement, 1),
                    (Step::PageUp, _) => times(Action::Increment, PAGE_STEPS),
                    (Step::PageDown, _) => times(Action::Decrement, PAGE_STEPS),
                    (Step::Least, _) => set(c.min).into_iter().collect(),
                    (Step::Greatest, _) => set(c.max).into_iter().collect(),
                }
            }
            _ => Vec::new(),
        }
    }
}
