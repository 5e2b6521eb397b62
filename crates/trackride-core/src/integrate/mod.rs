//! Time integrators for `ẏ = f(t, y)` on fixed-size stack arrays: classic fixed-step RK4
//! and one adaptive 5(4) engine with two pairs, Dormand–Prince's (`Dopri5`, the scenario
//! default) and Tsitouras' (`Tsit5`). Through `Integrator::advance` all land exactly on
//! requested times and hand back f(t, y) there; the adaptive ones can also step freely and be
//! read between steps by their continuous extension (`Adaptive::step`, `Adaptive::interpolate`).

mod adaptive;
mod dormand_prince;
mod rk4;
mod tsitouras;

pub use adaptive::{Adaptive, AdaptiveParameters, Pair};
pub use dormand_prince::{Dopri5, DormandPrince};
pub use rk4::Rk4;
pub use tsitouras::{Tsit5, Tsitouras};

/// Which pair the adaptive engine uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AdaptiveMethod {
    /// Dormand–Prince 5(4).
    Dopri5,
    /// Tsitouras 5(4).
    Tsit5,
}

impl AdaptiveMethod {
    /// The method's name in scenario files and reports ("dopri5", "tsit5").
    pub fn name(self) -> &'static str {
        match self {
            AdaptiveMethod::Dopri5 => DormandPrince::NAME,
            AdaptiveMethod::Tsit5 => Tsitouras::NAME,
        }
    }
}

/// The integrator of a run, with validated settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum IntegratorChoice {
    Rk4 {
        step_s: f64,
    },
    /// One of the adaptive 5(4) pairs: both take the same settings.
    Adaptive {
        method: AdaptiveMethod,
        parameters: AdaptiveParameters,
    },
}

impl IntegratorChoice {
    /// Dormand–Prince with these settings (the reference runs and the fixed-setting studies).
    pub fn dopri5(parameters: AdaptiveParameters) -> Self {
        IntegratorChoice::Adaptive {
            method: AdaptiveMethod::Dopri5,
            parameters,
        }
    }

    /// The integrator a run takes unless told otherwise (the scenario files' default):
    /// Dormand–Prince at rtol 1e-3, atol 1e-4 (state units), steps of at most 10 ms. MATLAB's
    /// `ode45` also defaults to rtol 1e-3; against a converged reference (Dopri5 at 1e-9,
    /// docs/PERFORMANCE.md) it is within 0.11 % on every Table-2 RMS value of the calibrated
    /// case A over 100 s.
    pub fn run_default() -> Self {
        IntegratorChoice::dopri5(AdaptiveParameters {
            rtol: 1e-3,
            atol: 1e-4,
            max_step_s: 0.01,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        })
    }

    /// The method's name in scenario files and reports ("rk4", "dopri5", "tsit5").
    pub fn name(&self) -> &'static str {
        match self {
            IntegratorChoice::Rk4 { .. } => "rk4",
            IntegratorChoice::Adaptive { method, .. } => method.name(),
        }
    }
}

/// A first-order system. `rhs` writes f(t, y) into `dy`.
pub trait OdeSystem<const N: usize> {
    type Error;
    fn rhs(&mut self, t: f64, y: &[f64; N], dy: &mut [f64; N]) -> Result<(), Self::Error>;
    /// The non-smooth regime found by the last `rhs` call (e.g. which contacts are made), as
    /// bits: `f` is smooth while it stays the same. Systems without switches keep the default.
    fn regime(&self) -> u128 {
        0
    }
}

/// Counters for the performance report.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct IntegratorStats {
    pub steps: u64,
    pub rejected: u64,
    /// All right-hand-side evaluations, including `output_evaluations`.
    pub rhs_evaluations: u64,
    /// Evaluations at output times between steps (interpolated states), part of the total.
    pub output_evaluations: u64,
}

/// Why an integrator stopped.
#[derive(Clone, Debug, PartialEq)]
pub enum IntegrationError<E> {
    /// The system's own error (e.g. a gas volume exhausted).
    System(E),
    /// The adaptive step fell below the minimum.
    StepUnderflow { t: f64, h: f64 },
    /// The state became NaN or infinite at index `index`.
    NonFinite { t: f64, index: usize },
}

/// One integrator, advanced from output time to output time.
pub trait Integrator<const N: usize> {
    /// Advance `y` (with `dy` = f(t, y) on entry, the system's last evaluation) from `t` to
    /// exactly `t_end`; on return `dy` = f(t_end, y) and the system's last evaluation was at
    /// (t_end, y).
    fn advance<S: OdeSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        t_end: f64,
        y: &mut [f64; N],
        dy: &mut [f64; N],
    ) -> Result<(), IntegrationError<S::Error>>;
    fn stats(&self) -> IntegratorStats;
}

pub(crate) fn first_non_finite<const N: usize>(y: &[f64; N]) -> Option<usize> {
    y.iter().position(|v| !v.is_finite())
}
