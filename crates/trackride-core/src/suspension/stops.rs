//! Rebound and bump stops between arm and hull (MODEL.md §3, ASSUMED linear): the rebound
//! stop engages below the full-rebound angle α, the bump stop above γ_bump.

/// The end stops of one station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stops {
    /// α: full rebound, rad.
    pub rebound_angle_rad: f64,
    /// γ_bump, rad.
    pub bump_angle_rad: f64,
    /// Stiffness about the pivot, N m/rad.
    pub stiffness_n_m_per_rad: f64,
}

impl Stops {
    /// Stop torque about the pivot in the +γ sense: +k (α - γ) below α, -k (γ - γ_bump) above
    /// γ_bump, N m.
    pub fn torque_n_m(&self, gamma: f64) -> f64 {
        if gamma < self.rebound_angle_rad {
            self.stiffness_n_m_per_rad * (self.rebound_angle_rad - gamma)
        } else if gamma > self.bump_angle_rad {
            -self.stiffness_n_m_per_rad * (gamma - self.bump_angle_rad)
        } else {
            0.0
        }
    }

    /// Potential energy of the stops, J (dU/dγ = -torque).
    pub fn potential_j(&self, gamma: f64) -> f64 {
        let over =
            (self.rebound_angle_rad - gamma).max(0.0) + (gamma - self.bump_angle_rad).max(0.0);
        0.5 * self.stiffness_n_m_per_rad * over * over
    }

    pub fn on_rebound(&self, gamma: f64) -> bool {
        gamma < self.rebound_angle_rad
    }

    pub fn on_bump(&self, gamma: f64) -> bool {
        gamma > self.bump_angle_rad
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stops_push_back_into_the_travel_and_store_their_work() {
        let s = Stops {
            rebound_angle_rad: 0.5,
            bump_angle_rad: 1.3,
            stiffness_n_m_per_rad: 2e6,
        };
        assert!(s.torque_n_m(0.49) > 0.0 && s.torque_n_m(1.31) < 0.0);
        assert_eq!(s.torque_n_m(1.0), 0.0);
        for g in [0.3, 0.45, 1.0, 1.35, 1.5] {
            let h = 1e-6;
            let fd = (s.potential_j(g + h) - s.potential_j(g - h)) / (2.0 * h);
            assert!((fd + s.torque_n_m(g)).abs() < 1e-3, "{g}");
        }
    }
}
