//! Whether a report's sections agree on their inputs (issue 16, item 2):
//! a page that prints a design's hardpoints beside curves from a results
//! folder must print the design those curves were computed from. Each
//! results folder's `provenance.toml` records the files it was made from,
//! with their SHA-256 ([`crate::io::Provenance`]); a section agrees when
//! its folder was made from a file with the very bytes the page shows.

use std::path::Path;

use crate::io::{read_provenance, InputFile};

/// The first 12 hex digits of a SHA-256, enough to tell files apart in a
/// message.
fn short(sha: &str) -> &str {
    &sha[..sha.len().min(12)]
}

/// Why the results folder `folder` (named `shown` in the text) does not
/// agree with the file `file` the page shows for it, if it does not: the
/// folder was made from other bytes (an edited or another file), or it
/// has no record to tell. `None` when one of the folder's inputs has
/// `file`'s hash, or when there is no such folder.
pub fn disagreement(folder: &Path, shown: &str, file: &InputFile) -> Option<String> {
    if !folder.is_dir() {
        return None;
    }
    let record = match read_provenance(folder) {
        Ok(Some(r)) => r,
        Ok(None) => {
            return Some(format!(
                "{shown} has no provenance.toml (an older ridesim wrote it, or another tool): it cannot be checked against {}",
                file.path.display()
            ))
        }
        Err(e) => return Some(format!("{shown}: {e}")),
    };
    if record.inputs.iter().any(|i| i.sha256 == file.sha256) {
        return None;
    }
    let name = file.path.file_name();
    let made_from = match record
        .inputs
        .iter()
        .find(|i| i.path.file_name() == name)
        .or_else(|| record.inputs.first())
    {
        Some(i) => format!("{} (SHA-256 {})", i.path.display(), short(&i.sha256)),
        None => "no recorded input".to_string(),
    };
    Some(format!(
        "{shown} was made from {made_from} by `{}`, not from {} (SHA-256 {}), which this page shows: the two do not describe the same input",
        record.command_line(),
        file.path.display(),
        short(&file.sha256)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::{Provenance, StagedDir};

    #[test]
    fn a_folder_made_from_other_bytes_disagrees() {
        let dir = tempfile::tempdir().unwrap();
        let folder = dir.path().join("kinematics/paper-original");
        let table1 = InputFile::of(Path::new("designs/paper-original.toml"), b"table 1");
        let edited = InputFile::of(Path::new("mine.toml"), b"edited");
        let p = Provenance::new("kinematics", vec!["ridesim".into()], vec![edited]);
        let s = StagedDir::beside(&folder, &p).unwrap();
        std::fs::write(s.path().join("bump.csv"), "a\n").unwrap();
        s.commit().unwrap();
        let text = disagreement(&folder, "kinematics/paper-original", &table1).unwrap();
        assert!(
            text.contains("mine.toml") && text.contains("not from"),
            "{text}"
        );
        let same = InputFile::of(Path::new("elsewhere.toml"), b"edited");
        assert_eq!(disagreement(&folder, "k", &same), None);
        assert_eq!(disagreement(&dir.path().join("none"), "k", &same), None);
    }
}
