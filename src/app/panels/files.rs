//! The "export and import" section: the walker's policy and the learning
//! curve (JSON, CSV) as downloads, files read back through the file dialog,
//! and the earlier runs.

use egui::{RichText, Ui};

use crate::app::lab::Lab;
use crate::app::record::UiOut;
use crate::app::state::{Action, FilePurpose, MAX_RUNS, Runs};

/// The section; the requests go to `out`.
pub fn files_section_ui(ui: &mut Ui, lab: &Lab, out: &mut UiOut) {
    let has_policy = lab.state.walker.policy().is_some();
    let has_curve = lab.state.learning.job.is_some();
    let shown = egui::CollapsingHeader::new("export and import").show(ui, |ui| {
        ui.horizontal_wrapped(|ui| {
            let policy = ui
                .add_enabled(has_policy, egui::Button::new("export policy"))
                .on_disabled_hover_text("The walker is passive: fit or import a policy first.")
                .on_hover_text(
                    "Saves the walker's policy as JSON: RBF centres, weights, model, and where it \
                     came from (case, fit, seed, PoWER settings, tolerance, crate version).",
                );
            out.rec.rect("export_policy_button", policy.rect);
            if policy.clicked() {
                out.send(Action::ExportPolicy);
            }
            let import = ui.button("import policy").on_hover_text(
                "Loads a policy JSON file (from this app or `lcl fit --out`); its model's slope \
                 and foot mass are applied.",
            );
            out.rec.rect("import_policy_button", import.rect);
            if import.clicked() {
                out.send(Action::Import(FilePurpose::Policy));
            }
        });
        ui.horizontal_wrapped(|ui| {
            for (label, csv, name) in [
                ("export curve JSON", false, "export_curve_json_button"),
                ("export curve CSV", true, "export_curve_csv_button"),
            ] {
                let button = ui
                    .add_enabled(has_curve, egui::Button::new(label))
                    .on_disabled_hover_text("No learning run yet: press learn first.")
                    .on_hover_text(
                        "Saves the learning curve of every trial (noise-free, batch mean, best), \
                         their mean ± std, and the run's settings and seeds.",
                    );
                out.rec.rect(name, button.rect);
                if button.clicked() {
                    out.send(Action::ExportCurve { csv });
                }
            }
            if ui
                .button("import curve")
                .on_hover_text(
                    "Loads a learning-curve JSON file and overlays it on the learning plot.",
                )
                .clicked()
            {
                out.send(Action::Import(FilePurpose::Curve));
            }
        });
        if let Some(note) = &lab.state.notes.file_note {
            ui.label(RichText::new(note).small());
        }
        runs_ui(ui, &lab.state.learning.runs, out);
    });
    out.rec.section("files", &shown);
}

fn runs_ui(ui: &mut Ui, runs: &Runs, out: &mut UiOut) {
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
                out.send(Action::ExportRunCurve { run: i, csv: false });
            }
            if ui
                .small_button("CSV")
                .on_hover_text("Download this run's learning curve as CSV, one row per iteration.")
                .clicked()
            {
                out.send(Action::ExportRunCurve { run: i, csv: true });
            }
            if run.best.is_some() {
                if ui
                    .small_button("best policy")
                    .on_hover_text("Download the run's best policy as a policy JSON file.")
                    .clicked()
                {
                    out.send(Action::ExportRunPolicy(i));
                }
                if ui
                    .small_button("walk it")
                    .on_hover_text("Puts this run's best policy on the walker (and its model).")
                    .clicked()
                {
                    out.send(Action::UseRunPolicy(i));
                }
            }
            if ui
                .small_button("remove")
                .on_hover_text(
                    "Remove this run from the list and the plot (export it first to keep it).",
                )
                .clicked()
            {
                out.send(Action::RemoveRun(i));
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
