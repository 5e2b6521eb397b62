//! The evaluation's passes over the station lanes: `per_lane!(L, |k| body)` evaluates `body`
//! (an array of numbers) for every lane k < L into one array per number, a loop the compiler
//! turns into straight-line vector code.

use std::mem::MaybeUninit;

/// The results of one pass over `L` lanes, `N` arrays (one per quantity) filled lane by
/// lane: nothing is zero-filled first (that memset would cost a tenth of an evaluation).
pub(super) struct LaneArrays<const N: usize, const L: usize>(MaybeUninit<[[f64; L]; N]>);

impl<const N: usize, const L: usize> LaneArrays<N, L> {
    #[inline(always)]
    pub(super) fn new() -> Self {
        LaneArrays(MaybeUninit::uninit())
    }

    /// Writes lane `k` of every array.
    #[inline(always)]
    pub(super) fn set(&mut self, k: usize, values: [f64; N]) {
        let arrays = self.0.as_mut_ptr();
        for (i, v) in values.into_iter().enumerate() {
            // SAFETY: `arrays` points to our own storage; the indexing is bounds-checked and
            // assigning an f64 neither reads nor drops the old (uninitialised) value.
            unsafe { (*arrays)[i][k] = v };
        }
    }

    /// # Safety
    /// `set` was called for every lane.
    #[inline(always)]
    pub(super) unsafe fn finish(self) -> [[f64; L]; N] {
        // SAFETY: the caller's contract; an f64 has no invalid values.
        unsafe { self.0.assume_init() }
    }
}

/// `per_lane!(L, |k| body)`: evaluates `body`, an array of `N` numbers, for every lane
/// `k < L` and returns the `N` arrays of its results. A pass of the evaluation: the loop
/// vectorises, and the body is inlined (a closure would not always be).
macro_rules! per_lane {
    ($lanes:expr, |$k:ident| $body:expr) => {{
        let mut arrays = $crate::eom::lanes::LaneArrays::<_, { $lanes }>::new();
        for $k in 0..$lanes {
            arrays.set($k, $body);
        }
        // SAFETY: every lane was set just above.
        unsafe { arrays.finish() }
    }};
}

pub(super) use per_lane;
