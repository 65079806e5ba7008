//! Palette entries ([`crate::app::palette`]) as the plots draw them: the
//! colour for the theme in use, the line's dash, the point's marker, and the
//! mark of its key entry.

use egui::{Color32, Ui};
use egui_plot::{LineStyle, MarkerShape};

use super::plots::{KeyEntry, Mark};
use crate::app::palette::{Dash, Marker, Pattern, Swatch, Variant};

/// The palette variant of `ui`'s theme.
pub fn variant(ui: &Ui) -> Variant {
    if ui.visuals().dark_mode {
        Variant::Dark
    } else {
        Variant::Light
    }
}

/// `s`'s colour on `ui`'s theme.
pub fn color(ui: &Ui, s: &Swatch) -> Color32 {
    let [r, g, b] = s.on(variant(ui));
    Color32::from_rgb(r, g, b)
}

/// The line style of a line entry (solid for a marker entry).
pub fn line_style(s: &Swatch) -> LineStyle {
    match s.pattern {
        Pattern::Line(Dash::DashedLoose) => LineStyle::dashed_loose(),
        Pattern::Line(Dash::DashedDense) => LineStyle::dashed_dense(),
        Pattern::Line(Dash::DottedLoose) => LineStyle::dotted_loose(),
        Pattern::Line(Dash::DottedDense) => LineStyle::dotted_dense(),
        Pattern::Line(Dash::Solid) | Pattern::Marker(_) | Pattern::Glyph(_) | Pattern::Shape(_) => {
            LineStyle::Solid
        }
    }
}

/// The marker of a marker entry and whether it is filled (a filled circle otherwise).
pub fn marker(s: &Swatch) -> (MarkerShape, bool) {
    match s.pattern {
        Pattern::Marker(Marker::FilledSquare) => (MarkerShape::Square, true),
        Pattern::Marker(Marker::FilledDiamond) => (MarkerShape::Diamond, true),
        Pattern::Marker(Marker::Cross) => (MarkerShape::Cross, true),
        Pattern::Marker(Marker::Plus) => (MarkerShape::Plus, true),
        Pattern::Marker(Marker::Ring) => (MarkerShape::Circle, false),
        Pattern::Marker(Marker::FilledCircle)
        | Pattern::Line(_)
        | Pattern::Glyph(_)
        | Pattern::Shape(_) => (MarkerShape::Circle, true),
    }
}

/// The key entry of `s`, named `name`.
pub fn key(ui: &Ui, s: &Swatch, name: impl Into<String>) -> KeyEntry {
    let mark = match s.pattern {
        Pattern::Line(Dash::Solid) => Mark::Line,
        Pattern::Line(_) => Mark::Dashed,
        Pattern::Marker(Marker::Cross | Marker::Plus) => Mark::Cross,
        Pattern::Marker(Marker::FilledSquare) => Mark::Band,
        Pattern::Marker(_) | Pattern::Glyph(_) | Pattern::Shape(_) => Mark::Dot,
    };
    KeyEntry::new(mark, color(ui, s), name)
}
