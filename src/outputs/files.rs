//! Writing files safely: only regular files are written or replaced, a whole
//! set of files is swapped in as one, and every target is checked before the
//! long work that produces its text.
//!
//! - [`check_targets`]: each target must be absent or a regular file (a folder,
//!   a symbolic link, a FIFO or a device is refused), and the nearest existing
//!   folder above it must be a folder we can create files in (checked by
//!   creating and removing a probe file). Commands call it before they compute.
//! - [`write_files`]: checks again, writes every text into a fresh staging
//!   folder beside its target's folder, then moves each file over its target
//!   (the old file kept in the staging folder until all have moved). A failure
//!   at any step moves the old files back, so either every target holds its
//!   new text or every target is as it was. Only the named targets are touched:
//!   other files in the folder (hand-written ones in `proofs/`) are never
//!   removed.
//!
//! Every error is an [`Error::File`] (exit status 2) naming the path.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// What a path is, in words, from its own metadata (links not followed).
fn kind(m: &std::fs::Metadata) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    let t = m.file_type();
    if t.is_file() {
        "a regular file"
    } else if t.is_dir() {
        "a folder"
    } else if t.is_symlink() {
        "a symbolic link"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a regular file"
    }
}

fn refuse(path: &Path, why: impl std::fmt::Display) -> Error {
    Error::File(format!("{}: {why}", crate::error::show_path(path)))
}

/// The folder a target goes in (`.` for a bare file name).
fn folder_of(path: &Path) -> PathBuf {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

static COUNTER: AtomicUsize = AtomicUsize::new(0);

/// A name no other run of this process or another uses.
fn fresh_name(stem: &str) -> String {
    format!(
        ".{stem}.redimu-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

/// Refuses a target that exists and is not a regular file, and a path written with a
/// final `/` (it names a folder; `Path::file_name` drops the slash, so `new/` passed as
/// the file `new` until the write failed, after the work).
pub fn check_regular(path: &Path) -> Result<()> {
    if path.file_name().is_none() {
        return Err(refuse(path, "not a file name"));
    }
    if path.as_os_str().as_encoded_bytes().ends_with(b"/") {
        return Err(refuse(
            path,
            "ends with '/', so it names a folder, not a file",
        ));
    }
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_file() => Ok(()),
        Ok(m) => Err(refuse(
            path,
            format!(
                "exists and is {}; only a regular file is replaced",
                kind(&m)
            ),
        )),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
        Err(e) => Err(refuse(path, e)),
    }
}

/// The nearest existing folder at or above `dir`, refusing a non-folder.
fn existing_folder(dir: &Path) -> Result<PathBuf> {
    let mut d = dir.to_path_buf();
    loop {
        match std::fs::metadata(&d) {
            Ok(m) if m.is_dir() => return Ok(d),
            Ok(m) => {
                return Err(refuse(
                    &d,
                    format!(
                        "is {}, not a folder",
                        kind(&std::fs::symlink_metadata(&d).unwrap_or(m))
                    ),
                ))
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => match d.parent() {
                Some(p) if !p.as_os_str().is_empty() => d = p.to_path_buf(),
                _ => return Ok(PathBuf::from(".")),
            },
            Err(e) => return Err(refuse(&d, e)),
        }
    }
}

/// Checks that a file can be created in `dir` (or the folder that will hold it).
fn check_folder_writable(dir: &Path) -> Result<()> {
    let top = existing_folder(dir)?;
    let probe = top.join(fresh_name("probe"));
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&probe)
        .map_err(|e| refuse(&top, format!("cannot create files here: {e}")))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// Checks every target before the work that produces it: each absent or a
/// regular file, each in a folder (existing or to be created) that we can
/// write in.
pub fn check_targets(paths: &[&Path]) -> Result<()> {
    for p in paths {
        check_regular(p)?;
        check_folder_writable(&folder_of(p))?;
    }
    Ok(())
}

/// [`check_targets`] for one file whose folder must already exist (nothing is
/// created for `optimize --write` and `--table`).
pub fn check_file_in_folder(path: &Path) -> Result<()> {
    let dir = folder_of(path);
    if !dir.is_dir() {
        return Err(refuse(path, "not a file in an existing folder"));
    }
    check_targets(&[path])
}

/// Checks a set of files `names` inside the folder `dir`: `dir` absent or a
/// folder, each file absent or regular, and `dir` writable.
pub fn check_set(dir: &Path, names: &[String]) -> Result<()> {
    if let Ok(m) = std::fs::metadata(dir) {
        if !m.is_dir() {
            return Err(refuse(dir, format!("is {}, not a folder", kind(&m))));
        }
    }
    let paths: Vec<PathBuf> = names.iter().map(|n| dir.join(n)).collect();
    let refs: Vec<&Path> = paths.iter().map(PathBuf::as_path).collect();
    check_targets(&refs)
}

/// Refuses a target that is one of the command's `inputs` (the same file under any
/// spelling: same device and inode, links followed), before any work: writing it
/// would replace the file being read.
pub fn check_not_input(targets: &[&Path], inputs: &[&Path]) -> Result<()> {
    use std::os::unix::fs::MetadataExt;
    let id = |p: &Path| std::fs::metadata(p).ok().map(|m| (m.dev(), m.ino()));
    for t in targets {
        let Some(tid) = id(t) else { continue };
        if let Some(i) = inputs.iter().find(|i| id(i) == Some(tid)) {
            return Err(refuse(
                t,
                format!(
                    "is the input file {}; write elsewhere",
                    crate::error::show_path(i)
                ),
            ));
        }
    }
    Ok(())
}

/// Refuses `-` as a folder of output files (`analyze --csv -`): `-` means standard
/// output elsewhere, and several files cannot go there; a folder of that name is
/// written `./-`.
pub fn check_not_dash(option: &str, dir: &Path) -> Result<()> {
    if dir.as_os_str() == "-" {
        return Err(Error::Usage(format!(
            "{option} -: a folder is needed (several files are written; standard output \
             cannot take them); for a folder named '-' write ./-"
        )));
    }
    Ok(())
}

/// A move done by [`write_files`], to undo on failure.
struct Moved {
    target: PathBuf,
    /// Where the old file went, if there was one.
    old: Option<PathBuf>,
}

fn undo(done: &[Moved]) {
    for m in done.iter().rev() {
        match &m.old {
            Some(old) => {
                let _ = std::fs::rename(old, &m.target);
            }
            None => {
                let _ = std::fs::remove_file(&m.target);
            }
        }
    }
}

/// Writes every `(path, text)` or none: the texts go into a fresh staging
/// folder beside each target's folder, then each is moved over its target;
/// on any failure the old files are moved back. Returns the paths written.
pub fn write_files(files: &[(PathBuf, String)]) -> Result<Vec<PathBuf>> {
    let refs: Vec<&Path> = files.iter().map(|(p, _)| p.as_path()).collect();
    check_targets(&refs)?;
    for (i, p) in refs.iter().enumerate() {
        if refs[..i].contains(p) {
            return Err(refuse(p, "written twice by one command"));
        }
    }
    let mut stages: Vec<(PathBuf, PathBuf)> = Vec::new();
    let mut created: Vec<PathBuf> = Vec::new();
    let result = stage_and_move(files, &mut stages, &mut created);
    for (_, stage) in &stages {
        let _ = std::fs::remove_dir_all(stage);
    }
    if result.is_err() {
        // The folders this run created, deepest first: each removed if it is empty (a
        // failed write leaves no new folder behind; a folder that holds a file is kept).
        for d in created.iter().rev() {
            let _ = std::fs::remove_dir(d);
        }
    }
    result.map(|_| refs.iter().map(|p| p.to_path_buf()).collect())
}

/// Creates `dir` and its missing parents, recording in `created` each folder made
/// (outermost first).
fn create_folders(dir: &Path, created: &mut Vec<PathBuf>) -> Result<()> {
    let mut missing = Vec::new();
    let mut d = dir.to_path_buf();
    while !d.as_os_str().is_empty() && std::fs::symlink_metadata(&d).is_err() {
        missing.push(d.clone());
        match d.parent() {
            Some(p) => d = p.to_path_buf(),
            None => break,
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| refuse(dir, format!("cannot create: {e}")))?;
    created.extend(missing.into_iter().rev());
    Ok(())
}

fn stage_and_move(
    files: &[(PathBuf, String)],
    stages: &mut Vec<(PathBuf, PathBuf)>,
    created: &mut Vec<PathBuf>,
) -> Result<()> {
    // 1. Stage every text.
    let mut staged = Vec::new();
    for (i, (path, text)) in files.iter().enumerate() {
        let dir = folder_of(path);
        create_folders(&dir, created)?;
        let stage = match stages.iter().find(|(d, _)| *d == dir) {
            Some((_, s)) => s.clone(),
            None => {
                let base = dir
                    .file_name()
                    .map(|n| n.to_string_lossy().into_owned())
                    .unwrap_or_else(|| "out".into());
                let parent = folder_of(&dir);
                let s = if dir.file_name().is_some() && parent.is_dir() {
                    parent.join(fresh_name(&base))
                } else {
                    dir.join(fresh_name("stage"))
                };
                std::fs::create_dir(&s).map_err(|e| refuse(&s, format!("cannot create: {e}")))?;
                stages.push((dir.clone(), s.clone()));
                s
            }
        };
        let new = stage.join(format!("new-{i}"));
        std::fs::write(&new, text).map_err(|e| refuse(path, format!("cannot write: {e}")))?;
        staged.push((path.clone(), new, stage.join(format!("old-{i}"))));
    }
    // 2. Move each in, keeping the old file, undoing everything on failure.
    let mut done: Vec<Moved> = Vec::new();
    for (target, new, old) in staged {
        let step = (|| -> Result<Moved> {
            check_regular(&target)?;
            let had = std::fs::symlink_metadata(&target).is_ok();
            if had {
                std::fs::rename(&target, &old)
                    .map_err(|e| refuse(&target, format!("cannot replace: {e}")))?;
            }
            let moved = Moved {
                target: target.clone(),
                old: had.then(|| old.clone()),
            };
            if let Err(e) = std::fs::rename(&new, &target) {
                undo(std::slice::from_ref(&moved));
                return Err(refuse(&target, format!("cannot write: {e}")));
            }
            Ok(moved)
        })();
        match step {
            Ok(m) => done.push(m),
            Err(e) => {
                undo(&done);
                return Err(e);
            }
        }
    }
    Ok(())
}

/// Writes one file through [`write_files`].
pub fn write_file(path: &Path, text: &str) -> Result<()> {
    write_files(&[(path.to_path_buf(), text.to_string())]).map(|_| ())
}

/// `path` made absolute, with the longest existing prefix resolved through
/// its links, so two spellings of one place compare equal. A `..` is taken as the
/// system takes it: the parent of the place reached so far, through its links when it
/// exists (`std::path::absolute` keeps `out/../e.md`, which then seemed inside `out`).
pub fn resolved(path: &Path) -> PathBuf {
    use std::path::Component;
    let given = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    let mut abs = PathBuf::new();
    for c in given.components() {
        match c {
            Component::ParentDir => {
                abs = std::fs::canonicalize(&abs).unwrap_or(abs);
                abs.pop();
            }
            Component::CurDir => {}
            c => abs.push(c),
        }
    }
    let mut head = abs.clone();
    let mut tail = Vec::new();
    loop {
        if let Ok(c) = std::fs::canonicalize(&head) {
            let mut out = c;
            for t in tail.iter().rev() {
                out.push(t);
            }
            return out;
        }
        match (head.file_name().map(|n| n.to_os_string()), head.parent()) {
            (Some(n), Some(p)) => {
                tail.push(n);
                head = p.to_path_buf();
            }
            _ => return abs,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("redimu-files-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    /// `new/` names a folder: refused before the work (it passed as the file `new` and
    /// failed at the write, after `optimize --write new/` had searched).
    #[test]
    fn a_target_ending_in_a_slash_is_refused() {
        let d = scratch("slash");
        let t = PathBuf::from(format!("{}/new/", d.display()));
        let e = check_file_in_folder(&t).unwrap_err().to_string();
        assert!(e.contains("ends with '/'"), "{e}");
        assert!(check_targets(&[t.as_path()]).is_err());
        assert!(check_targets(&[d.join("new").as_path()]).is_ok());
        let _ = std::fs::remove_dir_all(&d);
    }

    /// A set that fails while it is moved in leaves no folder it created behind (a
    /// failed `derive --out NEW` left an empty NEW).
    #[test]
    fn a_failed_set_removes_the_folders_it_created() {
        let d = scratch("created");
        let top = d.join("nd");
        // The second file's folder is the first file: the move of the first is refused.
        let files = vec![
            (top.join("x"), "1".to_string()),
            (top.join("x").join("y"), "2".to_string()),
        ];
        assert!(write_files(&files).is_err());
        assert!(!top.exists(), "{} left behind", top.display());
        let left: Vec<_> = std::fs::read_dir(&d).unwrap().collect();
        assert!(left.is_empty(), "{left:?}");
        let _ = std::fs::remove_dir_all(&d);
    }
}
