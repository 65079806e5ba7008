//! ARCHITECTURE.md against the source tree, for `tests/architecture.rs`:
//! every folder of `src/` is named there (`name/` in backticks, or a layer's
//! `name`), every `src/…` path it names exists, and every `.rs` file opens
//! with a `//!` doc (where the per-file detail lives).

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

/// The folders holding `files`, as `src/<path>/`.
pub fn folders(files: &BTreeSet<String>) -> BTreeSet<String> {
    files
        .iter()
        .filter_map(|f| f.rfind('/').map(|i| format!("{}/", &f[..i])))
        .filter(|d| d != "src/")
        .collect()
}

fn is_path_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '-' | '.' | '/')
}

/// The `src/…` paths that `doc` names: `src/` not inside a longer path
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
        if path.len() > "src/".len() {
            named.insert(path.to_owned());
        }
    }
    named
}

/// Whether `doc` names folder `dir` (`src/a/b/`): by its path, or as
/// `` `b/` `` or `` `b` `` in backticks.
fn names_folder(doc: &str, named: &BTreeSet<String>, dir: &str) -> bool {
    let last = dir.trim_end_matches('/').rsplit('/').next().unwrap_or(dir);
    named.contains(dir)
        || named.contains(dir.trim_end_matches('/'))
        || doc.contains(&format!("`{last}/`"))
        || doc.contains(&format!("`{last}`"))
}

/// What is wrong with `doc` as the map of `files`: a folder it does not
/// name, a `src/…` path it names that is neither a file nor a folder.
pub fn listing_errors(doc: &str, files: &BTreeSet<String>) -> Vec<String> {
    let named = named_paths(doc);
    let dirs = folders(files);
    let mut errors: Vec<String> = dirs
        .iter()
        .filter(|d| !names_folder(doc, &named, d))
        .map(|d| format!("{d} is not named in ARCHITECTURE.md"))
        .collect();
    let exists =
        |p: &String| files.contains(p) || dirs.contains(p) || dirs.contains(&format!("{p}/"));
    errors.extend(
        named
            .iter()
            .filter(|p| !exists(p))
            .map(|p| format!("{p} is named in ARCHITECTURE.md but does not exist")),
    );
    errors
}

/// The files of `texts` (path, text) whose first line is not a `//!` doc.
pub fn missing_module_docs(texts: &[(String, String)]) -> Vec<String> {
    texts
        .iter()
        .filter(|(_, t)| !t.trim_start().starts_with("//!"))
        .map(|(p, _)| format!("{p} does not open with a //! doc"))
        .collect()
}
