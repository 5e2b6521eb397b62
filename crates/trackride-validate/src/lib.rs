//! trackride-validate: checks the paper's model against itself and against an independent
//! formulation. The side-by-side comparison behind `trackride validate` (`compare`: both
//! formulations over one road, their linear modes paired by shape and the sources of their
//! differences evaluated), and the free decay of the non-linear equations against a linear
//! mode (`free_decay`). The formulations, the linear analysis and the runs live in their own
//! crates (trackride-core, trackride-multibody, trackride-linear, trackride-scenario).

pub mod compare;
pub mod error;
pub mod free_decay;

pub use error::ValidateError;
