//! What a frame of the [`super::Shell`] leaves for its host: effects, when to
//! draw next, and what a screen reader should say.

use crate::app::state::Effect;

/// Frame interval of "learn fast, draw less" while web workers learn.
pub const FAST_FRAME_INTERVAL: std::time::Duration = std::time::Duration::from_millis(100);

/// When the host should draw the next frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Repaint {
    /// At once: something runs.
    Now,
    /// After this long ("learn fast, draw less" with web workers).
    After(std::time::Duration),
    /// Only on input.
    OnInput,
}

/// What a frame leaves for the host.
#[derive(Debug)]
pub struct FrameEnd {
    /// What only the host can do (downloads, the file dialog, the clipboard).
    pub effects: Vec<Effect>,
    /// When to draw the next frame.
    pub repaint: Repaint,
    /// Web workers learn while the page draws less: they need not wake it for each share.
    pub draw_less: bool,
    /// What a screen reader should say (the page's polite live region).
    pub announcements: Vec<String>,
}
