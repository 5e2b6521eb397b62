//! Random courses given by their Army RMS roughness, and measured courses.
//!
//! An RMS course is the shaping-filter road of MODEL.md §6 (the ISO 8608 1/n² shape above the
//! cut-on `n00`) whose level `G_d(n0)` is scaled so that its detrended RMS, as defined in
//! [`crate::detrend`], equals the requested value.

use crate::detrend::{self, DEFAULT_BASE_LENGTH_M};
use crate::error::{MobilityError, invalid, positive};
use std::path::PathBuf;
use trackride_terrain::shaping_filter;
use trackride_terrain::spec::{
    DEFAULT_PITCH_M, DEFAULT_RADIUS_M, DEFAULT_RAMP_M, DEFAULT_SPACING_M,
};
use trackride_terrain::{Envelope, Profile, Roughness, Terrain, Track, Tracks};

/// Metres per inch: military course roughness is quoted in inches.
pub const M_PER_IN: f64 = 0.0254;

/// Cut-on of the course shape, cycles/m (wavelengths up to 100 m, a moderate road's).
pub const DEFAULT_N00_CYCLES_PER_M: f64 = 0.01;

/// A random course of given detrended RMS roughness; left and right tracks independent.
#[derive(Debug, Clone, PartialEq)]
pub struct RmsCourse {
    pub rms_m: f64,
    /// Base length of the moving-average trend.
    pub base_length_m: f64,
    pub n00_cycles_per_m: f64,
    pub spacing_m: f64,
    pub ramp_m: f64,
    pub envelope: Envelope,
}

impl RmsCourse {
    /// The course with every other setting at its default (10 ft base, n00 = 0.01 cycles/m,
    /// 0.05 m grid, 20 m fade-in, the paper's disc envelope).
    pub fn new(rms_m: f64) -> Result<RmsCourse, MobilityError> {
        let c = RmsCourse {
            rms_m,
            base_length_m: DEFAULT_BASE_LENGTH_M,
            n00_cycles_per_m: DEFAULT_N00_CYCLES_PER_M,
            spacing_m: DEFAULT_SPACING_M,
            ramp_m: DEFAULT_RAMP_M,
            envelope: Envelope::Disc {
                radius_m: DEFAULT_RADIUS_M,
                pitch_m: DEFAULT_PITCH_M,
            },
        };
        c.check()?;
        Ok(c)
    }

    pub fn rms_in(&self) -> f64 {
        self.rms_m / M_PER_IN
    }

    pub fn check(&self) -> Result<(), MobilityError> {
        positive("rms_m", self.rms_m)?;
        positive("base_length_m", self.base_length_m)?;
        positive("n00_cycles_per_m", self.n00_cycles_per_m)?;
        positive("spacing_m", self.spacing_m)?;
        if self.base_length_m < 4.0 * self.spacing_m {
            return Err(invalid(
                "base_length_m",
                format!(
                    "must be at least 4 grid spacings ({} m)",
                    4.0 * self.spacing_m
                ),
            ));
        }
        if !(self.ramp_m.is_finite() && self.ramp_m >= 0.0) {
            return Err(invalid(
                "ramp_m",
                format!("must be non-negative and finite (got {})", self.ramp_m),
            ));
        }
        Ok(())
    }

    pub fn a_per_m(&self) -> f64 {
        shaping_filter::a_per_m_for_cut_on(self.n00_cycles_per_m)
    }

    /// The ISO 8608 level `G_d(n0)`, m³, that gives the detrended RMS.
    pub fn gd_n0_m3(&self) -> f64 {
        detrend::level_for_detrended_rms(
            self.rms_m,
            self.a_per_m(),
            self.base_length_m,
            self.spacing_m,
        )
    }

    /// The road of realisation `seed`.
    pub fn terrain(&self, seed: u64) -> Terrain {
        Terrain {
            roughness: Roughness::ShapingFilter {
                gd_n0_m3: self.gd_n0_m3(),
                a_per_m: self.a_per_m(),
            },
            tracks: Tracks::Independent,
            spacing_m: self.spacing_m,
            ramp_m: self.ramp_m,
            seed,
            envelope: self.envelope,
            obstacles: Vec::new(),
        }
    }
}

/// A measured course (CSV profile), with its own fade-in and envelope.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredCourse {
    pub name: String,
    pub profile: Profile,
    pub ramp_m: f64,
    pub envelope: Envelope,
}

impl MeasuredCourse {
    pub fn new(name: String, profile: Profile) -> MeasuredCourse {
        MeasuredCourse {
            name,
            profile,
            ramp_m: DEFAULT_RAMP_M,
            envelope: Envelope::Disc {
                radius_m: DEFAULT_RADIUS_M,
                pitch_m: DEFAULT_PITCH_M,
            },
        }
    }

    /// Detrended RMS of both tracks together (root of the mean of the two mean squares).
    pub fn rms_m(&self, base_length_m: f64) -> Option<f64> {
        let ds = self.profile.spacing_m();
        let l = detrend::detrended_rms_m(self.profile.track(Track::Left), ds, base_length_m)?;
        let r = detrend::detrended_rms_m(self.profile.track(Track::Right), ds, base_length_m)?;
        Some((0.5 * (l * l + r * r)).sqrt())
    }

    pub fn terrain(&self) -> Terrain {
        Terrain {
            roughness: Roughness::Measured {
                file: PathBuf::from(&self.name),
                resampled: false,
            },
            tracks: Tracks::Independent,
            spacing_m: self.profile.spacing_m(),
            ramp_m: self.ramp_m,
            seed: 0,
            envelope: self.envelope,
            obstacles: Vec::new(),
        }
    }
}

/// The course of a 6 W search.
#[derive(Debug, Clone, PartialEq)]
pub enum Course {
    Rms(RmsCourse),
    Measured(MeasuredCourse),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn generated_courses_have_the_requested_detrended_rms() {
        for rms_in in [0.5, 2.0, 4.0] {
            let c = RmsCourse::new(rms_in * M_PER_IN).unwrap();
            let mut ss = 0.0;
            for seed in 1..=4 {
                let p = c.terrain(seed).build(4000.0, None).unwrap();
                let z = &p.raw.track(Track::Left)[(c.ramp_m / c.spacing_m) as usize..];
                ss += detrend::detrended_rms_m(z, c.spacing_m, c.base_length_m)
                    .unwrap()
                    .powi(2);
            }
            let rms = (ss / 4.0).sqrt() / M_PER_IN;
            eprintln!(
                "{rms_in} in: detrended RMS {rms:.4} in, G_d(n0) = {:.0}e-6 m³",
                c.gd_n0_m3() * 1e6
            );
            // 16 km of road, about 5000 base lengths: the sampling error of the RMS is about 1 %
            // (the same seeds at every level, so the same -0.8 % here).
            assert!(
                (rms / rms_in - 1.0).abs() < 0.02,
                "{rms_in} in gave {rms} in"
            );
        }
    }

    #[test]
    fn level_scales_with_the_square_of_the_rms() {
        let a = RmsCourse::new(0.0254).unwrap();
        let b = RmsCourse::new(0.0508).unwrap();
        assert!((b.gd_n0_m3() / a.gd_n0_m3() - 4.0).abs() < 1e-12);
        assert!(RmsCourse::new(-1.0).is_err());
        let bad = RmsCourse {
            base_length_m: 0.1,
            ..a
        };
        assert!(matches!(
            bad.check(),
            Err(MobilityError::InvalidParameter {
                field: "base_length_m",
                ..
            })
        ));
    }
}
