//! The basin map's cells by outcome, and where each outcome's word goes on
//! them (summed-area tables over the 21 × 61 grid, a few thousand visits).

use super::{Cell, WORDS};
use crate::synthesis::training::BasinOutcome;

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
    /// (cells `aspect` wide and tall), off the cells `clear`: on its own
    /// cells, as far from the others as it can be; else on the free cells of
    /// the most common other outcome nearest its mean, with a leader to its
    /// nearest cell; never on another word.
    pub fn place_words(
        &self,
        sizes: [Cell; 3],
        aspect: [f64; 2],
        clear: &[Cell],
    ) -> [Option<Placement>; 3] {
        let mut taken = vec![false; self.cells.len()];
        for c in clear
            .iter()
            .filter(|c| c[0] < self.n[0] && c[1] < self.n[1])
        {
            taken[c[0] * self.n[1] + c[1]] = true;
        }
        let mut placed = [None; 3];
        for (k, (o, _)) in WORDS.iter().enumerate() {
            placed[k] = self
                .inside(*o, sizes[k], aspect, &taken)
                .map(|centre| Placement {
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

    /// A block of `o`'s free cells for a word of `size`, with the widest
    /// margin of `o`'s free cells round it that any block has.
    pub(super) fn inside(
        &self,
        o: BasinOutcome,
        size: Cell,
        aspect: [f64; 2],
        taken: &[bool],
    ) -> Option<[f64; 2]> {
        let target = self.mean(o)?;
        let mine = |c: Cell| self.at(c) == Some(o) && !taken[c[0] * self.n[1] + c[1]];
        let mut best = self.block(size, aspect, target, mine)?;
        for m in 1..self.n[0] {
            // A margin of m cells across, as many px up and down.
            let mj = ((m as f64 * aspect[0] / aspect[1]).round() as usize).min(self.n[1]);
            let grown = [size[0] + 2 * m, size[1] + 2 * mj];
            match self.block(grown, aspect, target, mine) {
                Some(c) => best = c,
                None => break,
            }
        }
        Some(best)
    }

    /// A block of the free cells of the most common outcome but `o` nearest
    /// `o`'s mean, with a leader from it to `o`'s nearest cell.
    fn beside(
        &self,
        o: BasinOutcome,
        size: Cell,
        aspect: [f64; 2],
        taken: &[bool],
    ) -> Option<Placement> {
        let target = self.mean(o)?;
        let (other, _) = (WORDS.iter())
            .filter(|(p, _)| *p != o)
            .max_by_key(|(p, _)| self.cells_of(*p).count())?;
        let free = |c: Cell| self.at(c) == Some(*other) && !taken[c[0] * self.n[1] + c[1]];
        let centre = self.block(size, aspect, target, free)?;
        let leader_to = self.nearest(o, centre, aspect);
        Some(Placement {
            centre,
            size,
            leader_to,
        })
    }

    /// Marks the cells under `p` taken.
    fn take(&self, taken: &mut [bool], p: &Placement) {
        for [i, j] in p.cells().filter(|c| c[0] < self.n[0] && c[1] < self.n[1]) {
            taken[i * self.n[1] + j] = true;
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

impl Placement {
    /// The cells under the word.
    pub fn cells(&self) -> impl Iterator<Item = Cell> + use<> {
        let first = |k: usize| (self.centre[k] - 0.5 * (self.size[k] - 1) as f64).round() as usize;
        let ([i0, j0], [ki, kj]) = ([first(0), first(1)], self.size);
        (i0..i0 + ki).flat_map(move |i| (j0..j0 + kj).map(move |j| [i, j]))
    }
}

/// The distance from `a` to `b` (cell indices) with a cell `aspect` wide and tall.
fn distance(a: [f64; 2], b: [f64; 2], aspect: [f64; 2]) -> f64 {
    ((a[0] - b[0]) * aspect[0]).hypot((a[1] - b[1]) * aspect[1])
}
