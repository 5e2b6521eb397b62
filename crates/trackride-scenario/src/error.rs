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
    #[error(
        "the vehicle stops for good after {distance_m:.1} m, before every wheel is past the {ramp_m} m fade-in ramp ({needed_m:.1} m): the run has no statistics window"
    )]
    NeverPastRamp {
        distance_m: f64,
        ramp_m: f64,
        needed_m: f64,
    },
    /// The scenario's speed is not ready to run (a profile file not read).
    #[error("{0}")]
    Speed(trackride_core::SpecError),
    #[error("co-simulation: {0}")]
    Step(#[from] trackride_core::StepError),
    #[error("simulation failed {0}")]
    Simulation(#[from] SimulationError),
    /// A number of the run came out NaN or infinite (named, with its time and station).
    #[error("{0}")]
    NonFinite(String),
}
