//! The 4-pole Butterworth low-pass NRMM applies to the driver's acceleration before taking the
//! 2.5 g peak (30 Hz corner), as two biquads from the bilinear transform with the corner
//! pre-warped, so the digital response is exactly Butterworth in `tan(π f / fs)`.

use std::f64::consts::PI;

/// The NRMM corner for the obstacle-shock criterion, Hz.
pub const SHOCK_CORNER_HZ: f64 = 30.0;

/// Causal (as an analogue filter in the instrument would act, delaying the peak) or zero-phase
/// (forward then backward: no delay, magnitude squared, so -6 dB at the corner).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FilterPhase {
    #[default]
    Causal,
    ZeroPhase,
}

/// One direct-form-II-transposed second-order section, `a0` normalised to 1.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Low-pass section of quality factor `q` at pre-warped `k = tan(π fc / fs)`.
    fn low_pass(k: f64, q: f64) -> Biquad {
        let k2 = k * k;
        let norm = 1.0 / (1.0 + k / q + k2);
        let b0 = k2 * norm;
        Biquad {
            b: [b0, 2.0 * b0, b0],
            a: [2.0 * (k2 - 1.0) * norm, (1.0 - k / q + k2) * norm],
        }
    }

    fn run(&self, x: &mut [f64]) {
        let (mut s1, mut s2) = (0.0, 0.0);
        for v in x.iter_mut() {
            let y = self.b[0] * *v + s1;
            s1 = self.b[1] * *v - self.a[0] * y + s2;
            s2 = self.b[2] * *v - self.a[1] * y;
            *v = y;
        }
    }
}

/// A 4-pole Butterworth low-pass at `corner_hz` for samples at `fs_hz`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Butterworth4 {
    sections: [Biquad; 2],
    k: f64,
}

/// Why a filter cannot be built.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "low-pass filter: corner {corner_hz} Hz must be positive and below the Nyquist frequency {nyquist_hz:.1} Hz"
)]
pub struct FilterError {
    pub corner_hz: f64,
    pub nyquist_hz: f64,
}

impl Butterworth4 {
    pub fn new(corner_hz: f64, fs_hz: f64) -> Result<Butterworth4, FilterError> {
        let nyquist_hz = 0.5 * fs_hz;
        if !(corner_hz.is_finite()
            && corner_hz > 0.0
            && fs_hz.is_finite()
            && corner_hz < nyquist_hz)
        {
            return Err(FilterError {
                corner_hz,
                nyquist_hz,
            });
        }
        let k = (PI * corner_hz / fs_hz).tan();
        // Pole pairs of the 4th-order Butterworth at ±22.5° and ±67.5° from the real axis.
        let q = |deg: f64| 1.0 / (2.0 * deg.to_radians().cos());
        Ok(Butterworth4 {
            sections: [Biquad::low_pass(k, q(22.5)), Biquad::low_pass(k, q(67.5))],
            k,
        })
    }

    /// Gain of one causal pass at `f_hz`: `1 / √(1 + (tan(π f/fs) / tan(π fc/fs))⁸)`.
    pub fn gain(&self, f_hz: f64, fs_hz: f64) -> f64 {
        let r = (PI * f_hz / fs_hz).tan() / self.k;
        1.0 / (1.0 + r.powi(8)).sqrt()
    }

    /// Filters `x` in place from rest (zero initial state).
    pub fn apply(&self, x: &mut [f64], phase: FilterPhase) {
        for s in &self.sections {
            s.run(x);
        }
        if phase == FilterPhase::ZeroPhase {
            x.reverse();
            for s in &self.sections {
                s.run(x);
            }
            x.reverse();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn steady_amplitude(f_hz: f64, fs_hz: f64, phase: FilterPhase) -> f64 {
        let n = (fs_hz * 4.0) as usize;
        let mut x: Vec<f64> = (0..n)
            .map(|i| (2.0 * PI * f_hz * i as f64 / fs_hz).sin())
            .collect();
        Butterworth4::new(SHOCK_CORNER_HZ, fs_hz)
            .unwrap()
            .apply(&mut x, phase);
        x[n / 4..3 * n / 4]
            .iter()
            .fold(0.0, |m: f64, v| m.max(v.abs()))
    }

    #[test]
    fn steady_sine_gain_matches_the_butterworth_law() {
        let fs = 1000.0;
        let filter = Butterworth4::new(SHOCK_CORNER_HZ, fs).unwrap();
        for f in [2.0, 15.0, 30.0, 45.0, 90.0] {
            let g = filter.gain(f, fs);
            let causal = steady_amplitude(f, fs, FilterPhase::Causal);
            let zero = steady_amplitude(f, fs, FilterPhase::ZeroPhase);
            assert!((causal - g).abs() < 2e-3, "{f} Hz: {causal} vs {g}");
            assert!(
                (zero - g * g).abs() < 2e-3,
                "{f} Hz zero-phase: {zero} vs {}",
                g * g
            );
        }
        assert!((filter.gain(30.0, fs) - 0.5f64.sqrt()).abs() < 1e-12);
    }

    #[test]
    fn unit_dc_gain_and_zero_phase_keeps_a_slow_peak_in_place() {
        let fs = 500.0;
        let filter = Butterworth4::new(SHOCK_CORNER_HZ, fs).unwrap();
        let mut step = vec![1.0; 2000];
        filter.apply(&mut step, FilterPhase::Causal);
        assert!((step[1999] - 1.0).abs() < 1e-12);
        // A 2 Hz Gaussian pulse: the zero-phase output peaks at the same sample.
        let pulse: Vec<f64> = (0..1000)
            .map(|i| (-((i as f64 - 500.0) / 40.0).powi(2)).exp())
            .collect();
        let mut y = pulse.clone();
        filter.apply(&mut y, FilterPhase::ZeroPhase);
        let argmax = |v: &[f64]| {
            v.iter()
                .enumerate()
                .fold((0, f64::MIN), |b, (i, &x)| if x > b.1 { (i, x) } else { b })
                .0
        };
        assert_eq!(argmax(&y), 500);
    }

    #[test]
    fn corner_must_lie_below_nyquist() {
        assert!(Butterworth4::new(30.0, 50.0).is_err());
        assert!(Butterworth4::new(0.0, 500.0).is_err());
        assert!(Butterworth4::new(30.0, f64::NAN).is_err());
    }
}
