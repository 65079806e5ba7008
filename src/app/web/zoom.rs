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
/// Nor for a pointer move: eframe listens for `touchmove` and `mousemove`
/// on the document, whose touch listeners Chromium makes passive, so
/// cancelling a touch move only logs "Unable to preventDefault inside
/// passive event listener" as a console error (and a mouse move has no
/// default to cancel); the touch start, cancelled on the canvas, already
/// keeps the browser from panning.
pub fn should_prevent_default(event: &egui::Event) -> bool {
    !is_browser_zoom(event) && !matches!(event, egui::Event::PointerMoved(_))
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
