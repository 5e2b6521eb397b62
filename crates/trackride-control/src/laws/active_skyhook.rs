//! Active skyhook (MODEL.md §10): F_a = -c_sky v_s, the force of a damper to the sky, made
//! by an actuator beside the passive unit.

use super::{Demand, StationLaw};
use trackride_core::control::StationVelocities;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ActiveSkyhook {
    pub c_sky_n_s_per_m: f64,
}

impl StationLaw for ActiveSkyhook {
    fn demand(&self, _k: usize, _y: &[f64], v: &StationVelocities) -> Demand {
        Demand::Force(-self.c_sky_n_s_per_m * v.hull_m_s)
    }
    /// Continuous: no switch (its clipping at ±F_max only bends the force).
    fn switch_state(&self, _v: &StationVelocities) -> u64 {
        0
    }
}
