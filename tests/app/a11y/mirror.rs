//! The screen-reader mirror natively: egui UIs in a kittest harness, their
//! AccessKit updates through `Mirror::update`, the operations replayed into
//! a model page, and that page read as a screen reader would (roles, names,
//! values, states, order); actions sent back through `Mirror::requests`
//! press buttons and move sliders; the real page in a lesson and in the lab.

use super::dom;

use super::probe::Probe;
use egui_kittest::Harness;
use limit_cycle_lab::app::a11y::{self, Attr, DomInput, DomOp, Mirror, Step, Tag};

#[derive(Default)]
struct Small {
    clicks: u32,
    checked: bool,
    slope: f64,
    speed: f64,
    /// Which variant of the UI is drawn (widgets come, go and move).
    variant: u32,
}

fn small_ui(ui: &mut egui::Ui, s: &mut Small) {
    let title = ui.heading("Stability");
    a11y::semantics::heading(&title, 2);
    ui.label("The walker returns to its cycle.");
    if ui.button("Go").clicked() {
        s.clicks += 1;
    }
    ui.checkbox(&mut s.checked, "RBF");
    ui.add(
        egui::Slider::new(&mut s.slope, -0.01..=0.02)
            .text("slope γ (rad)")
            .fixed_decimals(4),
    );
    ui.add(
        egui::Slider::new(&mut s.speed, 0.1..=4.0)
            .suffix("×")
            .text("speed")
            .fixed_decimals(1),
    );
    ui.add_enabled(false, egui::Button::new("Back"));
    ui.hyperlink_to("thesis", "https://example.org/thesis");
    let extra = |ui: &mut egui::Ui, i: u32| {
        let _ = ui.button(format!("extra {i}"));
    };
    match s.variant % 4 {
        0 => {}
        1 => extra(ui, 1),
        2 => {
            extra(ui, 2);
            extra(ui, 1);
        }
        _ => {
            ui.group(|ui| {
                extra(ui, 1);
                let l = ui.label("now a heading");
                a11y::semantics::heading(&l, 3);
            });
        }
    }
}

fn small(s: Small) -> Probe<'static, Small> {
    let h = Harness::builder()
        .with_size(egui::vec2(600.0, 600.0))
        .build_ui_state(small_ui, s);
    let mut p = Probe::new(h);
    p.steps(2);
    p
}

#[test]
fn roles_names_values_and_states_reach_the_page() {
    let p = small(Small {
        slope: 0.004,
        speed: 1.0,
        ..Small::default()
    });
    let d = &p.dom;
    let h = d.get("heading", "Stability");
    assert_eq!(d.els[&h].tag, Tag::Heading(2));
    let text = d.get("paragraph", "returns to its cycle");
    assert_eq!(d.name(text), "The walker returns to its cycle.");
    let go = d.get("button", "Go");
    assert_eq!(d.attr(go, Attr::Disabled), None);
    let back = d.get("button", "Back");
    assert_eq!(d.attr(back, Attr::Disabled), Some(""));
    let rbf = d.get("checkbox", "RBF");
    assert_eq!(d.attr(rbf, Attr::Checked), Some("false"));
    let slope = d.get("slider", "slope γ (rad)");
    assert_eq!(d.attr(slope, Attr::Min), Some("-0.01"));
    assert_eq!(d.attr(slope, Attr::Max), Some("0.02"));
    assert_eq!(d.attr(slope, Attr::Value), Some("0.004"));
    assert_eq!(d.attr(slope, Attr::ValueText), Some("0.0040 rad"));
    let speed = d.get("slider", "speed");
    assert_eq!(d.attr(speed, Attr::ValueText), Some("1.0×"));
    // egui's hyperlink gives AccessKit no URL: the link opens through egui.
    let link = d.get("link", "thesis");
    assert_eq!(d.attr(link, Attr::Href), Some("#"));
    // Every mirrored element sits over its widget.
    let style = d.attr(go, Attr::Style).expect("placed");
    assert!(
        style.starts_with("left:") && style.contains("width:"),
        "{style}"
    );
}

#[test]
fn reading_order_is_tree_order() {
    let p = small(Small::default());
    let d = &p.dom;
    let order = d.in_order();
    let at = |id| order.iter().position(|x| *x == id).expect("attached");
    let names = [
        d.get("heading", "Stability"),
        d.get("paragraph", "returns"),
        d.get("button", "Go"),
        d.get("checkbox", "RBF"),
        d.get("slider", "slope"),
        d.get("button", "Back"),
        d.get("link", "thesis"),
    ];
    let positions: Vec<usize> = names.iter().map(|n| at(*n)).collect();
    assert!(
        positions.windows(2).all(|w| w[0] < w[1]),
        "{positions:?}\n{}",
        d.outline()
    );
}

#[test]
fn an_unchanged_tree_gives_no_operation() {
    let mut p = small(Small::default());
    assert!(p.step().is_empty());
    assert!(p.step().is_empty());
    // Nothing was described again either.
    assert_eq!(p.mirror.described_last(), 0);
    assert!(p.mirror.len() > 10);
    p.harness.state_mut().checked = true;
    let ops = p.step();
    let rbf = p.dom.get("checkbox", "RBF");
    assert!(
        ops.iter().any(|o| matches!(o, DomOp::SetAttr { id, attr: Attr::Checked, value } if *id == rbf && value == "true")),
        "{ops:?}"
    );
    assert!(p.step().is_empty());
    assert_eq!(p.mirror.described_last(), 0);
}

/// After every frame, the page built from all operations so far equals a
/// page built by a fresh mirror from that frame's tree alone.
#[test]
fn operations_keep_the_page_equal_to_a_fresh_mirror() {
    let mut p = small(Small::default());
    for variant in [1, 2, 1, 3, 0, 3, 2, 0, 2] {
        p.harness.state_mut().variant = variant;
        p.harness.state_mut().checked ^= true;
        p.step();
        let mut fresh = Mirror::new();
        let mut page = dom::Dom::default();
        page.apply(&fresh.update(&p.update(), 1.0));
        assert_eq!(p.dom.attached(), page.attached(), "variant {variant}");
        assert_eq!(p.dom.top, page.top);
    }
    assert!(p.all_ops.iter().any(|o| matches!(o, DomOp::Remove { .. })));
    // "now a heading" came as a heading inside the group.
    p.harness.state_mut().variant = 3;
    p.step();
    let h = p.dom.get("heading", "now a heading");
    assert_eq!(p.dom.els[&h].tag, Tag::Heading(3));
}

#[test]
fn a_mirrored_click_presses_the_button_and_the_checkbox() {
    let mut p = small(Small::default());
    let go = p.dom.get("button", "Go");
    assert_eq!(p.act(DomInput::Click(go)).len(), 1);
    assert_eq!(p.harness.state().clicks, 1);
    let rbf = p.dom.get("checkbox", "RBF");
    p.act(DomInput::Click(rbf));
    assert!(p.harness.state().checked);
    assert_eq!(p.dom.attr(rbf, Attr::Checked), Some("true"));
    // A disabled button takes no click.
    let back = p.dom.get("button", "Back");
    assert!(p.act(DomInput::Click(back)).is_empty());
    // A mirrored click on the link has egui open its page.
    let link = p.dom.get("link", "thesis");
    for r in p.mirror.requests(&DomInput::Click(link)) {
        p.harness.event(egui::Event::AccessKitActionRequest(r));
    }
    p.step();
    let opened = (p.harness.output().platform_output.commands.iter()).any(
        |c| matches!(c, egui::OutputCommand::OpenUrl(u) if u.url == "https://example.org/thesis"),
    );
    assert!(opened, "{:?}", p.harness.output().platform_output.commands);
    // Focus moves egui's focus, and the mirror says so.
    p.act(DomInput::Focus(go));
    assert!(p.all_ops.contains(&DomOp::Focus { id: go }));
}

#[test]
fn step_keys_move_a_slider_by_egui_steps_and_shift_by_a_tenth() {
    let mut p = small(Small {
        slope: 0.004,
        speed: 1.0,
        ..Small::default()
    });
    let slope = p.dom.get("slider", "slope");
    let step = |p: &mut Probe<Small>, step, fine| {
        p.act(DomInput::Step {
            id: slope,
            step,
            fine,
        });
        p.harness.state().slope
    };
    let up = step(&mut p, Step::Up, false) - 0.004;
    assert!(up > 0.0, "{up}");
    let (_, described) = p.mirror.mirrored(slope).expect("mirrored");
    let fine = described.control.expect("a control").fine;
    let before = p.harness.state().slope;
    let fine_up = step(&mut p, Step::Up, true) - before;
    assert!(
        (fine_up - fine).abs() < 1e-9 && fine_up < up,
        "fine {fine_up} vs {up}"
    );
    // Not finer than the four decimals the slider shows.
    assert!(fine >= 1e-4 - 1e-12, "{fine}");
    assert_eq!(step(&mut p, Step::Least, false), -0.01);
    assert_eq!(step(&mut p, Step::Greatest, false), 0.02);
    assert!(step(&mut p, Step::PageDown, false) < 0.02 - 5.0 * up);
    let text = p.dom.attr(slope, Attr::ValueText).expect("said");
    assert!(text.ends_with(" rad"), "{text}");
    p.act(DomInput::SetNumber(slope, 0.0123));
    assert_eq!(p.harness.state().slope, 0.0123);
}
