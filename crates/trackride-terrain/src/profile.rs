//! The sampled road profile the vehicle model queries.

use crate::error::TerrainError;

/// One of the vehicle's two track lines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Track {
    Left = 0,
    Right = 1,
}

impl std::fmt::Display for Track {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Track::Left => "left",
            Track::Right => "right",
        })
    }
}

/// Heights in metres of both tracks on a uniform grid `s_j = j * spacing_m`, starting at s = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    spacing_m: f64,
    inv_spacing_per_m: f64,
    /// Samples per track.
    len: usize,
    /// The left track's samples, then the right's: a wheel's track is an offset into one
    /// buffer, so the lookup under all wheels has no branch on the track.
    z: Vec<f64>,
}

impl Profile {
    /// Checks a positive finite spacing, equal track lengths of at least 2 samples and finite heights.
    pub fn new(spacing_m: f64, left: Vec<f64>, right: Vec<f64>) -> Result<Profile, TerrainError> {
        if !(spacing_m.is_finite() && spacing_m > 0.0) {
            return Err(TerrainError::InvalidSpacing { spacing_m });
        }
        if left.len() != right.len() {
            return Err(TerrainError::TrackLengthMismatch {
                left: left.len(),
                right: right.len(),
            });
        }
        if left.len() < 2 {
            return Err(TerrainError::TooFewSamples {
                samples: left.len(),
            });
        }
        for (track, z) in [(Track::Left, &left), (Track::Right, &right)] {
            if let Some((index, &value)) = z.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(TerrainError::NonFiniteHeight {
                    track,
                    index,
                    value,
                });
            }
        }
        let len = left.len();
        let mut z = left;
        z.extend_from_slice(&right);
        Ok(Profile {
            spacing_m,
            inv_spacing_per_m: 1.0 / spacing_m,
            len,
            z,
        })
    }

    pub fn spacing_m(&self) -> f64 {
        self.spacing_m
    }

    /// Samples per track.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Always false: a profile holds at least two samples per track.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Distance covered by the samples, `(len - 1) * spacing_m`.
    pub fn length_m(&self) -> f64 {
        (self.len() - 1) as f64 * self.spacing_m
    }

    pub fn track(&self, t: Track) -> &[f64] {
        let start = self.offset(t);
        &self.z[start..start + self.len]
    }

    /// Where track `t`'s samples start in `z` (a product, not a branch).
    #[inline(always)]
    fn offset(&self, t: Track) -> usize {
        (t as usize) * self.len
    }

    /// Height at distance `s_m`: linear between samples, constant before 0 and past the end
    /// (MODEL.md §6). O(1), no allocation; a NaN distance gives NaN.
    #[inline]
    pub fn height(&self, t: Track, s_m: f64) -> f64 {
        let z = self.track(t);
        let x = s_m * self.inv_spacing_per_m;
        if x <= 0.0 {
            return z[0];
        }
        let last = z.len() - 1;
        // `as` saturates (huge distances land on the last sample) and maps NaN to 0.
        let j = x as usize;
        if j >= last {
            return z[last];
        }
        lerp(z, j, x - j as f64)
    }

    /// `height` under several wheels at once (`at_m[k]` on `tracks[k]`), bit for bit the same:
    /// the simulation calls this once per evaluation. When every wheel is inside the profile
    /// (always, but for the first wheels at the start) the cells and fractions are computed
    /// for all wheels together, without branches.
    #[inline(always)]
    pub fn heights<const K: usize>(
        &self,
        tracks: &[Track; K],
        at_m: &[f64; K],
        out: &mut [f64; K],
    ) {
        let last_x = (self.len - 1) as f64;
        let x: [f64; K] = std::array::from_fn(|k| at_m[k] * self.inv_spacing_per_m);
        let inside = x
            .iter()
            .fold(true, |all, &x| all & (x > 0.0) & (x < last_x));
        if !inside || self.len > i32::MAX as usize {
            for k in 0..K {
                out[k] = self.height(tracks[k], at_m[k]);
            }
            return;
        }
        // cells through i32, which converts four lanes in one instruction each way (AVX),
        // truncating as `height` does
        // SAFETY: 0 < x < len - 1 <= i32::MAX here, so each x is finite and its truncation
        // representable.
        let cell: [i32; K] = std::array::from_fn(|k| unsafe { x[k].to_int_unchecked::<i32>() });
        let frac: [f64; K] = std::array::from_fn(|k| x[k] - f64::from(cell[k]));
        // the last cell of the right track: `min` is a no-op here (cell < len - 1) that lets
        // the compiler drop the bounds checks
        let last = self.z.len() - 2;
        for k in 0..K {
            let j = (self.offset(tracks[k]) + cell[k] as usize).min(last);
            out[k] = lerp(&self.z, j, frac[k]);
        }
    }
}

/// Linear interpolation between samples `j` and `j + 1` of `z` (MODEL.md §6).
#[inline(always)]
fn lerp(z: &[f64], j: usize, frac: f64) -> f64 {
    z[j] + frac * (z[j + 1] - z[j])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ramp_profile() -> Profile {
        Profile::new(0.5, vec![0.0, 1.0, 3.0], vec![2.0, 2.0, -2.0]).unwrap()
    }

    #[test]
    fn heights_match_height_bit_for_bit() {
        let z: Vec<f64> = (0..50).map(|j| (j as f64 * 0.37).sin() * 0.1).collect();
        let p = Profile::new(0.05, z.clone(), z.iter().map(|v| -2.0 * v).collect()).unwrap();
        let tracks = [Track::Left, Track::Right, Track::Left, Track::Right];
        let mut out = [0.0; 4];
        let mut s = -0.3;
        while s < 2.9 {
            // around both ends, on and between samples, and the end exactly
            let at = [s, s + 0.013, p.length_m(), s - 1.0];
            p.heights(&tracks, &at, &mut out);
            for k in 0..4 {
                assert_eq!(
                    out[k].to_bits(),
                    p.height(tracks[k], at[k]).to_bits(),
                    "s = {s}"
                );
            }
            s += 0.0123;
        }
        p.heights(&tracks, &[f64::NAN, 1e300, -1e300, f64::INFINITY], &mut out);
        assert!(out[0].is_nan());
        assert_eq!(out[1..], [-2.0 * z[49], z[0], -2.0 * z[49]]);
    }

    #[test]
    fn height_interpolates_linearly_and_extrapolates_constant() {
        let p = ramp_profile();
        assert_eq!(p.height(Track::Left, 0.0), 0.0);
        assert_eq!(p.height(Track::Left, 0.25), 0.5);
        assert_eq!(p.height(Track::Left, 0.5), 1.0);
        assert_eq!(p.height(Track::Left, 0.75), 2.0);
        assert_eq!(p.height(Track::Left, 1.0), 3.0);
        assert_eq!(p.height(Track::Right, 0.875), -1.0);
        assert_eq!(p.height(Track::Left, -5.0), 0.0);
        assert_eq!(p.height(Track::Right, 7.0), -2.0);
        assert_eq!(p.height(Track::Right, f64::INFINITY), -2.0);
        assert_eq!(p.height(Track::Right, f64::NEG_INFINITY), 2.0);
        assert!(p.height(Track::Left, f64::NAN).is_nan());
    }

    #[test]
    fn length_is_spacing_times_intervals() {
        let p = ramp_profile();
        assert_eq!(p.len(), 3);
        assert_eq!(p.length_m(), 1.0);
        assert_eq!(p.spacing_m(), 0.5);
        assert_eq!(p.track(Track::Right), &[2.0, 2.0, -2.0]);
    }

    #[test]
    fn new_rejects_bad_input() {
        assert_eq!(
            Profile::new(0.0, vec![0.0; 2], vec![0.0; 2]),
            Err(TerrainError::InvalidSpacing { spacing_m: 0.0 })
        );
        assert!(matches!(
            Profile::new(f64::NAN, vec![0.0; 2], vec![0.0; 2]),
            Err(TerrainError::InvalidSpacing { .. })
        ));
        assert_eq!(
            Profile::new(0.1, vec![0.0; 2], vec![0.0; 3]),
            Err(TerrainError::TrackLengthMismatch { left: 2, right: 3 })
        );
        assert_eq!(
            Profile::new(0.1, vec![0.0], vec![0.0]),
            Err(TerrainError::TooFewSamples { samples: 1 })
        );
        assert!(matches!(
            Profile::new(0.1, vec![0.0, 1.0], vec![0.0, f64::INFINITY]),
            Err(TerrainError::NonFiniteHeight {
                track: Track::Right,
                index: 1,
                ..
            })
        ));
    }
}
