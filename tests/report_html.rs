//! The study's HTML page (`ridesim report`, and `ridesim study`'s
//! results/report.html): every table cell equals the CSV value it came
//! from (to the 4 significant digits the page shows), the page refers to
//! nothing outside itself, a partial results folder renders with a note
//! of what is missing, and headless Chromium renders and prints it.

mod common;

use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use common::html::{
    assert_cell, assert_inked, check_table, chromium, chromium_renders, table_cells,
};
use common::{assert_success, project_dir, read_csv as csv, ridesim_process};

/// One study run, shared by the tests: (its temp dir, results folder).
fn study() -> &'static (tempfile::TempDir, PathBuf) {
    static STUDY: OnceLock<(tempfile::TempDir, PathBuf)> = OnceLock::new();
    STUDY.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("results");
        let st = ridesim_process()
            .args(["study", "--quiet", "--out"])
            .arg(&out)
            .output()
            .unwrap();
        assert_success(&st);
        (dir, out)
    })
}

/// `html` with the SVG backend's text layout undone: plotters writes each
/// chart text as `<text ...>\nWORDS\n</text>` and escapes `'` as `&apos;`;
/// the page's own HTML has neither, so a search for a chart's words reads
/// this form.
fn plain_text(html: &str) -> String {
    html.replace(">\n", ">")
        .replace("\n<", "<")
        .replace("&apos;", "'")
}

fn page() -> String {
    std::fs::read_to_string(study().1.join("report.html")).unwrap()
}

#[test]
fn every_table_number_equals_its_csv() {
    let html = page();
    let r = &study().1;
    let mut n = 0;
    n += check_table(&html, "ride-summary", &r.join("paper/summary.csv"));
    n += check_table(&html, "speed-summary", &r.join("speed-sweep/summary.csv"));
    n += check_table(&html, "ride-compare", &r.join("ride-designs/compare.csv"));
    n += check_table(
        &html,
        "ride-delta",
        &r.join("ride-designs/compare_delta.csv"),
    );
    n += check_table(&html, "ride-corner", &r.join("ride-designs/compare.csv"));
    n += check_table(
        &html,
        "ride-check",
        &r.join("optimize-ride/paper-original/ride_check.csv"),
    );
    n += check_table(&html, "road-paper", &r.join("paper/summary.csv"));
    n += check_table(&html, "road-speed", &r.join("speed-sweep/summary.csv"));
    // 2 speeds x 12 + 13 speeds x 13 + (4 designs x 2 speeds) x 7 twice
    // (compare, delta) + 8 x 11 (the front corner, with its means from
    // static) + 4 x 7 (the ride check) + 2 x 3 + 13 x 3 cells.
    assert_eq!(n, 24 + 169 + 56 + 56 + 88 + 28 + 6 + 39);
    // The last convergence row.
    let (h, rows) = csv(&r.join("optimize/paper-original/convergence.csv"));
    let last = rows.last().unwrap();
    for (col, text) in &table_cells(&html, "convergence-last")[0] {
        assert_cell(text, &last[h.iter().position(|x| x == col).unwrap()], col);
    }
    // The sensitivity table's cells, in (variable, response) order of the
    // file, without the responses zero by construction (every derivative
    // exactly 0: the four static alignment values, which the page names as
    // left out), a `*` after a cell that is not differentiable.
    let (h, rows) = csv(&r.join("sensitivity/paper-original/sensitivity.csv"));
    let ei = h.iter().position(|x| x == "effect_pct").unwrap();
    let di = h.iter().position(|x| x == "derivative_per_mm").unwrap();
    let ki = h.iter().position(|x| x == "differentiable").unwrap();
    let moving: Vec<String> = rows
        .iter()
        .filter(|r| r[di] != "0")
        .map(|r| r[1].clone())
        .collect();
    let rows: Vec<Vec<String>> = rows
        .into_iter()
        .filter(|r| moving.contains(&r[1]))
        .collect();
    assert_eq!(rows.len(), 10 * 4, "10 variables x the 4 ranges");
    // One definition of the effect, the CLI's and the PNG's (not "% per
    // 1 % of range").
    assert!(html.contains(ridesim::report::sensitivity::EFFECT_DEFINITION));
    assert!(!html.contains("1 % of the variable's range"));
    assert!(html.contains(
        "Left out: toe_static_deg, camber_static_deg, kpi_static_deg, caster_static_deg, zero by construction"
    ));
    let cells: Vec<String> = table_cells(&html, "sensitivity-table")
        .into_iter()
        .flatten()
        .map(|c| c.1)
        .collect();
    assert_eq!(cells.len(), rows.len());
    let mut sorted: Vec<&Vec<String>> = rows.iter().collect();
    let var_order: Vec<&str> = {
        let mut v: Vec<&str> = Vec::new();
        rows.iter().for_each(|r| {
            if !v.contains(&r[0].as_str()) {
                v.push(&r[0])
            }
        });
        v
    };
    let resp_order: Vec<&str> = {
        let mut v: Vec<&str> = Vec::new();
        rows.iter().for_each(|r| {
            if !v.contains(&r[1].as_str()) {
                v.push(&r[1])
            }
        });
        v
    };
    sorted.sort_by_key(|r| {
        (
            var_order.iter().position(|v| *v == r[0]),
            resp_order.iter().position(|v| *v == r[1]),
        )
    });
    for (cell, row) in cells.iter().zip(sorted) {
        let expected = if row[ei].is_empty() { "n/a" } else { &row[ei] };
        let cell = match cell.strip_suffix('*') {
            Some(c) => {
                assert_eq!(row[ki], "false", "a * only where not differentiable");
                c
            }
            None => {
                assert_eq!(row[ki], "true", "not differentiable without a *: {cell}");
                cell.as_str()
            }
        };
        assert_cell(cell, expected, "effect_pct");
    }
}

/// The numbers and counts the shipped files and the page quote about the
/// study, read from this run of it.
#[test]
fn the_study_is_what_its_files_and_page_say() {
    let html = page();
    let r = &study().1;
    // The page's comfort wording names the axis the label is for (there is
    // no seat point: pitch is not in it).
    assert!(html.contains(ridesim::report::ride::text::COMFORT_AXIS));
    // The two "toe change in ride" numbers are named for what they are:
    // section 7's rms about the static position (holding the mean the
    // digressive damper jacks in), the ride check's prediction about the
    // design position, its run with the [ride] scenario's linear damper.
    for words in [
        "Travel and alignment changes are about the static position, and each rms holds the change's mean",
        "with the digressive damper (rebound 3x bump)",
        "predicted (the linear half car, rms about the design position)",
        "a linear damper, no stops, so no jacking",
        "the rms toe and camber change about the design position over a zero-mean Gaussian travel",
    ] {
        assert!(html.contains(words), "{words}");
    }
    assert!(!html.contains("(issue 10)") && !html.contains("nonlinear runs of 1200 s"));
    // paper-coil-nonlinear.toml's header counts the designs the study runs
    // it for (ride-designs/compare.csv, two speeds each), and quotes the
    // original design's front travel at 40 and 80 km/h from its run, and
    // the linear paper-coil.toml's (= paper.toml's, which it reproduces).
    let toml = std::fs::read_to_string(project_dir().join("scenarios/paper-coil-nonlinear.toml"))
        .unwrap()
        .lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect::<Vec<_>>()
        .join(" ");
    let (h, rows) = csv(&r.join("ride-designs/compare.csv"));
    let di = h.iter().position(|x| x == "design").unwrap();
    let mut designs: Vec<&str> = rows.iter().map(|r| r[di].as_str()).collect();
    designs.dedup();
    let words = ["no", "one", "two", "three", "four", "five", "six"];
    let said = format!("each of its {} designs", words[designs.len()]);
    assert!(toml.contains(&said), "{said}: {designs:?}");
    let travel_mm = |file: &str| -> Vec<String> {
        let (h, rows) = csv(&r.join(file));
        let i = h.iter().position(|x| x == "rms_travel_front_m").unwrap();
        rows.iter()
            .map(|r| format!("{:.2}", 1e3 * r[i].parse::<f64>().unwrap()))
            .collect()
    };
    let nonlinear = travel_mm("ride-designs/paper-original/summary.csv");
    let linear = travel_mm("paper/summary.csv");
    let quoted = format!(
        "Measured front travel: {} mm rms at 40 km/h, {} mm at 80 km/h, against {} and {} mm of the linear paper-coil.toml",
        nonlinear[0], nonlinear[1], linear[0], linear[1]
    );
    assert!(toml.contains(&quoted), "{quoted}");
}

#[test]
fn ranges_and_headline_equal_bump_csv() {
    let html = page();
    let r = &study().1;
    let (h, rows) = csv(&r.join("kinematics/paper-original/bump.csv"));
    let i = h.iter().position(|x| x == "camber_deg").unwrap();
    let v: Vec<f64> = rows.iter().map(|r| r[i].parse().unwrap()).collect();
    let range =
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min);
    // README's measured camber range of paper-original: 0.907 deg.
    assert!((range - 0.907).abs() < 5e-4, "{range}");
    assert!(
        html.contains("<td>0.9066</td>"),
        "camber range 0.9066 shown"
    );
    // The paper's headline numbers, as reported.
    for t in [
        "<td>1.152</td>",
        "<td>1.050</td>",
        "<td>1.036</td>",
        "<td>0.9440</td>",
    ] {
        assert!(html.contains(t), "{t}");
    }
    assert!(html.contains("not reproduced"));
}

/// Section 4 sets the GA against NSGA-II (the study runs both on the same
/// problem, seed and budget): both best-so-far curves, NSGA-II's front
/// with the GA's design marked, and the front's table equal to its
/// pareto.csv cell by cell.
#[test]
fn ga_against_nsga2_is_drawn_and_its_front_tabulated() {
    let html = page();
    let r = &study().1;
    let section = &html[html.find("<section id=\"optimization\">").unwrap()..];
    let section = &section[..section.find("</section>").unwrap()];
    for text in [
        "GA, best so far",
        "NSGA-II, best so far",
        "NSGA-II front (",
        "GA design: toe ",
    ] {
        assert!(section.contains(text), "{text}");
    }
    let front = r.join("optimize-nsga2/paper-original/pareto.csv");
    let (h, rows) = csv(&front);
    let n = check_table(&html, "pareto", &front);
    assert_eq!(n, rows.len() * h.len(), "every cell of the front");
}

/// Sections 7 and 8 draw what their data hold: the road's PSD against all
/// eight ISO 8608 class lines with the fitted class of the paper run's
/// road (class C, as summary.csv's iso8608_class_front says), and the
/// alignment change in ride of the four designs (one legend entry each,
/// in both the toe and the camber chart).
#[test]
fn road_psd_and_alignment_in_ride_are_drawn() {
    let html = plain_text(&page());
    let road = &html[html.find("<section id=\"road\">").unwrap()..];
    let road = &road[..road.find("</section>").unwrap()];
    // The class lines are named by their letters, on the lines.
    assert!(road.contains("ISO 8608 classes A (k = 0) to H (k = 7): G_d(n0) = 16e-6 m^3 x 4^k"));
    for class in ["A", "B", "C", "D", "E", "F", "G", "H"] {
        assert!(
            road.contains(&format!(">{class}</text>")),
            "class {class} line"
        );
    }
    assert!(
        road.contains("Displacement PSD, front (ISO 8608 class C)"),
        "fitted class C"
    );
    let designs = &html[html.find("<section id=\"designs-ride\">").unwrap()..];
    let designs = &designs[..designs.find("</section>").unwrap()];
    for name in [
        "paper-original",
        "paper-optimized",
        "paper-original-ga",
        "paper-original-ga-ride",
    ] {
        assert!(designs.contains(name), "{name}");
    }
    assert!(designs.contains("toe change in ride") && designs.contains("camber change in ride"));
}

#[test]
fn page_refers_to_nothing_outside_itself() {
    let html = page().to_lowercase();
    for bad in [
        "href=", "src=", "<script", "<link", "@import", "<img", "<iframe",
    ] {
        assert!(!html.contains(bad), "page contains {bad}");
    }
    // Its SVGs are inline. The one `url(` is the charts' font, embedded as
    // a data URL: the bytes of the font the charts are measured with.
    assert!(html.matches("<svg").count() >= 12);
    assert_eq!(html.matches("url(").count(), 1);
    assert_eq!(html.matches("@font-face").count(), 1);
    let html = page();
    let start = html.find("url(data:font/ttf;base64,").unwrap() + 25;
    let len = html[start..].find(')').unwrap();
    use base64::Engine as _;
    let font = base64::engine::general_purpose::STANDARD
        .decode(&html[start..start + len])
        .unwrap();
    assert!(
        font == ridesim::report::chart::glyphs::FONT_TTF,
        "the embedded font"
    );
    assert!(html.contains("svg text{font-family:\"ridesim-chart\""));
    // The header: version, command, seed, date.
    let html = page();
    assert!(html.contains(&format!("ridesim {}", env!("CARGO_PKG_VERSION"))));
    assert!(html.contains("seed 1"));
    assert!(html.contains(" study "));
}

#[test]
fn time_histories_are_decimated() {
    // 4 time histories of 24001 rows (120 s at 5 ms) drawn whole would be
    // 4 x 24000 segments of about 90 bytes each (some 8.6 MB); decimated
    // to 2000 points each, the whole page stays under 3 MB.
    let len = page().len();
    assert!(len < 3_000_000, "{len} bytes");
}

/// `from` copied to `to`, recursively.
fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// A part of the study's results (its paper/ folder, made by the study)
/// is still the study's page, with a note for each part that is not
/// there. (The same folder made by `ridesim run` is a run's folder, and
/// gets a run's page: tests/report_folders.rs.)
#[test]
fn a_partial_results_folder_says_what_is_missing() {
    let dir = tempfile::tempdir().unwrap();
    let results = dir.path().join("results");
    copy_dir(&study().1.join("paper"), &results.join("paper"));
    let html = report_page(&results, None, &dir.path().join("page.html"));
    check_table(&html, "ride-summary", &results.join("paper/summary.csv"));
    // No optimization folder, so no record of the study's seed: none is
    // given (not the one of the scenarios folder's optimize-paper.toml).
    assert!(
        !html.contains("&middot; seed"),
        "a seed the folder cannot source"
    );
    for what in [
        "kinematics/&lt;design&gt;/bump.csv",
        "sensitivity/&lt;design&gt;/sensitivity.csv",
        "optimize/&lt;design&gt;/convergence.csv",
        "speed-sweep/summary.csv",
        "ride-designs/compare.csv",
        "full-car-designs/compare.csv",
    ] {
        assert!(
            html.contains(&format!("Missing: <code>{what}</code>")),
            "{what}"
        );
    }
    // Nothing written for a folder that does not exist.
    let st = ridesim_process()
        .args(["report", "/nonexistent-results", "--out"])
        .arg(dir.path().join("x.html"))
        .output()
        .unwrap();
    assert!(!st.status.success());
    assert!(String::from_utf8_lossy(&st.stderr).contains("/nonexistent-results"));
    assert!(!dir.path().join("x.html").exists());
}

/// `ridesim report RESULTS [--scenarios SCENARIOS] --out OUT`: the page,
/// once the command has succeeded.
fn report_page(results: &Path, scenarios: Option<&Path>, out: &Path) -> String {
    let mut command = ridesim_process();
    command.arg("report").arg(results);
    if let Some(scenarios) = scenarios {
        command.arg("--scenarios").arg(scenarios);
    }
    let st = command.arg("--out").arg(out).output().unwrap();
    assert_success(&st);
    std::fs::read_to_string(out).unwrap()
}

/// The header's seed is the study's own: the optimize-paper.toml that its
/// optimization folder's provenance.toml records, read again only while
/// it has the recorded bytes; not the file of the scenarios folder the
/// report is given, and none once the recorded file changed.
#[test]
fn the_seed_is_the_one_the_study_recorded() {
    let recorded =
        "seed 1 (scenarios/optimize-paper.toml, as optimize/paper-original/provenance.toml records it)";
    assert!(page().contains(recorded), "{recorded}");
    // The study's two optimization folders, and a scenarios folder whose
    // optimize-paper.toml has seed 5.
    let dir = tempfile::tempdir().unwrap();
    let results = dir.path().join("results");
    for part in ["optimize", "optimize-nsga2"] {
        copy_dir(&study().1.join(part), &results.join(part));
    }
    let other = dir.path().join("other");
    copy_dir(
        &project_dir().join("scenarios/designs"),
        &other.join("designs"),
    );
    let config =
        std::fs::read_to_string(project_dir().join("scenarios/optimize-paper.toml")).unwrap();
    let seed5 = config.replacen("\nseed = 1 ", "\nseed = 5 ", 1);
    assert_ne!(seed5, config);
    std::fs::write(other.join("optimize-paper.toml"), seed5).unwrap();
    let html = report_page(&results, Some(&other), &results.with_extension("html"));
    assert!(html.contains(recorded), "{recorded}");
    assert!(!html.contains("seed 5"));
    // The recorded file no longer has the recorded bytes (its SHA-256 in
    // both records is another's): no seed at all.
    let sha = ridesim::io::sha256_hex(config.as_bytes());
    for part in ["optimize", "optimize-nsga2"] {
        let p = results.join(part).join("paper-original/provenance.toml");
        let text = std::fs::read_to_string(&p).unwrap();
        assert!(text.contains(&sha), "{}: no {sha}", p.display());
        std::fs::write(&p, text.replace(&sha, &"0".repeat(64))).unwrap();
    }
    let html = report_page(&results, Some(&other), &results.with_extension("html"));
    assert!(
        !html.contains("&middot; seed"),
        "a seed the folder cannot source"
    );
}

#[test]
fn chromium_renders_and_prints_the_page() {
    let Some(chromium) = chromium() else {
        return;
    };
    let page = study().1.join("report.html");
    let dir = tempfile::tempdir().unwrap();
    let shot = dir.path().join("shot.png");
    let pdf = dir.path().join("page.pdf");
    let window = (1280, 4000);
    for target in [
        format!("--screenshot={}", shot.display()),
        format!("--print-to-pdf={}", pdf.display()),
    ] {
        chromium_renders(chromium, &page, window, &target);
    }
    // Not blank: a good share of the pixels are not white.
    assert_inked(&shot, window);
    let bytes = std::fs::read(&pdf).unwrap();
    assert!(bytes.starts_with(b"%PDF"));
    // One page per section at least (print breaks before each).
    let pages = bytes.windows(10).filter(|w| w == b"/Type /Pag").count();
    assert!(
        pages >= 9 || bytes.len() > 200_000,
        "{pages} pages, {} bytes",
        bytes.len()
    );
}

/// The page as a review document: hardpoints to 0.01 mm (design files
/// give hundredths: 4 significant digits printed 146.55 as 146.6), speed
/// headings in km/h, the 96-row front folded away under its chart, the
/// body acceleration over the PNG's 10 s window, and one unit per chart
/// axis in the comfort section.
#[test]
fn the_page_reads_as_a_review_document() {
    let html = plain_text(&page());
    let start = html.find("<table id=\"hardpoints\">").unwrap();
    let body = &html[start..start + html[start..].find("</table>").unwrap()];
    let body = &body[body.find("<tbody>").unwrap()..];
    // Each row's cells after the point and axis columns.
    let rows: Vec<Vec<(String, String)>> = body
        .split("<tr>")
        .skip(1)
        .map(|row| {
            row.split("<td>")
                .skip(1)
                .map(|td| (String::new(), td[..td.find("</td>").unwrap()].to_string()))
                .collect()
        })
        .collect();
    assert!(rows.len() > 30);
    let two_decimals = |c: &str| {
        let c = c.trim_start_matches("<b>").trim_end_matches("</b>");
        c.is_empty()
            || c == "-"
            || c.rsplit_once('.').is_some_and(|(i, d)| {
                d.len() == 2 && i.trim_start_matches('-').parse::<u32>().is_ok()
            })
    };
    for row in &rows {
        for (_, cell) in row.iter().skip(2) {
            assert!(two_decimals(cell), "hardpoint cell {cell:?}");
        }
    }
    let ride = &html[html.find("<section id=\"ride\">").unwrap()..];
    let ride = &ride[..ride.find("</section>").unwrap()];
    assert!(ride.contains("<h3>40 km/h</h3>") && ride.contains("<h3>80 km/h</h3>"));
    assert!(
        !ride.contains("kmh</h3>") && !ride.contains(", 40kmh"),
        "a folder name as a heading"
    );
    assert!(ride.contains("Body acceleration, 40 km/h, first 10 s of 120 s"));
    let opt = &html[html.find("<section id=\"optimization\">").unwrap()..];
    let details = opt.find("<details id=\"pareto-details\">").unwrap();
    let table = opt.find("<table id=\"pareto\">").unwrap();
    let closed = opt.find("</details>").unwrap();
    assert!(
        details < table && table < closed,
        "the front's table folded"
    );
    assert!(opt[..details].contains("NSGA-II's Pareto front and the GA's design"));
    let speed = &html[html.find("<section id=\"speed\">").unwrap()..];
    let speed = &speed[..speed.find("</section>").unwrap()];
    assert!(speed.contains(">rms travel (mm)<"));
    assert!(speed.contains(">rms dynamic tyre load / static (%)<"));
    assert!(!speed.contains("rms travel (mm); rms tyre load"));
}

/// The full-car section (issue 18): the seat table is full-car-designs/
/// compare.csv cell by cell; the wheels table's full-car cells are that
/// file's and its `half_car_` cells ride-designs/compare.csv's of the same
/// design and speed; the CSV obeys a_v's definition (CONVENTIONS §9) and
/// the two-track road rolls the body (the half car has no roll column: it
/// cannot roll); the paragraph quotes the CSV's numbers.
#[test]
fn the_full_car_section_is_its_csv_files() {
    use ridesim::report::html::fmt_num;
    let html = page();
    let r = &study().1;
    let car_file = r.join("full-car-designs/compare.csv");
    // 4 designs x 2 speeds, every cell shown.
    assert_eq!(check_table(&html, "full-car-seat", &car_file), 8 * 12);
    let (ch, crows) = csv(&car_file);
    let (hh, hrows) = csv(&r.join("ride-designs/compare.csv"));
    let col = |h: &[String], c: &str| h.iter().position(|x| x == c).unwrap();
    let find = |h: &[String], rows: &[Vec<String>], design: &str, speed: &str| {
        let (d, v) = (col(h, "design"), col(h, "speed_kmh"));
        rows.iter()
            .find(|r| r[d] == design && r[v].parse::<f64>() == speed.parse::<f64>())
            .cloned()
            .unwrap()
    };
    let shown = table_cells(&html, "full-car-wheels");
    assert_eq!(shown.len(), crows.len());
    for (srow, crow) in shown.iter().zip(&crows) {
        let (design, speed) = (&crow[col(&ch, "design")], &crow[col(&ch, "speed_kmh")]);
        assert_eq!(srow.len(), 11);
        for (c, text) in srow {
            let (h, row) = match c.strip_prefix("half_car_") {
                Some(hc) => (hc, find(&hh, &hrows, design, speed)[col(&hh, hc)].clone()),
                None => (c.as_str(), crow[col(&ch, c)].clone()),
            };
            assert!(!text.is_empty(), "{c}: empty");
            assert_cell(text, &row, &format!("full-car-wheels {h}"));
        }
    }
    let num = |row: &[String], c: &str| row[col(&ch, c)].parse::<f64>().unwrap();
    assert!(hh.iter().all(|h| !h.contains("roll")), "{hh:?}");
    for row in &crows {
        // a_v = sqrt(a_wx² + a_wy² + a_wz² + (0.63 a_wrx)² + (0.40 a_wry)²),
        // to the CSV's rounding.
        let av = (num(row, "wd_rms_seat_x_m_s2").powi(2)
            + num(row, "wd_rms_seat_y_m_s2").powi(2)
            + num(row, "wk_rms_seat_z_m_s2").powi(2)
            + (0.63 * num(row, "we_rms_roll_rad_s2")).powi(2)
            + (0.40 * num(row, "we_rms_pitch_rad_s2")).powi(2))
        .sqrt();
        let total = num(row, "comfort_total_m_s2");
        assert!((av - total).abs() <= 1e-9 * total, "{av} against {total}");
        // The isotropic two-track road rolls the body and moves the two
        // front wheels differently.
        assert!(num(row, "rms_roll_deg") > 1e-3, "{row:?}");
        assert!(num(row, "rms_roll_accel_rad_s2") > 1e-3, "{row:?}");
        assert!(num(row, "we_rms_roll_rad_s2") > 0.0);
        let (l, rt) = (
            num(row, "rms_toe_change_front_left_deg"),
            num(row, "rms_toe_change_front_right_deg"),
        );
        assert!(l > 0.0 && rt > 0.0 && l != rt, "{l} {rt}");
    }
    // The paragraph's roll at 40 km/h: the CSV's range over the designs.
    let roll40: Vec<f64> = crows
        .iter()
        .filter(|r| r[col(&ch, "speed_kmh")].parse::<f64>() == Ok(40.0))
        .map(|r| num(r, "rms_roll_deg"))
        .collect();
    assert_eq!(roll40.len(), 4);
    let lo = roll40.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = roll40.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let said = if fmt_num(lo) == fmt_num(hi) {
        fmt_num(lo)
    } else {
        format!("{}&ndash;{}", fmt_num(lo), fmt_num(hi))
    };
    let section = &html[html.find("<section id=\"full-car\">").unwrap()..];
    assert!(
        section.contains(&format!("{said} deg rms")),
        "{said} not in the paragraph"
    );
    assert!(section.contains("What the roll adds."));
}

/// One of the study's folders is reported as what it holds (issue 16,
/// item 3), not as the study with its "Missing" boxes: a design's
/// kinematics folder (`study: kinematics`), the designs' ride comparison
/// (recorded as the study's `run` step), one kind of folder of several
/// designs (`kinematics/`). The study's root is the study's page.
#[test]
fn a_folder_of_the_study_is_reported_as_what_it_holds() {
    let r = &study().1;
    let record = std::fs::read_to_string(r.join("ride-designs/provenance.toml")).unwrap();
    assert!(record.contains("produced_by = \"study: run\""), "{record}");
    let cases = [
        ("kinematics/paper-original", "kinematics of paper-original"),
        ("ride-designs", "a ride comparison of 4 designs"),
        ("kinematics", "4 output folders"),
        ("optimize-nsga2/paper-original", "an optimization (NSGA-II)"),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (i, (part, what)) in cases.iter().enumerate() {
        let html = report_page(&r.join(part), None, &dir.path().join(format!("{i}.html")));
        assert!(html.contains(what), "{part}: {what}");
        assert!(!html.contains("ridesim study report"), "{part}");
        assert!(!html.contains("Missing:"), "{part}");
    }
    assert!(page().contains("<title>ridesim study report</title>"));
}
