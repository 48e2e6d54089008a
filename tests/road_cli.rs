//! Roads from files in ride runs and the `ridesim road` command
//! (CONVENTIONS §8, docs/roads.md): a scenario over an OpenCRG file written
//! here, the shipped cobblestone road, and the command's outputs and errors.

use std::path::{Path, PathBuf};
use std::process::Command;

use ridesim::config::crg::{crg_bytes, write_crg, CrgFormat};
use ridesim::config::scenario::load_scenario;
use ridesim::road::cobblestone::shipped_cobblestone;
use ridesim::road::surface::{RoadSurface, UAxis};
use ridesim::road::RoadSpec;
use ridesim::simulate::speed_m_s;

fn ridesim() -> Command {
    Command::new(env!("CARGO_BIN_EXE_ridesim"))
}

fn repo(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// z(u) of the test road: a smooth non-zero function, so the rear and front
/// start on different, non-zero heights.
fn z_of(u: f64) -> f64 {
    0.02 + 0.01 * (u / 3.0).sin() + 0.004 * (u / 0.7).cos()
}

/// A CRG from u = 5 to 5 + length_m every 1 cm, v = -1..1, z = z_of(u)
/// (the same across v), written in binary double.
fn write_test_crg(dir: &Path, length_m: f64) -> PathBuf {
    let du = 0.01;
    let nu = (length_m / du).round() as usize + 1;
    let v = vec![-1.0, 0.0, 1.0];
    let mut z = Vec::new();
    for i in 0..nu {
        let u = 5.0 + i as f64 * du;
        z.extend([z_of(u); 3]);
    }
    let s = RoadSurface::new(
        UAxis::Uniform {
            start_m: 5.0,
            increment_m: du,
            count: nu,
        },
        v,
        z,
    )
    .unwrap();
    let path = dir.join("test.crg");
    write_crg(&path, &s, CrgFormat::Kdbi, "test road").unwrap();
    path
}

/// A half-car scenario over `road.crg` in `dir` at `speed` for `duration`.
fn scenario(dir: &Path, speed_kmh: f64, duration_s: f64, extra_road: &str) -> PathBuf {
    let text = format!(
        r#"name = "crg"
model = "half-car"
speeds_kmh = [{speed_kmh}]
duration_s = {duration_s}
step_s = 0.001
output_step_s = 0.001
seed = 1
[vehicle]
sprung_mass_kg = 480.0
cg_to_front_axle_m = 1.2
cg_to_rear_axle_m = 1.3
unsprung_mass_kg = 36.0
spring_rate_n_per_m = 16000.0
damping_n_s_per_m = 1400.0
tyre_rate_n_per_m = 160000.0
[road]
kind = "opencrg"
file = "test.crg"
{extra_road}
[frf]
segment_s = 1.0
max_frequency_hz = 30.0
"#
    );
    let path = dir.join("crg.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// The columns of a CSV as numbers by header name.
fn csv_columns(path: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let header = r.headers().unwrap().iter().map(str::to_string).collect();
    let rows = r
        .records()
        .map(|rec| rec.unwrap().iter().map(str::to_string).collect())
        .collect();
    (header, rows)
}

#[test]
fn a_crg_scenario_delays_the_rear_by_tau_and_starts_in_equilibrium() {
    let dir = tempfile::tempdir().unwrap();
    write_test_crg(dir.path(), 40.0);
    let file = scenario(dir.path(), 36.0, 2.0, "start_u_m = 7.0");
    let out = dir.path().join("out");
    let o = ridesim()
        .args(["run", "--quiet", "--out"])
        .arg(&out)
        .arg(&file)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = csv_columns(&out.join("36kmh/time_history.csv"));
    let col = |name: &str| {
        let i = header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("{name} in {header:?}"));
        rows.iter()
            .map(|r| r[i].parse::<f64>().unwrap())
            .collect::<Vec<f64>>()
    };
    let (t, qf, qr) = (col("t_s"), col("road_front_m"), col("road_rear_m"));
    // 36 km/h = 10 m/s: the rear at u0 = 7 m, the front at 7 + 2.5 m; tau = 0.25 s.
    let v = 10.0;
    let tau = 2.5 / v;
    // Every position the run reads lies on a node of the 1 cm grid (10 m/s
    // x 1 ms steps, u0 and a + b whole centimetres), where the bilinear
    // evaluation is the node's value: rounding only.
    let tol = 1e-9;
    for (k, &tk) in t.iter().enumerate() {
        // Front reads z(u0 + a + b + v t), the rear z(u0 + v t).
        assert!(
            (qf[k] - z_of(9.5 + v * tk)).abs() < tol,
            "front at t = {tk}"
        );
        assert!((qr[k] - z_of(7.0 + v * tk)).abs() < tol, "rear at t = {tk}");
        // The rear is the front delayed by tau (one sample = 1 ms = 1 cm).
        if tk >= tau {
            let j = k - (tau / 0.001).round() as usize;
            assert!((qr[k] - qf[j]).abs() < tol, "delay at t = {tk}");
        }
    }
    // Non-zero, different start heights, and static equilibrium there: no
    // body acceleration at t = 0 (the run starts at the steady state).
    assert!(qf[0] > 0.01 && qr[0] > 0.01 && (qf[0] - qr[0]).abs() > 1e-3);
    assert!(col("body_accel_m_s2")[0].abs() < 1e-9);
    let travel = col("travel_front_m")[0];
    let tyre = col("tyre_force_front_n")[0];
    assert!(travel.abs() < 1e-9 && tyre.abs() < 1e-6, "{travel} {tyre}");
}

#[test]
fn a_run_past_the_end_of_the_road_is_refused_with_the_lengths() {
    let dir = tempfile::tempdir().unwrap();
    write_test_crg(dir.path(), 20.0);
    // 36 km/h for 2 s from u0 = 6: 2.5 + 20 = 22.5 m needed, 19 m left.
    let file = scenario(dir.path(), 36.0, 2.0, "start_u_m = 6.0");
    let out = dir.path().join("out");
    let o = ridesim()
        .args(["run", "--quiet", "--out"])
        .arg(&out)
        .arg(&file)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("crg.toml"), "{err}");
    assert!(err.contains("road.file"), "{err}");
    assert!(err.contains("needs 22.5 m"), "{err}");
    assert!(err.contains("the road is 20 m long"), "{err}");
    assert!(!out.exists(), "nothing written");
    // Before the road's start: refused naming start_u_m.
    let file = scenario(dir.path(), 36.0, 1.0, "start_u_m = 4.0");
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(
        e.contains("road.start_u_m = 4") && e.contains("5 m to 25 m"),
        "{e}"
    );
}

#[test]
fn bad_road_files_in_a_scenario_are_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    let file = scenario(dir.path(), 36.0, 1.0, "");
    // Missing file.
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(
        e.contains("crg.toml: road.file = \"test.crg\"") && e.contains("cannot read"),
        "{e}"
    );
    // Corrupt file.
    std::fs::write(dir.path().join("test.crg"), b"garbage\n").unwrap();
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(
        e.contains("road.file = \"test.crg\"") && e.contains("test.crg:"),
        "{e}"
    );
    // Unsupported feature: a file reference.
    std::fs::write(
        dir.path().join("test.crg"),
        b"$ROAD_CRG_FILE\n*road.crg\n$\n",
    )
    .unwrap();
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(e.contains("ROAD_CRG_FILE"), "{e}");
    // A track off the road, NaN offset.
    write_test_crg(dir.path(), 20.0);
    let file = scenario(dir.path(), 36.0, 1.0, "lateral_offset_m = 2.0");
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(
        e.contains("road.lateral_offset_m = 2") && e.contains("-1 to 1 m"),
        "{e}"
    );
    let file = scenario(dir.path(), 36.0, 1.0, "lateral_offset_m = nan");
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(e.contains("road.lateral_offset_m = NaN"), "{e}");
    // Unknown key of the kind.
    let file = scenario(dir.path(), 36.0, 1.0, "class = \"C\"");
    let e = load_scenario(&file).unwrap_err().to_string();
    assert!(
        e.contains("unknown key `road.class`") && e.contains("lateral_offset_m"),
        "{e}"
    );
}

#[test]
fn the_shipped_cobblestone_road_is_what_its_generator_writes() {
    let expected = crg_bytes(
        &shipped_cobblestone(),
        CrgFormat::Krbi,
        ridesim::road::cobblestone::SHIPPED_COMMENT,
    );
    let path = repo("scenarios/roads/cobblestone.crg");
    if std::env::var_os("RIDESIM_WRITE_ROADS").is_some() {
        std::fs::write(&path, &expected).unwrap();
    }
    let shipped = std::fs::read(&path).unwrap();
    assert!(shipped.len() < 400_000, "{} bytes", shipped.len());
    assert!(
        shipped == expected,
        "scenarios/roads/cobblestone.crg differs from shipped_cobblestone(); regenerate it with RIDESIM_WRITE_ROADS=1 cargo test --test road_cli"
    );
}

#[test]
fn the_cobblestone_scenario_runs_at_30_and_50_kmh() {
    let dir = tempfile::tempdir().unwrap();
    let o = ridesim()
        .args(["run", "--quiet", "--out"])
        .arg(dir.path())
        .arg(repo("scenarios/cobblestone.toml"))
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = csv_columns(&dir.path().join("summary.csv"));
    assert_eq!(rows.len(), 2);
    let n = header.len();
    assert_eq!(header[n - 2], "iri_front_m_per_km");
    assert_eq!(header[n - 1], "iso8608_class_front");
    for r in &rows {
        let iri: f64 = r[n - 2].parse().unwrap();
        assert!(iri > 1.0, "a cobbled road is rough: IRI {iri}");
        assert!(!r[n - 1].is_empty());
    }
}

/// Writes a profile CSV of A sin(2 pi x / L) every 1 cm over 500 m.
fn sine_csv(dir: &Path, amplitude_mm: f64, wavelength_m: f64) -> PathBuf {
    let mut text = String::from("distance_m,elevation_mm\n");
    for k in 0..=50_000 {
        let x = k as f64 * 0.01;
        let z = amplitude_mm * (std::f64::consts::TAU * x / wavelength_m).sin();
        text.push_str(&format!("{x},{z}\n"));
    }
    let path = dir.join("sine.csv");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn a_profile_scenario_drives_the_csv_from_its_first_distance() {
    let dir = tempfile::tempdir().unwrap();
    let csv = sine_csv(dir.path(), 2.0, 2.0);
    assert!(csv.ends_with("sine.csv"));
    let file = scenario(dir.path(), 36.0, 1.0, "")
        .to_string_lossy()
        .into_owned();
    let text = std::fs::read_to_string(&file).unwrap().replace(
        "kind = \"opencrg\"\nfile = \"test.crg\"",
        "kind = \"profile\"\nfile = \"sine.csv\"",
    );
    std::fs::write(&file, text).unwrap();
    let setup = load_scenario(Path::new(&file)).unwrap();
    let RoadSpec::Measured(m) = &setup.road else {
        panic!("a measured road: {:?}", setup.road.kind());
    };
    assert_eq!((m.kind, m.start_u_m), ("profile", 0.0));
    assert_eq!(m.profile.length_m(), 500.0);
    // The run's grid 0 is the front axle at u0 + a + b = 2.5 m.
    let mut g = setup.road.axle_generator(10.0, 0.01, 1, 2.5).unwrap();
    g.start_at_index(0);
    let expected = 0.002 * (std::f64::consts::TAU * 2.5 / 2.0).sin();
    assert!((g.next_sample() - expected).abs() < 1e-12);
}

#[test]
fn road_command_on_a_sine_profile_gives_the_check_value_iri() {
    let dir = tempfile::tempdir().unwrap();
    let csv = sine_csv(dir.path(), 2.0, 2.0);
    let out = dir.path().join("out");
    let o = ridesim()
        .arg("road")
        .arg(&csv)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (header, rows) = csv_columns(&out.join("roughness.csv"));
    assert_eq!(
        header,
        [
            "track",
            "length_m",
            "rms_elevation_mm",
            "iri_m_per_km",
            "gd_n0_m3",
            "iso8608_class",
            "fit_band_low_cycle_per_m",
            "fit_band_high_cycle_per_m",
            "fit_r_squared",
            "waviness"
        ]
    );
    assert_eq!(rows.len(), 1);
    // CHECK-VALUES "IRI": the 500 m sine of 2 m and 2 mm: 5.964 m/km.
    let iri: f64 = rows[0][3].parse().unwrap();
    assert!((iri - 5.964).abs() < 0.005, "{iri}");
    assert_eq!(rows[0][1], "500");
    for f in ["psd.png", "profile.png"] {
        assert!(std::fs::metadata(out.join(f)).unwrap().len() > 1000, "{f}");
    }
    let stdout = String::from_utf8_lossy(&o.stdout);
    assert!(stdout.contains("5.96"), "{stdout}");
    // A sine is one spectral line: its "class" is that of a line fitted
    // through another shape, which the table's R^2 and a warning say.
    assert!(
        stdout.contains("fit band c/m") && stdout.contains("R^2"),
        "{stdout}"
    );
    let r2: f64 = rows[0][8].parse().unwrap();
    assert!(r2 < 0.5, "R^2 = {r2}");
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(
        stderr.contains("warning: ")
            && stderr.contains("profile: the spectrum is not ISO 8608-like"),
        "{stderr}"
    );
}

#[test]
fn road_command_on_a_class_c_scenario_gives_class_c() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(repo("scenarios/paper.toml"))
        .unwrap()
        .replace("duration_s = 120.0", "duration_s = 90.0");
    let file = dir.path().join("paper.toml");
    std::fs::write(&file, text).unwrap();
    let out = dir.path().join("out");
    let o = ridesim()
        .arg("road")
        .arg(&file)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = csv_columns(&out.join("roughness.csv"));
    // 40 km/h x 90 s = 1 km of the class C road (G_d(n0) = 256e-6 m^3).
    assert_eq!(rows[0][0], "front");
    assert_eq!(rows[0][1], "1000");
    assert_eq!(rows[0][5], "C");
    let gd: f64 = rows[0][4].parse().unwrap();
    assert!((gd / 256e-6 - 1.0).abs() < 0.15, "{gd}");
}

#[test]
fn road_command_on_a_crg_takes_the_wheel_paths_or_the_asked_track() {
    let dir = tempfile::tempdir().unwrap();
    let crg = write_test_crg(dir.path(), 40.0);
    let out = dir.path().join("out");
    let o = ridesim()
        .arg("road")
        .arg(&crg)
        .arg("--out")
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = csv_columns(&out.join("roughness.csv"));
    let names: Vec<&str> = rows.iter().map(|r| r[0].as_str()).collect();
    assert_eq!(names, ["left v=+0.75m", "centre v=+0m", "right v=-0.75m"]);
    let o = ridesim()
        .arg("road")
        .arg(&crg)
        .args(["--lateral-offset", "-0.3", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let (_, rows) = csv_columns(&out.join("roughness.csv"));
    assert_eq!(rows.len(), 1);
    assert_eq!(rows[0][0], "v=-0.3m");
    assert_eq!(rows[0][1], "40");
}

#[test]
fn road_command_refuses_bad_files_and_writes_nothing() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let bad_csv = dir.path().join("bad.csv");
    std::fs::write(&bad_csv, "distance_m,elevation_m\n0,0\n1,nan\n").unwrap();
    let bad_crg = dir.path().join("bad.crg");
    std::fs::write(&bad_crg, [0u8, 159, 146, 150]).unwrap();
    let other = dir.path().join("road.txt");
    std::fs::write(&other, "x").unwrap();
    let cases: [(&Path, &[&str], &str); 5] = [
        (&bad_csv, &[], "bad.csv: line 3"),
        (&bad_crg, &[], "bad.crg"),
        (&dir.path().join("missing.crg"), &[], "missing.crg"),
        (
            &other,
            &[],
            "expected an OpenCRG file (.crg), a profile CSV (.csv) or a scenario (.toml)",
        ),
        (
            &bad_csv,
            &["--lateral-offset", "1"],
            "--lateral-offset applies to an OpenCRG",
        ),
    ];
    for (file, extra, expected) in cases {
        let o = ridesim()
            .arg("road")
            .arg(file)
            .args(extra)
            .arg("--out")
            .arg(&out)
            .output()
            .unwrap();
        assert!(!o.status.success(), "{}", file.display());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains(expected), "{expected:?} in {err}");
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "nothing written for {}", file.display());
    }
}

#[test]
fn a_crg_track_off_the_road_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let crg = write_test_crg(dir.path(), 20.0);
    let out = dir.path().join("out");
    let o = ridesim()
        .arg("road")
        .arg(&crg)
        .args(["--lateral-offset", "3", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("test.crg") && err.contains("-1 to 1 m"),
        "{err}"
    );
    assert!(!out.exists());
}

#[test]
fn summary_road_columns_iri_only_for_deterministic_roads() {
    // A sine road: IRI only (a deterministic input has no ISO 8608 class).
    let text = std::fs::read_to_string(repo("scenarios/paper.toml"))
        .unwrap()
        .replace(
            "kind = \"iso8608\"",
            "kind = \"sine\"\namplitude_m = 0.002\nwavelength_m = 2.0",
        )
        .replace("class = \"C\"", "")
        .replace("duration_s = 120.0", "duration_s = 22.5");
    let setup = ridesim::config::scenario::parse_scenario(&text, Path::new("s.toml")).unwrap();
    let fields = ridesim::report::ride::tables::road_fields(&setup, 80.0);
    // 80 km/h x 22.5 s = 500 m of the 2 m, 2 mm sine from x = 0 at 1 cm:
    // the CHECK-VALUES profile, IRI 5.964 m/km.
    let iri: f64 = fields[0].parse().unwrap();
    assert!((iri - 5.964).abs() < 0.01, "{iri}");
    assert_eq!(fields[1], "");
    // The front track of a generated road is the run's own: the same
    // samples at every call, and x = 0 is grid index 0 of the ISO road.
    let road = RoadSpec::iso_class("C");
    let a = road
        .front_track(speed_m_s(40.0), 0.01, 3, 2.5, 10.0)
        .unwrap();
    let mut g = road.generator(speed_m_s(40.0), 0.01, 3).unwrap();
    g.start_at_index(0);
    let b: Vec<f64> = (0..a.len()).map(|_| g.next_sample()).collect();
    assert_eq!(a, b);
}
