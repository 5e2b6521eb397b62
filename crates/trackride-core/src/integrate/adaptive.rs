//! The adaptive engine shared by the 7-stage FSAL 5(4) pairs (Dormand–Prince, Tsitouras):
//! embedded error estimate, PI step-size controller (Hairer, Nørsett & Wanner, "Solving ODEs
//! I", §II.4-5), retries across contact events, landing on requested times, free steps read
//! by the pair's own continuous extension and, near the step limit, kept on its grid
//! (`Adaptive::grid_stop`). The local error estimate sees the kinks of
//! stop contacts and lift-off and shortens the step across them.

use super::{IntegrationError, Integrator, IntegratorStats, OdeSystem, first_non_finite};

/// Relative slack of a step that lands on a requested time: a step up to this much longer
/// than proposed (or than the limit) takes the remainder whole, and an event step of
/// `event_step_s` so lengthened still counts as one (rejecting it would retry the same step
/// forever).
const LANDING_SLACK: f64 = 1e-8;

/// The largest fraction of a proposed step by which a free step is shortened or lengthened
/// (never past the step limit) to land on a requested time or the grid of the step limit.
const GRID_SNAP: f64 = 0.1;

/// The coefficients of a 7-stage FSAL 5(4) pair: nodes `C`, the lower triangle `A` of rows
/// 2-6, the fifth-order weights `B` (row 7 of A: the state at the step end, where stage 7 is
/// evaluated, so B7 = 0) and `E` = bhat - b, the embedded error estimate. Associated consts so
/// the engine's stage sums unroll with constant coefficients and skip the zero ones.
pub trait Pair {
    /// The method's name in scenario files and reports.
    const NAME: &'static str;
    const C2: f64;
    const C3: f64;
    const C4: f64;
    const C5: f64;
    const C6: f64;
    const A21: f64;
    const A31: f64;
    const A32: f64;
    const A41: f64;
    const A42: f64;
    const A43: f64;
    const A51: f64;
    const A52: f64;
    const A53: f64;
    const A54: f64;
    const A61: f64;
    const A62: f64;
    const A63: f64;
    const A64: f64;
    const A65: f64;
    const B1: f64;
    const B2: f64;
    const B3: f64;
    const B4: f64;
    const B5: f64;
    const B6: f64;
    const E1: f64;
    const E2: f64;
    const E3: f64;
    const E4: f64;
    const E5: f64;
    const E6: f64;
    const E7: f64;

    /// The coefficients of the continuous extension of one accepted step of length `h` from
    /// `y` to `y_new`, with stages k1 and `k` = [k2, ..., k7] (k7 = f at the step end).
    fn dense<const N: usize>(
        h: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        k1: &[f64; N],
        k: &[[f64; N]; 6],
        dense: &mut [[f64; N]; 5],
    );

    /// The state at fraction `th` of the step from the coefficients of `dense`.
    fn interpolate<const N: usize>(th: f64, dense: &[[f64; N]; 5], out: &mut [f64; N]);
}

/// Tolerances and limits of the adaptive methods.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveParameters {
    pub rtol: f64,
    pub atol: f64,
    pub max_step_s: f64,
    pub min_step_s: f64,
    /// The largest step across a change of the system's regime (`OdeSystem::regime`: a
    /// contact made or lost). The embedded error estimate is blind to such a kink inside a
    /// long step, so a step that spans one is retried at this length. Infinite: off.
    pub event_step_s: f64,
}

impl Default for AdaptiveParameters {
    fn default() -> Self {
        AdaptiveParameters {
            rtol: 1e-6,
            atol: 1e-9,
            max_step_s: 0.01,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        }
    }
}

impl AdaptiveParameters {
    /// Both tolerances divided by `factor` (the reference of a convergence check).
    pub fn tightened(self, factor: f64) -> Self {
        AdaptiveParameters {
            rtol: self.rtol / factor,
            atol: self.atol / factor,
            ..self
        }
    }
}

/// The adaptive integrator with pair `P`. It either lands on requested times
/// (`Integrator::advance`) or steps freely (`step`) and is read between steps by its
/// continuous extension (`interpolate`), so output times do not bound the step.
#[derive(Clone, Debug)]
pub struct Adaptive<P: Pair, const N: usize> {
    pub parameters: AdaptiveParameters,
    /// Step proposed by the controller for the next step.
    h: f64,
    err_prev: f64,
    rejected_last: bool,
    /// The step accepted next ends just before a located change of regime: the one after it
    /// crosses the change at `event_step_s`.
    crossing_next: bool,
    /// `OdeSystem::regime` at the start of the next step (None before the first `step`).
    regime: Option<u128>,
    stats: IntegratorStats,
    /// Stages k2..k7 of the last attempt (k7 = f(t_new, y_new)).
    k: [[f64; N]; 6],
    y_new: [f64; N],
    /// The last accepted step of `step`: its start, length and the coefficients of the pair's
    /// continuous extension.
    dense_t: f64,
    dense_h: f64,
    dense: [[f64; N]; 5],
    pair: std::marker::PhantomData<P>,
}

impl<P: Pair, const N: usize> Adaptive<P, N> {
    pub fn new(parameters: AdaptiveParameters) -> Self {
        Adaptive {
            parameters,
            h: parameters.max_step_s.min(1e-3),
            err_prev: 1e-4,
            rejected_last: false,
            crossing_next: false,
            regime: None,
            stats: IntegratorStats::default(),
            k: [[0.0; N]; 6],
            y_new: [0.0; N],
            dense_t: 0.0,
            dense_h: 0.0,
            dense: [[0.0; N]; 5],
            pair: std::marker::PhantomData,
        }
    }
}

/// `c1 k1[j] + c2 k2[j] + ...` summed left to right over the nonzero coefficients only (they
/// are the pair's consts, so the test folds away at compile time).
macro_rules! weighted {
    ($j:expr, [$c1:expr $(, $c:expr)* $(,)?], [$k1:expr $(, $k:expr)* $(,)?]) => {{
        #[allow(unused_mut)] // a single term
        let mut s = $c1 * $k1[$j];
        $(
            if $c != 0.0 {
                s += $c * $k[$j];
            }
        )*
        s
    }};
}
pub(super) use weighted;

/// How one attempted step ended.
enum Attempt {
    Accepted,
    Rejected,
}

impl<P: Pair, const N: usize> Adaptive<P, N> {
    /// A stage the system could not evaluate rejects the step: retry at a quarter of it,
    /// or give up (`Err`) when that would fall below the minimum step.
    fn reject_failed_stage(&mut self, h: f64) -> Result<(), ()> {
        if h * 0.25 < self.parameters.min_step_s {
            return Err(());
        }
        self.reject(h * 0.25);
        Ok(())
    }

    /// A rejected attempt: retry at `h_next`.
    fn reject(&mut self, h_next: f64) -> Attempt {
        self.h = h_next;
        self.stats.rejected += 1;
        self.rejected_last = true;
        Attempt::Rejected
    }

    /// Try one step of length `h` from (t, y) with k1 = f(t, y); `t_new` is t + h, passed in
    /// so a step can land exactly on a requested time. On acceptance `y_new` holds the new
    /// state and `k[5]` = f(t_new, y_new); the controller's next proposal is in `self.h`.
    #[inline(always)]
    fn attempt<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        h: f64,
        t_new: f64,
        y: &[f64; N],
        k1: &[f64; N],
    ) -> Result<Attempt, IntegrationError<S::Error>> {
        let p = self.parameters;
        let mut tmp = [0.0; N];
        // A stage the system cannot evaluate (e.g. a stage state past a gas spring's
        // exhaustion, which the exact trajectory never reaches) rejects the step.
        macro_rules! stage {
            // (0.0 + the sum: the same bits as summing from 0.0, which the stages have always
            // done; the two differ at most in the sign of a zero before the first non-zero term)
            ($out:expr, $c:expr, [$($a:expr),+], [$($kk:expr),+]) => {
                for j in 0..N {
                    tmp[j] = y[j] + h * (0.0 + weighted!(j, [$($a),+], [$($kk),+]));
                }
                self.stats.rhs_evaluations += 1;
                if let Err(e) = sys.rhs(t + $c * h, &tmp, &mut self.k[$out]) {
                    self.reject_failed_stage(h).map_err(|()| IntegrationError::System(e))?;
                    return Ok(Attempt::Rejected);
                }
            };
        }
        stage!(0, P::C2, [P::A21], [k1]);
        stage!(1, P::C3, [P::A31, P::A32], [k1, self.k[0]]);
        stage!(
            2,
            P::C4,
            [P::A41, P::A42, P::A43],
            [k1, self.k[0], self.k[1]]
        );
        stage!(
            3,
            P::C5,
            [P::A51, P::A52, P::A53, P::A54],
            [k1, self.k[0], self.k[1], self.k[2]]
        );
        stage!(
            4,
            P::C6,
            [P::A61, P::A62, P::A63, P::A64, P::A65],
            [k1, self.k[0], self.k[1], self.k[2], self.k[3]]
        );
        let [k2, k3, k4, k5, k6, _] = &self.k;
        for j in 0..N {
            let s = weighted!(
                j,
                [P::B1, P::B2, P::B3, P::B4, P::B5, P::B6],
                [k1, k2, k3, k4, k5, k6]
            );
            self.y_new[j] = y[j] + h * s;
        }
        if let Some(index) = first_non_finite(&self.y_new) {
            return Err(IntegrationError::NonFinite { t: t_new, index });
        }
        self.stats.rhs_evaluations += 1;
        if let Err(e) = sys.rhs(t_new, &self.y_new, &mut self.k[5]) {
            self.reject_failed_stage(h)
                .map_err(|()| IntegrationError::System(e))?;
            return Ok(Attempt::Rejected);
        }
        let regime = sys.regime();
        // a step of event_step_s lengthened to land on a requested time (`longest_landing`)
        // is an event step
        if self.regime != Some(regime) && h > self.longest_landing(p.event_step_s) {
            let before = self.locate_regime_change(sys, t, h, y, k1);
            if before > self.longest_landing(p.event_step_s) {
                // up to the change first, then across it
                self.crossing_next = true;
                return Ok(self.reject(before));
            }
            return Ok(self.reject(p.event_step_s));
        }
        let [k2, k3, k4, k5, k6, k7] = &self.k;
        // the scaled errors all at once (vectorised), then summed in order
        let scaled: [f64; N] = std::array::from_fn(|j| {
            let e = h * weighted!(
                j,
                [P::E1, P::E2, P::E3, P::E4, P::E5, P::E6, P::E7],
                [k1, k2, k3, k4, k5, k6, k7]
            );
            let sc = p.atol + p.rtol * y[j].abs().max(self.y_new[j].abs());
            (e / sc) * (e / sc)
        });
        let sum = scaled.iter().fold(0.0, |sum, v| sum + v);
        let err = (sum / N as f64).sqrt();
        if err <= 1.0 {
            // PI controller, β = 0.04 (Hairer's DOPRI5 defaults; both pairs' error estimates
            // are of fourth order, hence the exponent 1/5)
            let fac = 0.9 * err.max(1e-10).powf(-0.2 + 0.04 * 0.75) * self.err_prev.powf(0.04);
            // no growth straight after a rejection (Hairer's DOPRI5): it would only repeat it
            let grow = fac.clamp(0.2, if self.rejected_last { 1.0 } else { 10.0 });
            self.err_prev = err.max(1e-4);
            self.rejected_last = false;
            self.h = (h * grow).min(p.max_step_s);
            if self.crossing_next {
                self.h = self.h.min(p.event_step_s);
                self.crossing_next = false;
            }
            self.regime = Some(regime);
            self.stats.steps += 1;
            Ok(Attempt::Accepted)
        } else {
            Ok(self.reject(h * (0.9 * err.powf(-0.2)).max(0.2)))
        }
    }

    /// How far into an attempted step of `h` from (t, y) the system keeps the regime it
    /// started in: bisection on the attempt's continuous extension (the system evaluated at
    /// each midpoint) to 1/16 of the step; a midpoint it cannot evaluate counts as changed.
    fn locate_regime_change<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        h: f64,
        y: &[f64; N],
        k1: &[f64; N],
    ) -> f64 {
        let start = self.regime;
        P::dense(h, y, &self.y_new, k1, &self.k, &mut self.dense);
        let (mut lo, mut hi) = (0.0, 1.0);
        let (mut at, mut f) = ([0.0; N], [0.0; N]);
        for _ in 0..4 {
            let mid = 0.5 * (lo + hi);
            P::interpolate(mid, &self.dense, &mut at);
            self.stats.rhs_evaluations += 1;
            let same = sys.rhs(t + mid * h, &at, &mut f).is_ok() && Some(sys.regime()) == start;
            if same {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        lo * h
    }

    /// Before the first step: the regime at the start, from the caller's evaluation of k1.
    fn start_regime<S: OdeSystem<N>>(&mut self, sys: &S) {
        if self.regime.is_none() {
            self.regime = Some(sys.regime());
        }
    }

    /// One accepted step from (t, y), k1 = f(t, y), of the controller's length but ending no
    /// later than `t_stop`; returns the new time, with y and k1 updated. The step can then be
    /// read anywhere inside by `interpolate`. On entry the system's last evaluation is k1's
    /// (its regime starts the first step), as on return.
    #[inline(always)]
    pub fn step<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        t_stop: f64,
        y: &mut [f64; N],
        k1: &mut [f64; N],
    ) -> Result<f64, IntegrationError<S::Error>> {
        let p = self.parameters;
        self.start_regime(sys);
        loop {
            let remaining = t_stop - t;
            let proposed = self.h.min(p.max_step_s);
            // the last step takes the rest; the one before it shares the rest with it rather
            // than leaving a sliver
            // a step up to a located change of regime is not lengthened past it
            let whole = if self.crossing_next {
                proposed * (1.0 + LANDING_SLACK)
            } else {
                self.longest_landing(proposed)
            };
            let (h, t_new) = if remaining <= whole {
                (remaining, t_stop)
            } else if remaining < 2.0 * proposed {
                (0.5 * remaining, t + 0.5 * remaining)
            } else {
                (proposed, t + proposed)
            };
            if h < p.min_step_s {
                return Err(IntegrationError::StepUnderflow { t, h });
            }
            let proposal = self.h;
            if let Attempt::Accepted = self.attempt(sys, t, h, t_new, y, k1)? {
                if t_new == t_stop && h < proposal {
                    // a step cut short to land on the stop leaves the proposal as it was
                    self.h = proposal;
                }
                P::dense(h, y, &self.y_new, k1, &self.k, &mut self.dense);
                self.dense_t = t;
                self.dense_h = h;
                *y = self.y_new;
                *k1 = self.k[5];
                return Ok(t_new);
            }
        }
    }

    /// Where the next free step from `t` ends to keep steps near the limit on its grid: once
    /// the controller proposes at least nine tenths of `max_step_s`, at the next multiple
    /// k·`max_step_s` (one shorter step to reach the grid, then steps of the limit), else
    /// infinity. An output grid the step grid shares (k·`max_step_s` = n/rate, the same bits
    /// when 1/`max_step_s` is an integer) then gets a sample at each step end at no extra
    /// evaluation. The grid does not depend on the output rate, so neither does the
    /// trajectory.
    pub fn grid_stop(&self, t: f64) -> f64 {
        let p = self.parameters;
        let h = self.h.min(p.max_step_s);
        if h < (1.0 - GRID_SNAP) * p.max_step_s || self.crossing_next {
            return f64::INFINITY;
        }
        let per_s = 1.0 / p.max_step_s;
        let mut k = (t * per_s).floor() + 1.0;
        if k / per_s <= t {
            k += 1.0;
        }
        if k / per_s - t < GRID_SNAP * h {
            // the next grid point is a sliver away: the one after it
            k += 1.0;
        }
        let on_grid = k / per_s;
        if on_grid - t <= self.longest_landing(h) {
            on_grid
        } else {
            f64::INFINITY
        }
    }

    /// The longest step that takes a requested stop whole from a proposal of `h` (≤ the
    /// limit): up to a tenth longer, never past the limit.
    fn longest_landing(&self, h: f64) -> f64 {
        let limit = self.parameters.max_step_s * (1.0 + LANDING_SLACK);
        (h * (1.0 + GRID_SNAP))
            .min(limit)
            .max(h * (1.0 + LANDING_SLACK))
    }

    /// The state at `t` inside the last step taken by `step` (fourth order for both pairs).
    #[inline(always)]
    pub fn interpolate(&self, t: f64, out: &mut [f64; N]) {
        let th = (t - self.dense_t) / self.dense_h;
        P::interpolate(th, &self.dense, out);
    }
}

impl<P: Pair, const N: usize> Integrator<N> for Adaptive<P, N> {
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        mut t: f64,
        t_end: f64,
        y: &mut [f64; N],
        k1: &mut [f64; N],
    ) -> Result<(), IntegrationError<S::Error>> {
        let p = self.parameters;
        self.start_regime(sys);
        let mut stepped = false;
        while t < t_end {
            let remaining = t_end - t;
            // fill the rest of the output interval with equal steps no longer than proposed,
            // rather than a full step and a sliver
            let proposed = self.h.min(p.max_step_s);
            let pieces = (remaining / proposed * (1.0 - LANDING_SLACK))
                .ceil()
                .max(1.0);
            let last = pieces == 1.0;
            let h = if last { remaining } else { remaining / pieces };
            if h < p.min_step_s && !last {
                return Err(IntegrationError::StepUnderflow { t, h });
            }
            let t_new = if last { t_end } else { t + h };
            let proposal = self.h;
            if let Attempt::Accepted = self.attempt(sys, t, h, t_new, y, k1)? {
                if last && h < proposal {
                    // a step cut short to land on t_end leaves the proposal as it was
                    self.h = proposal;
                }
                t = t_new;
                *y = self.y_new;
                *k1 = self.k[5];
                stepped = true;
            }
        }
        if !stepped {
            // keep the contract: the system's last evaluation is at (t_end, y)
            sys.rhs(t_end, y, k1).map_err(IntegrationError::System)?;
            self.stats.rhs_evaluations += 1;
        }
        Ok(())
    }

    fn stats(&self) -> IntegratorStats {
        self.stats
    }
}

/// Shared by the pairs' tests: a forced oscillator with a closed-form solution and runs of
/// the engine on it.
#[cfg(test)]
pub(super) mod testing {
    use super::*;

    /// y'' = -4 y + cos(t): time-dependent forcing (the case a popular crate gets wrong).
    pub struct Forced;
    impl OdeSystem<2> for Forced {
        type Error = ();
        fn rhs(&mut self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            dy[0] = y[1];
            dy[1] = -4.0 * y[0] + t.cos();
            Ok(())
        }
    }
    /// The exact solution with y(0) = 0, y'(0) = 0: (cos t - cos 2t) / 3.
    pub fn exact(t: f64) -> f64 {
        (t.cos() - (2.0 * t).cos()) / 3.0
    }
    /// Its derivative.
    pub fn dexact(t: f64) -> f64 {
        (-t.sin() + 2.0 * (2.0 * t).sin()) / 3.0
    }

    /// Tolerances too loose to cut a step of `h`: fixed steps.
    pub fn fixed(h: f64) -> AdaptiveParameters {
        AdaptiveParameters {
            rtol: 1.0,
            atol: 1.0,
            max_step_s: h,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        }
    }

    fn tolerance(rtol: f64, max_step_s: f64) -> AdaptiveParameters {
        AdaptiveParameters {
            rtol,
            atol: rtol * 1e-2,
            max_step_s,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        }
    }

    /// y(10) after output intervals of 0.1 s through `Integrator::advance`.
    pub fn run<I: Integrator<2>>(mut int: I, t_end: f64) -> f64 {
        let mut y = [0.0, 0.0];
        let mut dy = [0.0; 2];
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let n = (t_end / 0.1f64).round() as usize;
        for i in 0..n {
            int.advance(
                &mut Forced,
                i as f64 * 0.1,
                (i + 1) as f64 * 0.1,
                &mut y,
                &mut dy,
            )
            .unwrap();
        }
        y[0]
    }

    /// Error at t = 10 of free steps of the engine with `p`.
    pub fn free_error<P: Pair>(p: AdaptiveParameters) -> f64 {
        let mut int = Adaptive::<P, 2>::new(p);
        let (mut y, mut dy) = ([0.0, 0.0], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let mut t = 0.0;
        while t < 10.0 {
            t = int.step(&mut Forced, t, 10.0, &mut y, &mut dy).unwrap();
        }
        (y[0] - exact(10.0)).abs()
    }

    /// The worst error of the continuous extension at θ = 1/4, 1/2, 3/4 of fixed steps of h.
    fn midpoint_error<P: Pair>(h: f64) -> f64 {
        let mut int = Adaptive::<P, 2>::new(fixed(h));
        let (mut y, mut dy, mut out) = ([0.0, 0.0], [0.0; 2], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let (mut t, mut worst) = (0.0, 0.0f64);
        while t < 10.0 {
            let t_new = int.step(&mut Forced, t, 10.0, &mut y, &mut dy).unwrap();
            for theta in [0.25, 0.5, 0.75] {
                let tm = t + theta * (t_new - t);
                int.interpolate(tm, &mut out);
                worst = worst.max((out[0] - exact(tm)).abs());
            }
            t = t_new;
        }
        assert_eq!(t, 10.0, "the last step lands on the stop");
        worst
    }

    /// Midpoint errors of the continuous extension with steps of h: the interpolant is of
    /// fourth order, so with the fifth-order steps the error falls ~2^5 per halving of h.
    pub fn check_continuous_extension<P: Pair>() {
        let (coarse, fine) = (midpoint_error::<P>(0.2), midpoint_error::<P>(0.1));
        let order = (coarse / fine).log2();
        assert!(coarse < 1e-4, "{}: error {coarse}", P::NAME);
        assert!(
            order > 3.8,
            "{}: observed order {order} ({coarse} -> {fine})",
            P::NAME
        );
    }

    /// Free steps at the limit of 0.2 s end on its grid k·0.2 (the bits of k / 5, as an
    /// output grid of 10 Hz has them) once they reach it, never longer than the limit; steps
    /// well below the limit are not bound to the grid.
    pub fn check_grid<P: Pair>() {
        let mut int = Adaptive::<P, 2>::new(fixed(0.2));
        let (mut y, mut dy) = ([0.0, 0.0], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let (mut t, mut on_grid) = (0.0, 0);
        while t < 10.0 {
            let stop = int.grid_stop(t).min(10.0);
            let t_new = int.step(&mut Forced, t, stop, &mut y, &mut dy).unwrap();
            assert!(
                t_new - t <= 0.2 * (1.0 + 1e-8),
                "{}: a step of {}",
                P::NAME,
                t_new - t
            );
            let k = (t_new * 5.0).round();
            if on_grid > 0 {
                assert_eq!(
                    t_new.to_bits(),
                    (2.0 * k / 10.0).to_bits(),
                    "{}: {t_new}",
                    P::NAME
                );
            }
            if t_new == k / 5.0 {
                on_grid += 1;
            }
            t = t_new;
        }
        assert!(on_grid >= 48, "{}: {on_grid} steps on the grid", P::NAME);
        let mut tight = Adaptive::<P, 2>::new(tolerance(1e-9, 0.2));
        let (mut y, mut dy) = ([0.0, 0.0], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let mut t = 0.0;
        while t < 2.0 {
            assert_eq!(tight.grid_stop(t), f64::INFINITY, "{}: at {t}", P::NAME);
            t = tight.step(&mut Forced, t, 2.0, &mut y, &mut dy).unwrap();
        }
    }

    /// y' = 1 whose regime switches at t = 0.37 (the time of its last evaluation).
    struct Switch {
        last_t: f64,
    }
    impl OdeSystem<2> for Switch {
        type Error = ();
        fn rhs(&mut self, t: f64, _y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            self.last_t = t;
            *dy = [1.0, 0.0];
            Ok(())
        }
        fn regime(&self) -> u128 {
            (self.last_t >= 0.37) as u128
        }
    }

    /// A step of 0.2 across the switch is located to 1/16 of it: the next step ends just
    /// before the switch and the one after crosses it at `event_step_s`, so the run to 1 s
    /// takes a handful of steps rather than a train of event steps.
    pub fn check_located_regime_change<P: Pair>() {
        let mut int = Adaptive::<P, 2>::new(AdaptiveParameters {
            event_step_s: 0.01,
            ..fixed(0.2)
        });
        let mut sys = Switch { last_t: 0.0 };
        let (mut y, mut dy) = ([0.0, 0.0], [0.0; 2]);
        sys.rhs(0.0, &y, &mut dy).unwrap();
        let (mut t, mut ends) = (0.0, vec![]);
        while t < 1.0 {
            t = int.step(&mut sys, t, 1.0, &mut y, &mut dy).unwrap();
            ends.push(t);
        }
        let crossing = ends.iter().position(|&e| e >= 0.37).unwrap();
        let (before, after) = (ends[crossing - 1], ends[crossing]);
        assert!(
            (0.37 - 0.2 / 16.0..0.37).contains(&before),
            "{}: the step before the switch ends at {before}: {ends:?}",
            P::NAME
        );
        assert!(
            after - before <= 0.01 * (1.0 + 0.1),
            "{}: {ends:?}",
            P::NAME
        );
        // without the location: a train of 0.01 steps up to the switch, 14 in all
        assert!(
            ends.len() <= 10,
            "{}: {} steps: {ends:?}",
            P::NAME,
            ends.len()
        );
        assert!((y[0] - 1.0).abs() < 1e-12, "{}: y(1) = {}", P::NAME, y[0]);
    }

    /// Landing on output times, the error at t = 10 stays within 100 rtol, and tightening the
    /// tolerance reduces it.
    pub fn check_tolerance<P: Pair>() {
        let err = |rtol: f64| {
            (run(Adaptive::<P, 2>::new(tolerance(rtol, 0.5)), 10.0) - exact(10.0)).abs()
        };
        for rtol in [1e-5, 1e-8] {
            assert!(
                err(rtol) < 100.0 * rtol,
                "{}: rtol {rtol}: error {}",
                P::NAME,
                err(rtol)
            );
        }
        let (coarse, fine) = (err(1e-5), err(1e-9));
        assert!(
            fine < coarse / 100.0,
            "{}: tightening the tolerance must reduce the error: {coarse} -> {fine}",
            P::NAME
        );
    }

    /// The pair's coefficients are consistent: rows of A sum to the nodes, b and bhat = b + e
    /// sum to 1, and the continuous extension runs from the step's start (θ = 0) to its end
    /// (θ = 1) for arbitrary stages.
    pub fn check_tableau<P: Pair>() {
        let close = |a: f64, b: f64, what: &str| {
            // rounding of coefficients up to ~90 in magnitude
            assert!((a - b).abs() < 1e-13, "{}: {what}: {a} vs {b}", P::NAME);
        };
        close(P::A21, P::C2, "row 2");
        close(P::A31 + P::A32, P::C3, "row 3");
        close(P::A41 + P::A42 + P::A43, P::C4, "row 4");
        close(P::A51 + P::A52 + P::A53 + P::A54, P::C5, "row 5");
        close(P::A61 + P::A62 + P::A63 + P::A64 + P::A65, P::C6, "row 6");
        let b = [P::B1, P::B2, P::B3, P::B4, P::B5, P::B6, 0.0];
        let e = [P::E1, P::E2, P::E3, P::E4, P::E5, P::E6, P::E7];
        close(b.iter().sum(), 1.0, "sum of b");
        close(
            b.iter().zip(&e).map(|(b, e)| b + e).sum(),
            1.0,
            "sum of bhat",
        );
        assert!(
            e.iter().any(|&e| e != 0.0),
            "{}: no error estimate",
            P::NAME
        );
        // arbitrary stages, three components
        let h = 0.37;
        let k1 = [0.3, -1.7, 2.2];
        let k: [[f64; 3]; 6] =
            std::array::from_fn(|i| std::array::from_fn(|j| ((i * 3 + j) as f64 * 0.77).sin()));
        let y = [1.0, -0.5, 0.25];
        let y_new: [f64; 3] = std::array::from_fn(|j| {
            let ks = [k1[j], k[0][j], k[1][j], k[2][j], k[3][j], k[4][j]];
            y[j] + h * b.iter().zip(ks).map(|(b, k)| b * k).sum::<f64>()
        });
        let mut dense = [[0.0; 3]; 5];
        P::dense(h, &y, &y_new, &k1, &k, &mut dense);
        let (mut start, mut end) = ([0.0; 3], [0.0; 3]);
        P::interpolate(0.0, &dense, &mut start);
        P::interpolate(1.0, &dense, &mut end);
        for j in 0..3 {
            close(start[j], y[j], "interpolant at θ = 0");
            close(end[j], y_new[j], "interpolant at θ = 1");
        }
    }
}
