//! Where the basin words go: on their own cells, beside them, never on each other.

use super::grid::Placement;
use super::*;
use crate::synthesis::training::BasinOutcome;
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
    g.inside(o, size, [1.0, 1.0], &vec![false; 64 * 64])
}

/// The cells under a word at `p`, counted afresh from its corner.
fn under(p: &Placement) -> Vec<Cell> {
    let corner = |k: usize| p.centre[k] - 0.5 * (p.size[k] as f64 - 1.0);
    let (i0, j0) = (corner(0) as usize, corner(1) as usize);
    let mut cells = Vec::new();
    for di in 0..p.size[0] {
        for dj in 0..p.size[1] {
            cells.push([i0 + di, j0 + dj]);
        }
    }
    cells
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
    let [c, _, f] = g.place_words([[2, 2], [1, 1], [2, 2]], [1.0, 1.0], &[]);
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

#[test]
fn no_word_covers_the_cells_kept_clear() {
    let g = grid(&["ffff", "ffff", "ffff"]);
    let clear = [[1, 1], [1, 2]];
    let [_, _, f] = g.place_words([[1, 1], [1, 1], [1, 2]], [1.0, 1.0], &clear);
    let f = f.expect("room beside the clear cells");
    assert!(under(&f).iter().all(|c| !clear.contains(c)), "{f:?}");
}

#[test]
fn a_word_beside_its_cells_goes_on_the_most_common_other_outcome() {
    // Walk is scattered; converge is a small patch: "walk" goes on fall.
    let g = grid(&[
        "ffffffff", "fcwfffff", "fccfffff", "ffffwfff", "ffffffff", "ffffffff",
    ]);
    let [_, w, _] = g.place_words([[2, 2], [2, 2], [1, 1]], [1.0, 1.0], &[]);
    let w = w.expect("beside");
    assert!(under(&w).iter().all(|c| g.at(*c) == Some(Fell)), "{w:?}");
    assert_eq!(g.at(w.leader_to.expect("a leader")), Some(Walked));
}

/// A small generator (xorshift), so the property runs on every target.
fn grids() -> impl Iterator<Item = (OutcomeGrid, [Cell; 3], Vec<Cell>)> {
    let mut x: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move |m: u64| {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x % m) as usize
    };
    (0..400).map(move |_| {
        let outcomes = [Some(Converged), Some(Walked), Some(Fell), None];
        let cells: Vec<_> = (0..24).map(|_| outcomes[next(4)]).collect();
        let scanned = (0..24).filter_map(|k| cells[k].map(|o| ([k / 6, k % 6], o)));
        let sizes = [0; 3].map(|_| [1 + next(4), 1 + next(6)]);
        let clear = (0..next(3)).map(|_| [next(5), next(7)]).collect();
        (OutcomeGrid::new([4, 6], scanned), sizes, clear)
    })
}

#[test]
fn placed_words_hold_their_rules() {
    for (g, sizes, clear) in grids() {
        let placed = g.place_words(sizes, [2.0, 1.0], &clear);
        let mut seen: Vec<Cell> = clear.clone();
        for (k, (o, _)) in WORDS.iter().enumerate() {
            let [ki, kj] = sizes[k];
            let fits = (0..=4_usize.saturating_sub(ki)).any(|i| {
                (0..=6_usize.saturating_sub(kj)).any(|j| {
                    ki <= 4
                        && kj <= 6
                        && (i..i + ki).all(|a| {
                            (j..j + kj)
                                .all(|b| g.at([a, b]) == Some(*o) && !clear.contains(&[a, b]))
                        })
                })
            });
            let Some(p) = placed[k] else {
                // Room on its own cells is always used (room beside them may not be).
                assert!(
                    !fits,
                    "{o:?} has room on its cells: {g:?} {sizes:?} {clear:?}"
                );
                continue;
            };
            let cells = under(&p);
            assert_eq!(cells, p.cells().collect::<Vec<_>>());
            assert_eq!(cells.len(), ki * kj);
            assert!(
                cells.iter().all(|c| !seen.contains(c)),
                "{o:?} overlaps: {p:?} {seen:?}"
            );
            let kinds: Vec<_> = cells.iter().map(|c| g.at(*c)).collect();
            assert!(
                kinds.iter().all(|x| x.is_some() && *x == kinds[0]),
                "{kinds:?}"
            );
            match p.leader_to {
                None => assert_eq!(kinds[0], Some(*o)),
                Some(to) => {
                    assert!(!fits, "{o:?} beside its cells though they have room");
                    assert_ne!(kinds[0], Some(*o));
                    assert_eq!(g.at(to), Some(*o));
                }
            }
            seen.extend(cells);
        }
    }
}
