//! Road profiles for ride simulation (MODEL.md §6): ISO 8608 random roads from a shaping
//! filter or harmonic superposition, measured profiles from CSV, the fade-in ramp and
//! wheel/track enveloping, and discrete obstacles (half-rounds, steps, trenches, ramps,
//! washboard) laid on the road before it is enveloped. Knows nothing of vehicles: the output
//! is a [`Profile`] per road, heights in metres on a uniform distance grid, for the left and
//! right track lines.
//!
//! Pipeline: a [`TerrainSpec`] (the scenario's `[terrain]` TOML table) validates into a
//! [`Terrain`], whose [`Terrain::build`] gives the raw and enveloped [`TerrainProfiles`].
//! Every random road is a pure function of its seed, bit-identical on every platform.

pub mod envelope;
mod error;
pub mod harmonic;
pub mod iso8608;
pub mod measured;
pub mod obstacle;
pub mod plausible;
mod profile;
pub mod ramp;
mod rng;
pub mod shaping_filter;
pub mod spec;
mod terrain;

pub use envelope::Envelope;
pub use error::TerrainError;
pub use measured::MeasuredError;
pub use obstacle::{Obstacle, ObstacleShape, ObstacleTracks};
pub use plausible::Range;
pub use profile::{Profile, Track};
pub use spec::{SpecError, TerrainSpec};
pub use terrain::{MAX_HARMONIC_TERMS, MAX_SAMPLES, Roughness, Terrain, TerrainProfiles, Tracks};
