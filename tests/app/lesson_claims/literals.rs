//! The texts a source file shows or documents: its string literals (what
//! the page shows) and its comments (its docs), found by a small lexer that
//! knows Rust's strings, raw strings, char literals, lifetimes and comments.

/// A text of a source file.
#[derive(Clone, Debug, PartialEq)]
pub enum Text {
    /// A string literal's contents, escapes as written.
    Literal(String),
    /// A run of comment lines, joined.
    Comment(String),
}

impl Text {
    pub fn as_str(&self) -> &str {
        match self {
            Text::Literal(s) | Text::Comment(s) => s,
        }
    }
}

/// The string literals and comment runs of `source`, in order.
pub fn texts(source: &str) -> Vec<Text> {
    let b: Vec<char> = source.chars().collect();
    let mut out = Vec::new();
    let mut comment = String::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            let end = (i..b.len()).find(|&j| b[j] == '\n').unwrap_or(b.len());
            comment.push_str(&b[i..end].iter().collect::<String>());
            comment.push('\n');
            i = end + 1;
            continue;
        }
        if !comment.is_empty() && !c.is_whitespace() {
            out.push(Text::Comment(std::mem::take(&mut comment)));
        }
        if c == '/' && next == Some('*') {
            let end = (i + 2..b.len().saturating_sub(1))
                .find(|&j| b[j] == '*' && b[j + 1] == '/')
                .map_or(b.len(), |j| j + 2);
            out.push(Text::Comment(b[i..end].iter().collect()));
            i = end;
        } else if c == '"' {
            let (s, end) = string_at(&b, i + 1);
            out.push(Text::Literal(s));
            i = end;
        } else if c == 'r' && matches!(next, Some('"' | '#')) && !ident_before(&b, i) {
            let hashes = b[i + 1..].iter().take_while(|c| **c == '#').count();
            let open = i + 1 + hashes;
            if b.get(open) != Some(&'"') {
                i += 1;
                continue;
            }
            let close: String = std::iter::once('"')
                .chain("#".repeat(hashes).chars())
                .collect();
            let rest: String = b[open + 1..].iter().collect();
            let len = rest.find(&close).unwrap_or(rest.len());
            out.push(Text::Literal(rest[..len].to_owned()));
            i = open + 1 + rest[..len].chars().count() + close.chars().count();
        } else if c == '\'' {
            i += char_literal_len(&b, i);
        } else {
            i += 1;
        }
    }
    if !comment.is_empty() {
        out.push(Text::Comment(comment));
    }
    out
}

/// Whether `b[i]` continues an identifier (so `r` is not a raw-string prefix).
fn ident_before(b: &[char], i: usize) -> bool {
    i > 0 && (b[i - 1].is_alphanumeric() || b[i - 1] == '_')
}

/// A string's contents from `start` (just past its opening quote) and the
/// index just past its closing quote.
fn string_at(b: &[char], start: usize) -> (String, usize) {
    let mut s = String::new();
    let mut j = start;
    while j < b.len() && b[j] != '"' {
        if b[j] == '\\' && j + 1 < b.len() {
            s.push(b[j]);
            j += 1;
        }
        s.push(b[j]);
        j += 1;
    }
    (s, j + 1)
}

/// How far to skip at a `'`: a char literal ('a', '\n', '"') or a lifetime's quote.
fn char_literal_len(b: &[char], i: usize) -> usize {
    match (b.get(i + 1), b.get(i + 2), b.get(i + 3)) {
        (Some('\\'), _, _) => (i + 3..b.len())
            .find(|&j| b[j] == '\'')
            .map_or(1, |j| j - i + 1),
        (Some(_), Some('\''), _) => 3,
        _ => 1,
    }
}

/// The literals of `source`, each without its `{…}` format placeholders.
pub fn shown(source: &str) -> Vec<String> {
    texts(source)
        .into_iter()
        .filter_map(|t| match t {
            Text::Literal(s) => Some(without_placeholders(&s)),
            Text::Comment(_) => None,
        })
        .collect()
}

/// `s` with each `{…}` format placeholder (not `{{`) replaced by a space.
fn without_placeholders(s: &str) -> String {
    let mut out = String::new();
    let mut depth = 0;
    let mut chars = s.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '{' if chars.peek() == Some(&'{') => {
                chars.next();
                out.push('{');
            }
            '{' => depth += 1,
            '}' if depth == 0 && chars.peek() == Some(&'}') => {
                chars.next();
                out.push('}');
            }
            '}' if depth > 0 => {
                depth -= 1;
                out.push(' ');
            }
            _ if depth > 0 => {}
            _ => out.push(c),
        }
    }
    out
}

#[test]
fn the_lexer_finds_literals_and_comments() {
    let src = "//! Doc \"with a quote\n/// more\nfn f<'a>(x: &'a str) -> char {\n    \
               let q = '\"'; let e = '\\'';\n    g(\"one \\\"two\\\" \\\n  three\", r#\"raw \"x\"\"#);\n    \
               format!(\"{x:.4} J and {{literal}}\") // trailing\n}\n";
    let t = texts(src);
    let literals: Vec<&str> = t
        .iter()
        .filter(|t| matches!(t, Text::Literal(_)))
        .map(Text::as_str)
        .collect();
    assert_eq!(
        literals,
        [
            "one \\\"two\\\" \\\n  three",
            "raw \"x\"",
            "{x:.4} J and {{literal}}"
        ]
    );
    assert!(matches!(&t[0], Text::Comment(c) if c.contains("with a quote") && c.contains("more")));
    assert!(matches!(t.last(), Some(Text::Comment(c)) if c.contains("trailing")));
    assert_eq!(shown(src)[2], "  J and {literal}");
}
