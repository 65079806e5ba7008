//! How often egui builds the accessibility tree the mirror follows. Building
//! it is a node for every widget, and mirroring it a diff of the whole tree:
//! a tenth of a frame's work and as much again after it. A screen reader
//! needs the tree at once when the student acts, and otherwise not sixty
//! times a second: the tree is built in a frame with input, in the frame
//! after (which shows what the input did), and else every [`TREE_EVERY_MS`]
//! but at most one frame in [`TREE_EVERY_FRAMES`] (a slow machine's frames
//! stay light), and at least every [`TREE_AT_LEAST_MS`]. The frames
//! between trees may repaint the still regions (`app::shell::still`).

/// The gap between two trees while nobody acts, ms: the cadence of the
/// plots' text alternatives, which change at most once a second.
pub const TREE_EVERY_MS: f64 = 500.0;
/// The least number of frames from one such tree to the next.
pub const TREE_EVERY_FRAMES: u32 = 40;
/// The longest gap between two trees, ms.
pub const TREE_AT_LEAST_MS: f64 = 5000.0;

/// Decides, frame by frame, whether egui builds the accessibility tree.
#[derive(Clone, Debug, Default)]
pub struct TreeCadence {
    last_tree_ms: Option<f64>,
    frames_since: u32,
    input_before: bool,
}

impl TreeCadence {
    /// Has the next frame build the tree: something arrived (a command, a
    /// file) whose effect this frame shows.
    pub fn arrived(&mut self) {
        self.input_before = true;
    }

    /// True if the frame at `now_ms` builds the tree; `input` says whether
    /// the student did something in it (a key, a click, a mirrored element's event).
    pub fn due(&mut self, now_ms: f64, input: bool) -> bool {
        self.frames_since = self.frames_since.saturating_add(1);
        let waited = (self.last_tree_ms).is_none_or(|t| {
            let gap = now_ms - t;
            !(0.0..TREE_AT_LEAST_MS).contains(&gap)
                || (gap >= TREE_EVERY_MS && self.frames_since >= TREE_EVERY_FRAMES)
        });
        let due = input || self.input_before || waited;
        self.input_before = input;
        if due {
            self.last_tree_ms = Some(now_ms);
            self.frames_since = 0;
        }
        due
    }
}

/// True if `event` is the student acting (not the pointer merely moving,
/// which a screen reader does not follow).
pub fn is_input(event: &egui::Event) -> bool {
    !matches!(
        event,
        egui::Event::PointerMoved(_) | egui::Event::MouseMoved(_) | egui::Event::PointerGone
    )
}

fn tree_frame_id() -> egui::Id {
    egui::Id::unique("lcl_tree_frame")
}

/// Notes on `ctx` whether the coming frame builds the tree (the page's
/// plugin does, before egui begins the frame).
pub fn set_tree_frame(ctx: &egui::Context, tree: bool) {
    ctx.data_mut(|d| d.insert_temp(tree_frame_id(), tree));
}

/// True if this frame builds the tree: always, unless told otherwise
/// ([`set_tree_frame`]; natively egui's AccessKit is always on).
pub fn is_tree_frame(ctx: &egui::Context) -> bool {
    ctx.data(|d| d.get_temp::<bool>(tree_frame_id()))
        .unwrap_or(true)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tree_on_input_the_frame_after_and_else_every_half_second() {
        let mut c = TreeCadence::default();
        assert!(c.due(0.0, false), "the first frame");
        assert!(!c.due(16.0, false));
        assert!(c.due(32.0, true), "a frame with input");
        assert!(
            c.due(48.0, false),
            "the frame after shows what the input did"
        );
        let mut frames = 0;
        let mut t = 48.0;
        while !c.due(t + 16.0, false) {
            t += 16.0;
            frames += 1;
        }
        assert_eq!(
            (frames, t + 16.0 - 48.0),
            (39, 640.0),
            "at 60 frames/s: 40 frames"
        );
        assert!(c.due(t - 100.0, false), "a clock that went back");
        assert!(!c.due(t - 84.0, false));
        c.arrived();
        assert!(c.due(t - 68.0, false), "after a command");
    }

    /// Which of `frames` frames, `frame_ms` apart and without input, build a
    /// tree after the first.
    fn trees(frame_ms: f64, frames: u32) -> Vec<u32> {
        let mut c = TreeCadence::default();
        assert!(c.due(0.0, false));
        (1..=frames)
            .filter(|i| c.due(f64::from(*i) * frame_ms, false))
            .collect()
    }

    #[test]
    fn a_slow_machine_builds_one_tree_in_40_frames_and_one_in_5_s() {
        assert_eq!(trees(100.0, 90), [40, 80], "at 100 ms a frame");
        assert_eq!(trees(1000.0, 12), [5, 10], "at 1 s a frame");
    }

    #[test]
    fn pointer_moves_are_not_input() {
        let moved = egui::Event::PointerMoved(egui::pos2(1.0, 2.0));
        assert!(!is_input(&moved));
        assert!(is_input(&egui::Event::Key {
            key: egui::Key::Tab,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        }));
    }
}
