//! The largest pitch and roll angles of a run over its statistics window, for the ride
//! warnings (a hull past 15° is far outside the model's small angles).

use trackride_core::{Observer, Sample};

/// The largest |pitch| and |roll| from `from_s` on (the statistics window), for the ride
/// warnings.
pub struct AttitudePeaks {
    from_s: f64,
    pub pitch_rad: f64,
    pub roll_rad: f64,
}

impl AttitudePeaks {
    pub fn new(from_s: f64) -> AttitudePeaks {
        AttitudePeaks {
            from_s,
            pitch_rad: 0.0,
            roll_rad: 0.0,
        }
    }
}

impl Observer for AttitudePeaks {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t_s >= self.from_s - 1e-9 {
            // state: bounce, pitch, roll, … (MODEL.md §4)
            self.pitch_rad = self.pitch_rad.max(s.state[1].abs());
            self.roll_rad = self.roll_rad.max(s.state[2].abs());
        }
    }
}
