//! File boundary: atomic writes, shared by every command that writes files.
//!
//! Every output file is written to a temporary file in the destination
//! folder and renamed into place, so a failed run never leaves a
//! half-written file behind.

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
}
