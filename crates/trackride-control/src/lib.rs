//! trackride-control: controllers in the loop (MODEL.md §10). The laws (`laws`: skyhook,
//! groundhook, hybrid, on-off skyhook, active skyhook, LQR state feedback), a law at chosen
//! stations of a vehicle as the simulation runs it (`controller`), the LQR design on the
//! linearised model (`design`), and their numerical foundation: the continuous algebraic
//! Riccati equation, the continuous Lyapunov equation and the linear-quadratic regulator.
//!
//! Conventions: the plant is `ẋ = A x + B u`, the cost `J = ∫₀^∞ (xᵀQx + uᵀRu + 2xᵀNu) dt`,
//! the feedback `u = -K x` with `K = R⁻¹(BᵀX + Nᵀ)` and `X` the stabilising solution of
//! `AᵀX + XA - (XB + N) R⁻¹ (BᵀX + Nᵀ) + Q = 0` (the same as SciPy's
//! `solve_continuous_are(a, b, q, r, s=N)` and MATLAB's `care`/`lqr`). Units are the
//! caller's; time in s makes eigenvalues 1/s.
//!
//! ```
//! use nalgebra::DMatrix;
//! use trackride_control::{Plant, QuadraticCost, lqr};
//! // a mass on a spring, pushed by a force: x = [position m, velocity m/s], u in N
//! let plant = Plant::new(
//!     DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -4.0, 0.0]),
//!     DMatrix::from_row_slice(2, 1, &[0.0, 1.0]),
//! )?;
//! let cost = QuadraticCost::new(DMatrix::identity(2, 2), DMatrix::identity(1, 1))?;
//! let design = lqr(&plant, &cost)?;
//! assert!(design.closed_loop_eigenvalues.iter().all(|l| l.re < 0.0));
//! # Ok::<(), trackride_control::ControlError>(())
//! ```

pub mod controller;
mod cost;
pub mod design;
mod error;
pub mod laws;
mod lqr;
mod lyapunov;
mod matrix_checks;
mod plant;
mod riccati;
mod schur;
mod small_sylvester;

pub use controller::{Actuators, StationController};
pub use cost::QuadraticCost;
pub use design::{LqrDesign, LqrWeights, design_lqr, release_cost};
pub use error::{ControlError, NoSolutionReason, SchurError};
pub use lqr::{LqrSolution, cost_matrix, lqr};
pub use lyapunov::solve_continuous_lyapunov;
pub use plant::Plant;
