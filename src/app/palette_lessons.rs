//! The palettes of the lessons' own plots (lessons 3 and 6), as data beside
//! [`super::palette`]'s and held to the same test (`tests/palette.rs`): each
//! reuses a set of colours that palette already proves distinct for every
//! vision and readable on both themes, with a marker or dash per entry.

use super::palette::{Dash, Marker, Palette, Pattern, Srgb, Swatch, Use};

const fn entry(name: &'static str, dark: Srgb, light: Srgb, pattern: Pattern) -> Swatch {
    Swatch {
        name,
        dark,
        light,
        pattern,
    }
}

/// The torques' pair (Okabe–Ito sky blue and orange).
const BLUE: [Srgb; 2] = [[0x56, 0xb4, 0xe9], [0x00, 0x72, 0xb2]];
const ORANGE: [Srgb; 2] = [[0xe6, 0x9f, 0x00], [0xd5, 0x5e, 0x00]];
/// The energy terms' four (T, V, E, E − E₀).
const SKY: [Srgb; 2] = [[0x18, 0xb0, 0xff], [0x0c, 0x6c, 0xbb]];
const AMBER: [Srgb; 2] = [[0xeb, 0xae, 0x27], [0xd3, 0x54, 0x00]];
const INK: [Srgb; 2] = [[0xfc, 0xff, 0xfc], [0x13, 0x17, 0x15]];
const MAUVE: [Srgb; 2] = [[0xbb, 0x6f, 0x9b], [0xbd, 0x7c, 0x9c]];

/// Lesson 3's convergence plot: the distance of each heel strike from x*,
/// and the reference line of slope log₁₀ |λ|max.
pub mod convergence {
    use super::{BLUE, Dash, Marker, ORANGE, Palette, Pattern, Swatch, Use, entry};

    pub const DISTANCE: Swatch = entry(
        "|x_k − x*|",
        BLUE[0],
        BLUE[1],
        Pattern::Marker(Marker::FilledCircle),
    );
    pub const SLOPE: Swatch = entry(
        "slope log₁₀ |λ|max",
        ORANGE[0],
        ORANGE[1],
        Pattern::Line(Dash::DashedLoose),
    );
    pub const PALETTE: Palette = Palette {
        name: "convergence",
        used_for: Use::Plot,
        swatches: &[DISTANCE, SLOPE],
    };
}

/// Lesson 3's eigenvalue plot: the stride map's eigenvalues and the unit circle.
pub mod eigenvalues {
    use super::{BLUE, Dash, Marker, ORANGE, Palette, Pattern, Swatch, Use, entry};

    pub const EIGENVALUE: Swatch = entry(
        "eigenvalue λ",
        BLUE[0],
        BLUE[1],
        Pattern::Marker(Marker::FilledDiamond),
    );
    pub const UNIT_CIRCLE: Swatch = entry(
        "unit circle |λ| = 1",
        ORANGE[0],
        ORANGE[1],
        Pattern::Line(Dash::DashedLoose),
    );
    pub const PALETTE: Palette = Palette {
        name: "eigenvalues",
        used_for: Use::Plot,
        swatches: &[EIGENVALUE, UNIT_CIRCLE],
    };
}

/// Lesson 6's work plot: the field's work in each stance phase beside its
/// bound, the running total and max ψ − min ψ.
pub mod step_work {
    use super::{AMBER, Dash, INK, MAUVE, Marker, Palette, Pattern, SKY, Swatch, Use, entry};

    pub const WORK: Swatch = entry(
        "work in the step",
        SKY[0],
        SKY[1],
        Pattern::Marker(Marker::FilledSquare),
    );
    pub const BOUND: Swatch = entry(
        "its bound ψ(q₀) − min ψ",
        AMBER[0],
        AMBER[1],
        Pattern::Marker(Marker::Ring),
    );
    pub const TOTAL: Swatch = entry("running total", INK[0], INK[1], Pattern::Line(Dash::Solid));
    pub const BUDGET: Swatch = entry(
        "max ψ − min ψ",
        MAUVE[0],
        MAUVE[1],
        Pattern::Line(Dash::DashedDense),
    );
    pub const PALETTE: Palette = Palette {
        name: "step work",
        used_for: Use::Plot,
        swatches: &[WORK, BOUND, TOTAL, BUDGET],
    };
}

/// The lessons' palettes, for the test.
pub const ALL: [Palette; 3] = [
    convergence::PALETTE,
    eigenvalues::PALETTE,
    step_work::PALETTE,
];
