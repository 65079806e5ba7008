//! The page in a kittest `Harness`, shared by the UI tests: the real `Shell`
//! opened at a link, on a clock that moves at every look, with the effects
//! its frames hand to the host kept.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::shell::Shell;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::{Drawn, Effect, Resources};

thread_local! {
    static NOW_MS: std::cell::Cell<f64> = const { std::cell::Cell::new(0.0) };
}

/// A clock 0.05 ms later at every look, so each frame's jobs stop at their
/// budgets as in the page (the work a frame does depends only on the looks).
pub fn clock() -> f64 {
    NOW_MS.with(|t| {
        t.set(t.get() + 0.05);
        t.get()
    })
}

/// A clock that stands still: every frame finishes its jobs' work.
pub fn still() -> f64 {
    0.0
}

/// The shell and the effects its frames handed to the host.
pub struct Page {
    pub shell: Shell,
    pub effects: Vec<Effect>,
    /// What the frames gave the live region, in order.
    pub said: Vec<String>,
    /// Each frame builds the accessibility tree (as natively; the page's
    /// plugin builds one only now and then, `app::a11y::TreeCadence`).
    pub tree_frames: bool,
    /// When the last frame asked to be followed.
    pub repaint: Option<limit_cycle_lab::app::shell::Repaint>,
    /// Actions the next frame receives, as from `lcl_command`.
    pub arriving: Vec<limit_cycle_lab::app::state::Action>,
}

impl Page {
    pub fn lab(&self) -> &Lab {
        self.shell.lab()
    }

    /// What the last frame drew (as `lcl_status().drawn`).
    pub fn drawn(&self) -> Drawn {
        self.shell.records().drawn
    }
}

/// The page opened at `query`, `w` × `h` points.
pub fn page(query: &str, w: f32, h: f32) -> Harness<'static, Page> {
    let (res, error) = Resources::new(clock);
    assert_eq!(error, None);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, query);
    let page = Page {
        shell: Shell::new(lab),
        effects: Vec::new(),
        said: Vec::new(),
        tree_frames: true,
        repaint: None,
        arriving: Vec::new(),
    };
    let mut h = Harness::builder()
        .with_size(egui::vec2(w, h))
        // The page draws what egui's fonts lack (⟲, ∇, ▶ …) with the browser's fonts.
        .allow_missing_glyphs()
        .build_ui_state(
            |ui, p: &mut Page| {
                limit_cycle_lab::app::a11y::set_tree_frame(ui.ctx(), p.tree_frames);
                let end = p.shell.frame_ui(ui, std::mem::take(&mut p.arriving));
                p.effects.extend(end.effects);
                p.said.extend(end.announcements);
                p.repaint = Some(end.repaint);
            },
            page,
        );
    h.run_steps(2);
    h
}

/// Clicks the widget named `name` and draws two frames (the click's, and the one that applies it).
pub fn press(h: &mut Harness<'static, Page>, name: &str) {
    h.get_by_label(name).click();
    h.run_steps(2);
}
