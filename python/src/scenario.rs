//! `ridesim.Scenario`: a ride scenario (a scenario file, loaded and
//! validated) with the design and road files it names held in memory.
//!
//! Pickling carries the scenario's TOML text, its path (which names it in
//! messages and resolves its relative `design` and road `file` keys) and
//! the bytes of every file it read. A worker on another machine serves
//! those files from memory under the same paths (`InputFiles`), so the run
//! is the same, and names its files the same, whether or not the worker
//! sees the client's disk.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyTuple};
use ridesim::config::files::InputFiles;
use ridesim::config::scenario::{input_files, parse_scenario_from, DesignOverrides};
use ridesim::simulate::RideSetup;

use crate::design::toml_value;
use crate::{input_error, input_error_of};

/// A ride scenario: load it with `ridesim.load_scenario(path)`; change it
/// with `replace(...)`.
#[pyclass(frozen, module = "ridesim", name = "Scenario")]
#[derive(Clone)]
pub struct PyScenario {
    /// The scenario's keys, as its file gives them (and `replace` changes).
    pub table: toml::Table,
    /// The scenario file: it names the scenario in messages; its folder
    /// resolves relative `design` and road `file` keys.
    pub path: PathBuf,
    /// The design and road files the scenario read, held in memory.
    pub files: InputFiles,
    /// The validated setup.
    pub setup: RideSetup,
}

impl PyScenario {
    /// The scenario of `table`, validated as a file of these keys at
    /// `path` would be; the files it names are read from `files` where
    /// held, else from the disk (and then held).
    pub fn build(table: toml::Table, path: PathBuf, files: InputFiles) -> PyResult<PyScenario> {
        let text = toml::to_string(&table).map_err(|e| input_error(e.to_string()))?;
        PyScenario::parse(&text, table, path, files)
    }

    /// The scenario of `text` (whose keys are `table`): validated, and the
    /// files it names held.
    fn parse(
        text: &str,
        table: toml::Table,
        path: PathBuf,
        mut files: InputFiles,
    ) -> PyResult<PyScenario> {
        let setup = parse_scenario_from(text, &path, &DesignOverrides::default(), &files)
            .map_err(|e| input_error_of(&e))?;
        hold_files(&setup, &path, &mut files)?;
        Ok(PyScenario {
            table,
            path,
            files,
            setup,
        })
    }

    /// The TOML text of the scenario's keys.
    pub fn text(&self) -> PyResult<String> {
        toml::to_string(&self.table).map_err(|e| input_error(e.to_string()))
    }
}

/// Holds, in `files`, every file the scenario `setup` read that is not
/// held yet (read from the disk now).
pub fn hold_files(setup: &RideSetup, path: &Path, files: &mut InputFiles) -> PyResult<()> {
    for p in input_files(setup, path) {
        if files.get(&p).is_none() {
            let bytes = std::fs::read(&p)
                .map_err(|e| input_error(format!("{}: cannot read: {e}", p.display())))?;
            files.insert(p, bytes);
        }
    }
    Ok(())
}

/// Sets the key `dotted` ("a.b.c") of `table` to `value`, creating the
/// tables on its way.
fn set_key(table: &mut toml::Table, dotted: &str, value: toml::Value) -> PyResult<()> {
    let parts: Vec<&str> = dotted.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(input_error(format!(
            "replace: key {dotted:?}: expected a top-level key or a dotted path such as \"vehicle.front.coil_spring_rate_n_per_m\""
        )));
    }
    let mut at = table;
    for (i, part) in parts[..parts.len() - 1].iter().enumerate() {
        let entry = at
            .entry(part.to_string())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()));
        at = entry.as_table_mut().ok_or_else(|| {
            input_error(format!(
                "replace: key {dotted:?}: `{}` is a value, not a table",
                parts[..=i].join(".")
            ))
        })?;
    }
    at.insert(parts[parts.len() - 1].to_string(), value);
    Ok(())
}

#[pymethods]
impl PyScenario {
    /// A scenario from TOML `text`, as if read from the file `path` (which
    /// names it in messages and resolves its relative file keys).
    #[staticmethod]
    #[pyo3(signature = (text, path=None))]
    fn from_toml(text: &str, path: Option<PathBuf>) -> PyResult<PyScenario> {
        let path = path.unwrap_or_else(|| PathBuf::from("<in memory>.toml"));
        // The text as the file gives it, so that a syntax error is located
        // in it (its table is read only once it parses).
        let table: toml::Table = match text.parse() {
            Ok(t) => t,
            Err(_) => {
                let e = parse_scenario_from(
                    text,
                    &path,
                    &DesignOverrides::default(),
                    &InputFiles::none(),
                )
                .err();
                return Err(match e {
                    Some(e) => input_error_of(&e),
                    None => input_error(format!("{}: not valid TOML", path.display())),
                });
            }
        };
        PyScenario::parse(text, table, path, InputFiles::none())
    }

    /// A new scenario with keys replaced: any top-level key
    /// (`speeds_kmh=[40.0]`, `seed=2`, `duration_s=30.0`), or a table's key
    /// by its dotted path given in a dict
    /// (`**{"vehicle.front.coil_spring_rate_n_per_m": 30000.0}`); checked
    /// as the file would be.
    #[pyo3(signature = (**changes))]
    fn replace(&self, changes: Option<&Bound<'_, PyDict>>) -> PyResult<PyScenario> {
        let mut table = self.table.clone();
        if let Some(changes) = changes {
            for (k, v) in changes.iter() {
                let key: String = k.extract()?;
                set_key(&mut table, &key, toml_value(&v)?)?;
            }
        }
        PyScenario::build(table, self.path.clone(), self.files.clone())
    }

    #[getter]
    fn name(&self) -> &str {
        &self.setup.name
    }

    /// The scenario file's path.
    #[getter]
    fn path(&self) -> String {
        self.path.display().to_string()
    }

    /// "half-car" or "quarter-car" (as the file's `model`).
    #[getter]
    fn model(&self) -> Option<String> {
        self.table
            .get("model")
            .and_then(|m| m.as_str().map(str::to_string))
    }

    #[getter]
    fn speeds_kmh(&self) -> Vec<f64> {
        self.setup.speeds_kmh.clone()
    }

    #[getter]
    fn seed(&self) -> u64 {
        self.setup.seed
    }

    #[getter]
    fn duration_s(&self) -> f64 {
        self.setup.duration_s
    }

    /// The scenario's keys as TOML text.
    fn to_toml(&self) -> PyResult<String> {
        self.text()
    }

    /// The design and road files the scenario holds, by path.
    #[getter]
    fn files(&self) -> Vec<String> {
        self.files
            .iter()
            .map(|(p, _)| p.display().to_string())
            .collect()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<PyScenario>() {
            Ok(o) => {
                let o = o.get();
                o.table == self.table && o.path == self.path && o.files == self.files
            }
            Err(_) => false,
        }
    }

    fn __repr__(&self) -> String {
        format!(
            "Scenario({:?}, speeds_kmh={:?}, from {:?})",
            self.setup.name,
            self.setup.speeds_kmh,
            self.path.display().to_string()
        )
    }

    /// Pickled as its text, its path and the files it holds.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let files = PyDict::new(py);
        for (p, bytes) in me.files.iter() {
            files.set_item(p.display().to_string(), PyBytes::new(py, bytes))?;
        }
        let restore = py.import("ridesim")?.getattr("_restore_scenario")?;
        let args = (me.text()?, me.path(), files).into_pyobject(py)?;
        PyTuple::new(py, [restore, args.into_any()])
    }
}

/// A pickled scenario restored: its files served from memory.
#[pyfunction]
pub fn _scenario_from_state(
    text: &str,
    path: PathBuf,
    files: BTreeMap<String, Vec<u8>>,
) -> PyResult<PyScenario> {
    let table: toml::Table = text
        .parse()
        .map_err(|e: toml::de::Error| input_error(e.to_string()))?;
    let mut held = InputFiles::none();
    for (p, bytes) in files {
        held.insert(p, bytes);
    }
    PyScenario::build(table, path, held)
}

/// Reads and validates the scenario at `path` (and the files it names).
#[pyfunction]
pub fn load_scenario(path: PathBuf) -> PyResult<PyScenario> {
    ridesim::io::ensure_regular_file(&path).map_err(|e| input_error_of(&e))?;
    let text = match std::fs::read_to_string(&path) {
        Ok(t) => t,
        Err(error) => {
            let e = ridesim::config::scenario::ScenarioError::Read {
                file: path.display().to_string(),
                error,
            };
            return Err(input_error_of(&e));
        }
    };
    PyScenario::from_toml(&text, Some(path))
}
