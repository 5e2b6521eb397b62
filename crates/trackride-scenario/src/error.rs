//! Why a scenario could not be run.

use trackride_core::{SimulationError, StaticError};
use trackride_multibody::MultibodyError;
use trackride_terrain::TerrainError;

#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RunError {
    #[error(transparent)]
    Statics(#[from] StaticError),
    #[error(transparent)]
    Multibody(#[from] MultibodyError),
    #[error(transparent)]
    Control(#[from] crate::control::ControlError),
    #[error("terrain: {0}")]
    Terrain(#[from] TerrainError),
    #[error(
        "the run ends ({duration_s:.2} s) before every wheel is past the {ramp_m} m fade-in ramp ({statistics_from_s:.2} s): increase duration_s"
    )]
    TooShort {
        duration_s: f64,
        ramp_m: f64,
        statistics_from_s: f64,
    },
    #[error("simulation failed {0}")]
    Simulation(#[from] SimulationError),
    /// A number of the run came out NaN or infinite (named, with its time and station).
    #[error("{0}")]
    NonFinite(String),
}
