//! Single-sided FFT amplitude spectrum.

use crate::error::{SignalError, check_signal};

/// Single-sided peak-amplitude spectrum: a sine of amplitude A on a bin reads A there.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Spectrum {
    /// Bin frequencies `k fs / N`, k = 0..=N/2.
    pub freq_hz: Vec<f64>,
    /// Peak amplitude per bin, in the signal's unit.
    pub amplitude: Vec<f64>,
}

/// Amplitude spectrum of the whole of `x` (rectangular window, no detrend, FFT length N = len).
///
/// Normalisation: `A[k] = 2 |X[k]| / N`, except `|X[0]| / N` (the mean) and, for even N,
/// `|X[N/2]| / N`, with `X[k] = Σ x[n] e^{−2πikn/N}`.
pub fn amplitude_spectrum(x: &[f64], fs_hz: f64) -> Result<Spectrum, SignalError> {
    check_signal(x, fs_hz, 2, "amplitude_spectrum")?;
    let n = x.len();
    let bins = forward_fft(x);
    let last = bins.len() - 1;
    let amplitude = bins
        .iter()
        .enumerate()
        .map(|(k, b)| {
            let one_sided = if k == 0 || (n.is_multiple_of(2) && k == last) {
                1.0
            } else {
                2.0
            };
            one_sided * b.norm() / n as f64
        })
        .collect();
    let freq_hz = (0..bins.len())
        .map(|k| k as f64 * fs_hz / n as f64)
        .collect();
    Ok(Spectrum { freq_hz, amplitude })
}

/// Unnormalised real FFT of the whole of `x` (bins 0..=N/2).
pub(crate) fn forward_fft(x: &[f64]) -> Vec<realfft::num_complex::Complex<f64>> {
    let fft = crate::fft_plans::forward(x.len());
    let mut input = x.to_vec();
    let mut bins = fft.make_output_vec();
    fft.process(&mut input, &mut bins)
        .expect("buffers come from the plan");
    bins
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn bin_centred_sine_and_offset_read_their_amplitudes() {
        let (fs, n) = (64.0, 256);
        let x: Vec<f64> = (0..n)
            .map(|i| 0.25 + 1.5 * (2.0 * PI * 5.0 * i as f64 / fs + 1.0).cos())
            .collect();
        let s = amplitude_spectrum(&x, fs).unwrap();
        assert_eq!(s.freq_hz[20], 5.0);
        assert!((s.amplitude[0] - 0.25).abs() < 1e-12);
        assert!((s.amplitude[20] - 1.5).abs() < 1e-12);
        let others: f64 = s
            .amplitude
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != 0 && *k != 20)
            .map(|(_, a)| a)
            .sum();
        assert!(others < 1e-10);
    }

    #[test]
    fn nyquist_tone_is_not_doubled() {
        let x: Vec<f64> = (0..16)
            .map(|i| if i % 2 == 0 { 0.7 } else { -0.7 })
            .collect();
        let s = amplitude_spectrum(&x, 10.0).unwrap();
        assert!((s.amplitude[8] - 0.7).abs() < 1e-12);
        assert_eq!(s.freq_hz[8], 5.0);
    }

    #[test]
    fn rejects_single_sample() {
        assert!(matches!(
            amplitude_spectrum(&[1.0], 10.0),
            Err(SignalError::TooFewSamples { .. })
        ));
    }
}
