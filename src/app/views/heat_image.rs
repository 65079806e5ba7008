//! The ψ heatmap as one texture, made once per overlay and drawn as a single
//! image, instead of a plot tile per grid node rebuilt every frame.

use egui::{Color32, ColorImage, TextureHandle, TextureOptions};

use crate::app::jobs::Overlay;
use crate::math::contour::Grid;

/// The palette, low to high; linear between its colours.
pub const HEAT: [Color32; 3] = [
    Color32::from_rgb(20, 30, 70),
    Color32::from_rgb(150, 60, 140),
    Color32::from_rgb(250, 200, 90),
];

/// Where the texture goes in the plot: tiles centred on the grid nodes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HeatImage {
    /// The uploaded texture.
    pub texture: egui::TextureId,
    /// Centre (θ, φ), rad.
    pub center: [f64; 2],
    /// Width and height, rad.
    pub size: [f64; 2],
    /// Texels, one per grid node.
    pub tiles: usize,
}

/// The texture of the last overlay asked for.
#[derive(Default)]
pub struct HeatTexture {
    made: Option<(u64, TextureHandle)>,
}

impl std::fmt::Debug for HeatTexture {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("HeatTexture")
            .field("overlay", &self.made.as_ref().map(|m| m.0))
            .finish()
    }
}

impl HeatTexture {
    /// The heatmap of `overlay`'s ψ grid (`None` without one); uploaded only
    /// when the overlay is a new one.
    pub fn get(&mut self, ctx: &egui::Context, overlay: &Overlay) -> Option<HeatImage> {
        let grid = overlay.psi.as_ref()?;
        if self.made.as_ref().is_none_or(|m| m.0 != overlay.id) {
            let image = psi_image(grid)?;
            let texture = ctx.load_texture("psi_heatmap", image, TextureOptions::NEAREST);
            self.made = Some((overlay.id, texture));
        }
        let texture = self.made.as_ref()?.1.id();
        let (nx, ny) = (grid.nx as f64, grid.ny as f64);
        Some(HeatImage {
            texture,
            center: [
                grid.origin[0] + 0.5 * (nx - 1.0) * grid.step[0],
                grid.origin[1] + 0.5 * (ny - 1.0) * grid.step[1],
            ],
            size: [nx * grid.step[0], ny * grid.step[1]],
            tiles: grid.values.len(),
        })
    }
}

/// ψ on the grid as colours, the top row first (NaN drawn as the lowest value).
pub fn psi_image(g: &Grid) -> Option<ColorImage> {
    let (lo, hi) = g.range()?;
    let span = (hi - lo).max(f64::EPSILON);
    let mut pixels = Vec::with_capacity(g.nx * g.ny);
    for j in (0..g.ny).rev() {
        for i in 0..g.nx {
            let v = g.values.get(j * g.nx + i).copied().unwrap_or(f64::NAN);
            let t = if v.is_finite() { (v - lo) / span } else { 0.0 };
            pixels.push(palette(t));
        }
    }
    Some(ColorImage::new([g.nx, g.ny], pixels))
}

/// The palette's colour at `t` in 0..=1.
fn palette(t: f64) -> Color32 {
    let x = t.clamp(0.0, 1.0) * (HEAT.len() - 1) as f64;
    let k = (x.floor() as usize).min(HEAT.len() - 2);
    let f = (x - k as f64) as f32;
    HEAT[k].lerp_to_gamma(HEAT[k + 1], f)
}
