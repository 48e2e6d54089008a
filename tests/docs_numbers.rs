//! The numbers the docs and the shipped scenario files quote, read from
//! the files and checked against what the code computes or a run gives
//! (issue 16 item 14): a doc that predates a change fails here, not in a
//! user's hands. The study's own numbers (paper.toml's table in
//! docs/ride.md, paper-coil-nonlinear.toml's header) are checked in
//! tests/report_html.rs, against the study run it shares.

use std::path::Path;

use ridesim::config::design::load_design;
use ridesim::config::scenario::load_scenario;
use ridesim::optimize::config::StudyConfig;
use ridesim::optimize::settings::Method;
use ridesim::optimize::suspension::optimize_design;
use ridesim::optimize::{hypervolume_2d, summary_objective};
use ridesim::progress::NoProgress;
use ridesim::road::cobblestone::{
    CROWN_M, JOINT_DEPTH_M, JOINT_M, LEVEL_M, STONE_LENGTH_M, STONE_WIDTH_M,
};

fn project(file: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(file)
}

fn read(file: &str) -> String {
    std::fs::read_to_string(project(file)).unwrap()
}

/// The leading `#` comment block of a TOML file as one line of words.
fn header(file: &str) -> String {
    read(file)
        .lines()
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect::<Vec<_>>()
        .join(" ")
}

/// Every number in Hz within 40 characters after each "fastest mode" in
/// `text` (line breaks as spaces).
fn fastest_mode_hz_quoted(text: &str) -> Vec<String> {
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    text.match_indices("fastest mode")
        .filter_map(|(i, _)| {
            let after = &text[i..(i + 60).min(text.len())];
            let hz = after.find(" Hz")?;
            let number = after[..hz].rsplit([' ', '(']).next()?;
            (hz < 55).then(|| number.to_string())
        })
        .collect()
}

#[test]
fn the_fastest_mode_the_docs_quote_is_the_step_rules() {
    // The step rule's fastest mode is the largest |eigenvalue| of the
    // linear model over 2 pi: for the paper half car 10.91 Hz, the damped,
    // body-coupled wheel hop (the uncoupled sqrt((k_s + k_t) / m_u) / 2 pi
    // = 11.13 Hz is not what the rule uses). The message states it; every
    // "fastest mode (... Hz)" the docs quote must be the same number.
    let s = load_scenario(&project("scenarios/paper.toml")).unwrap();
    let e = ridesim::simulate::check_step_s(&s.vehicle, 0.02)
        .unwrap_err()
        .to_string();
    let from_message = fastest_mode_hz_quoted(&e);
    assert_eq!(from_message, ["10.91"], "{e}");
    let mut quoted = 0;
    for file in ["docs/ride.md", "README.md"] {
        for hz in fastest_mode_hz_quoted(&read(file)) {
            assert_eq!(hz, from_message[0], "{file} quotes {hz} Hz");
            quoted += 1;
        }
    }
    assert!(
        quoted >= 3,
        "the docs quote the fastest mode {quoted} times"
    );
}

#[test]
fn the_cobblestone_scenario_describes_the_road_its_file_holds() {
    // The header of scenarios/cobblestone.toml names the setts' size, the
    // joints and the levels: those of the generator that wrote the shipped
    // file (byte for byte, tests/road_cli.rs), and docs/roads.md's.
    let mm = |m: f64| format!("{}", (m * 1e3).round());
    let words = header("scenarios/cobblestone.toml");
    let roads = read("docs/roads.md")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ");
    for (what, text) in [
        (
            "size",
            format!("setts {} mm x {} mm", mm(STONE_LENGTH_M), mm(STONE_WIDTH_M)),
        ),
        (
            "joints",
            format!("{} mm joints {} mm deep", mm(JOINT_M), mm(JOINT_DEPTH_M)),
        ),
        ("crown", format!("domed {} mm", mm(CROWN_M))),
        ("levels", format!("within +-{} mm", mm(LEVEL_M))),
    ] {
        assert!(words.contains(&text), "cobblestone.toml's {what}: {text}");
    }
    for text in [
        format!(
            "setts {} mm long and {} mm wide",
            mm(STONE_LENGTH_M),
            mm(STONE_WIDTH_M)
        ),
        format!("{} mm joints {} mm deep", mm(JOINT_M), mm(JOINT_DEPTH_M)),
        format!("within +-{} mm", mm(LEVEL_M)),
    ] {
        assert!(roads.contains(&text), "docs/roads.md: {text}");
    }
}

/// A row of docs/optimize.md's seed table: (best summary objective GA,
/// NSGA-II; hypervolume GA, NSGA-II), as written (bold removed).
fn seed_row(doc: &str, seed: u64) -> [String; 4] {
    let line = doc
        .lines()
        .find(|l| l.starts_with(&format!("| {seed} | ")))
        .unwrap_or_else(|| panic!("docs/optimize.md: no row for seed {seed}"));
    let cells: Vec<String> = line
        .split('|')
        .map(|c| c.trim().trim_matches('*').to_string())
        .filter(|c| !c.is_empty())
        .collect();
    [
        cells[1].clone(),
        cells[2].clone(),
        cells[3].clone(),
        cells[4].clone(),
    ]
}

/// A row of docs/optimize.md's "Measured" table: the ranges (toe, camber)
/// of the design named in its first cell.
fn measured_row(doc: &str, design: &str) -> [String; 2] {
    let line = doc
        .lines()
        .find(|l| l.starts_with(&format!("| {design} |")))
        .unwrap_or_else(|| panic!("docs/optimize.md: no row for {design}"));
    let cells: Vec<&str> = line.split('|').map(str::trim).collect();
    [cells[2].to_string(), cells[3].to_string()]
}

/// One paper-scale run (the `optimize` defaults but the method and seed):
/// (best summary objective of all designs evaluated, hypervolume of the
/// archive within (1, 1), the written design's toe and camber ranges).
fn paper_run(method: Method, seed: u64) -> (f64, f64, [f64; 2]) {
    let design = load_design(project("scenarios/designs/paper-original.toml")).unwrap();
    let mut config = StudyConfig::paper();
    config.reference_designs = vec![project("scenarios/designs/paper-optimized.toml")];
    config.settings.method = method;
    config.settings.seed = seed;
    let o = optimize_design(&design, &config, &NoProgress).unwrap();
    let best = o
        .run
        .best
        .as_ref()
        .and_then(|b| b.evaluation.objectives())
        .map(|f| summary_objective(&o.run.importance, f))
        .unwrap();
    let points: Vec<[f64; 2]> = o
        .run
        .archive
        .iter()
        .filter_map(|i| i.evaluation.objectives())
        .map(|f| [f[0], f[1]])
        .collect();
    let hv = hypervolume_2d(&points, [1.0, 1.0]);
    (best, hv, [o.raw_objectives[0], o.raw_objectives[1]])
}

#[test]
fn the_optimize_docs_quote_the_constrained_runs() {
    // docs/optimize.md's seed table and "Measured" table, seed 1 (the
    // `optimize` defaults, constraints on): the best summary objective and
    // the archive's hypervolume of the GA and NSGA-II, and the toe and
    // camber ranges of the design each writes (the GA's best, NSGA-II's
    // default pick), to the digits the tables print. The run is
    // reproducible (one seeded generator, any number of threads), so the
    // numbers are exact. RIDESIM_DOCS_SEEDS=5 checks seeds 1-5 (about ten
    // paper-scale runs).
    let doc = read("docs/optimize.md");
    let seeds: u64 = std::env::var("RIDESIM_DOCS_SEEDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    for seed in 1..=seeds {
        let (ga_best, ga_hv, ga_ranges) = paper_run(Method::Ga, seed);
        let (ns_best, ns_hv, ns_ranges) = paper_run(Method::Nsga2, seed);
        let got = [
            format!("{ga_best:.5}"),
            format!("{ns_best:.5}"),
            format!("{ga_hv:.4}"),
            format!("{ns_hv:.4}"),
        ];
        assert_eq!(seed_row(&doc, seed), got, "seed {seed}");
        if seed == 1 {
            let four = |r: [f64; 2]| [format!("{:.4}", r[0]), format!("{:.4}", r[1])];
            assert_eq!(
                measured_row(&doc, "GA, seed 1 (`optimize` defaults)"),
                four(ga_ranges)
            );
            assert_eq!(
                measured_row(&doc, "NSGA-II, seed 1, default pick"),
                four(ns_ranges)
            );
        }
    }
}
