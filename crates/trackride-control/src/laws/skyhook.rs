//! Skyhook (Karnopp, MODEL.md §10): c_vert = c_sky v_s / (v_s - v_w) where v_s (v_s - v_w) > 0,
//! else 0, so that the damper force c_vert (v_s - v_w) is the sky damper's c_sky v_s.

use super::{Demand, StationLaw, skyhook_on};
use trackride_core::control::StationVelocities;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Skyhook {
    /// c_sky, N s/m.
    pub c_sky_n_s_per_m: f64,
}

impl StationLaw for Skyhook {
    fn demand(&self, _k: usize, _y: &[f64], v: &StationVelocities) -> Demand {
        Demand::Damping(if skyhook_on(v) {
            self.c_sky_n_s_per_m * v.hull_m_s / (v.hull_m_s - v.wheel_m_s)
        } else {
            0.0
        })
    }
    fn switch_state(&self, v: &StationVelocities) -> u64 {
        skyhook_on(v) as u64
    }
}
