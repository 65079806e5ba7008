//! A small reader of a crate's module tree and of the imports between its
//! files, for the layout rules in `tests/architecture.rs`. It understands
//! what this project writes: `mod`/`pub mod` files (`x.rs` or `x/mod.rs`,
//! `x.rs` beside an `x/` folder), `use` trees with braces, `pub use`
//! re-exports, and inline `crate::`, `super::` and `self::` paths.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// One source file: its module path (`["model", "state"]`) and its code
/// without comments.
#[derive(Debug)]
pub struct File {
    pub module: Vec<String>,
    pub code: String,
    /// `pub use child::{A, B}` re-exports: name → child module.
    pub reexports: BTreeMap<String, String>,
    /// Children declared with `mod`.
    pub children: BTreeSet<String>,
}

/// Every file of a crate, keyed by its path relative to the source root.
#[derive(Debug)]
pub struct Tree {
    pub files: BTreeMap<String, File>,
    by_module: BTreeMap<Vec<String>, String>,
}

/// `text` without `//` comments (doc comments included) and string contents.
fn strip_comments(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for line in text.lines() {
        let mut in_str = false;
        let mut prev = ' ';
        let mut kept = String::new();
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let c = chars[i];
            if !in_str && c == '/' && chars.get(i + 1) == Some(&'/') {
                break;
            }
            if c == '"' && prev != '\\' {
                in_str = !in_str;
            }
            if !in_str || c == '"' {
                kept.push(c);
            }
            prev = c;
            i += 1;
        }
        out.push_str(&kept);
        out.push('\n');
    }
    out
}

fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

impl Tree {
    /// Reads the crate whose root (`lib.rs`) is in `root`.
    pub fn read(root: &Path) -> std::io::Result<Self> {
        Self::read_crate(root, "lib.rs")
    }

    /// Reads the crate rooted at `root/main` (e.g. `bin/lcl/main.rs`); file
    /// names stay relative to `root`.
    pub fn read_crate(root: &Path, main: &str) -> std::io::Result<Self> {
        let mut tree = Tree {
            files: BTreeMap::new(),
            by_module: BTreeMap::new(),
        };
        tree.add(root, &root.join(main), Vec::new())?;
        Ok(tree)
    }

    fn add(&mut self, root: &Path, path: &Path, module: Vec<String>) -> std::io::Result<()> {
        let text = std::fs::read_to_string(path)?;
        let code = strip_comments(&text);
        let rel = path
            .strip_prefix(root)
            .unwrap_or(path)
            .to_string_lossy()
            .replace('\\', "/");
        // Children live beside lib.rs/mod.rs, or in a folder named after x.rs.
        let dir: PathBuf = match path.file_name().and_then(|n| n.to_str()) {
            Some("lib.rs" | "mod.rs" | "main.rs") => {
                path.parent().map(Path::to_path_buf).unwrap_or_default()
            }
            _ => path.with_extension(""),
        };
        let mut children = BTreeSet::new();
        let mut reexports = BTreeMap::new();
        for line in code.lines() {
            let l = line.trim();
            let l = l
                .strip_prefix("pub(crate) ")
                .or_else(|| l.strip_prefix("pub "))
                .unwrap_or(l);
            if let Some(name) = l.strip_prefix("mod ").and_then(|r| r.strip_suffix(';')) {
                children.insert(name.trim().to_owned());
            }
        }
        for stmt in use_statements(&code) {
            if let Some(rest) = stmt.public.then_some(()).and(Some(&stmt.paths)) {
                for p in rest {
                    if let [first, .., last] = p.as_slice()
                        && children.contains(first)
                    {
                        reexports.insert(last.clone(), first.clone());
                    }
                }
            }
        }
        self.by_module.insert(module.clone(), rel.clone());
        let kids: Vec<String> = children.iter().cloned().collect();
        self.files.insert(
            rel,
            File {
                module: module.clone(),
                code,
                reexports,
                children,
            },
        );
        for kid in kids {
            let flat = dir.join(format!("{kid}.rs"));
            let nested = dir.join(&kid).join("mod.rs");
            let file = if flat.exists() { flat } else { nested };
            if file.exists() {
                let mut m = module.clone();
                m.push(kid);
                self.add(root, &file, m)?;
            }
        }
        Ok(())
    }

    /// The file a path of module segments (from the crate root) points into:
    /// the deepest module it names, or the child that defines a name a
    /// `mod.rs` re-exports.
    fn resolve(&self, segments: &[String]) -> Option<&str> {
        let mut module: Vec<String> = Vec::new();
        let mut file = self.by_module.get(&module)?;
        for seg in segments {
            let mut next = module.clone();
            next.push(seg.clone());
            if let Some(f) = self.by_module.get(&next) {
                module = next;
                file = f;
                continue;
            }
            if let Some(child) = self.files[file].reexports.get(seg) {
                let mut m = module.clone();
                m.push(child.clone());
                if let Some(f) = self.by_module.get(&m) {
                    file = f;
                }
            }
            break;
        }
        Some(file.as_str())
    }

    /// The files `rel` imports (itself excluded), with the path that does it.
    pub fn imports(&self, rel: &str) -> Vec<(String, String)> {
        let f = &self.files[rel];
        let mut out = Vec::new();
        for path in paths_in(&f.code, &f.children) {
            let Some(absolute) = absolute(&f.module, &path) else {
                continue;
            };
            if let Some(target) = self.resolve(&absolute)
                && target != rel
            {
                out.push((target.to_owned(), path.join("::")));
            }
        }
        out
    }
}

/// The path `path` written in file `rel` (module `module`) from the crate root,
/// or `None` for paths into other crates.
fn absolute(module: &[String], path: &[String]) -> Option<Vec<String>> {
    let mut base: Vec<String> = module.to_vec();
    let rest;
    match path.first().map(String::as_str) {
        Some("child") => rest = &path[1..],
        Some("crate") => {
            base.clear();
            rest = &path[1..];
        }
        Some("self") => rest = &path[1..],
        Some("super") => {
            let mut r = path;
            while r.first().map(String::as_str) == Some("super") {
                base.pop();
                r = &r[1..];
            }
            rest = r;
        }
        _ => return None,
    }
    base.extend(rest.iter().cloned());
    Some(base)
}

/// A `use` statement: whether it is `pub`, and its expanded paths.
struct UseStmt {
    public: bool,
    paths: Vec<Vec<String>>,
}

/// The `use` statements of `code`, braces expanded.
fn use_statements(code: &str) -> Vec<UseStmt> {
    let mut out = Vec::new();
    let mut rest = code;
    while let Some(i) = find_keyword(rest, "use ") {
        let before = rest[..i].trim_end();
        let public = before.ends_with("pub") || before.ends_with("pub(crate)");
        let body = &rest[i + 4..];
        let Some(end) = body.find(';') else { break };
        let tree = body[..end].split_whitespace().collect::<Vec<_>>().join(" ");
        let mut paths = Vec::new();
        expand(&tree, &mut Vec::new(), &mut paths);
        out.push(UseStmt { public, paths });
        rest = &body[end..];
    }
    out
}

/// The position of `kw` at a word start in `s`.
fn find_keyword(s: &str, kw: &str) -> Option<usize> {
    let mut from = 0;
    while let Some(j) = s[from..].find(kw) {
        let i = from + j;
        if i == 0 || !s[..i].chars().next_back().is_some_and(is_ident) {
            return Some(i);
        }
        from = i + kw.len();
    }
    None
}

/// Expands a use tree such as `a::{b, c::{d, e}}` into paths.
fn expand(tree: &str, prefix: &mut Vec<String>, out: &mut Vec<Vec<String>>) {
    let tree = tree.trim().trim_start_matches("::");
    if let Some(open) = tree.find('{') {
        let head: Vec<String> = tree[..open]
            .split("::")
            .map(str::trim)
            .filter(|s| !s.is_empty())
            .map(str::to_owned)
            .collect();
        let inner = &tree[open + 1..tree.rfind('}').unwrap_or(tree.len())];
        let depth0 = prefix.len();
        prefix.extend(head);
        let mut depth = 0;
        let mut start = 0;
        for (i, c) in inner.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                ',' if depth == 0 => {
                    expand(&inner[start..i], prefix, out);
                    start = i + 1;
                }
                _ => {}
            }
        }
        expand(&inner[start..], prefix, out);
        prefix.truncate(depth0);
    } else if !tree.is_empty() {
        let mut p = prefix.clone();
        let tree = tree.split(" as ").next().unwrap_or(tree);
        p.extend(
            tree.split("::")
                .map(str::trim)
                .filter(|s| !s.is_empty() && *s != "self")
                .map(str::to_owned),
        );
        if p.last().map(String::as_str) == Some("*") {
            p.pop();
        }
        out.push(p);
    }
}

/// Every path of `code` into this crate: those starting at `crate`, `super`
/// or `self`, or at one of the file's own `children` (marked by a leading
/// "child" segment), from `use` trees and inline (`crate::model::State::THESIS_X0`).
/// A `pub use` of a child is the folder's face, not an import.
fn paths_in(code: &str, children: &BTreeSet<String>) -> Vec<Vec<String>> {
    let ours = |p: &[String]| match p.first().map(String::as_str) {
        Some("crate" | "super" | "self") => true,
        Some(first) => children.contains(first) && p.len() > 1,
        None => false,
    };
    let mark = |p: Vec<String>| -> Vec<String> {
        if children.contains(&p[0]) {
            std::iter::once("child".to_owned()).chain(p).collect()
        } else {
            p
        }
    };
    let mut out: Vec<Vec<String>> = use_statements(code)
        .into_iter()
        .flat_map(|u| {
            let public = u.public;
            u.paths
                .into_iter()
                .filter(move |p| !(public && p.first().is_some_and(|f| children.contains(f))))
        })
        .filter(|p| ours(p))
        .map(mark)
        .collect();
    // Inline paths outside `use` statements.
    let mut without_uses = String::new();
    let mut rest = code;
    while let Some(i) = find_keyword(rest, "use ") {
        without_uses.push_str(&rest[..i]);
        let body = &rest[i..];
        let end = body.find(';').map_or(body.len(), |e| e + 1);
        rest = &body[end..];
    }
    without_uses.push_str(rest);
    let chars: Vec<char> = without_uses.chars().collect();
    let mut i = 0;
    while i < chars.len() {
        let starts_word = i == 0 || !is_ident(chars[i - 1]) && chars[i - 1] != ':';
        if starts_word && chars[i].is_ascii_lowercase() {
            let mut j = i;
            let mut segs = Vec::new();
            let mut seg = String::new();
            while j < chars.len() {
                let c = chars[j];
                if is_ident(c) {
                    seg.push(c);
                    j += 1;
                } else if c == ':' && chars.get(j + 1) == Some(&':') && !seg.is_empty() {
                    segs.push(std::mem::take(&mut seg));
                    j += 2;
                } else {
                    break;
                }
            }
            if !seg.is_empty() {
                segs.push(seg);
            }
            if segs.len() > 1 && ours(&segs) {
                out.push(mark(segs));
            }
            i = j.max(i + 1);
        } else {
            i += 1;
        }
    }
    out
}

/// The top-level module a file belongs to ("" for lib.rs).
fn top(file: &File) -> &str {
    file.module.first().map_or("", String::as_str)
}

/// Core files importing a layer above their own, or the app.
pub fn layer_violations(tree: &Tree, layers: &[&str]) -> Vec<String> {
    let rank = |m: &str| layers.iter().position(|l| *l == m);
    let mut out = Vec::new();
    for (rel, f) in &tree.files {
        let Some(own) = rank(top(f)) else { continue };
        for (target, path) in tree.imports(rel) {
            let to = top(&tree.files[&target]);
            let bad = match rank(to) {
                Some(r) => r > own,
                None => to == "app" || to == "bin",
            };
            if bad {
                out.push(format!("{rel} ({}) imports {path} (layer {to})", top(f)));
            }
        }
    }
    out
}

/// Every cycle of imports between files, one line each (`a -> b -> a`).
pub fn cycles(tree: &Tree) -> Vec<String> {
    let edges: BTreeMap<&str, BTreeSet<String>> = tree
        .files
        .keys()
        .map(|rel| {
            let targets = tree.imports(rel).into_iter().map(|(t, _)| t).collect();
            (rel.as_str(), targets)
        })
        .collect();
    // Tarjan's strongly connected components; each component of two or more
    // files is a cycle.
    struct State<'a> {
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on_stack: BTreeSet<&'a str>,
        next: usize,
        out: Vec<Vec<&'a str>>,
    }
    fn visit<'a>(v: &'a str, edges: &'a BTreeMap<&'a str, BTreeSet<String>>, s: &mut State<'a>) {
        s.index.insert(v, s.next);
        s.low.insert(v, s.next);
        s.next += 1;
        s.stack.push(v);
        s.on_stack.insert(v);
        for w in edges.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.index.contains_key(w) {
                visit(w, edges, s);
                let lw = s.low[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(lw);
            } else if s.on_stack.contains(w) {
                let iw = s.index[w];
                let lv = s.low.get_mut(v).expect("visited");
                *lv = (*lv).min(iw);
            }
        }
        if s.low[v] == s.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                comp.push(w);
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                s.out.push(comp);
            }
        }
    }
    let mut s = State {
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        next: 0,
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !s.index.contains_key(v) {
            visit(v, &edges, &mut s);
        }
    }
    s.out
        .into_iter()
        .map(|comp| {
            let members: BTreeSet<&str> = comp.iter().copied().collect();
            let detail: Vec<String> = comp
                .iter()
                .map(|a| {
                    let to: Vec<&str> = edges[a]
                        .iter()
                        .map(String::as_str)
                        .filter(|b| members.contains(b))
                        .collect();
                    format!("{a} -> {}", to.join(", "))
                })
                .collect();
            detail.join("; ")
        })
        .collect()
}
