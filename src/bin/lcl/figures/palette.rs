//! The colours and marks of `lcl figures`, in one place: Okabe & Ito's
//! colour-blind-safe set (2008), and for the basin a marker shape per
//! category too, so colour alone carries no meaning.

use plotters::style::RGBColor;

/// How a point is marked.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Marker {
    /// A filled circle.
    Circle,
    /// A filled triangle.
    Triangle,
    /// A diagonal cross ×.
    Cross,
}

/// A series' colour and, for points, its marker and size (px; a line's width).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Look {
    /// The colour.
    pub color: RGBColor,
    /// The point marker.
    pub marker: Marker,
    /// The marker's radius, or the line's width, px.
    pub size: u32,
}

/// Okabe–Ito blue.
pub const BLUE: RGBColor = RGBColor(0, 114, 178);
/// Okabe–Ito vermillion.
pub const VERMILLION: RGBColor = RGBColor(213, 94, 0);
/// Okabe–Ito bluish green.
pub const BLUISH_GREEN: RGBColor = RGBColor(0, 158, 115);
/// Okabe–Ito orange.
pub const ORANGE: RGBColor = RGBColor(230, 159, 0);
/// Okabe–Ito reddish purple.
pub const REDDISH_PURPLE: RGBColor = RGBColor(204, 121, 167);
/// Okabe–Ito sky blue.
pub const SKY_BLUE: RGBColor = RGBColor(86, 180, 233);
/// A dark grey for the field's arrows (not the axes' black).
pub const ARROW_GREY: RGBColor = RGBColor(60, 60, 60);

/// The colours of series without a look of their own, in order.
pub const LINES: [RGBColor; 6] = [
    BLUE,
    VERMILLION,
    BLUISH_GREEN,
    REDDISH_PURPLE,
    ORANGE,
    SKY_BLUE,
];

/// The default look of series `i`.
pub fn nth(i: usize) -> Look {
    Look {
        color: LINES[i % LINES.len()],
        marker: Marker::Circle,
        size: 2,
    }
}

/// The look of many thin lines of one kind (the training runs).
pub fn thin(color: RGBColor) -> Look {
    Look {
        color,
        marker: Marker::Circle,
        size: 1,
    }
}

/// The basin's categories in the page's colours (its light theme's, as a
/// figure is drawn on white: `app::palette::basin`), each with its own marker.
pub const BASIN_CONVERGED: Look = Look {
    color: RGBColor(0x1c, 0x7a, 0xba),
    marker: Marker::Circle,
    size: 4,
};
/// Walked 10 steps without converging.
pub const BASIN_NOT_CONVERGED: Look = Look {
    color: RGBColor(0xbd, 0x80, 0x00),
    marker: Marker::Triangle,
    size: 5,
};
/// Fell.
pub const BASIN_FELL: Look = Look {
    color: RGBColor(0xb0, 0x2c, 0x00),
    marker: Marker::Cross,
    size: 2,
};
