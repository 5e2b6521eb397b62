//! Classic fourth-order Runge–Kutta with a fixed step.

use super::{IntegrationError, Integrator, IntegratorStats, OdeSystem, first_non_finite};

/// Fixed-step RK4. Each output interval is split into the fewest equal steps no longer than
/// `max_step_s`, so steps land on the output times.
#[derive(Clone, Debug)]
pub struct Rk4 {
    pub max_step_s: f64,
    stats: IntegratorStats,
}

impl Rk4 {
    pub fn new(max_step_s: f64) -> Self {
        Rk4 {
            max_step_s,
            stats: IntegratorStats::default(),
        }
    }
}

impl<const N: usize> Integrator<N> for Rk4 {
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        t_end: f64,
        y: &mut [f64; N],
        dy: &mut [f64; N],
    ) -> Result<(), IntegrationError<S::Error>> {
        let span = t_end - t;
        // the slack absorbs the rounding of output times far into a run (t1 - t0 can exceed
        // the nominal interval by an ulp of t), which would otherwise split whole steps
        let n = (span / self.max_step_s * (1.0 - 1e-8)).ceil().max(1.0) as u64;
        let h = span / n as f64;
        let (mut k2, mut k3, mut k4, mut tmp) = ([0.0; N], [0.0; N], [0.0; N], [0.0; N]);
        for i in 0..n {
            let ti = t + h * i as f64;
            let t_next = if i + 1 == n {
                t_end
            } else {
                t + h * (i + 1) as f64
            };
            for j in 0..N {
                tmp[j] = y[j] + 0.5 * h * dy[j];
            }
            sys.rhs(ti + 0.5 * h, &tmp, &mut k2)
                .map_err(IntegrationError::System)?;
            for j in 0..N {
                tmp[j] = y[j] + 0.5 * h * k2[j];
            }
            sys.rhs(ti + 0.5 * h, &tmp, &mut k3)
                .map_err(IntegrationError::System)?;
            for j in 0..N {
                tmp[j] = y[j] + h * k3[j];
            }
            sys.rhs(t_next, &tmp, &mut k4)
                .map_err(IntegrationError::System)?;
            for j in 0..N {
                y[j] += h / 6.0 * (dy[j] + 2.0 * (k2[j] + k3[j]) + k4[j]);
            }
            if let Some(index) = first_non_finite(y) {
                return Err(IntegrationError::NonFinite { t: t_next, index });
            }
            sys.rhs(t_next, y, dy).map_err(IntegrationError::System)?;
            self.stats.steps += 1;
            self.stats.rhs_evaluations += 4;
        }
        Ok(())
    }

    fn stats(&self) -> IntegratorStats {
        self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::super::{AdaptiveParameters, Dopri5};
    use super::*;

    struct Decay;
    impl OdeSystem<1> for Decay {
        type Error = ();
        fn rhs(&mut self, _t: f64, y: &[f64; 1], dy: &mut [f64; 1]) -> Result<(), ()> {
            dy[0] = -0.01 * y[0];
            Ok(())
        }
    }

    /// Far into a run t1 - t0 exceeds the nominal interval by an ulp of t: a step equal to the
    /// interval must still take exactly one step per interval (not split it in two).
    fn steps_over<I: Integrator<1>>(mut int: I, intervals: u64) -> u64 {
        let (mut y, mut dy) = ([1.0], [-0.01]);
        for i in 0..intervals {
            int.advance(
                &mut Decay,
                i as f64 / 500.0,
                (i + 1) as f64 / 500.0,
                &mut y,
                &mut dy,
            )
            .unwrap();
        }
        assert!((y[0] - (-0.01 * intervals as f64 / 500.0).exp()).abs() < 1e-9);
        int.stats().steps
    }

    #[test]
    fn one_step_per_output_interval_when_the_step_equals_it() {
        assert_eq!(steps_over(Rk4::new(0.002), 100_000), 100_000);
        let p = AdaptiveParameters {
            rtol: 1e-6,
            atol: 1e-9,
            max_step_s: 0.002,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        };
        // the first interval holds the 1 ms starting step and its complement
        assert_eq!(steps_over(Dopri5::new(p), 1_000_000), 1_000_001);
    }
}
