//! Free decay of the non-linear equations at small amplitude, and the peak of its spectrum:
//! the check that a linear mode frequency is the one the non-linear model actually rings at.

use crate::error::{ValidateError, positive};
use std::f64::consts::PI;
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::simulate::free_motion;
use trackride_core::{Formulation, IntegratorChoice, Observer, Sample};

/// |Σ w_n x_n e^{-2πi f n/fs}| of the Hann-windowed record at one frequency.
fn dft_magnitude(x: &[f64], fs_hz: f64, f_hz: f64) -> f64 {
    let n = x.len() as f64;
    let (mut re, mut im) = (0.0, 0.0);
    let dphi = 2.0 * PI * f_hz / fs_hz;
    for (i, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * i as f64 / n).cos();
        let (s, c) = (dphi * i as f64).sin_cos();
        re += w * v * c;
        im -= w * v * s;
    }
    re.hypot(im)
}

/// Frequency of the highest peak of the Hann-windowed amplitude spectrum of `x` inside
/// `band_hz`, Hz: a scan at an eighth of the record's resolution 1/T, then golden-section
/// refinement of the best bracket (the spectrum is evaluated directly, not on FFT bins).
pub fn spectrum_peak_hz(x: &[f64], fs_hz: f64, band_hz: (f64, f64)) -> Result<f64, ValidateError> {
    let fs_hz = positive("fs_hz", fs_hz)?;
    let (lo, hi) = band_hz;
    if !(lo.is_finite() && hi.is_finite() && 0.0 <= lo && lo < hi && hi <= fs_hz / 2.0) {
        return Err(ValidateError::Parameter {
            field: "band_hz",
            reason: format!(
                "must satisfy 0 ≤ low < high ≤ fs/2 = {}, got ({lo}, {hi})",
                fs_hz / 2.0
            ),
        });
    }
    if x.len() < 16 {
        return Err(ValidateError::Spectrum(format!(
            "a record of {} samples is too short",
            x.len()
        )));
    }
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let x: Vec<f64> = x.iter().map(|v| v - mean).collect();
    let df = fs_hz / x.len() as f64 / 8.0;
    let n = ((hi - lo) / df).ceil() as usize + 1;
    let (mut best, mut best_mag) = (lo, -1.0);
    for i in 0..n {
        let f = (lo + i as f64 * df).min(hi);
        let m = dft_magnitude(&x, fs_hz, f);
        if m > best_mag {
            best = f;
            best_mag = m;
        }
    }
    let (mut a, mut b) = ((best - df).max(lo), (best + df).min(hi));
    let r = (5f64.sqrt() - 1.0) / 2.0;
    for _ in 0..60 {
        let (c, d) = (b - r * (b - a), a + r * (b - a));
        if dft_magnitude(&x, fs_hz, c) > dft_magnitude(&x, fs_hz, d) {
            b = d;
        } else {
            a = c;
        }
    }
    Ok(0.5 * (a + b))
}

/// Keeps one generalised coordinate of every sample.
struct Coordinate {
    index: usize,
    values: Vec<f64>,
}

impl Observer for Coordinate {
    fn observe(&mut self, s: &Sample<'_>) {
        self.values.push(s.state[self.index]);
    }
}

/// A free-decay experiment: release from `amplitude × shape` at rest and watch one coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct FreeDecay {
    /// Initial displacement in the 17 coordinates, scaled so the largest is `amplitude`.
    pub shape: Vec<f64>,
    /// Largest initial displacement, m or rad (small: the linear range).
    pub amplitude: f64,
    /// Coordinate whose spectrum is taken (0 bounce, 1 pitch, 2 roll, 3 + k arm k).
    pub coordinate: usize,
    pub duration_s: f64,
    pub rate_hz: f64,
    /// Where to look for the peak, Hz.
    pub band_hz: (f64, f64),
}

/// Run the experiment (Dopri5, rtol = atol = 1e-10, steps ≤ 1 ms) and return the spectrum peak, Hz.
pub fn free_decay_peak_hz(model: &dyn Formulation, e: &FreeDecay) -> Result<f64, ValidateError> {
    let dof = model.layout().dof();
    if e.shape.len() != dof {
        return Err(ValidateError::Parameter {
            field: "shape",
            reason: format!("needs {dof} components, got {}", e.shape.len()),
        });
    }
    let amplitude = positive("amplitude", e.amplitude)?;
    let duration = positive("duration_s", e.duration_s)?;
    let rate = positive("rate_hz", e.rate_hz)?;
    if e.coordinate >= dof {
        return Err(ValidateError::Parameter {
            field: "coordinate",
            reason: format!("must be below {dof}, got {}", e.coordinate),
        });
    }
    let max = e.shape.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let mut y0 = vec![0.0; 2 * dof];
    for (y, s) in y0.iter_mut().zip(&e.shape) {
        *y = amplitude * s / max;
    }
    let integrator = IntegratorChoice::dopri5(AdaptiveParameters {
        rtol: 1e-10,
        atol: 1e-10,
        max_step_s: 1e-3,
        min_step_s: 1e-14,
        ..AdaptiveParameters::default()
    });
    let mut rec = Coordinate {
        index: e.coordinate,
        values: Vec::new(),
    };
    free_motion(model, &y0, duration, rate, integrator, &mut rec).map_err(|source| {
        crate::ValidateError::Simulation {
            formulation: model.name(),
            source,
        }
    })?;
    spectrum_peak_hz(&rec.values, rate, e.band_hz)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decaying sinusoid between two bins: the peak is found far inside one bin width.
    #[test]
    fn peak_of_a_damped_sinusoid_between_bins() {
        let (fs, f0) = (100.0, 3.217);
        let x: Vec<f64> = (0..2000)
            .map(|i| {
                let t = i as f64 / fs;
                (-0.02 * t).exp() * (2.0 * PI * f0 * t + 0.3).cos() + 0.1
            })
            .collect();
        let f = spectrum_peak_hz(&x, fs, (1.0, 10.0)).unwrap();
        assert!((f - f0).abs() < 0.005, "{f}");
    }

    #[test]
    fn bad_band_names_the_field() {
        let e = spectrum_peak_hz(&[0.0; 100], 10.0, (3.0, 8.0)).unwrap_err();
        assert!(
            matches!(
                e,
                ValidateError::Parameter {
                    field: "band_hz",
                    ..
                }
            ),
            "{e}"
        );
    }
}
