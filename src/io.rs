//! File boundary: atomic writes and staged output folders, shared by every
//! command that writes files.
//!
//! Every output file is written to a temporary file in the destination
//! folder and renamed into place, so a failed run never leaves a
//! half-written file behind. Every command's whole output folder is built
//! in a hidden staging folder beside its destination ([`StagedDir`]) and
//! swapped in only on success, so a folder never mixes two runs' files and
//! a failed run leaves the previous folder as it was.

use std::io::Write;
use std::path::{Path, PathBuf};

/// An I/O failure, with the path it concerns.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The message already includes the OS error, so it is not also
    /// chained as a source (which would print it twice).
    #[error("{}: {error}", path.display())]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{}: cannot create the output folder: {error}", path.display())]
    Folder {
        path: PathBuf,
        error: std::io::Error,
    },
    /// An existing destination ridesim will not replace.
    #[error("{}: {reason}; give another --out or remove it", path.display())]
    NotReplaceable { path: PathBuf, reason: String },
    /// A run that would not fit on its file system.
    #[error("{}: the run needs about {needed} bytes ({:.1} MB) but only {free} bytes ({:.1} MB) are free on its file system", path.display(), *needed as f64 / 1e6, *free as f64 / 1e6)]
    NoSpace {
        path: PathBuf,
        needed: u64,
        free: u64,
    },
    /// An input path that is not a regular file (a folder, a FIFO, a device).
    #[error("{}: {what}: expected a regular file", path.display())]
    NotAFile { path: PathBuf, what: &'static str },
}

impl IoError {
    pub fn at(path: &Path, error: std::io::Error) -> Self {
        IoError::Io {
            path: path.to_path_buf(),
            error,
        }
    }
}

/// Creates `dir` and its parents if needed.
pub fn ensure_dir(dir: &Path) -> Result<(), IoError> {
    std::fs::create_dir_all(dir).map_err(|error| IoError::Folder {
        path: dir.to_path_buf(),
        error,
    })
}

/// The folder a file at `path` lives in (`.` for a bare file name).
fn parent_dir(path: &Path) -> PathBuf {
    match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// A hidden temporary file in `dir`, to be renamed onto its final name.
/// It is created readable by everyone the umask allows (0666 & !umask, as
/// any file a tool writes), not tempfile's private 0600, since it becomes
/// an output file.
pub fn temp_file_in(dir: &Path, suffix: &str) -> Result<tempfile::NamedTempFile, IoError> {
    let mut builder = tempfile::Builder::new();
    builder.prefix(".ridesim-").suffix(suffix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder.tempfile_in(dir).map_err(|e| IoError::at(dir, e))
}

/// Writes a file atomically: `fill` writes into a temporary file next to
/// `path`, which is renamed onto `path` only if `fill` succeeds.
pub fn write_atomic_with<F>(path: &Path, fill: F) -> Result<(), IoError>
where
    F: FnOnce(&mut dyn Write) -> std::io::Result<()>,
{
    let dir = parent_dir(path);
    ensure_dir(&dir)?;
    let mut tmp = temp_file_in(&dir, ".tmp")?;
    {
        let mut buffered = std::io::BufWriter::new(tmp.as_file_mut());
        fill(&mut buffered).map_err(|e| IoError::at(path, e))?;
        buffered.flush().map_err(|e| IoError::at(path, e))?;
    }
    tmp.persist(path).map_err(|e| IoError::at(path, e.error))?;
    Ok(())
}

/// Writes `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    write_atomic_with(path, |w| w.write_all(bytes))
}

/// A temporary path in `path`'s folder with the same extension, for writers
/// (such as the PNG encoder) that insist on opening a path themselves.
/// Rename it onto `path` with [`tempfile::TempPath::persist`].
pub fn temp_path_for(path: &Path) -> Result<tempfile::TempPath, IoError> {
    let dir = parent_dir(path);
    ensure_dir(&dir)?;
    let suffix = path
        .extension()
        .map(|e| format!(".{}", e.to_string_lossy()))
        .unwrap_or_default();
    Ok(temp_file_in(&dir, &suffix)?.into_temp_path())
}

/// Checks that `path` is a regular file (following symbolic links)
/// without opening it: a FIFO or a device would block the open or be read
/// forever, a folder cannot be read. A missing file passes, so the reader
/// reports it as it does.
pub fn ensure_regular_file(path: &Path) -> Result<(), IoError> {
    let meta = match std::fs::metadata(path) {
        Ok(m) => m,
        Err(_) => return Ok(()),
    };
    if meta.is_file() {
        return Ok(());
    }
    let what = if meta.is_dir() {
        "is a folder"
    } else {
        #[cfg(unix)]
        {
            use std::os::unix::fs::FileTypeExt;
            let t = meta.file_type();
            if t.is_fifo() {
                "is a FIFO (named pipe)"
            } else if t.is_socket() {
                "is a socket"
            } else if t.is_char_device() || t.is_block_device() {
                "is a device"
            } else {
                "is not a regular file"
            }
        }
        #[cfg(not(unix))]
        {
            "is not a regular file"
        }
    };
    Err(IoError::NotAFile {
        path: path.to_path_buf(),
        what,
    })
}

/// Bytes free to an unprivileged user on the file system holding `path`
/// (`statvfs`'s f_bavail); `None` where it cannot be told.
pub fn free_bytes(path: &Path) -> Option<u64> {
    #[cfg(unix)]
    {
        use std::os::unix::ffi::OsStrExt;
        let c = std::ffi::CString::new(path.as_os_str().as_bytes()).ok()?;
        // SAFETY: `c` is a valid NUL-terminated path and `st` a plain-data
        // out-parameter statvfs fills on success.
        let mut st: libc::statvfs = unsafe { std::mem::zeroed() };
        let rc = unsafe { libc::statvfs(c.as_ptr(), &mut st) };
        if rc != 0 {
            return None;
        }
        Some((st.f_bavail as u64).saturating_mul(st.f_frsize as u64))
    }
    #[cfg(not(unix))]
    {
        let _ = path;
        None
    }
}

/// Refuses a run whose outputs (about `needed` bytes) would not fit in the
/// space free where `probe` lives (the error names `shown`).
pub fn ensure_free_space(probe: &Path, shown: &Path, needed: u64) -> Result<(), IoError> {
    match free_bytes(probe) {
        Some(free) if free < needed => Err(IoError::NoSpace {
            path: shown.to_path_buf(),
            needed,
            free,
        }),
        _ => Ok(()),
    }
}

/// File name extensions of what ridesim writes: an existing folder holding
/// only such files (in any subfolders) is taken as an earlier output and
/// may be replaced; anything else in it makes ridesim refuse, so that
/// `--out .` or `--out ~` can never delete a user's files.
pub const OUTPUT_EXTENSIONS: [&str; 3] = ["csv", "png", "toml"];

/// Why the existing `dir` may not be replaced by a new output folder, if
/// it may not.
fn not_replaceable(dir: &Path) -> Option<String> {
    let meta = match std::fs::symlink_metadata(dir) {
        Ok(m) => m,
        Err(_) => return None,
    };
    if !meta.is_dir() {
        return Some("exists and is not a folder".to_string());
    }
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        let entries = match std::fs::read_dir(&d) {
            Ok(e) => e,
            Err(e) => return Some(format!("cannot be read ({e})")),
        };
        for entry in entries {
            let entry = match entry {
                Ok(e) => e,
                Err(e) => return Some(format!("cannot be read ({e})")),
            };
            let path = entry.path();
            let kind = match entry.file_type() {
                Ok(t) => t,
                Err(e) => return Some(format!("cannot be read ({e})")),
            };
            let ours = path
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| OUTPUT_EXTENSIONS.contains(&e));
            if kind.is_dir() {
                stack.push(path);
            } else if !(kind.is_file() && ours) {
                return Some(format!(
                    "holds {}, which ridesim does not write (it replaces only a folder of its own outputs: {})",
                    path.display(),
                    OUTPUT_EXTENSIONS.map(|e| format!("*.{e}")).join(", ")
                ));
            }
        }
    }
    None
}

/// A hidden folder beside `dest` named `.ridesim-<kind>-<dest name>-XXXXXX`,
/// readable as the umask allows (not tempfile's private 0700: it becomes
/// an output folder).
fn hidden_dir_beside(dest: &Path, kind: &str) -> Result<tempfile::TempDir, IoError> {
    let parent = parent_dir(dest);
    let name = dest
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".to_string());
    let prefix = format!(".ridesim-{kind}-{name}-");
    let mut builder = tempfile::Builder::new();
    builder.prefix(&prefix);
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o777));
    }
    builder
        .tempdir_in(&parent)
        .map_err(|error| IoError::Folder {
            path: parent.clone(),
            error,
        })
}

/// A command's output folder under construction: a hidden staging folder
/// beside the destination (same parent, so the same file system), into
/// which the command writes everything; [`StagedDir::commit`] swaps it in
/// (the old folder is renamed aside, the new one renamed in, the old one
/// removed), and dropping it uncommitted removes it, with the parent
/// folders it created. Until the commit the old folder stays intact.
#[derive(Debug)]
pub struct StagedDir {
    /// Where the folder goes (a symbolic link resolved to its target).
    dest: PathBuf,
    stage: Option<tempfile::TempDir>,
    /// Folders created to hold the stage, deepest last; removed (if
    /// empty) when the stage is dropped uncommitted.
    created: Vec<PathBuf>,
}

impl StagedDir {
    /// Creates the staging folder beside `dest`. Refuses, before anything
    /// is written, a `dest` that exists but is not a folder of ridesim's
    /// outputs.
    pub fn beside(dest: &Path) -> Result<StagedDir, IoError> {
        StagedDir::new(dest, None)
    }

    /// A staging folder beside `dest` for a command that writes only
    /// `parts` of it (paths relative to `dest`; see
    /// [`StagedDir::commit_parts`]). Refuses, before anything is written,
    /// a part that exists but is not a folder of ridesim's outputs.
    pub fn beside_parts(dest: &Path, parts: &[PathBuf]) -> Result<StagedDir, IoError> {
        StagedDir::new(dest, Some(parts))
    }

    fn new(dest: &Path, parts: Option<&[PathBuf]>) -> Result<StagedDir, IoError> {
        let dest = match std::fs::symlink_metadata(dest) {
            Ok(m) if m.file_type().is_symlink() => {
                std::fs::canonicalize(dest).map_err(|e| IoError::at(dest, e))?
            }
            _ => dest.to_path_buf(),
        };
        if dest.file_name().is_none() {
            return Err(IoError::NotReplaceable {
                path: dest,
                reason: "is not a folder name ridesim can replace".to_string(),
            });
        }
        match parts {
            None => {
                if let Some(reason) = not_replaceable(&dest) {
                    return Err(IoError::NotReplaceable { path: dest, reason });
                }
            }
            Some(parts) => {
                if dest.exists() && !dest.is_dir() {
                    return Err(IoError::NotReplaceable {
                        path: dest,
                        reason: "exists and is not a folder".to_string(),
                    });
                }
                for part in parts {
                    let path = dest.join(part);
                    if let Some(reason) = not_replaceable(&path) {
                        return Err(IoError::NotReplaceable { path, reason });
                    }
                }
            }
        }
        let parent = parent_dir(&dest);
        let mut created: Vec<PathBuf> = parent
            .ancestors()
            .take_while(|d| !d.as_os_str().is_empty() && !d.exists())
            .map(Path::to_path_buf)
            .collect();
        created.reverse();
        let mut staged = StagedDir {
            dest,
            stage: None,
            created,
        };
        ensure_dir(&parent)?;
        staged.stage = Some(hidden_dir_beside(&staged.dest, "stage")?);
        Ok(staged)
    }

    /// The staging folder: write everything here.
    pub fn path(&self) -> &Path {
        self.stage.as_ref().map_or(&self.dest, |s| s.path())
    }

    /// The destination the staging folder becomes on commit.
    pub fn dest(&self) -> &Path {
        &self.dest
    }

    /// Swaps the staged folder in for the destination: the old folder (if
    /// any) is renamed aside, the new one renamed onto the destination and
    /// the old one removed. If the swap fails, the old folder is put back.
    pub fn commit(mut self) -> Result<(), IoError> {
        if let Some(reason) = not_replaceable(&self.dest) {
            return Err(IoError::NotReplaceable {
                path: self.dest.clone(),
                reason,
            });
        }
        let Some(stage) = self.stage.take() else {
            return Ok(());
        };
        let old = if self.dest.exists() {
            let aside = hidden_dir_beside(&self.dest, "old")?;
            let old_path = aside.path().join("old");
            std::fs::rename(&self.dest, &old_path).map_err(|e| IoError::at(&self.dest, e))?;
            Some((aside, old_path))
        } else {
            None
        };
        let stage_path = stage.keep();
        if let Err(e) = std::fs::rename(&stage_path, &self.dest) {
            if let Some((_, old_path)) = &old {
                let _ = std::fs::rename(old_path, &self.dest);
            }
            let _ = std::fs::remove_dir_all(&stage_path);
            return Err(IoError::at(&self.dest, e));
        }
        self.created.clear();
        // The old folder goes with its hidden container (dropped here).
        drop(old);
        Ok(())
    }

    /// Moves each of `parts` (paths relative to the staging folder) to the
    /// same place below the destination, replacing what was there, and
    /// removes the staging folder: for a command (the study) whose
    /// destination holds other commands' folders too, so that only its own
    /// folders are replaced. If a move fails, the parts moved so far are
    /// put back as they were.
    pub fn commit_parts(mut self, parts: &[PathBuf]) -> Result<(), IoError> {
        let Some(stage) = self.stage.take() else {
            return Ok(());
        };
        let aside = hidden_dir_beside(&self.dest, "old")?;
        // (destination, where its old content went, if any).
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let result = (|| -> Result<(), IoError> {
            for (i, part) in parts.iter().enumerate() {
                let from = stage.path().join(part);
                let to = self.dest.join(part);
                if let Some(reason) = not_replaceable(&to) {
                    return Err(IoError::NotReplaceable { path: to, reason });
                }
                ensure_dir(&parent_dir(&to))?;
                let old = if to.exists() {
                    let old = aside.path().join(i.to_string());
                    std::fs::rename(&to, &old).map_err(|e| IoError::at(&to, e))?;
                    Some(old)
                } else {
                    None
                };
                done.push((to.clone(), old));
                std::fs::rename(&from, &to).map_err(|e| IoError::at(&to, e))?;
            }
            Ok(())
        })();
        if result.is_err() {
            for (to, old) in done.iter().rev() {
                let _ = std::fs::remove_dir_all(to);
                if let Some(old) = old {
                    let _ = std::fs::rename(old, to);
                }
            }
        } else {
            self.created.clear();
        }
        result
    }
}

impl Drop for StagedDir {
    fn drop(&mut self) {
        if let Some(stage) = self.stage.take() {
            drop(stage);
        }
        for dir in self.created.iter().rev() {
            // Only empty folders go: remove_dir refuses anything else.
            let _ = std::fs::remove_dir(dir);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn atomic_write_replaces_and_leaves_no_temp_files() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("sub/out.csv");
        write_atomic(&path, b"old").unwrap();
        write_atomic(&path, b"a,b\n1,2.5\n").unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "a,b\n1,2.5\n");
        let entries = std::fs::read_dir(path.parent().unwrap()).unwrap().count();
        assert_eq!(entries, 1, "only the output file remains");
    }

    #[cfg(unix)]
    #[test]
    fn outputs_are_not_private_to_the_owner() {
        // tempfile's default would be 0600; outputs get 0666 & !umask.
        use std::os::unix::fs::PermissionsExt;
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.csv");
        write_atomic(&path, b"x").unwrap();
        let mode = std::fs::metadata(&path).unwrap().permissions().mode();
        let umask = {
            // Probe the process umask with a plain file.
            let probe = dir.path().join("probe");
            std::fs::write(&probe, b"").unwrap();
            0o666 & !std::fs::metadata(&probe).unwrap().permissions().mode()
        };
        assert_eq!(mode & 0o777, 0o666 & !umask, "mode {mode:o}");
    }

    #[test]
    fn failed_fill_leaves_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("out.txt");
        let r = write_atomic_with(&path, |w| {
            w.write_all(b"partial")?;
            Err(std::io::Error::other("boom"))
        });
        assert!(r.is_err());
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
    }

    /// The staged folder replaces the old one whole on commit (no old file
    /// survives); dropped uncommitted, it leaves the old folder as it was,
    /// and no hidden folder remains either way.
    #[test]
    fn a_staged_folder_replaces_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("a/b/out");
        // Dropped uncommitted: the parents it created go too.
        {
            let s = StagedDir::beside(&dest).unwrap();
            write_atomic(&s.path().join("x.csv"), b"1").unwrap();
        }
        assert!(!dir.path().join("a").exists());
        write_atomic(&dest.join("old.csv"), b"old").unwrap();
        {
            let s = StagedDir::beside(&dest).unwrap();
            write_atomic(&s.path().join("new.csv"), b"new").unwrap();
        }
        assert!(dest.join("old.csv").exists() && !dest.join("new.csv").exists());
        let s = StagedDir::beside(&dest).unwrap();
        write_atomic(&s.path().join("new.csv"), b"new").unwrap();
        s.commit().unwrap();
        let names: Vec<_> = std::fs::read_dir(&dest)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names, vec![std::ffi::OsString::from("new.csv")]);
        assert_eq!(
            std::fs::read_dir(dest.parent().unwrap()).unwrap().count(),
            1
        );
    }

    /// A folder holding anything ridesim does not write is never replaced.
    #[test]
    fn a_folder_of_other_files_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("notes.txt"), b"mine").unwrap();
        let e = StagedDir::beside(dir.path()).unwrap_err().to_string();
        assert!(e.contains("notes.txt"), "{e}");
        assert!(StagedDir::beside(Path::new(".")).is_err());
    }

    /// Parts replace only themselves: a sibling folder stays.
    #[test]
    fn committed_parts_leave_other_folders_alone() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("results");
        write_atomic(&dest.join("README.md"), b"keep").unwrap();
        write_atomic(&dest.join("paper/old.csv"), b"old").unwrap();
        let parts = [PathBuf::from("paper"), PathBuf::from("k/x")];
        let s = StagedDir::beside_parts(&dest, &parts).unwrap();
        write_atomic(&s.path().join("paper/new.csv"), b"new").unwrap();
        write_atomic(&s.path().join("k/x/a.csv"), b"a").unwrap();
        s.commit_parts(&parts).unwrap();
        assert!(dest.join("README.md").exists());
        assert!(!dest.join("paper/old.csv").exists() && dest.join("paper/new.csv").exists());
        assert!(dest.join("k/x/a.csv").exists());
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no hidden folder left"
        );
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_not_a_regular_file() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("f.toml");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // SAFETY: a valid path; mkfifo only creates the node.
        if unsafe { libc::mkfifo(c.as_ptr(), 0o600) } != 0 {
            eprintln!("skipped: mkfifo not permitted here");
            return;
        }
        let e = ensure_regular_file(&fifo).unwrap_err().to_string();
        assert!(e.contains("is a FIFO"), "{e}");
        assert!(ensure_regular_file(&dir.path().join("missing.toml")).is_ok());
        assert!(ensure_regular_file(dir.path()).is_err());
    }
}
