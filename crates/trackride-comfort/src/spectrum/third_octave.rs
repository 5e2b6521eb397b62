//! One-third-octave band RMS (IEC 61260-1 base-10 bands, MODEL.md §7).

use super::periodogram::range_powers;
use crate::error::{SignalError, check_signal};

/// One one-third-octave band and the RMS of the signal inside it.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Band {
    /// Exact mid-band frequency `10^(n/10)` Hz.
    pub fc_hz: f64,
    /// Lower edge `fc · 10^(−1/20)` Hz (inclusive).
    pub f_lo_hz: f64,
    /// Upper edge `fc · 10^(+1/20)` Hz (exclusive).
    pub f_hi_hz: f64,
    /// RMS of the FFT bins inside the edges, in the signal's unit.
    pub rms: f64,
}

impl Band {
    /// Band `n` of the base-10 series (n = 0 is 1 Hz, n = 10 is 10 Hz), with zero RMS.
    pub fn nominal(n: i32) -> Band {
        Band {
            fc_hz: 10f64.powf(f64::from(n) / 10.0),
            f_lo_hz: band_edge_hz(n),
            f_hi_hz: band_edge_hz(n + 1),
            rms: 0.0,
        }
    }
}

/// Lower edge of band `n`, `10^((2n − 1)/20)`; one expression so adjacent edges are bit-equal.
fn band_edge_hz(n: i32) -> f64 {
    10f64.powf(f64::from(2 * n - 1) / 20.0)
}

/// Band index whose exact centre is nearest `f_hz` (used to turn nominal limits into bands).
pub(crate) fn band_index(f_hz: f64) -> i32 {
    (10.0 * f_hz.log10()).round() as i32
}

/// RMS in every base-10 one-third-octave band whose nominal centre lies in `[f_min_hz, f_max_hz]`.
///
/// `f_min_hz` and `f_max_hz` are rounded to the nearest band (0.5 → the 0.501 Hz band, 80 → the
/// 79.4 Hz band). The whole signal is transformed once (rectangular window, no padding); each
/// one-sided bin's power `2|X[k]|²/N²` (DC and Nyquist `|X[k]|²/N²`) is added to the band with
/// `f_lo ≤ f_k < f_hi`, so Σ rms² over the bands ≤ the mean square (Parseval). Long records are
/// transformed in pieces, never holding the whole spectrum (≈ 1 MiB of work space for up to
/// 4 M samples, see `periodogram`). Errors if the top
/// band's upper edge passes Nyquist, or the bottom band is narrower than the bin spacing `fs/N`
/// (the signal is too short to resolve it).
pub fn third_octave_bands(
    x: &[f64],
    fs_hz: f64,
    f_min_hz: f64,
    f_max_hz: f64,
) -> Result<Vec<Band>, SignalError> {
    check_signal(x, fs_hz, 2, "third_octave_bands")?;
    if !(f_min_hz.is_finite() && f_min_hz > 0.0) {
        return Err(SignalError::InvalidFrequency {
            field: "f_min_hz",
            value: f_min_hz,
            reason: "must be finite and > 0",
        });
    }
    if !(f_max_hz.is_finite() && f_max_hz >= f_min_hz) {
        return Err(SignalError::InvalidFrequency {
            field: "f_max_hz",
            value: f_max_hz,
            reason: "must be finite and ≥ f_min_hz",
        });
    }
    let (n_lo, n_hi) = (band_index(f_min_hz), band_index(f_max_hz));
    let n = x.len();
    let df_hz = fs_hz / n as f64;
    let top = Band::nominal(n_hi);
    if top.f_hi_hz > fs_hz / 2.0 {
        return Err(SignalError::InvalidFrequency {
            field: "f_max_hz",
            value: f_max_hz,
            reason: "the top band's upper edge lies above the Nyquist frequency fs_hz/2",
        });
    }
    let bottom = Band::nominal(n_lo);
    let bandwidth_hz = bottom.f_hi_hz - bottom.f_lo_hz;
    if bandwidth_hz < df_hz {
        return Err(SignalError::BandNotResolved {
            fc_hz: bottom.fc_hz,
            bandwidth_hz,
            df_hz,
            min_duration_s: 1.0 / bandwidth_hz,
        });
    }

    // First bin at or above `f_hz`.
    let first_bin_at = |f_hz: f64| {
        let mut k = (f_hz / df_hz).ceil() as usize;
        while k > 0 && (k - 1) as f64 * df_hz >= f_hz {
            k -= 1;
        }
        while (k as f64) * df_hz < f_hz {
            k += 1;
        }
        k
    };
    let mut bands: Vec<Band> = (n_lo..=n_hi).map(Band::nominal).collect();
    let ranges: Vec<(usize, usize)> = bands
        .iter()
        .map(|b| (first_bin_at(b.f_lo_hz), first_bin_at(b.f_hi_hz)))
        .collect();
    for (band, power) in bands.iter_mut().zip(range_powers(x, &ranges)) {
        band.rms = power.sqrt();
    }
    Ok(bands)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn centres_and_edges_follow_iec_61260() {
        let b = Band::nominal(8);
        assert!((b.fc_hz - 6.309_573_444_801_933).abs() < 1e-12);
        assert!((b.f_lo_hz - b.fc_hz * 10f64.powf(-0.05)).abs() < 1e-12);
        assert!((b.f_hi_hz - b.fc_hz * 10f64.powf(0.05)).abs() < 1e-12);
        assert_eq!(Band::nominal(8).f_hi_hz, Band::nominal(9).f_lo_hz);
        assert_eq!(Band::nominal(10).fc_hz, 10.0);
        assert_eq!(band_index(0.5), -3);
        assert_eq!(band_index(80.0), 19);
        assert_eq!(band_index(1.0), 0);
    }

    #[test]
    fn sine_lands_in_its_band_only() {
        let (fs, n, a) = (256.0, 256 * 20, 0.8);
        let x: Vec<f64> = (0..n)
            .map(|i| a * (2.0 * PI * 6.3 * i as f64 / fs).sin())
            .collect();
        let bands = third_octave_bands(&x, fs, 1.0, 80.0).unwrap();
        assert_eq!(bands.len(), 20);
        let b = bands
            .iter()
            .find(|b| (b.fc_hz - 6.31).abs() < 0.01)
            .unwrap();
        assert!((b.rms - a / 2f64.sqrt()).abs() < 1e-12);
        let rest: f64 = bands.iter().map(|b| b.rms * b.rms).sum::<f64>() - b.rms * b.rms;
        assert!(rest < 1e-20);
    }

    #[test]
    fn rejects_unresolvable_and_super_nyquist_bands() {
        let x = vec![0.0; 200];
        assert!(matches!(
            third_octave_bands(&x, 100.0, 0.5, 10.0),
            Err(SignalError::BandNotResolved { .. })
        ));
        let x = vec![0.0; 2000];
        assert!(matches!(
            third_octave_bands(&x, 100.0, 1.0, 50.0),
            Err(SignalError::InvalidFrequency {
                field: "f_max_hz",
                ..
            })
        ));
        assert!(third_octave_bands(&x, 100.0, 1.0, 40.0).is_ok());
        assert!(matches!(
            third_octave_bands(&x, 100.0, -1.0, 40.0),
            Err(SignalError::InvalidFrequency {
                field: "f_min_hz",
                ..
            })
        ));
    }
}
