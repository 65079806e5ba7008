//! The app's rules, read from its source for `tests/architecture.rs`:
//! - no `match` over `Action` has a catch-all arm (`_ =>`), so a new action
//!   that nobody handles fails to build;
//! - the UI (`shell/`, `panels/`, `views/`, `web/`) writes no state field:
//!   it sends actions;
//! - only `web/` is compiled for wasm32 alone.

/// `rel: line: text` for a line.
fn at(rel: &str, i: usize, line: &str) -> String {
    format!("{rel}:{}: {}", i + 1, line.trim())
}

/// The catch-all arms of matches over `Action` in `text`: a `_ =>` arm
/// whose match (the line above at 4 spaces less indentation that holds
/// `match`) has an arm at the `_`'s indentation that starts with `Action::`.
pub fn catch_all_over_action(rel: &str, text: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    let mut found = Vec::new();
    for (i, l) in lines.iter().enumerate() {
        let t = l.trim_start();
        if !(t.starts_with("_ =>") || t.starts_with("_ if ")) {
            continue;
        }
        let indent = l.len() - t.len();
        let arms = lines[..i].iter().rev().take_while(|m| {
            let mt = m.trim_start();
            mt.is_empty() || m.len() - mt.len() >= indent
        });
        let over_action = arms
            .filter(|m| m.len() - m.trim_start().len() == indent)
            .any(|m| m.trim_start().starts_with("Action::"));
        if over_action {
            found.push(at(rel, i, l));
        }
    }
    found
}

/// Assignments to the lab's state, resources or lessons, or to notes, in `text`.
pub fn state_writes(rel: &str, text: &str) -> Vec<String> {
    let targets = [".state.", ".res.", ".lessons.", "notes."];
    let mut found = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let code = l.split("//").next().unwrap_or("");
        let Some(eq) = assignment(code) else {
            continue;
        };
        let lhs = &code[..eq];
        if targets.iter().any(|t| lhs.contains(t)) {
            found.push(at(rel, i, l));
        }
    }
    found
}

/// Where `code` assigns (`=` or `op=`, not `==`, `<=`, `>=`, `!=`, `=>`).
fn assignment(code: &str) -> Option<usize> {
    let b = code.as_bytes();
    (0..b.len()).find(|&k| {
        b[k] == b'='
            && b.get(k + 1).is_none_or(|c| !matches!(c, b'=' | b'>'))
            && (k == 0 || !matches!(b[k - 1], b'=' | b'<' | b'>' | b'!'))
    })
}

/// `cfg(target_arch = "wasm32")` gates in `text`.
pub fn wasm_gates(rel: &str, text: &str) -> Vec<String> {
    (text.lines().enumerate())
        .filter(|(_, l)| l.contains("target_arch = \"wasm32\""))
        .map(|(i, l)| at(rel, i, l))
        .collect()
}
