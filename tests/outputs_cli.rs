//! Output folders as a whole (issue 8, items 8-9, 12, 13, 15): every
//! command builds its folder beside the destination and swaps it in only on
//! success, so a folder never mixes two runs and a failure leaves the old
//! folder as it was and nothing new; options that did nothing are refused;
//! a FIFO input is refused instead of blocking; warnings go to stderr.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{project_dir, ridesim, temp_dir, tree};

const ORIGINAL: &str = "scenarios/designs/paper-original.toml";

/// Names in `dir` that start with `.ridesim-` (staging or old folders).
fn leftovers(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".ridesim-"))
        .collect()
}

fn stderr_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stderr).into_owned()
}

fn stdout_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stdout).into_owned()
}

/// Marks the folder `dir` as ridesim's, as a run would have: its
/// provenance.toml lists the files it holds.
fn ridesim_folder(dir: &Path) {
    ridesim::io::Provenance::new("test", vec!["ridesim".into()], Vec::new())
        .write_into(dir)
        .unwrap();
}

/// A short copy of scenarios/paper.toml with `speeds` (km/h), 20 s long.
fn short_scenario(dir: &Path, speeds: &str) -> PathBuf {
    let text = std::fs::read_to_string(project_dir().join("scenarios/paper.toml"))
        .unwrap()
        .replace(
            "speeds_kmh = [40.0, 80.0]",
            &format!("speeds_kmh = [{speeds}]"),
        )
        .replace("duration_s = 120.0", "duration_s = 20.0")
        .replace("segment_s = 20.0", "segment_s = 5.0");
    let path = dir.join(format!(
        "short-{}.toml",
        speeds.replace([',', ' ', '.'], "_")
    ));
    std::fs::write(&path, text).unwrap();
    path
}

/// Before: a GA run into a folder an NSGA-II run had used kept the
/// NSGA-II `pareto.csv` and `pareto.png`, as if the GA had written them.
#[test]
fn a_ga_run_replaces_an_nsga2_folder_without_its_pareto_files() {
    let dir = temp_dir();
    let out = dir.path().join("opt");
    let small = ["--population", "12", "--generations", "3", "--quiet"];
    ridesim()
        .args(["optimize", ORIGINAL, "--method", "nsga2"])
        .args(small)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    assert!(out.join("pareto.csv").exists());
    ridesim()
        .args(["optimize", ORIGINAL])
        .args(small)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let files = tree(&out);
    assert!(
        !files.iter().any(|f| f.to_string_lossy().contains("pareto")),
        "{files:?}"
    );
    assert!(out.join("optimized.toml").exists());
    assert!(
        leftovers(dir.path()).is_empty(),
        "{:?}",
        leftovers(dir.path())
    );
}

/// Before: re-running a scenario with fewer speeds kept the old speed
/// folders (80kmh/ here) beside the new run's.
#[test]
fn a_rerun_with_fewer_speeds_keeps_no_old_speed_folder() {
    let dir = temp_dir();
    let out = dir.path().join("ride");
    for (speeds, expect_80) in [("40.0, 80.0", true), ("40.0", false)] {
        let scenario = short_scenario(dir.path(), speeds);
        ridesim()
            .args(["run", "--quiet"])
            .arg(&scenario)
            .arg("--out")
            .arg(&out)
            .assert()
            .success();
        assert_eq!(out.join("80kmh").exists(), expect_80, "speeds {speeds}");
        assert!(out.join("40kmh/frf.csv").exists());
    }
    assert!(leftovers(dir.path()).is_empty());
}

/// Replacing a folder deletes what is in it, so ridesim replaces only a
/// folder of its own outputs: `--out` on a folder holding anything else
/// (here notes.txt) is refused, naming the file, and nothing is touched.
#[test]
fn a_folder_with_other_files_is_never_replaced() {
    let dir = temp_dir();
    let out = dir.path().join("mine");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "keep me").unwrap();
    let a = ridesim()
        .args(["kinematics", ORIGINAL, "--out"])
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("notes.txt") && e.contains("give another --out"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "one line: {e}");
    assert_eq!(tree(&out), vec![PathBuf::from("notes.txt")]);
    assert!(leftovers(dir.path()).is_empty());
}

/// A small tmpfs, unmounted when dropped; `None` (the test skips) where
/// mounting is not permitted (not root, or in a container without it).
struct Tmpfs(tempfile::TempDir);

impl Tmpfs {
    fn mount(size: &str) -> Option<Tmpfs> {
        let dir = temp_dir();
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
            .arg(dir.path())
            .stderr(std::process::Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if ok {
            Some(Tmpfs(dir))
        } else {
            eprintln!("skipped: cannot mount a tmpfs here (needs root and mount permission)");
            None
        }
    }

    fn path(&self) -> &Path {
        self.0.path()
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.0.path()).status();
    }
}

/// Before: on a full disk `optimize` left `optimized.toml` and
/// `convergence.csv` (a user takes the run as done), and the message was
/// a raw Debug dump. Now the previous folder is untouched, nothing new
/// remains, and the error is one line.
#[test]
fn optimize_on_a_full_disk_leaves_the_old_folder_and_nothing_new() {
    let Some(fs) = Tmpfs::mount("256k") else {
        return;
    };
    let out = fs.path().join("opt");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("optimized.toml"), "name = \"old\"\n").unwrap();
    // The old folder is ridesim's (its provenance lists its one file).
    ridesim_folder(&out);
    let a = ridesim()
        .args([
            "optimize",
            ORIGINAL,
            "--population",
            "12",
            "--generations",
            "3",
        ])
        .args(["--quiet", "--out"])
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(e.starts_with("error: "), "{e}");
    assert!(
        !e.contains("Os {") && !e.contains("kind:"),
        "no Debug dump: {e}"
    );
    assert_eq!(e.lines().count(), 1, "one line: {e}");
    assert_eq!(
        tree(&out),
        vec![
            PathBuf::from("optimized.toml"),
            PathBuf::from("provenance.toml")
        ]
    );
    assert_eq!(
        std::fs::read_to_string(out.join("optimized.toml")).unwrap(),
        "name = \"old\"\n"
    );
    assert!(
        leftovers(fs.path()).is_empty(),
        "{:?}",
        leftovers(fs.path())
    );
}

/// The README said an oversized run is refused before it starts, but
/// nothing checked the disk. On a 1 MB file system a 20 s run at two
/// speeds (4,001 time-history rows of 9 fields per speed at 24 bytes a
/// field, plus 1 MB per speed and 1 MB for the rest: about 3.7 MB) is
/// refused up front, with the bytes needed and free, and nothing is
/// written.
#[test]
fn a_run_that_cannot_fit_on_the_disk_is_refused_before_it_starts() {
    let Some(fs) = Tmpfs::mount("1m") else {
        return;
    };
    let dir = temp_dir();
    let scenario = short_scenario(dir.path(), "40.0, 80.0");
    let out = fs.path().join("ride");
    let a = ridesim()
        .args(["run", "--quiet"])
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("the run needs about") && e.contains("are free on its file system"),
        "{e}"
    );
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!out.exists());
    assert!(leftovers(fs.path()).is_empty());
}

/// The study stages its whole tree: failing at step 6 (the speed sweep,
/// refused for want of disk space on a 40 MB file system: steps 1-5 use
/// about 15 MB, the sweep's 13 speeds are estimated at 13 x 3.6 MB = 48
/// MB) keeps the previous results exactly as they were, adds nothing,
/// and leaves other commands' folders alone.
#[test]
fn a_study_failing_at_step_6_leaves_the_previous_results_untouched() {
    let Some(fs) = Tmpfs::mount("40m") else {
        return;
    };
    let out = fs.path().join("results");
    for old in [
        "paper/summary.csv",
        "speed-sweep/summary.csv",
        "mine/notes.txt",
    ] {
        let p = out.join(old);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, "old").unwrap();
    }
    // The study's old folders are ridesim's; `mine/` is the user's.
    ridesim_folder(&out.join("paper"));
    ridesim_folder(&out.join("speed-sweep"));
    let before = tree(&out);
    let a = ridesim()
        .args(["study", "--quiet", "--out"])
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(stdout_of(&a).contains("=== 6."), "reached step 6");
    assert!(!stdout_of(&a).contains("=== 7."), "failed at step 6");
    assert!(e.contains("the run needs about"), "{e}");
    assert_eq!(tree(&out), before);
    assert_eq!(
        std::fs::read_to_string(out.join("paper/summary.csv")).unwrap(),
        "old"
    );
    assert!(
        leftovers(fs.path()).is_empty(),
        "{:?}",
        leftovers(fs.path())
    );
}

/// Before: `timeout 5 ridesim run fifo.toml` blocked in open(2) and one
/// SIGTERM did not end it. A FIFO is refused before anything opens it.
#[cfg(unix)]
#[test]
fn a_fifo_input_is_refused_without_blocking() {
    let dir = temp_dir();
    let fifo = dir.path().join("fifo.toml");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        eprintln!("skipped: mkfifo is not available");
        return;
    }
    for args in [
        vec!["run".to_string()],
        vec!["kinematics".to_string()],
        vec!["optimize".to_string()],
        vec!["sensitivity".to_string()],
    ] {
        let a = ridesim()
            .args(&args)
            .arg(&fifo)
            .arg("--out")
            .arg(dir.path().join("out"))
            .timeout(std::time::Duration::from_secs(20))
            .assert()
            .failure();
        let e = stderr_of(&a);
        assert!(
            e.contains("is a FIFO") && e.contains("expected a regular file"),
            "{args:?}: {e}"
        );
    }
    assert!(!dir.path().join("out").exists());
}

/// Options that did nothing are refused, naming the option and value.
#[test]
fn options_that_would_do_nothing_are_refused() {
    let dir = temp_dir();
    let out = dir.path().join("out");
    let cases: [(&[&str], &str); 4] = [
        (
            &["optimize", ORIGINAL, "--pick", "2"],
            "--pick 2: only with --method nsga2",
        ),
        (
            &[
                "kinematics",
                "tests/data/designs/rear.toml",
                "--steer=-5:5:5",
            ],
            "--steer -5:5:5",
        ),
        (
            &["kinematics", ORIGINAL, "--bump=-30:30:100"],
            "does not end the grid at MAX 30 mm",
        ),
        (&["kinematics", ORIGINAL, "--bump=0:0:1"], "single point"),
    ];
    for (args, expect) in cases {
        let a = ridesim()
            .args(args)
            .arg("--out")
            .arg(&out)
            .assert()
            .failure();
        let e = stderr_of(&a);
        assert!(e.contains(expect), "{args:?}: {e}");
    }
    assert!(!out.exists());
}

/// A config sweep of 0:0:1 made every range 0, so the GA wrote a random
/// design as "optimized"; it is refused, naming the key.
#[test]
fn a_single_point_config_sweep_is_refused() {
    let dir = temp_dir();
    let text = std::fs::read_to_string(project_dir().join("scenarios/optimize-paper.toml"))
        .unwrap()
        .replace("bump = \"-30:30:1\"", "bump = \"0:0:1\"");
    let config = dir.path().join("c.toml");
    std::fs::write(&config, text).unwrap();
    let out = dir.path().join("out");
    let a = ridesim()
        .args(["optimize", ORIGINAL, "--config"])
        .arg(&config)
        .arg("--out")
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(e.contains("bump") && e.contains("single point"), "{e}");
    assert!(!out.exists());
}

/// Warnings go to stderr with `warning:`, one line per run: paper.toml's
/// 80 km/h tyres leave the road 2.5e-3 % (front) and 5.8e-3 % (rear) of
/// the time, which once printed as two stdout lines per run.
#[test]
fn run_warnings_are_one_stderr_line() {
    let dir = temp_dir();
    let a = ridesim()
        .args(["run", "scenarios/paper.toml", "--quiet", "--out"])
        .arg(dir.path().join("p"))
        .assert()
        .success();
    assert!(!stdout_of(&a).contains("warning"), "{}", stdout_of(&a));
    let warnings: Vec<String> = stderr_of(&a)
        .lines()
        .filter(|l| l.starts_with("warning:"))
        .map(str::to_string)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(warnings[0].contains("80 km/h front") && warnings[0].contains("80 km/h rear"));
}

/// `kinematics` takes `--quiet` as every command does; `study --help`
/// names every file it needs, paper-coil-nonlinear.toml (section 7's
/// scenario) included.
#[test]
fn kinematics_takes_quiet_and_study_help_names_paper_coil() {
    let dir = temp_dir();
    ridesim()
        .args(["kinematics", ORIGINAL, "--quiet", "--out"])
        .arg(dir.path().join("k"))
        .assert()
        .success();
    let a = ridesim().args(["study", "--help"]).assert().success();
    assert!(
        stdout_of(&a).contains("paper-coil-nonlinear.toml"),
        "{}",
        stdout_of(&a)
    );
}

/// Tables print no negative zero (static camber -3e-14 deg once showed as
/// `-0.0000`) and the CSVs no round-off noise (`0.0000000000000222`).
#[test]
fn no_negative_zero_or_round_off_noise_in_kinematics_outputs() {
    let dir = temp_dir();
    let out = dir.path().join("k");
    let a = ridesim()
        .args([
            "kinematics",
            "scenarios/designs/paper-optimized.toml",
            "--out",
        ])
        .arg(&out)
        .assert()
        .success();
    let text = stdout_of(&a);
    assert!(!text.contains("-0.0000 "), "{text}");
    for f in ["bump.csv", "steer.csv"] {
        let csv = std::fs::read_to_string(out.join(f)).unwrap();
        assert!(!csv.contains("0.0000000000"), "{f}");
    }
}
