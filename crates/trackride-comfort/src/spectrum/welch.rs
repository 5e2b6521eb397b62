//! Welch power spectral density (MODEL.md §7), with `scipy.signal.welch` default semantics.

use crate::error::{SignalError, check_signal};

/// One-sided power spectral density, in (signal unit)²/Hz.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Psd {
    /// Bin frequencies `k fs / segment_len`, k = 0..=segment_len/2.
    pub freq_hz: Vec<f64>,
    /// Density at each bin, (unit)²/Hz.
    pub density: Vec<f64>,
}

impl Psd {
    /// Bin spacing `fs / segment_len` (Hz); 0 for a one-bin PSD.
    pub fn df_hz(&self) -> f64 {
        if self.freq_hz.len() > 1 {
            self.freq_hz[1] - self.freq_hz[0]
        } else {
            0.0
        }
    }

    /// `Σ density · df`: the mean square the PSD accounts for (≈ variance of the input).
    pub fn mean_square(&self) -> f64 {
        self.density.iter().sum::<f64>() * self.df_hz()
    }
}

/// Smallest segment the estimator accepts.
pub const MIN_SEGMENT_LEN: usize = 4;

/// Welch PSD of `x` sampled at `fs_hz`, with segments of `segment_len` samples.
///
/// Same conventions as `scipy.signal.welch(x, fs, nperseg=segment_len)` with its defaults:
/// periodic Hann window `w[n] = ½ − ½ cos(2πn/N)`, overlap `N/2` (floor), segments start every
/// `N − N/2` samples and a trailing partial segment is dropped, each segment's mean is removed,
/// FFT length `N`. Normalisation: `P[k] = c |Σ w[n] x[n] e^{−2πikn/N}|² / (fs Σ w²)`, averaged
/// over segments, with `c = 2` except `c = 1` at DC and (N even) at Nyquist. So
/// `Σ P df ≈ var(x)` (Parseval), exactly `Σ (w x)² / Σ w²` per segment.
pub fn welch(x: &[f64], fs_hz: f64, segment_len: usize) -> Result<Psd, SignalError> {
    check_signal(x, fs_hz, MIN_SEGMENT_LEN, "welch")?;
    if segment_len < MIN_SEGMENT_LEN {
        return Err(SignalError::SegmentTooShort {
            segment_len,
            min: MIN_SEGMENT_LEN,
        });
    }
    if segment_len > x.len() {
        return Err(SignalError::SegmentTooLong {
            segment_len,
            signal_len: x.len(),
        });
    }

    let n = segment_len;
    let overlap = n / 2;
    let step = n - overlap;
    let n_segments = (x.len() - overlap) / step;
    let window = periodic_hann(n);
    let window_power: f64 = window.iter().map(|w| w * w).sum();

    let fft = crate::fft_plans::forward(n);
    let mut frame = fft.make_input_vec();
    let mut bins = fft.make_output_vec();
    let mut scratch = fft.make_scratch_vec();
    let mut acc = vec![0.0; bins.len()];

    for s in 0..n_segments {
        let seg = &x[s * step..s * step + n];
        let mean = seg.iter().sum::<f64>() / n as f64;
        for ((f, &v), &w) in frame.iter_mut().zip(seg).zip(&window) {
            *f = (v - mean) * w;
        }
        fft.process_with_scratch(&mut frame, &mut bins, &mut scratch)
            .expect("buffers come from the plan");
        for (a, b) in acc.iter_mut().zip(&bins) {
            *a += b.norm_sqr();
        }
    }

    let scale = 1.0 / (fs_hz * window_power * n_segments as f64);
    let last = acc.len() - 1;
    let density = acc
        .iter()
        .enumerate()
        .map(|(k, &p)| {
            let one_sided = if k == 0 || (n.is_multiple_of(2) && k == last) {
                1.0
            } else {
                2.0
            };
            p * scale * one_sided
        })
        .collect();
    let freq_hz = (0..acc.len())
        .map(|k| k as f64 * fs_hz / n as f64)
        .collect();
    Ok(Psd { freq_hz, density })
}

/// Periodic (DFT-even) Hann window of length `n`, as `scipy.signal.get_window("hann", n)`.
pub(crate) fn periodic_hann(n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn bin_centred_sine_integrates_to_half_amplitude_squared() {
        let (fs, n, a) = (100.0, 256, 1.7);
        let f0 = 10.0 * fs / n as f64;
        let x: Vec<f64> = (0..4096)
            .map(|i| a * (2.0 * PI * f0 * i as f64 / fs + 0.3).sin())
            .collect();
        let psd = welch(&x, fs, n).unwrap();
        assert!((psd.mean_square() - a * a / 2.0).abs() < 1e-12);
        let peak = psd
            .density
            .iter()
            .enumerate()
            .max_by(|a, b| a.1.total_cmp(b.1))
            .unwrap()
            .0;
        assert_eq!(peak, 10);
    }

    #[test]
    fn constant_offset_is_removed_per_segment() {
        let x = vec![3.0; 64];
        let psd = welch(&x, 10.0, 16).unwrap();
        assert!(psd.density.iter().all(|d| d.abs() < 1e-25));
    }

    #[test]
    fn frequency_grid_and_length() {
        let psd = welch(&[0.0, 1.0, 0.0, -1.0, 0.0, 1.0, 0.0], 8.0, 5).unwrap();
        assert_eq!(psd.freq_hz, vec![0.0, 1.6, 3.2]);
        let psd = welch(&[1.0; 40], 8.0, 8).unwrap();
        assert_eq!(psd.freq_hz.len(), 5);
        assert_eq!(psd.freq_hz[4], 4.0);
    }

    #[test]
    fn periodic_hann_matches_definition() {
        let w = periodic_hann(4);
        let expect = [0.0, 0.5, 1.0, 0.5];
        for (a, b) in w.iter().zip(expect) {
            assert!((a - b).abs() < 1e-15);
        }
    }

    #[test]
    fn rejects_bad_input() {
        let x = vec![0.0; 32];
        assert!(matches!(
            welch(&x, 10.0, 64),
            Err(SignalError::SegmentTooLong { .. })
        ));
        assert!(matches!(
            welch(&x, 10.0, 2),
            Err(SignalError::SegmentTooShort { .. })
        ));
        assert!(matches!(
            welch(&x, 0.0, 8),
            Err(SignalError::InvalidSampleRate { .. })
        ));
        let mut y = x.clone();
        y[7] = f64::NAN;
        assert!(matches!(
            welch(&y, 10.0, 8),
            Err(SignalError::NonFiniteSample { index: 7, .. })
        ));
    }
}
