//! Tables to Python: a dict from column name to a numpy array, with the
//! columns of the CSV file the binary writes, built from the very table
//! data its CSV writer takes: a [`NumberTable`]'s columns as float64,
//! each value as its field reads back ([`csv_number_value`]); a
//! [`Table`]'s fields as written (a column of numbers becomes float64,
//! read back exactly from the shortest round-trip text, an empty field
//! NaN; any other column an array of str). New columns of the library's
//! tables appear here unchanged.

use std::collections::BTreeMap;
use std::sync::Mutex;

use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyString};
use ridesim::report::ride::history::ColumnHistory;
use ridesim::report::table::{csv_number_value, NumberTable, Table};

/// The numbers of a column of fields, or `None` if a field is not one.
fn numbers(fields: &[&str]) -> Option<Vec<f64>> {
    fields
        .iter()
        .map(|f| {
            if f.is_empty() {
                Some(f64::NAN)
            } else {
                f.parse::<f64>().ok()
            }
        })
        .collect()
}

/// A column of text as a numpy array of str.
fn text_array<'py>(py: Python<'py>, fields: &[&str]) -> PyResult<Bound<'py, PyAny>> {
    let list = PyList::new(py, fields)?;
    py.import("numpy")?.getattr("asarray")?.call1((list, "str"))
}

/// `header` and `rows` (fields as the CSV holds them) as a dict of arrays.
pub fn fields_to_py<'py>(
    py: Python<'py>,
    header: &[String],
    rows: &[Vec<String>],
) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (i, name) in header.iter().enumerate() {
        let fields: Vec<&str> = rows
            .iter()
            .map(|r| r.get(i).map_or("", String::as_str))
            .collect();
        match numbers(&fields) {
            Some(v) => dict.set_item(name, PyArray1::from_vec(py, v))?,
            None => dict.set_item(name, text_array(py, &fields)?)?,
        }
    }
    Ok(dict)
}

/// A library table as a dict of arrays.
pub fn table_to_py<'py>(py: Python<'py>, table: &Table) -> PyResult<Bound<'py, PyDict>> {
    fields_to_py(py, &table.header, &table.rows)
}

/// The Python str of a library column name, made once per process: the
/// names are the library's constants, and a call returns the same few
/// dozen of them each time (a dict key's hash is then already known).
pub fn column_name<'py>(py: Python<'py>, name: &'static str) -> Bound<'py, PyString> {
    static NAMES: Mutex<BTreeMap<(usize, usize), Py<PyString>>> = Mutex::new(BTreeMap::new());
    let key = (name.as_ptr() as usize, name.len());
    let mut names = NAMES.lock().unwrap_or_else(|e| e.into_inner());
    names
        .entry(key)
        .or_insert_with(|| PyString::new(py, name).unbind())
        .bind(py)
        .clone()
}

/// A float64 array of `values`, each as its CSV field reads back
/// ([`csv_number_value`]), written straight into the new array.
fn number_array<'py>(py: Python<'py>, values: &[Option<f64>]) -> Bound<'py, PyArray1<f64>> {
    // SAFETY: the array is new, one-dimensional, aligned and contiguous
    // with `values.len()` elements, and nothing else holds it yet. Its
    // elements are uninitialized, so each is written through the raw
    // pointer (no reference to them is made) before the array is returned.
    unsafe {
        let array = PyArray1::<f64>::new(py, [values.len()], false);
        let data = array.data();
        for (i, v) in values.iter().enumerate() {
            data.add(i).write(csv_number_value(*v));
        }
        array
    }
}

/// A table of numbers as a dict of float64 arrays, each value as its CSV
/// field reads back (so equal to the binary's file to the digit).
pub fn numbers_to_py<'py>(py: Python<'py>, table: &NumberTable) -> PyResult<Bound<'py, PyDict>> {
    let dict = PyDict::new(py);
    for (name, column) in table.header.iter().zip(&table.columns) {
        dict.set_item(column_name(py, name), number_array(py, column))?;
    }
    Ok(dict)
}

/// A time history held in memory as a dict of arrays (the columns moved,
/// not copied).
pub fn history_to_py(py: Python<'_>, history: ColumnHistory) -> PyResult<Bound<'_, PyDict>> {
    let dict = PyDict::new(py);
    for (name, column) in history.header.into_iter().zip(history.columns) {
        dict.set_item(name, PyArray1::from_vec(py, column))?;
    }
    Ok(dict)
}
