//! Reading a file the user names (a policy file): it must be a regular file
//! (not a directory, FIFO or device such as `/dev/zero`) of at most
//! [`MAX_FILE_BYTES`]; its text is decoded by the core's `file_text`, the same
//! code the browser app uses for an uploaded file.

use std::fs::File;
use std::io::Read;
use std::path::Path;

use limit_cycle_lab::synthesis::file_text::{MAX_FILE_BYTES, check_len, decode};

/// The text of the file at `path`, or a message naming the path.
pub fn read_text(path: &Path) -> Result<String, String> {
    let fail = |why: String| format!("cannot read {}: {why}", path.display());
    let meta = std::fs::metadata(path).map_err(|e| fail(e.to_string()))?;
    // Refused from the metadata alone: opening a FIFO would block, and a
    // device may never end.
    if !meta.is_file() {
        return Err(fail(format!("not a regular file ({})", file_kind(&meta))));
    }
    check_len(meta.len()).map_err(|e| fail(e.to_string()))?;
    let file = File::open(path).map_err(|e| fail(e.to_string()))?;
    // The file may grow after the size check: read one byte over the cap at
    // most, so that `decode` sees it is too large.
    let mut bytes = Vec::new();
    file.take(MAX_FILE_BYTES as u64 + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| fail(e.to_string()))?;
    // Checked in place, then the bytes become the text without a copy
    // (less a byte-order mark), so the read costs the file's size once.
    let mark = bytes.len() - decode(&bytes).map_err(|e| fail(e.to_string()))?.len();
    bytes.drain(..mark);
    String::from_utf8(bytes).map_err(|e| fail(e.to_string()))
}

/// What a file that is not a regular file is, in words.
pub fn file_kind(meta: &std::fs::Metadata) -> &'static str {
    let t = meta.file_type();
    if t.is_dir() {
        return "a directory";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "a special file"
}
