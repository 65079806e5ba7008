//! The app's categorical palettes as data (no egui): every colour a plot or a
//! status line uses to tell categories apart, in a dark and a light variant,
//! each with a line dash, marker or glyph, so that colour is never the only
//! cue (WCAG 1.4.1).
//!
//! The hues start from Okabe & Ito's colour-blind-safe set (2008), moved in
//! lightness until `tests/palette.rs` holds: within a palette every pair
//! differs by CIEDE2000 ΔE₀₀ ≥ 15 for normal vision and under simulated
//! deuteranopia, protanopia and tritanopia (Machado, Oliveira & Fernandes
//! 2009), and every colour has a WCAG contrast ≥ 3 : 1 (plots) or ≥ 4.5 : 1
//! (text) against each background of its variant.

mod figures;
mod sets;

pub use figures::{
    angle_marks, bifurcation, eigenvalues, ink, phase, portrait, return_map, walker,
};
pub use sets::{basin, energy, forms, learning_curve, status_text, torques, trials};

/// An sRGB colour, 8 bits a channel.
pub type Srgb = [u8; 3];

/// The backgrounds a dark-variant colour is drawn on: egui's dark plot
/// background (`extreme_bg_color`), its panels, and a slightly lighter panel.
pub const DARK_BACKGROUNDS: [Srgb; 3] = [[0x0a; 3], [0x1b; 3], [0x20; 3]];
/// The backgrounds a light-variant colour is drawn on: egui's light plot
/// background and its panels.
pub const LIGHT_BACKGROUNDS: [Srgb; 2] = [[0xff; 3], [0xf8; 3]];

/// Which variant of a palette: for the dark theme or the light one.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    Dark,
    Light,
}

impl Variant {
    /// The backgrounds this variant's colours must stand out against.
    pub const fn backgrounds(self) -> &'static [Srgb] {
        match self {
            Variant::Dark => &DARK_BACKGROUNDS,
            Variant::Light => &LIGHT_BACKGROUNDS,
        }
    }
}

/// A line's dash pattern, as egui_plot's `LineStyle` draws them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Dash {
    Solid,
    /// `LineStyle::dashed_loose()`.
    DashedLoose,
    /// `LineStyle::dashed_dense()`.
    DashedDense,
    /// `LineStyle::dotted_loose()`.
    DottedLoose,
    /// `LineStyle::dotted_dense()`.
    DottedDense,
}

/// A point's marker, as egui_plot's `MarkerShape` (and `filled`) draws them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    FilledCircle,
    FilledSquare,
    FilledDiamond,
    Cross,
    Plus,
    /// An unfilled circle, drawn larger than the data points.
    Ring,
}

/// What tells an entry apart besides its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pattern {
    Line(Dash),
    Marker(Marker),
    /// A symbol written before a coloured text.
    Glyph(&'static str),
    /// A drawn form that tells it apart (arrows, a thick line, the leg on
    /// the ground), named for the key.
    Shape(&'static str),
}

/// Where a palette is used, which sets the contrast it needs (WCAG 2.1:
/// 1.4.11 for graphics, 1.4.3 for text).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Use {
    /// Plot lines, markers and fills: at least 3 : 1.
    Plot,
    /// Text in the colour: at least 4.5 : 1.
    Text,
}

impl Use {
    /// The least contrast ratio against the background.
    pub const fn min_contrast(self) -> f64 {
        match self {
            Use::Plot => 3.0,
            Use::Text => 4.5,
        }
    }
}

/// One category's colours and its pattern.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Swatch {
    pub name: &'static str,
    pub dark: Srgb,
    pub light: Srgb,
    pub pattern: Pattern,
}

impl Swatch {
    /// The colour for `variant`.
    pub const fn on(&self, variant: Variant) -> Srgb {
        match variant {
            Variant::Dark => self.dark,
            Variant::Light => self.light,
        }
    }
}

/// The colours of one plot (or status line) that must be told apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Palette {
    pub name: &'static str,
    pub used_for: Use,
    pub swatches: &'static [Swatch],
}

const fn swatch(name: &'static str, dark: Srgb, light: Srgb, pattern: Pattern) -> Swatch {
    Swatch {
        name,
        dark,
        light,
        pattern,
    }
}

/// An sRGB colour from its hex code, 0xRRGGBB.
const fn rgb(hex: u32) -> Srgb {
    [(hex >> 16) as u8, (hex >> 8) as u8, hex as u8]
}

const fn line(dash: Dash) -> Pattern {
    Pattern::Line(dash)
}

/// Every palette, for the test and for a legend of the legends.
pub const ALL: [Palette; 14] = [
    basin::PALETTE,
    trials::PALETTE,
    forms::PALETTE,
    energy::PALETTE,
    torques::PALETTE,
    learning_curve::PALETTE,
    status_text::PALETTE,
    portrait::PALETTE,
    return_map::PALETTE,
    phase::PALETTE,
    walker::PALETTE,
    angle_marks::PALETTE,
    bifurcation::PALETTE,
    eigenvalues::PALETTE,
];
