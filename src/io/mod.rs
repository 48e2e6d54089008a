//! File boundary: atomic writes and staged output folders, shared by every
//! command that writes files.
//!
//! Every output file is written to a temporary file in the destination
//! folder and renamed into place, so a failed run never leaves a
//! half-written file behind. Every command's whole output folder is built
//! in a hidden staging folder beside its destination ([`StagedDir`]) and
//! swapped in only on success, so a folder never mixes two runs' files and
//! a failed run leaves the previous folder as it was. Each folder gets a
//! `provenance.toml` ([`Provenance`]: the command, the version, every
//! input with its SHA-256, every file written), by which ridesim knows it
//! as its own: it replaces no other folder, and never one holding an input
//! of the run ([`check_replaceable`]). Every input file is opened through
//! [`read_input`], which refuses anything but a regular file without
//! blocking.

mod input;
mod provenance;
mod staged;
mod stale;

pub use input::{
    ensure_regular_file, read_input, read_input_text, record_inputs, sha256_hex, InputFile,
};
pub use provenance::{
    output_folders, read_provenance, Provenance, ProvenanceError, MARKER, PROVENANCE_FILE,
};
pub use staged::{check_replaceable, prepare_output, StagedDir};

/// What ridesim tells the user about an output folder before a run
/// writes it: a warning (e.g. the folder about to be replaced was made
/// from another input) or a note (e.g. a stale staging folder removed).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Notice {
    Warning(String),
    Note(String),
}
pub use stale::{clean_stale_beside, STALE_AFTER};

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
pub(crate) fn parent_dir(path: &Path) -> PathBuf {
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

/// Writes the single output file `path` (a report page) atomically, by the
/// rule every output folder follows: an existing `path` is replaced only if
/// ridesim wrote it (`ours` tells from its first 4 KiB) and it is no input
/// of the run (`inputs`); a folder or any other file is refused, naming it.
pub fn write_output_file(
    path: &Path,
    bytes: &[u8],
    ours: impl Fn(&[u8]) -> bool,
    inputs: &[InputFile],
) -> Result<(), IoError> {
    let refuse = |reason: &str| IoError::NotReplaceable {
        path: path.to_path_buf(),
        reason: reason.to_string(),
    };
    if let Ok(meta) = std::fs::metadata(path) {
        if meta.is_dir() {
            return Err(refuse("is a folder"));
        }
        if !meta.is_file() {
            return Err(refuse("exists and is not a regular file"));
        }
        let here = std::fs::canonicalize(path).ok();
        if inputs
            .iter()
            .any(|i| i.absolute.is_some() && i.absolute == here)
        {
            return Err(refuse("is an input of this run"));
        }
        let old = input::read_unrecorded(path)?;
        if !ours(&old[..old.len().min(4096)]) {
            return Err(refuse(
                "exists and is not a file ridesim wrote (ridesim replaces only its own outputs)",
            ));
        }
    }
    write_atomic(path, bytes)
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

    fn provenance(inputs: Vec<InputFile>) -> Provenance {
        Provenance::new("test", vec!["ridesim".into(), "test".into()], inputs)
    }

    /// Writes `files` as the ridesim folder `dest` (through a stage).
    fn ridesim_folder(dest: &Path, files: &[&str]) {
        let s = StagedDir::beside(dest, &provenance(Vec::new())).unwrap();
        for f in files {
            write_atomic(&s.path().join(f), b"old").unwrap();
        }
        s.commit().unwrap();
    }

    /// The staged folder replaces the old one whole on commit (no old file
    /// survives); dropped uncommitted, it leaves the old folder as it was,
    /// and no hidden folder remains either way.
    #[test]
    fn a_staged_folder_replaces_whole_or_not_at_all() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("a/b/out");
        let p = provenance(Vec::new());
        // Dropped uncommitted: the parents it created go too.
        {
            let s = StagedDir::beside(&dest, &p).unwrap();
            write_atomic(&s.path().join("x.csv"), b"1").unwrap();
        }
        assert!(!dir.path().join("a").exists());
        ridesim_folder(&dest, &["old.csv"]);
        {
            let s = StagedDir::beside(&dest, &p).unwrap();
            write_atomic(&s.path().join("new.csv"), b"new").unwrap();
        }
        assert!(dest.join("old.csv").exists() && !dest.join("new.csv").exists());
        let s = StagedDir::beside(&dest, &p).unwrap();
        write_atomic(&s.path().join("new.csv"), b"new").unwrap();
        s.commit().unwrap();
        assert_eq!(
            provenance::files_below(&dest).unwrap(),
            vec![PathBuf::from("new.csv")]
        );
        assert!(dest.join(PROVENANCE_FILE).is_file());
        assert_eq!(
            std::fs::read_dir(dest.parent().unwrap()).unwrap().count(),
            1
        );
    }

    /// Issue 16 item 1: a folder of designs (TOML files, as ridesim writes
    /// too) was replaced as if ridesim had made it. Only a folder with
    /// ridesim's provenance file, holding only the files it lists, is
    /// replaced; an empty folder too (nothing to lose).
    #[test]
    fn only_a_folder_ridesim_made_is_replaced() {
        let dir = tempfile::tempdir().unwrap();
        let designs = dir.path().join("designs");
        std::fs::create_dir(&designs).unwrap();
        std::fs::write(designs.join("mine.toml"), b"name = \"x\"").unwrap();
        let p = provenance(Vec::new());
        let e = StagedDir::beside(&designs, &p).unwrap_err().to_string();
        assert!(
            e.contains("mine.toml") && e.contains("not a folder ridesim made"),
            "{e}"
        );
        // A ridesim folder the user added a file to.
        let out = dir.path().join("out");
        ridesim_folder(&out, &["bump.csv"]);
        std::fs::write(out.join("notes.txt"), b"mine").unwrap();
        let e = StagedDir::beside(&out, &p).unwrap_err().to_string();
        assert!(
            e.contains("notes.txt") && e.contains("did not write"),
            "{e}"
        );
        // An empty folder may be replaced.
        let empty = dir.path().join("empty");
        std::fs::create_dir(&empty).unwrap();
        assert!(StagedDir::beside(&empty, &p).is_ok());
        assert!(StagedDir::beside(Path::new("."), &p).is_err());
    }

    /// A ridesim folder holding an input of the run (a design optimized
    /// into it, given back as the input) is never replaced.
    #[test]
    fn a_folder_holding_an_input_is_refused() {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("opt");
        ridesim_folder(&out, &["optimized.toml"]);
        let (bytes, inputs) = record_inputs(|| read_input(&out.join("optimized.toml")));
        bytes.unwrap();
        let e = StagedDir::beside(&out, &provenance(inputs))
            .unwrap_err()
            .to_string();
        assert!(e.contains("an input of this run"), "{e}");
        assert!(e.contains("optimized.toml"), "{e}");
    }

    /// Parts replace only themselves: a sibling folder stays, and each
    /// part gets a provenance file listing what it holds.
    #[test]
    fn committed_parts_leave_other_folders_alone() {
        let dir = tempfile::tempdir().unwrap();
        let dest = dir.path().join("results");
        write_atomic(&dest.join("README.md"), b"keep").unwrap();
        ridesim_folder(&dest.join("paper"), &["old.csv"]);
        let parts = [PathBuf::from("paper"), PathBuf::from("k/x")];
        let s = StagedDir::beside_parts(&dest, &parts, &provenance(Vec::new())).unwrap();
        write_atomic(&s.path().join("paper/new.csv"), b"new").unwrap();
        write_atomic(&s.path().join("k/x/a.csv"), b"a").unwrap();
        s.commit_parts(&parts).unwrap();
        assert!(dest.join("README.md").exists());
        assert!(!dest.join("paper/old.csv").exists() && dest.join("paper/new.csv").exists());
        assert!(dest.join("k/x/a.csv").exists());
        let record = read_provenance(&dest.join("k/x")).unwrap().unwrap();
        assert_eq!(record.files, vec![PathBuf::from("a.csv")]);
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            1,
            "no hidden folder left"
        );
    }

    /// Replacing a folder made from another input warns, naming it.
    #[test]
    fn replacing_a_folder_made_from_another_input_warns() {
        let dir = tempfile::tempdir().unwrap();
        let (a, b) = (dir.path().join("a.toml"), dir.path().join("b.toml"));
        std::fs::write(&a, b"a").unwrap();
        std::fs::write(&b, b"b").unwrap();
        let out = dir.path().join("out");
        let (_, from_a) = record_inputs(|| read_input(&a));
        let s = StagedDir::beside(&out, &provenance(from_a.clone())).unwrap();
        write_atomic(&s.path().join("x.csv"), b"1").unwrap();
        s.commit().unwrap();
        assert!(prepare_output(&out, &provenance(from_a))
            .unwrap()
            .is_empty());
        let (_, from_b) = record_inputs(|| read_input(&b));
        let notices = prepare_output(&out, &provenance(from_b)).unwrap();
        assert!(
            matches!(&notices[..], [Notice::Warning(w)] if w.contains("a.toml") && w.contains("does not read")),
            "{notices:?}"
        );
    }

    /// A single output file (the report page) replaces only a file ridesim
    /// wrote, never a folder or an input.
    #[test]
    fn an_output_file_replaces_only_its_own_kind() {
        let dir = tempfile::tempdir().unwrap();
        let page = dir.path().join("report.html");
        let ours = |b: &[u8]| b.starts_with(b"<!DOCTYPE html><!-- ridesim");
        write_output_file(&page, b"<!DOCTYPE html><!-- ridesim -->1", ours, &[]).unwrap();
        write_output_file(&page, b"<!DOCTYPE html><!-- ridesim -->2", ours, &[]).unwrap();
        let toml = dir.path().join("design.toml");
        std::fs::write(&toml, b"name = \"x\"").unwrap();
        let e = write_output_file(&toml, b"<!DOCTYPE html><!-- ridesim -->", ours, &[])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("design.toml") && e.contains("not a file ridesim wrote"),
            "{e}"
        );
        assert_eq!(std::fs::read(&toml).unwrap(), b"name = \"x\"");
        let e = write_output_file(dir.path(), b"x", ours, &[])
            .unwrap_err()
            .to_string();
        assert!(e.contains("is a folder"), "{e}");
    }
}
