//! The hydro-gas spring unit (MODEL.md §3; construction ASSUMED, since the paper's ref. [3] is
//! not available): a piston on the arm's piston line compresses a gas charged to `P_c` at full
//! rebound. Static (slow) compression is polytropic with `n_static` from the charge state,
//! ride motion polytropic with `n_ride` about the static state. Pressures in Pa, volumes m³.

use super::piston::Piston;
use super::{RideLaw, SpringLaw};

/// One hydro-gas unit.
#[derive(Clone, Debug, PartialEq)]
pub struct HydroGas {
    pub piston: Piston,
    /// A, m².
    pub piston_area_m2: f64,
    /// V_c: gas volume at full rebound, m³.
    pub gas_volume_m3: f64,
    /// P_c: gauge charging pressure at full rebound, Pa.
    pub charging_pressure_pa: f64,
    /// Atmospheric pressure, Pa absolute.
    pub atmospheric_pressure_pa: f64,
    pub n_static: f64,
    pub n_ride: f64,
}

/// Gas state about which ride motion is polytropic (the static solution).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasState {
    /// Absolute pressure, Pa.
    pub pressure_pa: f64,
    /// Volume, m³.
    pub volume_m3: f64,
}

impl HydroGas {
    /// Gas volume at arm angle γ, m³ (≤ 0 past the point the piston exhausts it).
    pub fn gas_volume_at(&self, gamma: f64) -> f64 {
        self.gas_volume_m3 - self.piston_area_m2 * self.piston.stroke_m(gamma)
    }

    /// Absolute gas pressure under slow compression from the charge state, Pa.
    pub fn static_pressure_pa(&self, gamma: f64) -> f64 {
        let v = self.gas_volume_at(gamma);
        (self.charging_pressure_pa + self.atmospheric_pressure_pa)
            * (self.gas_volume_m3 / v).powf(self.n_static)
    }

    /// Gas torque about the pivot resisting bump, T = (p - P_atm) A r(γ), N m.
    pub fn gas_torque_n_m(&self, pressure_abs_pa: f64, gamma: f64) -> f64 {
        (pressure_abs_pa - self.atmospheric_pressure_pa)
            * self.piston_area_m2
            * self.piston.moment_arm_m(gamma)
    }

    /// The gas state at arm angle γ under slow compression.
    pub fn static_state(&self, gamma: f64) -> GasState {
        GasState {
            pressure_pa: self.static_pressure_pa(gamma),
            volume_m3: self.gas_volume_at(gamma),
        }
    }

    /// The angle at which the piston would exhaust the gas volume, if any within (α, π).
    pub fn exhaust_angle_rad(&self) -> Option<f64> {
        self.piston
            .angle_at_stroke_rad(self.gas_volume_m3 / self.piston_area_m2)
    }
}

impl SpringLaw for HydroGas {
    type Ride = HydroGasRide;

    fn static_torque_n_m(&self, gamma: f64) -> Option<f64> {
        (self.gas_volume_at(gamma) > 0.0)
            .then(|| self.gas_torque_n_m(self.static_pressure_pa(gamma), gamma))
    }

    fn travel_limit_rad(&self) -> Option<f64> {
        self.exhaust_angle_rad()
    }

    fn ride(&self, rho: f64) -> HydroGasRide {
        HydroGasRide {
            unit: self.clone(),
            gas: self.static_state(rho),
        }
    }
}

/// The ride law of a hydro-gas unit about its static state: p = p_st (V_st / V)^n_ride.
#[derive(Clone, Debug, PartialEq)]
pub struct HydroGasRide {
    pub unit: HydroGas,
    pub gas: GasState,
}

impl HydroGasRide {
    /// Ride pressure, Pa absolute; None when the volume is exhausted.
    pub fn pressure_pa(&self, gamma: f64) -> Option<f64> {
        let v = self.unit.gas_volume_at(gamma);
        (v > 0.0).then(|| self.gas.pressure_pa * (self.gas.volume_m3 / v).powf(self.unit.n_ride))
    }
}

impl RideLaw for HydroGasRide {
    fn torque_n_m(&self, gamma: f64) -> Option<f64> {
        self.pressure_pa(gamma)
            .map(|p| self.unit.gas_torque_n_m(p, gamma))
    }

    fn stiffness_n_m_per_rad(&self, gamma: f64) -> Option<f64> {
        let u = &self.unit;
        let p = self.pressure_pa(gamma)?;
        let r = u.piston.moment_arm_m(gamma);
        let compressing = u.piston.stroke_m(gamma) > 0.0;
        // dp/dγ = n p A r / V inside the travel; the stroke is clamped below full rebound
        let dp = if compressing {
            u.n_ride * p * u.piston_area_m2 * r / u.gas_volume_at(gamma)
        } else {
            0.0
        };
        let dr = match u.piston.kinematics {
            super::Kinematics::Lever => u.piston.lever_arm_m * gamma.cos(),
            super::Kinematics::ConstantArm => 0.0,
        };
        Some(u.piston_area_m2 * (dp * r + (p - u.atmospheric_pressure_pa) * dr))
    }

    /// U(V) with dU/dγ = (p - P_atm) A r(γ): U = p_st V_st^n V^(1-n) / (n - 1) + P_atm V, or
    /// -p_st V_st ln V + P_atm V for n = 1. Below full rebound the stroke is clamped, so the
    /// torque there has no potential: exact inside the travel only.
    fn potential_j(&self, gamma: f64) -> f64 {
        let u = &self.unit;
        let v = u.gas_volume_at(gamma);
        let (p0, v0, n) = (self.gas.pressure_pa, self.gas.volume_m3, u.n_ride);
        let gas = if (n - 1.0).abs() < 1e-12 {
            -p0 * v0 * v.ln()
        } else {
            p0 * v0.powf(n) * v.powf(1.0 - n) / (n - 1.0)
        };
        gas + u.atmospheric_pressure_pa * v
    }

    fn gauge_pressure_pa(&self, gamma: f64) -> Option<f64> {
        self.pressure_pa(gamma)
            .map(|p| p - self.unit.atmospheric_pressure_pa)
    }
}

#[cfg(test)]
mod tests {
    use super::super::Kinematics;
    use super::*;

    pub(crate) fn unit() -> HydroGas {
        HydroGas {
            piston: Piston {
                kinematics: Kinematics::Lever,
                lever_arm_m: 0.137,
                rebound_angle_rad: 32f64.to_radians(),
            },
            piston_area_m2: 0.0115,
            gas_volume_m3: 1.33e-3,
            charging_pressure_pa: 85e5,
            atmospheric_pressure_pa: 1.013e5,
            n_static: 1.0,
            n_ride: 1.4,
        }
    }

    #[test]
    fn charge_state_at_full_rebound_and_boyle_law() {
        let u = unit();
        let a = u.piston.rebound_angle_rad;
        assert!((u.static_pressure_pa(a) - (85e5 + 1.013e5)).abs() < 1e-6);
        let g = 60f64.to_radians();
        let pv = u.static_pressure_pa(g) * u.gas_volume_at(g);
        assert!((pv / ((85e5 + 1.013e5) * 1.33e-3) - 1.0).abs() < 1e-12);
        // below full rebound the gas stays at its charge state
        assert_eq!(u.gas_volume_at(a - 0.1), u.gas_volume_m3);
    }

    #[test]
    fn ride_law_passes_through_the_static_state_and_is_stiffer_than_isothermal() {
        let u = unit();
        let g = 55f64.to_radians();
        let ride = u.ride(g);
        let st = ride.gas;
        assert!((ride.pressure_pa(g).unwrap() - st.pressure_pa).abs() < 1e-6);
        assert_eq!(ride.torque_n_m(g), u.static_torque_n_m(g));
        let g2 = g + 0.05;
        assert!(
            ride.pressure_pa(g2).unwrap() > st.pressure_pa * st.volume_m3 / u.gas_volume_at(g2)
        );
    }

    #[test]
    fn stiffness_and_potential_are_the_derivative_and_integral_of_the_torque() {
        for kinematics in [Kinematics::Lever, Kinematics::ConstantArm] {
            let mut u = unit();
            u.piston.kinematics = kinematics;
            let ride = u.ride(55f64.to_radians());
            for g_deg in [40.0, 55.0, 70.0] {
                let g: f64 = f64::to_radians(g_deg);
                let h = 1e-6;
                let t = |x: f64| ride.torque_n_m(x).unwrap();
                let fd = (t(g + h) - t(g - h)) / (2.0 * h);
                let k = ride.stiffness_n_m_per_rad(g).unwrap();
                assert!(
                    (fd / k - 1.0).abs() < 1e-6,
                    "{kinematics:?} {g_deg}°: {fd} vs {k}"
                );
                let du = (ride.potential_j(g + h) - ride.potential_j(g - h)) / (2.0 * h);
                assert!((du / t(g) - 1.0).abs() < 1e-5, "{du} vs {}", t(g));
            }
        }
    }

    #[test]
    fn exhaust_angle_empties_the_gas() {
        let u = unit();
        let g = u.exhaust_angle_rad().unwrap();
        assert!(u.gas_volume_at(g).abs() < 1e-15);
        assert!(u.ride(1.0).pressure_pa(g + 1e-3).is_none());
        assert!(u.static_torque_n_m(g + 1e-3).is_none());
    }
}
