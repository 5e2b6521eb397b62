//! Plausible ranges of the terrain's parameters (docs/RANGES.md): a value outside its range is
//! an error that states the range, so a typo or a mutated file (1e300, -0, NaN) never reaches
//! the generators as a road that means nothing (a flat profile, an obstacle that vanishes).
//! The scenario's own ranges (speed, duration, output rate) use the same type.

/// A closed interval `[min, max]` of plausible values of one parameter, in `unit`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    pub min: f64,
    pub max: f64,
    /// Unit as written after the numbers in a message ("m", "m³", "cycles/m"); may be empty.
    pub unit: &'static str,
}

impl Range {
    pub const fn new(min: f64, max: f64, unit: &'static str) -> Range {
        Range { min, max, unit }
    }

    /// Whether `value` lies in the range (never for NaN).
    pub fn contains(&self, value: f64) -> bool {
        value >= self.min && value <= self.max
    }

    /// `value`, or why it is out of range: "must lie in the plausible range 0.001 to 1 m, got 0".
    pub fn check(&self, value: f64) -> Result<f64, String> {
        if self.contains(value) {
            Ok(value)
        } else {
            Err(format!(
                "must lie in the plausible range {self}, got {}",
                Number(value)
            ))
        }
    }
}

impl std::fmt::Display for Range {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} to {}", Number(self.min), Number(self.max))?;
        if !self.unit.is_empty() {
            write!(f, " {}", self.unit)?;
        }
        Ok(())
    }
}

/// A number as a person writes it: plain when moderate, in exponent form when very large or
/// small (`1e300`, not three hundred digits).
pub struct Number(pub f64);

impl std::fmt::Display for Number {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-4..1e7).contains(&v.abs()) {
            write!(f, "{v}")
        } else {
            write!(f, "{v:e}")
        }
    }
}

/// Grid spacing of a generated (or resampled) road.
pub const SPACING_M: Range = Range::new(1e-3, 1.0, "m");
/// Half-cosine fade-in length.
pub const RAMP_M: Range = Range::new(0.0, 1000.0, "m");
/// ISO 8608 level `G_d(n0)`: well below class A to well above class H.
pub const GD_N0_M3: Range = Range::new(1e-7, 1.0, "m³");
/// Stationary variance of a shaping-filter road (σ up to 1 m).
pub const VARIANCE_M2: Range = Range::new(1e-8, 1.0, "m²");
/// Shaping-filter cut-on `n00`, given or implied by the variance (wavelengths 1 m to 100 km).
pub const CUT_ON_CYCLES_PER_M: Range = Range::new(1e-5, 1.0, "cycles/m");
/// Harmonic band edges.
pub const BAND_EDGE_CYCLES_PER_M: Range = Range::new(1e-5, 100.0, "cycles/m");
/// ISO 8608 waviness `w` (2 in the standard).
pub const WAVINESS: Range = Range::new(0.5, 5.0, "");
/// Correlation of the two tracks.
pub const COHERENCE: Range = Range::new(0.0, 1.0, "");
/// Road-wheel radius of the disc envelope.
pub const RADIUS_M: Range = Range::new(0.05, 2.0, "m");
/// Track pitch averaged over after the disc.
pub const PITCH_M: Range = Range::new(0.01, 2.0, "m");
/// Moving-average window.
pub const WINDOW_M: Range = Range::new(1e-3, 100.0, "m");

/// Most obstacles one road may carry.
pub const MAX_OBSTACLES: usize = 10_000;
/// Half-round height (its radius).
pub const HALF_ROUND_HEIGHT_M: Range = Range::new(0.0, 2.0, "m");
/// Step height (negative: a step down).
pub const STEP_HEIGHT_M: Range = Range::new(-2.0, 2.0, "m");
pub const TRENCH_DEPTH_M: Range = Range::new(0.0, 2.0, "m");
pub const TRENCH_WIDTH_M: Range = Range::new(0.01, 50.0, "m");
/// Ramp rise (negative: falling).
pub const RAMP_HEIGHT_M: Range = Range::new(-10.0, 10.0, "m");
pub const RAMP_LENGTH_M: Range = Range::new(0.1, 1000.0, "m");
pub const WASHBOARD_AMPLITUDE_M: Range = Range::new(0.0, 0.5, "m");
pub const WASHBOARD_WAVELENGTH_M: Range = Range::new(0.05, 100.0, "m");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_outside_or_nan_is_refused_with_the_range_in_the_message() {
        assert_eq!(SPACING_M.check(0.05), Ok(0.05));
        assert_eq!(SPACING_M.check(1.0), Ok(1.0));
        assert_eq!(
            SPACING_M.check(1e300).unwrap_err(),
            "must lie in the plausible range 0.001 to 1 m, got 1e300"
        );
        assert!(SPACING_M.check(f64::NAN).is_err());
        assert!(SPACING_M.check(-0.0).is_err());
        assert_eq!(WAVINESS.to_string(), "0.5 to 5");
        assert_eq!(GD_N0_M3.to_string(), "1e-7 to 1 m³");
    }
}
