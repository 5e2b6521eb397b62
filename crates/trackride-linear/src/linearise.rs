//! Linearisation about static equilibrium by central finite differences of the 2 (3 + 2n)-state
//! right-hand side: ẏ ≈ A y + B z_road, a_driver ≈ c·y + d·z_road. The Jacobian is taken
//! with two steps (h and 10 h) and their agreement reported: with truncation error O(h²)
//! and round-off O(ε/h), a converged derivative changes by far less than its size.

use crate::error::{LinearError, positive};
use nalgebra::{DMatrix, DVector};
use trackride_core::control::Actuation;
use trackride_core::{Excitation, Formulation, StationRecords};

/// Numerical settings of the linearisation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearisationParameters {
    /// Central-difference step in every state (m, rad, m/s, rad/s) and road input (m).
    /// 1e-6 sits between truncation (h² ≈ 1e-12 of a unit-scale non-linearity) and round-off
    /// (ε |f| / h ≈ 1e-10 relative at the gas and pad force levels).
    pub step: f64,
}

impl Default for LinearisationParameters {
    fn default() -> Self {
        LinearisationParameters { step: 1e-6 }
    }
}

/// The linear model about static equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearisation {
    /// A = ∂ẏ/∂y, 2 (3 + 2n) square: [[0, I], [∂q̈/∂q, ∂q̈/∂q̇]].
    pub state_matrix: DMatrix<f64>,
    /// B = ∂ẏ/∂z_road, 2 (3 + 2n) × 2n.
    pub input_matrix: DMatrix<f64>,
    /// ∂a_driver/∂y.
    pub driver_state: DVector<f64>,
    /// ∂a_driver/∂z_road, 2n.
    pub driver_input: DVector<f64>,
    pub step: f64,
    /// max |J(h) - J(10 h)| / max |J(h)| over both matrices: the convergence check.
    pub step_convergence: f64,
}

impl Linearisation {
    /// Degrees of freedom, 3 + 2n.
    pub fn dof(&self) -> usize {
        self.state_matrix.nrows() / 2
    }

    /// ∂q̈/∂q, (3 + 2n) square (minus the mass-normalised stiffness, M⁻¹K = -this).
    pub fn stiffness_block(&self) -> DMatrix<f64> {
        let dof = self.dof();
        self.state_matrix.view((dof, 0), (dof, dof)).into_owned()
    }
}

/// The derivative of (q̈, a_d) at the static state: one column per perturbed input.
fn jacobians(f: &dyn Formulation, h: f64) -> Result<(DMatrix<f64>, DMatrix<f64>), LinearError> {
    let layout = f.layout();
    let (n, dof) = (layout.count(), layout.dof());
    let state = 2 * dof;
    let eval = |y: &[f64], road: &[f64]| -> Result<Vec<f64>, LinearError> {
        let mut qdd = vec![0.0; dof];
        let mut out = StationRecords::new(n);
        f.accelerations(y, &Excitation::road(road), &mut qdd, &mut out)
            .map_err(|e| {
                LinearError::Linearisation(format!(
                    "the gas of station {} is exhausted at {:.1}°",
                    layout.id(e.station),
                    e.arm_angle_rad.to_degrees()
                ))
            })?;
        let a_d = f.driver_acceleration(y, &qdd);
        qdd.push(a_d);
        Ok(qdd)
    };
    let mut ds = DMatrix::zeros(dof + 1, state);
    let mut di = DMatrix::zeros(dof + 1, n);
    let road0 = vec![0.0; n];
    let y0 = vec![0.0; state];
    for j in 0..state {
        let (mut yp, mut ym) = (y0.clone(), y0.clone());
        yp[j] = h;
        ym[j] = -h;
        let (fp, fm) = (eval(&yp, &road0)?, eval(&ym, &road0)?);
        for i in 0..=dof {
            ds[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    for j in 0..n {
        let (mut rp, mut rm) = (road0.clone(), road0.clone());
        rp[j] = h;
        rm[j] = -h;
        let (fp, fm) = (eval(&y0, &rp)?, eval(&y0, &rm)?);
        for i in 0..=dof {
            di[(i, j)] = (fp[i] - fm[i]) / (2.0 * h);
        }
    }
    Ok((ds, di))
}

fn max_abs(m: &DMatrix<f64>) -> f64 {
    m.iter().fold(0.0_f64, |a, x| a.max(x.abs()))
}

/// Linearise a formulation about its static equilibrium (y = 0, flat road).
pub fn linearise(
    f: &dyn Formulation,
    p: &LinearisationParameters,
) -> Result<Linearisation, LinearError> {
    let layout = f.layout();
    let (n, dof) = (layout.count(), layout.dof());
    let state = 2 * dof;
    let h = positive("step", p.step)?;
    if h > 1e-3 {
        return Err(LinearError::Parameter {
            field: "step",
            reason: format!(
                "{h} is too large for a derivative about equilibrium; use 1e-8 to 1e-4"
            ),
        });
    }
    let (ds, di) = jacobians(f, h)?;
    let (ds10, di10) = jacobians(f, 10.0 * h)?;
    let scale_s = max_abs(&ds.rows(0, dof).into_owned());
    let scale_i = max_abs(&di.rows(0, dof).into_owned());
    let conv_s = max_abs(&(&ds - &ds10).rows(0, dof).into_owned()) / scale_s;
    let conv_i = max_abs(&(&di - &di10).rows(0, dof).into_owned()) / scale_i;
    let mut a = DMatrix::zeros(state, state);
    for i in 0..dof {
        a[(i, dof + i)] = 1.0;
    }
    a.view_mut((dof, 0), (dof, state))
        .copy_from(&ds.rows(0, dof));
    let mut b = DMatrix::zeros(state, n);
    b.view_mut((dof, 0), (dof, n)).copy_from(&di.rows(0, dof));
    Ok(Linearisation {
        state_matrix: a,
        input_matrix: b,
        driver_state: ds.row(dof).transpose(),
        driver_input: di.row(dof).transpose(),
        step: h,
        step_convergence: conv_s.max(conv_i),
    })
}

/// How active forces at `stations` (MODEL.md §10: F_a up on the hull, down on the wheel)
/// enter the linear model about static equilibrium: `B_u` = ∂ẏ/∂F_a (2 (3 + 2n) × m, the
/// rows of the rates zero) and the driver's ∂a_driver/∂F_a (m). The model is linear in F_a
/// (the force enters the arm equations alone, times L sin γ), so a central difference of
/// 1 kN is exact to rounding.
pub fn actuator_inputs(
    f: &dyn Formulation,
    stations: &[usize],
) -> Result<(DMatrix<f64>, DVector<f64>), LinearError> {
    let layout = f.layout();
    let (n, dof) = (layout.count(), layout.dof());
    if let Some(&k) = stations.iter().find(|&&k| k >= n) {
        return Err(LinearError::Parameter {
            field: "stations",
            reason: format!("station index {k} is past the vehicle's {n} stations"),
        });
    }
    let y = vec![0.0; 2 * dof];
    let road = vec![0.0; n];
    let eval = |k: usize, force: f64| -> Result<Vec<f64>, LinearError> {
        let mut actuation = Actuation::passive(n);
        actuation.set_force(k, force);
        let input = Excitation {
            actuation: Some(&actuation),
            ..Excitation::road(&road)
        };
        let mut qdd = vec![0.0; dof];
        let mut out = StationRecords::new(n);
        f.accelerations(&y, &input, &mut qdd, &mut out)
            .map_err(|e| {
                LinearError::Linearisation(format!(
                    "the gas of station {} is exhausted at static equilibrium ({:.1}°)",
                    layout.id(e.station),
                    e.arm_angle_rad.to_degrees()
                ))
            })?;
        let a_d = f.driver_acceleration(&y, &qdd);
        qdd.push(a_d);
        Ok(qdd)
    };
    let h = 1e3;
    let mut b = DMatrix::zeros(2 * dof, stations.len());
    let mut d = DVector::zeros(stations.len());
    for (j, &k) in stations.iter().enumerate() {
        let (p, m) = (eval(k, h)?, eval(k, -h)?);
        for i in 0..dof {
            b[(dof + i, j)] = (p[i] - m[i]) / (2.0 * h);
        }
        d[j] = (p[dof] - m[dof]) / (2.0 * h);
    }
    Ok((b, d))
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::Prepared;
    use trackride_core::vehicle::VehicleSpec;

    #[test]
    fn a_bad_step_names_the_field() {
        let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
        for step in [0.0, -1e-6, f64::NAN, 0.1] {
            let e = linearise(&p.model, &LinearisationParameters { step }).unwrap_err();
            assert!(
                matches!(e, LinearError::Parameter { field: "step", .. }),
                "{e}"
            );
        }
    }

    /// A uniform rise of the road under every wheel is a rigid lift of the whole vehicle at
    /// equilibrium: B times the all-ones input equals A times the rigid-lift state
    /// (every wheel and the hull up by the same amount, arms unmoved), negated.
    #[test]
    fn a_uniform_road_rise_is_a_rigid_lift() {
        let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
        let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
        let from_road = &lin.input_matrix * DVector::from_element(14, 1.0);
        let mut lift = DVector::zeros(34);
        lift[0] = 1.0;
        let from_state = &lin.state_matrix * lift;
        let scale = from_road.amax();
        assert!(scale > 1.0);
        assert!((from_road + from_state).amax() < 1e-6 * scale);
    }

    /// An active force pulls hull and wheel apart: at rest it accelerates its own arm towards
    /// rebound (ψ̈ < 0 for F_a > 0, the wheel pushed down), the other arms only through the
    /// hull's reaction.
    #[test]
    fn an_active_force_acts_on_its_arm() {
        let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
        let (b, d) = actuator_inputs(&p.model, &[0, 9]).unwrap();
        assert_eq!((b.nrows(), b.ncols(), d.len()), (34, 2, 2));
        assert!(b.rows(0, 17).iter().all(|x| *x == 0.0));
        assert!(b[(17 + 3, 0)] < 0.0 && b[(17 + 3 + 9, 1)] < 0.0);
        assert!(b[(17 + 3 + 1, 0)].abs() < 1e-1 * b[(17 + 3, 0)].abs());
        assert!(actuator_inputs(&p.model, &[14]).is_err());
    }
}
