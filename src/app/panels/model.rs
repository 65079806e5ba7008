//! The model section of the controls: slope and foot-mass sliders and the
//! thesis presets (Section 4.1, 5.2).

use egui::{RichText, Slider, Ui};

use super::help;
use crate::app::record::UiOut;
use crate::app::state::Action;
use crate::app::state::settings::{FOOT_MASS_RANGE, SLOPE_RANGE};
use crate::model::{Case, SwmParams};

/// Slope and foot-mass sliders and the preset buttons.
pub fn model_ui(ui: &mut Ui, params: SwmParams, out: &mut UiOut) {
    ui.label(RichText::new("Model").strong());
    let (mut slope, mut mass) = (params.slope, params.foot_mass);
    let s = ui
        .add(
            Slider::new(&mut slope, SLOPE_RANGE)
                .text("slope γ (rad)")
                .fixed_decimals(4),
        )
        .on_hover_text(help::SLOPE);
    let m = ui
        .add(
            Slider::new(&mut mass, FOOT_MASS_RANGE)
                .logarithmic(true)
                .text("foot mass m_f (kg)")
                .fixed_decimals(5),
        )
        .on_hover_text(help::FOOT_MASS);
    if s.changed() || m.changed() {
        let slope = slope.clamp(*SLOPE_RANGE.start(), *SLOPE_RANGE.end());
        let mass = mass.clamp(*FOOT_MASS_RANGE.start(), *FOOT_MASS_RANGE.end());
        out.send(Action::SetModel {
            slope: Some(slope),
            foot_mass: Some(mass),
        });
    }
    ui.horizontal_wrapped(|ui| {
        for case in Case::THESIS {
            if ui
                .button(case.as_str())
                .on_hover_text(help::PRESETS)
                .clicked()
            {
                out.send(Action::Preset(case));
            }
        }
    });
}
