//! Total mechanical energy of the multibody model (docs/MULTIBODY.md §2-3): the kinetic
//! energy of the hull and the wheel masses, and the potentials of gravity, the pad springs,
//! the spring units' ride laws (gas or bar, `RideLaw::potential_j`) and the stops. With
//! damping off and the one-sided elements either off or conservative, it is a constant of the
//! motion; with damping on, it falls by the work the dampers dissipate: the energy tests.

use super::MultibodyModel;
use super::kinematics::Attitude;
use trackride_core::suspension::RideLaw;

/// Energy of one state, J. Potentials are absolute (gravity from the touch level).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Energy {
    pub kinetic_j: f64,
    pub potential_j: f64,
}

impl Energy {
    pub fn total_j(&self) -> f64 {
        self.kinetic_j + self.potential_j
    }
}

impl MultibodyModel {
    /// Energy at state `y` (deviation from static) with the terrain at `road_m` under each
    /// wheel. Below full rebound a gas unit's torque has no potential (the stroke is clamped,
    /// MODEL.md §3), so this is exact only inside the travel.
    pub fn energy(&self, y: &[f64], road_m: &[f64]) -> Energy {
        let (q, qd) = self.absolute(y);
        let att = Attitude::new(q[1], q[2], qd[1], qd[2]);
        let g = self.gravity_m_s2;
        let iw = self.inertia.component_mul(&att.omega);
        let mut kinetic = 0.5 * self.hull_mass_kg * qd[0] * qd[0] + 0.5 * att.omega.dot(&iw);
        let mut potential = self.hull_mass_kg * g * q[0];
        for (k, s) in self.stations.iter().enumerate() {
            let gamma = q[3 + k];
            let (w, dw, _) = s.geometry.wheel(gamma);
            let v = att.up * qd[0] + att.omega.cross(&w) + dw * qd[3 + k];
            kinetic += 0.5 * s.mass_kg * v.dot(&v);
            let z_w = q[0] + att.up.dot(&w);
            potential += s.mass_kg * g * z_w;
            let deflection = road_m[k] - z_w;
            if deflection > 0.0 || !self.options.lift_off {
                potential += 0.5 * s.pad_n_per_m * deflection * deflection;
            }
            potential += s.ride.potential_j(gamma);
            if self.options.stops {
                potential += s.stops.potential_j(gamma);
            }
        }
        Energy {
            kinetic_j: kinetic,
            potential_j: potential,
        }
    }
}
