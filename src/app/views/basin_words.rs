//! Words on the basin map's regions, "converge", "walk" and "fall" as its
//! key names them, so the map does not tell by colour alone what the cells
//! did (WCAG 2.1, 1.4.1). A word goes on its own outcome's cells where they
//! have room for it, else beside them with a leader to its nearest cell.

use egui::{Painter, Pos2, Rect, Stroke, TextStyle, Ui, Vec2};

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

    /// The mean cell of `o`, in cell indices; none if no cell did `o`.
    pub fn mean(&self, o: BasinOutcome) -> Option<[f64; 2]> {
        let cells = self.cells_of(o);
        let count = cells.clone().count();
        let sum = cells.fold([0.0, 0.0], |m, [i, j]| [m[0] + i as f64, m[1] + j as f64]);
        (count > 0).then(|| sum.map(|x| x / count as f64))
    }

    /// The cell of `o` nearest `from` (cell indices, a cell `aspect` wide and tall).
    pub fn nearest(&self, o: BasinOutcome, from: [f64; 2], aspect: [f64; 2]) -> Option<Cell> {
        let d = |c: &Cell| distance([c[0] as f64, c[1] as f64], from, aspect);
        self.cells_of(o).min_by(|a, b| d(a).total_cmp(&d(b)))
    }

    fn cells_of(&self, o: BasinOutcome) -> impl Iterator<Item = Cell> + Clone + '_ {
        let nj = self.n[1];
        (self.cells.iter().enumerate())
            .filter(move |(_, c)| **c == Some(o))
            .map(move |(k, _)| [k / nj, k % nj])
    }

    /// The centre, in cell indices, of the block of `size` cells all of
    /// which pass `fits`, nearest `target` (a cell `aspect` wide and tall);
    /// none if no block does.
    pub fn block(
        &self,
        size: Cell,
        aspect: [f64; 2],
        target: [f64; 2],
        fits: impl Fn(Cell) -> bool,
    ) -> Option<[f64; 2]> {
        let [ni, nj] = self.n;
        let [ki, kj] = size;
        if ki == 0 || kj == 0 || ki > ni || kj > nj {
            return None;
        }
        // sums[(i, j)]: the cells that fit with index below (i, j), a summed-area table.
        let w = nj + 1;
        let mut sums = vec![0_usize; (ni + 1) * w];
        for i in 0..ni {
            for j in 0..nj {
                let here = usize::from(fits([i, j]));
                sums[(i + 1) * w + j + 1] =
                    here + sums[i * w + j + 1] + sums[(i + 1) * w + j] - sums[i * w + j];
            }
        }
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
                let d = distance(centre, target, aspect);
                if best.is_none_or(|(_, b)| d < b) {
                    best = Some((centre, d));
                }
            }
        }
        best.map(|(c, _)| c)
    }

    /// Where each of [`WORDS`] goes, a word `sizes[k]` cells wide and tall
    /// (cells `aspect` wide and tall): on its own cells, as far from the
    /// others as it can be; else, with a leader to its nearest cell, on the
    /// cells of one other outcome nearest its mean; never on another word.
    pub fn place_words(&self, sizes: [Cell; 3], aspect: [f64; 2]) -> [Option<Placement>; 3] {
        let mut taken = vec![false; self.cells.len()];
        let mut placed = [None; 3];
        for (k, (o, _)) in WORDS.iter().enumerate() {
            placed[k] = self.inside(*o, sizes[k], aspect).map(|centre| Placement {
                centre,
                size: sizes[k],
                leader_to: None,
            });
        }
        for p in placed.iter().flatten() {
            self.take(&mut taken, p);
        }
        for (k, (o, _)) in WORDS.iter().enumerate() {
            if placed[k].is_some() {
                continue;
            }
            placed[k] = self.beside(*o, sizes[k], aspect, &taken);
            if let Some(p) = &placed[k] {
                self.take(&mut taken, p);
            }
        }
        placed
    }

    /// A block of `o`'s cells for a word of `size`, with the widest margin of
    /// `o`'s cells round it that any block has.
    fn inside(&self, o: BasinOutcome, size: Cell, aspect: [f64; 2]) -> Option<[f64; 2]> {
        let target = self.mean(o)?;
        let mine = |c: Cell| self.at(c) == Some(o);
        let mut best = self.block(size, aspect, target, mine)?;
        for m in 1.. {
            // A margin of m cells across, as many px up and down.
            let mj = (m as f64 * aspect[0] / aspect[1]).round() as usize;
            let grown = [size[0] + 2 * m, size[1] + 2 * mj];
            match self.block(grown, aspect, target, mine) {
                Some(c) => best = c,
                None => break,
            }
        }
        Some(best)
    }

    /// A block of one other outcome's free cells nearest `o`'s mean, with a
    /// leader from it to `o`'s nearest cell.
    fn beside(
        &self,
        o: BasinOutcome,
        size: Cell,
        aspect: [f64; 2],
        taken: &[bool],
    ) -> Option<Placement> {
        let target = self.mean(o)?;
        let free = |c: Cell, p| self.at(c) == Some(p) && !taken[c[0] * self.n[1] + c[1]];
        let centre = (WORDS.iter())
            .filter(|(p, _)| *p != o)
            .filter_map(|(p, _)| self.block(size, aspect, target, |c| free(c, *p)))
            .min_by(|a, b| {
                let d = |c: &[f64; 2]| distance(*c, target, aspect);
                d(a).total_cmp(&d(b))
            })?;
        let leader_to = self.nearest(o, centre, aspect);
        Some(Placement {
            centre,
            size,
            leader_to,
        })
    }

    /// Marks the cells under `p` taken.
    fn take(&self, taken: &mut [bool], p: &Placement) {
        let first = |k: usize| (p.centre[k] - 0.5 * (p.size[k] - 1) as f64).round() as usize;
        let [i0, j0] = [first(0), first(1)];
        for i in i0..(i0 + p.size[0]).min(self.n[0]) {
            for j in j0..(j0 + p.size[1]).min(self.n[1]) {
                taken[i * self.n[1] + j] = true;
            }
        }
    }
}

/// Where a word goes: its block's centre and size, in cells, and the cell
/// its leader points to, if it is not on its own cells.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    pub centre: [f64; 2],
    pub size: Cell,
    pub leader_to: Option<Cell>,
}

/// The distance from `a` to `b` (cell indices) with a cell `aspect` wide and tall.
fn distance(a: [f64; 2], b: [f64; 2], aspect: [f64; 2]) -> f64 {
    ((a[0] - b[0]) * aspect[0]).hypot((a[1] - b[1]) * aspect[1])
}

/// Paints each outcome's word in small text on the window's fill (text and
/// fill as the theme's, 4.5 : 1) where [`OutcomeGrid::place_words`] puts it,
/// a leader haloed in the fill; a cell is `cell_px` wide and tall on screen.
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
    let galleys = WORDS.map(|(_, word)| painter.layout_no_wrap(word.to_owned(), font.clone(), ink));
    let boxes = galleys
        .each_ref()
        .map(|g| g.size() + Vec2::splat(2.0 * PAD_PX));
    let sizes = boxes.map(|b| [0, 1].map(|k| (b[k] / cell_px[k]).ceil() as usize));
    let placed = g.place_words(sizes, cell_px.map(f64::from));
    for ((galley, size), p) in galleys.into_iter().zip(boxes).zip(placed) {
        let Some(p) = p else { continue };
        let r = Rect::from_center_size(screen_from_cell(p.centre), size);
        if let Some([i, j]) = p.leader_to {
            let to = screen_from_cell([i as f64, j as f64]);
            let from = r.clamp(to);
            painter.line_segment([from, to], Stroke::new(3.0, fill));
            painter.line_segment([from, to], Stroke::new(1.0, ink));
            painter.circle_filled(to, 2.0, ink);
        }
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

    fn place(g: &OutcomeGrid, o: BasinOutcome, size: Cell) -> Option<[f64; 2]> {
        g.inside(o, size, [1.0, 1.0])
    }

    /// The cells under a word at `p`.
    fn under(p: &Placement) -> Vec<Cell> {
        let first = |k: usize| (p.centre[k] - 0.5 * (p.size[k] - 1) as f64).round() as usize;
        let (i0, j0) = (first(0), first(1));
        (i0..i0 + p.size[0])
            .flat_map(|i| (j0..j0 + p.size[1]).map(move |j| [i, j]))
            .collect()
    }

    #[test]
    fn a_word_on_one_outcome_goes_to_its_middle() {
        let g = grid(&["ccccc", "ccccc", "ccccc"]);
        assert_eq!(place(&g, Converged, [1, 3]), Some([1.0, 2.0]));
        assert_eq!(place(&g, Converged, [3, 5]), Some([1.0, 2.0]));
        assert_eq!(place(&g, Converged, [4, 1]), None, "too tall");
        assert_eq!(place(&g, Fell, [1, 1]), None, "no such cell");
    }

    #[test]
    fn a_region_whose_mean_lies_outside_it_holds_its_word_inside() {
        // An L of "fall" round a "walk" corner: the mean of the L is in the corner.
        let g = grid(&["ffffff", "ffffff", "ffwwww", "ffwwww", "ffwwww"]);
        let at = place(&g, Fell, [2, 2]).expect("room in the L");
        let [i, j] = at.map(|x| x as usize);
        for c in [[i, j], [i + 1, j], [i, j + 1], [i + 1, j + 1]] {
            assert_eq!(g.at(c), Some(Fell), "{at:?}");
        }
        assert!(place(&g, Walked, [3, 4]).is_some());
        assert!(place(&g, Walked, [4, 4]).is_none());
    }

    #[test]
    fn a_word_keeps_a_margin_from_other_cells() {
        // Fall round one converged cell at its mean: the word keeps a cell off it.
        let rows = [
            "fffffff", "fffffff", "fffffff", "fffcfff", "fffffff", "fffffff", "fffffff",
        ];
        let g = grid(&rows);
        let at = place(&g, Fell, [1, 1]).expect("room");
        let d = (at[0] - 3.0).abs().max((at[1] - 3.0).abs());
        assert_eq!(
            d, 2.0,
            "{at:?}: a margin of one cell, as near the mean as that allows"
        );
        let next_to_mean = g.block([1, 1], [1.0, 1.0], [3.0, 3.0], |c| g.at(c) == Some(Fell));
        assert_eq!(
            next_to_mean.map(|c| (c[0] - 3.0).abs().max((c[1] - 3.0).abs())),
            Some(1.0)
        );
    }

    #[test]
    fn a_thin_band_gets_its_word_beside_it_with_a_leader() {
        let g = grid(&[
            "fffffff", "fffffff", "ccccccc", "fffffff", "fffffff", "fffffff",
        ]);
        let [c, _, f] = g.place_words([[2, 2], [1, 1], [2, 2]], [1.0, 1.0]);
        let (c, f) = (c.expect("beside"), f.expect("inside"));
        let to = c.leader_to.expect("a leader");
        assert_eq!(g.at(to), Some(Converged));
        assert!(under(&c).iter().all(|x| g.at(*x) == Some(Fell)));
        assert!(
            under(&f).iter().all(|x| !under(&c).contains(x)),
            "{c:?} {f:?}"
        );
    }

    #[test]
    fn unscanned_cells_hold_no_word() {
        let g = grid(&["cc.cc", "cc.cc"]);
        assert_eq!(place(&g, Converged, [2, 3]), None);
        assert!(place(&g, Converged, [2, 2]).is_some());
    }

    // proptest is a native dev-dependency only.
    #[cfg(not(target_arch = "wasm32"))]
    proptest::proptest! {
        #[test]
        fn placed_words_hold_their_rules(
            cells in proptest::collection::vec(0_u8..4, 24),
            sizes in proptest::collection::vec((1_usize..5, 1_usize..7), 3),
        ) {
            let n = [4, 6];
            let outcomes = [Some(Converged), Some(Walked), Some(Fell), None];
            let scanned = (0..24).filter_map(|k| {
                outcomes[usize::from(cells[k])].map(|o| ([k / 6, k % 6], o))
            });
            let g = OutcomeGrid::new(n, scanned);
            let sizes = [0, 1, 2].map(|k| [sizes[k].0, sizes[k].1]);
            let placed = g.place_words(sizes, [2.0, 1.0]);
            let mut seen: Vec<Cell> = Vec::new();
            for (k, (o, _)) in WORDS.iter().enumerate() {
                let [ki, kj] = sizes[k];
                let fits = (0..=n[0].saturating_sub(ki)).any(|i| {
                    (0..=n[1].saturating_sub(kj)).any(|j| {
                        ki <= n[0] && kj <= n[1]
                            && (i..i + ki).all(|a| (j..j + kj).all(|b| g.at([a, b]) == Some(*o)))
                    })
                });
                let Some(p) = placed[k] else {
                    proptest::prop_assert!(!fits, "{o:?} has room on its cells");
                    continue;
                };
                let cells = under(&p);
                proptest::prop_assert_eq!(cells.len(), ki * kj);
                proptest::prop_assert!(cells.iter().all(|c| !seen.contains(c)), "words overlap");
                let kinds: Vec<_> = cells.iter().map(|c| g.at(*c)).collect();
                proptest::prop_assert!(kinds.iter().all(|x| x.is_some() && *x == kinds[0]));
                match p.leader_to {
                    None => proptest::prop_assert!(kinds[0] == Some(*o)),
                    Some(to) => {
                        proptest::prop_assert!(!fits, "{o:?} beside its cells though they have room");
                        proptest::prop_assert!(kinds[0] != Some(*o));
                        proptest::prop_assert_eq!(g.at(to), Some(*o));
                    }
                }
                seen.extend(cells);
            }
        }
    }
}
