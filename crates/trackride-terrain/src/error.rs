//! Errors raised while building profiles (the spec's own errors are [`crate::SpecError`]).

use crate::profile::Track;

/// A problem found when a profile is built or assembled from samples.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TerrainError {
    /// The requested profile length is not a positive finite number.
    #[error("profile length must be positive and finite (got {length_m} m)")]
    InvalidLength { length_m: f64 },
    /// The requested profile would need more samples than allowed.
    #[error(
        "a {length_m:.1} m profile at {spacing_m} m spacing needs {samples:.0} samples per track \
         (limit {limit}); shorten it or use a coarser spacing"
    )]
    TooManySamples {
        length_m: f64,
        spacing_m: f64,
        samples: f64,
        limit: usize,
    },
    /// An obstacle starts past the end of the road built for the run: it would never be met.
    #[error(
        "obstacles[{index}].at_m: the obstacle at {at_m} m lies past the end of the course \
         ({length_m} m of road for this run): move it nearer or run longer"
    )]
    ObstaclePastTheEnd {
        index: usize,
        at_m: f64,
        length_m: f64,
    },
    /// Generating the road would take more work than allowed.
    #[error("{what}")]
    TooMuchWork { what: String },
    /// A field of the (possibly overridden) terrain description is out of range.
    #[error("terrain field `{field}`: {reason}")]
    InvalidParameter { field: &'static str, reason: String },
    /// The roughness is `Measured` but no measured profile was passed.
    #[error("roughness is measured (file {file}) but no measured profile was supplied")]
    MeasuredMissing { file: String },
    /// A measured profile was passed but the roughness is not `Measured`.
    #[error("a measured profile was supplied but the roughness kind is {kind}")]
    MeasuredUnexpected { kind: &'static str },
    /// The measured profile does not cover the requested length.
    #[error("the measured profile is {available_m:.2} m long but {needed_m:.2} m are needed")]
    MeasuredTooShort { available_m: f64, needed_m: f64 },
    /// Profile spacing is not a positive finite number.
    #[error("profile spacing must be positive and finite (got {spacing_m} m)")]
    InvalidSpacing { spacing_m: f64 },
    /// Left and right tracks have different sample counts.
    #[error("left and right tracks differ in length ({left} vs {right} samples)")]
    TrackLengthMismatch { left: usize, right: usize },
    /// A profile needs at least two samples per track.
    #[error("a profile needs at least 2 samples per track (got {samples})")]
    TooFewSamples { samples: usize },
    /// A height is NaN or infinite.
    #[error("{track} track sample {index} is not finite ({value})")]
    NonFiniteHeight {
        track: Track,
        index: usize,
        value: f64,
    },
}
