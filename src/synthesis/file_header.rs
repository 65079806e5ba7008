//! The `format` and `version` fields that open every file the programs
//! write (policy, learning-curve and part files), the build that wrote a
//! part, and their check.

/// A file of another kind, version or build.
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
    /// Written by another build, whose results may differ in their bits.
    #[error(
        "field \"crate_version\" is {found:?}, but this is version {expected}: results of two builds are not combined"
    )]
    Build {
        /// The version of the build that wrote the file.
        found: String,
        /// This build's version.
        expected: &'static str,
    },
}

/// This build's version (`CARGO_PKG_VERSION`), recorded in the files it writes.
pub const CRATE_VERSION: &str = env!("CARGO_PKG_VERSION");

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

/// Checks that a file was written by this build.
pub fn check_build(found: &str) -> Result<(), HeaderError> {
    if found == CRATE_VERSION {
        Ok(())
    } else {
        Err(HeaderError::Build {
            found: found.to_owned(),
            expected: CRATE_VERSION,
        })
    }
}
