//! Output folders that never cost a user a file (issue 16, items 1, 2, 4,
//! 5, 6, 7): `--out` replaces only a folder ridesim made (its
//! `provenance.toml` lists every file in it) and never one holding an
//! input of the run; every folder records what produced it; a report page
//! replaces only a page; inputs that are not regular files are refused
//! wherever they are named; stale staging folders of killed runs go.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::{project_dir, ridesim, ridesim_process, temp_dir, tree};

const ORIGINAL: &str = "scenarios/designs/paper-original.toml";

fn stderr_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stderr).into_owned()
}

fn stdout_of(a: &assert_cmd::assert::Assert) -> String {
    String::from_utf8_lossy(&a.get_output().stdout).into_owned()
}

/// Every file below `dir` with its bytes.
fn snapshot(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    tree(dir)
        .into_iter()
        .map(|f| {
            let bytes = std::fs::read(dir.join(&f)).unwrap();
            (f, bytes)
        })
        .collect()
}

/// Names in `dir` that start with `.ridesim-`.
fn hidden(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with(".ridesim-"))
        .collect()
}

/// A user's folder of inputs, every file of a kind ridesim also writes
/// (`*.toml`, `*.csv`): the two shipped designs, a 10 s one-speed copy of
/// paper.toml, a profile road and a scenario driving it, and a copy of
/// the optimization config.
fn inputs_folder(root: &Path) -> PathBuf {
    let dir = root.join("mine");
    std::fs::create_dir_all(&dir).unwrap();
    let p = project_dir();
    for f in ["paper-original.toml", "paper-optimized.toml"] {
        std::fs::copy(p.join("scenarios/designs").join(f), dir.join(f)).unwrap();
    }
    let paper = std::fs::read_to_string(p.join("scenarios/paper.toml"))
        .unwrap()
        .replace("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [40.0]")
        .replace("duration_s = 120.0", "duration_s = 10.0")
        .replace("segment_s = 20.0", "segment_s = 5.0");
    std::fs::write(dir.join("short.toml"), &paper).unwrap();
    // 300 m of a 5 m sine, 10 mm amplitude, every 0.05 m.
    let mut csv = String::from("distance_m,elevation_mm\n");
    for i in 0..=6000 {
        let x = i as f64 * 0.05;
        csv += &format!(
            "{x},{}\n",
            10.0 * (2.0 * std::f64::consts::PI * x / 5.0).sin()
        );
    }
    std::fs::write(dir.join("road.csv"), csv).unwrap();
    std::fs::copy(
        p.join("scenarios/optimize-paper.toml"),
        dir.join("optimize.toml"),
    )
    .unwrap();
    dir
}

/// Issue 16 item 1: `kinematics ... --out scenarios/designs` deleted both
/// shipped designs, the input among them, because a folder of `*.toml`
/// files passed for ridesim output. Now every command refuses `--out` on
/// a folder of the user's own inputs, naming a file in it, and nothing in
/// it changes.
#[test]
fn out_on_a_folder_of_the_users_inputs_is_refused_by_every_command() {
    let root = temp_dir();
    let dir = inputs_folder(root.path());
    let before = snapshot(&dir);
    let d = |f: &str| dir.join(f).display().to_string();
    let small = ["--population", "8", "--generations", "2", "--quiet"];
    let cases: Vec<Vec<String>> = vec![
        vec!["kinematics".into(), d("paper-original.toml")],
        vec![
            "compare".into(),
            d("paper-original.toml"),
            d("paper-optimized.toml"),
        ],
        vec!["sensitivity".into(), d("paper-original.toml")],
        [
            vec!["optimize".to_string(), d("paper-original.toml")],
            small.iter().map(|s| s.to_string()).collect(),
        ]
        .concat(),
        vec!["run".into(), d("short.toml"), "--quiet".into()],
        vec!["road".into(), d("road.csv")],
        // A folder of the user's own, not an input of this run.
        vec!["kinematics".into(), ORIGINAL.into()],
    ];
    for args in cases {
        let a = ridesim()
            .args(&args)
            .arg("--out")
            .arg(&dir)
            .timeout(std::time::Duration::from_secs(120))
            .assert()
            .failure();
        let e = stderr_of(&a);
        assert!(e.starts_with("error: "), "{args:?}: {e}");
        assert!(e.contains(&dir.display().to_string()), "{args:?}: {e}");
        assert!(
            e.contains("an input of this run") || e.contains("not a folder ridesim made"),
            "{args:?}: {e}"
        );
        assert_eq!(e.lines().count(), 1, "{args:?}: one line: {e}");
        assert_eq!(snapshot(&dir), before, "{args:?}: the folder is untouched");
    }
    // The study replaces only its own folders below --out: a folder of the
    // user's where one of them goes is refused before any step runs.
    let results = root.path().join("results");
    std::fs::create_dir_all(results.join("compare")).unwrap();
    std::fs::write(results.join("compare/plan.toml"), "mine = 1\n").unwrap();
    let a = ridesim()
        .args(["study", "--quiet", "--out"])
        .arg(&results)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("plan.toml") && e.contains("not a folder ridesim made"),
        "{e}"
    );
    assert!(!stdout_of(&a).contains("=== 1."), "refused before step 1");
    assert_eq!(tree(&results), vec![PathBuf::from("compare/plan.toml")]);
    assert!(hidden(root.path()).is_empty(), "{:?}", hidden(root.path()));
}

/// A folder ridesim made records what made it (item 2): the command, the
/// version, each input with its SHA-256 and every file; a re-run replaces
/// it; a file the user added to it blocks the next run, named.
#[test]
fn a_ridesim_folder_records_its_inputs_and_is_replaced_only_whole() {
    let root = temp_dir();
    let out = root.path().join("k");
    for _ in 0..2 {
        ridesim()
            .args(["kinematics", ORIGINAL, "--out"])
            .arg(&out)
            .assert()
            .success();
    }
    let record = ridesim::io::read_provenance(&out).unwrap().unwrap();
    assert_eq!(record.produced_by, "kinematics");
    assert_eq!(record.version, env!("CARGO_PKG_VERSION"));
    assert_eq!(record.command[..3], ["ridesim", "kinematics", ORIGINAL]);
    let design = std::fs::read(project_dir().join(ORIGINAL)).unwrap();
    assert_eq!(record.inputs.len(), 1, "{:?}", record.inputs);
    assert_eq!(record.inputs[0].path, Path::new(ORIGINAL));
    assert_eq!(record.inputs[0].bytes, design.len() as u64);
    // sha256_hex is checked against FIPS 180-2's "abc" in its unit test.
    assert_eq!(record.inputs[0].sha256, ridesim::io::sha256_hex(&design));
    let mut files = tree(&out);
    files.retain(|f| f != Path::new("provenance.toml"));
    assert_eq!(record.files, files);
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let a = ridesim()
        .args(["kinematics", ORIGINAL, "--out"])
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("notes.txt") && e.contains("did not write"),
        "{e}"
    );
    assert!(out.join("notes.txt").exists() && out.join("bump.csv").exists());
}

/// Item 2: an edited copy of a design that keeps `name = "paper-original"`
/// silently replaced results/kinematics/paper-original. Now the run warns,
/// naming the file the folder was made from. The report of that folder
/// (a folder page, item 3) sources its section from the folder's own record:
/// the edited file, never the shipped design the name suggests. (The
/// study's page, which prints the study's designs beside each section,
/// flags such a folder instead: report/inputs_check.rs's test.)
#[test]
fn a_folder_made_from_another_design_warns_and_the_report_says_so() {
    let root = temp_dir();
    let results = root.path().join("results");
    let folder = results.join("kinematics/paper-original");
    ridesim()
        .args(["kinematics", ORIGINAL, "--out"])
        .arg(&folder)
        .assert()
        .success();
    let edited = root.path().join("edited.toml");
    let text = std::fs::read_to_string(project_dir().join(ORIGINAL)).unwrap();
    assert!(
        text.contains("tie_rod_outer"),
        "the design names its tie-rod end"
    );
    std::fs::write(
        &edited,
        text.replacen("description", "# edited\ndescription", 1),
    )
    .unwrap();
    let a = ridesim()
        .args(["kinematics"])
        .arg(&edited)
        .arg("--out")
        .arg(&folder)
        .assert()
        .success();
    let e = stderr_of(&a);
    assert!(
        e.starts_with("warning: ") && e.contains(ORIGINAL) && e.contains("does not read"),
        "{e}"
    );
    let page = root.path().join("page.html");
    let a = ridesim()
        .args(["report"])
        .arg(&results)
        .arg("--out")
        .arg(&page)
        .assert()
        .success();
    assert!(stderr_of(&a).is_empty(), "{}", stderr_of(&a));
    let html = std::fs::read_to_string(&page).unwrap();
    assert!(html.contains("edited.toml"));
    assert!(
        !html.contains(ORIGINAL),
        "the page names a file the folder was not made from"
    );
    assert!(html.contains("<table id=\"f0-hardpoints\">"));
}

/// Item 4: `report --out FILE` overwrote any file (a TOML became HTML).
/// It now replaces only a page ridesim wrote; a folder is refused too.
#[test]
fn report_out_replaces_only_a_page_ridesim_wrote() {
    let root = temp_dir();
    let results = root.path().join("results");
    // A results folder holding one output folder (a folder ridesim did not
    // make is refused: item 3).
    ridesim()
        .args(["kinematics", ORIGINAL, "--quiet", "--out"])
        .arg(results.join("kinematics"))
        .assert()
        .success();
    let design = root.path().join("design.toml");
    std::fs::copy(project_dir().join(ORIGINAL), &design).unwrap();
    let before = std::fs::read(&design).unwrap();
    let a = ridesim()
        .arg("report")
        .arg(&results)
        .arg("--out")
        .arg(&design)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(
        e.contains("design.toml") && e.contains("not a file ridesim wrote"),
        "{e}"
    );
    assert_eq!(std::fs::read(&design).unwrap(), before);
    let page = root.path().join("r.html");
    for _ in 0..2 {
        let a = ridesim()
            .args(["report", "--quiet"])
            .arg(&results)
            .arg("--out")
            .arg(&page)
            .assert()
            .success();
        assert_eq!(stdout_of(&a), format!("wrote {}\n", page.display()));
    }
    let a = ridesim()
        .arg("report")
        .arg(&results)
        .arg("--out")
        .arg(root.path())
        .assert()
        .failure();
    assert!(stderr_of(&a).contains("is a folder"), "{}", stderr_of(&a));
    // Item 18: a scenarios folder that does not exist is refused.
    let a = ridesim()
        .arg("report")
        .arg(&results)
        .args(["--scenarios", "/nonexistent-scenarios", "--out"])
        .arg(&page)
        .assert()
        .failure();
    assert!(
        stderr_of(&a).contains("--scenarios /nonexistent-scenarios: no such folder"),
        "{}",
        stderr_of(&a)
    );
}

fn mkfifo(path: &Path) -> bool {
    let made = Command::new("mkfifo")
        .arg(path)
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        eprintln!("skipped: mkfifo is not available");
    }
    made
}

/// Item 5: a FIFO named inside a scenario (the `.crg` or profile of its
/// road, or a design) blocked the open, and no signal but SIGKILL ended
/// it. Every file is opened through one reader that refuses it at once.
#[cfg(unix)]
#[test]
fn a_fifo_named_inside_a_scenario_is_refused_without_blocking() {
    let root = temp_dir();
    let fifo = root.path().join("road.crg");
    if !mkfifo(&fifo) {
        return;
    }
    let scenario = root.path().join("crg.toml");
    let text = std::fs::read_to_string(project_dir().join("scenarios/cobblestone.toml"))
        .unwrap()
        .replace("roads/cobblestone.crg", "road.crg");
    assert!(
        text.contains("\"road.crg\""),
        "the scenario names its road file"
    );
    std::fs::write(&scenario, text).unwrap();
    for args in [vec!["run"], vec!["road"]] {
        let a = ridesim()
            .args(&args)
            .arg(&scenario)
            .arg("--out")
            .arg(root.path().join("out"))
            .timeout(std::time::Duration::from_secs(30))
            .assert()
            .failure();
        let e = stderr_of(&a);
        assert!(
            e.contains("road.crg") && e.contains("is a FIFO"),
            "{args:?}: {e}"
        );
    }
    // `road` on a FIFO or a folder: the uniform message.
    for path in [fifo.clone(), root.path().to_path_buf()] {
        let a = ridesim()
            .arg("road")
            .arg(&path)
            .timeout(std::time::Duration::from_secs(30))
            .assert()
            .failure();
        let e = stderr_of(&a);
        assert!(
            e.starts_with(&format!("error: {}: is a", path.display()))
                && e.contains("expected a regular file"),
            "{e}"
        );
    }
    assert!(!root.path().join("out").exists());
}

/// Item 6: `road` wrote into the destination directly: a folder holding
/// notes.txt was not refused, and its message said "Wrote ..." where every
/// command says "wrote DIR"; it rejected `--quiet`.
#[test]
fn road_writes_through_the_staging_like_every_command() {
    let root = temp_dir();
    let out = root.path().join("road");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let road = "scenarios/roads/cobblestone.crg";
    let a = ridesim()
        .args(["road", road, "--quiet", "--out"])
        .arg(&out)
        .assert()
        .failure();
    assert!(stderr_of(&a).contains("notes.txt"), "{}", stderr_of(&a));
    assert_eq!(tree(&out), vec![PathBuf::from("notes.txt")]);
    std::fs::remove_file(out.join("notes.txt")).unwrap();
    let a = ridesim()
        .args(["road", road, "--quiet", "--out"])
        .arg(&out)
        .assert()
        .success();
    let text = stdout_of(&a);
    assert_eq!(
        text.lines().last(),
        Some(format!("wrote {}", out.display()).as_str()),
        "{text}"
    );
    assert!(out.join("provenance.toml").is_file() && out.join("psd.png").is_file());
    assert!(hidden(root.path()).is_empty());
}

/// A small tmpfs, unmounted when dropped; `None` (the test skips) where
/// mounting is not permitted.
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
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(self.0.path()).status();
    }
}

/// Item 6: on a full disk `road` left roughness.csv behind and printed
/// Rust debug text (`ImageError(IoError(Custom {...}))`). Now nothing is
/// left and the error is one line naming the file.
#[test]
fn road_on_a_full_disk_leaves_nothing_and_says_so_in_one_line() {
    // 64 KiB holds roughness.csv but not the PNGs.
    let Some(fs) = Tmpfs::mount("64k") else {
        return;
    };
    let out = fs.0.path().join("road");
    let a = ridesim()
        .args(["road", "scenarios/roads/cobblestone.crg", "--out"])
        .arg(&out)
        .assert()
        .failure();
    let e = stderr_of(&a);
    assert!(e.starts_with("error: "), "{e}");
    assert!(
        !e.contains("Error(") && !e.contains("Custom {"),
        "no debug text: {e}"
    );
    assert!(e.contains("No space left on device"), "{e}");
    assert_eq!(e.lines().count(), 1, "{e}");
    assert!(!out.exists());
    assert!(hidden(fs.0.path()).is_empty(), "{:?}", hidden(fs.0.path()));
}

/// Item 7: a run killed with SIGKILL left its `.ridesim-stage-*` folder,
/// which no later run removed or mentioned. The next run into the same
/// place removes it and says so.
#[cfg(unix)]
#[test]
fn a_killed_runs_staging_folder_is_removed_by_the_next_run() {
    let root = temp_dir();
    let scenario = inputs_folder(root.path()).join("short.toml");
    let long = root.path().join("long.toml");
    let text = std::fs::read_to_string(&scenario)
        .unwrap()
        .replace("duration_s = 10.0", "duration_s = 3000.0");
    std::fs::write(&long, text).unwrap();
    let out = root.path().join("ride");
    let mut child = ridesim_process()
        .args(["run", "--quiet"])
        .arg(&long)
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let started = std::time::Instant::now();
    while hidden(root.path()).is_empty() && started.elapsed().as_secs() < 60 {
        std::thread::sleep(std::time::Duration::from_millis(50));
    }
    child.kill().unwrap(); // SIGKILL
    child.wait().unwrap();
    let left = hidden(root.path());
    assert_eq!(left.len(), 1, "the killed run left its stage: {left:?}");
    let a = ridesim()
        .args(["run", "--quiet"])
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    let e = stderr_of(&a);
    assert!(
        e.contains(&format!(
            "note: removed {}",
            root.path().join(&left[0]).display()
        )) && e.contains("no longer running"),
        "{e}"
    );
    assert!(hidden(root.path()).is_empty(), "{:?}", hidden(root.path()));
    // An older ridesim's stage names no owner: removed once a day old.
    let old = root.path().join(".ridesim-stage-ride-AbCdEf");
    std::fs::create_dir(&old).unwrap();
    let day_ago = std::time::SystemTime::now() - std::time::Duration::from_secs(25 * 3600);
    std::fs::File::open(&old)
        .unwrap()
        .set_modified(day_ago)
        .unwrap();
    let a = ridesim()
        .args(["run", "--quiet"])
        .arg(&scenario)
        .arg("--out")
        .arg(&out)
        .assert()
        .success();
    assert!(
        stderr_of(&a).contains("untouched for 25 hours"),
        "{}",
        stderr_of(&a)
    );
    assert!(!old.exists());
}
