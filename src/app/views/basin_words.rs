//! Words on the basin map's regions, "converge", "walk" and "fall" as its
//! key names them, so the map does not tell by colour alone what the cells
//! did (WCAG 2.1, 1.4.1). Each word goes on the block of cells of one
//! outcome, big enough to hold it, nearest that outcome's centre; where no
//! such block is, the key and the cursor's line still say it.

use egui::{Painter, Pos2, Rect, TextStyle, Ui, Vec2};

use crate::synthesis::training::BasinOutcome;

/// The space round a word on its block, px.
const PAD_PX: f32 = 2.0;

/// A cell on the scan's grid: (θ index, θ̇ index).
pub type Cell = [usize; 2];

/// The outcomes' words on the map, as the key names them.
pub const WORDS: [(BasinOutcome, &str); 3] = [
    (BasinOutcome::Converged, "converge"),
    (BasinOutcome::Walked, "walk"),
    (BasinOutcome::Fell, "fall"),
];

/// What each cell of an `n[0]` × `n[1]` grid did (none: not scanned yet).
#[derive(Clone, Debug)]
pub struct OutcomeGrid {
    n: Cell,
    cells: Vec<Option<BasinOutcome>>,
}

impl OutcomeGrid {
    /// The grid of `n` cells with `scanned` filled in (cells outside are left out).
    pub fn new(n: Cell, scanned: impl IntoIterator<Item = (Cell, BasinOutcome)>) -> Self {
        let mut cells = vec![None; n[0] * n[1]];
        for ([i, j], o) in scanned {
            if i < n[0] && j < n[1] {
                cells[i * n[1] + j] = Some(o);
            }
        }
        Self { n, cells }
    }

    /// The outcome at `c`.
    pub fn at(&self, c: Cell) -> Option<BasinOutcome> {
        (c[0] < self.n[0] && c[1] < self.n[1])
            .then(|| self.cells[c[0] * self.n[1] + c[1]])
            .flatten()
    }

    /// The centre, in cell indices, of the block of `size` cells that holds
    /// only `o` and lies nearest the mean of `o`'s cells, where a cell is
    /// `aspect[0]` by `aspect[1]` (e.g. px) wide and tall; none if no block does.
    pub fn place(&self, o: BasinOutcome, size: Cell, aspect: [f64; 2]) -> Option<[f64; 2]> {
        let [ni, nj] = self.n;
        let [ki, kj] = size;
        if ki == 0 || kj == 0 || ki > ni || kj > nj {
            return None;
        }
        // sums[(i, j)]: the cells of `o` with index below (i, j), a summed-area table.
        let w = nj + 1;
        let mut sums = vec![0_usize; (ni + 1) * w];
        let (mut count, mut mean) = (0_usize, [0.0_f64; 2]);
        for i in 0..ni {
            for j in 0..nj {
                let here = usize::from(self.at([i, j]) == Some(o));
                sums[(i + 1) * w + j + 1] =
                    here + sums[i * w + j + 1] + sums[(i + 1) * w + j] - sums[i * w + j];
                count += here;
                mean[0] += (here * i) as f64;
                mean[1] += (here * j) as f64;
            }
        }
        if count == 0 {
            return None;
        }
        let mean = mean.map(|m| m / count as f64);
        let held = |i: usize, j: usize| {
            sums[(i + ki) * w + j + kj] + sums[i * w + j]
                - sums[i * w + j + kj]
                - sums[(i + ki) * w + j]
        };
        let mut best: Option<([f64; 2], f64)> = None;
        for i in 0..=ni - ki {
            for j in 0..=nj - kj {
                if held(i, j) != ki * kj {
                    continue;
                }
                let centre = [
                    i as f64 + 0.5 * (ki - 1) as f64,
                    j as f64 + 0.5 * (kj - 1) as f64,
                ];
                let d =
                    ((centre[0] - mean[0]) * aspect[0]).hypot((centre[1] - mean[1]) * aspect[1]);
                if best.is_none_or(|(_, b)| d < b) {
                    best = Some((centre, d));
                }
            }
        }
        best.map(|(c, _)| c)
    }
}

/// Paints each outcome's word in small text on the window's fill (text and
/// fill as the theme's, 4.5 : 1) where [`OutcomeGrid::place`] finds it room;
/// a cell is `cell_px` wide and tall on screen.
pub fn paint_words(
    ui: &Ui,
    painter: &Painter,
    g: &OutcomeGrid,
    cell_px: [f32; 2],
    screen_from_cell: impl Fn([f64; 2]) -> Pos2,
) {
    if !cell_px.iter().all(|p| p.is_finite() && *p > 0.0) {
        return;
    }
    let font = TextStyle::Small.resolve(ui.style());
    let (ink, fill) = (ui.visuals().text_color(), ui.visuals().window_fill);
    for (o, word) in WORDS {
        let galley = painter.layout_no_wrap(word.to_owned(), font.clone(), ink);
        let size = galley.size() + Vec2::splat(2.0 * PAD_PX);
        let cells = [0, 1].map(|k| (size[k] / cell_px[k]).ceil() as usize);
        let aspect = cell_px.map(f64::from);
        let Some(centre) = g.place(o, cells, aspect) else {
            continue;
        };
        let r = Rect::from_center_size(screen_from_cell(centre), size);
        painter.rect_filled(r, 2.0, fill);
        painter.galley(r.min + Vec2::splat(PAD_PX), galley, ink);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use BasinOutcome::{Converged, Fell, Walked};

    fn grid(rows: &[&str]) -> OutcomeGrid {
        // Row k of `rows` is θ index k; each character a θ̇ index.
        let n = [rows.len(), rows[0].len()];
        let cells = rows.iter().enumerate().flat_map(|(i, r)| {
            r.chars().enumerate().filter_map(move |(j, ch)| {
                let o = match ch {
                    'c' => Converged,
                    'w' => Walked,
                    'f' => Fell,
                    _ => return None,
                };
                Some(([i, j], o))
            })
        });
        OutcomeGrid::new(n, cells)
    }

    #[test]
    fn a_word_on_one_outcome_goes_to_its_middle() {
        let g = grid(&["ccccc", "ccccc", "ccccc"]);
        assert_eq!(g.place(Converged, [1, 3], [1.0, 1.0]), Some([1.0, 2.0]));
        assert_eq!(g.place(Converged, [3, 5], [1.0, 1.0]), Some([1.0, 2.0]));
        assert_eq!(g.place(Converged, [4, 1], [1.0, 1.0]), None, "too tall");
        assert_eq!(g.place(Fell, [1, 1], [1.0, 1.0]), None, "no such cell");
    }

    #[test]
    fn a_region_whose_mean_lies_outside_it_holds_its_word_inside() {
        // An L of "fall" round a "walk" corner: the mean of the L is in the corner.
        let g = grid(&["ffffff", "ffffff", "ffwwww", "ffwwww", "ffwwww"]);
        let at = g.place(Fell, [2, 2], [1.0, 1.0]).expect("room in the L");
        let [i, j] = at.map(|x| x as usize);
        for c in [[i, j], [i + 1, j], [i, j + 1], [i + 1, j + 1]] {
            assert_eq!(g.at(c), Some(Fell), "{at:?}");
        }
        assert!(g.place(Walked, [3, 4], [1.0, 1.0]).is_some());
        assert!(g.place(Walked, [4, 4], [1.0, 1.0]).is_none());
    }

    #[test]
    fn unscanned_cells_hold_no_word() {
        let g = grid(&["cc.cc", "cc.cc"]);
        assert_eq!(g.place(Converged, [2, 3], [1.0, 1.0]), None);
        assert!(g.place(Converged, [2, 2], [1.0, 1.0]).is_some());
    }

    // proptest is a native dev-dependency only.
    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        #[test]
        fn a_placed_block_holds_only_its_outcome(
            cells in proptest::collection::vec(0_u8..4, 24),
            ki in 1_usize..5,
            kj in 1_usize..7,
        ) {
            let n = [4, 6];
            let outcomes = [Some(Converged), Some(Walked), Some(Fell), None];
            let scanned = (0..24).filter_map(|k| {
                outcomes[usize::from(cells[k])].map(|o| ([k / 6, k % 6], o))
            });
            let g = OutcomeGrid::new(n, scanned);
            for (o, _) in WORDS {
                let fits = (0..=n[0].saturating_sub(ki)).any(|i| {
                    (0..=n[1].saturating_sub(kj)).any(|j| {
                        ki <= n[0] && kj <= n[1]
                            && (i..i + ki).all(|a| (j..j + kj).all(|b| g.at([a, b]) == Some(o)))
                    })
                });
                let placed = g.place(o, [ki, kj], [2.0, 1.0]);
                proptest::prop_assert_eq!(placed.is_some(), fits);
                if let Some(c) = placed {
                    let (i, j) = ((c[0] - 0.5 * (ki - 1) as f64) as usize, (c[1] - 0.5 * (kj - 1) as f64) as usize);
                    for a in i..i + ki {
                        for b in j..j + kj {
                            proptest::prop_assert_eq!(g.at([a, b]), Some(o));
                        }
                    }
                }
            }
        }
    }
}
