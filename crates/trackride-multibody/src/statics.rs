//! The multibody formulation's own static equilibrium on flat ground: the 17 generalised
//! forces at rest (docs/MULTIBODY.md §6) driven to zero by Newton's method with a
//! central-difference Jacobian and a backtracking line search. The start is built from the
//! vehicle alone (an even load share per wheel), not from the paper formulation's solution.

use super::{Law, MultibodyModel};
use crate::error::MultibodyError;
use nalgebra::{DMatrix, DVector};
use trackride_core::eom::{Excitation, StationRecords};
use trackride_core::suspension::{GasState, SpringLaw};
use trackride_core::vehicle::Layout;

/// The multibody model at rest.
#[derive(Clone, Debug, PartialEq)]
pub struct MultibodyStatics {
    /// CG height above the level at which the pads just touch, m.
    pub heave_m: f64,
    /// Pitch, rad, nose-down positive.
    pub pitch_rad: f64,
    /// Roll, rad, left side up positive.
    pub roll_rad: f64,
    /// γ_k, rad.
    pub arm_angle_rad: Vec<f64>,
    /// Pad contact forces, N.
    pub wheel_load_n: Vec<f64>,
    /// Gas state of each hydro-gas unit (the ride-law reference).
    pub gas: Vec<Option<GasState>>,
    /// Largest residual relative to the weight (forces in N, moments in N m over 1 m).
    pub residual_relative: f64,
    pub newton_iterations: usize,
}

impl MultibodyStatics {
    /// Before the solve: every quantity zero.
    pub(super) fn unsolved(layout: Layout) -> Self {
        let n = layout.count();
        MultibodyStatics {
            heave_m: 0.0,
            pitch_rad: 0.0,
            roll_rad: 0.0,
            arm_angle_rad: vec![0.0; n],
            wheel_load_n: vec![0.0; n],
            gas: vec![None; n],
            residual_relative: f64::INFINITY,
            newton_iterations: 0,
        }
    }
}

/// Converged when every generalised force is below this fraction of the weight.
const TOLERANCE: f64 = 1e-11;
/// Jacobian step, m and rad.
const STEP: f64 = 1e-7;

fn max_norm(r: &[f64], scale: f64) -> f64 {
    r.iter().fold(0.0_f64, |a, x| a.max(x.abs())) / scale
}

/// Arm angle in balance for a level hull at CG height z (the pad load following the wheel),
/// by bisection over the travel: the Newton start for station k.
fn start_angle(model: &MultibodyModel, k: usize, z: f64) -> f64 {
    let s = &model.stations[k];
    let f = |g: f64| {
        let (w, _, _) = s.geometry.wheel(g);
        let pad = (s.pad_n_per_m * -(z + w.z)).max(0.0);
        s.spring.static_torque_n_m(g).unwrap_or(f64::INFINITY)
            - (pad - s.mass_kg * model.gravity_m_s2) * s.geometry.arm_m * g.sin()
    };
    let (mut lo, mut hi) = (s.stops.rebound_angle_rad, s.stops.bump_angle_rad);
    if f(lo) >= 0.0 {
        return lo;
    }
    if f(hi) <= 0.0 {
        return hi;
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Level-hull start: the CG height at which the pads carry the weight, each arm balanced.
fn start(model: &MultibodyModel, weight: f64) -> Vec<f64> {
    let pose = |z: f64| -> (Vec<f64>, f64) {
        let mut q = vec![0.0; model.dof()];
        q[0] = z;
        let mut load = 0.0;
        for k in 0..model.stations.len() {
            let s = &model.stations[k];
            let g = start_angle(model, k, z);
            q[3 + k] = g;
            load += (s.pad_n_per_m * -(z + s.geometry.wheel(g).0.z)).max(0.0);
        }
        (q, load)
    };
    let (mut lo, mut hi) = (-2.0, 2.0);
    for _ in 0..80 {
        let mid = 0.5 * (lo + hi);
        if pose(mid).1 > weight {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    pose(0.5 * (lo + hi)).0
}

fn norm2(r: &[f64], scale: f64) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>().sqrt() / scale
}

pub(super) fn solve(model: &MultibodyModel) -> Result<MultibodyStatics, MultibodyError> {
    let dof = model.dof();
    let layout = model.layout;
    let g = model.gravity_m_s2;
    let weight = g * (model.hull_mass_kg + model.stations.iter().map(|s| s.mass_kg).sum::<f64>());
    let mut q = start(model, weight);
    let exhausted = |e: trackride_core::eom::GasExhausted| {
        MultibodyError::Statics(format!(
            "the gas of station {} is exhausted at {:.1}° during the search",
            layout.id(e.station),
            e.arm_angle_rad.to_degrees()
        ))
    };
    let mut r = model.static_residuals(&q).map_err(exhausted)?;
    let mut iterations = 0;
    while max_norm(&r, weight) > TOLERANCE {
        iterations += 1;
        if iterations > 50 {
            return Err(MultibodyError::Statics(format!(
                "Newton's method did not converge (relative residual {:.2e})",
                max_norm(&r, weight)
            )));
        }
        let mut jac = DMatrix::zeros(dof, dof);
        for j in 0..dof {
            let mut qp = q.clone();
            qp[j] += STEP;
            let rp = model.static_residuals(&qp).map_err(exhausted)?;
            qp[j] = q[j] - STEP;
            let rm = model.static_residuals(&qp).map_err(exhausted)?;
            for i in 0..dof {
                jac[(i, j)] = (rp[i] - rm[i]) / (2.0 * STEP);
            }
        }
        let dq = jac
            .lu()
            .solve(&DVector::from_iterator(dof, r.iter().map(|x| -x)))
            .ok_or_else(|| {
                MultibodyError::Statics(
                    "singular stiffness matrix: the hull is not supported".into(),
                )
            })?;
        let mut lambda = 1.0;
        loop {
            let trial: Vec<f64> = (0..dof).map(|i| q[i] + lambda * dq[i]).collect();
            match model.static_residuals(&trial) {
                Ok(rt) if norm2(&rt, weight) < norm2(&r, weight) => {
                    q = trial;
                    r = rt;
                    break;
                }
                _ if lambda < 1e-6 => {
                    return Err(MultibodyError::Statics(format!(
                        "line search stalled at relative residual {:.2e}",
                        max_norm(&r, weight)
                    )));
                }
                _ => lambda *= 0.5,
            }
        }
    }
    let n = model.stations.len();
    let mut out = StationRecords::new(n);
    let road = vec![0.0; n];
    model
        .assemble(
            &q,
            &vec![0.0; dof],
            &Excitation::road(&road),
            Law::Static,
            &mut out,
        )
        .map_err(exhausted)?;
    for (k, s) in model.stations.iter().enumerate() {
        if s.stops.on_bump(q[3 + k]) {
            return Err(MultibodyError::Statics(format!(
                "station {} rests on its bump stop at {:.1}°",
                layout.id(k),
                q[3 + k].to_degrees()
            )));
        }
    }
    Ok(MultibodyStatics {
        heave_m: q[0],
        pitch_rad: q[1],
        roll_rad: q[2],
        arm_angle_rad: q[3..].to_vec(),
        wheel_load_n: out.contact_force_n().to_vec(),
        gas: model
            .stations
            .iter()
            .enumerate()
            .map(|(k, s)| s.spring.as_hydro_gas().map(|u| u.static_state(q[3 + k])))
            .collect(),
        residual_relative: max_norm(&r, weight),
        newton_iterations: iterations,
    })
}
