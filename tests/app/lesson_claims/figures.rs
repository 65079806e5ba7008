//! Every figure the lessons show belongs to a claim: in a lesson's texts,
//! in the tooltips the lessons own (their string literals), and in the
//! teachers' misconceptions (the refuted statements' truths). A figure is
//! covered by a claim's words that contain it, or by a word of
//! [`NOT_MEASURED`] (names, settings and the page's own rules).

use limit_cycle_lab::app::lessons::claims::Place;
use limit_cycle_lab::app::lessons::refuted::{REFUTED, normalized};
use limit_cycle_lab::app::lessons::{LESSONS, all_claims};

use super::literals;
use super::{TOOLTIPS, lesson_text, read};

/// Words with figures that are not measurements: names, definitions of the
/// page's own rules, and citations.
const NOT_MEASURED: &[&str] = &[
    // Names and notation.
    "x0",
    "x_k+1",
    "θ_k+1",
    "φ = 2θ",
    "φ₀ = 2θ₀",
    "(1 − size)",
    "ε_i j_i / σ j_i",
    "|λ(∂p/∂x)| < 1",
    "|x_k − x*|^{1/k}",
    "2-d slice",
    "3-d section",
    "is 4-d",
    "τ_θ",
    "τ_φ",
    "m_f → 0",
    "r_step",
    "e = 0",
    "1-1-1",
    "1-1-2",
    // Citations and cross-references.
    "fig. 2",
    "fig. 3",
    "figure 2",
    "eq. 4",
    "eq. 15",
    "eq. 18",
    "eq. b-18",
    "section 2.2",
    "section 2",
    "section 3",
    "section 4.2",
    "section 5.2",
    "section 5.3",
    "section 6.1",
    "table 1",
    "garcia et al. 1998",
    "asano & yamakita 2001",
    "appendix d",
    "algorithm 2",
    "lesson 3",
    "(next lesson)",
    "section 2 and 4.2",
    "section 4.1",
    "garcia et al. report ≈ 0.015 for m_f → 0",
    // Settings a text asks for or names, and the page's own rules.
    "rtol 1e-3",
    "step 0",
    "(1 − mag)",
    "earned 0",
    "earns 0",
    "no period ≤ 8",
    "flat ground (γ = 0)",
    "0.010 rad",
    "two and a half times steeper",
    "σ² = 1e-8",
    "over 30 steps on flat ground",
    "takes 20 steps",
    "take 10 steps on flat ground",
    "(0.01 kg)",
    "m_h = 1 kg",
    "?lesson=2 opens lesson 3 (lessons are numbered from 0 in links and scripts)",
    "?workers=0",
    "workers=0…8",
    "slope down / up by 0.0005 rad",
    "draw them ×10",
    // The model's parameters in every teacher's note (checked as lesson 1's claim).
    "1 kg",
    "1 g",
    "1 m",
    "g = 10 m/s²",
];

/// Byte ranges of the number tokens in `text`.
pub fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        if b[i].is_ascii_digit()
            && (i == 0 || !b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'e')
        {
            let start = i;
            while i < b.len()
                && (b[i].is_ascii_digit()
                    || (b[i] == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit))
                    || (b[i] == b'e'
                        && b.get(i + 1)
                            .is_some_and(|c| c.is_ascii_digit() || *c == b'-')))
            {
                i += if b[i] == b'e' && b[i + 1] == b'-' {
                    2
                } else {
                    1
                };
            }
            out.push((start, i));
        }
        i += 1;
    }
    out
}

/// Byte ranges where `needle` occurs in `text`.
fn occurrences(text: &str, needle: &str) -> Vec<(usize, usize)> {
    text.match_indices(needle)
        .map(|(i, m)| (i, i + m.len()))
        .collect()
}

/// The figures of `text` (byte ranges) that none of `words` (nor [`NOT_MEASURED`]) covers.
fn uncovered(text: &str, words: impl Iterator<Item = String>) -> Vec<(usize, usize)> {
    let words = words.chain(NOT_MEASURED.iter().map(|w| normalized(w)));
    let covered: Vec<(usize, usize)> = words.flat_map(|w| occurrences(text, &w)).collect();
    numbers(text)
        .into_iter()
        .filter(|(a, b)| !covered.iter().any(|(s, e)| s <= a && b <= e))
        .collect()
}

/// The figure at `a..b` of `text` with 30 characters either side.
fn context(text: &str, (a, b): (usize, usize)) -> String {
    let from = text[..a].char_indices().rev().nth(30).map_or(0, |(i, _)| i);
    let to = text[b..]
        .char_indices()
        .nth(30)
        .map_or(text.len(), |(i, _)| b + i);
    format!("…{}…", &text[from..to])
}

/// The figures of `text` that none of `words` covers, each in context.
fn bare(text: &str, words: impl Iterator<Item = String>) -> Vec<String> {
    uncovered(text, words)
        .into_iter()
        .map(|r| context(text, r))
        .collect()
}

/// The normalized words of every claim written at `place`.
fn words_at(place: Place) -> impl Iterator<Item = String> {
    all_claims()
        .filter(move |c| c.place == place)
        .flat_map(|c| c.words.iter().map(|w| normalized(w)))
}

#[test]
fn every_figure_in_a_lesson_belongs_to_a_claim() {
    let mut found = Vec::new();
    for lesson in &LESSONS {
        let text = lesson_text(lesson.id);
        for b in bare(&text, words_at(Place::Lesson(lesson.id))) {
            found.push(format!("{}: {b}", lesson.id));
        }
    }
    assert!(
        found.is_empty(),
        "figures without a claim:\n{}",
        found.join("\n")
    );
}

#[test]
fn every_figure_in_a_tooltip_belongs_to_a_claim() {
    let mut found = Vec::new();
    for path in TOOLTIPS {
        for literal in literals::shown(&read(path)) {
            let text = normalized(&literal);
            for b in bare(&text, words_at(Place::Source(path))) {
                found.push(format!("{path}: {b}"));
            }
        }
    }
    assert!(
        found.is_empty(),
        "figures without a claim:\n{}",
        found.join("\n")
    );
}

#[test]
fn every_figure_in_a_misconception_belongs_to_a_claim() {
    // A truth's figure is covered when a claim's words anywhere state the same figure.
    let claimed: Vec<String> = all_claims()
        .flat_map(|c| c.words.iter().map(|w| normalized(w)))
        .flat_map(|w| {
            let tokens: Vec<String> = numbers(&w)
                .iter()
                .map(|(a, b)| w[*a..*b].to_owned())
                .collect();
            tokens
        })
        .collect();
    let mut found = Vec::new();
    for r in REFUTED {
        let text = normalized(r.truth);
        for range in uncovered(&text, std::iter::empty()) {
            if !claimed.iter().any(|t| *t == text[range.0..range.1]) {
                found.push(format!("{:?}: {}", r.said, context(&text, range)));
            }
        }
    }
    assert!(
        found.is_empty(),
        "figures without a claim:\n{}",
        found.join("\n")
    );
}
