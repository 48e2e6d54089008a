//! What produced an output folder: `provenance.toml`, which ridesim writes
//! into every folder it makes (when the folder is swapped in, see
//! [`super::StagedDir`]). It is both the marker by which ridesim knows a
//! folder as its own (it replaces no other) and the record of the run:
//! the command and its command line, the ridesim version, every input
//! file read with its size and SHA-256, and every file the folder held
//! when it was written. [`read_provenance`] reads it back (for a report on
//! any folder, and for the checks before a folder is replaced).

use std::path::{Path, PathBuf};

use super::input::InputFile;
use super::IoError;

/// The marker's file name in every output folder.
pub const PROVENANCE_FILE: &str = "provenance.toml";

/// The value of `marker` in every provenance file ridesim writes.
pub const MARKER: &str = "ridesim output folder";

/// The record of one output folder (see the module documentation).
#[derive(Debug, Clone, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Provenance {
    /// Always [`MARKER`].
    pub marker: String,
    /// What wrote the folder: the subcommand (`kinematics`, `run`, ...),
    /// or `study: <step>` for a folder of the study.
    pub produced_by: String,
    /// The ridesim version that wrote it.
    pub version: String,
    /// The command line, one argument per entry.
    pub command: Vec<String>,
    /// The working folder the command ran in (relative paths in `command`
    /// and `inputs` are relative to it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub working_dir: Option<PathBuf>,
    /// Every file in the folder when it was written (this one excepted),
    /// relative to it, sorted; empty until the folder is written.
    #[serde(default)]
    pub files: Vec<PathBuf>,
    /// Every input file the run read, in the order first read.
    #[serde(default)]
    pub inputs: Vec<InputFile>,
}

impl Provenance {
    /// The record of a run of `produced_by` started by `command`, reading
    /// `inputs`; the version is this library's, the working folder the
    /// process's.
    pub fn new(produced_by: &str, command: Vec<String>, inputs: Vec<InputFile>) -> Provenance {
        let mut p = Provenance {
            marker: MARKER.to_string(),
            produced_by: produced_by.to_string(),
            version: env!("CARGO_PKG_VERSION").to_string(),
            command,
            working_dir: std::env::current_dir().ok(),
            files: Vec::new(),
            inputs: Vec::new(),
        };
        p.add_inputs(inputs);
        p
    }

    /// The same record for another step of one command (`produced_by`),
    /// with its own inputs.
    pub fn step(&self, produced_by: &str, inputs: Vec<InputFile>) -> Provenance {
        let mut p = Provenance {
            produced_by: produced_by.to_string(),
            inputs: Vec::new(),
            files: Vec::new(),
            ..self.clone()
        };
        p.add_inputs(inputs);
        p
    }

    /// Adds `inputs`, each file once.
    pub fn add_inputs(&mut self, inputs: impl IntoIterator<Item = InputFile>) {
        for i in inputs {
            if !self.inputs.contains(&i) {
                self.inputs.push(i);
            }
        }
    }

    /// The command line as one shell-like line (arguments with spaces quoted).
    pub fn command_line(&self) -> String {
        self.command
            .iter()
            .map(|a| {
                if a.is_empty() || a.contains([' ', '"', '\'']) {
                    format!("{a:?}")
                } else {
                    a.clone()
                }
            })
            .collect::<Vec<_>>()
            .join(" ")
    }

    /// The input whose file name is `name` (e.g. `paper-original.toml`),
    /// if the run read one.
    pub fn input_named(&self, name: &str) -> Option<&InputFile> {
        self.inputs
            .iter()
            .find(|i| i.path.file_name().is_some_and(|n| n == name))
    }

    /// The file's text: a comment saying what it is, then the record.
    pub fn to_toml(&self) -> String {
        let body = toml::to_string(self).unwrap_or_else(|e| format!("# not serializable: {e}\n"));
        format!(
            "# Written by ridesim: what produced this folder. ridesim replaces an existing\n\
             # output folder only if it holds this file and nothing but the files listed in\n\
             # `files`; it never replaces one holding an input of the run.\n{body}"
        )
    }

    /// Writes the record of the folder `dir` into it: its files as they
    /// are now (a walk of `dir`), atomically.
    pub fn write_into(&self, dir: &Path) -> Result<(), IoError> {
        let mut record = self.clone();
        record.files = files_below(dir).map_err(|e| IoError::at(dir, e))?;
        super::write_atomic(&dir.join(PROVENANCE_FILE), record.to_toml().as_bytes())
    }
}

/// A provenance file that is present but not one ridesim wrote (or no
/// longer readable).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct ProvenanceError {
    pub path: PathBuf,
    pub reason: String,
}

/// The record of the folder `dir`: `None` when it holds no
/// `provenance.toml` (ridesim did not make it, or an older ridesim did).
pub fn read_provenance(dir: &Path) -> Result<Option<Provenance>, ProvenanceError> {
    let path = dir.join(PROVENANCE_FILE);
    match std::fs::symlink_metadata(&path) {
        Err(_) => return Ok(None),
        Ok(m) if !m.is_file() => {
            return Err(ProvenanceError {
                path,
                reason: "is not a regular file, so not one ridesim wrote".into(),
            })
        }
        Ok(_) => {}
    }
    let err = |reason: String| ProvenanceError {
        path: path.clone(),
        reason,
    };
    let bytes = super::input::read_unrecorded(&path).map_err(|e| err(e.to_string()))?;
    let text = String::from_utf8(bytes).map_err(|_| err("is not UTF-8 text".into()))?;
    let record: Provenance = toml::from_str(&text).map_err(|e| {
        err(format!(
            "is not a provenance file ridesim wrote ({})",
            e.message().lines().next().unwrap_or("").trim()
        ))
    })?;
    if record.marker != MARKER {
        return Err(err(format!(
            "marker = {:?}: expected {MARKER:?} (not a file ridesim wrote)",
            record.marker
        )));
    }
    Ok(Some(record))
}

/// Every output folder ridesim made at or below `root` (those holding a
/// provenance file it wrote), each with its record, sorted by path; a
/// folder inside another is listed too (a comparison of designs holds a
/// run per design). Hidden folders (staging) are skipped; unreadable
/// records are left out. For a report that reads whatever a tree holds.
pub fn output_folders(root: &Path) -> Vec<(PathBuf, Provenance)> {
    let mut out = Vec::new();
    let mut stack = vec![root.to_path_buf()];
    while let Some(d) = stack.pop() {
        if let Ok(Some(record)) = read_provenance(&d) {
            out.push((d.clone(), record));
        }
        let Ok(entries) = std::fs::read_dir(&d) else {
            continue;
        };
        for entry in entries.flatten() {
            let hidden = entry.file_name().to_string_lossy().starts_with('.');
            if !hidden && entry.file_type().is_ok_and(|t| t.is_dir()) {
                stack.push(entry.path());
            }
        }
    }
    out.sort_by(|a, b| a.0.cmp(&b.0));
    out
}

/// Every entry below `dir` that is not a folder, relative to `dir`,
/// sorted, the provenance file at `dir`'s top excepted.
pub(crate) fn files_below(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d)? {
            let entry = entry?;
            let path = entry.path();
            if entry.file_type()?.is_dir() {
                stack.push(path);
            } else {
                let rel = path.strip_prefix(dir).unwrap_or(&path).to_path_buf();
                if rel != Path::new(PROVENANCE_FILE) {
                    out.push(rel);
                }
            }
        }
    }
    out.sort();
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_reads_back_as_written() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("40kmh")).unwrap();
        std::fs::write(dir.path().join("40kmh/frf.csv"), "a\n").unwrap();
        std::fs::write(dir.path().join("summary.csv"), "a\n").unwrap();
        let input = InputFile::of(Path::new("x y.toml"), b"abc");
        let p = Provenance::new(
            "run",
            vec!["ridesim".into(), "run".into(), "x y.toml".into()],
            vec![input.clone(), input],
        );
        assert_eq!(p.inputs.len(), 1, "each input once");
        assert_eq!(p.command_line(), "ridesim run \"x y.toml\"");
        p.write_into(dir.path()).unwrap();
        let back = read_provenance(dir.path()).unwrap().unwrap();
        assert_eq!(
            back.files,
            vec![PathBuf::from("40kmh/frf.csv"), PathBuf::from("summary.csv")]
        );
        assert_eq!(back.inputs, p.inputs);
        assert_eq!(back.produced_by, "run");
        assert!(back.input_named("x y.toml").is_some());
    }

    #[test]
    fn output_folders_are_found_in_a_tree() {
        let root = tempfile::tempdir().unwrap();
        let p = Provenance::new("run", vec!["ridesim".into()], Vec::new());
        for d in ["cmp", "cmp/a", "k/x"] {
            std::fs::create_dir_all(root.path().join(d)).unwrap();
            p.write_into(&root.path().join(d)).unwrap();
        }
        std::fs::create_dir_all(root.path().join("mine")).unwrap();
        let found: Vec<PathBuf> = output_folders(root.path())
            .into_iter()
            .map(|(d, _)| d.strip_prefix(root.path()).unwrap().to_path_buf())
            .collect();
        assert_eq!(
            found,
            [Path::new("cmp"), Path::new("cmp/a"), Path::new("k/x")]
        );
    }

    #[test]
    fn a_file_of_that_name_ridesim_did_not_write_is_no_marker() {
        let dir = tempfile::tempdir().unwrap();
        assert_eq!(read_provenance(dir.path()).unwrap(), None);
        std::fs::write(dir.path().join(PROVENANCE_FILE), "title = \"mine\"\n").unwrap();
        let e = read_provenance(dir.path()).unwrap_err().to_string();
        assert!(e.contains("not a provenance file ridesim wrote"), "{e}");
    }
}
