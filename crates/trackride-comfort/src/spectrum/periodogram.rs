//! Sums of one-sided periodogram bins `p_k = c_k |X[k]|² / N²` (`X` the N-point DFT of the whole
//! record, `c_k = 2` except 1 at DC and, N even, at Nyquist) over ranges of bins.
//!
//! Short records take one real FFT. Long ones take the four-step decomposition `N = N1 N2`:
//! DFTs of length N1 over the N2 decimated sub-sequences, twiddles, DFTs of length N2 across them.
//! The bins are consumed as they appear, never stored, and the intermediate is built a slice of
//! columns at a time, so the work space is O(√N) plus at most [`PASS_VALUES`] complex values (or
//! 1/[`MAX_PASSES`] of the half-spectrum for very long records) instead of several N. A prime N
//! has no split and takes the one real FFT at any length (several N of work space, as before).

use realfft::num_complex::Complex;

use super::amplitude::forward_fft;

/// Records up to this length are transformed in one real FFT (work space ≈ 5 N f64, a few MiB).
pub(crate) const DIRECT_MAX_LEN: usize = 1 << 16;
/// Four-step intermediate held at once, complex values (1 MiB).
const PASS_VALUES: usize = 1 << 16;
/// Most passes over the record; beyond `MAX_PASSES × PASS_VALUES` values the slice grows.
const MAX_PASSES: usize = 8;

/// `Σ_{k ∈ [lo, hi)} p_k` for each range, `hi` capped at N/2 + 1; ranges sorted and disjoint.
pub(crate) fn range_powers(x: &[f64], ranges: &[(usize, usize)]) -> Vec<f64> {
    match four_step_split(x.len()) {
        Some((n1, n2)) => four_step(x, n1, n2, ranges),
        None => direct(x, ranges),
    }
}

/// The factors of the four-step transform `range_powers` uses for `n` samples; None: one
/// direct transform.
fn four_step_split(n: usize) -> Option<(usize, usize)> {
    split(n).filter(|_| n > DIRECT_MAX_LEN)
}

/// Plans the transforms `range_powers` uses for a record of `n` samples (`fft_plans`).
pub(crate) fn prepare(n: usize) {
    match four_step_split(n) {
        Some((n1, n2)) => {
            crate::fft_plans::forward(n1);
            crate::fft_plans::forward(n2);
        }
        None => {
            crate::fft_plans::forward(n);
        }
    }
}

/// `c_k / N²` for one-sided bin `k` of an N-point DFT.
fn bin_weight(k: usize, n: usize) -> f64 {
    let one_sided = if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
        1.0
    } else {
        2.0
    };
    one_sided / (n as f64 * n as f64)
}

/// The largest divisor N1 ≤ √N of N and N2 = N / N1; `None` when N is prime (or < 4).
fn split(n: usize) -> Option<(usize, usize)> {
    let mut n1 = (n as f64).sqrt() as usize;
    while n1 * n1 > n {
        n1 -= 1;
    }
    while n1 > 1 && !n.is_multiple_of(n1) {
        n1 -= 1;
    }
    (n1 > 1).then(|| (n1, n / n1))
}

/// One real FFT of the whole record; each range summed in ascending bin order.
pub(crate) fn direct(x: &[f64], ranges: &[(usize, usize)]) -> Vec<f64> {
    let n = x.len();
    let bins = forward_fft(x);
    let last = bins.len() - 1;
    let bin_power = |k: usize| {
        let one_sided = if k == 0 || (n.is_multiple_of(2) && k == last) {
            1.0
        } else {
            2.0
        };
        one_sided * bins[k].norm_sqr() / (n as f64 * n as f64)
    };
    ranges
        .iter()
        .map(|&(lo, hi)| (lo..hi.min(last + 1)).map(bin_power).sum::<f64>())
        .collect()
}

/// `e^{−2πi m/N}` for 0 ≤ m < N from two tables of ≈ √N entries: `W^m = W^{B q} W^r`.
struct Twiddles {
    step: usize,
    coarse: Vec<Complex<f64>>,
    fine: Vec<Complex<f64>>,
}

impl Twiddles {
    fn new(n: usize) -> Self {
        let step = ((n as f64).sqrt().ceil() as usize).max(1);
        let w = |m: usize| {
            let (s, c) = (-2.0 * std::f64::consts::PI * m as f64 / n as f64).sin_cos();
            Complex::new(c, s)
        };
        Twiddles {
            step,
            coarse: (0..n.div_ceil(step)).map(|q| w(q * step)).collect(),
            fine: (0..step).map(w).collect(),
        }
    }

    fn get(&self, m: usize) -> Complex<f64> {
        self.coarse[m / self.step] * self.fine[m % self.step]
    }
}

/// The four-step DFT with index maps `n = N2 n1 + n2`, `k = k1 + N1 k2`:
/// `X[k] = Σ_{n2} W_{N2}^{n2 k2} · W_N^{n2 k1} · Σ_{n1} x[N2 n1 + n2] W_{N1}^{n1 k1}`.
///
/// The inner DFTs are of real sequences, so only `k1 ≤ N1/2` is formed; each one-sided bin is
/// met once, directly or as its mirror `N − k` (columns 0 and N1/2 hold both, and count only
/// `k ≤ N/2`). The length-N2 complex DFTs are two real ones (of the real and imaginary parts).
pub(crate) fn four_step(x: &[f64], n1: usize, n2: usize, ranges: &[(usize, usize)]) -> Vec<f64> {
    let n = n1 * n2;
    debug_assert_eq!(n, x.len());
    let columns = n1 / 2 + 1;
    let wanted_lo = ranges.iter().map(|r| r.0).min().unwrap_or(0);
    let wanted_hi = ranges.iter().map(|r| r.1).max().unwrap_or(0).min(n / 2 + 1);
    let mut sums = vec![0.0; ranges.len()];

    let inner = crate::fft_plans::forward(n1);
    let outer = crate::fft_plans::forward(n2);
    let mut inner_in = inner.make_input_vec();
    let mut inner_out = inner.make_output_vec();
    let mut inner_scratch = inner.make_scratch_vec();
    let mut outer_in = outer.make_input_vec();
    let mut outer_re = outer.make_output_vec();
    let mut outer_im = outer.make_output_vec();
    let mut outer_scratch = outer.make_scratch_vec();
    let twiddles = Twiddles::new(n);

    let per_pass = (PASS_VALUES / n2)
        .max(columns.div_ceil(MAX_PASSES))
        .clamp(1, columns);
    let mut slab = vec![Complex::new(0.0, 0.0); per_pass * n2];
    for first in (0..columns).step_by(per_pass) {
        let end = (first + per_pass).min(columns);
        // slab[(k1 − first) N2 + n2] = W_N^{n2 k1} Σ_{n1} x[N2 n1 + n2] W_{N1}^{n1 k1}
        for j2 in 0..n2 {
            for (j1, v) in inner_in.iter_mut().enumerate() {
                *v = x[n2 * j1 + j2];
            }
            inner
                .process_with_scratch(&mut inner_in, &mut inner_out, &mut inner_scratch)
                .expect("buffers come from the plan");
            for k1 in first..end {
                slab[(k1 - first) * n2 + j2] = inner_out[k1] * twiddles.get(j2 * k1);
            }
        }
        for k1 in first..end {
            let column = &slab[(k1 - first) * n2..(k1 - first + 1) * n2];
            for (v, c) in outer_in.iter_mut().zip(column) {
                *v = c.re;
            }
            outer
                .process_with_scratch(&mut outer_in, &mut outer_re, &mut outer_scratch)
                .expect("buffers come from the plan");
            for (v, c) in outer_in.iter_mut().zip(column) {
                *v = c.im;
            }
            outer
                .process_with_scratch(&mut outer_in, &mut outer_im, &mut outer_scratch)
                .expect("buffers come from the plan");
            let self_mirrored = k1 == 0 || (n1.is_multiple_of(2) && k1 == n1 / 2);
            for k2 in 0..n2 {
                let k = k1 + n1 * k2;
                let one_sided = if self_mirrored {
                    if k > n / 2 {
                        continue;
                    }
                    k
                } else {
                    k.min(n - k)
                };
                if one_sided < wanted_lo || one_sided >= wanted_hi {
                    continue;
                }
                let range = ranges.partition_point(|r| r.1 <= one_sided);
                if range == ranges.len() || ranges[range].0 > one_sided {
                    continue;
                }
                // Full-length spectra of the real and imaginary parts from their halves.
                let half = |s: &[Complex<f64>]| {
                    if k2 <= n2 / 2 {
                        s[k2]
                    } else {
                        s[n2 - k2].conj()
                    }
                };
                let (a, b) = (half(&outer_re), half(&outer_im));
                let z = Complex::new(a.re - b.im, a.im + b.re);
                sums[range] += bin_weight(one_sided, n) * z.norm_sqr();
            }
        }
    }
    sums
}

#[cfg(test)]
mod tests {
    use super::*;

    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        (0..n)
            .map(|i| {
                s = s
                    .wrapping_mul(6_364_136_223_846_793_005)
                    .wrapping_add(1_442_695_040_888_963_407);
                (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5 + (0.01 * i as f64).sin()
            })
            .collect()
    }

    #[test]
    fn split_picks_the_largest_divisor_below_the_root() {
        assert_eq!(split(498_719), Some((227, 2197)));
        assert_eq!(split(50_000), Some((200, 250)));
        assert_eq!(split(18_719), None); // prime
        assert_eq!(split(2 * 9973), Some((2, 9973)));
        assert_eq!(split(4), Some((2, 2)));
        assert_eq!(split(3), None);
    }

    /// Every one-sided bin, each as its own range: the four-step sums equal the direct FFT's for
    /// even and odd N and N1, including Nyquist and the self-mirrored columns.
    #[test]
    fn four_step_equals_direct_bin_by_bin() {
        for (n1, n2) in [(4, 6), (5, 7), (6, 5), (8, 8), (3, 11), (12, 10), (2, 9)] {
            let n = n1 * n2;
            let x = noise(n, n as u64);
            let ranges: Vec<(usize, usize)> = (0..=n / 2).map(|k| (k, k + 1)).collect();
            let a = direct(&x, &ranges);
            let b = four_step(&x, n1, n2, &ranges);
            for (k, (p, q)) in a.iter().zip(&b).enumerate() {
                assert!(
                    (p - q).abs() <= 1e-13 * p.abs().max(1e-3),
                    "{n1}x{n2} bin {k}: {p} vs {q}"
                );
            }
        }
    }

    /// Bands of a long record (several passes over the intermediate) agree with the direct FFT.
    #[test]
    fn four_step_equals_direct_on_long_records() {
        for n in [498_719usize, 300_000, 2 * 65_537] {
            let x = noise(n, 7);
            let (n1, n2) = split(n).unwrap();
            let edges: Vec<usize> = (0..40).map(|i| 10 + i * i * n / 4000).collect();
            let ranges: Vec<(usize, usize)> = edges.windows(2).map(|w| (w[0], w[1])).collect();
            let a = direct(&x, &ranges);
            let b = four_step(&x, n1, n2, &ranges);
            for (i, (p, q)) in a.iter().zip(&b).enumerate() {
                assert!(
                    (p / q - 1.0).abs() < 1e-12,
                    "N = {n}, range {i}: {p} vs {q}"
                );
            }
        }
    }
}
