//! The text of a file the user hands in (a policy file, a learning curve):
//! UTF-8, an optional byte-order mark, and a size cap. Shared by the CLI, which
//! reads the bytes from disk, and the browser app, which gets them from a file
//! picker; this module itself never touches a file system.

use thiserror::Error;

/// Largest file accepted, in bytes (64 MiB). The largest policy or curve file
/// the programs write is a few MiB; the cap keeps a wrong file (a disk image,
/// `/dev/zero`) from exhausting memory.
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// The UTF-8 byte-order mark some editors put at the start of a text file.
const BOM: &[u8] = b"\xEF\xBB\xBF";

/// Why bytes are not acceptable text.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
pub enum FileTextError {
    /// More than [`MAX_FILE_BYTES`] bytes.
    #[error("the file is larger than the limit of {} MiB ({MAX_FILE_BYTES} bytes)", MAX_FILE_BYTES >> 20)]
    TooLarge,
    /// Not UTF-8; `offset` is the first bad byte, counted from the start of
    /// the file (a byte-order mark included).
    #[error("the file is not UTF-8 text: invalid byte sequence at byte offset {offset}")]
    InvalidUtf8 {
        /// Byte offset of the first invalid (or truncated) sequence.
        offset: usize,
    },
}

/// Checks a file's length in bytes against [`MAX_FILE_BYTES`] (lets a reader
/// refuse a file from its size alone, before reading it).
pub fn check_len(len: u64) -> Result<(), FileTextError> {
    if len > MAX_FILE_BYTES as u64 {
        Err(FileTextError::TooLarge)
    } else {
        Ok(())
    }
}

/// The text of a file's bytes: at most [`MAX_FILE_BYTES`], UTF-8, with a
/// leading byte-order mark removed.
pub fn decode(bytes: &[u8]) -> Result<&str, FileTextError> {
    check_len(bytes.len() as u64)?;
    let (skip, body) = match bytes.strip_prefix(BOM) {
        Some(rest) => (BOM.len(), rest),
        None => (0, bytes),
    };
    std::str::from_utf8(body).map_err(|e| FileTextError::InvalidUtf8 {
        offset: skip + e.valid_up_to(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_text_passes_unchanged() {
        assert_eq!(decode(b"{\"a\": 1}"), Ok("{\"a\": 1}"));
        assert_eq!(decode(b""), Ok(""));
        assert_eq!(decode("γ = 0.004".as_bytes()), Ok("γ = 0.004"));
    }

    #[test]
    fn a_byte_order_mark_is_removed() {
        assert_eq!(decode(b"\xEF\xBB\xBF{}"), Ok("{}"));
        assert_eq!(decode(b"\xEF\xBB\xBF"), Ok(""));
        // Only one mark is a mark; a second is text (U+FEFF).
        assert_eq!(decode(b"\xEF\xBB\xBF\xEF\xBB\xBF"), Ok("\u{FEFF}"));
    }

    #[test]
    fn invalid_utf8_names_the_offset() {
        assert_eq!(
            decode(b"{\"a\": \xFF}"),
            Err(FileTextError::InvalidUtf8 { offset: 6 })
        );
        // Offsets count the mark too, so they point into the file as it is.
        assert_eq!(
            decode(b"\xEF\xBB\xBFab\xC3"),
            Err(FileTextError::InvalidUtf8 { offset: 5 })
        );
        // A lone half of a mark is not a mark.
        assert_eq!(
            decode(b"\xEF\xBBx"),
            Err(FileTextError::InvalidUtf8 { offset: 0 })
        );
        let message = decode(b"ab\x80").unwrap_err().to_string();
        assert!(message.contains("offset 2"), "{message}");
    }

    #[test]
    fn the_size_cap_holds_at_its_edge() {
        assert_eq!(check_len(MAX_FILE_BYTES as u64), Ok(()));
        assert_eq!(
            check_len(MAX_FILE_BYTES as u64 + 1),
            Err(FileTextError::TooLarge)
        );
        assert_eq!(check_len(u64::MAX), Err(FileTextError::TooLarge));
        let at_cap = vec![b' '; MAX_FILE_BYTES];
        assert_eq!(decode(&at_cap).map(str::len), Ok(MAX_FILE_BYTES));
        let over = vec![b' '; MAX_FILE_BYTES + 1];
        assert_eq!(decode(&over), Err(FileTextError::TooLarge));
        assert!(
            FileTextError::TooLarge.to_string().contains("64 MiB"),
            "{}",
            FileTextError::TooLarge
        );
    }
}
