//! `trackride._core`: the extension module under the `trackride` Python package. Each
//! function takes plain values (paths, JSON text of dicts, floats, NumPy arrays) that the
//! package's Python layer has checked and converted, runs the trackride libraries with the
//! GIL released, and returns JSON text or NumPy arrays; every error is an `InputError` or a
//! `SimulationError` with the command line's message, never a crash.

mod analysis;
mod failure;
mod run;
mod sources;
mod stepping;
mod studies;

use pyo3::prelude::*;

pub use failure::{InputError, SimulationError};

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add("InputError", py.get_type::<InputError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(run::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::statics, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::modes, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::comfort, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::terrain, m)?)?;
    m.add_function(wrap_pyfunction!(studies::sweep_local, m)?)?;
    m.add_function(wrap_pyfunction!(studies::run_chunk, m)?)?;
    m.add_class::<studies::StudySession>()?;
    m.add_class::<stepping::PySimulator>()?;
    Ok(())
}
