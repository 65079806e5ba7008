//! The `--out` folder of `lcl figures`, whole or not at all: its files are
//! written into a temporary folder beside it, which then takes its place (an
//! old folder is renamed away first and removed after). A full disk or an
//! interrupt leaves the old folder, or none, never a part of a set.

use std::io::Write;
use std::path::Path;

use crate::out_file::{parent_of, plain, resolve, temp_prefix};

/// What a figures folder may hold: a run's own files, which a new run replaces.
fn is_ours(name: &str) -> bool {
    name == "index.json" || name.ends_with(".svg")
}

/// Checks now that `dir` can take the folder: absent, or a folder of figures
/// only (anything else in it would be lost with it), in a writable parent.
pub fn check_dir(dir: &Path) -> Result<(), String> {
    let fail = |why: String| format!("--out {}: {why}", dir.display());
    let target = resolve(dir);
    if let Ok(meta) = std::fs::metadata(&target) {
        if !meta.is_dir() {
            return Err(fail("not a directory".into()));
        }
        let entries = std::fs::read_dir(&target).map_err(|e| fail(plain(e)))?;
        for entry in entries {
            let name = entry.map_err(|e| fail(plain(e)))?.file_name();
            let name = name.to_string_lossy();
            if !is_ours(&name) {
                return Err(fail(format!(
                    "holds {name:?}, which is not a figure; the folder is replaced whole, so give a new folder or one of figures only"
                )));
            }
        }
    }
    tempfile::Builder::new()
        .prefix(&temp_prefix(&target))
        .tempdir_in(parent_of(&target))
        .map(drop)
        .map_err(|e| fail(plain(e)))
}

/// Writes `files` (name, content) as the folder `dir`, replacing an old one.
pub fn write_dir(dir: &Path, files: &[(String, String)]) -> Result<(), String> {
    check_dir(dir)?;
    let fail = |why: String| format!("--out {}: {why}", dir.display());
    let target = resolve(dir);
    let parent = parent_of(&target);
    let prefix = temp_prefix(&target);
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix).suffix(".partial");
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o777));
    }
    let fresh = builder.tempdir_in(parent).map_err(|e| fail(plain(e)))?;
    for (name, text) in files {
        let write = || -> std::io::Result<()> {
            let mut f = std::fs::File::create(fresh.path().join(name))?;
            f.write_all(text.as_bytes())?;
            f.sync_all()
        };
        write().map_err(|e| fail(format!("{name}: {e}")))?;
    }
    // The old folder goes aside (renamed over an empty temporary folder),
    // the new one takes its place, then the old one is removed with `aside`.
    let aside = tempfile::Builder::new()
        .prefix(&temp_prefix(&target))
        .suffix(".old")
        .tempdir_in(parent)
        .map_err(|e| fail(plain(e)))?;
    let had_old = target.is_dir();
    if had_old {
        std::fs::rename(&target, aside.path()).map_err(|e| fail(plain(e)))?;
    }
    if let Err(e) = std::fs::rename(fresh.path(), &target) {
        if had_old {
            let _ = std::fs::rename(aside.path(), &target);
        }
        return Err(fail(e.to_string()));
    }
    // In place now: the temporary folder's guard must not remove it.
    let _ = fresh.keep();
    Ok(())
}

#[cfg(test)]
mod tests {
    use crate::out_dir::{check_dir, write_dir};

    fn names(dir: &std::path::Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .expect("list")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_folder_is_replaced_whole_and_a_foreign_one_refused() {
        let root = tempfile::tempdir().expect("temp dir");
        let out = root.path().join("figs");
        let set = |n: usize| -> Vec<(String, String)> {
            (0..n)
                .map(|i| (format!("f{i}.svg"), format!("<svg>{i}</svg>")))
                .collect()
        };
        write_dir(&out, &set(3)).expect("new folder");
        assert_eq!(names(&out), ["f0.svg", "f1.svg", "f2.svg"]);
        write_dir(&out, &set(1)).expect("replaced");
        assert_eq!(names(&out), ["f0.svg"], "the old set is gone whole");
        assert_eq!(names(root.path()), ["figs"], "no temporary folder is left");
        // A write that fails midway (here a name no folder can take, as a
        // full disk would fail it) leaves the old set and no temporary folder.
        let mut broken = set(2);
        broken.push(("no/such/dir.svg".into(), "<svg/>".into()));
        assert!(write_dir(&out, &broken).is_err());
        assert_eq!(names(&out), ["f0.svg"]);
        assert_eq!(names(root.path()), ["figs"]);
        std::fs::write(out.join("notes.txt"), "mine").expect("write");
        let e = check_dir(&out).expect_err("a foreign file");
        assert!(e.contains("\"notes.txt\""), "{e}");
        let file = root.path().join("file");
        std::fs::write(&file, "x").expect("write");
        assert!(
            check_dir(&file)
                .expect_err("a file")
                .contains("not a directory")
        );
    }
}
