//! Words on the basin map's regions, "converge", "walk" and "fall" as its
//! key names them, so the map does not tell by colour alone what the cells
//! did (WCAG 2.1, 1.4.1). A word goes on its own outcome's cells where they
//! have room for it, else beside them with a leader to its nearest cell.

use egui::{Painter, Pos2, Rect, Stroke, TextStyle, Ui, Vec2};

use crate::synthesis::training::BasinOutcome;

mod grid;
#[cfg(test)]
mod tests;

pub use grid::OutcomeGrid;

/// The space round a word on its block, px.
const PAD_PX: f32 = 2.0;

/// No word within this of the start ring or the cursor, px.
pub const CLEAR_PX: f32 = 10.0;

/// A cell on the scan's grid: (θ index, θ̇ index).
pub type Cell = [usize; 2];

/// The outcomes' words on the map, as the key names them.
pub const WORDS: [(BasinOutcome, &str); 3] = [
    (BasinOutcome::Converged, "converge"),
    (BasinOutcome::Walked, "walk"),
    (BasinOutcome::Fell, "fall"),
];

/// Paints each outcome's word in small text on the window's fill (text and
/// fill as the theme's, 4.5 : 1) where [`OutcomeGrid::place_words`] puts it,
/// off the cells `clear` (the start ring, the cursor) and [`CLEAR_PX`] round
/// them; a leader, haloed in the fill, ends on its cell's outline. A cell is
/// `cell_px` wide and tall on screen.
pub fn paint_words(
    ui: &Ui,
    painter: &Painter,
    g: &OutcomeGrid,
    cell_px: [f32; 2],
    clear: &[Cell],
    screen_from_cell: impl Fn([f64; 2]) -> Pos2,
) {
    if !cell_px.iter().all(|p| p.is_finite() && *p > 0.0) {
        return;
    }
    let font = TextStyle::Small.resolve(ui.style());
    let (ink, fill) = (ui.visuals().text_color(), ui.visuals().window_fill);
    let galleys = WORDS.map(|(_, word)| painter.layout_no_wrap(word.to_owned(), font.clone(), ink));
    let boxes = galleys
        .each_ref()
        .map(|g| g.size() + Vec2::splat(2.0 * PAD_PX));
    let sizes = boxes.map(|b| [0, 1].map(|k| (b[k] / cell_px[k]).ceil() as usize));
    let reach = cell_px.map(|p| (CLEAR_PX / p).ceil().min(64.0) as usize);
    let around: Vec<Cell> = (clear.iter())
        .flat_map(|c| {
            let span = |k: usize| c[k].saturating_sub(reach[k])..=c[k] + reach[k];
            span(0).flat_map(move |i| span(1).map(move |j| [i, j]))
        })
        .collect();
    let placed = g.place_words(sizes, cell_px.map(f64::from), &around);
    for ((galley, size), p) in galleys.into_iter().zip(boxes).zip(placed) {
        let Some(p) = p else { continue };
        let r = Rect::from_center_size(screen_from_cell(p.centre), size);
        if let Some([i, j]) = p.leader_to {
            let centre = screen_from_cell([i as f64, j as f64]);
            let cell = Rect::from_center_size(centre, Vec2::from(cell_px));
            let from = r.clamp(centre);
            let to = cell.clamp(from);
            for (width, colour) in [(3.0, fill), (1.0, ink)] {
                painter.line_segment([from, to], Stroke::new(width, colour));
                let stroke = Stroke::new(width, colour);
                painter.rect_stroke(cell.expand(1.0), 0.0, stroke, egui::StrokeKind::Outside);
            }
        }
        painter.rect_filled(r, 2.0, fill);
        painter.galley(r.min + Vec2::splat(PAD_PX), galley, ink);
    }
}
