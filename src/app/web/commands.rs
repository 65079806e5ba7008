//! The queue between `lcl_command()` and the app: a command is parsed and
//! checked at once (the caller gets "ok" or the reason) into actions, queued
//! in a thread-local, and applied by the app at the start of its next frame.

use std::cell::RefCell;
use std::collections::VecDeque;

use crate::app::state::{Action, command};

thread_local! {
    static QUEUE: RefCell<VecDeque<Action>> = const { RefCell::new(VecDeque::new()) };
    static CONTEXT: RefCell<Option<egui::Context>> = const { RefCell::new(None) };
}

/// Most queued actions; more are refused.
const MAX_QUEUE: usize = 64;

/// Lets [`submit`] wake the app up when it sleeps between frames.
pub fn set_context(ctx: egui::Context) {
    CONTEXT.with(|c| *c.borrow_mut() = Some(ctx));
}

/// Parses, checks and queues `json`; "ok" or why not.
pub fn submit(json: &str) -> String {
    let actions = match command::parse(json) {
        Ok(a) => a,
        Err(e) => return e,
    };
    let queued = QUEUE.with(|q| {
        let mut q = q.borrow_mut();
        if q.len() + actions.len() > MAX_QUEUE {
            return false;
        }
        q.extend(actions);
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

/// Takes every queued action, oldest first.
pub fn drain() -> Vec<Action> {
    QUEUE.with(|q| q.borrow_mut().drain(..).collect())
}
