//! Dormand–Prince 5(4) with FSAL and a PI step-size controller (Hairer, Nørsett & Wanner,
//! "Solving ODEs I", §II.4-5). The local error estimate sees the kinks of stop contacts and
//! lift-off and shortens the step across them; steps are cut to land on output times.

use super::{IntegrationError, Integrator, IntegratorStats, OdeSystem, first_non_finite};

/// Tolerances and limits of the adaptive method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Parameters {
    pub rtol: f64,
    pub atol: f64,
    pub max_step_s: f64,
    pub min_step_s: f64,
    /// The largest step across a change of the system's regime (`OdeSystem::regime`: a
    /// contact made or lost). The embedded error estimate is blind to such a kink inside a
    /// long step, so a step that spans one is retried at this length. Infinite: off.
    pub event_step_s: f64,
}

impl Default for Dopri5Parameters {
    fn default() -> Self {
        Dopri5Parameters {
            rtol: 1e-6,
            atol: 1e-9,
            max_step_s: 0.01,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        }
    }
}

/// The adaptive integrator. It either lands on requested times (`Integrator::advance`) or
/// steps freely (`step`) and is read between steps by its continuous extension
/// (`interpolate`), so output times do not bound the step.
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    pub parameters: Dopri5Parameters,
    /// Step proposed by the controller for the next step.
    h: f64,
    err_prev: f64,
    rejected_last: bool,
    /// `OdeSystem::regime` at the start of the next step (None before the first `step`).
    regime: Option<u64>,
    stats: IntegratorStats,
    k: [[f64; N]; 6],
    y_new: [f64; N],
    /// The last accepted step of `step`: its start, length and the coefficients of its
    /// fourth-order continuous extension (Hairer's CONTD5 form).
    dense_t: f64,
    dense_h: f64,
    dense: [[f64; N]; 5],
}

impl<const N: usize> Dopri5<N> {
    pub fn new(parameters: Dopri5Parameters) -> Self {
        Dopri5 {
            parameters,
            h: parameters.max_step_s.min(1e-3),
            err_prev: 1e-4,
            rejected_last: false,
            regime: None,
            stats: IntegratorStats::default(),
            k: [[0.0; N]; 6],
            y_new: [0.0; N],
            dense_t: 0.0,
            dense_h: 0.0,
            dense: [[0.0; N]; 5],
        }
    }
}

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const B1: f64 = 35.0 / 384.0;
const B3: f64 = 500.0 / 1113.0;
const B4: f64 = 125.0 / 192.0;
const B5: f64 = -2187.0 / 6784.0;
const B6: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// continuous extension (Hairer, Nørsett & Wanner, "Solving ODEs I", §II.6; DOPRI5's CONTD5)
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// How one attempted step ended.
enum Attempt {
    Accepted,
    Rejected,
}

impl Dopri5Parameters {
    /// Both tolerances divided by `factor` (the reference of a convergence check).
    pub fn tightened(self, factor: f64) -> Self {
        Dopri5Parameters {
            rtol: self.rtol / factor,
            atol: self.atol / factor,
            ..self
        }
    }
}

impl<const N: usize> Dopri5<N> {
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
            ($out:expr, $c:expr, $($a:expr, $kk:expr),+) => {
                for j in 0..N { tmp[j] = y[j] + h * (0.0 $(+ $a * $kk[j])+); }
                self.stats.rhs_evaluations += 1;
                if let Err(e) = sys.rhs(t + $c * h, &tmp, &mut self.k[$out]) {
                    self.reject_failed_stage(h).map_err(|()| IntegrationError::System(e))?;
                    return Ok(Attempt::Rejected);
                }
            };
        }
        stage!(0, C2, A21, k1);
        stage!(1, C3, A31, k1, A32, self.k[0]);
        stage!(2, C4, A41, k1, A42, self.k[0], A43, self.k[1]);
        stage!(
            3, C5, A51, k1, A52, self.k[0], A53, self.k[1], A54, self.k[2]
        );
        stage!(
            4, 1.0, A61, k1, A62, self.k[0], A63, self.k[1], A64, self.k[2], A65, self.k[3]
        );
        let [_, k3, k4, k5, k6, _] = &self.k;
        for j in 0..N {
            self.y_new[j] =
                y[j] + h * (B1 * k1[j] + B3 * k3[j] + B4 * k4[j] + B5 * k5[j] + B6 * k6[j]);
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
        if self.regime != Some(regime) && h > p.event_step_s {
            return Ok(self.reject(p.event_step_s));
        }
        let [_, k3, k4, k5, k6, k7] = &self.k;
        // the scaled errors all at once (vectorised), then summed in order
        let scaled: [f64; N] = std::array::from_fn(|j| {
            let e =
                h * (E1 * k1[j] + E3 * k3[j] + E4 * k4[j] + E5 * k5[j] + E6 * k6[j] + E7 * k7[j]);
            let sc = p.atol + p.rtol * y[j].abs().max(self.y_new[j].abs());
            (e / sc) * (e / sc)
        });
        let sum = scaled.iter().fold(0.0, |sum, v| sum + v);
        let err = (sum / N as f64).sqrt();
        if err <= 1.0 {
            // PI controller, β = 0.04 (Hairer's DOPRI5 defaults)
            let fac = 0.9 * err.max(1e-10).powf(-0.2 + 0.04 * 0.75) * self.err_prev.powf(0.04);
            // no growth straight after a rejection (Hairer's DOPRI5): it would only repeat it
            let grow = fac.clamp(0.2, if self.rejected_last { 1.0 } else { 10.0 });
            self.err_prev = err.max(1e-4);
            self.rejected_last = false;
            self.h = (h * grow).min(p.max_step_s);
            self.regime = Some(regime);
            self.stats.steps += 1;
            Ok(Attempt::Accepted)
        } else {
            Ok(self.reject(h * (0.9 * err.powf(-0.2)).max(0.2)))
        }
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
            let (h, t_new) = if remaining <= proposed * (1.0 + 1e-8) {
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
                let [_, k3, k4, k5, k6, k7] = &self.k;
                for j in 0..N {
                    let dy = self.y_new[j] - y[j];
                    let bspl = h * k1[j] - dy;
                    self.dense[0][j] = y[j];
                    self.dense[1][j] = dy;
                    self.dense[2][j] = bspl;
                    self.dense[3][j] = dy - h * k7[j] - bspl;
                    self.dense[4][j] = h
                        * (D1 * k1[j]
                            + D3 * k3[j]
                            + D4 * k4[j]
                            + D5 * k5[j]
                            + D6 * k6[j]
                            + D7 * k7[j]);
                }
                self.dense_t = t;
                self.dense_h = h;
                *y = self.y_new;
                *k1 = *k7;
                return Ok(t_new);
            }
        }
    }

    /// The state at `t` inside the last step taken by `step` (fourth order).
    #[inline(always)]
    pub fn interpolate(&self, t: f64, out: &mut [f64; N]) {
        let th = (t - self.dense_t) / self.dense_h;
        let th1 = 1.0 - th;
        let d = &self.dense;
        for j in 0..N {
            out[j] = d[0][j] + th * (d[1][j] + th1 * (d[2][j] + th * (d[3][j] + th1 * d[4][j])));
        }
    }
}

impl<const N: usize> Integrator<N> for Dopri5<N> {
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
            let pieces = (remaining / proposed * (1.0 - 1e-8)).ceil().max(1.0);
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

#[cfg(test)]
mod tests {
    use super::super::{Integrator, OdeSystem, Rk4};
    use super::*;

    /// y'' = -ω² y + cos(t): time-dependent forcing (the case a popular crate gets wrong).
    struct Forced;
    impl OdeSystem<2> for Forced {
        type Error = ();
        fn rhs(&mut self, t: f64, y: &[f64; 2], dy: &mut [f64; 2]) -> Result<(), ()> {
            dy[0] = y[1];
            dy[1] = -4.0 * y[0] + t.cos();
            Ok(())
        }
    }
    // exact solution with y(0) = 0, y'(0) = 0: (cos t - cos 2t) / 3
    fn exact(t: f64) -> f64 {
        (t.cos() - (2.0 * t).cos()) / 3.0
    }

    fn run<I: Integrator<2>>(mut int: I, t_end: f64) -> f64 {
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

    #[test]
    fn rk4_converges_at_fourth_order() {
        let e1 = (run(Rk4::new(0.02), 10.0) - exact(10.0)).abs();
        let e2 = (run(Rk4::new(0.01), 10.0) - exact(10.0)).abs();
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "observed order {order}");
    }

    #[test]
    fn dopri5_meets_its_tolerance_on_a_forced_oscillator() {
        for rtol in [1e-5, 1e-8] {
            let p = Dopri5Parameters {
                rtol,
                atol: rtol * 1e-2,
                max_step_s: 0.5,
                min_step_s: 1e-12,
                event_step_s: f64::INFINITY,
            };
            let err = (run(Dopri5::new(p), 10.0) - exact(10.0)).abs();
            assert!(err < 100.0 * rtol, "rtol {rtol}: error {err}");
        }
        let p = |rtol: f64| Dopri5Parameters {
            rtol,
            atol: rtol * 1e-2,
            max_step_s: 0.5,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        };
        let coarse = (run(Dopri5::new(p(1e-5)), 10.0) - exact(10.0)).abs();
        let fine = (run(Dopri5::new(p(1e-9)), 10.0) - exact(10.0)).abs();
        assert!(
            fine < coarse / 100.0,
            "tightening the tolerance must reduce the error: {coarse} -> {fine}"
        );
    }

    /// Midpoint errors of the continuous extension with steps of h: the interpolant is of
    /// fourth order, so with the fifth-order steps the error falls ~2^5 per halving of h.
    fn midpoint_error(h: f64) -> f64 {
        let p = Dopri5Parameters {
            rtol: 1.0,
            atol: 1.0,
            max_step_s: h,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        };
        let mut int = Dopri5::new(p);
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

    #[test]
    fn continuous_extension_is_accurate_between_steps() {
        let (coarse, fine) = (midpoint_error(0.2), midpoint_error(0.1));
        let order = (coarse / fine).log2();
        assert!(coarse < 1e-4, "error {coarse}");
        assert!(order > 3.8, "observed order {order} ({coarse} -> {fine})");
    }

    #[test]
    fn free_steps_ignore_the_interpolation_and_meet_the_tolerance() {
        let p = Dopri5Parameters {
            rtol: 1e-8,
            atol: 1e-10,
            max_step_s: 1.0,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        };
        let mut int = Dopri5::new(p);
        let (mut y, mut dy, mut out) = ([0.0, 0.0], [0.0; 2], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let mut t = 0.0;
        while t < 10.0 {
            t = int.step(&mut Forced, t, 10.0, &mut y, &mut dy).unwrap();
            int.interpolate(t - 1e-3, &mut out);
            assert!((out[0] - exact(t - 1e-3)).abs() < 1e-6);
        }
        assert!((y[0] - exact(10.0)).abs() < 1e-6, "{}", y[0] - exact(10.0));
        // steps are set by the tolerance alone (~250 here); landing on a 10 ms output grid
        // would take 1000
        assert!(int.stats().steps < 500, "{:?}", int.stats());
    }
}
