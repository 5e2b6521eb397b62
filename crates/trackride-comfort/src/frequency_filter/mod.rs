//! Exact linear filtering by an analogue transfer function, applied in the frequency domain, in
//! memory that does not grow with the record.
//!
//! The filter is the discrete-time system whose frequency response on [0, fs/2] is the analogue
//! `H(j2πf)` itself (no bilinear warping), the Nyquist value taken real as a real filter's must
//! be. Its impulse response `h[j]` is two-sided: a causal part that decays with the analogue
//! poles, plus, because the periodic response jumps and kinks at Nyquist, an algebraic tail
//! `(−1)^j (c/j + d/j²) + O(j⁻³)` on both sides (`c = Im H(fs/2)/π`, `d = fs Re H'(fs/2)/(2π²)`),
//! small (≈ 1e-2 of the peak / j for Wk at 500 Hz) but never decaying exponentially.
//!
//! The output is `y[n] = Σ_j h[j] x[n − j]` over every lag the record has, with `x` = 0 outside
//! it (the response starting at rest). Records of up to [`SINGLE_TRANSFORM_MAX_LEN`] samples are
//! filtered in one zero-padded transform ([`single`]); longer ones in blocks of fixed length
//! ([`blocked`]), which keep every lag too (to ≈ 1e-10 of the output's peak) in buffers whose
//! size depends on the filter and fs only.

mod blocked;
mod tail;

use realfft::num_complex::Complex;

/// Longest record filtered in one transform (of at most 2^17 points, ≈ 5 MiB of work space);
/// beyond it [`blocked`] is used, whose work space depends on the filter and fs only.
pub(crate) const SINGLE_TRANSFORM_MAX_LEN: usize = 1 << 16;

/// An analogue filter: its frequency response and how fast its slowest pole decays.
pub(crate) struct Analogue<H> {
    /// `H(j2πf)` at `f` Hz (≥ 0).
    pub response: H,
    /// Smallest decay rate `|Re p|` over the poles `p` of `H(s)`, 1/s: how long the causal part
    /// of the impulse response lasts.
    pub slowest_decay_per_s: f64,
}

/// Filters `map(x[i])` (sampled at `fs_hz`) by `filter` from rest and hands the output to `sink`
/// in consecutive chunks, in order; the chunks together hold one output sample per input sample.
///
/// `map` is applied to each input sample as it is read (a unit conversion, say), so no scaled copy
/// of the record is made. `x` must be non-empty and finite and `fs_hz` finite and > 0 (the public
/// callers check).
pub(crate) fn filter_chunks<H, M, S>(x: &[f64], fs_hz: f64, filter: &Analogue<H>, map: M, sink: S)
where
    H: Fn(f64) -> Complex<f64>,
    M: Fn(f64) -> f64,
    S: FnMut(&[f64]),
{
    match Method::for_record(x.len(), fs_hz, filter.slowest_decay_per_s) {
        Method::Single => single(x, fs_hz, &filter.response, map, sink),
        Method::Blocked(plan) => blocked::filter(x, fs_hz, filter, plan, map, sink),
    }
}

/// How `filter_chunks` filters a record.
enum Method {
    /// One transform of the whole record (`single`).
    Single,
    /// Fixed-length blocks (`blocked`).
    Blocked(blocked::Lags),
}

impl Method {
    /// Blocks only pay when the record is long and their transform is shorter than one of 2N.
    fn for_record(n: usize, fs_hz: f64, slowest_decay_per_s: f64) -> Method {
        let plan = blocked::Lags::new(fs_hz, slowest_decay_per_s);
        if n <= SINGLE_TRANSFORM_MAX_LEN || plan.fft_len >= single_len(n) {
            Method::Single
        } else {
            Method::Blocked(plan)
        }
    }
}

/// Length of `single`'s transform for `n` samples: a power of two ≥ 2N.
fn single_len(n: usize) -> usize {
    (2 * n).next_power_of_two()
}

/// Plans the transforms `filter_chunks` uses for `n` samples at `fs_hz` through `filter` (so
/// they can be made ahead, `fft_plans`).
pub(crate) fn prepare<H>(n: usize, fs_hz: f64, filter: &Analogue<H>) {
    let len = match Method::for_record(n, fs_hz, filter.slowest_decay_per_s) {
        Method::Single => single_len(n),
        Method::Blocked(plan) => plan.fft_len,
    };
    crate::fft_plans::forward(len);
    crate::fft_plans::inverse(len);
}

/// The whole filtered record as one vector (see [`filter_chunks`]).
pub(crate) fn filter<H>(x: &[f64], fs_hz: f64, filter: &Analogue<H>) -> Vec<f64>
where
    H: Fn(f64) -> Complex<f64>,
{
    let mut y = Vec::with_capacity(x.len());
    filter_chunks(x, fs_hz, filter, |v| v, |chunk| y.extend_from_slice(chunk));
    y
}

/// One transform: `map(x)` zero-padded to a power of two M ≥ 2N, multiplied by `h(k fs / M)`
/// (DC and Nyquist bins by `Re h`) and transformed back; the first N samples are the output.
///
/// The padding keeps the response to the end of the record from wrapping onto its start; what
/// the M-point grid leaves is the kernel's algebraic tail aliased with period M (≈ 1e-9 of the
/// peak at the record's ends) and the causal tail beyond M − N lags.
fn single<H, M, S>(x: &[f64], fs_hz: f64, h: &H, map: M, mut sink: S)
where
    H: Fn(f64) -> Complex<f64>,
    M: Fn(f64) -> f64,
    S: FnMut(&[f64]),
{
    let n = x.len();
    let m = single_len(n);
    let forward = crate::fft_plans::forward(m);
    let inverse = crate::fft_plans::inverse(m);

    let mut frame = forward.make_input_vec();
    for (f, &v) in frame.iter_mut().zip(x) {
        *f = map(v);
    }
    let mut bins = forward.make_output_vec();
    forward
        .process(&mut frame, &mut bins)
        .expect("buffers come from the plan");

    let df_hz = fs_hz / m as f64;
    let last = bins.len() - 1;
    for (k, b) in bins.iter_mut().enumerate() {
        let hk = h(k as f64 * df_hz);
        if k == 0 || k == last {
            *b = Complex::new(b.re * hk.re, 0.0);
        } else {
            *b *= hk;
        }
    }
    inverse
        .process(&mut bins, &mut frame)
        .expect("buffers come from the plan and DC/Nyquist are real");
    let scale = 1.0 / m as f64;
    frame.truncate(n);
    frame.iter_mut().for_each(|v| *v *= scale);
    sink(&frame);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn resonance(fn_hz: f64, q: f64) -> impl Fn(f64) -> Complex<f64> {
        move |f: f64| {
            let s = Complex::new(0.0, f / fn_hz);
            Complex::new(1.0, 0.0) / (Complex::new(1.0, 0.0) + s / q + s * s)
        }
    }

    /// Steady state of a sine through a resonant second-order filter: |H| A sin(ωt + arg H).
    #[test]
    fn sine_steady_state_has_exact_gain_and_phase() {
        let (fs, f0, fn_hz, q) = (200.0, 7.3, 5.0, 2.0);
        let h = resonance(fn_hz, q);
        let x: Vec<f64> = (0..4000)
            .map(|i| (2.0 * PI * f0 * i as f64 / fs).sin())
            .collect();
        let h0 = h(f0);
        let filt = Analogue {
            response: h,
            slowest_decay_per_s: 2.0 * PI * fn_hz / (2.0 * q),
        };
        let y = filter(&x, fs, &filt);
        for i in (1000..4000).step_by(37) {
            let exact = h0.norm() * (2.0 * PI * f0 * i as f64 / fs + h0.arg()).sin();
            assert!(
                (y[i] - exact).abs() < 1e-5,
                "sample {i}: {} vs {exact}",
                y[i]
            );
        }
    }

    /// The response to a pulse at the end of the record must not wrap onto its start
    /// (τ = 1/2π s = 16 samples here).
    #[test]
    fn no_wrap_around() {
        let mut x = vec![0.0; 1000];
        x[999] = 1.0;
        let filt = Analogue {
            response: |f: f64| Complex::new(1.0, 0.0) / Complex::new(1.0, f),
            slowest_decay_per_s: 2.0 * PI,
        };
        let y = filter(&x, 100.0, &filt);
        // Circular convolution would put h(1 sample) ≈ 0.06 at y[0] and ≈ 3e-3 at y[50].
        assert!(y[..100].iter().all(|v| v.abs() < 1e-5));
    }

    /// `map` is applied to every sample before filtering: filtering 2x equals twice filtering x.
    #[test]
    fn map_scales_the_input() {
        let x: Vec<f64> = (0..3000)
            .map(|i| ((i * 7919) % 101) as f64 - 50.0)
            .collect();
        let filt = Analogue {
            response: resonance(3.0, 0.8),
            slowest_decay_per_s: 2.0 * PI * 3.0 / 1.6,
        };
        let y = filter(&x, 100.0, &filt);
        let mut y2 = Vec::new();
        filter_chunks(&x, 100.0, &filt, |v| 2.0 * v, |c| y2.extend_from_slice(c));
        assert_eq!(y.len(), y2.len());
        for (a, b) in y.iter().zip(&y2) {
            assert!((2.0 * a - b).abs() <= 1e-12 * (1.0 + b.abs()));
        }
    }
}
