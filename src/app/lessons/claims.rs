//! Every checkable statement the lessons make, held as data beside the
//! texts: where it is written, the words that carry it, and a typed check
//! with its numbers. `tests/lesson_claims.rs` runs each check against the
//! core (and the page's own logic where a claim is about the page) and
//! asserts that its words appear where the claim says. A statement without
//! a check is not written. The lists are in `claims_walking.rs` (lessons 1
//! to 4) and `claims_control.rs` (lessons 5 to 7); [`super::all_claims`]
//! gives them all.

pub use super::claim_property::Property;
pub use super::claim_quantity::{Part, Quantity};

/// Where a claim is written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Place {
    /// In a lesson's texts ([`super::Lesson::texts`]), by its id.
    Lesson(&'static str),
    /// In a source file of the repository (a tooltip, the global teacher notes).
    Source(&'static str),
}

/// A checkable statement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Claim {
    /// Where it is written.
    pub place: Place,
    /// Words that appear there, each of them, as written.
    pub words: &'static [&'static str],
    /// What the simulation must show.
    pub check: Check,
}

/// What a claim asserts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Check {
    /// A measured number lies in `[lo, hi]`: the range the text's rounded figure stands for.
    Value(Quantity, [f64; 2]),
    /// A property holds.
    Holds(Property),
}
