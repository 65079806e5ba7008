//! Figures shown at a readable rate: one that changes with every learning
//! iteration, many times a second, cannot be read. It is refreshed at most
//! every [`SHOWN_EVERY_MS`].

/// Shortest time between two refreshes of a shown figure, ms.
pub const SHOWN_EVERY_MS: f64 = 250.0;

/// The value on screen and when it was taken.
#[derive(Clone, Debug, Default)]
pub struct Shown<T> {
    value: Option<T>,
    at_ms: f64,
}

impl<T: Clone + PartialEq> Shown<T> {
    /// Takes `latest` at once (when it stopped changing, it is the one to read).
    pub fn take(&mut self, latest: T, now_ms: f64) -> T {
        self.value = Some(latest.clone());
        self.at_ms = now_ms;
        latest
    }

    /// Takes `latest` if the shown value is at least [`SHOWN_EVERY_MS`] old
    /// (or there is none); returns the value to show, and how many ms until
    /// `latest` is due when the one shown differs from it (for a repaint then).
    pub fn refresh(&mut self, latest: T, now_ms: f64) -> (T, Option<f64>) {
        let age = now_ms - self.at_ms;
        // A clock that went backwards (or NaN) refreshes at once.
        let fresh = (0.0..SHOWN_EVERY_MS).contains(&age);
        match &self.value {
            Some(shown) if fresh => {
                let wait = (*shown != latest).then_some(SHOWN_EVERY_MS - age);
                (shown.clone(), wait)
            }
            _ => (self.take(latest, now_ms), None),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refreshes_at_most_every_interval_and_says_when_the_latest_is_due() {
        let mut s = Shown::default();
        assert_eq!(s.refresh(1, 1000.0), (1, None));
        assert_eq!(s.refresh(2, 1100.0), (1, Some(150.0)));
        assert_eq!(s.refresh(1, 1200.0), (1, None));
        assert_eq!(s.refresh(3, 1000.0 + SHOWN_EVERY_MS), (3, None));
        // A clock that went backwards takes the latest at once.
        assert_eq!(s.refresh(4, 10.0), (4, None));
        assert_eq!(s.refresh(5, f64::NAN), (5, None));
        // Taken at once, and fresh from then on.
        assert_eq!(s.take(6, 2000.0), 6);
        assert_eq!(s.refresh(7, 2100.0), (6, Some(150.0)));
    }
}
