//! Absorbed power, the US Army / NRMM 6 W ride criterion (MODEL.md §7).

use realfft::num_complex::Complex;

use crate::error::{SignalError, check_signal};
use crate::frequency_filter::{self, Analogue};

/// Metres per foot: the filter takes acceleration in ft/s².
pub const M_PER_FT: f64 = 0.3048;

/// Vertical absorbed-power filter `H(s) = 14.5 s (s + 44) / ((s + 63)(s² + 24 s + 750))`,
/// s = j2πf; output² is watts for input in ft/s².
pub fn absorbed_power_response(f_hz: f64) -> Complex<f64> {
    let s = Complex::new(0.0, 2.0 * std::f64::consts::PI * f_hz);
    14.5 * s * (s + 44.0) / ((s + 63.0) * (s * s + 24.0 * s + 750.0))
}

/// Slowest pole of [`absorbed_power_response`] (s = −63 and −12 ± 24.6i), decay rate in 1/s.
pub(crate) const ABSORBED_POWER_SLOWEST_DECAY_PER_S: f64 = 12.0;

/// The absorbed-power response as a filter for `frequency_filter`.
pub(crate) fn filter() -> Analogue<impl Fn(f64) -> Complex<f64>> {
    Analogue {
        response: absorbed_power_response,
        slowest_decay_per_s: ABSORBED_POWER_SLOWEST_DECAY_PER_S,
    }
}

/// Absorbed power (W): mean square of the vertical acceleration (m/s², converted to ft/s²)
/// through [`absorbed_power_response`], applied exactly in the frequency domain from rest
/// (as `iso2631::weight`), averaged over the whole record. The filtered signal is summed as it
/// streams past, not stored.
pub fn absorbed_power_w(acc_vertical_m_s2: &[f64], fs_hz: f64) -> Result<f64, SignalError> {
    check_signal(acc_vertical_m_s2, fs_hz, 2, "absorbed_power_w")?;
    let mut sum_sq = 0.0;
    frequency_filter::filter_chunks(
        acc_vertical_m_s2,
        fs_hz,
        &filter(),
        |a| a / M_PER_FT,
        |y| {
            for v in y {
                sum_sq += v * v;
            }
        },
    );
    Ok(sum_sq / acc_vertical_m_s2.len() as f64)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn response_limits() {
        assert_eq!(absorbed_power_response(0.0).norm(), 0.0);
        // High frequency: H → 14.5 / s.
        let f = 1e5;
        let h = absorbed_power_response(f).norm();
        assert!((h * 2.0 * std::f64::consts::PI * f / 14.5 - 1.0).abs() < 1e-3);
    }

    /// The poles of the denominator (s + 63)(s² + 24 s + 750): the slowest decays at 12/s.
    #[test]
    fn slowest_pole() {
        let disc: f64 = 24.0 * 24.0 - 4.0 * 750.0;
        assert!(disc < 0.0);
        assert_eq!(
            ABSORBED_POWER_SLOWEST_DECAY_PER_S,
            (24.0f64 / 2.0).min(63.0)
        );
    }

    #[test]
    fn rejects_bad_input() {
        assert!(absorbed_power_w(&[1.0, 2.0], -1.0).is_err());
        assert!(absorbed_power_w(&[1.0], 100.0).is_err());
    }
}
