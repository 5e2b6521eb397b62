//! trackride-linear: the linear model of any formulation of the equations of motion (the
//! paper's or the multibody one) about its static equilibrium. Linearisation by central
//! differences (`linearise`), damped and undamped modes with labelled shapes (`modes`), and the
//! frequency response from the terrain to the driver (`response`).

pub mod error;
pub mod linearise;
pub mod modes;
pub mod response;

pub use error::LinearError;
pub use linearise::{Linearisation, LinearisationParameters, actuator_inputs, linearise};
pub use modes::{ModalAnalysis, ModalInertia, Mode, modal_analysis};
