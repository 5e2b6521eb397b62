//! Errors of the multibody formulation.

/// Why the multibody model could not be built.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum MultibodyError {
    /// A user-settable option is unusable: the field and the reason.
    #[error("`{field}`: {reason}")]
    Parameter { field: &'static str, reason: String },
    /// No static equilibrium was found.
    #[error("multibody static equilibrium: {0}")]
    Statics(String),
}
