//! FFT plans shared within a thread. Planning a transform (its twiddle factors, one `sin_cos`
//! each) cost more than the transforms themselves in a comfort report, which asks for the
//! same lengths several times (the weighting filter and absorbed power use the same block
//! length); `realfft`'s planner caches plans by length, so one planner per thread makes every
//! plan once per thread and length. The plans are the same ones a fresh planner makes.

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::cell::RefCell;
use std::sync::Arc;

thread_local! {
    static PLANNER: RefCell<RealFftPlanner<f64>> = RefCell::new(RealFftPlanner::new());
}

/// Forward real transform of length `n` (bins 0..=n/2).
pub(crate) fn forward(n: usize) -> Arc<dyn RealToComplex<f64>> {
    PLANNER.with(|p| p.borrow_mut().plan_fft_forward(n))
}

/// Inverse (unnormalised) real transform of length `n`.
pub(crate) fn inverse(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    PLANNER.with(|p| p.borrow_mut().plan_fft_inverse(n))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cached_plans_are_reused_and_transform_like_fresh_ones() {
        let (a, b) = (forward(96), forward(96));
        assert!(
            Arc::ptr_eq(&a, &b),
            "the second request is served from the cache"
        );
        let fresh = RealFftPlanner::<f64>::new().plan_fft_forward(96);
        let x: Vec<f64> = (0..96)
            .map(|i| (i as f64 * 0.7).sin() + 0.1 * i as f64)
            .collect();
        let (mut x1, mut x2) = (x.clone(), x);
        let (mut y1, mut y2) = (a.make_output_vec(), fresh.make_output_vec());
        a.process(&mut x1, &mut y1).unwrap();
        fresh.process(&mut x2, &mut y2).unwrap();
        assert_eq!(y1, y2);
        let inv = inverse(96);
        let mut back = inv.make_output_vec();
        inv.process(&mut y1, &mut back).unwrap();
        assert!((back[5] / 96.0 - ((5.0f64 * 0.7).sin() + 0.5)).abs() < 1e-12);
    }
}
