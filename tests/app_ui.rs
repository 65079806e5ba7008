//! The page's UI natively (egui_kittest): widgets found by role and accessible name.
#![cfg(all(feature = "app", not(target_arch = "wasm32")))]

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use limit_cycle_lab::app::lab::Lab;
use limit_cycle_lab::app::shell::Shell;
use limit_cycle_lab::app::startup;
use limit_cycle_lab::app::state::Resources;

fn clock() -> f64 {
    0.0
}

fn shell(query: &str) -> Shell {
    let (res, error) = Resources::new(clock);
    let mut lab = Lab::new(res, error);
    startup::start(&mut lab, None, query);
    Shell::new(lab)
}

fn harness(query: &str, w: f32, h: f32) -> Harness<'static, Shell> {
    Harness::builder()
        .with_size(egui::vec2(w, h))
        // The page draws what egui's fonts lack (⟲, ∇, ▶ …) with the browser's fonts.
        .allow_missing_glyphs()
        .build_ui_state(
            |ui, shell: &mut Shell| {
                let _ = shell.frame_ui(ui, Vec::new());
            },
            shell(query),
        )
}

#[test]
fn the_lab_fits_through_the_fit_button() {
    let mut h = harness("?mode=lab", 1280.0, 720.0);
    h.run_steps(2);
    h.get_by_label("Fit").click();
    h.run_steps(2);
    assert!(
        h.state().lab().state.policy.fit.is_some()
            || h.state().lab().state.walker.policy().is_some()
    );
}
