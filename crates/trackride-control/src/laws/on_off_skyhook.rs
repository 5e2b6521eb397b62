//! On-off skyhook (MODEL.md §10): c_max where v_s (v_s - v_w) > 0, else c_min.

use super::{Demand, StationLaw, skyhook_on};
use trackride_core::control::StationVelocities;

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OnOffSkyhook {
    pub c_min_n_s_per_m: f64,
    pub c_max_n_s_per_m: f64,
}

impl StationLaw for OnOffSkyhook {
    fn demand(&self, _k: usize, _y: &[f64], v: &StationVelocities) -> Demand {
        Demand::Damping(if skyhook_on(v) {
            self.c_max_n_s_per_m
        } else {
            self.c_min_n_s_per_m
        })
    }
    fn switch_state(&self, v: &StationVelocities) -> u64 {
        skyhook_on(v) as u64
    }
}
