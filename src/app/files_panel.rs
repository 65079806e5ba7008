//! The "export and import" section: the walker's policy and the learning
//! curve (JSON, CSV) as downloads, files read back through the file dialog,
//! and the earlier runs kept by [`super::runs`].

use egui::{RichText, Ui};

use super::runs::{MAX_RUNS, Runs};

/// A file action the user asked for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileAction {
    /// Download the walker's policy (JSON).
    ExportPolicy,
    /// Download the current learning curve (JSON, or CSV if true).
    ExportCurve(bool),
    /// Pick a policy file and put it on the walker.
    ImportPolicy,
    /// Pick a learning-curve file and show it with the earlier runs.
    ImportCurve,
    /// Download earlier run i's curve (JSON, or CSV if true).
    ExportRunCurve(usize, bool),
    /// Download earlier run i's best policy.
    ExportRunPolicy(usize),
    /// Put earlier run i's best policy on the walker.
    UseRunPolicy(usize),
    /// Forget earlier run i.
    RemoveRun(usize),
}

/// What the section shows.
pub struct FilesView<'a> {
    pub has_policy: bool,
    pub has_curve: bool,
    pub note: Option<&'a str>,
    pub runs: &'a Runs,
}

/// The section; returns the actions asked for.
pub fn files_panel_ui(ui: &mut Ui, v: &FilesView<'_>) -> Vec<FileAction> {
    let mut actions = Vec::new();
    let shown = egui::CollapsingHeader::new("export and import").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            let policy = ui
                .add_enabled(v.has_policy, egui::Button::new("export policy"))
                .on_disabled_hover_text("The walker is passive: fit or import a policy first.")
                .on_hover_text(
                    "Saves the walker's policy as JSON: RBF centres, weights, model, and where it \
                     came from (case, fit, seed, PoWER settings, tolerance, crate version).",
                );
            super::status::record_rect("export_policy_button", policy.rect);
            if policy.clicked() {
                actions.push(FileAction::ExportPolicy);
            }
            let import = ui.button("import policy").on_hover_text(
                "Loads a policy JSON file (from this app or `lcl fit --out`); its model's slope \
                 and foot mass are applied.",
            );
            super::status::record_rect("import_policy_button", import.rect);
            if import.clicked() {
                actions.push(FileAction::ImportPolicy);
            }
        });
        ui.horizontal_wrapped(|ui| {
            for (label, csv, name) in [
                ("export curve JSON", false, "export_curve_json_button"),
                ("export curve CSV", true, "export_curve_csv_button"),
            ] {
                let button = ui
                    .add_enabled(v.has_curve, egui::Button::new(label))
                    .on_disabled_hover_text("No learning run yet: press learn first.")
                    .on_hover_text(
                        "Saves the learning curve of every trial (noise-free, batch mean, best), \
                         their mean ± std, and the run's settings and seeds.",
                    );
                super::status::record_rect(name, button.rect);
                if button.clicked() {
                    actions.push(FileAction::ExportCurve(csv));
                }
            }
            if ui
                .button("import curve")
                .on_hover_text(
                    "Loads a learning-curve JSON file and overlays it on the learning plot.",
                )
                .clicked()
            {
                actions.push(FileAction::ImportCurve);
            }
        });
        if let Some(note) = v.note {
            ui.label(RichText::new(note).small());
        }
        runs_ui(ui, v.runs, &mut actions);
    });
    super::status::record_section("files", &shown);
    actions
}

fn runs_ui(ui: &mut Ui, runs: &Runs, actions: &mut Vec<FileAction>) {
    if runs.list().is_empty() {
        return;
    }
    ui.separator();
    ui.label(RichText::new("earlier runs").strong())
        .on_hover_text(
            "Learning runs replaced by a new fit, a model change or an import. They stay on the \
         learning plot (thin lines) until removed.",
        );
    for (i, run) in runs.list().iter().enumerate() {
        ui.label(RichText::new(&run.label).small());
        ui.horizontal_wrapped(|ui| {
            if ui
                .small_button("JSON")
                .on_hover_text(
                    "Download this run's learning curve as JSON (with its settings and seed).",
                )
                .clicked()
            {
                actions.push(FileAction::ExportRunCurve(i, false));
            }
            if ui
                .small_button("CSV")
                .on_hover_text("Download this run's learning curve as CSV, one row per iteration.")
                .clicked()
            {
                actions.push(FileAction::ExportRunCurve(i, true));
            }
            if run.best.is_some() {
                if ui
                    .small_button("best policy")
                    .on_hover_text("Download the run's best policy as a policy JSON file.")
                    .clicked()
                {
                    actions.push(FileAction::ExportRunPolicy(i));
                }
                if ui
                    .small_button("walk it")
                    .on_hover_text("Puts this run's best policy on the walker (and its model).")
                    .clicked()
                {
                    actions.push(FileAction::UseRunPolicy(i));
                }
            }
            if ui
                .small_button("remove")
                .on_hover_text(
                    "Remove this run from the list and the plot (export it first to keep it).",
                )
                .clicked()
            {
                actions.push(FileAction::RemoveRun(i));
            }
        });
    }
    if runs.dropped > 0 {
        ui.label(
            RichText::new(format!(
                "{} older runs were dropped (at most {MAX_RUNS} are kept); export what you need.",
                runs.dropped
            ))
            .small(),
        );
    }
}
