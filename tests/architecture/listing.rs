//! The file listing of ARCHITECTURE.md against the source tree, for
//! `tests/architecture.rs`: every `.rs` file under `src/` is named there as
//! `src/<path>`, and every `src/….rs` path named there exists.

use std::collections::BTreeSet;
use std::path::Path;

/// Every `.rs` file under `root`, as `src/<path>` with `/` separators.
pub fn source_files(root: &Path) -> std::io::Result<BTreeSet<String>> {
    let mut files = BTreeSet::new();
    let mut dirs = vec![root.to_path_buf()];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir)? {
            let path = entry?.path();
            if path.is_dir() {
                dirs.push(path);
            } else if path.extension().is_some_and(|e| e == "rs") {
                let rel = path.strip_prefix(root).expect("under the root");
                let parts: Vec<String> = rel
                    .components()
                    .map(|c| c.as_os_str().to_string_lossy().into_owned())
                    .collect();
                files.insert(format!("src/{}", parts.join("/")));
            }
        }
    }
    Ok(files)
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/')
}

/// The `src/….rs` paths that `doc` names: `src/` not inside a longer path
/// (`tests/src/x.rs` is not one), up to the first character that cannot be
/// in a path.
pub fn named_paths(doc: &str) -> BTreeSet<String> {
    let mut named = BTreeSet::new();
    for (i, _) in doc.match_indices("src/") {
        if doc[..i].chars().next_back().is_some_and(is_path_char) {
            continue;
        }
        let len = doc[i..]
            .find(|c: char| !is_path_char(c))
            .unwrap_or(doc.len() - i);
        let path = doc[i..i + len].trim_end_matches('.');
        if path.ends_with(".rs") {
            named.insert(path.to_owned());
        }
    }
    named
}

/// What is wrong with the listing `doc` of `files`: one line per file it
/// does not name, and one per path it names that is not a file.
pub fn listing_errors(doc: &str, files: &BTreeSet<String>) -> Vec<String> {
    let named = named_paths(doc);
    let unlisted = files
        .difference(&named)
        .map(|f| format!("{f} is not listed in ARCHITECTURE.md"));
    let unknown = named
        .difference(files)
        .map(|f| format!("{f} is named in ARCHITECTURE.md but does not exist"));
    unlisted.chain(unknown).collect()
}
