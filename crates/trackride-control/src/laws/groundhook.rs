//! Groundhook (MODEL.md §10): c_vert = c_gnd v_w / (v_w - v_s) where v_w (v_w - v_s) > 0, else 0:
//! a damper that holds the wheel to the ground rather than the hull to the sky.

use super::{Demand, StationLaw, groundhook_on};
use trackride_core::control::StationVelocities;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Groundhook {
    /// c_gnd, N s/m.
    pub c_ground_n_s_per_m: f64,
}

impl StationLaw for Groundhook {
    fn demand(&self, _k: usize, _y: &[f64], v: &StationVelocities) -> Demand {
        Demand::Damping(if groundhook_on(v) {
            self.c_ground_n_s_per_m * v.wheel_m_s / (v.wheel_m_s - v.hull_m_s)
        } else {
            0.0
        })
    }
    fn switch_state(&self, v: &StationVelocities) -> u64 {
        groundhook_on(v) as u64
    }
}
