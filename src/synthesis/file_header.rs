//! The `format` and `version` fields that open every file the core writes
//! (policy and learning-curve files), and their check.

/// A file of another kind or version.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum HeaderError {
    /// The `format` tag is not the expected one.
    #[error("field \"format\" is {found:?}, expected {expected:?}")]
    Format {
        /// The file's tag.
        found: String,
        /// The tag this reader reads.
        expected: &'static str,
    },
    /// The `version` is not the one this program reads.
    #[error("field \"version\" is {found}, this program reads version {expected}")]
    Version {
        /// The file's version.
        found: u32,
        /// The version this program reads.
        expected: u32,
    },
}

/// Checks a file's (`format`, `version`) against the (format, version) this program reads.
pub fn check_header(found: (&str, u32), expected: (&'static str, u32)) -> Result<(), HeaderError> {
    let ((format, version), (want_format, want_version)) = (found, expected);
    if format != want_format {
        return Err(HeaderError::Format {
            found: format.to_owned(),
            expected: want_format,
        });
    }
    if version != want_version {
        return Err(HeaderError::Version {
            found: version,
            expected: want_version,
        });
    }
    Ok(())
}
