//! LQR design on the linearised model (MODEL.md §10): the equations about static equilibrium
//! (the linearisation `trackride modes` uses) with active forces at chosen stations as
//! inputs, and a cost on the driver's vertical acceleration, every station's suspension travel
//! and the forces,
//!
//!   J = ∫ (w_a a_d² + w_s Σ_k (L sin ρ_k ψ_k)² + w_u Σ_j F_j²) dt,
//!
//! with a_d = c x + d u the driver's acceleration (it depends on the forces directly) and
//! L sin ρ_k ψ_k the wheel's rise relative to the hull. The gain gives F = -K x.

use crate::laws::LqrFeedback;
use crate::{ControlError, LqrSolution, Plant, QuadraticCost, cost_matrix, lqr};
use nalgebra::{DMatrix, DVector};
use serde::Serialize;
use trackride_core::{Formulation, Prepared};
use trackride_linear::{
    LinearError, LinearisationParameters, ModalAnalysis, ModalInertia, actuator_inputs, linearise,
    modal_analysis,
};

/// The weights of the LQR cost.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LqrWeights {
    /// w_a, per (m/s²)² of driver acceleration.
    pub driver_acc: f64,
    /// w_s, per m² of each station's wheel travel relative to the hull.
    pub travel: f64,
    /// w_u, per N² of each actuator force.
    pub force: f64,
}

impl Default for LqrWeights {
    /// Bryson's rule: 1 m/s² of driver acceleration, 0.1 m of travel and 20 kN of force cost
    /// alike.
    fn default() -> Self {
        LqrWeights {
            driver_acc: 1.0,
            travel: 1.0 / (0.1 * 0.1),
            force: 1.0 / (2.0e4 * 2.0e4),
        }
    }
}

/// Why a design failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DesignError {
    #[error("the linear model: {0}")]
    Linear(#[from] LinearError),
    #[error("the Riccati equation: {0}")]
    Riccati(#[from] ControlError),
}

/// A finished design.
#[derive(Clone, Debug)]
pub struct LqrDesign {
    /// The feedback for the non-linear run (rows of stations without an actuator are zero).
    pub feedback: LqrFeedback,
    pub solution: LqrSolution,
    /// The linear model's modes with the feedback.
    pub closed_loop: ModalAnalysis,
    /// The linear model's modes without it (the passive vehicle).
    pub open_loop: ModalAnalysis,
    /// The controlled stations' indices, in the order of the gain's rows in `solution`.
    pub stations: Vec<usize>,
    /// The cost matrices of the design and of the passive vehicle (K = 0): x0ᵀ X x0 is the
    /// cost of a release from x0.
    pub cost_with_feedback: DMatrix<f64>,
    pub cost_passive: DMatrix<f64>,
}

/// Design the regulator for forces at `stations` of the vehicle `prepared` whose equations
/// are `f` (the paper's or the multibody ones).
pub fn design_lqr(
    f: &dyn Formulation,
    prepared: &Prepared,
    stations: &[usize],
    w: &LqrWeights,
) -> Result<LqrDesign, DesignError> {
    let lin = linearise(f, &LinearisationParameters::default())?;
    let (b, d) = actuator_inputs(f, stations)?;
    let dof = lin.dof();
    let n_states = 2 * dof;
    let m = stations.len();
    let c = lin.driver_state.transpose(); // 1 × states
    let mut q = &c.transpose() * &c * w.driver_acc;
    for (k, s) in prepared.statics.stations.iter().enumerate() {
        let lever = prepared.vehicle.stations[k].arm_length_m * s.arm_angle_rad.sin();
        q[(3 + k, 3 + k)] += w.travel * lever * lever;
    }
    let dt = DMatrix::from_column_slice(1, m, d.as_slice());
    let r = DMatrix::identity(m, m) * w.force + dt.transpose() * &dt * w.driver_acc;
    let n = c.transpose() * &dt * w.driver_acc;
    let plant = Plant::new(lin.state_matrix.clone(), b.clone())?;
    let cost = QuadraticCost::with_cross_term(q, r, n)?;
    let solution = lqr(&plant, &cost)?;
    let cost_passive = cost_matrix(&plant, &cost, &DMatrix::zeros(m, n_states))?;
    let mut gain = DMatrix::zeros(prepared.vehicle.stations.len(), n_states);
    for (j, &k) in stations.iter().enumerate() {
        gain.row_mut(k).copy_from(&solution.gain.row(j));
    }
    let inertia = ModalInertia::of_vehicle(&prepared.vehicle, &prepared.model.static_arm_angles());
    let open_loop = modal_analysis(&lin, &inertia)?;
    let mut closed = lin.clone();
    closed.state_matrix = &lin.state_matrix - &b * &solution.gain;
    let closed_loop = modal_analysis(&closed, &inertia)?;
    Ok(LqrDesign {
        feedback: LqrFeedback { gain },
        cost_with_feedback: solution.riccati.clone(),
        solution,
        closed_loop,
        open_loop,
        stations: stations.to_vec(),
        cost_passive,
    })
}

/// The cost x0ᵀ X x0 of a release from `x0` for the cost matrix `x`.
pub fn release_cost(x: &DMatrix<f64>, x0: &DVector<f64>) -> f64 {
    (x0.transpose() * x * x0)[(0, 0)]
}
