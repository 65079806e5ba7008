//! What egui's widgets do not say about themselves, said by the UI code:
//! `ui.heading` is a plain label to AccessKit, and a row of selectable
//! labels is a row of toggle buttons, not tabs. These write the role into
//! the widget's AccessKit node (nothing when AccessKit is off).

use egui::accesskit::Role;

/// Marks `response`'s widget as a heading of `level` (1 for the page's title).
pub fn heading(response: &egui::Response, level: usize) {
    response.ctx.accesskit_node_builder(response.id, |node| {
        node.set_role(Role::Heading);
        // AccessKit's level is zero-based, ARIA's `aria-level` one-based.
        node.set_level(level.saturating_sub(1));
        if let Some(text) = node.value().map(str::to_owned) {
            node.clear_value();
            node.set_label(text);
        }
    });
}

/// Marks `response`'s widget as a tab, selected or not; its container
/// should be marked with [`tab_list`].
pub fn tab(response: &egui::Response, selected: bool) {
    response.ctx.accesskit_node_builder(response.id, |node| {
        node.set_role(Role::Tab);
        node.clear_toggled();
        node.set_selected(selected);
    });
}

/// Marks `ui`'s node as a tab list (the container of [`tab`]s); a new `Ui`
/// can be given the role by `egui::UiBuilder::accessibility_role` instead.
pub fn tab_list(ui: &egui::Ui) {
    ui.ctx().accesskit_node_builder(ui.unique_id(), |node| {
        node.set_role(Role::TabList);
    });
}
