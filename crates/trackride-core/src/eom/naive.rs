//! The generic evaluation, and the benchmark's baseline: the same equations of motion
//! (MODEL.md §4, §9, §11; paper eqs. 1-17) with every force from the law objects of
//! `suspension` (`RideLaw`, `DamperLaw`, `Stops`), assembled as the full (3 + 2n)² system
//! `A q̈ = f` in heap-allocated matrices on every call and solved by a general dense LU with
//! partial pivoting, with the standard library's elementary functions. It defines what the
//! fast evaluation computes (the tests hold the two together) and measures what the arrow
//! solve, the coefficient tables and the inlined elementary functions buy.

use super::{Excitation, GasExhausted, Model, StationRecords, StationState};
use crate::suspension::{DamperLaw, RideLaw};

/// q̈ of `Model::accelerations`, computed the generic way.
pub fn accelerations(
    model: &Model,
    y: &[f64],
    input: &Excitation,
    qdd: &mut [f64],
    out: &mut StationRecords,
) -> Result<(), GasExhausted> {
    let dof = model.layout.dof();
    let (x, th, ph) = (y[0], y[1], y[2]);
    let thd = y[dof + 1];
    let mut a = vec![vec![0.0; dof]; dof];
    let mut rhs = vec![0.0; dof];
    a[0][0] = model.hull_mass_kg;
    a[1][1] = model.pitch_inertia;
    a[2][2] = model.roll_inertia;
    // forward acceleration: + M_tot h_cg a_x in the pitch balance (MODEL.md §11)
    rhs[1] -= model.pitch_load_kg_m * input.longitudinal_acc_m_s2;
    for (k, (c, law)) in model.stations.iter().zip(&model.laws).enumerate() {
        let (psi, psid) = (y[3 + k], y[dof + 3 + k]);
        let gamma = c.rho + psi;
        let (s, cc) = (c.arm_m * gamma.sin(), c.arm_m * gamma.cos());
        let (d, b, m) = (c.ahead_m - s, c.lateral_m, c.mass_kg);
        // wheel-centre acceleration Ẍ_w = [1, -D, b]·u + C θ ψ̈ + xw0 (MODEL.md §2)
        let xw0 = 2.0 * cc * psid * thd - s * psid * psid * th;
        // a_k = Ẍ_w + Ẍ_ψ, Ẍ_ψ = S ψ̈ + C ψ̇²; Ÿ_ψ = C ψ̈ - S ψ̇²
        let a0 = xw0 + cc * psid * psid;
        let e = cc * th + s;
        let l_psi = cc + c.below_m;
        let f_raw = c.pad_n_per_m * (x - d * th + b * ph + c.arm_cos_rho_m - cc - input.road_m[k]);
        let lifted = model.lift_off && f_raw > c.static_load_n;
        let f = if lifted { c.static_load_n } else { f_raw };
        let spring = law.spring.torque_n_m(gamma).ok_or(GasExhausted {
            station: k,
            arm_angle_rad: gamma,
        })?;
        // the passive damper, or a semi-active one in its place, and an active force
        // (MODEL.md §10)
        let control = input.actuation;
        let damper = match control.and_then(|a| a.damping(k)) {
            Some(c_vert) => c_vert * s * s * psid,
            None => law.damper.torque_n_m(gamma, psid),
        };
        let force = control.map_or(0.0, |a| a.force(k));
        let q_k = spring - c.static_net_load_n * s + damper + force * s
            - law.stops.torque_n_m(gamma)
            + f * s;
        let j = 3 + k;
        // bounce: M Ẍ + Σ (m a_k + F_k) = 0
        a[0][0] += m;
        a[0][1] -= m * d;
        a[0][2] += m * b;
        a[0][j] += m * e;
        rhs[0] -= m * a0 + f;
        // pitch: I θ̈ + Σ (-m a_k D + m Ÿ_ψ L_ψ - F D) = 0
        a[1][0] -= m * d;
        a[1][1] += m * d * d;
        a[1][2] -= m * d * b;
        a[1][j] += -m * d * e + m * l_psi * cc;
        rhs[1] -= -m * d * a0 - m * l_psi * s * psid * psid - f * d;
        // roll: J ϕ̈ + Σ (m a_k b + F b) = 0
        a[2][0] += m * b;
        a[2][1] -= m * b * d;
        a[2][2] += m * b * b;
        a[2][j] += m * b * e;
        rhs[2] -= m * b * a0 + f * b;
        // arm k: m L² ψ̈ + m Ẍ_w S + Q_k = 0
        a[j][0] = m * s;
        a[j][1] = -m * s * d;
        a[j][2] = m * s * b;
        a[j][j] = m * c.arm_m * c.arm_m + m * s * cc * th;
        rhs[j] = -m * s * xw0 - q_k;
        out.set(
            k,
            StationState {
                arm_angle_rad: gamma,
                contact_force_n: c.static_load_n - f,
                gas_gauge_pressure_pa: law.spring.gauge_pressure_pa(gamma).unwrap_or(0.0),
                spring_torque_n_m: spring,
                damper_power_w: damper * psid,
                applied_damping_n_s_per_m: control.and_then(|a| a.damping(k)).unwrap_or(0.0),
                actuator_force_n: force,
                actuator_power_w: -force * s * psid,
                on_rebound_stop: law.stops.on_rebound(gamma),
                on_bump_stop: law.stops.on_bump(gamma),
                lifted_off: lifted,
            },
        );
    }
    let u = lu_solve(a, rhs);
    qdd.copy_from_slice(&u);
    Ok(())
}

/// Gaussian elimination with partial pivoting (Golub & Van Loan, alg. 3.4.1), in place.
fn lu_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))
            .unwrap_or(col);
        a.swap(col, pivot);
        b.swap(col, pivot);
        for row in col + 1..n {
            let l = a[row][col] / a[col][col];
            let (top, bottom) = a.split_at_mut(row);
            for (x, p) in bottom[0][col..].iter_mut().zip(&top[col][col..]) {
                *x -= l * p;
            }
            b[row] -= l * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for row in (0..n).rev() {
        let tail: f64 = (row + 1..n).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - tail) / a[row][row];
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lu_solves_a_system_that_needs_pivoting() {
        let a = vec![
            vec![0.0, 2.0, 1.0],
            vec![1.0, 1.0, 0.0],
            vec![3.0, 0.0, 1.0],
        ];
        let x_true = [1.0, -2.0, 0.5];
        let b: Vec<f64> = a
            .iter()
            .map(|r| r.iter().zip(&x_true).map(|(p, q)| p * q).sum())
            .collect();
        let x = lu_solve(a, b);
        for i in 0..3 {
            assert!((x[i] - x_true[i]).abs() < 1e-14, "{x:?}");
        }
    }
}
