//! The force laws acting between hull and arm at each station (MODEL.md §3, §9): a spring unit
//! (`hydro_gas`, `torsion_bar`), a damper (`piston_damper`, `rotary_damper`) and the end stops
//! (`stops`). Angles are total arm angles γ from the downward vertical, rad, +γ bump; torques
//! about the pivot in N m.
//!
//! Every law is an object implementing `SpringLaw` (with its `RideLaw`) or `DamperLaw`; the
//! statics, the generic equations of motion (`eom::naive`), the multibody model, the energy
//! accounting and the linearisation all go through these traits. The fast evaluation
//! (`eom`) holds the same laws as coefficient tables, tested against them. A new kind is a new
//! module here plus a variant of `Spring`/`RideSpring` or `Damper` (the registration below).

mod hydro_gas;
mod piston;
mod piston_damper;
mod rotary_damper;
mod stops;
mod torsion_bar;

pub use hydro_gas::{GasState, HydroGas, HydroGasRide};
pub use piston::{Kinematics, Piston};
pub use piston_damper::{Coefficients, PistonDamper};
pub use rotary_damper::RotaryDamper;
pub use stops::Stops;
pub use torsion_bar::TorsionBar;

/// A spring unit as built: its law under slow loading (statics) and the ride law about the
/// static state. Torques resist bump: the arm equation (MODEL.md §4) carries `+ T`.
pub trait SpringLaw {
    type Ride: RideLaw;
    /// The torque under slow loading at arm angle γ (MODEL.md §5), N m; None where the unit
    /// cannot go (a gas volume exhausted).
    fn static_torque_n_m(&self, gamma: f64) -> Option<f64>;
    /// The largest arm angle the unit allows (a gas volume exhausted there), rad.
    fn travel_limit_rad(&self) -> Option<f64>;
    /// The ride law about the static arm angle ρ.
    fn ride(&self, rho: f64) -> Self::Ride;
}

/// A spring unit's law in ride motion.
pub trait RideLaw {
    /// Torque resisting bump, N m; None where the unit cannot go.
    fn torque_n_m(&self, gamma: f64) -> Option<f64>;
    /// dT/dγ, N m/rad (the linear stiffness about γ).
    fn stiffness_n_m_per_rad(&self, gamma: f64) -> Option<f64>;
    /// Stored energy U with dU/dγ = T, J (up to a constant).
    fn potential_j(&self, gamma: f64) -> f64;
    /// Gas pressure above atmospheric, Pa, for units that have a gas.
    fn gauge_pressure_pa(&self, gamma: f64) -> Option<f64>;
}

/// A damper: its torque resisting the arm's motion, N m, at arm angle γ and rate ψ̇ (rad/s).
pub trait DamperLaw {
    fn torque_n_m(&self, gamma: f64, psi_dot: f64) -> f64;
    /// Power dissipated, W (never negative).
    fn power_w(&self, gamma: f64, psi_dot: f64) -> f64 {
        self.torque_n_m(gamma, psi_dot) * psi_dot
    }
}

/// The spring unit kinds (registration: one variant per kind module).
#[derive(Clone, Debug, PartialEq)]
pub enum Spring {
    HydroGas(HydroGas),
    TorsionBar(TorsionBar),
}

/// The ride laws of the spring unit kinds.
#[derive(Clone, Debug, PartialEq)]
pub enum RideSpring {
    HydroGas(HydroGasRide),
    TorsionBar(TorsionBar),
}

impl Spring {
    /// The kind's name in vehicle files ("hydro-gas", "torsion-bar").
    pub fn kind(&self) -> &'static str {
        match self {
            Spring::HydroGas(_) => "hydro-gas",
            Spring::TorsionBar(_) => "torsion-bar",
        }
    }

    pub fn as_hydro_gas(&self) -> Option<&HydroGas> {
        match self {
            Spring::HydroGas(u) => Some(u),
            _ => None,
        }
    }
}

impl SpringLaw for Spring {
    type Ride = RideSpring;
    fn static_torque_n_m(&self, gamma: f64) -> Option<f64> {
        match self {
            Spring::HydroGas(u) => u.static_torque_n_m(gamma),
            Spring::TorsionBar(u) => u.static_torque_n_m(gamma),
        }
    }
    fn travel_limit_rad(&self) -> Option<f64> {
        match self {
            Spring::HydroGas(u) => u.travel_limit_rad(),
            Spring::TorsionBar(u) => u.travel_limit_rad(),
        }
    }
    fn ride(&self, rho: f64) -> RideSpring {
        match self {
            Spring::HydroGas(u) => RideSpring::HydroGas(u.ride(rho)),
            Spring::TorsionBar(u) => RideSpring::TorsionBar(u.ride(rho)),
        }
    }
}

impl RideLaw for RideSpring {
    fn torque_n_m(&self, gamma: f64) -> Option<f64> {
        match self {
            RideSpring::HydroGas(r) => r.torque_n_m(gamma),
            RideSpring::TorsionBar(r) => RideLaw::torque_n_m(r, gamma),
        }
    }
    fn stiffness_n_m_per_rad(&self, gamma: f64) -> Option<f64> {
        match self {
            RideSpring::HydroGas(r) => r.stiffness_n_m_per_rad(gamma),
            RideSpring::TorsionBar(r) => r.stiffness_n_m_per_rad(gamma),
        }
    }
    fn potential_j(&self, gamma: f64) -> f64 {
        match self {
            RideSpring::HydroGas(r) => r.potential_j(gamma),
            RideSpring::TorsionBar(r) => r.potential_j(gamma),
        }
    }
    fn gauge_pressure_pa(&self, gamma: f64) -> Option<f64> {
        match self {
            RideSpring::HydroGas(r) => r.gauge_pressure_pa(gamma),
            RideSpring::TorsionBar(r) => r.gauge_pressure_pa(gamma),
        }
    }
}

/// The damper kinds (registration: one variant per kind module).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Damper {
    Piston(PistonDamper),
    Rotary(RotaryDamper),
}

impl Damper {
    /// The kind's name in vehicle files ("piston", "rotary").
    pub fn kind(&self) -> &'static str {
        match self {
            Damper::Piston(_) => "piston",
            Damper::Rotary(_) => "rotary",
        }
    }

    /// The vertical-equivalent coefficient at the wheel, c_vert = τ_d / ((L sin γ)² ψ̇), N s/m
    /// (MODEL.md §9), for the direction of ψ̇.
    pub fn vertical_coefficient_n_s_per_m(&self, gamma: f64, psi_dot: f64, arm_m: f64) -> f64 {
        let s = arm_m * gamma.sin();
        match self {
            Damper::Piston(d) => {
                let r = d.piston.moment_arm_m(gamma);
                d.coefficient_n_s_per_m.at(psi_dot) * (r / s) * (r / s)
            }
            Damper::Rotary(d) => d.coefficient_n_m_s_per_rad.at(psi_dot) / (s * s),
        }
    }

    /// Whether the damper has no effect (zero coefficients both ways).
    pub fn is_none(&self) -> bool {
        let c = match self {
            Damper::Piston(d) => d.coefficient_n_s_per_m,
            Damper::Rotary(d) => d.coefficient_n_m_s_per_rad,
        };
        c.bump == 0.0 && c.rebound == 0.0
    }
}

impl DamperLaw for Damper {
    fn torque_n_m(&self, gamma: f64, psi_dot: f64) -> f64 {
        match self {
            Damper::Piston(d) => d.torque_n_m(gamma, psi_dot),
            Damper::Rotary(d) => d.torque_n_m(gamma, psi_dot),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn piston() -> Piston {
        Piston {
            kinematics: Kinematics::Lever,
            lever_arm_m: 0.137,
            rebound_angle_rad: 0.55,
        }
    }

    #[test]
    fn dampers_dissipate_with_their_own_coefficient_each_way() {
        let c = Coefficients {
            bump: 3e5,
            rebound: 6e5,
        };
        for d in [
            Damper::Piston(PistonDamper {
                piston: piston(),
                coefficient_n_s_per_m: c,
            }),
            Damper::Rotary(RotaryDamper {
                coefficient_n_m_s_per_rad: c,
            }),
        ] {
            let g = 1.0;
            for w in [-2.0, -0.1, 0.0, 0.1, 2.0] {
                assert!(d.power_w(g, w) >= 0.0);
            }
            assert_eq!(d.torque_n_m(g, 0.0), 0.0);
            // rebound twice as stiff as bump
            assert!((d.torque_n_m(g, -1.0) / d.torque_n_m(g, 1.0) + 2.0).abs() < 1e-12);
            // the vertical-equivalent coefficient gives back the torque (MODEL.md §9)
            let (l, w) = (0.55, 0.8);
            let s = l * f64::sin(g);
            let cv = d.vertical_coefficient_n_s_per_m(g, w, l);
            assert!((cv * s * s * w / d.torque_n_m(g, w) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn lever_kinematics_gives_c_l0_squared_over_l_squared() {
        let d = Damper::Piston(PistonDamper {
            piston: piston(),
            coefficient_n_s_per_m: Coefficients::symmetric(4e5),
        });
        let cv = d.vertical_coefficient_n_s_per_m(1.1, 0.3, 0.55);
        assert!((cv - 4e5 * (0.137f64 / 0.55).powi(2)).abs() < 1e-6);
    }
}
