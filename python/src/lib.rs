//! `ridesim._ridesim`: the Python extension over the ridesim library (PyO3,
//! abi3 for CPython >= 3.9). A thin layer: every computation and every
//! table is the library's, called as the `ridesim` binary calls it; this
//! crate converts arguments and results (numpy arrays in and out), turns
//! errors into `ridesim.InputError` with the binary's one-line message,
//! releases the GIL in long calls and stops them on Ctrl-C. The typed
//! Python API (`ridesim/__init__.py`) wraps these functions.

mod calls;
mod design;
mod interrupt;
mod kinematics;
mod scenario;
mod tables;

use pyo3::create_exception;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

create_exception!(
    ridesim,
    InputError,
    PyValueError,
    "An input ridesim cannot use: the message is the one line the ridesim command prints (the file, the key, the value and what is expected)."
);

/// An [`InputError`] with `message`.
pub(crate) fn input_error(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}

/// An [`InputError`] carrying `e` and its causes on one line, as the
/// binary prints it (`error: ...` without the prefix).
pub(crate) fn input_error_of(e: &(dyn std::error::Error + 'static)) -> PyErr {
    input_error(ridesim::field::error_chain_text(e))
}

#[pymodule]
fn _ridesim(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("InputError", m.py().get_type::<InputError>())?;
    m.add_class::<design::PyDesign>()?;
    m.add_class::<scenario::PyScenario>()?;
    m.add_function(wrap_pyfunction!(design::load_design, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::load_scenario, m)?)?;
    m.add_function(wrap_pyfunction!(scenario::_scenario_from_state, m)?)?;
    m.add_class::<kinematics::PyKinematicsResult>()?;
    m.add_function(wrap_pyfunction!(kinematics::kinematics, m)?)?;
    m.add_function(wrap_pyfunction!(kinematics::_time_kinematics_tables, m)?)?;
    m.add_function(wrap_pyfunction!(calls::run, m)?)?;
    m.add_function(wrap_pyfunction!(calls::optimize, m)?)?;
    m.add_function(wrap_pyfunction!(calls::road_roughness, m)?)?;
    m.add_function(wrap_pyfunction!(calls::read_csv_table, m)?)?;
    m.add_function(wrap_pyfunction!(calls::road_roughness_arrays, m)?)?;
    Ok(())
}
