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

/// The basin of attraction (Section 4.2, Fig. 2): what the walker did from
/// each scanned start state in 10 steps, and the walker's own start.
pub mod basin {
    use super::{Marker::*, Palette, Pattern::Marker, Swatch, Use, rgb, swatch};

    pub const CONVERGED: Swatch = swatch(
        "reaches the limit cycle",
        rgb(0x56b2e4),
        rgb(0x1c7aba),
        Marker(FilledCircle),
    );
    pub const WALKED: Swatch = swatch(
        "walks, not settled within 10 steps",
        rgb(0xede233),
        rgb(0xbd8000),
        Marker(FilledSquare),
    );
    pub const FELL: Swatch = swatch("falls", rgb(0xd3600a), rgb(0xb02c00), Marker(Cross));
    pub const NOT_SCANNED: Swatch = swatch(
        "not scanned yet",
        rgb(0x7e7f80),
        rgb(0x6d7072),
        Marker(Plus),
    );
    pub const START: Swatch = swatch(
        "the walker's start",
        rgb(0xf1f2f3),
        rgb(0x1f2021),
        Marker(Ring),
    );
    pub const PALETTE: Palette = Palette {
        name: "basin",
        used_for: Use::Plot,
        swatches: &[CONVERGED, WALKED, FELL, NOT_SCANNED, START],
    };
}

/// Learning trials and earlier runs on the learning plot, in turn.
pub mod trials {
    use super::{Dash::*, Palette, Use, line, rgb, swatch};

    pub const PALETTE: Palette = Palette {
        name: "trials",
        used_for: Use::Plot,
        swatches: &[
            swatch("run 1", rgb(0xd9a64b), rgb(0x5e3c1d), line(Solid)),
            swatch("run 2", rgb(0x7ad2ff), rgb(0x8382fd), line(DashedLoose)),
            swatch("run 3", rgb(0x2f7e60), rgb(0x099962), line(DottedLoose)),
            swatch("run 4", rgb(0xefff27), rgb(0x6903ff), line(DashedDense)),
            swatch("run 5", rgb(0x1d81ff), rgb(0x234164), line(DottedDense)),
            swatch("run 6", rgb(0xb44c10), rgb(0xfa310b), line(Solid)),
            swatch("run 7", rgb(0xa56f97), rgb(0xaa7b9d), line(DashedLoose)),
            swatch("run 8", rgb(0xd8f3f0), rgb(0x626466), line(DottedLoose)),
        ],
    };

    /// The colour of run `i` (from 0), in turn.
    pub fn nth(i: usize) -> super::Swatch {
        PALETTE.swatches[i % PALETTE.swatches.len()]
    }
}

/// The potential-field form against the unconstrained one (thesis Figs. 9, 13).
pub mod forms {
    use super::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const POTENTIAL_FIELD: Swatch =
        swatch("potential field", rgb(0x56b4e9), rgb(0x0072b2), line(Solid));
    pub const UNCONSTRAINED: Swatch = swatch(
        "unconstrained",
        rgb(0xe69f00),
        rgb(0xd55e00),
        line(DashedLoose),
    );
    pub const PALETTE: Palette = Palette {
        name: "forms",
        used_for: Use::Plot,
        swatches: &[POTENTIAL_FIELD, UNCONSTRAINED],
    };
}

/// The stride's energies (B-20): potential V, kinetic T, total E, E − E₀.
pub mod energy {
    use super::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const POTENTIAL: Swatch = swatch("V", rgb(0xebae27), rgb(0xd35400), line(DashedLoose));
    pub const KINETIC: Swatch = swatch("T", rgb(0x18b0ff), rgb(0x0c6cbb), line(DottedLoose));
    pub const TOTAL: Swatch = swatch("E", rgb(0xfcfffc), rgb(0x131715), line(Solid));
    pub const TOTAL_CHANGE: Swatch =
        swatch("E − E₀", rgb(0xbb6f9b), rgb(0xbd7c9c), line(DashedDense));
    pub const PALETTE: Palette = Palette {
        name: "energy",
        used_for: Use::Plot,
        swatches: &[POTENTIAL, KINETIC, TOTAL, TOTAL_CHANGE],
    };
}

/// The joint torques τ_θ (ankle) and τ_φ (hip).
pub mod torques {
    use super::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const ANKLE: Swatch = swatch("τ_θ (ankle)", rgb(0xe69f00), rgb(0xd55e00), line(Solid));
    pub const HIP: Swatch = swatch("τ_φ (hip)", rgb(0x56b4e9), rgb(0x0072b2), line(DashedLoose));
    pub const PALETTE: Palette = Palette {
        name: "torques",
        used_for: Use::Plot,
        swatches: &[ANKLE, HIP],
    };
}

/// The current run's learning curve: noise-free return, batch mean, best,
/// and the trials' mean ± std band.
pub mod learning_curve {
    use super::{Dash::*, Palette, Swatch, Use, line, rgb, swatch};

    pub const NOISE_FREE: Swatch = swatch(
        "noise-free (trial 0)",
        rgb(0x16c2fa),
        rgb(0x0266a3),
        line(Solid),
    );
    pub const BATCH_MEAN: Swatch = swatch(
        "batch mean",
        rgb(0xdcaa4d),
        rgb(0xc45607),
        line(DashedLoose),
    );
    pub const BEST: Swatch = swatch("best", rgb(0xbc669a), rgb(0xb97ea1), line(DottedDense));
    pub const TRIALS_BAND: Swatch = swatch(
        "trials mean ± std",
        rgb(0xfffe26),
        rgb(0x28a36c),
        line(DashedDense),
    );
    pub const PALETTE: Palette = Palette {
        name: "learning curve",
        used_for: Use::Plot,
        swatches: &[NOISE_FREE, BATCH_MEAN, BEST, TRIALS_BAND],
    };
}

/// Status text: a task done or a model that walks; a task to do or a notice;
/// a problem (a fall, an error).
pub mod status_text {
    use super::{Palette, Pattern::Glyph, Swatch, Use, rgb, swatch};

    pub const DONE: Swatch = swatch("done", rgb(0x04a07a), rgb(0x267c62), Glyph("✔"));
    pub const TO_DO: Swatch = swatch("to do", rgb(0xf0e739), rgb(0xa36407), Glyph("☐"));
    pub const PROBLEM: Swatch = swatch("problem", rgb(0xdf670c), rgb(0x8f0018), Glyph("⚠"));
    pub const PALETTE: Palette = Palette {
        name: "status text",
        used_for: Use::Text,
        swatches: &[DONE, TO_DO, PROBLEM],
    };
}

/// Every palette, for the test and for a legend of the legends.
pub const ALL: [Palette; 7] = [
    basin::PALETTE,
    trials::PALETTE,
    forms::PALETTE,
    energy::PALETTE,
    torques::PALETTE,
    learning_curve::PALETTE,
    status_text::PALETTE,
];
