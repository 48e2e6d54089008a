//! `ridesim.kinematics`: a design's bump and steer sweeps as the tables
//! `ridesim kinematics` writes (bump.csv, steer.csv, the static values),
//! and its summary.csv and roll.csv, computed when first asked for.

use std::sync::OnceLock;

use pyo3::gc::PyVisit;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use pyo3::PyTraverseError;
use ridesim::kinematics::SweepRange;
use ridesim::report::kinematics_tables::{
    kinematics_tables, summary_tables, KinematicsTablesError,
};
use ridesim::report::table::csv_number_value;

use crate::design::PyDesign;
use crate::tables::{column_name, numbers_to_py, table_to_py};
use crate::{input_error, input_error_of};

/// A sweep range from its (min, max, step) in mm (any sequence of three
/// numbers); `what` names it.
fn sweep_range(what: &str, r: &Bound<'_, PyAny>) -> PyResult<SweepRange> {
    let values: Option<Vec<f64>> = r.extract().ok();
    let Some(&[min, max, step]) = values.as_deref() else {
        let shown = r.repr().map_or_else(|_| "?".to_string(), |s| s.to_string());
        return Err(input_error(format!(
            "{what} = {shown}: expected (min, max, step) in mm, three numbers"
        )));
    };
    SweepRange::new(min, max, step)
        .map_err(|e| input_error(format!("{what} = ({min}, {max}, {step}): {e}")))
}

/// The bump range (the paper's -30..30 by 1 mm when not given) and the
/// steer range, if given.
fn ranges(
    bump: Option<&Bound<'_, PyAny>>,
    steer: Option<&Bound<'_, PyAny>>,
) -> PyResult<(SweepRange, Option<SweepRange>)> {
    let bump = match bump {
        Some(b) => sweep_range("bump", b)?,
        None => SweepRange::paper_bump(),
    };
    let steer = steer.map(|s| sweep_range("steer", s)).transpose()?;
    Ok((bump, steer))
}

/// A design's bump and steer sweeps (``ridesim kinematics``); its summary
/// and roll sweep are computed when first asked for.
#[pyclass(frozen, module = "ridesim", name = "KinematicsResult")]
pub struct PyKinematicsResult {
    /// bump.csv: travel_mm and every quantity, a row per sweep point, with
    /// the anti-percentages the design's `[vehicle]` inputs allow.
    #[pyo3(get)]
    bump: Py<PyDict>,
    /// steer.csv, or None when no steer sweep was asked for.
    #[pyo3(get)]
    steer: Option<Py<PyDict>>,
    /// The static value (design position) of every bump.csv quantity.
    #[pyo3(get, name = "static")]
    statics: Py<PyDict>,
    design: Py<PyDesign>,
    /// summary.csv and roll.csv, once computed (a std lock: the cycle
    /// collector reads it without the GIL's token).
    summary_tables: OnceLock<(Py<PyDict>, Py<PyDict>)>,
}

impl PyKinematicsResult {
    /// (summary.csv, roll.csv), computed on first use; an error is not
    /// kept (each use raises it again). Two threads asking at once may both
    /// compute them; the first kept is the one every use returns.
    fn summary_tables<'a>(&'a self, py: Python<'_>) -> PyResult<&'a (Py<PyDict>, Py<PyDict>)> {
        if let Some(tables) = self.summary_tables.get() {
            return Ok(tables);
        }
        let design = self.design.get();
        let shown = design.shown();
        let tables = py
            .detach(|| summary_tables(&design.design, &shown))
            .map_err(|e| input_error_of(&e))?;
        let computed = (
            table_to_py(py, &tables.summary)?.unbind(),
            numbers_to_py(py, &tables.roll)?.unbind(),
        );
        Ok(self.summary_tables.get_or_init(|| computed))
    }
}

#[pymethods]
impl PyKinematicsResult {
    /// The result of these tables and this design (what it unpickles from).
    #[new]
    #[pyo3(signature = (bump, steer, r#static, design))]
    fn new(
        bump: Py<PyDict>,
        steer: Option<Py<PyDict>>,
        r#static: Py<PyDict>,
        design: Py<PyDesign>,
    ) -> Self {
        PyKinematicsResult {
            bump,
            steer,
            statics: r#static,
            design,
            summary_tables: OnceLock::new(),
        }
    }

    /// The objects it holds, for Python's cycle collector (a result held
    /// in one of its own tables is a cycle; the dicts break it).
    fn __traverse__(&self, visit: PyVisit<'_>) -> Result<(), PyTraverseError> {
        visit.call(&self.bump)?;
        visit.call(&self.steer)?;
        visit.call(&self.statics)?;
        visit.call(&self.design)?;
        if let Some((summary, roll)) = self.summary_tables.get() {
            visit.call(summary)?;
            visit.call(roll)?;
        }
        Ok(())
    }

    /// summary.csv: the suspension summary (metric, value, unit,
    /// definition) with the design's own `[vehicle]` inputs. Computed on
    /// first use (about 0.1 ms); raises InputError
    /// where `ridesim kinematics` fails on it.
    #[getter]
    fn summary(&self, py: Python<'_>) -> PyResult<Py<PyDict>> {
        Ok(self.summary_tables(py)?.0.clone_ref(py))
    }

    /// roll.csv: camber and toe against body roll, -3 to 3 deg by 0.5
    /// (computed on first use, with `summary`).
    #[getter]
    fn roll(&self, py: Python<'_>) -> PyResult<Py<PyDict>> {
        Ok(self.summary_tables(py)?.1.clone_ref(py))
    }

    /// Pickles as its tables and its design (the summary is computed again
    /// where it is asked for).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let args = (
            me.bump.clone_ref(py),
            me.steer.as_ref().map(|s| s.clone_ref(py)),
            me.statics.clone_ref(py),
            me.design.clone_ref(py),
        )
            .into_pyobject(py)?;
        PyTuple::new(py, [slf.get_type().into_any(), args.into_any()])
    }

    fn __repr__(&self, py: Python<'_>) -> String {
        let rows = self
            .bump
            .bind(py)
            .get_item("travel_mm")
            .ok()
            .flatten()
            .and_then(|c| c.len().ok())
            .map_or_else(|| "?".to_string(), |n| n.to_string());
        format!(
            "KinematicsResult(design={}, bump: {} rows, steer: {})",
            self.design.get().shown(),
            rows,
            if self.steer.is_some() { "yes" } else { "None" },
        )
    }
}

/// Bump sweep over `bump` = (min, max, step) mm of wheel travel (+ bump;
/// default -30..30 by 1) and, if `steer` = (min, max, step) mm of rack
/// travel is given, the steer sweep (front designs only), as `ridesim
/// kinematics` computes them with the design's own `[vehicle]` inputs.
///
/// Returns a KinematicsResult: `.bump` (bump.csv, with the anti-percentage
/// columns), `.steer` (steer.csv with the steering columns, or None),
/// `.static` (each bump.csv quantity at the design position, as its CSV
/// field reads back), and `.summary` (summary.csv) and `.roll` (roll.csv),
/// computed on first use. Raises InputError with the command's message.
#[pyfunction]
#[pyo3(signature = (design, bump=None, steer=None), text_signature = "(design, bump=(-30, 30, 1), steer=None)")]
pub fn kinematics(
    py: Python<'_>,
    design: Bound<'_, PyDesign>,
    bump: Option<Bound<'_, PyAny>>,
    steer: Option<Bound<'_, PyAny>>,
) -> PyResult<PyKinematicsResult> {
    let (bump, steer) = ranges(bump.as_ref(), steer.as_ref())?;
    let d = design.get();
    let shown = d.shown();
    let tables = py
        .detach(|| kinematics_tables(&d.design, &shown, &bump, steer.as_ref()))
        .map_err(|e| input_error_of(&e))?;
    let statics = PyDict::new(py);
    for (name, v) in tables.statics {
        statics.set_item(column_name(py, name), csv_number_value(v))?;
    }
    Ok(PyKinematicsResult {
        bump: numbers_to_py(py, &tables.bump)?.unbind(),
        steer: match tables.steer {
            Some(t) => Some(numbers_to_py(py, &t)?.unbind()),
            None => None,
        },
        statics: statics.unbind(),
        design: design.unbind(),
        summary_tables: OnceLock::new(),
    })
}

/// The library's work of [`kinematics`] alone, `number` times in a row
/// without Python (the GIL released): seconds per call. The benchmark
/// script (python/bench/bench.py) alternates it with the call itself, in
/// one process, to measure the call's overhead on a noisy machine, beside
/// the criterion bench of the same work.
#[pyfunction]
#[pyo3(signature = (design, number, bump=None, steer=None))]
pub fn _time_kinematics_tables(
    py: Python<'_>,
    design: &PyDesign,
    number: u32,
    bump: Option<Bound<'_, PyAny>>,
    steer: Option<Bound<'_, PyAny>>,
) -> PyResult<f64> {
    let (bump, steer) = ranges(bump.as_ref(), steer.as_ref())?;
    let number = number.max(1);
    py.detach(|| -> Result<f64, KinematicsTablesError> {
        let start = std::time::Instant::now();
        for _ in 0..number {
            let shown = design.shown();
            std::hint::black_box(kinematics_tables(
                &design.design,
                &shown,
                &bump,
                steer.as_ref(),
            )?);
        }
        Ok(start.elapsed().as_secs_f64() / f64::from(number))
    })
    .map_err(|e| input_error_of(&e))
}
