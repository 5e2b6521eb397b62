//! The package's two exceptions and how a library error becomes one: a failure of the
//! integration itself is a `SimulationError`, anything the inputs cause an `InputError`; the
//! message is the command line's (`error: …` without the prefix).

use pyo3::PyErr;
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use trackride_frontend::SimulationFailed;

pyo3::create_exception!(
    trackride,
    InputError,
    PyValueError,
    "A bad input: a file, a key or a value that cannot be used (the message names it and why)."
);
pyo3::create_exception!(
    trackride,
    SimulationError,
    PyRuntimeError,
    "A run that failed part-way: the vehicle's motion broke the model (e.g. a unit's gas exhausted in an impact) or gave a non-finite number."
);

/// The exception for `e`, with its whole chain of context as the command line prints it.
pub fn to_py(e: anyhow::Error) -> PyErr {
    let message = format!("{e:#}");
    if e.downcast_ref::<SimulationFailed>().is_some() {
        SimulationError::new_err(message)
    } else {
        InputError::new_err(message)
    }
}

/// An `InputError` with `message`.
pub fn input(message: impl Into<String>) -> PyErr {
    InputError::new_err(message.into())
}
