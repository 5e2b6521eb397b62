//! Discrete obstacles (NRMM practice: half-rounds, steps, trenches, ramps, washboard) added to
//! a random or flat profile before it is enveloped, so the road wheel and track bridge a sharp
//! obstacle like any other part of the road (the disc envelope of MODEL.md §6).
//!
//! Every obstacle starts at its leading edge `at_m` (distance along the road) and is sampled on
//! the profile grid; between samples the profile is linear, so a vertical face becomes a slope
//! one grid cell long. Use a fine grid (0.01 m) for small obstacles.

use crate::plausible::{self, Range};
use crate::profile::Track;
use std::f64::consts::PI;

/// Most washboard cycles one obstacle may have.
pub const MAX_WASHBOARD_CYCLES: u32 = 100_000;

/// The cross-section of an obstacle, heights relative to the road it sits on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ObstacleShape {
    /// Semicircular half-round of radius `height_m` (NRMM obstacle): `z = √(h² - (s - c)²)` on
    /// `|s - c| ≤ h`, centre `c = at_m + h`, so it is `2 h` long.
    HalfRound { height_m: f64 },
    /// Vertical step of `height_m` at `at_m` (negative: a step down); the road stays offset.
    Step { height_m: f64 },
    /// Rectangular trench `depth_m` deep over `[at_m, at_m + width_m)`.
    Trench { depth_m: f64, width_m: f64 },
    /// Straight ramp rising `height_m` (negative: falling) over `length_m`; level after it.
    Ramp { height_m: f64, length_m: f64 },
    /// Whole sine cycles `amplitude_m · sin(2π (s - at_m) / wavelength_m)` over
    /// `cycles · wavelength_m`, so it starts and ends at the road level.
    Washboard {
        amplitude_m: f64,
        wavelength_m: f64,
        cycles: u32,
    },
}

/// Which track lines an obstacle lies across.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObstacleTracks {
    Both,
    Left,
    Right,
}

impl ObstacleTracks {
    pub fn covers(self, track: Track) -> bool {
        match self {
            ObstacleTracks::Both => true,
            ObstacleTracks::Left => track == Track::Left,
            ObstacleTracks::Right => track == Track::Right,
        }
    }
}

/// One obstacle placed on the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Obstacle {
    pub shape: ObstacleShape,
    /// Leading edge, m from the start of the road.
    pub at_m: f64,
    pub tracks: ObstacleTracks,
}

/// A field of an obstacle that is out of range: the field name and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{field}: {reason}")]
pub struct ObstacleError {
    pub field: &'static str,
    pub reason: String,
}

fn bad(field: &'static str, reason: String) -> Result<(), ObstacleError> {
    Err(ObstacleError { field, reason })
}

/// `v` within its plausible range (docs/RANGES.md), or the error naming the range.
fn in_range(field: &'static str, range: Range, v: f64) -> Result<(), ObstacleError> {
    range
        .check(v)
        .map(|_| ())
        .map_err(|reason| ObstacleError { field, reason })
}

impl ObstacleShape {
    /// The TOML name of the kind.
    pub fn kind_name(&self) -> &'static str {
        match self {
            ObstacleShape::HalfRound { .. } => "half-round",
            ObstacleShape::Step { .. } => "step",
            ObstacleShape::Trench { .. } => "trench",
            ObstacleShape::Ramp { .. } => "ramp",
            ObstacleShape::Washboard { .. } => "washboard",
        }
    }

    /// Height of the shape at `x_m` past its leading edge (0 before it).
    pub fn height_m(&self, x_m: f64) -> f64 {
        if x_m < 0.0 {
            return 0.0;
        }
        match *self {
            // √(h² - (x - h)²) written as √(x (2h - x)): no cancellation of two squares,
            // which made a tall half-round vanish and a low one lose digits near its feet
            ObstacleShape::HalfRound { height_m: h } => {
                if x_m <= 2.0 * h {
                    (x_m * (2.0 * h - x_m)).max(0.0).sqrt()
                } else {
                    0.0
                }
            }
            ObstacleShape::Step { height_m } => height_m,
            ObstacleShape::Trench { depth_m, width_m } => {
                if x_m < width_m {
                    -depth_m
                } else {
                    0.0
                }
            }
            ObstacleShape::Ramp { height_m, length_m } => height_m * (x_m / length_m).min(1.0),
            ObstacleShape::Washboard {
                amplitude_m,
                wavelength_m,
                cycles,
            } => {
                if x_m < f64::from(cycles) * wavelength_m {
                    amplitude_m * libm::sin(2.0 * PI * x_m / wavelength_m)
                } else {
                    0.0
                }
            }
        }
    }

    /// Distance from the leading edge to the end of the shape (0 for a step, which has no end).
    pub fn length_m(&self) -> f64 {
        match *self {
            ObstacleShape::HalfRound { height_m } => 2.0 * height_m,
            ObstacleShape::Step { .. } => 0.0,
            ObstacleShape::Trench { width_m, .. } => width_m,
            ObstacleShape::Ramp { length_m, .. } => length_m,
            ObstacleShape::Washboard {
                wavelength_m,
                cycles,
                ..
            } => f64::from(cycles) * wavelength_m,
        }
    }

    /// Checks every dimension against its plausible range (a half-round of height 0 is
    /// allowed: it is no obstacle).
    pub fn check(&self) -> Result<(), ObstacleError> {
        match *self {
            ObstacleShape::HalfRound { height_m } => {
                in_range("height_m", plausible::HALF_ROUND_HEIGHT_M, height_m)
            }
            ObstacleShape::Step { height_m } => {
                in_range("height_m", plausible::STEP_HEIGHT_M, height_m)
            }
            ObstacleShape::Trench { depth_m, width_m } => {
                in_range("depth_m", plausible::TRENCH_DEPTH_M, depth_m)?;
                in_range("width_m", plausible::TRENCH_WIDTH_M, width_m)
            }
            ObstacleShape::Ramp { height_m, length_m } => {
                in_range("height_m", plausible::RAMP_HEIGHT_M, height_m)?;
                in_range("length_m", plausible::RAMP_LENGTH_M, length_m)
            }
            ObstacleShape::Washboard {
                amplitude_m,
                wavelength_m,
                cycles,
            } => {
                in_range("amplitude_m", plausible::WASHBOARD_AMPLITUDE_M, amplitude_m)?;
                in_range(
                    "wavelength_m",
                    plausible::WASHBOARD_WAVELENGTH_M,
                    wavelength_m,
                )?;
                if !(1..=MAX_WASHBOARD_CYCLES).contains(&cycles) {
                    return bad(
                        "cycles",
                        format!("must be between 1 and {MAX_WASHBOARD_CYCLES} (got {cycles})"),
                    );
                }
                Ok(())
            }
        }
    }
}

impl Obstacle {
    /// Height the obstacle adds to `track` at distance `s_m`.
    pub fn height_m(&self, track: Track, s_m: f64) -> f64 {
        if self.tracks.covers(track) {
            self.shape.height_m(s_m - self.at_m)
        } else {
            0.0
        }
    }

    /// Checks the position (on the road: at or after its start) and the shape. Whether the
    /// road reaches the obstacle is checked when it is built ([`crate::Terrain::build`]).
    pub fn check(&self) -> Result<(), ObstacleError> {
        if !(self.at_m.is_finite() && self.at_m >= 0.0) {
            return bad(
                "at_m",
                format!(
                    "must be a distance along the road, ≥ 0 m, got {}",
                    self.at_m
                ),
            );
        }
        self.shape.check()
    }

    /// Adds the obstacle to a track sampled at `s_j = j · spacing_m`, touching only the
    /// samples from its leading edge on.
    pub fn add_to(&self, track: Track, z: &mut [f64], spacing_m: f64) {
        if !self.tracks.covers(track) {
            return;
        }
        // the first sample at or past the leading edge, less one for rounding: the shape is
        // 0 before its edge, so starting early changes nothing
        let first = ((self.at_m / spacing_m).floor() as usize).saturating_sub(1);
        for (j, v) in z.iter_mut().enumerate().skip(first) {
            *v += self.shape.height_m(j as f64 * spacing_m - self.at_m);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    fn at(shape: ObstacleShape, s: f64) -> f64 {
        Obstacle {
            shape,
            at_m: 10.0,
            tracks: ObstacleTracks::Both,
        }
        .height_m(Track::Left, s)
    }

    #[test]
    fn half_round_is_a_semicircle_of_radius_height() {
        let h = 0.2;
        let shape = ObstacleShape::HalfRound { height_m: h };
        assert_eq!(at(shape, 9.99), 0.0);
        assert_eq!(at(shape, 10.0), 0.0);
        assert_relative_eq!(at(shape, 10.2), h, epsilon = 1e-15);
        // 60° from the crest: height h cos 60° at h sin 60° from the centre.
        let u = h * (PI / 3.0).sin();
        assert_relative_eq!(at(shape, 10.2 + u), h * 0.5, epsilon = 1e-12);
        assert_relative_eq!(at(shape, 10.2 - u), h * 0.5, epsilon = 1e-12);
        assert_eq!(at(shape, 10.41), 0.0);
    }

    /// `√(h² - u²)` cancels near the feet and for tall half-rounds (h² and u² equal to all
    /// their digits); the profile must keep `√(x (2h - x))` to rounding there too.
    #[test]
    fn half_round_keeps_its_digits_near_its_feet_and_when_tall() {
        for (h, x) in [
            (0.3f64, 1e-12f64),
            (0.3, 0.6 - 1e-12),
            (0.2, 1e-6),
            (1e50, 1.0),
            (1e50, 60.0),
        ] {
            let exact = (x * (2.0 * h - x)).sqrt();
            let got = ObstacleShape::HalfRound { height_m: h }.height_m(x);
            assert!(got > 0.0, "h = {h}, x = {x}: the half-round vanished");
            assert_relative_eq!(got, exact, max_relative = 1e-14);
        }
    }

    #[test]
    fn step_trench_ramp_and_washboard_follow_their_definitions() {
        let step = ObstacleShape::Step { height_m: -0.1 };
        assert_eq!(at(step, 9.9), 0.0);
        assert_eq!(at(step, 10.0), -0.1);
        assert_eq!(at(step, 500.0), -0.1);
        let trench = ObstacleShape::Trench {
            depth_m: 0.3,
            width_m: 0.5,
        };
        assert_eq!(at(trench, 10.25), -0.3);
        assert_eq!(at(trench, 10.5), 0.0);
        let ramp = ObstacleShape::Ramp {
            height_m: 0.4,
            length_m: 2.0,
        };
        assert_relative_eq!(at(ramp, 11.0), 0.2, epsilon = 1e-15);
        assert_eq!(at(ramp, 15.0), 0.4);
        let wash = ObstacleShape::Washboard {
            amplitude_m: 0.05,
            wavelength_m: 0.8,
            cycles: 3,
        };
        assert_relative_eq!(at(wash, 10.2), 0.05, epsilon = 1e-15);
        assert_relative_eq!(at(wash, 10.6), -0.05, epsilon = 1e-15);
        assert_eq!(at(wash, 12.41), 0.0);
    }

    #[test]
    fn one_track_obstacle_leaves_the_other_track_alone() {
        let o = Obstacle {
            shape: ObstacleShape::HalfRound { height_m: 0.1 },
            at_m: 1.0,
            tracks: ObstacleTracks::Right,
        };
        let (mut left, mut right) = (vec![0.0; 100], vec![0.0; 100]);
        o.add_to(Track::Left, &mut left, 0.02);
        o.add_to(Track::Right, &mut right, 0.02);
        assert!(left.iter().all(|&z| z == 0.0));
        assert_relative_eq!(right[55], 0.1, epsilon = 1e-12);
    }

    #[test]
    fn check_names_the_bad_field() {
        let e = ObstacleShape::Trench {
            depth_m: 0.2,
            width_m: 0.0,
        }
        .check()
        .unwrap_err();
        assert_eq!(e.field, "width_m");
        let o = Obstacle {
            shape: ObstacleShape::HalfRound { height_m: 0.0 },
            at_m: -1.0,
            tracks: ObstacleTracks::Both,
        };
        assert_eq!(o.check().unwrap_err().field, "at_m");
        assert!(ObstacleShape::HalfRound { height_m: 0.0 }.check().is_ok());
        let w = ObstacleShape::Washboard {
            amplitude_m: 0.1,
            wavelength_m: 1.0,
            cycles: 0,
        };
        assert_eq!(w.check().unwrap_err().field, "cycles");
    }
}
