//! The "gait analysis" section (thesis Section 5.3; Garcia et al. 1998): the
//! passive stride map's fixed point, its eigenvalues on the unit circle, the
//! max velocity disturbance, and the bifurcation diagram over the slope.

use egui::{RichText, Ui};
use egui_plot::{AxisHints, Line, PlotPoints, Points};

use crate::app::jobs::{
    BIFURCATION_RECORDED, BIFURCATION_TRANSIENT, Bifurcation, GaitAnalysis, GaitJob, slope_count,
};
use crate::app::state::Action;
use crate::app::views::plots::{BLUE, KeyEntry, Mark, RED, key_row_ui, small_plot, tick_label};
use crate::app::web::status::record_section;

/// Height of the bifurcation diagram, px.
const BIFURCATION_HEIGHT: f32 = 260.0;

/// The "gait analysis" section for the passive walker; requests go to `actions`.
pub fn gait_section_ui(ui: &mut Ui, gait: &GaitJob, actions: &mut Vec<Action>) {
    let shown = egui::CollapsingHeader::new("gait analysis").show(ui, |ui| {
        if ui
            .button("analyse passive gait")
            .on_hover_text(
                "The fixed point of the stride map is the limit cycle; it is stable when every \
                 eigenvalue of the map's Jacobian lies inside the unit circle (thesis Section 5.3).",
            )
            .clicked()
        {
            actions.push(Action::AnalyseGait);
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
            actions.push(Action::StartBifurcation);
        }
        if let Some(b) = &gait.bifurcation {
            bifurcation_ui(ui, b);
        }
    });
    record_section("gait", &shown);
    shown.header_response.on_hover_text(
        "Fixed point, eigenvalues and robustness of the passive gait, and a bifurcation diagram.",
    );
}

fn analysis_ui(ui: &mut Ui, a: &GaitAnalysis) {
    match &a.result {
        Err(e) => {
            ui.colored_label(egui::Color32::from_rgb(240, 120, 100), e);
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
                    KeyEntry::new(Mark::Dot, BLUE, "eigenvalues (Re, Im)"),
                    KeyEntry::new(Mark::Line, RED, "unit circle: stable inside"),
                ],
            );
            small_plot("eigenvalues", 140.0)
                .data_aspect(1.0)
                .show(ui, move |plot| {
                    plot.line(Line::new("unit circle", PlotPoints::from(circle)).color(RED));
                    plot.points(
                        Points::new("eigenvalues", PlotPoints::from(eig))
                            .radius(4.0)
                            .color(BLUE),
                    );
                });
        }
    }
}

fn bifurcation_ui(ui: &mut Ui, b: &Bifurcation) {
    if let Err(e) = &b.tracker {
        ui.colored_label(egui::Color32::from_rgb(240, 120, 100), e);
        return;
    }
    let n = slope_count();
    if b.next < n {
        ui.add(
            egui::ProgressBar::new(b.next as f32 / n as f32).text(format!("slope {}/{n}", b.next)),
        );
    }
    ui.label(
        RichText::new(format!(
            "Each dot is θ at one of the last {BIFURCATION_RECORDED} heel strikes after {BIFURCATION_TRANSIENT} strides: \
             one row of dots is a period-one gait, two rows a period-two gait."
        ))
        .small(),
    );
    ui.label(
        RichText::new(
            "Drag to pan, Ctrl+scroll or right-drag a box to zoom, double-click to reset.",
        )
        .small(),
    );
    let pts = b.points.clone();
    // Both axes auto-fit; the whole slope range stays in view until zoomed.
    // Narrower than the panel: the right tick label and the scroll bar fit.
    small_plot("bifurcation", BIFURCATION_HEIGHT)
        .width((ui.available_width() - 12.0).max(100.0))
        .allow_drag(true)
        .allow_zoom(true)
        .allow_boxed_zoom(true)
        .include_x(0.0)
        .include_x(0.02)
        // Closer tick labels than egui_plot's 60 px, so a zoomed axis keeps them.
        .custom_x_axes(vec![
            AxisHints::new_x()
                .label("slope γ (rad)")
                .formatter(tick_label)
                .label_spacing(40.0..=55.0),
        ])
        .y_axis_label("θ at heel strike (rad)")
        .show(ui, move |plot| {
            plot.points(
                Points::new("θ at heel strike", PlotPoints::from(pts))
                    .radius(1.0)
                    .color(RED),
            );
        });
}
