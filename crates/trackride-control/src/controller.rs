//! A control law at chosen stations of a vehicle, as the simulation loop runs it
//! (`trackride_core::control::Controller`): each evaluation it takes each controlled station's
//! velocities (MODEL.md §10), asks the law for its demand, clips it (a semi-active damper to
//! [c_min, c_max], an actuator to ±F_max), passes it through the variable damper's first-order
//! lag if it has one, and commands the station.

use crate::laws::{Demand, Law, StationLaw};
use trackride_core::Prepared;
use trackride_core::control::{Actuation, Controller, StationGeometry, StationVelocities};

/// The limits and dynamics of the controlled elements.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Actuators {
    /// Semi-active damper bounds, vertical-equivalent at the wheel, N s/m.
    pub c_min_n_s_per_m: f64,
    pub c_max_n_s_per_m: f64,
    /// An active actuator's largest force, N.
    pub force_max_n: f64,
    /// τ: the first-order time constant with which the applied command follows the demand,
    /// s (0: at once).
    pub lag_s: f64,
    /// How often the controller reads the state and updates its demands, Hz, holding them in
    /// between; None: at every evaluation of the equations.
    pub update_rate_hz: Option<f64>,
}

/// A law at some stations of a vehicle.
#[derive(Clone, Debug)]
pub struct StationController {
    law: Law,
    actuators: Actuators,
    /// Each station's geometry (all stations, in station order).
    geometry: Vec<StationGeometry>,
    /// Whether each station is controlled.
    controlled: Vec<bool>,
    dof: usize,
}

impl StationController {
    /// `law` at the stations `controlled` (indices) of `vehicle`.
    pub fn new(
        law: Law,
        actuators: Actuators,
        vehicle: &Prepared,
        controlled: &[usize],
    ) -> StationController {
        let v = &vehicle.vehicle;
        let geometry = v
            .stations
            .iter()
            .zip(&vehicle.statics.stations)
            .map(|(s, ss)| StationGeometry {
                ahead_m: s.pivot_ahead_of_cg_m(&v.hull),
                lateral_m: s.lateral_offset_m,
                arm_m: s.arm_length_m,
                rho: ss.arm_angle_rad,
            })
            .collect();
        let mut mask = vec![false; v.stations.len()];
        for &k in controlled {
            mask[k] = true;
        }
        StationController {
            law,
            actuators,
            geometry,
            controlled: mask,
            dof: v.layout.dof(),
        }
    }

    pub fn law(&self) -> &Law {
        &self.law
    }

    pub fn actuators(&self) -> &Actuators {
        &self.actuators
    }

    /// The controlled stations' indices.
    pub fn stations(&self) -> impl Iterator<Item = usize> + '_ {
        (0..self.controlled.len()).filter(|&k| self.controlled[k])
    }

    /// The command before the lag, within the actuator's limits.
    fn clipped(&self, demand: Demand) -> f64 {
        let a = &self.actuators;
        match demand {
            Demand::Damping(c) => c.clamp(a.c_min_n_s_per_m, a.c_max_n_s_per_m),
            Demand::Force(f) => f.clamp(-a.force_max_n, a.force_max_n),
        }
    }

    /// The command at rest (the lag's start): the clipped demand of zero velocities.
    fn at_rest(&self) -> f64 {
        if self.law.is_active() {
            0.0
        } else {
            self.actuators.c_min_n_s_per_m
        }
    }
}

impl Controller for StationController {
    fn states(&self) -> usize {
        if self.actuators.lag_s > 0.0 {
            self.controlled.len()
        } else {
            0
        }
    }

    fn initial_states(&self, z: &mut [f64]) {
        z.fill(self.at_rest());
    }

    fn update_rate_hz(&self) -> Option<f64> {
        self.actuators.update_rate_hz
    }

    fn demand(&self, _t: f64, y: &[f64], demand: &mut [f64]) -> u64 {
        let a = &self.actuators;
        // a semi-active law's switch moves the coefficient only when the bounds leave it room
        let switching = !self.law.is_active() && a.c_min_n_s_per_m < a.c_max_n_s_per_m;
        let reads = self.law.reads_velocities();
        let mut switches = 0u64;
        for (k, g) in self.geometry.iter().enumerate() {
            if !self.controlled[k] {
                continue;
            }
            let v = if reads {
                g.velocities(y, self.dof, k)
            } else {
                StationVelocities::default()
            };
            demand[k] = self.clipped(self.law.demand(k, y, &v));
            if switching {
                switches |= (self.law.switch_state(&v) & 3) << (2 * k);
            }
        }
        switches
    }

    fn apply(&self, demand: &[f64], z: &[f64], actuation: &mut Actuation, dz: &mut [f64]) {
        let lag = self.actuators.lag_s;
        let active = self.law.is_active();
        for k in 0..self.controlled.len() {
            if !self.controlled[k] {
                if lag > 0.0 {
                    dz[k] = 0.0;
                }
                continue;
            }
            let applied = if lag > 0.0 {
                dz[k] = (demand[k] - z[k]) / lag;
                // the lag's state stays within the limits up to the integrator's error; the
                // applied command does exactly, so a semi-active damper never adds energy
                self.clipped(if active {
                    Demand::Force(z[k])
                } else {
                    Demand::Damping(z[k])
                })
            } else {
                demand[k]
            };
            if active {
                actuation.set_force(k, applied);
            } else {
                actuation.set_damping(k, applied);
            }
        }
    }
}
