//! `corners._corners`, the native part of the Python package `corners` (see python/corners):
//! specs, generated regions and their exports, batch evaluation over NumPy arrays, and the NASA
//! detectors. Every error is a Python exception carrying the CLI's message; no panic crosses
//! into Python (pyo3 turns one into `PanicException`, and none is expected).

use pyo3::prelude::*;

mod batch;
mod compiled;
mod detect;
mod errors;
mod formula;
mod spec;

/// The extension module.
#[pymodule]
fn _corners(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("SpecError", py.get_type::<errors::SpecError>())?;
    m.add("RegionError", py.get_type::<errors::RegionError>())?;
    m.add_class::<spec::Spec>()?;
    m.add_class::<formula::Formula>()?;
    m.add_function(wrap_pyfunction!(spec::load, m)?)?;
    m.add_function(wrap_pyfunction!(spec::parse, m)?)?;
    m.add_function(wrap_pyfunction!(formula::formula_from_state, m)?)?;
    m.add(
        "SYMPY_ROOT_HELPER",
        corners::expr::print::sympy::ROOT_HELPER,
    )?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    detect::register(m)?;
    Ok(())
}
