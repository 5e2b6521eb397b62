//! Ride comfort and signal analysis for sampled accelerations: spectra, ISO 2631-1 weightings and
//! metrics, the old ISO 2631 fatigue-decreased proficiency boundary, absorbed power.
//!
//! Knows nothing of vehicles: every function takes samples and a sample rate (MODEL.md §7).
//! [`report::vertical_comfort`] computes everything for a driver's vertical acceleration,
//! [`rotational::rotational_comfort`] the ISO 2631-1 measures of a roll, pitch or yaw one.

pub mod absorbed_power;
mod error;
pub mod fdp;
mod fft_plans;
mod frequency_filter;
pub mod iso2631;
pub mod report;
pub mod rotational;
pub mod samples;
pub mod spectrum;

pub use error::SignalError;
