//! The one error of every file the programs read: policy files, learning
//! curves and the CLI's part files. The failures they share are variants of
//! their own (the text's size and UTF-8; JSON syntax, a missing, unknown or
//! repeated key, or a value of the wrong type; the format, version and build;
//! a number out of its range), and what only one format can get wrong is its
//! `P`, named with the field at fault.

use crate::model::limits::format_number;
use crate::synthesis::file_header::HeaderError;
use crate::synthesis::file_text::FileTextError;

/// Why a file cannot be used; every message names the field at fault.
#[derive(Debug, thiserror::Error)]
pub enum FileError<P: std::error::Error + 'static> {
    /// Over the size cap, or not UTF-8.
    #[error(transparent)]
    Text(#[from] FileTextError),
    /// Not JSON; a missing, unknown or repeated key; or a value of the wrong
    /// type (serde's message names the key and the line; control characters
    /// from the file are escaped, so the message stays one line).
    #[error("not a valid {kind} file: {}", one_line(&source.to_string()))]
    Syntax {
        /// "policy", "learning-curve" or "part".
        kind: &'static str,
        /// serde's error.
        #[source]
        source: serde_json::Error,
    },
    /// Another kind of file, or another version or build.
    #[error(transparent)]
    Header(#[from] HeaderError),
    /// A number outside its range (closed).
    #[error(
        "field \"{field}\" is {}, outside [{}, {}]{unit}",
        format_number(*.value), format_number(*.min), format_number(*.max)
    )]
    Range {
        /// The field, as `trials[1].returns[2]`.
        field: String,
        /// Its value.
        value: f64,
        /// The smallest value allowed.
        min: f64,
        /// The largest.
        max: f64,
        /// The unit, with a leading space ("" for none).
        unit: &'static str,
    },
    /// What only this format can get wrong, at `field`.
    #[error("field \"{field}\": {problem}")]
    Field {
        /// The field, as `model.foot_mass`.
        field: String,
        /// The problem.
        #[source]
        problem: P,
    },
}

impl<P: std::error::Error + 'static> FileError<P> {
    /// A syntax error of a `kind` file.
    pub fn syntax(kind: &'static str, source: serde_json::Error) -> Self {
        Self::Syntax { kind, source }
    }

    /// A problem `P` at `field`.
    pub fn field(field: impl Into<String>, problem: P) -> Self {
        Self::Field {
            field: field.into(),
            problem,
        }
    }

    /// Checks that `value` at `field` lies in [`min`, `max`] (`unit` with a leading space).
    pub fn check_range(
        field: impl FnOnce() -> String,
        value: f64,
        [min, max]: [f64; 2],
        unit: &'static str,
    ) -> Result<(), Self> {
        if (min..=max).contains(&value) {
            return Ok(());
        }
        Err(Self::Range {
            field: field(),
            value,
            min,
            max,
            unit,
        })
    }
}

/// `message` with its control characters escaped (`\n` for a newline), since
/// serde quotes a file's own keys verbatim.
fn one_line(message: &str) -> String {
    message
        .chars()
        .map(|c| {
            if c.is_control() {
                c.escape_debug().to_string()
            } else {
                c.to_string()
            }
        })
        .collect()
}

/// Parses `text` as JSON into `T` (typed, straight from the text), with
/// serde's error as a syntax error of a `kind` file.
pub fn parse<T: serde::de::DeserializeOwned, P: std::error::Error + 'static>(
    text: &str,
    kind: &'static str,
) -> Result<T, FileError<P>> {
    serde_json::from_str(text).map_err(|e| FileError::syntax(kind, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A key with a newline in it (JSON `\n`) is named on one line.
    #[test]
    fn a_key_with_a_newline_is_reported_on_one_line() {
        #[derive(Debug, serde::Deserialize)]
        #[serde(deny_unknown_fields)]
        #[allow(dead_code)]
        struct Part {
            best: f64,
        }
        let e = parse::<Part, std::fmt::Error>(r#"{"be\nst": 1}"#, "part").unwrap_err();
        let m = e.to_string();
        assert!(!m.contains('\n'), "{m}");
        assert!(m.contains(r"unknown field `be\nst`"), "{m}");
    }
}
