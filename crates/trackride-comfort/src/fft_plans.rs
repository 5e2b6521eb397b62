//! FFT plans shared by every thread, each a pure function of its length and direction.
//!
//! Planning a transform (its twiddle factors, one `sin_cos` each) costs more than the
//! transforms themselves in a comfort report, which asks for the same lengths several times
//! (the weighting filter and absorbed power use the same ones), so plans are cached for the
//! process and [`crate::report::prepare`] can make them ahead on another thread.
//!
//! A single shared `rustfft` planner would not do: it builds a new plan on the largest
//! sub-transform it already holds, so the algorithm chosen for a length, and with it the last
//! bits of every spectrum, would depend on what the process had planned before (another run of
//! a sweep, the thread that ran it, whether `prepare` ran first). Each length is planned here
//! by a planner of its own, so every plan is the one a fresh process makes, and a comfort
//! report is bit-identical whatever ran before it.

use realfft::{ComplexToReal, RealFftPlanner, RealToComplex};
use std::collections::HashMap;
use std::sync::{Arc, LazyLock, Mutex, MutexGuard};

/// Plans made so far, by length.
#[derive(Default)]
struct Plans {
    forward: HashMap<usize, Arc<dyn RealToComplex<f64>>>,
    inverse: HashMap<usize, Arc<dyn ComplexToReal<f64>>>,
}

static PLANS: LazyLock<Mutex<Plans>> = LazyLock::new(|| Mutex::new(Plans::default()));

fn plans() -> MutexGuard<'static, Plans> {
    // a panic while planning leaves the cache usable: it only ever gains complete plans
    PLANS
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Forward real transform of length `n` (bins 0..=n/2).
pub(crate) fn forward(n: usize) -> Arc<dyn RealToComplex<f64>> {
    #[cfg(test)]
    requests::log(true, n);
    if let Some(p) = plans().forward.get(&n) {
        return Arc::clone(p);
    }
    // planned outside the lock, so `prepare` on another thread does not hold up a report;
    // two threads planning one length make the same plan, and the first one stored is kept
    let plan = RealFftPlanner::<f64>::new().plan_fft_forward(n);
    Arc::clone(plans().forward.entry(n).or_insert(plan))
}

/// Inverse (unnormalised) real transform of length `n`.
pub(crate) fn inverse(n: usize) -> Arc<dyn ComplexToReal<f64>> {
    #[cfg(test)]
    requests::log(false, n);
    if let Some(p) = plans().inverse.get(&n) {
        return Arc::clone(p);
    }
    let plan = RealFftPlanner::<f64>::new().plan_fft_inverse(n);
    Arc::clone(plans().inverse.entry(n).or_insert(plan))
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

    fn signal(n: usize) -> Vec<f64> {
        (0..n)
            .map(|i| (i as f64 * 0.7).sin() + 0.1 * i as f64 + (i as f64 * 0.013).cos())
            .collect()
    }

    fn spectrum(plan: &Arc<dyn RealToComplex<f64>>, n: usize) -> Vec<(u64, u64)> {
        let mut x = signal(n);
        let mut y = plan.make_output_vec();
        plan.process(&mut x, &mut y).unwrap();
        y.iter().map(|c| (c.re.to_bits(), c.im.to_bits())).collect()
    }

    #[test]
    fn cached_plans_are_reused_and_transform_like_fresh_ones() {
        let (a, b) = (forward(96), forward(96));
        assert!(
            Arc::ptr_eq(&a, &b),
            "the second request is served from the cache"
        );
        let fresh = RealFftPlanner::<f64>::new().plan_fft_forward(96);
        assert_eq!(spectrum(&a, 96), spectrum(&fresh, 96));
        let inv = inverse(96);
        let mut x = signal(96);
        let mut y = a.make_output_vec();
        a.process(&mut x, &mut y).unwrap();
        let mut back = inv.make_output_vec();
        inv.process(&mut y, &mut back).unwrap();
        assert!((back[5] / 96.0 - signal(96)[5]).abs() < 1e-12);
    }

    #[test]
    fn plans_made_on_one_thread_serve_another() {
        let made = std::thread::spawn(|| forward(1234)).join().unwrap();
        assert!(Arc::ptr_eq(&made, &forward(1234)));
    }

    /// Driver records of a sweep at 15, 20 and 25 km/h (17 008, 17 756 and 18 206 samples),
    /// analysed one after the other in one process: a planner shared with that history plans
    /// 17 756 on what it made for 17 008 and transforms to other last bits than a fresh
    /// planner (with this machine's AVX planner). The cache must give what a planner that
    /// never saw the other lengths gives, in any order.
    #[test]
    fn a_plan_does_not_depend_on_what_was_planned_before() {
        let lengths = [17_008, 17_756, 18_206, 65_536];
        let mut shared = RealFftPlanner::<f64>::new();
        let mut differs_when_shared = 0;
        for order in [[0, 1, 2, 3], [2, 1, 3, 0]] {
            for n in order.map(|k| lengths[k]) {
                let fresh = spectrum(&RealFftPlanner::<f64>::new().plan_fft_forward(n), n);
                assert_eq!(spectrum(&forward(n), n), fresh, "length {n}");
                if spectrum(&shared.plan_fft_forward(n), n) != fresh {
                    differs_when_shared += 1;
                }
            }
        }
        eprintln!("{differs_when_shared} plans of a shared planner differ from fresh ones");
    }
}
