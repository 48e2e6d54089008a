//! A results folder as an input: the CSV files a study wrote, read back
//! (with the csv crate) as tables of text cells, for the HTML report. A
//! file that is absent is `None`, so a partial folder reads as what it
//! holds; a file that is present but unreadable is an error naming it.

use std::path::{Path, PathBuf};

/// One CSV file: its header and its rows, each cell as written.
#[derive(Debug, Clone, PartialEq)]
pub struct CsvFile {
    pub path: PathBuf,
    pub headers: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

/// A results file that exists but cannot be read as CSV.
#[derive(Debug, thiserror::Error)]
#[error("{}: {message}", .path.display())]
pub struct ResultsError {
    pub path: PathBuf,
    pub message: String,
}

/// Reads `path` as CSV with a header row; `Ok(None)` when no such file.
pub fn read_csv(path: &Path) -> Result<Option<CsvFile>, ResultsError> {
    if !path.exists() {
        return Ok(None);
    }
    let err = |m: String| ResultsError {
        path: path.to_path_buf(),
        message: m,
    };
    let bytes = crate::io::read_input(path).map_err(|e| match e {
        crate::io::IoError::Io { error, .. } => err(error.to_string()),
        crate::io::IoError::NotAFile { what, .. } => {
            err(format!("{what}: expected a regular file"))
        }
        other => err(other.to_string()),
    })?;
    let mut reader = csv::Reader::from_reader(&bytes[..]);
    let headers: Vec<String> = reader
        .headers()
        .map_err(|e| err(e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let mut rows = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| err(e.to_string()))?;
        rows.push(record.iter().map(str::to_string).collect());
    }
    Ok(Some(CsvFile {
        path: path.to_path_buf(),
        headers,
        rows,
    }))
}

/// The sub-folders of `dir` (sorted by name) that hold a file `file`.
pub fn folders_with(dir: &Path, file: &str) -> Vec<String> {
    let mut out: Vec<String> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .filter(|e| e.path().join(file).is_file())
        .filter_map(|e| e.file_name().to_str().map(str::to_string))
        .collect();
    out.sort();
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_header_and_rows_and_absent_is_none() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("a.csv");
        std::fs::write(&p, "x,y\n1,2\n3,4\n").unwrap();
        let t = read_csv(&p).unwrap().unwrap();
        assert_eq!(t.headers, vec!["x", "y"]);
        assert_eq!(t.rows, vec![vec!["1", "2"], vec!["3", "4"]]);
        assert!(read_csv(&dir.path().join("none.csv")).unwrap().is_none());
        std::fs::write(&p, "x,y\n1,2,3\n").unwrap();
        assert!(read_csv(&p).unwrap_err().to_string().contains("a.csv"));
    }
}
