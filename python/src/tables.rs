//! Tables to Python: a dict from column name to a numpy array, with the
//! columns of the CSV file the binary writes, built from the very table
//! data its CSV writer takes ([`Table`]: the fields as written; a column
//! of numbers becomes float64, read back exactly from the shortest
//! round-trip text, an empty field NaN; any other column an array of
//! str). New columns of the library's tables appear here unchanged.

use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use ridesim::report::ride::history::ColumnHistory;
use ridesim::report::table::Table;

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

/// A time history held in memory as a dict of arrays (the columns moved,
/// not copied).
pub fn history_to_py(py: Python<'_>, history: ColumnHistory) -> PyResult<Bound<'_, PyDict>> {
    let dict = PyDict::new(py);
    for (name, column) in history.header.into_iter().zip(history.columns) {
        dict.set_item(name, PyArray1::from_vec(py, column))?;
    }
    Ok(dict)
}
