//! `ridesim.Design`: a design (the hardpoints of one corner, CONVENTIONS
//! §2) as the library's design files hold it. Immutable; it pickles as its
//! TOML text (`design_to_toml`, which loads back identical), so it travels
//! to a worker on any machine.

use std::path::Path;

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use ridesim::config::design::{design_to_toml, load_design as load_design_file, parse_design};
use ridesim::kinematics::Design;

use crate::{input_error, input_error_of};

/// A design of one corner (mm, CONVENTIONS §2): load it with
/// `ridesim.load_design(path)` or `Design.from_toml(text)`.
#[pyclass(frozen, module = "ridesim", name = "Design")]
#[derive(Clone)]
pub struct PyDesign {
    pub design: Design,
    /// The file it was loaded from; `None` for a design made in memory.
    pub origin: Option<String>,
}

impl PyDesign {
    /// The design file's text.
    pub fn to_toml_text(&self) -> String {
        design_to_toml(&self.design)
    }

    /// How messages name this design: its file, else `<in memory: name>`.
    pub fn shown(&self) -> String {
        self.origin
            .clone()
            .unwrap_or_else(|| in_memory_name(&self.design.name))
    }
}

/// The name a design made in memory goes by in messages and in
/// summary.csv's design columns.
pub fn in_memory_name(name: &str) -> String {
    format!("<in memory: {name}>")
}

/// A Python value as a TOML value (numbers, text, booleans, sequences,
/// dicts; numpy scalars and arrays by their Python values).
pub fn toml_value(value: &Bound<'_, PyAny>) -> PyResult<toml::Value> {
    if let Ok(b) = value.cast::<pyo3::types::PyBool>() {
        return Ok(toml::Value::Boolean(b.is_true()));
    }
    if let Ok(i) = value.cast::<pyo3::types::PyInt>() {
        return Ok(toml::Value::Integer(i.extract()?));
    }
    if let Ok(f) = value.cast::<pyo3::types::PyFloat>() {
        return Ok(toml::Value::Float(f.value()));
    }
    if let Ok(s) = value.extract::<String>() {
        return Ok(toml::Value::String(s));
    }
    if let Ok(d) = value.cast::<PyDict>() {
        let mut table = toml::Table::new();
        for (k, v) in d.iter() {
            table.insert(k.extract::<String>()?, toml_value(&v)?);
        }
        return Ok(toml::Value::Table(table));
    }
    if value.hasattr("tolist")? {
        // numpy arrays and scalars
        return toml_value(&value.call_method0("tolist")?);
    }
    if let Ok(items) = value.try_iter() {
        let mut out = Vec::new();
        for item in items {
            out.push(toml_value(&item?)?);
        }
        return Ok(toml::Value::Array(out));
    }
    Err(input_error(format!(
        "{}: expected a number, a string, a boolean or a list of them",
        value.repr()?
    )))
}

#[pymethods]
impl PyDesign {
    /// The design in TOML `text` (a design file's content); `origin` names
    /// it in messages (default `<in memory: name>`).
    #[staticmethod]
    #[pyo3(signature = (text, origin=None))]
    fn from_toml(text: &str, origin: Option<String>) -> PyResult<PyDesign> {
        let shown = match &origin {
            Some(o) => o.clone(),
            None => {
                // The name, for messages, if the text gives one.
                let name = text
                    .parse::<toml::Table>()
                    .ok()
                    .and_then(|t| t.get("name").and_then(|n| n.as_str().map(str::to_string)))
                    .unwrap_or_else(|| "design".into());
                in_memory_name(&name)
            }
        };
        let design = parse_design(text, &shown).map_err(|e| input_error_of(&e))?;
        Ok(PyDesign { design, origin })
    }

    /// The design file's text: loading it gives back this design exactly.
    fn to_toml(&self) -> String {
        design_to_toml(&self.design)
    }

    #[getter]
    fn name(&self) -> &str {
        &self.design.name
    }

    #[getter]
    fn description(&self) -> &str {
        &self.design.description
    }

    /// "front" or "rear".
    #[getter]
    fn axle(&self) -> &'static str {
        self.design.axle.name()
    }

    /// The file the design was loaded from (None for one made in memory).
    #[getter]
    fn origin(&self) -> Option<String> {
        self.origin.clone()
    }

    #[getter]
    fn loaded_radius_mm(&self) -> f64 {
        self.design.wheel.loaded_radius_mm
    }

    /// Each hardpoint given, by its design-file key: a numpy array (3,),
    /// [x, y, z] in mm (x rearward, y outboard, z up).
    #[getter]
    fn hardpoints<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let dict = PyDict::new(py);
        for (point, p) in self.design.hardpoints.iter() {
            dict.set_item(point.name(), PyArray1::from_vec(py, vec![p.x, p.y, p.z]))?;
        }
        Ok(dict)
    }

    /// A new design with the hardpoints of `points` ({name: [x, y, z]} in
    /// mm) moved; checked as a design file is (an unknown name, a NaN or a
    /// design that breaks a rule raises InputError). The new design has no
    /// origin.
    fn with_hardpoints(&self, points: &Bound<'_, PyDict>) -> PyResult<PyDesign> {
        let mut table: toml::Table = design_to_toml(&self.design)
            .parse()
            .map_err(|e: toml::de::Error| input_error(e.to_string()))?;
        let hardpoints = table
            .get_mut("hardpoints")
            .and_then(toml::Value::as_table_mut)
            .ok_or_else(|| input_error("a design without [hardpoints]"))?;
        for (k, v) in points.iter() {
            let name: String = k.extract()?;
            let value = match toml_value(&v)? {
                toml::Value::Array(a) => toml::Value::Array(
                    a.into_iter()
                        .map(|x| match x {
                            toml::Value::Integer(i) => toml::Value::Float(i as f64),
                            other => other,
                        })
                        .collect(),
                ),
                other => other,
            };
            hardpoints.insert(name, value);
        }
        let text = toml::to_string(&table).map_err(|e| input_error(e.to_string()))?;
        let design = parse_design(&text, &in_memory_name(&self.design.name))
            .map_err(|e| input_error_of(&e))?;
        Ok(PyDesign {
            design,
            origin: None,
        })
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        match other.cast::<PyDesign>() {
            Ok(o) => o.get().design == self.design,
            Err(_) => false,
        }
    }

    fn __repr__(&self) -> String {
        match &self.origin {
            Some(o) => format!(
                "Design({:?}, axle={:?}, from {o:?})",
                self.design.name,
                self.axle()
            ),
            None => format!("Design({:?}, axle={:?})", self.design.name, self.axle()),
        }
    }

    /// Pickled as its TOML text and origin.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let from_toml = py.import("ridesim")?.getattr("_restore_design")?;
        let me = slf.get();
        let args = (me.to_toml(), me.origin.clone()).into_pyobject(py)?;
        PyTuple::new(py, [from_toml, args.into_any()])
    }
}

/// Reads, parses and validates the design file at `path`.
#[pyfunction]
pub fn load_design(path: std::path::PathBuf) -> PyResult<PyDesign> {
    load_design_at(&path)
}

/// [`load_design`] as the binary does it: a path that is not a regular
/// file is refused before it is opened.
pub fn load_design_at(path: &Path) -> PyResult<PyDesign> {
    ridesim::io::ensure_regular_file(path).map_err(|e| input_error_of(&e))?;
    let design = load_design_file(path).map_err(|e| input_error_of(&e))?;
    Ok(PyDesign {
        design,
        origin: Some(path.display().to_string()),
    })
}
