//! The two overlays: the keys (`?`) and the teacher notes (what the model
//! leaves out, where it walks, and the page's URL options).

use egui::{RichText, Ui};

/// Every key of the page: (key, what it does). The first group moves
/// through and works the controls (egui's own keys); the rest are the
/// page's shortcuts while no control has the keyboard (`shell/keys.rs`).
pub const KEYS: [(&str, &str); 19] = [
    (
        "Tab  Shift+Tab",
        "next / previous control (lesson text, task, controls, plots)",
    ),
    (
        "Enter  Space",
        "press the focused button or tab, tick the focused box",
    ),
    ("←  →", "move the focused slider one small step"),
    (
        "Esc",
        "leave the focused control (the shortcuts below work again)",
    ),
    (
        "arrows  Enter",
        "basin map: move its cursor cell, start the walker there",
    ),
    ("space", "play / pause"),
    ("S", "one stride"),
    ("R", "walker back to x0"),
    ("P", "push the walker at its next step"),
    ("[  ]", "slope down / up by 0.0005 rad"),
    ("F", "fit the controller"),
    ("L", "learn / pause learning"),
    ("N  →", "next lesson"),
    ("B  ←", "previous lesson"),
    ("M", "switch between lessons and the lab"),
    ("T", "next plot tab"),
    ("D", "light or dark theme (also the ☀/☾ button, top right)"),
    ("?", "show or hide these keys"),
    ("Esc", "close this window"),
];

/// The keys overlay while `open`.
pub fn keys_ui(ctx: &egui::Context, open: &mut bool) {
    if !*open {
        return;
    }
    let modal = egui::Modal::new(egui::Id::unique("lcl_keys")).show(ctx, |ui| {
        ui.heading("Keys");
        egui::Grid::new("keys").striped(true).show(ui, |ui| {
            for (k, what) in KEYS {
                ui.label(RichText::new(k).monospace().strong());
                ui.label(what);
                ui.end_row();
            }
        });
        ui.add_space(6.0);
        close_ui(ui, open);
    });
    if modal.should_close() {
        *open = false;
    }
}

/// The teacher notes while `open`.
pub fn teacher_notes_ui(ctx: &egui::Context, open: &mut bool) {
    if !*open {
        return;
    }
    let modal = egui::Modal::new(egui::Id::unique("lcl_teacher_notes")).show(ctx, |ui| {
        ui.set_max_width(560.0);
        egui::ScrollArea::vertical()
            .max_height(480.0)
            .show(ui, notes_text_ui);
        close_ui(ui, open);
    });
    if modal.should_close() {
        *open = false;
    }
}

fn close_ui(ui: &mut Ui, open: &mut bool) {
    if ui.button("close").clicked() {
        *open = false;
    }
}

fn notes_text_ui(ui: &mut Ui) {
    ui.heading("Teacher notes");
    ui.label(RichText::new("The model").strong());
    for line in [
        "The Simplest Walking Model (Garcia et al. 1998; thesis Section 4.1, Appendix B): two \
         rigid massless legs of length L = 1 m, a point mass m_h = 1 kg at the hip and a point \
         mass m_f at each foot (0.001 kg here; the model's limit is m_f → 0), g = 10 m/s².",
        "Left out on purpose: knees, feet with size, friction and slipping, foot scuffing at \
         mid-stance (the swing foot passes through the ground), and any sideways motion.",
        "The heel strike is an instantaneous, fully inelastic impact: the new stance foot \
         sticks, the old one leaves the ground, and kinetic energy is lost (eq. B-18, e = 0).",
        "A fall is a step without a heel strike within 1.6 s, the stance leg reaching \
         horizontal, or the stance foot lifting off (the ground cannot pull).",
    ] {
        ui.label(line);
    }
    ui.label(RichText::new("Where it walks").strong());
    ui.label(
        "With m_f = 0.001 kg the passive walker has a stable period-one gait on every slope \
         from 0.0001 to 0.0149 rad (in steps of 0.0001 rad); between 0.0149 and 0.0150 rad an \
         eigenvalue of the stride map passes −1 and the gait doubles its period (Garcia et al. \
         report ≈ 0.015 for m_f → 0). From near the cycle, steeper slopes give period four and \
         eight, then irregular steps, and from 0.019 rad falls; from x0 the walker falls on any \
         slope steeper than 0.0080 rad. On flat ground (γ = 0) it runs down: its steps shrink \
         but it does not fall in 2000 steps, and walking on at a steady pace needs a controller. \
         Slopes are tiny: the walker view can draw them ×10.",
    );
    ui.label(RichText::new("Links for class").strong());
    for line in [
        "?lesson=2 opens lesson 3 (lessons are numbered from 0 in links and scripts).",
        "?mode=lab opens the full dashboard; any lab setting in a link opens the lab.",
        "Lab settings: case=reference|slope-modified|mass-modified, param=pf|unconstrained, \
         slope, foot_mass, variance, variance_end, seed, reward=listing|paper, r_step, \
         r_change, r_time, r_ankle, r_hip, batch, elite, iterations, horizon, trials, \
         autostart=learn, workers=0…8. A bad value is ignored with a notice.",
        "Progress (ticks and the answers to the lessons' questions) is kept in the browser \
         across reloads; \"reset all\" restarts the walker and the lesson but keeps them.",
    ] {
        ui.label(RichText::new(line).small());
    }
}
