//! The viscous damper along the piston line (paper Table 1: c; MODEL.md §3, §9): piston velocity
//! ẋ = r(γ) ψ̇, force c ẋ, torque about the pivot c r(γ)² ψ̇, resisting the arm's motion.
//! Separate bump (ψ̇ > 0) and rebound (ψ̇ < 0) coefficients, N s/m along the piston.

use super::DamperLaw;
use super::piston::Piston;

/// A damper coefficient for each direction of the arm's motion; 0 is no damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Coefficients {
    /// While the wheel rises relative to the hull (ψ̇ > 0).
    pub bump: f64,
    /// While it falls (ψ̇ < 0).
    pub rebound: f64,
}

impl Coefficients {
    /// The same coefficient both ways.
    pub fn symmetric(c: f64) -> Self {
        Coefficients {
            bump: c,
            rebound: c,
        }
    }

    /// The coefficient acting at arm rate ψ̇ (the rebound one at rest, where it multiplies 0).
    pub fn at(&self, psi_dot: f64) -> f64 {
        if psi_dot > 0.0 {
            self.bump
        } else {
            self.rebound
        }
    }
}

/// A piston damper.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PistonDamper {
    pub piston: Piston,
    /// c, N s/m along the piston.
    pub coefficient_n_s_per_m: Coefficients,
}

impl DamperLaw for PistonDamper {
    fn torque_n_m(&self, gamma: f64, psi_dot: f64) -> f64 {
        let r = self.piston.moment_arm_m(gamma);
        self.coefficient_n_s_per_m.at(psi_dot) * r * r * psi_dot
    }
}
