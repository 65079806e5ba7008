//! One AccessKit node as an [`Element`]: its tag and role, its name (text
//! content for what HTML names by its text, `aria-label` or
//! `aria-labelledby` otherwise), description, states, value, and where it
//! sits over the canvas.

use egui::accesskit::{Action, Node, NodeId, Role, Toggled};

use super::element::{Attr, Element, Tag, dom_id};
use super::roles::{Kind, html_of, needs_name};
use super::value_text::{fine_step, shown_resolution, value_text};

/// Where a node is in the tree, for [`describe`].
pub struct Place<'a> {
    /// The nodes of the tree by id.
    pub lookup: &'a dyn Fn(NodeId) -> Option<&'a Node>,
    /// The node's siblings (its parent's children), in order.
    pub siblings: &'a [NodeId],
    /// The node's index among them.
    pub position: usize,
    /// The top-left corner its parent's element sits at, CSS px.
    pub parent_origin: [f64; 2],
    /// CSS px per egui point.
    pub scale: f64,
    /// The tree's root (the page).
    pub is_root: bool,
}

/// What a slider or number field takes from the keyboard.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Control {
    /// The value now.
    pub value: f64,
    /// The least value.
    pub min: f64,
    /// The greatest value.
    pub max: f64,
    /// The step of Shift with an arrow key.
    pub fine: f64,
}

/// A node described.
#[derive(Clone, Debug, PartialEq)]
pub struct Described {
    /// Its element.
    pub element: Element,
    /// What its element carries.
    pub kind: Kind,
    /// The top-left corner of its element, CSS px (its children's offsets start here).
    pub origin: [f64; 2],
    /// What the keyboard can set, for sliders and number fields.
    pub control: Option<Control>,
    /// Other nodes its element reads (a slider's number field and label, a
    /// number field's slider).
    pub reads: [Option<NodeId>; 2],
}

/// The element of `node` at `place`.
pub fn describe(node: &Node, place: &Place<'_>) -> Described {
    let (tag, role, kind) = html_of(node.role(), node.level(), place.is_root);
    let mut element = Element::new(tag);
    let name = node.label().filter(|l| !l.trim().is_empty());
    let labelled_by = labelled_by(node, place);
    name_element(
        &mut element,
        kind,
        name.or(text_value(node, kind)),
        &labelled_by,
    );
    if let Some(role) = role
        && (!needs_name(role) || name.is_some() || !labelled_by.is_empty())
    {
        element.set(Attr::Role, role);
    }
    if let Some(d) = node
        .description()
        .filter(|d| Some(*d) != name && !d.is_empty())
    {
        element.set(Attr::Description, d);
    }
    if node.is_disabled() {
        match tag {
            Tag::Button | Tag::Range | Tag::TextInput | Tag::TextArea => {
                element.set(Attr::Disabled, "")
            }
            _ => element.set(Attr::AriaDisabled, "true"),
        }
    }
    if node.is_hidden() {
        element.set(Attr::Hidden, "");
    }
    set_states(&mut element, node, kind);
    let (control, reads) = match kind {
        Kind::Slider => slider(&mut element, node, place),
        Kind::Numeric => {
            // The field of a slider that shows its value is no second Tab stop.
            let slider = paired(node, place, -1, Role::Slider);
            let tabbable = !slider.is_some_and(|(_, _, same)| same);
            let reads = [slider.map(|(id, _, _)| id), None];
            (numeric(&mut element, node, tabbable), reads)
        }
        _ => (None, [None, None]),
    };
    let origin = place_element(&mut element, node, place);
    Described {
        element,
        kind,
        origin,
        control,
        reads,
    }
}

/// A label's text is its value (egui puts it there); other text roles are named.
fn text_value(node: &Node, kind: Kind) -> Option<&str> {
    (kind == Kind::Text).then(|| node.value()).flatten()
}

/// The ids of the mirrored nodes that name `node`.
fn labelled_by(node: &Node, place: &Place<'_>) -> Vec<NodeId> {
    let mirrored = |id: &&NodeId| (place.lookup)(**id).is_some_and(|n| n.role() != Role::TextRun);
    node.labelled_by()
        .iter()
        .filter(mirrored)
        .copied()
        .collect()
}

fn name_element(element: &mut Element, kind: Kind, name: Option<&str>, labelled_by: &[NodeId]) {
    let named_by_text = matches!(
        kind,
        Kind::Text | Kind::Button | Kind::Checkable | Kind::Selectable | Kind::Link
    );
    match name {
        Some(name) if named_by_text => element.text = name.to_owned(),
        Some(name) => element.set(Attr::Label, name),
        None if !labelled_by.is_empty() && kind != Kind::Text => {
            let ids: Vec<String> = labelled_by.iter().map(|id| dom_id(*id)).collect();
            element.set(Attr::LabelledBy, ids.join(" "));
        }
        None => {}
    }
}

fn toggled_text(t: Toggled) -> &'static str {
    match t {
        Toggled::True => "true",
        Toggled::False => "false",
        Toggled::Mixed => "mixed",
    }
}

fn set_states(element: &mut Element, node: &Node, kind: Kind) {
    match kind {
        Kind::Button => {
            if let Some(t) = node.toggled() {
                element.set(Attr::Pressed, toggled_text(t));
            }
        }
        Kind::Checkable => {
            let t = node.toggled().unwrap_or(Toggled::False);
            element.set(Attr::Checked, toggled_text(t));
        }
        Kind::Selectable => {
            let selected = node
                .is_selected()
                .unwrap_or(node.toggled() == Some(Toggled::True));
            element.set(Attr::Selected, if selected { "true" } else { "false" });
        }
        Kind::TextField => {
            element.set(Attr::Value, node.value().unwrap_or(""));
            if node.is_read_only() {
                element.set(Attr::ReadOnly, "true");
            }
            if let Some(p) = node.placeholder() {
                element.set(Attr::Placeholder, p);
            }
        }
        Kind::Link => element.set(Attr::Href, node.url().unwrap_or("#")),
        Kind::Keys if node.supports_action(Action::Focus) && !node.is_disabled() => {
            element.set(Attr::TabIndex, "0");
        }
        _ => {}
    }
    if let Some(expanded) = node.is_expanded() {
        element.set(Attr::Expanded, if expanded { "true" } else { "false" });
    }
}

/// A slider: the range input's bounds and value, and its value said with
/// the unit of its label; the number field beside it gives the digits.
fn slider(
    element: &mut Element,
    node: &Node,
    place: &Place<'_>,
) -> (Option<Control>, [Option<NodeId>; 2]) {
    let value = node.numeric_value().unwrap_or(0.0);
    let (min, max) = bounds_of(node, value);
    element.set(Attr::Min, number(min));
    element.set(Attr::Max, number(max));
    element.set(Attr::Value, number(value));
    let next = paired(node, place, 1, Role::SpinButton);
    let field = next.filter(|(_, _, same)| *same).map(|(id, f, _)| (id, f));
    let label_id = node.labelled_by().first().copied();
    let label = node
        .label()
        .filter(|l| super::value_text::unit_of(l).is_some())
        .or_else(|| {
            label_id
                .and_then(place.lookup)
                .and_then(|l| l.label().or(l.value()))
        });
    let field_text = field.and_then(|(_, f)| f.value());
    element.set(Attr::ValueText, value_text(field_text, value, label));
    let step = (node.numeric_value_step())
        .or(field.and_then(|(_, f)| f.numeric_value_step()))
        .unwrap_or((max - min) / 100.0);
    // A stepped slider rounds to its step: no finer step exists.
    let fine = match node.numeric_value_step() {
        Some(s) => s,
        None => fine_step(step, field_text.and_then(shown_resolution)),
    };
    let control = Control {
        value,
        min,
        max,
        fine,
    };
    (Some(control), [next.map(|(id, _, _)| id), label_id])
}

/// The sibling `offset` (−1 or +1) from `node` if it has `role`, and whether
/// it shows the same value: a slider and the number field right after it,
/// which read each other whether or not their values agree yet.
fn paired<'a>(
    node: &Node,
    place: &Place<'a>,
    offset: isize,
    role: Role,
) -> Option<(NodeId, &'a Node, bool)> {
    let id = *place
        .siblings
        .get(place.position.checked_add_signed(offset)?)?;
    let other = (place.lookup)(id)?;
    let same = other.numeric_value() == node.numeric_value();
    (other.role() == role).then_some((id, other, same))
}

fn bounds_of(node: &Node, value: f64) -> (f64, f64) {
    let min = node.min_numeric_value().unwrap_or(value.min(0.0));
    let max = node.max_numeric_value().unwrap_or(value.max(1.0));
    (min, max)
}

/// A number field or progress bar: `aria-valuenow` and its bounds; a Tab
/// stop if `tabbable`, else focusable only as egui's focus moves there.
fn numeric(element: &mut Element, node: &Node, tabbable: bool) -> Option<Control> {
    let value = node.numeric_value()?;
    element.set(Attr::ValueNow, number(value));
    if let Some(min) = node.min_numeric_value() {
        element.set(Attr::ValueMin, number(min));
    }
    if let Some(max) = node.max_numeric_value() {
        element.set(Attr::ValueMax, number(max));
    }
    if let Some(text) = node.value() {
        element.set(Attr::ValueText, text);
    }
    if !node.supports_action(Action::SetValue) {
        return None;
    }
    if node.supports_action(Action::Focus) && !node.is_disabled() {
        element.set(Attr::TabIndex, if tabbable { "0" } else { "-1" });
    }
    let (min, max) = bounds_of(node, value);
    let step = node.numeric_value_step().unwrap_or((max - min) / 100.0);
    let fine = fine_step(step, node.value().and_then(shown_resolution));
    Some(Control {
        value,
        min,
        max,
        fine,
    })
}

/// A number as the page writes it into an attribute.
fn number(x: f64) -> String {
    format!("{x}")
}

/// Positions the element over the widget, relative to its parent's element;
/// returns its own top-left corner. A node without bounds sits at its
/// parent's corner, with no size.
fn place_element(element: &mut Element, node: &Node, place: &Place<'_>) -> [f64; 2] {
    let Some(b) = node.bounds() else {
        element.set(Attr::Style, "left:0;top:0");
        return place.parent_origin;
    };
    let s = place.scale;
    let (x, y) = (b.x0 * s, b.y0 * s);
    let (w, h) = ((b.x1 - b.x0).max(0.0) * s, (b.y1 - b.y0).max(0.0) * s);
    let [px, py] = place.parent_origin;
    let style = format!(
        "left:{:.1}px;top:{:.1}px;width:{w:.1}px;height:{h:.1}px",
        x - px,
        y - py
    );
    element.set(Attr::Style, style);
    [x, y]
}
