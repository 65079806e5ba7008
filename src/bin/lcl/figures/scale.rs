//! The drawing scale of `lcl figures`: plotters rounds every coordinate to
//! a whole pixel, so a chart is drawn at [`SCALE`]× and shown at 1× (the
//! SVG's viewBox), in steps of 1/[`SCALE`] of a shown pixel.

/// Backing pixels a shown pixel: every size in the figures is in shown px, × SCALE.
pub const SCALE: u32 = 4;

/// `n` shown pixels in backing pixels.
pub const fn px(n: u32) -> u32 {
    n * SCALE
}
