//! Hybrid skyhook-groundhook (MODEL.md §10): σ · skyhook + (1 - σ) · groundhook, 0 ≤ σ ≤ 1.

use super::{Demand, Groundhook, Skyhook, StationLaw, groundhook_on, skyhook_on};
use trackride_core::control::StationVelocities;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hybrid {
    /// σ: the skyhook share.
    pub sigma: f64,
    pub c_sky_n_s_per_m: f64,
    pub c_ground_n_s_per_m: f64,
}

impl StationLaw for Hybrid {
    fn demand(&self, k: usize, y: &[f64], v: &StationVelocities) -> Demand {
        let sky = Skyhook {
            c_sky_n_s_per_m: self.c_sky_n_s_per_m,
        };
        let gnd = Groundhook {
            c_ground_n_s_per_m: self.c_ground_n_s_per_m,
        };
        match (sky.demand(k, y, v), gnd.demand(k, y, v)) {
            (Demand::Damping(a), Demand::Damping(b)) => {
                Demand::Damping(self.sigma * a + (1.0 - self.sigma) * b)
            }
            _ => unreachable!("both laws are semi-active"),
        }
    }
    /// Switches when either of its laws does.
    fn switch_state(&self, v: &StationVelocities) -> u64 {
        skyhook_on(v) as u64 | (groundhook_on(v) as u64) << 1
    }
}
