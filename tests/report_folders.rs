//! `ridesim report` on what a folder holds (issue 16, item 3): a run's
//! folder (one speed, a sweep), a kinematics folder, a tree of two kinds,
//! a folder ridesim did not make. Each page is titled from the folder's
//! provenance.toml and shows the folder's own numbers, never the study's
//! title, seed or Table 1 hardpoints; headless Chromium renders the tree.

mod common;

use std::path::{Path, PathBuf};
use std::process::Output;
use std::sync::OnceLock;

use common::html::{assert_inked, check_table, chromium, chromium_renders};
use common::{assert_success, project_dir, read_csv as csv, ridesim_process};

fn ridesim(args: &[&str], paths: &[&Path]) -> Output {
    ridesim_process().args(args).args(paths).output().unwrap()
}

/// speed-sweep.toml cut short (20 s, the Welch segment of 10 s twice),
/// at `speeds`, named `name`, with seed 7 (not the study's 1).
fn scenario(dir: &Path, name: &str, speeds: &str) -> PathBuf {
    let text = std::fs::read_to_string(project_dir().join("scenarios/speed-sweep.toml")).unwrap();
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
/// tree/kin (paper-optimized's kinematics), single (50 km/h) and road
/// (the shipped cobblestone road's roughness).
fn folders() -> &'static (tempfile::TempDir, PathBuf) {
    static DIR: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let root = dir.path().to_path_buf();
        let sweep = scenario(&root, "mysweep", "[30.0, 90.0]");
        let single = scenario(&root, "single", "[50.0]");
        assert_success(&ridesim(
            &["run", "--quiet", "--out"],
            &[&root.join("tree/sweep"), &sweep],
        ));
        assert_success(&ridesim(
            &["run", "--quiet", "--out"],
            &[&root.join("single"), &single],
        ));
        assert_success(&ridesim(
            &[
                "kinematics",
                "scenarios/designs/paper-optimized.toml",
                "--quiet",
                "--out",
            ],
            &[&root.join("tree/kin")],
        ));
        assert_success(&ridesim(
            &[
                "road",
                "scenarios/roads/cobblestone.crg",
                "--quiet",
                "--out",
            ],
            &[&root.join("road")],
        ));
        (dir, root)
    })
}

/// The page `report` writes for `dir`.
fn report(dir: &Path) -> String {
    let out = dir.with_extension("html");
    assert_success(&ridesim(&["report"], &[dir, Path::new("--out"), &out]));
    std::fs::read_to_string(out).unwrap()
}

/// `html` with the SVG backend's text layout undone: plotters writes each
/// chart text as `<text ...>\nWORDS\n</text>`; a search for a chart's
/// words reads this form.
fn plain_text(html: &str) -> String {
    html.replace(">\n", ">").replace("\n<", "<")
}

/// The bytes of the PNG the page embeds with `alt` text `alt`.
fn embedded_png(html: &str, alt: &str) -> Vec<u8> {
    let at = html
        .find(&format!("alt=\"{alt}\" src=\"data:image/png;base64,"))
        .unwrap_or_else(|| panic!("no embedded {alt}"));
    let start = at + html[at..].find("base64,").unwrap() + 7;
    let len = html[start..].find('"').unwrap();
    use base64::Engine as _;
    base64::engine::general_purpose::STANDARD
        .decode(&html[start..start + len])
        .unwrap()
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
        project_dir().join("scenarios/designs/paper-optimized.toml"),
        &design,
    )
    .unwrap();
    let out = dir.path().join("kin");
    assert_success(&ridesim(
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
    assert_success(&o);
    let html = std::fs::read_to_string(&out).unwrap();
    assert!(html.contains("mine: no provenance.toml"));
    assert!(String::from_utf8_lossy(&o.stderr).contains("warning: mine: no provenance.toml"));
}

#[test]
fn chromium_renders_a_tree_page() {
    let Some(chromium) = chromium() else {
        return;
    };
    let root = folders().1.join("tree");
    report(&root);
    let page = root.with_extension("html");
    let dir = tempfile::tempdir().unwrap();
    let shot = dir.path().join("shot.png");
    let window = (1280, 3000);
    chromium_renders(
        chromium,
        &page,
        window,
        &format!("--screenshot={}", shot.display()),
    );
    assert_inked(&shot, window);
}

#[test]
fn a_road_folder_shows_its_psd_and_profile_charts() {
    let dir = folders().1.join("road");
    let html = report(&dir);
    assert_not_the_study(&html);
    assert!(html.contains("<h2><code>"));
    assert!(html.contains("a road's roughness</h2>"));
    check_table(&html, "f0-roughness", &dir.join("roughness.csv"));
    // The folder's own psd.png and profile.png, byte for byte, under the
    // road's table; no longer listed as files the page does not draw.
    assert!(html.contains("<h3>The road's charts (its PNG files)</h3>"));
    for png in ["psd.png", "profile.png"] {
        let bytes = std::fs::read(dir.join(png)).unwrap();
        assert!(embedded_png(&html, png) == bytes, "{png}: other bytes");
        assert!(html.contains(&format!("<code>{png}</code>, the folder's own file")));
    }
    assert!(
        !html.contains("not drawn here"),
        "every file of the folder is drawn"
    );
    // Nothing but data URLs: the page refers to nothing outside itself.
    assert_eq!(
        html.matches(" src=\"").count(),
        html.matches(" src=\"data:image/png;base64,").count()
    );
    assert!(!html.contains("href="));
}

#[test]
fn a_sweep_folder_overlays_every_speeds_frf() {
    let dir = folders().1.join("tree/sweep");
    let html = plain_text(&report(&dir));
    // One chart of the body-acceleration FRF with a line per speed, above
    // the speeds' own charts.
    let title = "Body-acceleration FRF of every speed (Welch H1 estimates)";
    let at = html.find(title).unwrap_or_else(|| panic!("no {title:?}"));
    assert!(at < html.find("<h3>30 km/h</h3>").unwrap());
    let chart = &html[at..at + html[at..].find("</svg>").unwrap()];
    for legend in [">30 km/h<", ">90 km/h<"] {
        assert!(chart.contains(legend), "legend {legend}");
    }
    // A half car has no seat: no seat overlay.
    assert!(!html.contains("Seat vertical-acceleration FRF of every speed"));
    // The chart's data: each speed's frf.csv, every row of positive
    // frequency, its Welch H1 gain as written.
    let speeds: Vec<ridesim::report::html::SpeedFiles> = ["30kmh", "90kmh"]
        .iter()
        .map(|name| {
            let (headers, rows) = csv(&dir.join(name).join("frf.csv"));
            ridesim::report::html::SpeedFiles {
                name: name.to_string(),
                time_history: None,
                frf: Some(ridesim::report::html::Table { headers, rows }),
            }
        })
        .collect();
    let charts = ridesim::report::html::frf_overlays(&speeds);
    assert_eq!(charts.len(), 1);
    assert_eq!(charts[0].title, title);
    assert!(charts[0].log_x && charts[0].log_y);
    for (k, name) in ["30kmh", "90kmh"].iter().enumerate() {
        let (h, rows) = csv(&dir.join(name).join("frf.csv"));
        let (f, g) = (
            h.iter().position(|c| c == "frequency_hz").unwrap(),
            h.iter().position(|c| c == "body_accel_gain_1_s2").unwrap(),
        );
        let expected: Vec<(f64, f64)> = rows
            .iter()
            .map(|r| (r[f].parse::<f64>().unwrap(), r[g].parse::<f64>().unwrap()))
            .filter(|&(f, g)| f > 0.0 && g > 0.0)
            .collect();
        assert!(expected.len() > 10, "{name}: {} rows", expected.len());
        assert_eq!(charts[0].series[k].points, expected, "{name}");
    }
}

#[test]
fn a_folder_of_an_unknown_command_shows_its_csvs_and_pngs() {
    // A folder a command this ridesim does not know made (a newer one's):
    // its record, its CSVs as tables of their first 20 rows, its PNGs.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("tolerance");
    std::fs::create_dir_all(dir.join("per-design")).unwrap();
    let rows: String = (0..45)
        .map(|i| format!("{i},{}\n", 0.25 * i as f64))
        .collect();
    std::fs::write(
        dir.join("samples.csv"),
        format!("sample,toe_range_deg\n{rows}"),
    )
    .unwrap();
    std::fs::write(dir.join("per-design/a.csv"), "design,x_mm\nA,1.5\n").unwrap();
    let png = folders().1.join("road/psd.png");
    std::fs::copy(&png, dir.join("histogram.png")).unwrap();
    std::fs::write(dir.join("fake.png"), "not an image").unwrap();
    std::fs::write(
        dir.join("provenance.toml"),
        "marker = \"ridesim output folder\"\nproduced_by = \"tolerance\"\nversion = \"9.9.0\"\n\
         command = [\"ridesim\", \"tolerance\", \"--n\", \"45\"]\n\
         files = [\"fake.png\", \"histogram.png\", \"per-design/a.csv\", \"samples.csv\"]\n",
    )
    .unwrap();
    let html = report(&dir);
    assert_not_the_study(&html);
    assert!(html.contains("made by `tolerance`"));
    assert!(html.contains("Made by <code>ridesim tolerance --n 45</code> (ridesim 9.9.0"));
    // samples.csv: the first 20 of its 45 rows, each cell as written.
    assert!(html.contains("<caption>samples.csv: the first 20 of its 45 rows</caption>"));
    let table = &html[html.find("<table id=\"f0-file-samples-csv\">").unwrap()..];
    let table = &table[..table.find("</table>").unwrap()];
    assert_eq!(table.matches("<tr>").count(), 1 + 20);
    assert!(
        table.contains("<td data-col=\"toe_range_deg\">4.750</td>"),
        "row 19: 0.25 x 19"
    );
    assert!(!table.contains("<td data-col=\"sample\">20</td>"));
    assert!(html.contains("<caption>per-design/a.csv: its 1 row</caption>"));
    // The PNG as its bytes; a .png that is none is said so, not embedded.
    assert!(embedded_png(&html, "histogram.png") == std::fs::read(&png).unwrap());
    assert!(html.contains("fake.png: not a PNG file (no PNG signature): not shown."));
    assert!(!html.contains("not drawn here"));
}
