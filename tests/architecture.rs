//! The layout rules of ARCHITECTURE.md, checked on the source tree:
//! - a core module imports only its own layer and the layers below it (the
//!   order of `src/lib.rs`), and never the app;
//! - no two files import each other, directly or through a longer cycle;
//! - ARCHITECTURE.md names every folder of `src/` and no `src/…` path that
//!   does not exist; every file opens with a `//!` doc;
//! - no `match` over `Action` has a catch-all arm; the UI writes no state;
//!   only `app/web/` is wasm32-only.
//!
//! Imports are read from `use` trees and inline `crate::`/`super::`/`self::`
//! paths outside comments; a path into a folder's `mod.rs` that names one of
//! its `pub use` re-exports counts as an import of the file that defines it.
#![cfg(not(target_arch = "wasm32"))]

#[path = "architecture/imports.rs"]
mod imports;
#[path = "architecture/listing.rs"]
mod listing;
#[path = "architecture/rules.rs"]
mod rules;

use imports::{Tree, cycles, layer_violations};
use listing::{listing_errors, missing_module_docs, source_files};
use rules::{catch_all_over_action, state_writes, wasm_gates};

/// The core's layers, lowest first (as declared in `src/lib.rs`).
const LAYERS: [&str; 12] = [
    "job",
    "math",
    "linalg",
    "model",
    "integrate",
    "sim",
    "gait",
    "control",
    "synthesis",
    "benchmark",
    "learn",
    "prelude",
];

fn source_tree() -> Tree {
    Tree::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("src")
            .as_path(),
    )
    .expect("read src/")
}

/// Every top module of `src/lib.rs` is a layer of [`LAYERS`] (or the app),
/// so a new module must take a place in the order.
#[test]
fn every_top_module_has_a_layer() {
    let tree = source_tree();
    let tops: std::collections::BTreeSet<&str> = tree
        .files
        .values()
        .filter_map(|f| f.module.first().map(String::as_str))
        .collect();
    let unplaced: Vec<&&str> = tops
        .iter()
        .filter(|m| !LAYERS.contains(m) && **m != "app")
        .collect();
    assert!(unplaced.is_empty(), "modules without a layer: {unplaced:?}");
    for layer in LAYERS {
        assert!(
            tops.contains(layer),
            "layer {layer} is missing from src/lib.rs"
        );
    }
}

#[test]
fn core_layers_import_only_downwards() {
    let tree = source_tree();
    let v = layer_violations(&tree, &LAYERS);
    assert!(
        v.is_empty(),
        "imports against the layer order:\n{}",
        v.join("\n")
    );
}

#[test]
fn no_import_cycles_between_files() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let cli = Tree::read_crate(&src, "bin/lcl/main.rs").expect("read src/bin/lcl");
    let mut c = cycles(&source_tree());
    c.extend(cycles(&cli));
    assert!(
        c.is_empty(),
        "import cycles between files:\n{}",
        c.join("\n")
    );
}

/// Most lines of a source file, and of a function (docs included).
const MAX_FILE_LINES: usize = 330;
const MAX_FN_LINES: usize = 80;

/// Files in `src/` stay short, and so do their functions: a `fn` item runs
/// from its line to the `}` at its own indentation.
#[test]
fn files_and_functions_are_short() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let cli = Tree::read_crate(&src, "bin/lcl/main.rs").expect("read src/bin/lcl");
    let tree = source_tree();
    let mut long = Vec::new();
    for rel in tree.files.keys().chain(cli.files.keys()) {
        let raw = std::fs::read_to_string(
            std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("src")
                .join(rel),
        )
        .expect("read");
        let lines: Vec<&str> = raw.lines().collect();
        if lines.len() > MAX_FILE_LINES {
            long.push(format!("{rel}: {} lines", lines.len()));
        }
        for (i, l) in lines.iter().enumerate() {
            let t = l.trim_start();
            let indent = &l[..l.len() - t.len()];
            let is_fn = [
                "fn ",
                "pub fn ",
                "pub(crate) fn ",
                "pub(super) fn ",
                "const fn ",
                "pub const fn ",
            ]
            .iter()
            .any(|p| t.starts_with(p));
            if !is_fn || t.trim_end().ends_with(';') {
                continue;
            }
            let close = format!("{indent}}}");
            if let Some(end) = lines[i + 1..].iter().position(|m| *m == close)
                && end + 2 > MAX_FN_LINES
            {
                long.push(format!("{rel}:{}: a function of {} lines", i + 1, end + 2));
            }
        }
    }
    assert!(
        long.is_empty(),
        "over {MAX_FILE_LINES} lines per file or {MAX_FN_LINES} per function:\n{}",
        long.join("\n")
    );
}

/// The checker itself finds what it must: a synthetic tree with an upward
/// import, an import of the app, and a two-file cycle through a re-export.
#[test]
fn the_checks_can_fail() {
    let dir = std::env::temp_dir().join(format!("lcl-arch-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let files = [
        ("lib.rs", "pub mod math;\npub mod model;\npub mod app;\n"),
        (
            "math/mod.rs",
            "mod a;\npub use a::A;\n// use crate::model::X; (a comment is no import)\n",
        ),
        ("math/a.rs", "use crate::model::Swm;\npub struct A;\n"),
        (
            "model/mod.rs",
            "mod b;\nmod c;\npub use b::B;\npub use c::C;\npub struct Swm;\n",
        ),
        ("model/b.rs", "use super::C;\npub struct B;\n"),
        (
            "model/c.rs",
            "pub struct C;\nfn f() -> crate::model::B { crate::model::B }\n",
        ),
        ("app/mod.rs", "pub struct App;\n"),
    ];
    for (name, text) in files {
        let path = dir.join(name);
        std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
        std::fs::write(path, text).expect("write");
    }
    let tree = Tree::read(&dir).expect("read the synthetic tree");
    let layers = ["math", "model"];
    let v = layer_violations(&tree, &layers);
    assert!(
        v.iter()
            .any(|l| l.contains("math/a.rs") && l.contains("model")),
        "{v:?}"
    );
    assert_eq!(v.len(), 1, "{v:?}");
    let c = cycles(&tree);
    assert!(
        c.iter()
            .any(|l| l.contains("model/b.rs") && l.contains("model/c.rs")),
        "{c:?}"
    );
    // Importing the app from the core is refused too.
    std::fs::write(dir.join("model/c.rs"), "use crate::app::App;\n").expect("write");
    let tree = Tree::read(&dir).expect("read again");
    let v = layer_violations(&tree, &layers);
    assert!(
        v.iter()
            .any(|l| l.contains("model/c.rs") && l.contains("app")),
        "{v:?}"
    );
    assert!(cycles(&tree).is_empty());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Every `.rs` file of `src/` with its text (`src/<path>`).
fn source_texts() -> Vec<(String, String)> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let files = source_files(&root.join("src")).expect("walk src/");
    files
        .into_iter()
        .map(|f| {
            let text = std::fs::read_to_string(root.join(&f)).expect("read");
            (f, text)
        })
        .collect()
}

/// ARCHITECTURE.md names every folder of `src/` and only paths that exist;
/// every file opens with its `//!` doc.
#[test]
fn architecture_md_maps_every_folder_and_files_say_what_they_hold() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(root.join("ARCHITECTURE.md")).expect("read ARCHITECTURE.md");
    let files = source_files(&root.join("src")).expect("walk src/");
    assert!(files.contains("src/lib.rs"), "{files:?}");
    let mut errors = listing_errors(&doc, &files);
    errors.extend(missing_module_docs(&source_texts()));
    assert!(
        errors.is_empty(),
        "ARCHITECTURE.md and src/ disagree:\n{}",
        errors.join("\n")
    );
    let lines = doc.lines().count();
    assert!(
        lines <= 160,
        "ARCHITECTURE.md has {lines} lines: keep it a map"
    );
}

/// The listing check finds what it must: an unnamed folder, a named path
/// that does not exist, a file without its doc; and no false alarm for a
/// folder named by its last part or a path inside a longer one.
#[test]
fn the_listing_check_can_fail() {
    let files: std::collections::BTreeSet<String> = ["src/lib.rs", "src/a/mod.rs", "src/a/b/c.rs"]
        .map(String::from)
        .into();
    let doc = "`a/` and `src/a/b/`; see `src/a/gone.rs` and tests/src/x.rs.\n";
    let errors = listing_errors(doc, &files);
    assert_eq!(
        errors,
        ["src/a/gone.rs is named in ARCHITECTURE.md but does not exist"],
        "{errors:?}"
    );
    let errors = listing_errors(&doc.replace("`src/a/b/`", "b"), &files);
    assert_eq!(errors.len(), 2, "{errors:?}");
    assert!(errors[0].starts_with("src/a/b/ is not named"), "{errors:?}");
    let texts = [
        ("src/x.rs".to_owned(), "//! X.\nfn f() {}\n".to_owned()),
        ("src/y.rs".to_owned(), "// not a doc\n".to_owned()),
    ];
    assert_eq!(
        missing_module_docs(&texts),
        ["src/y.rs does not open with a //! doc"]
    );
}

/// The app's rules: no catch-all arm over `Action`, no state written by
/// the UI, and no wasm32-only code outside `web/`.
#[test]
fn actions_are_exhaustive_the_ui_writes_no_state_and_only_web_is_wasm_only() {
    let mut errors = Vec::new();
    for (rel, text) in source_texts() {
        let Some(app) = rel.strip_prefix("src/app/") else {
            continue;
        };
        errors.extend(catch_all_over_action(&rel, &text));
        let ui = ["shell/", "panels/", "views/", "web/"];
        if ui.iter().any(|d| app.starts_with(d)) {
            errors.extend(state_writes(&rel, &text));
        }
        if !app.starts_with("web/") && app != "mod.rs" {
            errors.extend(wasm_gates(&rel, &text));
        }
    }
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}

/// The rule checks find what they must, and let the rest be.
#[test]
fn the_rule_checks_can_fail() {
    let catch_all = "match a {\n    Action::Push => push(),\n    _ => {}\n}\n\
                     match k {\n    Key::A => 1,\n    _ => 0,\n}\n";
    let found = catch_all_over_action("x.rs", catch_all);
    assert_eq!(found, ["x.rs:3: _ => {}"], "{found:?}");
    let writes = "self.lab.state.notes.error = None;\nlet n = lab.res.count;\n\
                  if a == lab.state.x {}\nlab.res.drawn += 1;\n";
    let found = state_writes("v.rs", writes);
    assert_eq!(
        found,
        [
            "v.rs:1: self.lab.state.notes.error = None;",
            "v.rs:4: lab.res.drawn += 1;"
        ],
        "{found:?}"
    );
    let gates = "#[cfg(target_arch = \"wasm32\")]\nfn f() {}\n";
    assert_eq!(wasm_gates("g.rs", gates).len(), 1);
}

/// The app's tests run in one harness that `scripts/test.sh` names once:
/// every file of `tests/app/` is a module of `tests/app/main.rs`, and no other
/// top-level test is built for the app alone (it would run in no step;
/// `tests/browser.rs` is the wasm32 browser test that wasm-pack runs).
#[test]
fn app_tests_are_one_discovered_harness() {
    let tests = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let main = std::fs::read_to_string(tests.join("app/main.rs")).expect("tests/app/main.rs");
    let mut errors = Vec::new();
    for entry in std::fs::read_dir(tests.join("app")).expect("tests/app") {
        let path = entry.expect("entry").path();
        let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
            continue;
        };
        let is_rs = path.extension().is_some_and(|e| e == "rs");
        if is_rs && stem != "main" && !main.contains(&format!("mod {stem};")) {
            errors.push(format!(
                "tests/app/{stem}.rs is not a module of tests/app/main.rs"
            ));
        }
    }
    for entry in std::fs::read_dir(&tests).expect("tests") {
        let path = entry.expect("entry").path();
        let name = path.file_name().and_then(|s| s.to_str()).unwrap_or("");
        if !name.ends_with(".rs") || name == "browser.rs" {
            continue;
        }
        let text = std::fs::read_to_string(&path).expect("read");
        let app_only = (text.lines())
            .any(|l| l.trim_start().starts_with("#![cfg(") && l.contains("feature = \"app\""));
        if app_only {
            errors.push(format!(
                "tests/{name} is built for the app alone: move it into tests/app/"
            ));
        }
    }
    assert!(errors.is_empty(), "{}", errors.join("\n"));
}
