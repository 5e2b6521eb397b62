//! The rotary damper at the arm pivot (MODEL.md §9): torque c_rot ψ̇ about the pivot, resisting
//! the arm's motion, with separate bump and rebound coefficients in N m s/rad.

use super::DamperLaw;
use super::piston_damper::Coefficients;

/// A rotary damper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RotaryDamper {
    /// c_rot, N m s/rad.
    pub coefficient_n_m_s_per_rad: Coefficients,
}

impl DamperLaw for RotaryDamper {
    fn torque_n_m(&self, _gamma: f64, psi_dot: f64) -> f64 {
        self.coefficient_n_m_s_per_rad.at(psi_dot) * psi_dot
    }
}
