//! The theme in egui: which palette variant a `Ui` draws with (from its
//! visuals), a palette colour as egui's `Color32`, its dash and marker as
//! egui_plot's, and egui's visuals for each theme with text colours at WCAG
//! contrast (text at least 4.5 : 1 against every background egui draws it
//! on; `tests/palette.rs` measures it) and warnings and errors in the status
//! palette's colours.

use egui::{Color32, Ui, Visuals};
use egui_plot::{LineStyle, MarkerShape};

use crate::app::palette::{Dash, Marker, Pattern, Srgb, Swatch, Variant, status_text};
use crate::app::state::Theme;

/// Small text (keys, footers, captions), px: egui's 9 px is too small to read.
pub const SMALL_TEXT_PX: f32 = 11.5;

/// The palette variant of `visuals`.
pub fn variant_of(visuals: &Visuals) -> Variant {
    if visuals.dark_mode {
        Variant::Dark
    } else {
        Variant::Light
    }
}

/// The palette variant `ui` draws with.
pub fn variant(ui: &Ui) -> Variant {
    variant_of(ui.visuals())
}

/// An sRGB colour as egui's.
pub const fn srgb(c: Srgb) -> Color32 {
    Color32::from_rgb(c[0], c[1], c[2])
}

/// `s`'s colour in the variant `ui` draws with.
pub fn color(ui: &Ui, s: &Swatch) -> Color32 {
    srgb(s.on(variant(ui)))
}

/// egui_plot's line style for a palette dash.
pub fn line_style(dash: Dash) -> LineStyle {
    match dash {
        Dash::Solid => LineStyle::Solid,
        Dash::DashedLoose => LineStyle::dashed_loose(),
        Dash::DashedDense => LineStyle::dashed_dense(),
        Dash::DottedLoose => LineStyle::dotted_loose(),
        Dash::DottedDense => LineStyle::dotted_dense(),
    }
}

/// egui_plot's marker for a palette marker, and whether it is filled.
pub fn marker_shape(marker: Marker) -> (MarkerShape, bool) {
    match marker {
        Marker::FilledCircle => (MarkerShape::Circle, true),
        Marker::FilledSquare => (MarkerShape::Square, true),
        Marker::FilledDiamond => (MarkerShape::Diamond, true),
        Marker::Cross => (MarkerShape::Cross, false),
        Marker::Plus => (MarkerShape::Plus, false),
        Marker::Ring => (MarkerShape::Circle, false),
    }
}

/// The line style of swatch `s`: its dash, or solid for a marker or shape.
pub fn swatch_line_style(s: &Swatch) -> LineStyle {
    match s.pattern {
        Pattern::Line(dash) => line_style(dash),
        Pattern::Marker(_) | Pattern::Glyph(_) | Pattern::Shape(_) => LineStyle::Solid,
    }
}

/// The marker of swatch `s` and whether it is filled (a filled circle for a line).
pub fn swatch_marker(s: &Swatch) -> (MarkerShape, bool) {
    match s.pattern {
        Pattern::Marker(m) => marker_shape(m),
        Pattern::Line(_) | Pattern::Glyph(_) | Pattern::Shape(_) => (MarkerShape::Circle, true),
    }
}

/// egui's theme for ours.
pub fn egui_theme(theme: Theme) -> egui::Theme {
    match theme {
        Theme::Dark => egui::Theme::Dark,
        Theme::Light => egui::Theme::Light,
    }
}

/// The dark theme's text grey (0–255): egui's 140 is 4.9 : 1 on its striped rows.
const DARK_TEXT: u8 = 160;
/// The dark theme's weak text (egui's is the text at 60 % opacity, 2.2 : 1).
const DARK_WEAK_TEXT: u8 = 140;
/// The light theme's weak text (egui's is 3.0 : 1 on its panels).
const LIGHT_WEAK_TEXT: u8 = 100;
/// The light theme's links (egui's blue is 2.8 : 1 on its panels).
const LIGHT_LINK: Color32 = Color32::from_rgb(0, 90, 170);

/// egui's visuals for `theme`, with readable text, weak text, links,
/// warnings and errors.
pub fn visuals(theme: Theme) -> Visuals {
    let variant = match theme {
        Theme::Dark => Variant::Dark,
        Theme::Light => Variant::Light,
    };
    let mut v = match theme {
        Theme::Dark => {
            let mut v = Visuals::dark();
            v.widgets.noninteractive.fg_stroke.color = Color32::from_gray(DARK_TEXT);
            v.weak_text_color = Some(Color32::from_gray(DARK_WEAK_TEXT));
            v
        }
        Theme::Light => {
            let mut v = Visuals::light();
            v.weak_text_color = Some(Color32::from_gray(LIGHT_WEAK_TEXT));
            v.hyperlink_color = LIGHT_LINK;
            v
        }
    };
    v.warn_fg_color = srgb(status_text::TO_DO.on(variant));
    v.error_fg_color = srgb(status_text::PROBLEM.on(variant));
    v
}

/// Puts our visuals for both themes and readable small text on `ctx` once
/// (`installed` remembers it), and `theme` whenever it is not the one shown;
/// true if the context's style changed.
pub fn apply(ctx: &egui::Context, theme: Theme, installed: &mut bool) -> bool {
    let mut changed = false;
    if !*installed {
        changed = true;
        for t in [Theme::Dark, Theme::Light] {
            ctx.set_visuals_of(egui_theme(t), visuals(t));
        }
        ctx.all_styles_mut(|style| {
            if let Some(font) = style.text_styles.get_mut(&egui::TextStyle::Small) {
                font.size = SMALL_TEXT_PX;
            }
        });
        *installed = true;
    }
    let wanted = egui_theme(theme);
    if ctx.theme() != wanted {
        ctx.set_theme(wanted);
        changed = true;
    }
    changed
}
