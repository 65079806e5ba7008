//! The lessons teach only what the simulation shows: every claim held
//! beside the lesson texts (`app::lessons::claims`) is checked against the
//! core (and the page's logic where it is about the page), its words appear
//! where it says, every figure in a lesson or a tooltip belongs to a claim
//! (`lesson_claims/figures.rs`), none of the refuted statements
//! (`app::lessons::refuted`) comes back in a lesson, a question, a
//! teacher's note, a tooltip or a doc the lessons own, and no text names a
//! plot element by a colour the palette may change.

#[path = "lesson_claims/figures.rs"]
mod figures;
#[path = "lesson_claims/fixtures.rs"]
mod fixtures;
#[path = "lesson_claims/literals.rs"]
mod literals;
#[path = "lesson_claims/measure.rs"]
mod measure;
#[path = "lesson_claims/properties.rs"]
mod properties;

use limit_cycle_lab::app::lessons::claims::{Check, Place};
use limit_cycle_lab::app::lessons::refuted::{self, REFUTED, normalized};
use limit_cycle_lab::app::lessons::{LESSONS, MAX_CHOICES, all_claims};

/// The tooltips the lessons own: their string literals are what the page shows.
pub const TOOLTIPS: &[&str] = &[
    "src/app/views/stride_plots.rs",
    "src/app/views/return_map.rs",
    "src/app/views/help.rs",
    "src/app/views/basin_plot.rs",
    "src/app/panels/help.rs",
    "src/app/panels/overlays.rs",
];

/// The other files whose texts and docs the lessons own (besides `src/app/lessons/`).
const SOURCES: &[&str] = &[
    "src/app/update/lessons.rs",
    "src/control/pf_budget.rs",
    "src/app/panels/lesson.rs",
    "src/app/views/phase_plot.rs",
    "README.md",
];

pub fn read(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path))
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Every owned file's path: the lessons' sources (the refuted list itself aside), [`TOOLTIPS`] and [`SOURCES`].
fn owned_files() -> Vec<String> {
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
    paths.extend(TOOLTIPS.iter().chain(SOURCES).map(|s| (*s).to_owned()));
    paths
}

/// The texts of an owned file: its literals and comment runs (a Markdown file whole).
fn file_texts(path: &str) -> Vec<String> {
    let text = read(path);
    if path.ends_with(".rs") {
        literals::texts(&text)
            .iter()
            .map(|t| t.as_str().to_owned())
            .collect()
    } else {
        vec![text]
    }
}

pub fn lesson_text(id: &str) -> String {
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
    for path in owned_files() {
        for t in file_texts(&path) {
            if let Some((r, words)) = refuted::repeated_in(&t) {
                found.push(format!("{path}: {words:?} (refuted: {:?})", r.said));
            }
        }
    }
    for r in REFUTED {
        if let Some((other, words)) = refuted::repeated_in(r.truth) {
            found.push(format!(
                "the truth of {:?}: {words:?} (refuted: {:?})",
                r.said, other.said
            ));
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
        for set in r.together {
            // In any order, with other words between, within one clause.
            let reversed: Vec<&str> = set.iter().rev().copied().collect();
            let sentence = format!("Note: {} indeed.", reversed.join(" and then "));
            assert!(
                refuted::repeated_in(&sentence).is_some(),
                "{set:?} not found in {sentence:?}"
            );
            let apart = format!("{}. {}", set[0], set[1..].join(" "));
            assert!(
                refuted::repeated_in(&apart).is_none_or(|(found, _)| found.said != r.said),
                "{set:?} found across a sentence break"
            );
        }
        assert!(!r.truth.is_empty() && !r.lessons.is_empty());
    }
    assert!(refuted::repeated_in("The walker runs down towards standing.").is_none());
    // The old title of lesson 1, word order and all, is caught.
    assert!(
        refuted::repeated_in("The passive walker: the slope pays for the heel strike").is_some()
    );
}

/// Colour names a text must not use for a plot element (the palette chooses colours).
const COLOURS: &[&str] = &[
    "red", "green", "yellow", "blue", "purple", "violet", "orange", "pink", "grey", "gray", "cyan",
    "magenta", "brown", "black", "white",
];

/// The colour names in `text`, as whole words.
fn colours_in(text: &str) -> Vec<&'static str> {
    let words: Vec<String> = text
        .split(|c: char| !c.is_alphanumeric())
        .map(str::to_lowercase)
        .collect();
    COLOURS
        .iter()
        .copied()
        .filter(|c| words.iter().any(|w| w == c))
        .collect()
}

#[test]
fn no_text_names_a_colour() {
    let mut found = Vec::new();
    for lesson in &LESSONS {
        for t in lesson.texts() {
            found.extend(
                colours_in(t)
                    .into_iter()
                    .map(|c| format!("lesson {}: {c}", lesson.id)),
            );
        }
    }
    for r in REFUTED {
        found.extend(
            colours_in(r.said)
                .into_iter()
                .chain(colours_in(r.truth))
                .map(|c| format!("misconception {:?}: {c}", r.said)),
        );
    }
    let shown = ["src/app/lessons/cues.rs", "src/app/views/phase_plot.rs"];
    for path in TOOLTIPS.iter().chain(&shown) {
        for t in literals::shown(&read(path)) {
            found.extend(
                colours_in(&t)
                    .into_iter()
                    .map(|c| format!("{path}: {c} in {t:?}")),
            );
        }
    }
    assert!(found.is_empty(), "colour names:\n{}", found.join("\n"));
    assert_eq!(colours_in("Green: converged; greenish, Reduced"), ["green"]);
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
