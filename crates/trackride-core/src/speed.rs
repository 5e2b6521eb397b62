//! The vehicle's forward motion (MODEL.md §11): a speed v(t) ≥ 0, piecewise linear in time,
//! its distance s(t) = ∫ v dt and its forward acceleration a_x = dv/dt, piecewise constant.
//! Constant speed is one stretch from t = 0, on which s(t) = v t exactly (sections 1-6).

/// One stretch of the forward motion, from `start_s` on: constant forward acceleration.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Stretch {
    /// Where the stretch starts, s.
    pub start_s: f64,
    /// s at the start: distance the leading wheel has travelled, m.
    pub distance_m: f64,
    /// v at the start, m/s.
    pub speed_m_s: f64,
    /// a_x on the stretch, m/s² (forward positive; braking is negative).
    pub acc_m_s2: f64,
}

impl Stretch {
    /// Constant speed `v` from t = 0, distance 0.
    pub fn constant(speed_m_s: f64) -> Stretch {
        Stretch {
            start_s: 0.0,
            distance_m: 0.0,
            speed_m_s,
            acc_m_s2: 0.0,
        }
    }

    /// s(t) = s0 + (t - t0) (v0 + a (t - t0) / 2), m. With t0 = s0 = a = 0 this is v0 t to
    /// the bit (every added term is an exact zero).
    #[inline(always)]
    pub fn distance_at(&self, t: f64) -> f64 {
        let dt = t - self.start_s;
        self.distance_m + dt * (self.speed_m_s + 0.5 * self.acc_m_s2 * dt)
    }

    /// v(t), m/s.
    #[inline(always)]
    pub fn speed_at(&self, t: f64) -> f64 {
        self.acc_m_s2.mul_add(t - self.start_s, self.speed_m_s)
    }
}

/// Why a list of (time, speed) points is not a speed profile. `index` is the point's position
/// in the list (from 0).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum SpeedProfileError {
    #[error("a speed profile needs at least one point")]
    Empty,
    #[error("point {index}: the time {t_s} s is not a finite number")]
    NonFiniteTime { index: usize, t_s: f64 },
    #[error("point {index}: the speed {speed_m_s} m/s is not a finite number")]
    NonFiniteSpeed { index: usize, speed_m_s: f64 },
    #[error(
        "point {index}: the speed {speed_m_s} m/s is negative (the vehicle only drives forward)"
    )]
    NegativeSpeed { index: usize, speed_m_s: f64 },
    #[error("the first point is at t = {t_s} s: a profile starts at t = 0")]
    LateStart { t_s: f64 },
    #[error(
        "point {index}: the time {t_s} s does not follow the previous point's {previous_s} s: times must increase"
    )]
    NotIncreasing {
        index: usize,
        t_s: f64,
        previous_s: f64,
    },
}

/// A validated speed profile: piecewise linear through its points, held at the last point's
/// speed after it.
#[derive(Clone, Debug, PartialEq)]
pub struct SpeedProfile {
    /// Consecutive stretches, the first from t = 0; the last goes on for ever.
    stretches: Vec<Stretch>,
    /// The last point's time, s (0 for a constant speed).
    end_s: f64,
}

impl SpeedProfile {
    /// Constant speed from t = 0.
    pub fn constant(speed_m_s: f64) -> SpeedProfile {
        SpeedProfile {
            stretches: vec![Stretch::constant(speed_m_s)],
            end_s: 0.0,
        }
    }

    /// Linear between the points (t_s, v_m_s), the first at t = 0, times increasing, speeds
    /// finite and ≥ 0. Runs of equal speed make one stretch, so a profile of one speed is
    /// `constant` exactly.
    pub fn piecewise_linear(points: &[(f64, f64)]) -> Result<SpeedProfile, SpeedProfileError> {
        let Some(&(t0, v0)) = points.first() else {
            return Err(SpeedProfileError::Empty);
        };
        for (index, &(t_s, speed_m_s)) in points.iter().enumerate() {
            if !t_s.is_finite() {
                return Err(SpeedProfileError::NonFiniteTime { index, t_s });
            }
            if !speed_m_s.is_finite() {
                return Err(SpeedProfileError::NonFiniteSpeed { index, speed_m_s });
            }
            if speed_m_s < 0.0 {
                return Err(SpeedProfileError::NegativeSpeed { index, speed_m_s });
            }
            if index > 0 && t_s <= points[index - 1].0 {
                return Err(SpeedProfileError::NotIncreasing {
                    index,
                    t_s,
                    previous_s: points[index - 1].0,
                });
            }
        }
        if t0 != 0.0 {
            return Err(SpeedProfileError::LateStart { t_s: t0 });
        }
        let mut stretches = vec![Stretch::constant(v0)];
        for pair in points.windows(2) {
            let ((ta, va), (tb, vb)) = (pair[0], pair[1]);
            let last = stretches.last_mut().expect("one stretch at least");
            if va == vb && last.acc_m_s2 == 0.0 {
                continue; // the constant stretch goes on
            }
            let acc_m_s2 = (vb - va) / (tb - ta);
            if last.start_s == ta {
                last.acc_m_s2 = acc_m_s2;
            } else {
                let distance_m = last.distance_at(ta);
                stretches.push(Stretch {
                    start_s: ta,
                    distance_m,
                    speed_m_s: va,
                    acc_m_s2,
                });
            }
            // the speed is held after each point until the next stretch starts
            let last = *stretches.last().expect("one stretch at least");
            stretches.push(Stretch {
                start_s: tb,
                distance_m: last.distance_at(tb),
                speed_m_s: vb,
                acc_m_s2: 0.0,
            });
        }
        let end_s = points.last().map_or(0.0, |p| p.0);
        Ok(SpeedProfile { stretches, end_s })
    }

    /// The stretches in time order, the first from t = 0.
    pub fn stretches(&self) -> &[Stretch] {
        &self.stretches
    }

    /// The last point's time, s: the profile holds its last speed after it.
    pub fn end_s(&self) -> f64 {
        self.end_s
    }

    /// One speed throughout.
    pub fn is_constant(&self) -> bool {
        self.stretches.len() == 1 && self.stretches[0].acc_m_s2 == 0.0
    }

    /// The stretch in force at `t` (the later one at a boundary).
    pub fn stretch_at(&self, t: f64) -> &Stretch {
        let i = self.stretches.partition_point(|s| s.start_s <= t);
        &self.stretches[i.saturating_sub(1)]
    }

    pub fn distance_at(&self, t: f64) -> f64 {
        self.stretch_at(t).distance_at(t)
    }

    pub fn speed_at(&self, t: f64) -> f64 {
        self.stretch_at(t).speed_at(t)
    }

    pub fn acceleration_at(&self, t: f64) -> f64 {
        self.stretch_at(t).acc_m_s2
    }

    /// The speed at t = 0, m/s.
    pub fn initial_speed_m_s(&self) -> f64 {
        self.stretches[0].speed_m_s
    }

    /// The highest speed, m/s (at a point of the profile).
    pub fn max_speed_m_s(&self) -> f64 {
        self.stretches
            .iter()
            .map(|s| s.speed_m_s)
            .fold(0.0, f64::max)
    }

    /// The largest |a_x|, m/s².
    pub fn max_abs_acc_m_s2(&self) -> f64 {
        self.stretches
            .iter()
            .map(|s| s.acc_m_s2.abs())
            .fold(0.0, f64::max)
    }

    /// The first time at which the distance reaches `distance_m`, s; None if it never does
    /// (the vehicle stops short of it for good).
    pub fn time_at_distance(&self, distance_m: f64) -> Option<f64> {
        if distance_m <= 0.0 {
            return Some(0.0);
        }
        for (i, s) in self.stretches.iter().enumerate() {
            let end = self.stretches.get(i + 1).map(|n| n.start_s);
            let reached_by_end = end.is_none_or(|e| s.distance_at(e) >= distance_m);
            if !reached_by_end {
                continue;
            }
            let d = distance_m - s.distance_m;
            let (v, a) = (s.speed_m_s, s.acc_m_s2);
            let dt = if a == 0.0 {
                if v <= 0.0 {
                    return None; // standing still for good
                }
                d / v
            } else {
                // the first root of a dt²/2 + v dt - d = 0, in the form without cancellation
                let disc = (v * v + 2.0 * a * d).max(0.0);
                2.0 * d / (v + disc.sqrt())
            };
            let t = s.start_s + dt;
            return Some(end.map_or(t, |e| t.min(e)));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_speed_is_the_constant_profile() {
        let p = SpeedProfile::piecewise_linear(&[(0.0, 9.0), (10.0, 9.0), (40.0, 9.0)]).unwrap();
        assert_eq!(p.stretches(), SpeedProfile::constant(9.0).stretches());
        assert!(p.is_constant());
        for t in [0.0, 0.1, 3.3, 1e3] {
            assert_eq!(p.distance_at(t).to_bits(), (9.0 * t).to_bits(), "t = {t}");
        }
    }

    /// 40 → 0 km/h at 3 m/s² after 2 s at speed: distance, speed and acceleration follow the
    /// closed forms of constant deceleration.
    #[test]
    fn braking_follows_constant_deceleration() {
        let v0 = 40.0 / 3.6;
        let stop = 2.0 + v0 / 3.0;
        let p = SpeedProfile::piecewise_linear(&[(0.0, v0), (2.0, v0), (stop, 0.0), (10.0, 0.0)])
            .unwrap();
        assert_eq!(p.stretches().len(), 3);
        assert_eq!(p.acceleration_at(1.0), 0.0);
        assert!((p.acceleration_at(3.0) + 3.0).abs() < 1e-12);
        assert_eq!(p.acceleration_at(stop + 0.1), 0.0);
        let braked = v0 * v0 / 6.0;
        assert!((p.distance_at(9.0) - (2.0 * v0 + braked)).abs() < 1e-9);
        let t = 3.0;
        let want = 2.0 * v0 + v0 * (t - 2.0) - 1.5 * (t - 2.0) * (t - 2.0);
        assert!((p.distance_at(t) - want).abs() < 1e-9);
        assert!((p.speed_at(t) - (v0 - 3.0)).abs() < 1e-12);
        let reached = p.time_at_distance(want).unwrap();
        assert!((reached - t).abs() < 1e-9, "{reached}");
        assert_eq!(p.time_at_distance(2.0 * v0 + braked + 1.0), None);
        assert_eq!(p.end_s(), 10.0);
    }

    #[test]
    fn bad_points_are_refused_with_their_index() {
        use SpeedProfileError as E;
        let bad = |pts: &[(f64, f64)]| SpeedProfile::piecewise_linear(pts).unwrap_err();
        assert_eq!(bad(&[]), E::Empty);
        assert!(matches!(
            bad(&[(0.0, 1.0), (1.0, -1.0)]),
            E::NegativeSpeed { index: 1, .. }
        ));
        assert!(matches!(
            bad(&[(0.0, 1.0), (1.0, 2.0), (1.0, 3.0)]),
            E::NotIncreasing { index: 2, .. }
        ));
        assert!(matches!(bad(&[(0.5, 1.0)]), E::LateStart { .. }));
        assert!(matches!(
            bad(&[(0.0, f64::NAN)]),
            E::NonFiniteSpeed { index: 0, .. }
        ));
        assert!(matches!(
            bad(&[(0.0, 1.0), (f64::INFINITY, 1.0)]),
            E::NonFiniteTime { index: 1, .. }
        ));
    }
}
