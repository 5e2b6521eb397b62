//! Errors of the linear analysis.

/// Why a linear analysis could not be carried out.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LinearError {
    /// A user-settable parameter is unusable: the field and the reason.
    #[error("`{field}`: {reason}")]
    Parameter { field: &'static str, reason: String },
    /// The state could not be linearised (a gas volume exhausted inside the finite-difference step).
    #[error("linearisation: {0}")]
    Linearisation(String),
    /// An eigen-decomposition or a linear solve did not succeed.
    #[error("linear algebra: {0}")]
    LinearAlgebra(String),
}

/// Check that a parameter is finite and positive.
pub(crate) fn positive(field: &'static str, x: f64) -> Result<f64, LinearError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(LinearError::Parameter {
            field,
            reason: format!("must be a positive finite number, got {x}"),
        })
    }
}
