//! The validated terrain description and the pipeline that turns it into profiles
//! (MODEL.md §6): generate or resample, subtract the start height, fade in, envelope.

use crate::envelope::Envelope;
use crate::error::TerrainError;
use crate::harmonic::HarmonicRoad;
use crate::obstacle::Obstacle;
use crate::plausible::{self, Range};
use crate::profile::{Profile, Track};
use crate::ramp;
use crate::rng::{Deviates, LEFT_STREAM, RIGHT_STREAM};
use crate::shaping_filter;
use std::path::PathBuf;

/// Most samples per track a built profile may have (5000 km at 0.05 m, 800 MB per track).
pub const MAX_SAMPLES: usize = 100_000_000;
/// Most samples × components a harmonic road may take to sum (a few seconds of work).
pub const MAX_HARMONIC_TERMS: f64 = 1e10;

/// The road's roughness model.
#[derive(Debug, Clone, PartialEq)]
pub enum Roughness {
    /// Level road (z ≡ 0): rest and free-decay tests.
    Flat,
    /// First-order shaping filter with level `G_d(n0)` and pole `a = 2π n00` (MODEL.md §6).
    ShapingFilter { gd_n0_m3: f64, a_per_m: f64 },
    /// Harmonic superposition of `components` cosines over [n_min, n_max] (MODEL.md §6).
    Harmonic {
        gd_n0_m3: f64,
        waviness: f64,
        n_min_cycles_per_m: f64,
        n_max_cycles_per_m: f64,
        components: usize,
    },
    /// A measured profile; `file` as written in the scenario (the caller resolves and reads it).
    /// Used at its own resolution (its samples as they are, linear between them), or, when
    /// `resampled`, sampled onto the terrain's `spacing_m` grid.
    Measured { file: PathBuf, resampled: bool },
}

impl Roughness {
    /// The TOML name of the kind.
    pub fn kind_name(&self) -> &'static str {
        match self {
            Roughness::Flat => "flat",
            Roughness::ShapingFilter { .. } => "shaping-filter",
            Roughness::Harmonic { .. } => "harmonic",
            Roughness::Measured { .. } => "measured",
        }
    }
}

/// How the right track relates to the left one (random roughness only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Tracks {
    /// Independent realisations (the paper's "differential input").
    Independent,
    /// The right track is a copy of the left.
    Identical,
    /// `right = c · left + √(1 - c²) · independent`: correlation c, same spectrum.
    Coherent { coherence: f64 },
}

/// Validated terrain; fields are public so a caller can override the seed or envelope
/// ([`Terrain::build`] re-checks them).
#[derive(Debug, Clone, PartialEq)]
pub struct Terrain {
    pub roughness: Roughness,
    pub tracks: Tracks,
    pub spacing_m: f64,
    pub ramp_m: f64,
    pub seed: u64,
    pub envelope: Envelope,
    /// Added after the fade-in and before enveloping, in order.
    pub obstacles: Vec<Obstacle>,
}

/// The road before and after enveloping; both start at 0 and include the fade-in.
#[derive(Debug, Clone, PartialEq)]
pub struct TerrainProfiles {
    pub raw: Profile,
    pub enveloped: Profile,
}

impl Terrain {
    /// Generates (or takes the measured profile, at its own resolution or resampled to
    /// `spacing_m`) over [0, length_m], the last sample at or just past `length_m`; subtracts
    /// each track's start height, fades in over `ramp_m`, adds the obstacles and envelopes.
    /// `measured` must be Some exactly for `Roughness::Measured`. An obstacle that starts past
    /// `length_m` is an error: the road never reaches it.
    pub fn build(
        &self,
        length_m: f64,
        measured: Option<&Profile>,
    ) -> Result<TerrainProfiles, TerrainError> {
        self.check()?;
        if !(length_m.is_finite() && length_m > 0.0) {
            return Err(TerrainError::InvalidLength { length_m });
        }
        if let Some((index, o)) = self
            .obstacles
            .iter()
            .enumerate()
            .find(|(_, o)| o.at_m > length_m)
        {
            return Err(TerrainError::ObstaclePastTheEnd {
                index,
                at_m: o.at_m,
                length_m,
            });
        }
        let spacing_m = self.grid_spacing_m(measured);
        let samples = (length_m / spacing_m * (1.0 - 1e-12)).ceil() + 1.0;
        if samples > MAX_SAMPLES as f64 {
            return Err(TerrainError::TooManySamples {
                length_m,
                spacing_m,
                samples,
                limit: MAX_SAMPLES,
            });
        }
        if let Roughness::Harmonic { components, .. } = self.roughness {
            let terms = samples * components as f64;
            if terms > MAX_HARMONIC_TERMS {
                return Err(TerrainError::TooMuchWork {
                    what: format!(
                        "a harmonic road of {components} components over {samples} samples \
                         sums {terms:.3e} terms (limit {MAX_HARMONIC_TERMS:.0e}): use fewer \
                         components, a coarser spacing or a shorter road"
                    ),
                });
            }
        }
        let n = (samples as usize).max(2);
        let (mut left, mut right) = self.generate(n, spacing_m, length_m, measured)?;
        ramp::fade_in(&mut left, spacing_m, self.ramp_m);
        ramp::fade_in(&mut right, spacing_m, self.ramp_m);
        for o in &self.obstacles {
            o.add_to(Track::Left, &mut left, spacing_m);
            o.add_to(Track::Right, &mut right, spacing_m);
        }
        let env_left = self.envelope.apply(&left, spacing_m);
        let env_right = self.envelope.apply(&right, spacing_m);
        Ok(TerrainProfiles {
            raw: Profile::new(spacing_m, left, right)?,
            enveloped: Profile::new(spacing_m, env_left, env_right)?,
        })
    }

    /// The grid the built profiles have: the measured profile's own spacing unless it is to
    /// be resampled, else `spacing_m`.
    pub fn grid_spacing_m(&self, measured: Option<&Profile>) -> f64 {
        match (&self.roughness, measured) {
            (
                Roughness::Measured {
                    resampled: false, ..
                },
                Some(p),
            ) => p.spacing_m(),
            _ => self.spacing_m,
        }
    }

    /// Stationary variance of the random model in m² (shaping filter `π² G_d n0² / a`,
    /// harmonic `Σ G(n_j) Δn`); None for flat and measured roads.
    pub fn target_variance_m2(&self) -> Option<f64> {
        match self.roughness {
            Roughness::ShapingFilter { gd_n0_m3, a_per_m } => {
                Some(shaping_filter::variance_m2(gd_n0_m3, a_per_m))
            }
            Roughness::Harmonic {
                gd_n0_m3,
                waviness,
                n_min_cycles_per_m,
                n_max_cycles_per_m,
                components,
            } => Some(
                HarmonicRoad {
                    gd_n0_m3,
                    waviness,
                    n_min_cycles_per_m,
                    n_max_cycles_per_m,
                    components,
                }
                .variance_m2(),
            ),
            Roughness::Flat | Roughness::Measured { .. } => None,
        }
    }

    /// Both tracks, `n` samples each on a grid of `spacing_m`, before the start height is
    /// removed.
    fn generate(
        &self,
        n: usize,
        spacing_m: f64,
        length_m: f64,
        measured: Option<&Profile>,
    ) -> Result<(Vec<f64>, Vec<f64>), TerrainError> {
        match (&self.roughness, measured) {
            (Roughness::Measured { file, .. }, None) => Err(TerrainError::MeasuredMissing {
                file: file.display().to_string(),
            }),
            (Roughness::Measured { resampled, .. }, Some(p)) => {
                // Allow rounding in the caller's length arithmetic, not a missing stretch.
                if length_m > p.length_m() * (1.0 + 1e-9) {
                    return Err(TerrainError::MeasuredTooShort {
                        available_m: p.length_m(),
                        needed_m: length_m,
                    });
                }
                let at = |t: Track| -> Vec<f64> {
                    if *resampled {
                        (0..n).map(|j| p.height(t, j as f64 * spacing_m)).collect()
                    } else {
                        // its own samples, as they are (the last one repeated where the
                        // caller's rounding asks for one more)
                        let z = p.track(t);
                        (0..n).map(|j| z[j.min(z.len() - 1)]).collect()
                    }
                };
                Ok((at(Track::Left), at(Track::Right)))
            }
            (other, Some(_)) => Err(TerrainError::MeasuredUnexpected {
                kind: other.kind_name(),
            }),
            (Roughness::Flat, None) => Ok((vec![0.0; n], vec![0.0; n])),
            (Roughness::ShapingFilter { gd_n0_m3, a_per_m }, None) => {
                let (gd, a, ds) = (*gd_n0_m3, *a_per_m, spacing_m);
                Ok(self.random_tracks(n, |dev, out| shaping_filter::fill(gd, a, ds, dev, out)))
            }
            (
                &Roughness::Harmonic {
                    gd_n0_m3,
                    waviness,
                    n_min_cycles_per_m,
                    n_max_cycles_per_m,
                    components,
                },
                None,
            ) => {
                let road = HarmonicRoad {
                    gd_n0_m3,
                    waviness,
                    n_min_cycles_per_m,
                    n_max_cycles_per_m,
                    components,
                };
                Ok(self.random_tracks(n, |dev, out| road.fill(spacing_m, dev, out)))
            }
        }
    }

    /// Left from the left stream; right per [`Tracks`] with the right stream as its
    /// independent part.
    fn random_tracks(
        &self,
        n: usize,
        fill: impl Fn(&mut Deviates, &mut [f64]),
    ) -> (Vec<f64>, Vec<f64>) {
        let mut left = vec![0.0; n];
        fill(&mut Deviates::new(self.seed, LEFT_STREAM), &mut left);
        let right = match self.tracks {
            Tracks::Identical => left.clone(),
            Tracks::Independent | Tracks::Coherent { .. } => {
                let mut right = vec![0.0; n];
                fill(&mut Deviates::new(self.seed, RIGHT_STREAM), &mut right);
                if let Tracks::Coherent { coherence: c } = self.tracks {
                    let k = (1.0 - c * c).sqrt();
                    for (r, &l) in right.iter_mut().zip(&left) {
                        *r = c * l + k * *r;
                    }
                }
                right
            }
        };
        (left, right)
    }

    /// Re-checks the public fields against their plausible ranges (a caller may have
    /// overridden them after validation).
    fn check(&self) -> Result<(), TerrainError> {
        let bad = |field: &'static str, reason: String| {
            Err(TerrainError::InvalidParameter { field, reason })
        };
        let in_range = |field: &'static str, range: Range, v: f64| {
            range
                .check(v)
                .map(|_| ())
                .map_err(|reason| TerrainError::InvalidParameter { field, reason })
        };
        in_range("spacing_m", plausible::SPACING_M, self.spacing_m)?;
        in_range("ramp_m", plausible::RAMP_M, self.ramp_m)?;
        if let Tracks::Coherent { coherence } = self.tracks {
            in_range("tracks.coherence", plausible::COHERENCE, coherence)?;
        }
        match self.roughness {
            Roughness::Flat | Roughness::Measured { .. } => {}
            Roughness::ShapingFilter { gd_n0_m3, a_per_m } => {
                in_range("roughness.gd_n0_m3", plausible::GD_N0_M3, gd_n0_m3)?;
                let cut_on = a_per_m / (2.0 * std::f64::consts::PI);
                in_range(
                    "roughness.a_per_m / 2π",
                    plausible::CUT_ON_CYCLES_PER_M,
                    cut_on,
                )?;
            }
            Roughness::Harmonic {
                gd_n0_m3,
                waviness,
                n_min_cycles_per_m,
                n_max_cycles_per_m,
                components,
            } => {
                in_range("roughness.gd_n0_m3", plausible::GD_N0_M3, gd_n0_m3)?;
                in_range("roughness.waviness", plausible::WAVINESS, waviness)?;
                in_range(
                    "roughness.n_min_cycles_per_m",
                    plausible::BAND_EDGE_CYCLES_PER_M,
                    n_min_cycles_per_m,
                )?;
                if !(n_max_cycles_per_m.is_finite() && n_max_cycles_per_m > n_min_cycles_per_m) {
                    return bad(
                        "roughness.n_max_cycles_per_m",
                        format!("must be finite and above n_min (got {n_max_cycles_per_m})"),
                    );
                }
                let nyquist = 0.5 / self.spacing_m;
                if n_max_cycles_per_m > nyquist {
                    return bad(
                        "roughness.n_max_cycles_per_m",
                        format!(
                            "{n_max_cycles_per_m} cycles/m exceeds the grid's Nyquist frequency \
                             1/(2 spacing_m) = {nyquist} cycles/m"
                        ),
                    );
                }
                if !(1..=crate::spec::MAX_COMPONENTS).contains(&components) {
                    return bad(
                        "roughness.components",
                        format!(
                            "must be between 1 and {} (got {components})",
                            crate::spec::MAX_COMPONENTS
                        ),
                    );
                }
            }
        }
        if self.obstacles.len() > plausible::MAX_OBSTACLES {
            return bad(
                "obstacles",
                format!(
                    "{} obstacles: at most {} fit on one road",
                    self.obstacles.len(),
                    plausible::MAX_OBSTACLES
                ),
            );
        }
        for o in &self.obstacles {
            o.check().map_err(|e| TerrainError::InvalidParameter {
                field: "obstacles",
                reason: e.to_string(),
            })?;
        }
        match self.envelope {
            Envelope::None => Ok(()),
            Envelope::MovingAverage { window_m } => {
                in_range("envelope.window_m", plausible::WINDOW_M, window_m)
            }
            Envelope::Disc { radius_m, pitch_m } => {
                in_range("envelope.radius_m", plausible::RADIUS_M, radius_m)?;
                in_range("envelope.pitch_m", plausible::PITCH_M, pitch_m)
            }
        }
    }
}
