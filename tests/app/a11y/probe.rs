//! An egui UI in a kittest harness with the mirror beside it: each frame's
//! AccessKit update goes through [`Mirror::update`] and its operations are
//! replayed into a [`Dom`].

use std::sync::{Arc, Mutex};

use egui::accesskit::{ActionRequest, TreeUpdate};
use egui_kittest::Harness;
use limit_cycle_lab::app::a11y::{DomInput, DomOp, Mirror};

use super::dom::Dom;

/// Keeps a copy of each frame's update (kittest takes the original).
pub struct Grab(pub Arc<Mutex<Option<TreeUpdate>>>);

impl egui::Plugin for Grab {
    fn debug_name(&self) -> &'static str {
        "grab_accesskit"
    }

    fn output_hook(&mut self, _ctx: &egui::Context, output: &mut egui::FullOutput) {
        if let Ok(mut slot) = self.0.lock() {
            slot.clone_from(&output.platform_output.accesskit_update);
        }
    }
}

pub struct Probe<'a, S> {
    pub harness: Harness<'a, S>,
    pub mirror: Mirror,
    pub dom: Dom,
    grabbed: Arc<Mutex<Option<TreeUpdate>>>,
    /// Every operation so far, in order.
    pub all_ops: Vec<DomOp>,
}

impl<'a, S> Probe<'a, S> {
    pub fn new(harness: Harness<'a, S>) -> Self {
        let grabbed = Arc::new(Mutex::new(None));
        harness.ctx.add_plugin(Grab(Arc::clone(&grabbed)));
        Self {
            harness,
            mirror: Mirror::new(),
            dom: Dom::default(),
            grabbed,
            all_ops: Vec::new(),
        }
    }

    /// The last frame's update.
    pub fn update(&self) -> TreeUpdate {
        self.grabbed
            .lock()
            .expect("lock")
            .clone()
            .expect("an AccessKit update")
    }

    /// One frame; the mirror's operations for it.
    pub fn step(&mut self) -> Vec<DomOp> {
        self.harness.step();
        let ops = self.mirror.update(&self.update(), 1.0);
        self.dom.apply(&ops);
        self.all_ops.extend(ops.iter().cloned());
        ops
    }

    /// `n` frames.
    pub fn steps(&mut self, n: usize) {
        for _ in 0..n {
            self.step();
        }
    }

    /// Sends what a student did to an element to egui, as the page does, and runs two frames.
    pub fn act(&mut self, input: DomInput) -> Vec<ActionRequest> {
        let requests = self.mirror.requests(&input);
        for r in &requests {
            self.harness
                .event(egui::Event::AccessKitActionRequest(r.clone()));
        }
        self.steps(2);
        requests
    }
}
