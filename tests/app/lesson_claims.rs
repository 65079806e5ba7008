//! The lessons teach only what the simulation shows: every claim held
//! beside the lesson texts (`app::lessons::claims`) is checked against the
//! core (and the page's logic where it is about the page), its words appear
//! where it says, every figure in a lesson belongs to a claim, and none of
//! the refuted statements (`app::lessons::refuted`) comes back in a lesson,
//! a question, a teacher's note, a tooltip or a doc the lessons own.

#[path = "lesson_claims/fixtures.rs"]
mod fixtures;
#[path = "lesson_claims/measure.rs"]
mod measure;
#[path = "lesson_claims/properties.rs"]
mod properties;

use limit_cycle_lab::app::lessons::claims::{Check, Place};
use limit_cycle_lab::app::lessons::refuted::{self, REFUTED, normalized};
use limit_cycle_lab::app::lessons::{LESSONS, MAX_CHOICES, all_claims};

/// The files whose texts and docs the lessons own (besides `src/app/lessons/`).
const SOURCES: &[&str] = &[
    "src/app/update/lessons.rs",
    "src/control/pf_budget.rs",
    "src/app/views/stride_plots.rs",
    "src/app/views/return_map.rs",
    "src/app/views/help.rs",
    "src/app/views/basin_plot.rs",
    "src/app/panels/help.rs",
    "src/app/panels/overlays.rs",
    "src/app/panels/lesson.rs",
    "README.md",
];

fn read(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Every owned file: the lessons' sources (the refuted list itself aside) and [`SOURCES`].
fn owned_files() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/app/lessons");
    let mut paths: Vec<String> = std::fs::read_dir(&dir)
        .expect("src/app/lessons")
        .map(|e| {
            format!(
                "src/app/lessons/{}",
                e.expect("entry").file_name().to_string_lossy()
            )
        })
        .filter(|p| !p.ends_with("refuted.rs"))
        .collect();
    paths.sort();
    paths.extend(SOURCES.iter().map(|s| (*s).to_owned()));
    paths
        .into_iter()
        .map(|p| (read(&p), p))
        .map(|(t, p)| (p, t))
        .collect()
}

fn lesson_text(id: &str) -> String {
    let lesson = LESSONS
        .iter()
        .find(|l| l.id == id)
        .unwrap_or_else(|| panic!("no lesson {id}"));
    normalized(&lesson.texts().join("\n"))
}

fn place_text(place: Place) -> String {
    match place {
        Place::Lesson(id) => lesson_text(id),
        Place::Source(path) => normalized(&read(path)),
    }
}

#[test]
fn every_claim_holds_in_the_simulation() {
    let mut failed = Vec::new();
    let mut n = 0;
    for c in all_claims() {
        n += 1;
        let outcome = match &c.check {
            Check::Value(q, [lo, hi]) => match measure::measure(q) {
                Ok(v) if (*lo..=*hi).contains(&v) => Ok(()),
                Ok(v) => Err(format!("measured {v:e}, not in [{lo:e}, {hi:e}]")),
                Err(e) => Err(e),
            },
            Check::Holds(p) => properties::check(p),
        };
        if let Err(e) = outcome {
            failed.push(format!("{:?} {:?}: {e}", c.place, c.words.first()));
        }
    }
    assert!(n >= 100, "only {n} claims");
    assert!(
        failed.is_empty(),
        "{} of {n} claims fail:\n{}",
        failed.len(),
        failed.join("\n")
    );
}

#[test]
fn every_claims_words_appear_where_it_says() {
    let mut missing = Vec::new();
    for c in all_claims() {
        let text = place_text(c.place);
        for w in c.words {
            if !text.contains(&normalized(w)) {
                missing.push(format!("{:?}: {w:?}", c.place));
            }
        }
    }
    assert!(
        missing.is_empty(),
        "words not found:\n{}",
        missing.join("\n")
    );
}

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
    "2-d slice",
    "4-d state space",
    // Citations and cross-references.
    "fig. 2",
    "eq. 15",
    "lesson 3",
    "(next lesson)",
    // Settings a text asks for or names, and the page's own rules.
    "rtol 1e-3",
    "0.010 rad",
    "two and a half times steeper",
    "σ² = 1e-8",
    "over 30 steps on flat ground",
    "takes 20 steps",
    "take 10 steps on flat ground",
    // The model's parameters in every teacher's note (checked as lesson 1's claim).
    "1 kg",
    "1 g",
    "1 m",
];

/// Byte ranges of the number tokens in `text`.
fn numbers(text: &str) -> Vec<(usize, usize)> {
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

#[test]
fn every_figure_in_a_lesson_belongs_to_a_claim() {
    let mut bare = Vec::new();
    for lesson in &LESSONS {
        let text = lesson_text(lesson.id);
        let words = all_claims()
            .filter(|c| c.place == Place::Lesson(lesson.id))
            .flat_map(|c| c.words.iter().map(|w| normalized(w)))
            .chain(NOT_MEASURED.iter().map(|w| normalized(w)));
        let covered: Vec<(usize, usize)> = words.flat_map(|w| occurrences(&text, &w)).collect();
        for (a, b) in numbers(&text) {
            if !covered.iter().any(|(s, e)| *s <= a && b <= *e) {
                let from = text[..a].char_indices().rev().nth(30).map_or(0, |(i, _)| i);
                let to = text[b..]
                    .char_indices()
                    .nth(30)
                    .map_or(text.len(), |(i, _)| b + i);
                bare.push(format!("{}: …{}…", lesson.id, &text[from..to]));
            }
        }
    }
    assert!(
        bare.is_empty(),
        "figures without a claim:\n{}",
        bare.join("\n")
    );
}

#[test]
fn no_refuted_statement_reappears() {
    let mut found = Vec::new();
    for lesson in &LESSONS {
        for t in lesson.texts() {
            if let Some((r, words)) = refuted::repeated_in(t) {
                found.push(format!(
                    "lesson {}: {words:?} (refuted: {:?})",
                    lesson.id, r.said
                ));
            }
        }
    }
    for (path, text) in owned_files() {
        if let Some((r, words)) = refuted::repeated_in(&text) {
            found.push(format!("{path}: {words:?} (refuted: {:?})", r.said));
        }
    }
    assert!(
        found.is_empty(),
        "refuted statements are back:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_refuted_check_finds_each_statement_and_telltale() {
    for r in REFUTED {
        for words in std::iter::once(r.said).chain(r.telltales.iter().copied()) {
            // As a lesson would write it, and split over a source line.
            let sentence = format!("Watch the plot: {words}.");
            assert!(
                refuted::repeated_in(&sentence).is_some(),
                "{words:?} not found"
            );
            let split = words.replacen(' ', " \\\n             ", 1);
            let source = format!("const T: &str = \"Note: {split} here\";");
            assert!(
                refuted::repeated_in(&source).is_some(),
                "{words:?} not found over a line break"
            );
        }
        assert!(!r.truth.is_empty() && !r.lessons.is_empty());
    }
    assert!(refuted::repeated_in("The walker runs down towards standing.").is_none());
}

#[test]
fn every_lesson_asks_one_question_and_has_a_teachers_note() {
    for lesson in &LESSONS {
        let p = lesson.prediction;
        assert!(
            (2..=MAX_CHOICES).contains(&p.choices.len()),
            "{}: {} choices",
            lesson.id,
            p.choices.len()
        );
        assert!(
            p.answer < p.choices.len(),
            "{}: answer {}",
            lesson.id,
            p.answer
        );
        assert!(!p.question.is_empty() && !p.why.is_empty());
        let t = lesson.teacher;
        assert!(!t.leaves_out.is_empty() && !t.exact.is_empty() && !t.approximate.is_empty());
        for r in refuted::misconceptions(lesson.id) {
            assert!(!r.truth.is_empty());
        }
    }
    for r in REFUTED {
        for id in r.lessons {
            assert!(
                *id == "tooltip" || LESSONS.iter().any(|l| l.id == *id),
                "{id}"
            );
        }
    }
}
