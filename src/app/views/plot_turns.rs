//! Which plot whose drawing is out of date may be drawn anew in a pass
//! ([`Turns`]): on a slow machine, where every frame brings new data to
//! every plot, a frame then lays out one plot instead of all of them.

/// Why a plot wants to be redrawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Turn {
    /// What it shows changed.
    NewData,
    /// Its data is the same, but its axes were sized by the drawing before.
    Settle,
}

/// Which out-of-date plot may be redrawn in this pass: one a pass, the one
/// out of date since the earliest pass among those that waited in the pass
/// before (so none waits for ever), or any that waited [`MOST_PASSES_LATE`].
/// A plot that only settles its axes goes when the turn is free and no plot
/// with new data waited in the pass before, or once it waited
/// [`SETTLE_PASSES_LATE`] (so while other plots take every turn, it waits
/// that long).
#[derive(Clone, Debug, Default)]
pub struct Turns {
    pass: u64,
    taken: bool,
    /// The earliest pass a plot with new data that waited in this pass has waited since.
    earliest_now: Option<u64>,
    /// The same, of the pass before.
    earliest_before: Option<u64>,
}

/// A plot is redrawn at the latest this many passes after its data changed.
pub const MOST_PASSES_LATE: u64 = 8;

/// A plot settles its axes at the latest this many passes after its last drawing.
pub const SETTLE_PASSES_LATE: u64 = 4 * MOST_PASSES_LATE;

impl Turns {
    /// True if the plot out of date since pass `since` for `why` is redrawn
    /// in `pass` (then no other is, unless it is overdue).
    pub fn next(&mut self, pass: u64, since: u64, why: Turn) -> bool {
        if pass != self.pass {
            self.earliest_before = self.earliest_now.take();
            self.taken = false;
            self.pass = pass;
        }
        let waited = pass.saturating_sub(since);
        let turn = match why {
            Turn::NewData => {
                let first = self.earliest_before.is_none_or(|e| since <= e);
                waited >= MOST_PASSES_LATE || (!self.taken && first)
            }
            Turn::Settle => {
                waited >= SETTLE_PASSES_LATE || (!self.taken && self.earliest_before.is_none())
            }
        };
        if turn {
            self.taken = true;
        } else if why == Turn::NewData {
            self.earliest_now = Some(self.earliest_now.map_or(since, |e| e.min(since)));
        }
        turn
    }

    /// [`Turns::next`] on `ctx`'s turns.
    pub fn take(ctx: &egui::Context, pass: u64, since: u64, why: Turn) -> bool {
        let id = egui::Id::unique("lcl_plot_turns");
        ctx.data_mut(|d| d.get_temp_mut_or_default::<Self>(id).next(pass, since, why))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Which of `waiting` (each plot's first out-of-date pass) are redrawn in `pass`.
    fn redrawn(t: &mut Turns, pass: u64, waiting: &[u64]) -> Vec<usize> {
        (waiting.iter().enumerate())
            .filter(|(_, since)| t.next(pass, **since, Turn::NewData))
            .map(|(i, _)| i)
            .collect()
    }

    #[test]
    fn one_plot_a_pass_the_longest_waiting_first() {
        let mut t = Turns::default();
        // Four plots out of date since pass 1: the first takes pass 1.
        assert_eq!(redrawn(&mut t, 1, &[1, 1, 1, 1]), [0]);
        // Plot 0 changes again at once; the others waited since 1 and go first, in turn.
        assert_eq!(redrawn(&mut t, 2, &[2, 1, 1, 1]), [1]);
        assert_eq!(redrawn(&mut t, 3, &[2, 3, 1, 1]), [2]);
        assert_eq!(redrawn(&mut t, 4, &[2, 3, 4, 1]), [3]);
        assert_eq!(redrawn(&mut t, 5, &[2, 3, 4, 5]), [0]);
    }

    #[test]
    fn a_plot_waits_at_most_most_passes_late() {
        let mut t = Turns::default();
        let late = MOST_PASSES_LATE;
        // Two plots out of date since pass 0: one a pass, until both are overdue.
        assert_eq!(redrawn(&mut t, late - 1, &[0, 0]), [0]);
        assert_eq!(redrawn(&mut t, late, &[0, 0]), [0, 1], "both: both overdue");
    }

    #[test]
    fn a_settling_plot_goes_after_those_with_new_data() {
        let mut t = Turns::default();
        // Pass 1: a plot with new data takes the turn; pass 2: one waited in
        // pass 1, so the settling plot waits though the turn is free.
        assert!(t.next(1, 1, Turn::NewData));
        assert!(!t.next(1, 1, Turn::NewData));
        assert!(!t.next(2, 2, Turn::Settle));
        assert!(t.next(2, 1, Turn::NewData));
        // Pass 3: nobody waited in pass 2 but the settling plot, which goes.
        assert!(t.next(3, 2, Turn::Settle));
        // However busy the others, it goes once it waited SETTLE_PASSES_LATE.
        let late = 2 + SETTLE_PASSES_LATE;
        assert!(t.next(late, late, Turn::NewData));
        assert!(!t.next(late, 3, Turn::Settle), "not yet overdue");
        assert!(t.next(late, 2, Turn::Settle), "overdue");
    }
}
