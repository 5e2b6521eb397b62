//! The torsion-bar spring (MODEL.md §9): an elastic bar between hull and arm, the same law at
//! rest and in ride, T(γ) = k_tb (γ - γ_free), resisting bump (the convention of the gas
//! torque of §3: the arm equation carries + T). `γ_free` is the arm angle at which the bar
//! carries no torque; γ_free < α is a bar preloaded at full rebound (the usual design).

use super::{RideLaw, SpringLaw};

/// One torsion bar.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TorsionBar {
    /// k_tb, N m/rad.
    pub rate_n_m_per_rad: f64,
    /// γ_free, rad.
    pub free_angle_rad: f64,
}

impl TorsionBar {
    pub fn torque_n_m(&self, gamma: f64) -> f64 {
        self.rate_n_m_per_rad * (gamma - self.free_angle_rad)
    }
}

impl SpringLaw for TorsionBar {
    type Ride = TorsionBar;

    fn static_torque_n_m(&self, gamma: f64) -> Option<f64> {
        Some(self.torque_n_m(gamma))
    }

    fn travel_limit_rad(&self) -> Option<f64> {
        None
    }

    fn ride(&self, _rho: f64) -> TorsionBar {
        *self
    }
}

impl RideLaw for TorsionBar {
    fn torque_n_m(&self, gamma: f64) -> Option<f64> {
        Some(TorsionBar::torque_n_m(self, gamma))
    }

    fn stiffness_n_m_per_rad(&self, _gamma: f64) -> Option<f64> {
        Some(self.rate_n_m_per_rad)
    }

    /// ½ k_tb (γ - γ_free)², J.
    fn potential_j(&self, gamma: f64) -> f64 {
        let twist = gamma - self.free_angle_rad;
        0.5 * self.rate_n_m_per_rad * twist * twist
    }

    fn gauge_pressure_pa(&self, _gamma: f64) -> Option<f64> {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_bar_resists_twist_from_its_free_angle() {
        let bar = TorsionBar {
            rate_n_m_per_rad: 2.5e4,
            free_angle_rad: 60f64.to_radians(),
        };
        assert_eq!(bar.torque_n_m(bar.free_angle_rad), 0.0);
        // wound up in bump it pushes the wheel down (resists bump), and the other way
        assert!(bar.torque_n_m(1.2) > 0.0 && bar.torque_n_m(0.9) < 0.0);
        let h = 1e-6;
        let g = 1.1;
        let du = (bar.potential_j(g + h) - bar.potential_j(g - h)) / (2.0 * h);
        assert!((du - bar.torque_n_m(g)).abs() < 1e-4);
        assert_eq!(bar.ride(1.0), bar);
    }
}
