//! FFT plans shared by every thread. Planning a transform (its twiddle factors, one `sin_cos`
//! each) cost more than the transforms themselves in a comfort report, which asks for the
//! same lengths several times (the weighting filter and absorbed power use the same ones);
//! `realfft`'s planner caches plans by length, so one planner for the process makes every plan
//! once, and [`crate::report::prepare`] can make them ahead on another thread. The plans are
//! the same ones a fresh planner makes.

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::sync::{Arc, LazyLock, Mutex};

static PLANNER: LazyLock<Mutex<RealFftPlanner<f64>>> =
    LazyLock::new(|| Mutex::new(RealFftPlanner::new()));

fn planner() -> std::sync::MutexGuard<'static, RealFftPlanner<f64>> {
    // a panic while planning leaves the cache usable: it only ever gains complete plans
    PLANNER
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Forward real transform of length `n` (bins 0..=n/2).
pub(crate) fn forward(n: usize) -> Arc<dyn RealToComplex<f64>> {
    #[cfg(test)]
    requests::log(true, n);
    planner().plan_fft_forward(n)
}

/// Inverse (unnormalised) real transform of length `n`.
pub(crate) fn inverse(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    #[cfg(test)]
    requests::log(false, n);
    planner().plan_fft_inverse(n)
}

/// The plans this thread asked for (tests: what `prepare` must cover).
#[cfg(test)]
pub(crate) mod requests {
    use std::cell::RefCell;
    use std::collections::BTreeSet;

    thread_local! {
        static SEEN: RefCell<BTreeSet<(bool, usize)>> = const { RefCell::new(BTreeSet::new()) };
    }

    pub(crate) fn log(forward: bool, n: usize) {
        SEEN.with(|s| s.borrow_mut().insert((forward, n)));
    }

    /// (forward?, length) of every plan asked for since the last call.
    pub(crate) fn take() -> BTreeSet<(bool, usize)> {
        SEEN.with(|s| std::mem::take(&mut *s.borrow_mut()))
    }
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

    #[test]
    fn plans_made_on_one_thread_serve_another() {
        let made = std::thread::spawn(|| forward(1234)).join().unwrap();
        assert!(Arc::ptr_eq(&made, &forward(1234)));
    }
}
