//! Ctrl+wheel and a trackpad's pinch zoom the page as the browser's own zoom
//! (Ctrl + / −) does: eframe's web runner cancels the wheel's default, so by
//! itself the browser never zooms. [`should_prevent_default`] lets these
//! events through to the browser, and [`keep_from_egui`] takes them out of
//! egui's input so that no plot zooms as well. eframe follows the browser's
//! zoom through `devicePixelRatio`; a touch screen's pinch is the shell's
//! (`shell::zoom`).

/// Whether eframe should cancel the browser's default for `event`: not for
/// the wheel with Ctrl (or Cmd) held, nor a trackpad's pinch (which the
/// browser reports as a Ctrl+wheel and eframe turns into `Event::Zoom`).
pub fn should_prevent_default(event: &egui::Event) -> bool {
    !is_browser_zoom(event)
}

/// A wheel event the browser zooms the page for.
fn is_browser_zoom(event: &egui::Event) -> bool {
    match event {
        egui::Event::Zoom(_) => true,
        egui::Event::MouseWheel { modifiers, .. } => modifiers.ctrl || modifiers.command,
        _ => false,
    }
}

/// Takes the browser's zoom events out of egui's `input`.
pub fn keep_from_egui(input: &mut egui::RawInput) {
    input.events.retain(|e| !is_browser_zoom(e));
}
