//! The polite live region's text: what the shell announces in a frame,
//! joined, and made to differ from the last text so that a screen reader
//! says a repeated message again ("the walker fell", twice).

/// The most characters written into the region at once.
pub const MAX_CHARS: usize = 600;

/// The live region's text, kept between frames.
#[derive(Debug, Default)]
pub struct LiveRegion {
    last: String,
}

impl LiveRegion {
    /// The new text for `messages` (none when there are none): the
    /// messages joined by spaces, at most [`MAX_CHARS`] characters, with a
    /// no-break space added or taken off when it equals the last text.
    pub fn text_for(&mut self, messages: &[String]) -> Option<&str> {
        let parts: Vec<&str> = (messages.iter())
            .map(|m| m.trim())
            .filter(|m| !m.is_empty())
            .collect();
        if parts.is_empty() {
            return None;
        }
        let mut text: String = parts.join(" ").chars().take(MAX_CHARS).collect();
        if text == self.last.trim_end_matches('\u{a0}') && !self.last.ends_with('\u{a0}') {
            text.push('\u{a0}');
        }
        self.last = text;
        Some(&self.last)
    }

    /// The text last written.
    pub fn text(&self) -> &str {
        &self.last
    }
}
