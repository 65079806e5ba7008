//! The share link button and the notice about ignored link settings.

use crate::app::record::UiOut;
use crate::app::state::Action;

/// The "copy share link" button, and the last link copied, selectable (in
/// case the clipboard is blocked).
pub fn share_ui(ui: &mut egui::Ui, shown: Option<&str>, out: &mut UiOut) {
    if ui
        .button("copy share link")
        .on_hover_text(
            "Copies a link to this page with the current case, form, slope, foot mass, \
             learning settings and seed; opening it starts the app with these settings (and \
             starts learning if it runs now).",
        )
        .clicked()
    {
        out.send(Action::CopyShareLink);
    }
    if let Some(link) = shown {
        let mut text = link;
        ui.add(egui::TextEdit::singleline(&mut text).desired_width(f32::INFINITY))
            .on_hover_text(
                "The share link (also copied to the clipboard); select it to copy by hand.",
            );
    }
}

/// The notice banner about a bad URL; "dismiss" goes to `out`.
pub fn notice_ui(ui: &mut egui::Ui, notice: &str, out: &mut UiOut) {
    ui.horizontal_wrapped(|ui| {
        ui.colored_label(
            ui.visuals().warn_fg_color,
            format!("⚠ Some link settings were ignored, defaults used instead: {notice}"),
        );
        if ui
            .small_button("dismiss")
            .on_hover_text("Hide this notice.")
            .clicked()
        {
            out.send(Action::DismissNotice);
        }
    });
}
