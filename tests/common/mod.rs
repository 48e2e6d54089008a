//! Helpers shared by the command-line tests: the one way to start the
//! `ridesim` binary and the one way to get a scratch folder; a page's
//! tables and its rendering in [`html`]; CHECK-VALUES' inputs in
//! [`check_values`].

// Every test file compiles its own copy of this module and uses a part of it.
#![allow(dead_code)]

use std::path::Path;

pub mod check_values;
pub mod html;

/// The project folder, where `scenarios/` and `tests/data/` live.
pub fn project_dir() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The `ridesim` binary of this build as a plain process, run in the project
/// folder, for a test that must signal the running child.
pub fn ridesim_process() -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_ridesim"));
    command.current_dir(project_dir());
    command
}

/// The `ridesim` binary of this build, run in the project folder so that
/// relative paths such as `scenarios/paper.toml` resolve.
pub fn ridesim() -> assert_cmd::Command {
    assert_cmd::Command::from_std(ridesim_process())
}

/// Asserts that a finished command succeeded, showing its stderr if not.
pub fn assert_success(output: &std::process::Output) {
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
}

/// A fresh temporary folder, removed with everything in it when dropped.
pub fn temp_dir() -> tempfile::TempDir {
    tempfile::tempdir().expect("a temporary folder")
}

/// Every file below `dir` (hidden ones included), relative, sorted.
pub fn tree(dir: &Path) -> Vec<std::path::PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                out.push(p.strip_prefix(dir).unwrap().to_path_buf());
            }
        }
    }
    out.sort();
    out
}

/// A CSV file as its header and its rows of fields.
pub fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(String::from).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(String::from).collect())
        .collect();
    (header, rows)
}

/// Runs `args` with `--out` a folder that does not exist yet, expects
/// failure with every `needles` in stderr, no panic, and no output folder;
/// returns stderr.
pub fn fails_writing_nothing(args: &[&str], needles: &[&str]) -> String {
    let dir = temp_dir();
    let out = dir.path().join("out");
    let res = ridesim()
        .args(args)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure();
    let stderr = String::from_utf8(res.get_output().stderr.clone()).unwrap();
    for n in needles {
        assert!(stderr.contains(n), "expected {n:?} in: {stderr}");
    }
    assert!(!stderr.contains("panicked"), "{stderr}");
    assert!(!out.exists(), "partial output left in {}", out.display());
    stderr
}
