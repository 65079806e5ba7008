//! The "gait analysis" section (thesis Section 5.3; Garcia et al. 1998): the
//! passive stride map's fixed point, its eigenvalues on the unit circle, the
//! max velocity disturbance, and the bifurcation diagram over the slope.

use egui::Ui;
use egui_plot::{Line, PlotPoints, Points};

use crate::app::jobs::{Bifurcation, GaitAnalysis, GaitJob};
use crate::app::palette::eigenvalues as ink;
use crate::app::record::UiOut;
use crate::app::state::Action;
use crate::app::views::bifurcation_plot_ui;
use crate::app::views::plots::{KeyEntry, key_row_ui, small_plot};
use crate::app::views::theme::color;

/// Height of the bifurcation diagram, px.
const BIFURCATION_HEIGHT: f32 = 260.0;

/// The "gait analysis" section for the passive walker; requests go to `out`.
pub fn gait_section_ui(ui: &mut Ui, gait: &GaitJob, slope: f64, out: &mut UiOut) {
    let shown = egui::CollapsingHeader::new("gait analysis").show(ui, |ui| {
        if ui
            .button("analyse passive gait")
            .on_hover_text(
                "The fixed point of the stride map is the limit cycle; it is stable when every \
                 eigenvalue of the map's Jacobian lies inside the unit circle (thesis Section 5.3).",
            )
            .clicked()
        {
            out.send(Action::AnalyseGait);
        }
        if let Some(a) = &gait.analysis {
            analysis_ui(ui, a);
        }
        let running = gait.bifurcation.as_ref().is_some_and(Bifurcation::is_running);
        if ui
            .add_enabled(!running, egui::Button::new("bifurcation diagram"))
            .on_hover_text(
                "Heel-strike θ after transients against the slope γ: one branch is a period-one \
                 gait, two branches show Garcia's period doubling near γ ≈ 0.015.",
            )
            .clicked()
        {
            out.send(Action::StartBifurcation);
        }
        if let Some(b) = &gait.bifurcation {
            bifurcation_ui(ui, b, slope);
        }
    });
    out.rec.section("gait", &shown);
    shown.header_response.on_hover_text(
        "Fixed point, eigenvalues and robustness of the passive gait, and a bifurcation diagram.",
    );
}

fn analysis_ui(ui: &mut Ui, a: &GaitAnalysis) {
    match &a.result {
        Err(e) => {
            ui.colored_label(ui.visuals().error_fg_color, e);
        }
        Ok((fp, rob)) => {
            let s = fp.state;
            ui.label(format!(
                "γ = {:.4}, m_f = {:.4}: x* = ({:.4}, {:.4}, {:.4}, {:.4})",
                a.params.slope, a.params.foot_mass, s.theta, s.phi, s.theta_dot, s.phi_dot
            ));
            ui.label(format!(
                "step {:.4} s, |λ|max = {:.4} ({}), max velocity disturbance {}",
                fp.step_time,
                fp.spectral_radius,
                if fp.stable() { "stable" } else { "unstable" },
                rob.map_or("–".into(), |r| format!("{r:+.2}"))
            ));
            let circle: Vec<[f64; 2]> = (0..=64)
                .map(|i| {
                    let a = std::f64::consts::TAU * i as f64 / 64.0;
                    [a.cos(), a.sin()]
                })
                .collect();
            let eig: Vec<[f64; 2]> = fp.eigenvalues.iter().map(|z| [z.re, z.im]).collect();
            key_row_ui(
                ui,
                |_| {},
                &[
                    KeyEntry::of(ui, &ink::EIGENVALUES, "eigenvalues (Re, Im)"),
                    KeyEntry::of(ui, &ink::UNIT_CIRCLE, "unit circle: stable inside"),
                ],
            );
            let (dots, unit) = (color(ui, &ink::EIGENVALUES), color(ui, &ink::UNIT_CIRCLE));
            small_plot("eigenvalues", 140.0)
                .data_aspect(1.0)
                .show(ui, move |plot| {
                    plot.line(Line::new("unit circle", PlotPoints::from(circle)).color(unit));
                    plot.points(
                        Points::new("eigenvalues", PlotPoints::from(eig))
                            .radius(4.0)
                            .color(dots),
                    );
                });
        }
    }
}

fn bifurcation_ui(ui: &mut Ui, b: &Bifurcation, slope: f64) {
    let height = BIFURCATION_HEIGHT;
    ui.scope(|ui| {
        ui.set_max_width((ui.available_width() - 12.0).max(100.0));
        bifurcation_plot_ui(ui, Some(b), slope, height);
    });
}
