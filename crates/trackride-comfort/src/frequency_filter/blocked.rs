//! Block-wise (overlap-save) filtering of a long record in a transform of fixed length.
//!
//! The kernel is split into a near part, lags `−A..=C`, applied by overlap-save, and the
//! algebraic tail `(−1)^j (c/j + d/j²)` beyond it, applied by the recursions of [`super::tail`].
//! The near part is the exact band-limited impulse response: the jump and kink of the periodic
//! response at Nyquist (which make the tail) are subtracted in closed form before an inverse
//! transform, so what is left decays fast and the transform's aliasing is negligible, and are
//! added back in the lag domain.

use std::f64::consts::PI;

use realfft::num_complex::Complex;

use super::Analogue;
use super::tail::Tail;

/// Lags on either side beyond which the kernel, less its `1/j` and `1/j²` tail terms, is below
/// 1e-12 of its peak for every filter of the crate from 50 Hz to 10 kHz (≤ 3 300 lags found, see
/// the tests); the causal side also covers the slowest pole ([`CAUSAL_DECAY_LN`]).
const ALGEBRAIC_LAGS: usize = 4096;
/// `ln(1e12)`: causal lags are kept until the slowest pole has decayed by a factor 1e12.
const CAUSAL_DECAY_LN: f64 = 27.631_021_115_928_547;
/// Margin on that length for the slowest poles' amplitude and near-coincidence (Wf needs 1.03).
const CAUSAL_MARGIN: f64 = 1.1;
/// Shortest block transform.
const MIN_FFT_LEN: usize = 1 << 13;
/// Tail terms smaller than this fraction of the kernel's peak at the first tail lag are left out.
const NEGLIGIBLE_TAIL: f64 = 1e-15;

/// Kernel extent and transform length for one filter at one sample rate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Lags {
    /// C: causal lags in the near kernel.
    pub causal: usize,
    /// A: acausal lags in the near kernel.
    pub acausal: usize,
    /// Block transform length L ≥ 2 (A + C + 1); each block yields L − A − C outputs.
    pub fft_len: usize,
}

impl Lags {
    /// Lags for a filter whose slowest pole decays at `slowest_decay_per_s`, sampled at `fs_hz`.
    pub fn new(fs_hz: f64, slowest_decay_per_s: f64) -> Self {
        let exp_lags = CAUSAL_MARGIN * CAUSAL_DECAY_LN * fs_hz / slowest_decay_per_s;
        // NaN or huge (a pole at the origin, an absurd fs): a length no record reaches, so the
        // caller falls back to the single transform.
        let causal = if exp_lags.is_finite() && exp_lags < 1e15 {
            (exp_lags.ceil() as usize).max(ALGEBRAIC_LAGS)
        } else {
            1usize << 50
        };
        let acausal = ALGEBRAIC_LAGS;
        let fft_len = (2 * (acausal + causal + 1))
            .next_power_of_two()
            .max(MIN_FFT_LEN);
        Lags {
            causal,
            acausal,
            fft_len,
        }
    }

    /// Outputs per block.
    fn block_len(&self) -> usize {
        self.fft_len - self.acausal - self.causal
    }
}

/// Coefficients `(c, d)` of the kernel's tail `(−1)^j (c/j + d/j²)`: `c = Im H(fs/2)/π` from the
/// jump of the periodic response at Nyquist, `d = fs Re H'(fs/2)/(2π²)` from its kink (H' by a
/// central difference, relative error ≈ 1e-9).
fn tail_coefficients(h: &impl Fn(f64) -> Complex<f64>, fs_hz: f64) -> (f64, f64) {
    let nyquist = fs_hz / 2.0;
    let df = 1e-4 * fs_hz;
    let dh = (h(nyquist + df) - h(nyquist - df)) / (2.0 * df);
    (h(nyquist).im / PI, fs_hz * dh.re / (2.0 * PI * PI))
}

/// `(−1)^j (c/j + d/j²)`, 0 at j = 0.
fn tail_term(c: f64, d: f64, j: i64) -> f64 {
    if j == 0 {
        return 0.0;
    }
    let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
    let jf = j as f64;
    sign * (c / jf + d / (jf * jf))
}

/// The near kernel `h[j]`, `j = −A..=C`, laid out circularly in a frame of `L` samples
/// (`h[j]` at `j mod L`, zeros between), designed with the plan's inverse transform.
///
/// The periodic response `H̃(ν)`, ν = f/fs, less the sawtooth `2i Im H(fs/2) ν` (its jump at
/// ν = ±½, lag coefficients `c(−1)^j/j`) and the parabola `d(2π²ν² − π²/6)` (its kink,
/// coefficients `d(−1)^j/j²`), is continuous with a continuous slope; sampled at `k/L` and
/// transformed back it gives that remainder aliased with period L, whose tail falls as j⁻³.
fn near_kernel(
    h: &impl Fn(f64) -> Complex<f64>,
    fs_hz: f64,
    lags: Lags,
    (c, d): (f64, f64),
    inverse: &dyn realfft::ComplexToReal<f64>,
) -> Vec<f64> {
    let l = lags.fft_len;
    let mut bins = inverse.make_input_vec();
    let last = bins.len() - 1;
    for (k, b) in bins.iter_mut().enumerate() {
        let nu = k as f64 / l as f64;
        *b = h(nu * fs_hz)
            - Complex::new(0.0, 2.0 * PI * c * nu)
            - d * (2.0 * PI * PI * nu * nu - PI * PI / 6.0);
        if k == 0 || k == last {
            b.im = 0.0;
        }
    }
    let mut frame = inverse.make_output_vec();
    inverse
        .process(&mut bins, &mut frame)
        .expect("buffers come from the plan and DC/Nyquist are real");
    let scale = 1.0 / l as f64;
    for (i, v) in frame.iter_mut().enumerate() {
        let j = if i <= lags.causal {
            i as i64
        } else if i >= l - lags.acausal {
            i as i64 - l as i64
        } else {
            *v = 0.0;
            continue;
        };
        *v = *v * scale + tail_term(c, d, j);
    }
    frame
}

/// Filters `map(x)` by `filter` in blocks of `lags.block_len()` outputs, handed to `sink` in
/// order (see [`super::filter_chunks`]).
pub(super) fn filter<H, M, S>(
    x: &[f64],
    fs_hz: f64,
    filter: &Analogue<H>,
    lags: Lags,
    map: M,
    mut sink: S,
) where
    H: Fn(f64) -> Complex<f64>,
    M: Fn(f64) -> f64,
    S: FnMut(&[f64]),
{
    let n = x.len();
    let (l, a, c) = (lags.fft_len, lags.acausal, lags.causal);
    let block_len = lags.block_len();
    let forward = crate::fft_plans::forward(l);
    let inverse = crate::fft_plans::inverse(l);
    let mut forward_scratch = forward.make_scratch_vec();
    let mut inverse_scratch = inverse.make_scratch_vec();

    let coefficients = tail_coefficients(&filter.response, fs_hz);
    let mut frame = near_kernel(
        &filter.response,
        fs_hz,
        lags,
        coefficients,
        inverse.as_ref(),
    );
    let peak = frame.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let mut bins = forward.make_output_vec();
    forward
        .process_with_scratch(&mut frame, &mut bins, &mut forward_scratch)
        .expect("buffers come from the plan");
    // The inverse transform is unnormalised: fold its 1/L into the kernel's spectrum.
    let kernel: Vec<Complex<f64>> = bins.iter().map(|b| b / l as f64).collect();

    let first_tail_lag = (a + 1) as f64;
    let tail_size = coefficients.0.abs() / first_tail_lag
        + coefficients.1.abs() / (first_tail_lag * first_tail_lag);
    let mut tail = (tail_size > NEGLIGIBLE_TAIL * peak)
        .then(|| Tail::new(coefficients.0, coefficients.1, c, a, block_len, x, &map));

    let last = bins.len() - 1;
    for (block, start) in (0..n).step_by(block_len).enumerate() {
        // frame[i] = x[start − C + i], zero outside the record.
        let first = c.saturating_sub(start);
        let from = (start + first) - c;
        let count = (l - first).min(n - from.min(n));
        frame[..first].fill(0.0);
        for (f, &v) in frame[first..first + count]
            .iter_mut()
            .zip(&x[from..from + count])
        {
            *f = map(v);
        }
        frame[first + count..].fill(0.0);
        forward
            .process_with_scratch(&mut frame, &mut bins, &mut forward_scratch)
            .expect("buffers come from the plan");
        for (b, k) in bins.iter_mut().zip(&kernel) {
            *b *= k;
        }
        bins[0].im = 0.0;
        bins[last].im = 0.0;
        inverse
            .process_with_scratch(&mut bins, &mut frame, &mut inverse_scratch)
            .expect("buffers come from the plan and DC/Nyquist are real");
        // Output start + q sits at C + q: its lags −A..=C reach frame[q..=q + A + C].
        let len = block_len.min(n - start);
        let out = &mut frame[c..c + len];
        if let Some(tail) = tail.as_mut() {
            tail.add(x, &map, block, start, out);
        }
        sink(out);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::absorbed_power::{ABSORBED_POWER_SLOWEST_DECAY_PER_S, absorbed_power_response};
    use crate::iso2631::Weighting;
    use realfft::RealFftPlanner;

    type Response = Box<dyn Fn(f64) -> Complex<f64>>;

    /// The crate's filters with their slowest decay rates.
    fn filters() -> Vec<(&'static str, Response, f64)> {
        let mut v: Vec<(&'static str, Response, f64)> = vec![(
            "absorbed power",
            Box::new(absorbed_power_response),
            ABSORBED_POWER_SLOWEST_DECAY_PER_S,
        )];
        for (name, w) in [
            ("Wk", Weighting::Wk),
            ("Wd", Weighting::Wd),
            ("Wf", Weighting::Wf),
        ] {
            v.push((
                name,
                Box::new(move |f| w.transfer(f)),
                w.slowest_decay_per_s(),
            ));
        }
        v
    }

    /// Spiky test record: a sine, a sawtooth-like sequence and sharp pulses (landings).
    fn record(n: usize, fs: f64) -> Vec<f64> {
        (0..n)
            .map(|i| {
                let t = i as f64 / fs;
                let pulse = if i % 5003 == 17 { 40.0 } else { 0.0 };
                (2.0 * PI * 4.7 * t).sin() + ((i * 7919) % 211) as f64 / 105.0 - 1.0 + pulse
            })
            .collect()
    }

    fn single_output(x: &[f64], fs: f64, h: &impl Fn(f64) -> Complex<f64>) -> Vec<f64> {
        let mut y = Vec::new();
        super::super::single(x, fs, h, |v| v, |c| y.extend_from_slice(c));
        y
    }

    fn blocked_output<H: Fn(f64) -> Complex<f64>>(
        x: &[f64],
        fs: f64,
        filt: &Analogue<H>,
        lags: Lags,
    ) -> Vec<f64> {
        let mut y = Vec::new();
        let mut chunks = 0;
        filter(
            x,
            fs,
            filt,
            lags,
            |v| v,
            |c| {
                chunks += 1;
                y.extend_from_slice(c)
            },
        );
        assert_eq!(chunks, x.len().div_ceil(lags.block_len()));
        y
    }

    /// The near kernel plus its tail terms is the band-limited impulse response: it matches a
    /// design on a 2^21-point grid (where the tail's aliasing is negligible) within 1e-12 of the
    /// peak, and beyond the near window what the tail terms leave is below 1e-12 of the peak,
    /// for every filter of the crate from 50 Hz to 10 kHz.
    #[test]
    fn near_kernel_and_tail_cover_the_impulse_response() {
        let big = 1usize << 21;
        let mut planner = RealFftPlanner::<f64>::new();
        let big_inverse = planner.plan_fft_inverse(big);
        for fs in [50.0, 500.0, 10_000.0] {
            for (name, h, decay) in filters() {
                let lags = Lags::new(fs, decay);
                if lags.fft_len > 1 << 20 {
                    continue; // Wf at 10 kHz: 1.7 M lags, never blocked in practice
                }
                let cd = tail_coefficients(&h, fs);
                let inverse = planner.plan_fft_inverse(lags.fft_len);
                let near = near_kernel(&h, fs, lags, cd, inverse.as_ref());
                let big_lags = Lags {
                    causal: big / 2 - 1,
                    acausal: big / 2 - 1,
                    fft_len: big,
                };
                let reference = near_kernel(&h, fs, big_lags, cd, big_inverse.as_ref());
                let at = |v: &[f64], len: usize, j: i64| v[j.rem_euclid(len as i64) as usize];
                let peak = reference.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let window = -(lags.acausal as i64)..=lags.causal as i64;
                for j in window.clone() {
                    let (a, b) = (at(&near, lags.fft_len, j), at(&reference, big, j));
                    assert!(
                        (a - b).abs() <= 1e-12 * peak,
                        "{name} at {fs} Hz, lag {j}: {a:e} vs {b:e} (peak {peak:e})"
                    );
                }
                for j in (-(big as i64) / 2 + 1..big as i64 / 2).filter(|j| !window.contains(j)) {
                    let rest = at(&reference, big, j) - tail_term(cd.0, cd.1, j);
                    assert!(
                        rest.abs() <= 1e-12 * peak,
                        "{name} at {fs} Hz, lag {j} beyond the near kernel: {rest:e} (peak {peak:e})"
                    );
                }
            }
        }
    }

    /// The band-limited kernel `h[j]` for |j| < 2^20: the near-kernel design on a 2^21 grid.
    fn reference_kernel(h: &impl Fn(f64) -> Complex<f64>, fs: f64) -> Vec<f64> {
        let big = 1usize << 21;
        let inverse = RealFftPlanner::<f64>::new().plan_fft_inverse(big);
        let lags = Lags {
            causal: big / 2 - 1,
            acausal: big / 2 - 1,
            fft_len: big,
        };
        near_kernel(h, fs, lags, tail_coefficients(h, fs), inverse.as_ref())
    }

    /// Blocks plus tail recursions are the convolution with the band-limited kernel over every
    /// lag of the record (computed directly at outputs spread over the blocks and their edges),
    /// with many blocks and with a record shorter than one block, for every filter: to 1e-9 of
    /// the output's peak (the tail's exponential sums are good to ≈ 1e-6; one tail lag missed or
    /// doubled would show as ≈ 1e-6).
    #[test]
    fn blocks_equal_the_direct_convolution_over_all_lags() {
        let fs = 100.0;
        for (name, h, decay) in filters() {
            let lags = Lags::new(fs, decay);
            let kernel = reference_kernel(&h, fs);
            let filt = Analogue {
                response: h,
                slowest_decay_per_s: decay,
            };
            let v = lags.block_len();
            for n in [3 * v + 1234, v / 3] {
                let x = record(n, fs);
                let y = blocked_output(&x, fs, &filt, lags);
                assert_eq!(y.len(), n);
                let peak = y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                let probes = (0..n).step_by(n / 23).chain([0, 1, v - 1, v, v + 1, n - 1]);
                for i in probes.filter(|&i| i < n) {
                    let direct: f64 = x
                        .iter()
                        .enumerate()
                        .map(|(m, &xm)| {
                            let j = i as i64 - m as i64;
                            kernel[j.rem_euclid(kernel.len() as i64) as usize] * xm
                        })
                        .sum();
                    assert!(
                        (y[i] - direct).abs() <= 1e-9 * peak,
                        "{name}, {n} samples, output {i}: {} vs {direct} (peak {peak:e})",
                        y[i]
                    );
                }
            }
        }
    }

    /// The single zero-padded transform (used for shorter records) agrees with the blocks to its
    /// own accuracy: its M-point grid aliases the `c/j` tail with period M (here c is large:
    /// fs = 100 Hz puts Nyquist where the filters still pass a lot).
    #[test]
    fn single_transform_agrees_with_the_blocks() {
        let fs = 100.0;
        for (name, h, decay) in filters() {
            let lags = Lags::new(fs, decay);
            let filt = Analogue {
                response: h,
                slowest_decay_per_s: decay,
            };
            let x = record(2 * lags.block_len() + 99, fs);
            let single = single_output(&x, fs, &filt.response);
            let blocked = blocked_output(&x, fs, &filt, lags);
            let peak = single.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let worst = single
                .iter()
                .zip(&blocked)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 1e-6 * peak, "{name}: {worst:e} (peak {peak:e})");
        }
    }

    /// Without the tail recursions the blocks would miss the `c/j + d/j²` tail beyond the near
    /// kernel, which at one output of the test record is far above the tolerance used above.
    #[test]
    fn the_tail_is_far_above_the_tested_tolerance() {
        let fs = 100.0;
        let w = Weighting::Wk;
        let lags = Lags::new(fs, w.slowest_decay_per_s());
        let x = record(3 * lags.block_len(), fs);
        let h = |f| w.transfer(f);
        let peak = single_output(&x, fs, &h)
            .iter()
            .fold(0.0f64, |m, v| m.max(v.abs()));
        let (c, d) = tail_coefficients(&h, fs);
        let i = x.len() / 2;
        let tail: f64 = x
            .iter()
            .enumerate()
            .map(|(m, &v)| {
                let j = i as i64 - m as i64;
                let beyond = j > lags.causal as i64 || -j > lags.acausal as i64;
                if beyond { tail_term(c, d, j) * v } else { 0.0 }
            })
            .sum();
        assert!(tail.abs() > 1e-8 * peak, "tail {tail:e}, peak {peak:e}");
    }

    #[test]
    fn lags_follow_the_slowest_pole() {
        let wk = Lags::new(500.0, Weighting::Wk.slowest_decay_per_s());
        assert_eq!(wk.acausal, ALGEBRAIC_LAGS);
        // ln(1e12) / (2π 0.4/√2) s × 1.1 at 500 Hz.
        assert_eq!(wk.causal, 8552);
        assert_eq!(wk.fft_len, 1 << 15);
        let ap = Lags::new(500.0, ABSORBED_POWER_SLOWEST_DECAY_PER_S);
        assert_eq!((ap.causal, ap.fft_len), (ALGEBRAIC_LAGS, 1 << 15));
        // A pole at the origin: no blocking.
        assert!(Lags::new(500.0, 0.0).fft_len > 1 << 40);
    }
}
