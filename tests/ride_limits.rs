//! Scenarios whose run would not end, exhaust memory or fill the disk are
//! refused up front with the key to change; a run that fails part-way
//! leaves no folder behind.

mod common;

use common::{project_dir, ridesim, ridesim_process, temp_dir};

/// scenarios/paper.toml with `edits` (from, to) applied, run into a fresh
/// folder: returns (exit code, stderr, whether the output folder exists).
fn run_edited(edits: &[(&str, &str)]) -> (i32, String, bool) {
    let root = project_dir();
    let mut text = std::fs::read_to_string(root.join("scenarios/paper.toml")).unwrap();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replace(from, to);
    }
    let dir = temp_dir();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out/deep");
    let o = ridesim()
        .args(["run", "--quiet", "--out"])
        .arg(&out)
        .arg(&file)
        .timeout(std::time::Duration::from_secs(60))
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(!stderr.contains("panicked"), "{stderr}");
    (
        o.status.code().unwrap_or(-1),
        stderr,
        dir.path().join("out").exists(),
    )
}

#[test]
fn oversized_runs_are_refused_naming_the_key() {
    let cases: &[(&[(&str, &str)], &str)] = &[
        // 1e6 s at 5 ms rows: 2e8 rows (~40 GB) per speed.
        (
            &[("duration_s = 120.0", "duration_s = 1000000.0")],
            "output_step_s = 0.005: expected >= 0.05 s",
        ),
        // 1e-9 s steps: 1.2e11 steps per speed.
        (
            &[("step_s = 0.001\n", "step_s = 0.000000001\n")],
            "duration_s = 120: expected at most 1e9 steps",
        ),
        // A 1e-9 m road grid: 2.5e9 samples between the axles.
        (
            &[("# spacing_m = 0.01", "spacing_m = 1e-9")],
            "road.spacing_m = 0.000000001: expected >= 2.500e-7 m",
        ),
        // The paper's held noise at 1e-9 km/h: 9e11 held values behind the rear wheel.
        (
            &[
                ("kind = \"iso8608\"", "kind = \"band-limited-white-noise\""),
                ("class = \"C\"", "noise_power_m3 = 256e-6"),
                ("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [1e-9]"),
            ],
            "expected speeds of at least 9.000e-5 km/h on the band-limited road",
        ),
        // A 1e300 kg body (the eigenvalue solve would stall).
        (
            &[("sprung_mass_kg = 480.0", "sprung_mass_kg = 1e300")],
            "expected a positive finite number from 1e-6 to 1e12 (SI units)",
        ),
        (
            &[("speeds_kmh = [40.0, 80.0]", "speeds_kmh = [40.0, 2000.0]")],
            "expected speeds up to 1000 km/h (2000 is not)",
        ),
    ];
    for (edits, message) in cases {
        let (code, stderr, out_exists) = run_edited(edits);
        assert_eq!(code, 1, "{stderr}");
        assert!(
            stderr.contains(message),
            "expected `{message}` in: {stderr}"
        );
        assert!(!out_exists, "nothing written: {stderr}");
    }
}

#[test]
fn a_run_that_fails_part_way_leaves_no_folder() {
    // G_d(n0) = 1e300 m^3 passes the road's checks but overflows the
    // simulation: the error comes after the speed folders were made.
    let (code, stderr, out_exists) = run_edited(&[("class = \"C\"", "gd_n0_m3 = 1e300")]);
    assert_eq!(code, 1, "{stderr}");
    assert!(stderr.contains("non-finite"), "{stderr}");
    assert!(!out_exists, "the created folders are removed: {stderr}");
}

#[cfg(unix)]
#[test]
fn an_interrupted_run_removes_its_temporary_files_and_folders() {
    // A 1-hour run, stopped by SIGTERM (as Ctrl-C's SIGINT) once it is
    // writing: exit code 130, "interrupted", and nothing left behind.
    let root = project_dir();
    let text = std::fs::read_to_string(root.join("scenarios/paper.toml"))
        .unwrap()
        .replace("duration_s = 120.0", "duration_s = 3600.0");
    let dir = temp_dir();
    let file = dir.path().join("s.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let child = ridesim_process()
        .args(["run", "--quiet", "--out"])
        .arg(&out)
        .arg(&file)
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Wait until the speed folders (with their temporary files) exist in
    // the run's staging folder beside `out`.
    let staged_speed = || {
        std::fs::read_dir(dir.path())
            .unwrap()
            .map(|e| e.unwrap().path())
            .any(|p| {
                p.file_name().is_some_and(|n| {
                    // `.ridesim-stage-<pid>~<host>~out-XXXXXX`
                    let n = n.to_string_lossy();
                    n.starts_with(".ridesim-stage-") && n.contains("~out-")
                }) && p.join("80kmh").exists()
            })
    };
    let started = std::time::Instant::now();
    while !staged_speed() && started.elapsed().as_secs() < 20 {
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    assert!(staged_speed(), "the run started writing");
    std::thread::sleep(std::time::Duration::from_millis(200));
    // SAFETY: sending a signal to our own child process.
    unsafe {
        libc::kill(child.id() as libc::pid_t, libc::SIGTERM);
    }
    let o = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted"), "{stderr}");
    assert!(!out.exists(), "no folder or temporary file left: {stderr}");
    let left: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(
        left,
        vec![std::ffi::OsString::from("s.toml")],
        "no staging folder left"
    );
}
