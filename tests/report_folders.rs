//! `ridesim report` on what a folder holds (issue 16, item 3): a run's
//! folder (one speed, a sweep), a kinematics folder, a tree of two kinds,
//! a folder ridesim did not make. Each page is titled from the folder's
//! provenance.toml and shows the folder's own numbers, never the study's
//! title, seed or Table 1 hardpoints; headless Chromium renders the tree.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::sync::OnceLock;

fn bin() -> &'static str {
    env!("CARGO_BIN_EXE_ridesim")
}

fn project() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn ridesim(args: &[&str], paths: &[&Path]) -> Output {
    Command::new(bin())
        .current_dir(project())
        .args(args)
        .args(paths)
        .output()
        .unwrap()
}

fn ok(o: &Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// speed-sweep.toml cut short (20 s, the Welch segment of 10 s twice),
/// at `speeds`, named `name`, with seed 7 (not the study's 1).
fn scenario(dir: &Path, name: &str, speeds: &str) -> PathBuf {
    let text = std::fs::read_to_string(project().join("scenarios/speed-sweep.toml")).unwrap();
    let text: String = text
        .lines()
        .map(|l| {
            if l.starts_with("speeds_kmh") {
                format!("speeds_kmh = {speeds}")
            } else if l.starts_with("duration_s") {
                "duration_s = 20.0".into()
            } else if l.starts_with("name") {
                format!("name = \"{name}\"")
            } else if l.starts_with("seed") {
                "seed = 7".into()
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let p = dir.join(format!("{name}.toml"));
    std::fs::write(&p, text).unwrap();
    p
}

/// A tree of output folders, made once: tree/sweep (30, 90 km/h),
/// tree/kin (paper-optimized's kinematics), and single (50 km/h).
fn folders() -> &'static (tempfile::TempDir, PathBuf) {
    static DIR: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().to_path_buf();
        let sweep = scenario(&root, "mysweep", "[30.0, 90.0]");
        let single = scenario(&root, "single", "[50.0]");
        ok(&ridesim(
            &["run", "--quiet", "--out"],
            &[&root.join("tree/sweep"), &sweep],
        ));
        ok(&ridesim(
            &["run", "--quiet", "--out"],
            &[&root.join("single"), &single],
        ));
        ok(&ridesim(
            &[
                "kinematics",
                "scenarios/designs/paper-optimized.toml",
                "--quiet",
                "--out",
            ],
            &[&root.join("tree/kin")],
        ));
        (dir, root)
    })
}

/// The page `report` writes for `dir`.
fn report(dir: &Path) -> String {
    let out = dir.with_extension("html");
    ok(&ridesim(&["report"], &[dir, Path::new("--out"), &out]));
    std::fs::read_to_string(out).unwrap()
}

/// The CSV file as (headers, rows).
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let h = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect())
        .collect();
    (h, rows)
}

/// Every cell of the page's table `id` (cells carry their CSV column in
/// data-col) against `file`, to the 4 significant digits shown; returns
/// the number of cells compared.
fn check_table(html: &str, id: &str, file: &Path) -> usize {
    let (h, rows) = csv(file);
    let start = html
        .find(&format!("<table id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no table {id}"));
    let body = &html[start..start + html[start..].find("</table>").unwrap()];
    let body = &body[body.find("<tbody>").unwrap()..];
    let shown: Vec<&str> = body.split("<tr>").skip(1).collect();
    assert_eq!(shown.len(), rows.len(), "{id}: rows");
    let mut n = 0;
    for (row, crow) in shown.iter().zip(&rows) {
        for td in row.split("<td data-col=\"").skip(1) {
            let (col, rest) = td.split_once('"').unwrap();
            let text = &rest[1..rest.find("</td>").unwrap()];
            let v = &crow[h.iter().position(|x| x == col).unwrap()];
            match (text.parse::<f64>(), v.parse::<f64>()) {
                (Ok(a), Ok(b)) => assert!((a - b).abs() <= 5e-4 * b.abs(), "{col}: {a} vs {b}"),
                _ => assert_eq!(text, v, "{col}"),
            }
            n += 1;
        }
    }
    n
}

/// Nothing of the study: its title, its optimization config's seed, its
/// Table 1 hardpoints, its "Missing" boxes.
fn assert_not_the_study(html: &str) {
    for study in [
        "the ride-comfort study",
        "ridesim study report",
        "Missing:",
        "optimize-paper.toml",
        "paper-original",
        "seed 1",
        "headline",
    ] {
        assert!(!html.contains(study), "the study's {study:?} on the page");
    }
}

#[test]
fn a_sweep_folder_shows_its_speeds_and_summary() {
    let root = &folders().1;
    let dir = root.join("tree/sweep");
    let html = report(&dir);
    assert_not_the_study(&html);
    assert!(html.contains("a speed sweep, 2 speeds (30-90 km/h)"));
    // Its record: the command that made it; its scenario's own seed (7).
    assert!(html.contains("Made by <code>ridesim run"));
    assert!(html.contains("Scenario &quot;mysweep&quot;"));
    assert!(html.contains("ISO 8608 class C, seed 7."));
    // Every column of summary.csv: 2 speeds x its 17 columns.
    assert_eq!(
        check_table(&html, "f0-ride-summary", &dir.join("summary.csv")),
        2 * 17
    );
    for speed in ["<h3>30 km/h</h3>", "<h3>90 km/h</h3>"] {
        assert!(html.contains(speed), "{speed}");
    }
    assert!(html.contains("Comfort against speed"));
    assert!(html.contains("Body acceleration, 90 km/h, first 10 s of 20 s"));
}

#[test]
fn a_single_run_shows_its_one_speed() {
    let dir = folders().1.join("single");
    let html = report(&dir);
    assert_not_the_study(&html);
    assert!(html.contains("a ride run at 50 km/h"));
    assert_eq!(
        check_table(&html, "f0-ride-summary", &dir.join("summary.csv")),
        17
    );
    assert!(html.contains("<h3>50 km/h</h3>"));
    // One speed: no chart against speed.
    assert!(!html.contains("Comfort against speed"));
}

#[test]
fn a_kinematics_folder_shows_its_curves_and_its_own_hardpoints() {
    let dir = folders().1.join("tree/kin");
    let html = report(&dir);
    assert_not_the_study(&html);
    assert!(html.contains("kinematics of paper-optimized"));
    assert!(html.contains("Camber against travel") && html.contains("Toe against travel"));
    // The design's own hardpoints: paper-optimized's tie_rod_outer z is
    // Table 3's -75 mm, not Table 1's -100.
    let row = "<tr><td>tie_rod_outer</td><td>z</td><td>-75.00</td></tr>";
    assert!(html.contains(row), "{row}");
    assert!(html.contains("<th>paper-optimized (mm)</th>"));
    // The ranges table is bump.csv's: the toe range of paper-optimized.
    let (h, rows) = csv(&dir.join("bump.csv"));
    let i = h.iter().position(|c| c == "toe_deg").unwrap();
    let toe: Vec<f64> = rows.iter().map(|r| r[i].parse().unwrap()).collect();
    let range =
        toe.iter().cloned().fold(f64::MIN, f64::max) - toe.iter().cloned().fold(f64::MAX, f64::min);
    let shown = ridesim::report::html::fmt_num(range);
    assert!(html.contains(&format!("<td>{shown}</td></tr>")), "{shown}");
}

#[test]
fn a_design_changed_since_is_not_shown() {
    // A kinematics folder whose design file was edited after the run: its
    // record's hash no longer matches, so the page shows no hardpoints
    // and says why.
    let dir = tempfile::tempdir().unwrap();
    let design = dir.path().join("mine.toml");
    std::fs::copy(
        project().join("scenarios/designs/paper-optimized.toml"),
        &design,
    )
    .unwrap();
    let out = dir.path().join("kin");
    ok(&ridesim(
        &["kinematics", "--quiet"],
        &[&design, Path::new("--out"), &out],
    ));
    let text = std::fs::read_to_string(&design).unwrap();
    std::fs::write(&design, text.replace("-75.0", "-80.0")).unwrap();
    let html = report(&out);
    assert!(!html.contains("<table id=\"f0-hardpoints\">"));
    assert!(html.contains("changed since this folder was made"));
    assert!(html.contains("Camber against travel"));
}

#[test]
fn a_tree_of_two_kinds_has_a_section_each() {
    let root = folders().1.join("tree");
    let html = report(&root);
    assert_not_the_study(&html);
    assert!(html.contains(": 2 output folders</h1>"));
    // Sorted by path: kin, then sweep.
    let kin = html.find("<h2><code>kin</code>: kinematics of paper-optimized</h2>");
    let sweep = html.find("<h2><code>sweep</code>: a speed sweep, 2 speeds (30-90 km/h)</h2>");
    assert!(kin.unwrap() < sweep.unwrap());
    check_table(&html, "f1-ride-summary", &root.join("sweep/summary.csv"));
    assert!(html.contains("<table id=\"f0-hardpoints\">"));
    // The page refers to nothing outside itself.
    for bad in ["href=", "src=", "<script", "<img"] {
        assert!(!html.contains(bad), "{bad}");
    }
}

#[test]
fn a_folder_ridesim_did_not_make_is_refused_in_one_line() {
    let dir = tempfile::tempdir().unwrap();
    let mine = dir.path().join("mine");
    std::fs::create_dir(&mine).unwrap();
    std::fs::write(mine.join("summary.csv"), "speed_kmh\n40\n").unwrap();
    let out = dir.path().join("page.html");
    let o = ridesim(&["report"], &[&mine, Path::new("--out"), &out]);
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim().lines().count(), 1, "{err}");
    assert!(err.contains("mine: no provenance.toml"), "{err}");
    assert!(!out.exists(), "nothing written");
    // Inside a tree, such a folder is named on the page and warned about.
    let tree = dir.path().join("tree");
    std::fs::create_dir(&tree).unwrap();
    std::fs::rename(&mine, tree.join("mine")).unwrap();
    let kin = folders().1.join("tree/kin");
    let copy = tree.join("kin");
    std::fs::create_dir(&copy).unwrap();
    for f in ["bump.csv", "provenance.toml"] {
        std::fs::copy(kin.join(f), copy.join(f)).unwrap();
    }
    let o = ridesim(&["report"], &[&tree, Path::new("--out"), &out]);
    ok(&o);
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(html.contains("mine: no provenance.toml"));
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning: mine: no provenance.toml"));
}

#[test]
fn chromium_renders_a_tree_page() {
    let chromium = Path::new("/usr/bin/chromium");
    if !chromium.exists() {
        println!("skipped: chromium not installed");
        return;
    }
    let root = folders().1.join("tree");
    report(&root);
    let page = root.with_extension("html");
    let dir = tempfile::tempdir().unwrap();
    let shot = dir.path().join("shot.png");
    let profile = tempfile::tempdir().unwrap();
    let st = Command::new(chromium)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--window-size=1280,3000",
        ])
        .arg(format!("--user-data-dir={}", profile.path().display()))
        .arg(format!("--screenshot={}", shot.display()))
        .arg(format!("file://{}", page.display()))
        .output()
        .unwrap();
    assert!(
        st.status.success(),
        "{}",
        String::from_utf8_lossy(&st.stderr)
    );
    let img = image::open(&shot).unwrap().to_rgb8();
    assert_eq!(img.dimensions(), (1280, 3000));
    let ink = img.pixels().filter(|p| p.0 != [255, 255, 255]).count();
    assert!(ink > 1280 * 3000 / 50, "{ink} non-white pixels");
}
