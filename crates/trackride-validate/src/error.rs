//! Errors of the validation crate.

use trackride_core::{SimulationError, StaticError};
use trackride_linear::LinearError;
use trackride_multibody::MultibodyError;

/// Why a validation step could not be carried out.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ValidateError {
    /// A user-settable parameter is unusable: the field and the reason.
    #[error("`{field}`: {reason}")]
    Parameter { field: &'static str, reason: String },
    /// The multibody formulation could not be built.
    #[error(transparent)]
    Multibody(#[from] MultibodyError),
    /// The linear analysis failed.
    #[error(transparent)]
    Linear(#[from] LinearError),
    /// The paper formulation's static solve failed.
    #[error(transparent)]
    PaperStatics(#[from] StaticError),
    /// A run of either formulation failed.
    #[error("{formulation} formulation: {source}")]
    Simulation {
        formulation: &'static str,
        source: SimulationError,
    },
    /// A spectrum could not be estimated.
    #[error("spectrum: {0}")]
    Spectrum(String),
}

/// Check that a parameter is finite and positive.
pub(crate) fn positive(field: &'static str, x: f64) -> Result<f64, ValidateError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(ValidateError::Parameter {
            field,
            reason: format!("must be a positive finite number, got {x}"),
        })
    }
}
