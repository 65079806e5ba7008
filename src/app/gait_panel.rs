//! Gait analysis on demand (thesis Section 5.3; Garcia et al. 1998): the passive
//! stride map's fixed point, its eigenvalues on the unit circle, the max velocity
//! disturbance, and a bifurcation diagram over the slope computed in slices.

use egui::{RichText, Ui};
use egui_plot::{AxisHints, Line, PlotPoints, Points};

use super::plots::{BLUE, KeyEntry, Mark, RED, key_row_ui, small_plot, tick_label};
use crate::gait::{FixedPoint, GaitTracker, robustness};
use crate::model::{State, Swm, SwmParams};
use crate::sim::{Passive, StepOptions, walk};

/// Slopes of the bifurcation diagram, rad.
const SLOPE_RANGE: (f64, f64, f64) = (0.001, 0.0195, 0.00025);
/// Strides walked before heel strikes are recorded, and strides recorded.
const TRANSIENT: usize = 100;
const RECORDED: usize = 16;
/// Slopes per frame.
const SLOPES_PER_FRAME: usize = 2;
/// Height of the bifurcation diagram, px.
const BIFURCATION_HEIGHT: f32 = 260.0;

/// The fixed point and robustness at one model.
struct Analysis {
    params: SwmParams,
    result: Result<(FixedPoint, Option<f64>), String>,
}

/// The bifurcation diagram in progress.
struct Bifurcation {
    tracker: Result<GaitTracker, String>,
    next: usize,
    points: Vec<[f64; 2]>,
}

/// The section's state.
#[derive(Default)]
pub struct GaitPanel {
    analysis: Option<Analysis>,
    bifurcation: Option<Bifurcation>,
}

impl GaitPanel {
    /// Work for this frame (bifurcation slices); true while running.
    pub fn work(&mut self) -> bool {
        let Some(b) = self.bifurcation.as_mut() else {
            return false;
        };
        let Ok(tracker) = b.tracker.as_mut() else {
            return false;
        };
        let n = slope_count();
        let options = StepOptions::default();
        for _ in 0..SLOPES_PER_FRAME {
            if b.next >= n {
                return false;
            }
            let slope = SLOPE_RANGE.0 + b.next as f64 * SLOPE_RANGE.2;
            b.next += 1;
            let Ok(fp) = tracker.solve(slope) else {
                continue;
            };
            let Ok(model) = Swm::new(SwmParams {
                slope,
                ..*tracker.params()
            }) else {
                continue;
            };
            let start = State {
                theta_dot: fp.state.theta_dot * (1.0 - 1e-3),
                ..fp.state
            };
            if let Ok(w) = walk(&model, &Passive, start, TRANSIENT + RECORDED, 0.0, &options) {
                let tail = w.steps.len().saturating_sub(RECORDED);
                b.points
                    .extend(w.steps[tail..].iter().map(|s| [slope, s.next.theta]));
            }
        }
        b.next < n
    }
}

fn slope_count() -> usize {
    ((SLOPE_RANGE.1 - SLOPE_RANGE.0) / SLOPE_RANGE.2).floor() as usize + 1
}

fn analyse(params: SwmParams) -> Analysis {
    let options = StepOptions::default();
    let result = GaitTracker::new(params, options)
        .and_then(|mut t| t.solve(params.slope))
        .map_err(|e| e.to_string())
        .map(|fp| {
            let rob = Swm::new(params)
                .ok()
                .and_then(|m| robustness(&m, &Passive, State::THESIS_X0, 10, &options).ok())
                .map(|r| r.negative);
            (fp, rob)
        });
    Analysis { params, result }
}

/// The "gait analysis" section for the passive walker on `params`.
pub fn gait_panel_ui(ui: &mut Ui, panel: &mut GaitPanel, params: SwmParams) {
    let shown = egui::CollapsingHeader::new("gait analysis")
        .show(ui, |ui| {
            if ui
                .button("analyse passive gait")
                .on_hover_text(
                    "The fixed point of the stride map is the limit cycle; it is stable when every \
                     eigenvalue of the map's Jacobian lies inside the unit circle (thesis Section 5.3).",
                )
                .clicked()
            {
                panel.analysis = Some(analyse(params));
            }
            if let Some(a) = &panel.analysis {
                analysis_ui(ui, a);
            }
            let running = panel.bifurcation.as_ref().is_some_and(|b| b.next < slope_count());
            if ui
                .add_enabled(!running, egui::Button::new("bifurcation diagram"))
                .on_hover_text(
                    "Heel-strike θ after transients against the slope γ: one branch is a period-one \
                     gait, two branches show Garcia's period doubling near γ ≈ 0.015.",
                )
                .clicked()
            {
                let p = SwmParams { slope: 0.004, ..params };
                panel.bifurcation = Some(Bifurcation {
                    tracker: GaitTracker::new(p, StepOptions::default()).map_err(|e| e.to_string()),
                    next: 0,
                    points: Vec::new(),
                });
            }
            if let Some(b) = &panel.bifurcation {
                bifurcation_ui(ui, b);
            }
        });
    super::status::record_section("gait", &shown);
    shown.header_response.on_hover_text(
        "Fixed point, eigenvalues and robustness of the passive gait, and a bifurcation diagram.",
    );
}

fn analysis_ui(ui: &mut Ui, a: &Analysis) {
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
            "Each dot is θ at one of the last {RECORDED} heel strikes after {TRANSIENT} strides: \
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
