//! Messages and options a new user met (issue 16, item 18): each case once
//! said something misleading, unrounded or incomplete, or let a mistake
//! through to the end of a long run.

mod common;

use std::path::Path;

use common::{project_dir, ridesim, temp_dir};

const ORIGINAL: &str = "scenarios/designs/paper-original.toml";
const OPTIMIZED: &str = "scenarios/designs/paper-optimized.toml";

fn stderr_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stderr).into_owned()
}

fn stdout_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stdout).into_owned()
}

/// `scenarios/<name>` with each (from, to) replaced, written into `dir`.
fn edited(dir: &Path, name: &str, edits: &[(&str, &str)]) -> std::path::PathBuf {
    let mut text = std::fs::read_to_string(project_dir().join("scenarios").join(name)).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{name} holds {from:?}");
        text = text.replacen(from, to, 1);
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

/// `populaton = 100` said "not valid TOML"; the key is unknown, and the
/// message says so with its table and what is expected.
#[test]
fn an_unknown_config_key_is_named_as_unknown() {
    let dir = temp_dir();
    let config = edited(
        dir.path(),
        "optimize-paper.toml",
        &[("population = 100", "populaton = 100")],
    );
    let a = ridesim()
        .args(["optimize", ORIGINAL, "--config"])
        .arg(&config)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("unknown key `ga.populaton`")
            && e.contains("expected one of")
            && e.contains("population"),
        "{e}"
    );
    assert!(!e.contains("not valid TOML"), "{e}");
}

/// clap's errors spanned several lines (error, tip, usage), against the
/// README's "errors are one line".
#[test]
fn command_line_errors_are_one_line() {
    for args in [
        vec!["kinematics", ORIGINAL, "--bogus"],
        vec!["kinematics"],
        vec!["nosuchcommand"],
    ] {
        let a = ridesim().args(&args).assert().code(2);
        let e = stderr_of(&a);
        assert!(e.starts_with("error: "), "{args:?}: {e}");
        assert_eq!(e.lines().count(), 1, "{args:?}: {e}");
        assert!(e.contains("usage: ridesim") || e.contains("--help"), "{e}");
    }
    // Help is still the whole text, on stdout.
    let a = ridesim().args(["kinematics", "--help"]).assert().success();
    assert!(stdout_of(&a).lines().count() > 5);
}

/// An output folder that cannot be made was named by its parent (`/proc`).
#[test]
fn an_output_folder_that_cannot_be_made_is_named() {
    let a = ridesim()
        .args(["kinematics", ORIGINAL, "--out", "/proc/ridesim-out"])
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.starts_with("error: /proc/ridesim-out: cannot create the output folder"),
        "{e}"
    );
}

/// `road` refused a short profile without the minimum. At the 0.01 m
/// resampling a Welch segment must span 1/2.83 m (its first bin below the
/// last band's edge 2.83 cycle/m): 64 samples, so 4 x 64 = 256 samples,
/// 2.55 m.
#[test]
fn a_short_profile_is_refused_with_the_minimum_length() {
    let dir = temp_dir();
    let csv = dir.path().join("short.csv");
    std::fs::write(&csv, "distance_m,elevation_m\n0,0\n0.5,0.001\n1.0,0\n").unwrap();
    let a = ridesim().arg("road").arg(&csv).assert().failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("101 samples at 0.01 m") && e.contains("at least 256 samples (2.55 m"),
        "{e}"
    );
}

/// `class = "c"` ran as "class c"; it is class C everywhere.
#[test]
fn a_lower_case_class_is_the_iso_class() {
    let dir = temp_dir();
    let scenario = edited(
        dir.path(),
        "paper.toml",
        &[("class = \"C\"", "class = \"c\"")],
    );
    let a = ridesim()
        .arg("road")
        .arg(&scenario)
        .arg("--out")
        .arg(dir.path().join("r"))
        .assert()
        .success();
    let out = stdout_of(&a);
    assert!(out.contains("class C") && !out.contains("class c"), "{out}");
}

/// `expected >= 0.06666666666666667 s`: bounds in messages are rounded
/// (up, to four significant figures, so the value shown passes): 2 bins up
/// to 30 Hz need segment_s >= 2/30 = 0.06667 s.
#[test]
fn bounds_in_messages_are_rounded() {
    let dir = temp_dir();
    let scenario = edited(
        dir.path(),
        "paper.toml",
        &[("segment_s = 20.0", "segment_s = 0.05")],
    );
    let a = ridesim().arg("run").arg(&scenario).assert().failure();
    let e = stderr_of(&a);
    assert!(e.contains("segment_s = 0.05: expected >= 0.06667 s"), "{e}");
}

/// `sensitivity` named the design by its `name` key where the file is
/// meant: a design that cannot be analysed over the sweep is named by
/// its file.
#[test]
fn sensitivity_names_the_design_file() {
    let dir = temp_dir();
    let config = edited(
        dir.path(),
        "optimize-paper.toml",
        &[("bump = \"-30:30:1\"", "bump = \"-400:400:1\"")],
    );
    let a = ridesim()
        .args(["sensitivity", ORIGINAL, "--config"])
        .arg(&config)
        .arg("--out")
        .arg(dir.path().join("s"))
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(e.contains(&format!("the design {ORIGINAL}")), "{e}");
    assert!(!e.contains("design `paper-original`"), "{e}");
}

/// `--pick 9999` was refused only after the whole NSGA-II run: an index
/// at or past the population is refused before it starts.
#[test]
fn an_impossible_pick_is_refused_before_the_run() {
    let a = ridesim()
        .args(["optimize", ORIGINAL, "--method", "nsga2", "--pick", "9999"])
        .timeout(std::time::Duration::from_secs(20))
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("--pick 9999: expected an index below the population (100)"),
        "{e}"
    );
}

/// Every optimize run drew paper-optimized (the paper's optimization of
/// paper-original, a front corner) as a reference, even for a rear
/// corner. The GA ended on its bounds in some variables without a word;
/// with 1 bit per variable every variable is on a bound, and it says so.
#[test]
fn optimize_draws_only_references_that_apply_and_warns_on_bounds() {
    let dir = temp_dir();
    let out = dir.path().join("o");
    let a = ridesim()
        .args([
            "optimize",
            "tests/data/designs/rear.toml",
            "--population",
            "8",
            "--generations",
            "2",
            "--quiet",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let e = stderr_of(&a);
    assert!(
        e.contains("note: reference design scenarios/designs/paper-optimized.toml not drawn"),
        "{e}"
    );
    let compare = std::fs::read_to_string(out.join("compare/compare.csv")).unwrap();
    assert!(!compare.contains("paper-optimized"), "{compare}");

    let config = edited(
        dir.path(),
        "optimize-paper.toml",
        &[("bits = 8", "bits = 1")],
    );
    let a = ridesim()
        .args([
            "optimize",
            ORIGINAL,
            "--population",
            "8",
            "--generations",
            "2",
        ])
        .args(["--quiet", "--config"])
        .arg(&config)
        .arg("--out")
        .arg(dir.path().join("b"))
        .assert()
        .success();
    let e = stderr_of(&a);
    assert!(
        e.contains("optimized.toml: the optimized design lies on the bounds of 10 of 10 variables"),
        "{e}"
    );
}

/// Lift-off notes of a comparison of designs read the same for every
/// design; each names its design.
#[test]
fn lift_off_notes_name_the_design() {
    let dir = temp_dir();
    let a = ridesim()
        .args(["run", "scenarios/rough-road-nonlinear.toml", "--quiet"])
        .args(["--front-design", ORIGINAL, "--front-design", OPTIMIZED])
        .arg("--out")
        .arg(dir.path().join("cmp"))
        .assert()
        .success();
    let e = stderr_of(&a);
    let notes: Vec<&str> = e.lines().filter(|l| l.contains("left the road")).collect();
    assert_eq!(notes.len(), 2, "{e}");
    assert!(notes[0].contains("front design paper-original"), "{e}");
    assert!(notes[1].contains("front design paper-optimized"), "{e}");
}
