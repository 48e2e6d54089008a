//! The Python package's tests (python/tests, pytest), run by `cargo test`.
//!
//! Creates a virtual environment under target/ (cached, keyed on the
//! Python version and the package's build inputs), installs maturin,
//! numpy, pytest, dask[distributed] and matplotlib into it from the package registry,
//! builds and installs the package (`pip install ./python[dask]`, a
//! release build in the workspace's target folder, which reuses the
//! dependencies and library `cargo test --release` compiled: Cargo.toml's
//! dev-dependencies match the package's features) and runs pytest with the path of the `ridesim`
//! binary, so that the tests compare the API's results with the CLI's
//! CSVs. Without python3 it prints "SKIPPED: python3 not found" and passes.

use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The packages the tests need, installed from the registry.
/// matplotlib is for examples/tolerance_study.py (python/tests/test_example.py).
const TEST_PACKAGES: [&str; 5] = [
    "maturin>=1.5,<2",
    "numpy",
    "pytest",
    "dask[distributed]",
    "matplotlib",
];

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The interpreter: `RIDESIM_PYTHON` if set, else python3 on the PATH.
fn python3() -> Option<String> {
    let candidate = std::env::var("RIDESIM_PYTHON").unwrap_or_else(|_| "python3".into());
    let ok = Command::new(&candidate)
        .args(["-c", "import sys, venv; assert sys.version_info >= (3, 9)"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    ok.then_some(candidate)
}

fn run(cmd: &mut Command, what: &str) -> Output {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("{what}: cannot start: {e}"));
    if !out.status.success() {
        panic!(
            "{what} failed ({}):\n--- stdout\n{}\n--- stderr\n{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    out
}

/// A key for the environment: the interpreter's version and the files
/// that decide what is installed into it.
fn venv_key(python: &str) -> String {
    let version = run(
        Command::new(python).args(["-c", "import sys; print(sys.version)"]),
        "python3 --version",
    );
    let mut h = std::collections::hash_map::DefaultHasher::new();
    version.stdout.hash(&mut h);
    TEST_PACKAGES.hash(&mut h);
    std::fs::read(root().join("python/pyproject.toml"))
        .unwrap_or_default()
        .hash(&mut h);
    format!("{:016x}", h.finish())
}

/// The cached environment's interpreter, created and filled if needed.
fn venv(python: &str) -> PathBuf {
    let dir = root().join("target/python-venv").join(venv_key(python));
    let bin = if cfg!(windows) { "Scripts" } else { "bin" };
    let py = dir.join(bin).join(if cfg!(windows) {
        "python.exe"
    } else {
        "python"
    });
    let stamp = dir.join("ridesim-packages-installed");
    if stamp.exists() && py.exists() {
        return py;
    }
    let _ = std::fs::remove_dir_all(&dir);
    run(
        Command::new(python).args(["-m", "venv"]).arg(&dir),
        "python3 -m venv",
    );
    run(
        Command::new(&py)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
            ])
            .args(TEST_PACKAGES),
        "pip install maturin numpy pytest dask[distributed] matplotlib",
    );
    std::fs::write(&stamp, TEST_PACKAGES.join("\n")).unwrap();
    py
}

/// Builds and installs the package into the environment of `py`: a
/// release build in the workspace's target folder (cargo holds its lock
/// while it builds, not while the tests run), build dependencies from the
/// environment (no download).
fn install_package(py: &Path) {
    // maturin's build hook runs `maturin` from the PATH: the environment's.
    let bin = py.parent().expect("the interpreter's folder");
    let path = std::env::join_paths(std::iter::once(bin.to_path_buf()).chain(
        std::env::split_paths(&std::env::var_os("PATH").unwrap_or_default()),
    ))
    .expect("a PATH");
    run(
        Command::new(py)
            .current_dir(root())
            .env("PATH", path)
            .args([
                "-m",
                "pip",
                "install",
                "--quiet",
                "--disable-pip-version-check",
                "--no-build-isolation",
                "--force-reinstall",
                "--no-deps",
                "./python[dask]",
            ]),
        "pip install ./python[dask]",
    );
}

#[test]
fn python_package_tests() {
    let Some(python) = python3() else {
        println!("SKIPPED: python3 not found (the Python package's tests did not run)");
        return;
    };
    let py = venv(&python);
    install_package(&py);
    let out = Command::new(&py)
        .current_dir(root())
        .env("RIDESIM_BIN", env!("CARGO_BIN_EXE_ridesim"))
        .args([
            "-m",
            "pytest",
            "-q",
            "-p",
            "no:cacheprovider",
            "python/tests",
        ])
        .output()
        .expect("pytest starts");
    let stdout = String::from_utf8_lossy(&out.stdout);
    let stderr = String::from_utf8_lossy(&out.stderr);
    println!("{stdout}");
    eprintln!("{stderr}");
    assert!(out.status.success(), "pytest failed ({})", out.status);
}
