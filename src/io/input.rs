//! The one way ridesim opens an input file ([`read_input`]): designs,
//! scenarios, configurations, road files (OpenCRG, profile CSV), the
//! result CSVs a report reads. A path that is not a regular file (a FIFO,
//! a device, a socket, a folder) is refused without blocking, and every
//! file read can be recorded with its SHA-256 ([`record_inputs`]) for the
//! provenance of the folder a run writes.

use std::cell::RefCell;
use std::io::Read;
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};

use super::IoError;

/// An input file as read: the path as given, its absolute form (where it
/// can be told), its size and the SHA-256 of its bytes (lowercase hex).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct InputFile {
    pub path: PathBuf,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub absolute: Option<PathBuf>,
    pub bytes: u64,
    pub sha256: String,
}

impl InputFile {
    /// The record of `bytes` read from `path`.
    pub fn of(path: &Path, bytes: &[u8]) -> InputFile {
        InputFile {
            path: path.to_path_buf(),
            absolute: std::fs::canonicalize(path).ok(),
            bytes: bytes.len() as u64,
            sha256: sha256_hex(bytes),
        }
    }

    /// Whether `self` and `other` are the same file (by absolute path
    /// where both have one, else by the path as given).
    pub fn same_file(&self, other: &InputFile) -> bool {
        match (&self.absolute, &other.absolute) {
            (Some(a), Some(b)) => a == b,
            _ => self.path == other.path,
        }
    }
}

/// The SHA-256 of `bytes` as 64 lowercase hex digits.
pub fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// What kind of non-regular file `meta` describes ("is a folder", "is a
/// FIFO (named pipe)", ...).
fn not_regular(meta: &std::fs::Metadata) -> &'static str {
    if meta.is_dir() {
        return "is a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_fifo() {
            return "is a FIFO (named pipe)";
        }
        if t.is_socket() {
            return "is a socket";
        }
        if t.is_char_device() || t.is_block_device() {
            return "is a device";
        }
    }
    "is not a regular file"
}

/// Checks that `path` is a regular file (following symbolic links)
/// without opening it. A missing file passes, so that the reader reports
/// it as it does.
pub fn ensure_regular_file(path: &Path) -> Result<(), IoError> {
    match std::fs::metadata(path) {
        Ok(m) if !m.is_file() => Err(IoError::NotAFile {
            path: path.to_path_buf(),
            what: not_regular(&m),
        }),
        _ => Ok(()),
    }
}

/// Reads the whole input file at `path`: the one function through which
/// ridesim opens every file it reads. The file is opened without blocking
/// (`O_NONBLOCK`, so a FIFO with no writer cannot hang the open) and
/// checked on the open descriptor: anything but a regular file is refused
/// ([`IoError::NotAFile`]: "is a folder", "is a FIFO (named pipe)", ...).
/// The bytes read are recorded, with their SHA-256, in every
/// [`record_inputs`] active on this thread.
pub fn read_input(path: &Path) -> Result<Vec<u8>, IoError> {
    let bytes = read_unrecorded(path)?;
    RECORDERS.with(|r| {
        let mut stack = r.borrow_mut();
        if !stack.is_empty() {
            let record = InputFile::of(path, &bytes);
            for list in stack.iter_mut() {
                if !list.contains(&record) {
                    list.push(record.clone());
                }
            }
        }
    });
    Ok(bytes)
}

/// [`read_input`] without recording the file as an input (for ridesim's
/// own files, such as a folder's provenance).
pub(crate) fn read_unrecorded(path: &Path) -> Result<Vec<u8>, IoError> {
    // A folder is told before the open (opening one read-only succeeds on
    // Unix and fails on Windows, with two different messages).
    ensure_regular_file(path)?;
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let mut file = options.open(path).map_err(|e| IoError::at(path, e))?;
    // The path may have changed between the check and the open.
    let meta = file.metadata().map_err(|e| IoError::at(path, e))?;
    if !meta.is_file() {
        return Err(IoError::NotAFile {
            path: path.to_path_buf(),
            what: not_regular(&meta),
        });
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    file.read_to_end(&mut bytes)
        .map_err(|e| IoError::at(path, e))?;
    Ok(bytes)
}

/// [`read_input`] as UTF-8 text; invalid UTF-8 is an error naming the file.
pub fn read_input_text(path: &Path) -> Result<String, IoError> {
    let bytes = read_input(path)?;
    String::from_utf8(bytes).map_err(|e| {
        IoError::at(
            path,
            std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!("not UTF-8 text ({e})"),
            ),
        )
    })
}

thread_local! {
    /// The input lists of the [`record_inputs`] calls active on this
    /// thread, innermost last.
    static RECORDERS: RefCell<Vec<Vec<InputFile>>> = const { RefCell::new(Vec::new()) };
}

/// Runs `f` and returns its result with every file [`read_input`] read on
/// this thread meanwhile (each once, in the order first read): the inputs
/// a loader used, for the provenance of a run's folder. Calls nest: an
/// outer call also sees the files its inner calls read.
pub fn record_inputs<T>(f: impl FnOnce() -> T) -> (T, Vec<InputFile>) {
    struct Pop;
    impl Drop for Pop {
        fn drop(&mut self) {
            RECORDERS.with(|r| {
                r.borrow_mut().pop();
            });
        }
    }
    RECORDERS.with(|r| r.borrow_mut().push(Vec::new()));
    let pop = Pop;
    let value = f();
    let inputs = RECORDERS.with(|r| r.borrow().last().cloned().unwrap_or_default());
    drop(pop);
    (value, inputs)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sha256_of_abc() {
        // FIPS 180-2, appendix B.1: SHA-256("abc").
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }

    #[test]
    fn reads_are_recorded_once_and_nested_calls_see_inner_reads() {
        let dir = tempfile::tempdir().unwrap();
        let a = dir.path().join("a.toml");
        let b = dir.path().join("b.toml");
        std::fs::write(&a, b"abc").unwrap();
        std::fs::write(&b, b"x").unwrap();
        let ((inner, outer_only), outer) = record_inputs(|| {
            read_input(&a).unwrap();
            let (_, inner) = record_inputs(|| read_input(&b).unwrap());
            read_input(&a).unwrap();
            (inner, ())
        });
        let () = outer_only;
        assert_eq!(inner.len(), 1);
        assert_eq!(inner[0].path, b);
        assert_eq!(outer.len(), 2, "{outer:?}");
        assert_eq!(outer[0].bytes, 3);
        assert_eq!(outer[0].sha256, sha256_hex(b"abc"));
        // Outside any recorder nothing is kept.
        read_input(&a).unwrap();
        assert!(RECORDERS.with(|r| r.borrow().is_empty()));
    }

    #[test]
    fn a_folder_is_refused_with_the_uniform_message() {
        let dir = tempfile::tempdir().unwrap();
        let e = read_input(dir.path()).unwrap_err().to_string();
        assert!(e.ends_with(": is a folder: expected a regular file"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("f.toml");
        let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
        // SAFETY: a valid path; mkfifo only creates the node.
        if unsafe { libc::mkfifo(c.as_ptr(), 0o600) } != 0 {
            eprintln!("skipped: mkfifo not permitted here");
            return;
        }
        let e = read_input(&fifo).unwrap_err().to_string();
        assert!(e.contains("is a FIFO"), "{e}");
        assert!(ensure_regular_file(&dir.path().join("missing.toml")).is_ok());
    }
}
