//! The `--out` file of a command: checked before the work, written after it.

use std::path::Path;

use serde_json::Value;

use crate::error::CliResult;
use crate::output::Out;

/// Opens `path` for writing now, so a bad path fails before the work. An
/// existing file keeps its content until the result is written; a new one is
/// removed again, so a run that fails later leaves no empty file behind.
pub fn check_writable(path: &Path) -> Result<(), String> {
    let existed = path.exists();
    std::fs::OpenOptions::new()
        .write(true)
        .create(true)
        .truncate(false)
        .open(path)
        .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    if !existed {
        // Through a dangling symlink the new file is the link's target.
        let created = path.canonicalize().unwrap_or_else(|_| path.to_path_buf());
        let _ = std::fs::remove_file(created);
    }
    Ok(())
}

/// Checks every given `--out` path (see [`check_writable`]).
pub fn check_out(path: Option<&Path>) -> Result<(), String> {
    path.map_or(Ok(()), check_writable)
}

/// Writes the result to `path`.
pub fn write_out(path: &Path, text: &str) -> Result<(), String> {
    std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Writes `value` to `path` if given, and prints it if `print` (`--json`).
pub fn save_and_print(value: &Value, path: Option<&Path>, print: bool, out: &mut Out) -> CliResult {
    if let Some(path) = path {
        write_out(path, &format!("{value:#}"))?;
    }
    if print {
        out.json(value)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::out_file::check_writable;

    #[test]
    fn the_check_leaves_no_new_file_and_keeps_an_old_one() {
        let dir = std::env::temp_dir().join(format!("lcl-out-file-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("temp dir");
        let fresh = dir.join("new.json");
        assert_eq!(check_writable(&fresh), Ok(()));
        assert!(!fresh.exists(), "the check left {}", fresh.display());
        let old = dir.join("old.json");
        std::fs::write(&old, "earlier results").expect("write");
        assert_eq!(check_writable(&old), Ok(()));
        assert_eq!(
            std::fs::read_to_string(&old).expect("read"),
            "earlier results"
        );
        let refused = check_writable(&dir).expect_err("a directory");
        assert!(refused.starts_with("cannot write "), "{refused}");
        assert!(check_writable(&dir.join("no/such/dir.json")).is_err());
        let _ = std::fs::remove_dir_all(&dir);
    }
}
