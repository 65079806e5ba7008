//! What one mirrored node becomes in the page: an HTML tag, its attributes
//! and its text, as plain data (the DOM side only copies them).

use egui::accesskit::NodeId;

/// The HTML element of a node.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    /// A container, or a widget with only an ARIA role.
    Div,
    /// A label or a paragraph of text.
    P,
    /// A heading `<h1>`…`<h6>`.
    Heading(u8),
    /// `<button type="button">`, also for checkboxes, radio buttons and tabs
    /// (with their ARIA role): focusable, and Enter and Space click it.
    Button,
    /// `<a href>`.
    Link,
    /// `<input type="range">`, the slider screen readers know best (also on phones).
    Range,
    /// `<input type="text">`.
    TextInput,
    /// `<textarea>`.
    TextArea,
}

impl Tag {
    /// The tag name for `document.createElement`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Div => "div",
            Self::P => "p",
            Self::Heading(1) => "h1",
            Self::Heading(2) => "h2",
            Self::Heading(3) => "h3",
            Self::Heading(4) => "h4",
            Self::Heading(5) => "h5",
            Self::Heading(_) => "h6",
            Self::Button => "button",
            Self::Link => "a",
            Self::Range | Self::TextInput => "input",
            Self::TextArea => "textarea",
        }
    }

    /// The attributes fixed by the tag, set once when the element is made.
    pub fn fixed_attrs(self) -> &'static [(&'static str, &'static str)] {
        match self {
            Self::Button => &[("type", "button")],
            Self::Range => &[("type", "range"), ("step", "any")],
            Self::TextInput => &[("type", "text")],
            _ => &[],
        }
    }

    /// An `<input>` or `<textarea>`: its value is a property, not an attribute.
    pub fn is_input(self) -> bool {
        matches!(self, Self::Range | Self::TextInput | Self::TextArea)
    }
}

/// An attribute the mirror sets. [`Attr::Value`] is the input's value
/// *property* (after the user moved a slider the attribute no longer shows).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Attr {
    /// `role`.
    Role,
    /// `aria-label`.
    Label,
    /// `aria-labelledby`.
    LabelledBy,
    /// `aria-description`.
    Description,
    /// `aria-checked`.
    Checked,
    /// `aria-pressed`.
    Pressed,
    /// `aria-selected`.
    Selected,
    /// `aria-expanded`.
    Expanded,
    /// `aria-level`.
    Level,
    /// `aria-valuenow`.
    ValueNow,
    /// `aria-valuemin`.
    ValueMin,
    /// `aria-valuemax`.
    ValueMax,
    /// `aria-valuetext`.
    ValueText,
    /// `aria-disabled`.
    AriaDisabled,
    /// `aria-readonly`.
    ReadOnly,
    /// `disabled` (buttons and inputs).
    Disabled,
    /// `hidden`.
    Hidden,
    /// `tabindex`.
    TabIndex,
    /// `href`.
    Href,
    /// `min` of a range input.
    Min,
    /// `max` of a range input.
    Max,
    /// `placeholder`.
    Placeholder,
    /// `style`: where the element sits, CSS px.
    Style,
    /// An input's value (the property).
    Value,
}

impl Attr {
    /// The attribute's name in the page.
    pub fn name(self) -> &'static str {
        match self {
            Self::Role => "role",
            Self::Label => "aria-label",
            Self::LabelledBy => "aria-labelledby",
            Self::Description => "aria-description",
            Self::Checked => "aria-checked",
            Self::Pressed => "aria-pressed",
            Self::Selected => "aria-selected",
            Self::Expanded => "aria-expanded",
            Self::Level => "aria-level",
            Self::ValueNow => "aria-valuenow",
            Self::ValueMin => "aria-valuemin",
            Self::ValueMax => "aria-valuemax",
            Self::ValueText => "aria-valuetext",
            Self::AriaDisabled => "aria-disabled",
            Self::ReadOnly => "aria-readonly",
            Self::Disabled => "disabled",
            Self::Hidden => "hidden",
            Self::TabIndex => "tabindex",
            Self::Href => "href",
            Self::Min => "min",
            Self::Max => "max",
            Self::Placeholder => "placeholder",
            Self::Style => "style",
            Self::Value => "value",
        }
    }
}

/// One node as an element: tag, attributes (sorted, each once) and text.
#[derive(Clone, Debug, PartialEq)]
pub struct Element {
    /// The tag.
    pub tag: Tag,
    /// The attributes, sorted by [`Attr`].
    pub attrs: Vec<(Attr, String)>,
    /// The text content (a label's text, a button's name).
    pub text: String,
}

impl Element {
    /// An element of `tag` with no attributes yet.
    pub fn new(tag: Tag) -> Self {
        Self {
            tag,
            attrs: Vec::new(),
            text: String::new(),
        }
    }

    /// Sets `attr` (a later value replaces an earlier one).
    pub fn set(&mut self, attr: Attr, value: impl Into<String>) {
        let value = value.into();
        match self.attrs.binary_search_by_key(&attr, |(a, _)| *a) {
            Ok(i) => self.attrs[i].1 = value,
            Err(i) => self.attrs.insert(i, (attr, value)),
        }
    }

    /// The value of `attr`, if set.
    pub fn get(&self, attr: Attr) -> Option<&str> {
        let i = self.attrs.binary_search_by_key(&attr, |(a, _)| *a).ok()?;
        Some(&self.attrs[i].1)
    }
}

/// The page's `id` of a node's element (`aria-labelledby` refers to it).
pub fn dom_id(id: NodeId) -> String {
    format!("{DOM_ID_PREFIX}{}", id.0)
}

/// The node of an element's `id`, if it is one of the mirror's.
pub fn node_of_dom_id(dom_id: &str) -> Option<NodeId> {
    let n = dom_id.strip_prefix(DOM_ID_PREFIX)?.parse().ok()?;
    Some(NodeId(n))
}

const DOM_ID_PREFIX: &str = "lcl-ak-";
