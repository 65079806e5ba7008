//! The model section of the controls (slope and foot-mass sliders, the thesis
//! presets, Section 4.1) and the "reset all" button at the panel's end.

use egui::{RichText, Slider, Ui};

use super::controls::{Action, FOOT_MASS_RANGE, SLOPE_RANGE};
use super::help;
use crate::model::{Case, SwmParams};

/// Slope and foot-mass sliders and the preset buttons.
pub fn model_ui(ui: &mut Ui, params: SwmParams, actions: &mut Vec<Action>) {
    ui.label(RichText::new("Model").strong());
    let (mut slope, mut mass) = (params.slope, params.foot_mass);
    let s = ui
        .add(
            Slider::new(&mut slope, SLOPE_RANGE)
                .text("slope γ (rad)")
                .max_decimals(4),
        )
        .on_hover_text(help::SLOPE);
    let m = ui
        .add(
            Slider::new(&mut mass, FOOT_MASS_RANGE)
                .logarithmic(true)
                .text("foot mass m_f (kg)")
                .max_decimals(5),
        )
        .on_hover_text(help::FOOT_MASS);
    if s.changed() || m.changed() {
        let slope = slope.clamp(*SLOPE_RANGE.start(), *SLOPE_RANGE.end());
        let mass = mass.clamp(*FOOT_MASS_RANGE.start(), *FOOT_MASS_RANGE.end());
        actions.push(Action::SetParams(SwmParams::with_slope_and_foot_mass(
            slope, mass,
        )));
    }
    ui.horizontal_wrapped(|ui| {
        for case in Case::THESIS {
            if ui
                .button(case.as_str())
                .on_hover_text(help::PRESETS)
                .clicked()
            {
                actions.push(Action::Preset(case));
            }
        }
    });
}

/// "reset all", with a confirmation (it drops the policy and the kept runs).
pub fn reset_all_ui(ui: &mut Ui, actions: &mut Vec<Action>) {
    let id = egui::Id::unique("lcl_confirm_reset_all");
    let mut confirm = ui.data(|d| d.get_temp::<bool>(id)).unwrap_or(false);
    ui.separator();
    if confirm {
        ui.label(RichText::new(help::RESET_ALL_CONFIRM).small());
        ui.horizontal(|ui| {
            if ui.button("yes, reset all").clicked() {
                actions.push(Action::ResetAll);
                confirm = false;
            }
            if ui.button("cancel").clicked() {
                confirm = false;
            }
        });
    } else if ui
        .button("reset all")
        .on_hover_text(help::RESET_ALL)
        .clicked()
    {
        confirm = true;
    }
    ui.data_mut(|d| d.insert_temp(id, confirm));
}
