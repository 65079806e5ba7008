//! The mirror's parts on their own: a slider's spoken value and unit, its
//! fine step, the inserts that reorder children (proptest against the
//! list they must give), the live region's text, and random (also
//! malformed) trees: no panic, and the page the operations build equals a
//! fresh mirror's.

use super::dom;

use egui::accesskit::{Action, Node, NodeId, Rect, Role, TreeId, TreeInfo, TreeUpdate};
use limit_cycle_lab::app::a11y::{
    Attr, DomOp, LiveRegion, MAX_CHARS, Mirror, fine_step, reorder, short_number, shown_resolution,
    unit_of, value_text,
};
use proptest::prelude::*;

#[test]
fn units_come_from_the_label_or_the_number_field() {
    assert_eq!(unit_of("slope γ (rad)"), Some("rad"));
    assert_eq!(unit_of("foot mass m_f (kg) "), Some("kg"));
    assert_eq!(unit_of("speed (×)"), Some("×"));
    assert_eq!(unit_of("σ²"), None);
    assert_eq!(unit_of("a (very long explanation in brackets)"), None);
    assert_eq!(
        value_text(Some("0.0040"), 0.004, Some("slope γ (rad)")),
        "0.0040 rad"
    );
    assert_eq!(value_text(Some("1.0×"), 1.0, Some("speed (×)")), "1.0×");
    assert_eq!(
        value_text(Some("1.0×"), 1.0, Some("playback speed (× real time)")),
        "1.0×"
    );
    assert_eq!(value_text(None, 0.004, Some("γ_v (rad)")), "0.004 rad");
    assert_eq!(value_text(Some(" "), 1e-8, None), "1e-8");
}

#[test]
fn numbers_are_short() {
    assert_eq!(short_number(0.004), "0.004");
    assert_eq!(short_number(1.25), "1.25");
    assert_eq!(short_number(-0.05), "-0.05");
    assert_eq!(short_number(12345.0), "12345");
    assert_eq!(short_number(1e-8), "1e-8");
    assert_eq!(short_number(2.5e7), "2.5e7");
    assert_eq!(short_number(0.0), "0");
    assert_eq!(short_number(1.0 / 3.0), "0.3333");
}

#[test]
fn the_fine_step_is_a_tenth_but_not_below_the_shown_decimals() {
    assert_eq!(shown_resolution("0.0040"), Some(1e-4));
    assert_eq!(shown_resolution("1.0×"), Some(0.1));
    assert_eq!(shown_resolution("-0.050"), Some(1e-3));
    assert_eq!(shown_resolution("12"), Some(1.0));
    assert_eq!(shown_resolution("1.0e-8"), None);
    assert_eq!(shown_resolution("–"), None);
    assert_eq!(fine_step(0.0003, Some(1e-4)), 1e-4);
    assert!((fine_step(0.042, Some(0.1)) - 0.1).abs() < 1e-15);
    assert!((fine_step(0.042, None) - 0.0042).abs() < 1e-15);
    assert!((fine_step(0.05, Some(1e-4)) - 0.005).abs() < 1e-15);
}

#[test]
fn a_repeated_announcement_changes_the_text_so_it_is_said_again() {
    let mut live = LiveRegion::default();
    assert_eq!(live.text_for(&[]), None);
    assert_eq!(live.text_for(&[" ".into()]), None);
    let fell = "The walker fell: its hip hit the ground.".to_owned();
    let first = live
        .text_for(std::slice::from_ref(&fell))
        .map(str::to_owned);
    let second = live
        .text_for(std::slice::from_ref(&fell))
        .map(str::to_owned);
    let third = live
        .text_for(std::slice::from_ref(&fell))
        .map(str::to_owned);
    assert_eq!(first.as_deref(), Some(fell.as_str()));
    assert_ne!(first, second);
    assert_ne!(second, third);
    assert_eq!(second.as_deref().map(str::trim_end), Some(fell.as_str()));
    let two = live.text_for(&["Task done.".into(), "Return 12.3.".into()]);
    assert_eq!(two, Some("Task done. Return 12.3."));
    let long = live.text_for(&["x".repeat(5000)]).expect("text");
    assert_eq!(long.chars().count(), MAX_CHARS);
}

/// The list `ops` turn `old` into (the page's insert semantics).
fn replay(old: &[NodeId], new: &[NodeId], ops: &[DomOp]) -> Vec<NodeId> {
    let mut page: Vec<NodeId> = old.iter().filter(|c| new.contains(c)).copied().collect();
    for op in ops {
        let DomOp::Insert { id, before, .. } = op else {
            panic!("only inserts: {op:?}");
        };
        page.retain(|c| c != id);
        let at = before.and_then(|b| page.iter().position(|c| *c == b));
        page.insert(at.unwrap_or(page.len()), *id);
    }
    page
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn reorder_gives_the_new_order(
        old in prop::collection::vec(0u64..12, 0..10),
        new in prop::collection::vec(0u64..12, 0..10),
    ) {
        let dedup = |v: Vec<u64>| {
            let mut seen = Vec::new();
            for x in v { if !seen.contains(&NodeId(x)) { seen.push(NodeId(x)); } }
            seen
        };
        let (old, new) = (dedup(old), dedup(new));
        let mut ops = Vec::new();
        reorder(Some(NodeId(99)), &old, &new, &mut ops);
        prop_assert_eq!(replay(&old, &new, &ops), new.clone());
        prop_assert!(ops.len() <= new.len());
        if old == new { prop_assert!(ops.is_empty()); }
    }
}

/// A slider and the number field after it (whose text the slider says when
/// they agree), both settable and focusable.
fn slider_and_field(slider: Option<f64>, field: f64) -> TreeUpdate {
    let parts = [
        (1, Role::Slider, slider),
        (2, Role::SpinButton, Some(field)),
    ];
    let parts: Vec<_> = (parts.into_iter())
        .filter_map(|(id, role, value)| Some((id, role, value?)))
        .collect();
    let mut root = Node::new(Role::Window);
    root.set_children(parts.iter().map(|p| NodeId(p.0)).collect::<Vec<_>>());
    let mut nodes = vec![(NodeId(0), root)];
    for (id, role, value) in parts {
        let mut n = Node::new(role);
        n.set_numeric_value(value);
        if role == Role::SpinButton {
            n.set_value(format!("{value:.1} kg"));
        }
        n.add_action(Action::SetValue);
        n.add_action(Action::Focus);
        nodes.push((NodeId(id), n));
    }
    TreeUpdate {
        nodes,
        tree: Some(TreeInfo::new(NodeId(0))),
        tree_id: TreeId::ROOT,
        focus: NodeId(0),
    }
}

/// A slider's number field is a Tab stop only while it shows another value
/// than the slider, and the slider says the field's text only then,
/// whichever of the two changed last.
#[test]
fn a_number_field_is_a_tab_stop_only_apart_from_its_slider() {
    let mut mirror = Mirror::new();
    let mut page = dom::Dom::default();
    let frames = [
        (1.0, 2.0),
        (2.0, 2.0),
        (3.0, 2.0),
        (3.0, 3.0),
        (3.0, 1.0),
        (1.0, 1.0),
    ];
    // The last frame drops the slider: the field is a Tab stop of its own.
    let frames = (frames.map(|(s, f)| (Some(s), f)).into_iter()).chain([(None, 1.0)]);
    for (slider, field) in frames {
        let update = slider_and_field(slider, field);
        page.apply(&mirror.update(&update, 1.0));
        let mut fresh = Mirror::new();
        let mut fresh_page = dom::Dom::default();
        fresh_page.apply(&fresh.update(&update, 1.0));
        let at = format!("slider {slider:?}, field {field}");
        assert_eq!(page.attached(), fresh_page.attached(), "{at}");
        let want = if slider == Some(field) { "-1" } else { "0" };
        assert_eq!(page.attr(NodeId(2), Attr::TabIndex), Some(want), "{at}");
    }
}

const ROLES: [Role; 9] = [
    Role::GenericContainer,
    Role::Label,
    Role::Button,
    Role::CheckBox,
    Role::Slider,
    Role::SpinButton,
    Role::TextRun,
    Role::Heading,
    Role::Window,
];

/// A tree of random nodes, children that may name missing nodes, repeat a
/// node or close a cycle.
fn random_tree(spec: &[(usize, Vec<u64>, bool, u8)], root: u64) -> TreeUpdate {
    let nodes = (spec.iter().enumerate())
        .map(|(i, (role, children, bounded, label))| {
            let mut n = Node::new(ROLES[role % ROLES.len()]);
            n.set_children(children.iter().map(|c| NodeId(*c)).collect::<Vec<_>>());
            if *bounded {
                let x = f64::from(*label);
                n.set_bounds(Rect {
                    x0: x,
                    y0: x / 2.0,
                    x1: x + 30.0,
                    y1: x + 9.0,
                });
            }
            match label % 3 {
                0 => n.set_label(format!("n{label}")),
                1 => n.set_value(format!("{label}.0 (kg)")),
                _ => n.set_numeric_value(f64::from(*label)),
            }
            (NodeId(i as u64), n)
        })
        .collect();
    TreeUpdate {
        nodes,
        tree: Some(TreeInfo::new(NodeId(root))),
        tree_id: TreeId::ROOT,
        focus: NodeId(root),
    }
}

fn node_spec() -> impl Strategy<Value = (usize, Vec<u64>, bool, u8)> {
    (
        0usize..9,
        prop::collection::vec(0u64..14, 0..4),
        any::<bool>(),
        any::<u8>(),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn random_trees_never_panic_and_replay_to_a_fresh_mirror(
        frames in prop::collection::vec((prop::collection::vec(node_spec(), 0..12), 0u64..3), 1..6),
        scale in prop_oneof![Just(1.0f64), Just(1.5f64)],
    ) {
        let mut mirror = Mirror::new();
        let mut page = dom::Dom::default();
        for (spec, root) in &frames {
            let update = random_tree(spec, *root);
            page.apply(&mirror.update(&update, scale));
            let mut fresh = Mirror::new();
            let mut fresh_page = dom::Dom::default();
            fresh_page.apply(&fresh.update(&update, scale));
            prop_assert_eq!(page.attached(), fresh_page.attached());
            prop_assert_eq!(&page.top, &fresh_page.top);
            prop_assert!(mirror.update(&update, scale).is_empty());
        }
    }
}
