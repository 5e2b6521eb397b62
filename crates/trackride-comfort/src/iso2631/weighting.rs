//! ISO 2631-1:1997 frequency weightings Wk, Wd, Wf and We as specified in ISO 8041-1 (MODEL.md §7).

use std::f64::consts::{PI, SQRT_2};

use realfft::num_complex::Complex;

use super::metrics::WeightedStats;
use crate::error::{SignalError, check_signal};
use crate::frequency_filter::{self, Analogue};

/// A frequency weighting of ISO 2631-1 (Table 3; transfer functions of ISO 8041-1 Table 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Weighting {
    /// Vertical (z) whole-body vibration, seated/standing/recumbent: health, comfort, perception.
    Wk,
    /// Horizontal (x, y) whole-body vibration.
    Wd,
    /// Vertical motion sickness (0.1-0.5 Hz).
    Wf,
    /// Rotational (roll, pitch, yaw) whole-body vibration at the seat, comfort (Table 3): a
    /// band-limited constant-velocity weighting above 1 Hz; input in rad/s².
    We,
}

/// The ISO 8041-1 parameters of one weighting; an infinite frequency makes its stage 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightingParameters {
    /// High-pass band limit f1 (Hz), Butterworth Q = 1/√2.
    pub f1_hz: f64,
    /// Low-pass band limit f2 (Hz), Butterworth Q = 1/√2.
    pub f2_hz: f64,
    /// Acceleration-velocity transition numerator corner f3 (Hz).
    pub f3_hz: f64,
    /// Acceleration-velocity transition denominator corner f4 (Hz) and its Q.
    pub f4_hz: f64,
    pub q4: f64,
    /// Upward step numerator corner f5 (Hz) and its Q.
    pub f5_hz: f64,
    pub q5: f64,
    /// Upward step denominator corner f6 (Hz) and its Q.
    pub f6_hz: f64,
    pub q6: f64,
}

impl Weighting {
    /// ISO 8041-1 Table 2 parameters (MODEL.md §7 for Wk and Wd).
    pub fn parameters(&self) -> WeightingParameters {
        let inf = f64::INFINITY;
        match self {
            Weighting::Wk => WeightingParameters {
                f1_hz: 0.4,
                f2_hz: 100.0,
                f3_hz: 12.5,
                f4_hz: 12.5,
                q4: 0.63,
                f5_hz: 2.37,
                q5: 0.91,
                f6_hz: 3.35,
                q6: 0.91,
            },
            Weighting::Wd => WeightingParameters {
                f1_hz: 0.4,
                f2_hz: 100.0,
                f3_hz: 2.0,
                f4_hz: 2.0,
                q4: 0.63,
                f5_hz: inf,
                q5: 1.0,
                f6_hz: inf,
                q6: 1.0,
            },
            Weighting::We => WeightingParameters {
                f1_hz: 0.4,
                f2_hz: 100.0,
                f3_hz: 1.0,
                f4_hz: 1.0,
                q4: 0.63,
                f5_hz: inf,
                q5: 1.0,
                f6_hz: inf,
                q6: 1.0,
            },
            Weighting::Wf => WeightingParameters {
                f1_hz: 0.08,
                f2_hz: 0.63,
                f3_hz: inf,
                f4_hz: 0.25,
                q4: 0.86,
                f5_hz: 0.0625,
                q5: 0.80,
                f6_hz: 0.1,
                q6: 0.80,
            },
        }
    }

    /// Complex response `H(j2πf) = H_h H_l H_t H_s` at `f_hz` (≥ 0), as (re, im).
    pub fn response(&self, f_hz: f64) -> (f64, f64) {
        let h = self.transfer(f_hz);
        (h.re, h.im)
    }

    /// Weighting factor `|H(j2πf)|`.
    pub fn magnitude(&self, f_hz: f64) -> f64 {
        self.transfer(f_hz).norm()
    }

    /// `H(s)` at s = j2πf, MODEL.md §7 / ISO 8041-1 §5.6.
    pub(crate) fn transfer(&self, f_hz: f64) -> Complex<f64> {
        let p = self.parameters();
        let s = Complex::new(0.0, 2.0 * PI * f_hz);
        let one = Complex::new(1.0, 0.0);
        let w = |f: f64| 2.0 * PI * f;
        // High-pass written as s²/(s² + √2 ω1 s + ω1²) so that f = 0 gives 0, not 0/0.
        let w1 = w(p.f1_hz);
        let h_h = s * s / (s * s + SQRT_2 * w1 * s + w1 * w1);
        let h_l = one / (one + SQRT_2 * s / w(p.f2_hz) + (s / w(p.f2_hz)).powi(2));
        let h_t =
            (one + s / w(p.f3_hz)) / (one + s / (p.q4 * w(p.f4_hz)) + (s / w(p.f4_hz)).powi(2));
        let h_s = if p.f5_hz.is_infinite() {
            one
        } else {
            let (w5, w6) = (w(p.f5_hz), w(p.f6_hz));
            (w5 / w6).powi(2) * (one + s / (p.q5 * w5) + (s / w5).powi(2))
                / (one + s / (p.q6 * w6) + (s / w6).powi(2))
        };
        h_h * h_l * h_t * h_s
    }

    /// Smallest decay rate `|Re p|` (1/s) over the poles of `H(s)`: the Butterworth stages'
    /// `ω/√2` and each second-order denominator's slower root. Sets how long the impulse
    /// response lasts (0.4 Hz high-pass: 1.78/s for Wk and Wd; 0.08 Hz: 0.36/s for Wf).
    pub(crate) fn slowest_decay_per_s(&self) -> f64 {
        let p = self.parameters();
        let w = |f: f64| 2.0 * PI * f;
        // Roots of 1 + s/(qω) + s²/ω²: −ω/(2q) (1 ∓ √(1 − 4q²)), real when q ≤ ½.
        let second_order = |f: f64, q: f64| {
            if f.is_finite() {
                w(f) / (2.0 * q) * (1.0 - (1.0 - 4.0 * q * q).max(0.0).sqrt())
            } else {
                f64::INFINITY
            }
        };
        (w(p.f1_hz) / SQRT_2)
            .min(w(p.f2_hz) / SQRT_2)
            .min(second_order(p.f4_hz, p.q4))
            .min(second_order(p.f6_hz, p.q6))
    }

    /// The weighting as a filter for `frequency_filter`.
    pub(crate) fn analogue(self) -> Analogue<impl Fn(f64) -> Complex<f64>> {
        Analogue {
            response: move |f| self.transfer(f),
            slowest_decay_per_s: self.slowest_decay_per_s(),
        }
    }
}

impl std::fmt::Display for Weighting {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Weighting::Wk => "Wk",
            Weighting::Wd => "Wd",
            Weighting::Wf => "Wf",
            Weighting::We => "We",
        })
    }
}

/// Weighted time history of `x` (sampled at `fs_hz`) through `w`, exactly.
///
/// Applied in the frequency domain (see the crate's `frequency_filter`): the analogue `H(j2πf)`
/// weights every frequency up to Nyquist exactly, so the output is the weighting filter's
/// response starting at rest with no wrap-around and no bilinear warping; long records are
/// filtered block-wise with the same result. The first seconds carry the filter's start-up
/// transient (time constant ≈ 0.6 s for Wk and Wd, ≈ 3 s for Wf), as with any instrument.
pub fn weight(x: &[f64], fs_hz: f64, w: Weighting) -> Result<Vec<f64>, SignalError> {
    check_signal(x, fs_hz, 2, "weight")?;
    Ok(frequency_filter::filter(x, fs_hz, &w.analogue()))
}

/// a_w, VDV, MTVV and crest factor of `x` weighted by `w` (as [`weight`]), accumulated while the
/// weighted signal streams past instead of from a stored copy of it.
pub fn weighted_stats(x: &[f64], fs_hz: f64, w: Weighting) -> Result<WeightedStats, SignalError> {
    check_signal(x, fs_hz, 2, "weighted_stats")?;
    let mut stats = WeightedStats::new(fs_hz);
    frequency_filter::filter_chunks(x, fs_hz, &w.analogue(), |v| v, |y| stats.extend(y));
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ISO 8041-1 magnitude formulas, written independently of `transfer`.
    fn magnitude_formula(w: Weighting, f: f64) -> f64 {
        let p = w.parameters();
        let hh2 = (f / p.f1_hz).powi(4) / (1.0 + (f / p.f1_hz).powi(4));
        let hl2 = 1.0 / (1.0 + (f / p.f2_hz).powi(4));
        let ht2 = (1.0 + (f / p.f3_hz).powi(2))
            / ((1.0 - (f / p.f4_hz).powi(2)).powi(2) + (f / (p.q4 * p.f4_hz)).powi(2));
        let hs2 = if p.f5_hz.is_infinite() {
            1.0
        } else {
            (p.f5_hz / p.f6_hz).powi(4)
                * ((1.0 - (f / p.f5_hz).powi(2)).powi(2) + (f / (p.q5 * p.f5_hz)).powi(2))
                / ((1.0 - (f / p.f6_hz).powi(2)).powi(2) + (f / (p.q6 * p.f6_hz)).powi(2))
        };
        (hh2 * hl2 * ht2 * hs2).sqrt()
    }

    #[test]
    fn matches_iso_8041_formula_at_every_third_octave_centre() {
        for w in [Weighting::Wk, Weighting::Wd, Weighting::Wf, Weighting::We] {
            for n in -20..=20 {
                let f = 10f64.powf(f64::from(n) / 10.0);
                let (a, b) = (w.magnitude(f), magnitude_formula(w, f));
                assert!((a - b).abs() <= 1e-12 * b, "{w} at {f} Hz: {a} vs {b}");
            }
        }
    }

    #[test]
    fn zero_at_dc_and_real_response_is_finite() {
        for w in [Weighting::Wk, Weighting::Wd, Weighting::Wf, Weighting::We] {
            assert_eq!(w.magnitude(0.0), 0.0);
            let (re, im) = w.response(1000.0);
            assert!(re.is_finite() && im.is_finite());
        }
    }

    #[test]
    fn we_is_constant_velocity_above_one_hertz() {
        // ISO 8041-1 gives We as 0.06287 at its reference frequency 100 rad/s (15.915 Hz);
        // between the 1 Hz transition and the 100 Hz band limit it falls as 1/f.
        let reference = Weighting::We.magnitude(100.0 / (2.0 * PI));
        assert!((reference - 0.06287).abs() < 5e-5, "{reference}");
        for f in [4.0, 8.0, 16.0] {
            let m = Weighting::We.magnitude(f);
            assert!((m * f - 1.0).abs() < 0.05, "{f} Hz: {m}");
        }
    }

    #[test]
    fn slowest_decay_is_the_high_pass_for_wk_and_wd() {
        let high_pass = 2.0 * PI * 0.4 / SQRT_2;
        assert!((Weighting::Wk.slowest_decay_per_s() - high_pass).abs() < 1e-12);
        assert!((Weighting::Wd.slowest_decay_per_s() - high_pass).abs() < 1e-12);
        // Wf: the 0.08 Hz high-pass (0.355/s) is slower than the 0.1 Hz, Q 0.8 pole (0.393/s).
        assert!((Weighting::Wf.slowest_decay_per_s() - 2.0 * PI * 0.08 / SQRT_2).abs() < 1e-12);
    }

    /// The streamed values are those of the stored weighted signal, to the bit.
    #[test]
    fn weighted_stats_equal_the_slice_metrics() {
        let x: Vec<f64> = (0..7000)
            .map(|i| ((i * 7919) % 997) as f64 / 500.0 - 1.0 + (i as f64 * 0.05).sin())
            .collect();
        let fs = 200.0;
        let y = weight(&x, fs, Weighting::Wk).unwrap();
        let s = weighted_stats(&x, fs, Weighting::Wk).unwrap();
        assert_eq!(s.len(), x.len());
        assert_eq!(s.rms(), super::super::weighted_rms(&y));
        assert_eq!(s.vdv(), super::super::vdv(&y, fs));
        assert_eq!(s.mtvv(), super::super::mtvv(&y, fs));
        assert_eq!(s.crest_factor(), super::super::crest_factor(&y));
    }

    #[test]
    fn rejects_bad_input() {
        assert!(weighted_stats(&[1.0], 100.0, Weighting::Wk).is_err());
        assert!(weight(&[1.0], 100.0, Weighting::Wk).is_err());
        assert!(weight(&[1.0, 2.0], f64::NAN, Weighting::Wk).is_err());
        assert!(matches!(
            weight(&[1.0, f64::INFINITY, 0.0], 100.0, Weighting::Wd),
            Err(SignalError::NonFiniteSample { index: 1, .. })
        ));
    }
}
