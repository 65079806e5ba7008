//! AccessKit roles as HTML: the element, its ARIA role, and which of the
//! node's states it carries. Native elements where HTML has one (a button,
//! a range input, a link, a heading), so the browser gives focus, Enter and
//! Space and the screen reader's own gestures for free; an ARIA role on
//! `<button>` or `<div>` otherwise.

use egui::accesskit::Role;

use super::element::Tag;

/// Which states and values a role's element carries.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A container or an image: a name at most.
    Plain,
    /// Text: the name or value is its content.
    Text,
    /// A button: `aria-pressed` when it toggles, `aria-expanded` when it opens.
    Button,
    /// `aria-checked` (checkbox, radio button, switch).
    Checkable,
    /// `aria-selected` (tab, option).
    Selectable,
    /// A slider: the range input's min, max and value, `aria-valuetext`.
    Slider,
    /// `aria-valuenow`, `aria-valuemin`, `aria-valuemax`, `aria-valuetext`.
    Numeric,
    /// A text field: its value.
    TextField,
    /// A link: `href`.
    Link,
    /// A widget that takes its own keys (a map with a cursor): focusable,
    /// and its arrow keys, Enter and Space go to egui.
    Keys,
    /// Not mirrored (a text run repeats its label's text; egui's scroll bar
    /// is scrolled by the ScrollIntoView action instead).
    Skipped,
}

/// The element, ARIA role and kind of `role`; `is_root` for the tree's root
/// (the page itself, a plain container).
pub fn html_of(
    role: Role,
    level: Option<usize>,
    is_root: bool,
) -> (Tag, Option<&'static str>, Kind) {
    use Kind::{Button, Checkable, Numeric, Plain, Selectable, Skipped, Text, TextField};
    if is_root {
        return (Tag::Div, None, Plain);
    }
    match role {
        Role::TextRun | Role::ScrollBar | Role::Caret | Role::ListMarker => {
            (Tag::Div, None, Skipped)
        }
        Role::Label | Role::Paragraph | Role::Caption | Role::FigureCaption => (Tag::P, None, Text),
        Role::Heading => (Tag::Heading(heading_level(level)), None, Text),
        Role::Button | Role::DefaultButton | Role::DisclosureTriangle => {
            (Tag::Button, None, Button)
        }
        Role::CheckBox => (Tag::Button, Some("checkbox"), Checkable),
        Role::RadioButton => (Tag::Button, Some("radio"), Checkable),
        Role::Switch => (Tag::Button, Some("switch"), Checkable),
        Role::MenuItemCheckBox => (Tag::Button, Some("menuitemcheckbox"), Checkable),
        Role::MenuItemRadio => (Tag::Button, Some("menuitemradio"), Checkable),
        Role::Tab => (Tag::Button, Some("tab"), Selectable),
        Role::ListBoxOption | Role::MenuListOption => (Tag::Button, Some("option"), Selectable),
        Role::MenuItem => (Tag::Button, Some("menuitem"), Button),
        Role::ComboBox => (Tag::Button, Some("combobox"), Button),
        Role::Link => (Tag::Link, None, Kind::Link),
        Role::Canvas => (Tag::Div, Some("application"), Kind::Keys),
        Role::Slider => (Tag::Range, None, Kind::Slider),
        Role::SpinButton => (Tag::Div, Some("spinbutton"), Numeric),
        Role::ProgressIndicator => (Tag::Div, Some("progressbar"), Numeric),
        Role::Meter => (Tag::Div, Some("meter"), Numeric),
        Role::MultilineTextInput => (Tag::TextArea, None, TextField),
        Role::TextInput
        | Role::SearchInput
        | Role::EmailInput
        | Role::NumberInput
        | Role::PhoneNumberInput
        | Role::UrlInput
        | Role::EditableComboBox => (Tag::TextInput, None, TextField),
        other => (Tag::Div, aria_role(other), Plain),
    }
}

/// The ARIA role of a container or landmark, if it has one.
fn aria_role(role: Role) -> Option<&'static str> {
    Some(match role {
        Role::Group => "group",
        Role::Region => "region",
        Role::TabList => "tablist",
        Role::TabPanel => "tabpanel",
        Role::List => "list",
        Role::ListItem => "listitem",
        Role::ListBox => "listbox",
        Role::Menu => "menu",
        Role::MenuBar => "menubar",
        Role::RadioGroup => "radiogroup",
        Role::Toolbar => "toolbar",
        Role::Dialog | Role::Window => "dialog",
        Role::AlertDialog => "alertdialog",
        Role::Alert => "alert",
        Role::Status => "status",
        Role::Tooltip => "tooltip",
        Role::Image => "img",
        Role::Figure => "figure",
        Role::Table | Role::LayoutTable => "table",
        Role::Row | Role::LayoutTableRow => "row",
        Role::Cell | Role::LayoutTableCell => "cell",
        Role::ColumnHeader => "columnheader",
        Role::RowHeader => "rowheader",
        Role::Main => "main",
        Role::Navigation => "navigation",
        Role::Complementary => "complementary",
        Role::Article => "article",
        Role::Note => "note",
        Role::Math => "math",
        _ => return None,
    })
}

/// The heading's level `1..=6` from AccessKit's zero-based level (none: 2,
/// below the page's title).
pub fn heading_level(level: Option<usize>) -> u8 {
    level.map_or(2, |l| (l + 1).clamp(1, 6) as u8)
}

/// Roles whose element must have a name, or it is better left without its role.
pub fn needs_name(aria_role: &str) -> bool {
    matches!(aria_role, "img" | "region" | "dialog" | "alertdialog")
}
