//! Single-number values of a weighted acceleration: a_w, VDV, MTVV, crest factor (ISO 2631-1 §6).

/// Integration time of the running RMS for MTVV, ISO 2631-1 §6.3.1 (τ = 1 s).
pub const MTVV_INTEGRATION_TIME_S: f64 = 1.0;

/// Weighted RMS acceleration `a_w = (mean a_w²)^½`, ISO 2631-1 §6.1 eq. (1); 0 for an empty slice.
pub fn weighted_rms(x_w: &[f64]) -> f64 {
    if x_w.is_empty() {
        return 0.0;
    }
    (x_w.iter().map(|v| v * v).sum::<f64>() / x_w.len() as f64).sqrt()
}

/// Fourth-power vibration dose value `VDV = (∫ a_w⁴ dt)^¼` (m/s^1.75), ISO 2631-1 §6.3.2 eq. (5),
/// by the rectangle rule with dt = 1/fs.
pub fn vdv(x_w: &[f64], fs_hz: f64) -> f64 {
    (x_w.iter().map(|v| v.powi(4)).sum::<f64>() / fs_hz).powf(0.25)
}

/// Maximum transient vibration value: the largest 1 s running RMS (linear integration over the
/// last τ = 1 s, ISO 2631-1 §6.3.1 eq. (3)), taken over every full window in the record; for a
/// record shorter than 1 s, its RMS. Same as [`WeightedStats::mtvv`].
pub fn mtvv(x_w: &[f64], fs_hz: f64) -> f64 {
    let mut stats = WeightedStats::new(fs_hz);
    stats.extend(x_w);
    stats.mtvv()
}

/// Crest factor `max |a_w| / a_w`, ISO 2631-1 §6.2; NaN when the RMS is zero (undefined).
pub fn crest_factor(x_w: &[f64]) -> f64 {
    let peak = x_w.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    let rms = weighted_rms(x_w);
    if rms > 0.0 { peak / rms } else { f64::NAN }
}

/// a_w, VDV, MTVV and crest factor of a weighted acceleration fed in time order, without storing
/// it: the same values, to the bit, as [`weighted_rms`], [`vdv`], [`mtvv`] and [`crest_factor`]
/// of the whole signal, in memory of one MTVV window (fs × 1 s values). A window's sum is a
/// difference of running sums of a², with relative rounding ≈ ε·N/window.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightedStats {
    fs_hz: f64,
    /// MTVV window, samples.
    window: usize,
    len: usize,
    /// Σ a², which is also the running prefix sum of squares.
    sum_sq: f64,
    sum_4: f64,
    peak: f64,
    /// Prefix sums of squares `P[i]` at `i mod window`, for the last `window` values of i.
    prefix: Vec<f64>,
    /// `len mod window`.
    slot: usize,
    max_window_sum: f64,
}

impl WeightedStats {
    /// An empty record sampled at `fs_hz`.
    pub fn new(fs_hz: f64) -> Self {
        WeightedStats {
            fs_hz,
            window: ((MTVV_INTEGRATION_TIME_S * fs_hz).round() as usize).max(1),
            len: 0,
            sum_sq: 0.0,
            sum_4: 0.0,
            peak: 0.0,
            prefix: vec![0.0],
            slot: 0,
            max_window_sum: 0.0,
        }
    }

    /// Appends one sample.
    pub fn push(&mut self, v: f64) {
        self.sum_sq += v * v;
        self.sum_4 += v.powi(4);
        self.peak = self.peak.max(v.abs());
        self.len += 1;
        self.slot += 1;
        if self.slot == self.window {
            self.slot = 0;
        }
        // The window ending at sample `len` starts at P[len − window], the slot P[len] takes.
        if self.len >= self.window {
            let start = &mut self.prefix[self.slot];
            self.max_window_sum = self.max_window_sum.max(self.sum_sq - *start);
            *start = self.sum_sq;
        } else {
            self.prefix.push(self.sum_sq);
        }
    }

    /// Appends samples in order.
    pub fn extend(&mut self, chunk: &[f64]) {
        for &v in chunk {
            self.push(v);
        }
    }

    /// Samples seen.
    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// `a_w`, as [`weighted_rms`]; 0 for no samples.
    pub fn rms(&self) -> f64 {
        if self.len == 0 {
            return 0.0;
        }
        (self.sum_sq / self.len as f64).sqrt()
    }

    /// VDV (m/s^1.75), as [`vdv`].
    pub fn vdv(&self) -> f64 {
        (self.sum_4 / self.fs_hz).powf(0.25)
    }

    /// MTVV, as [`mtvv`]: the largest full-window running RMS, or the RMS of a record no longer
    /// than one window.
    pub fn mtvv(&self) -> f64 {
        if self.len <= self.window {
            return self.rms();
        }
        (self.max_window_sum / self.window as f64).sqrt()
    }

    /// `max |a_w| / a_w`, as [`crest_factor`]; NaN when the RMS is zero.
    pub fn crest_factor(&self) -> f64 {
        let rms = self.rms();
        if rms > 0.0 { self.peak / rms } else { f64::NAN }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn sine(a: f64, f: f64, fs: f64, t_s: f64) -> Vec<f64> {
        (0..(t_s * fs) as usize)
            .map(|i| a * (2.0 * PI * f * i as f64 / fs).sin())
            .collect()
    }

    #[test]
    fn sine_values() {
        let (a, fs, t) = (1.3, 500.0, 20.0);
        let x = sine(a, 5.0, fs, t);
        assert!((weighted_rms(&x) - a / 2f64.sqrt()).abs() < 1e-12);
        assert!((vdv(&x, fs) - (3.0 * t / 8.0).powf(0.25) * a).abs() < 1e-9);
        assert!((crest_factor(&x) - 2f64.sqrt()).abs() < 1e-9);
        // Whole cycles per window: every running RMS equals the RMS.
        assert!((mtvv(&x, fs) / weighted_rms(&x) - 1.0).abs() < 1e-9);
        // 5.3 cycles per window: the running mean square ripples by ±|sin ωτ|/(ωτ) around A²/2.
        let wt = 2.0 * PI * 5.3 * MTVV_INTEGRATION_TIME_S;
        let expect = (1.0 + wt.sin().abs() / wt).sqrt() * a / 2f64.sqrt();
        let m = mtvv(&sine(a, 5.3, fs, t), fs);
        assert!((m / expect - 1.0).abs() < 1e-3, "{m} vs {expect}");
    }

    #[test]
    fn mtvv_catches_a_one_second_burst() {
        let fs = 100.0;
        let mut x = vec![0.1; 3000];
        x[1000..1100].iter_mut().for_each(|v| *v = 2.0);
        assert!((mtvv(&x, fs) - 2.0).abs() < 1e-12);
        assert!(weighted_rms(&x) < 0.5);
    }

    /// The prefix-sum MTVV of the original implementation, kept as the reference.
    fn mtvv_by_prefix_sums(x_w: &[f64], fs_hz: f64) -> f64 {
        let window = ((MTVV_INTEGRATION_TIME_S * fs_hz).round() as usize).max(1);
        if x_w.len() <= window {
            return weighted_rms(x_w);
        }
        let mut prefix = vec![0.0];
        for v in x_w {
            prefix.push(prefix.last().unwrap() + v * v);
        }
        let max_sum = prefix
            .windows(window + 1)
            .map(|p| p[window] - p[0])
            .fold(0.0, f64::max);
        (max_sum / window as f64).sqrt()
    }

    /// Streamed in chunks of any size, the values equal the slice functions' to the bit, for
    /// records shorter than, equal to and longer than the MTVV window.
    #[test]
    fn streamed_values_equal_the_slice_values() {
        let fs = 50.0;
        for n in [1, 49, 50, 51, 1234] {
            let x: Vec<f64> = (0..n)
                .map(|i| ((i * 7919) % 211) as f64 / 50.0 - 2.0 + if i == 700 { 9.0 } else { 0.0 })
                .collect();
            let mut s = WeightedStats::new(fs);
            for chunk in x.chunks(17) {
                s.extend(chunk);
            }
            assert_eq!(s.len(), n);
            assert_eq!(s.rms(), weighted_rms(&x));
            assert_eq!(s.vdv(), vdv(&x, fs));
            assert_eq!(s.mtvv(), mtvv_by_prefix_sums(&x, fs), "n = {n}");
            assert_eq!(s.crest_factor(), crest_factor(&x));
            assert!(s.prefix.len() <= 50);
        }
        assert!(WeightedStats::new(fs).is_empty());
        assert_eq!(WeightedStats::new(fs).rms(), 0.0);
    }

    #[test]
    fn degenerate_inputs() {
        assert_eq!(weighted_rms(&[]), 0.0);
        assert!(crest_factor(&[0.0, 0.0]).is_nan());
        assert!((mtvv(&[3.0, -3.0], 100.0) - 3.0).abs() < 1e-12);
    }
}
