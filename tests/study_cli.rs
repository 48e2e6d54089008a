//! `ridesim study` (and `ridesim` without a subcommand): the whole paper
//! study end to end, on the shipped scenarios.

use assert_cmd::Command;
use std::collections::HashMap;
use std::path::Path;

fn ridesim() -> Command {
    Command::cargo_bin("ridesim").unwrap()
}

/// `range` of every (design, quantity) row of a compare.csv.
fn ranges(path: &Path) -> HashMap<(String, String), f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("design,quantity,static,min,max,range"),
        "{}",
        path.display()
    );
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            ((f[0].to_string(), f[1].to_string()), f[5].parse().unwrap())
        })
        .collect()
}

#[test]
fn study_writes_every_step_and_the_ga_design_beats_both_paper_designs() {
    let out = tempfile::tempdir().unwrap();
    let scenarios = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let assert = ridesim()
        .args(["study", "--quiet", "--scenarios"])
        .arg(&scenarios)
        .arg("--out")
        .arg(out.path())
        .assert()
        .success();
    let stdout = String::from_utf8_lossy(&assert.get_output().stdout).to_string();
    for step in 1..=6 {
        assert!(stdout.contains(&format!("=== {step}. ")), "{stdout}");
    }
    for f in [
        "kinematics/paper-original/bump.csv",
        "kinematics/paper-optimized/steer.csv",
        "kinematics/paper-original-ga/bump.csv",
        "compare/compare.csv",
        "sensitivity/paper-original/sensitivity.csv",
        "optimize/paper-original/optimized.toml",
        "optimize/paper-original/compare.png",
        "paper/summary.csv",
        "paper/40kmh/frf.csv",
        "paper/80kmh/body_accel.png",
        "paper/frf_body_accel.png",
        "speed-sweep/comfort.png",
        "speed-sweep/140kmh/time_history.csv",
    ] {
        assert!(out.path().join(f).is_file(), "{f} missing");
    }
    // The paper's headline objective: smaller toe and camber ranges over
    // -30..30 mm than the original (1.2028 / 0.9066 deg here) and the
    // paper-optimized design (2.5230 / 1.4322 deg), by a clear margin.
    let r = ranges(
        &out.path()
            .join("optimize/paper-original/compare/compare.csv"),
    );
    let get = |d: &str, q: &str| r[&(d.to_string(), q.to_string())];
    for q in ["toe_deg", "camber_deg"] {
        let ga = get("paper-original-ga", q);
        let best_paper = get("paper-original", q).min(get("paper-optimized", q));
        assert!(ga < 0.5 * best_paper, "{q}: GA {ga} vs {best_paper}");
    }
}

#[test]
fn no_subcommand_runs_the_study_and_says_what_is_missing_elsewhere() {
    // Run where there is no scenarios/ folder: a clear error, exit code 1,
    // and nothing written.
    let dir = tempfile::tempdir().unwrap();
    let assert = ridesim().current_dir(dir.path()).assert().code(1);
    let stderr = String::from_utf8_lossy(&assert.get_output().stderr).to_string();
    assert!(
        stderr.contains("scenarios/designs/paper-original.toml: not found"),
        "{stderr}"
    );
    assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
}
