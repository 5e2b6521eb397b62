//! Linear state feedback (MODEL.md §10): F_a = -K x, with the gain K of an LQR design on the
//! linearised model (`crate::design`), x the deviation state [q, q̇] of MODEL.md §1.

use super::{Demand, StationLaw};
use nalgebra::DMatrix;
use trackride_core::control::StationVelocities;

#[derive(Clone, Debug, PartialEq)]
pub struct LqrFeedback {
    /// K, one row per station of the vehicle (zero rows where a station has no actuator),
    /// N per state unit.
    pub gain: DMatrix<f64>,
}

impl StationLaw for LqrFeedback {
    fn demand(&self, k: usize, y: &[f64], _v: &StationVelocities) -> Demand {
        let row = self.gain.row(k);
        let mut f = 0.0;
        for (g, x) in row.iter().zip(y) {
            f -= g * x;
        }
        Demand::Force(f)
    }
    fn switch_state(&self, _v: &StationVelocities) -> u64 {
        0
    }
    fn reads_velocities(&self) -> bool {
        false
    }
}
