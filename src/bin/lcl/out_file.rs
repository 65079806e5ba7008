//! The `--out` file of a command: checked before the work, written after it,
//! whole or not at all. The text goes to a temporary file in the target's
//! directory, is flushed to disk, and is renamed over the target: a full disk
//! or an interrupt leaves the old file as it was, and of two writers the last
//! rename wins with one whole result.

use std::io::Write;
use std::path::{Path, PathBuf};

use serde_json::Value;

use crate::error::CliResult;
use crate::input_file::file_kind;
use crate::output::Out;

/// The file a write to `path` replaces: `path` with its symlinks followed
/// (a dangling link's target too), so the link itself stays a link.
pub fn resolve(path: &Path) -> PathBuf {
    if let Ok(real) = std::fs::canonicalize(path) {
        return real;
    }
    match std::fs::read_link(path) {
        Ok(link) => parent_of(path).join(link),
        Err(_) => path.to_path_buf(),
    }
}

/// The directory an entry at `path` is in ("." for a bare name).
pub fn parent_of(path: &Path) -> &Path {
    path.parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
}

/// `.NAME.` — the start of the name of a temporary entry beside `path`.
pub fn temp_prefix(path: &Path) -> String {
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned());
    format!(".{}.", name.unwrap_or_else(|| "lcl".into()))
}

/// An I/O error as the system says it, without the random name of the
/// temporary file that `tempfile` adds (the messages name the target).
pub fn plain(e: std::io::Error) -> String {
    let text = e.to_string();
    match text.rfind(" at path \"") {
        Some(i) => text[..i].to_owned(),
        None => text,
    }
}

/// Checks now that the result can be written to `path`, so a bad path fails
/// before the work: an existing entry must be a regular file (a FIFO, a
/// device or a directory is refused without opening it), and its directory
/// must take a new file. Nothing at `path` is created or changed.
pub fn check_writable(path: &Path) -> Result<(), String> {
    let fail = |why: String| format!("cannot write {}: {why}", path.display());
    let target = resolve(path);
    if let Ok(meta) = std::fs::metadata(&target) {
        if !meta.is_file() {
            return Err(fail(format!("not a regular file ({})", file_kind(&meta))));
        }
        if meta.permissions().readonly() {
            return Err(fail("the file is read-only".into()));
        }
    }
    // The temporary file the write will rename, made and removed again.
    tempfile::Builder::new()
        .prefix(&temp_prefix(&target))
        .suffix(".partial")
        .tempfile_in(parent_of(&target))
        .map(drop)
        .map_err(|e| fail(plain(e)))
}

/// Checks every given `--out` path (see [`check_writable`]).
pub fn check_out(path: Option<&Path>) -> Result<(), String> {
    path.map_or(Ok(()), check_writable)
}

/// Writes `text` to `path` whole or not at all (see the module doc); a new
/// file gets the usual permissions (0o666 less the umask), a replaced one keeps its own.
pub fn write_out(path: &Path, text: &str) -> Result<(), String> {
    let fail = |why: String| format!("cannot write {}: {why}", path.display());
    let target = resolve(path);
    let old = std::fs::metadata(&target).ok().filter(|m| m.is_file());
    let prefix = temp_prefix(&target);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".partial");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    let mut tmp = builder
        .tempfile_in(parent_of(&target))
        .map_err(|e| fail(plain(e)))?;
    tmp.write_all(text.as_bytes())
        .and_then(|()| tmp.as_file().sync_all())
        .map_err(|e| fail(plain(e)))?;
    if let Some(old) = old {
        std::fs::set_permissions(tmp.path(), old.permissions()).map_err(|e| fail(e.to_string()))?;
    }
    tmp.persist(&target)
        .map_err(|e| fail(e.error.to_string()))?;
    Ok(())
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
    use crate::out_file::{check_writable, write_out};

    #[test]
    fn the_check_leaves_no_new_file_and_keeps_an_old_one() {
        let dir = tempfile::tempdir().expect("temp dir");
        let fresh = dir.path().join("new.json");
        assert_eq!(check_writable(&fresh), Ok(()));
        assert!(!fresh.exists(), "the check left {}", fresh.display());
        let old = dir.path().join("old.json");
        std::fs::write(&old, "earlier results").expect("write");
        assert_eq!(check_writable(&old), Ok(()));
        assert_eq!(
            std::fs::read_to_string(&old).expect("read"),
            "earlier results"
        );
        let refused = check_writable(dir.path()).expect_err("a directory");
        assert!(
            refused.contains("not a regular file (a directory)"),
            "{refused}"
        );
        assert!(check_writable(&dir.path().join("no/such/dir.json")).is_err());
        let entries = std::fs::read_dir(dir.path()).expect("list").count();
        assert_eq!(entries, 1, "only old.json is left");
    }

    #[test]
    fn a_write_replaces_the_file_through_a_symlink_and_keeps_its_mode() {
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().expect("temp dir");
        let real = dir.path().join("real.json");
        std::fs::write(&real, "old").expect("write");
        std::fs::set_permissions(&real, std::fs::Permissions::from_mode(0o640)).expect("chmod");
        let link = dir.path().join("link.json");
        std::os::unix::fs::symlink(&real, &link).expect("symlink");
        write_out(&link, "new").expect("write through the link");
        assert_eq!(std::fs::read_to_string(&real).expect("read"), "new");
        assert!(std::fs::symlink_metadata(&link).expect("link").is_symlink());
        let mode = std::fs::metadata(&real).expect("meta").permissions().mode();
        assert_eq!(mode & 0o777, 0o640);
        assert_eq!(std::fs::read_dir(dir.path()).expect("list").count(), 2);
    }
}
