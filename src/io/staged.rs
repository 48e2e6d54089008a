//! Output folders staged beside their destination ([`StagedDir`]) and the
//! rule for replacing one: ridesim replaces only a folder it made itself
//! (its `provenance.toml` lists every file in it) and never one holding an
//! input of the run ([`check_replaceable`]); anything else is refused,
//! naming the file that blocks.

use std::path::{Path, PathBuf};

use super::provenance::{files_below, read_provenance, Provenance, PROVENANCE_FILE};
use super::{ensure_dir, parent_dir, IoError, Notice};

/// Why the existing `dir` may not be replaced by a run reading `inputs`
/// (Err, one clause naming the blocking file), or the record of the
/// ridesim folder it is (Ok(Some)); Ok(None) when there is nothing to lose
/// (no such folder, or an empty one).
pub fn check_replaceable(
    dir: &Path,
    inputs: &[super::InputFile],
) -> Result<Option<Provenance>, String> {
    let meta = match std::fs::symlink_metadata(dir) {
        Ok(m) => m,
        Err(_) => return Ok(None),
    };
    if !meta.is_dir() {
        return Err("exists and is not a folder".to_string());
    }
    let files = files_below(dir).map_err(|e| format!("cannot be read ({e})"))?;
    let marker = dir.join(PROVENANCE_FILE);
    let has_marker = std::fs::symlink_metadata(&marker).is_ok();
    if files.is_empty() && !has_marker {
        // An empty folder (or a tree of empty folders): nothing to lose.
        return Ok(None);
    }
    if let Ok(here) = std::fs::canonicalize(dir) {
        for input in inputs {
            let inside = input
                .absolute
                .as_ref()
                .is_some_and(|a| a.starts_with(&here));
            if inside {
                return Err(format!(
                    "holds {}, an input of this run (ridesim never replaces a folder holding its own input)",
                    input.path.display()
                ));
            }
        }
    }
    let record = match read_provenance(dir) {
        Ok(Some(r)) => r,
        Ok(None) => {
            return Err(format!(
                "holds {} and is not a folder ridesim made (it has no {PROVENANCE_FILE}; ridesim replaces only its own output folders: if an older ridesim wrote it, remove it)",
                dir.join(&files[0]).display()
            ))
        }
        Err(e) => return Err(format!("{e}: ridesim replaces only its own output folders")),
    };
    for f in &files {
        let path = dir.join(f);
        let regular = std::fs::symlink_metadata(&path).is_ok_and(|m| m.is_file());
        if !regular || !record.files.contains(f) {
            return Err(format!(
                "holds {}, which ridesim did not write there (it is not listed in {}): ridesim replaces only a folder of its own outputs",
                path.display(),
                PROVENANCE_FILE
            ));
        }
    }
    Ok(Some(record))
}

/// Prepares the output folder `dest` of a run recorded by `provenance`,
/// before the run starts: removes the stale staging folders of dead runs
/// beside it (noting each, see [`super::stale::clean_stale_beside`]),
/// refuses a `dest` that may not be replaced ([`check_replaceable`]), and
/// warns when the folder about to be replaced was made from an input this
/// run does not read (e.g. another design file of the same `name`).
pub fn prepare_output(dest: &Path, provenance: &Provenance) -> Result<Vec<Notice>, IoError> {
    let dest = resolve_dest(dest)?;
    let mut notices = super::stale::clean_stale_beside(&dest);
    let old =
        check_replaceable(&dest, &provenance.inputs).map_err(|reason| IoError::NotReplaceable {
            path: dest.clone(),
            reason,
        })?;
    if let Some(old) = old {
        let other: Vec<String> = old
            .inputs
            .iter()
            .filter(|o| !provenance.inputs.iter().any(|n| n.same_file(o)))
            .map(|o| o.path.display().to_string())
            .collect();
        if !other.is_empty() {
            notices.push(Notice::Warning(format!(
                "{}: replacing a folder made from {} (by `{}`), which this run does not read",
                dest.display(),
                other.join(", "),
                old.command_line()
            )));
        }
    }
    Ok(notices)
}

/// `dest` with a symbolic link resolved to its target; refuses a path
/// with no folder name (`.`, `..`, `/`).
fn resolve_dest(dest: &Path) -> Result<PathBuf, IoError> {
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
    Ok(dest)
}

/// A command's output folder under construction: a hidden staging folder
/// beside the destination (same parent, so the same file system), into
/// which the command writes everything; [`StagedDir::commit`] writes the
/// folder's `provenance.toml` and swaps it in (the old folder is renamed
/// aside, the new one renamed in, the old one removed), and dropping it
/// uncommitted removes it, with the parent folders it created. Until the
/// commit the old folder stays intact.
#[derive(Debug)]
pub struct StagedDir {
    /// Where the folder goes (a symbolic link resolved to its target).
    dest: PathBuf,
    stage: Option<tempfile::TempDir>,
    /// Folders created to hold the stage, deepest last; removed (if
    /// empty) when the stage is dropped uncommitted.
    created: Vec<PathBuf>,
    /// What the folder's provenance file records.
    provenance: Provenance,
}

impl StagedDir {
    /// Creates the staging folder beside `dest` for a run recorded by
    /// `provenance`. Refuses, before anything is written, a `dest` that
    /// exists but may not be replaced ([`check_replaceable`]).
    pub fn beside(dest: &Path, provenance: &Provenance) -> Result<StagedDir, IoError> {
        StagedDir::new(dest, None, provenance)
    }

    /// A staging folder beside `dest` for a command that writes only
    /// `parts` of it (paths relative to `dest`; see
    /// [`StagedDir::commit_parts`]). Refuses, before anything is written,
    /// a part that exists but may not be replaced.
    pub fn beside_parts(
        dest: &Path,
        parts: &[PathBuf],
        provenance: &Provenance,
    ) -> Result<StagedDir, IoError> {
        StagedDir::new(dest, Some(parts), provenance)
    }

    fn new(
        dest: &Path,
        parts: Option<&[PathBuf]>,
        provenance: &Provenance,
    ) -> Result<StagedDir, IoError> {
        let dest = resolve_dest(dest)?;
        let refuse = |path: &Path, reason: String| IoError::NotReplaceable {
            path: path.to_path_buf(),
            reason,
        };
        match parts {
            None => {
                check_replaceable(&dest, &provenance.inputs).map_err(|r| refuse(&dest, r))?;
            }
            Some(parts) => {
                if dest.exists() && !dest.is_dir() {
                    return Err(refuse(&dest, "exists and is not a folder".to_string()));
                }
                for part in parts {
                    let path = dest.join(part);
                    check_replaceable(&path, &provenance.inputs).map_err(|r| refuse(&path, r))?;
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
            provenance: provenance.clone(),
        };
        ensure_dir(&parent).map_err(|e| match e {
            IoError::Folder { error, .. } => IoError::Folder {
                path: staged.dest.clone(),
                error,
            },
            other => other,
        })?;
        staged.stage = Some(super::stale::hidden_dir_beside(&staged.dest, "stage")?);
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

    /// The record the folder's provenance file will hold.
    pub fn provenance(&self) -> &Provenance {
        &self.provenance
    }

    /// Writes the folder's provenance file and swaps the staged folder in
    /// for the destination: the old folder (if any) is renamed aside, the
    /// new one renamed onto the destination and the old one removed. If
    /// the swap fails, the old folder is put back.
    pub fn commit(mut self) -> Result<(), IoError> {
        check_replaceable(&self.dest, &self.provenance.inputs).map_err(|reason| {
            IoError::NotReplaceable {
                path: self.dest.clone(),
                reason,
            }
        })?;
        let Some(stage) = self.stage.take() else {
            return Ok(());
        };
        self.provenance.write_into(stage.path())?;
        let old = if self.dest.exists() {
            let aside = super::stale::hidden_dir_beside(&self.dest, "old")?;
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
    /// folders are replaced. Each part gets its provenance file: the one a
    /// step wrote there, listing the files the part holds now, else this
    /// folder's record. If a move fails, the parts moved so far are put
    /// back as they were.
    pub fn commit_parts(mut self, parts: &[PathBuf]) -> Result<(), IoError> {
        let Some(stage) = self.stage.take() else {
            return Ok(());
        };
        for part in parts {
            let from = stage.path().join(part);
            if !from.is_dir() {
                continue;
            }
            let record = match read_provenance(&from) {
                Ok(Some(r)) => r,
                _ => self.provenance.clone(),
            };
            record.write_into(&from)?;
        }
        let aside = super::stale::hidden_dir_beside(&self.dest, "old")?;
        // (destination, where its old content went, if any).
        let mut done: Vec<(PathBuf, Option<PathBuf>)> = Vec::new();
        let result = (|| -> Result<(), IoError> {
            for (i, part) in parts.iter().enumerate() {
                let from = stage.path().join(part);
                let to = self.dest.join(part);
                check_replaceable(&to, &self.provenance.inputs).map_err(|reason| {
                    IoError::NotReplaceable {
                        path: to.clone(),
                        reason,
                    }
                })?;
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
