//! The vehicle driven from outside, one communication step at a time (MODEL.md §11): a
//! `Simulator` owns the equations, the terrain and the integrator's state, and each `step`
//! advances it by h with plain numbers in and out, as a co-simulation master (an FMU importer,
//! a Python loop) drives it.
//!
//! Inputs of a step from t to t + h: the speed to reach at t + h, reached linearly from the
//! speed at t (so a_x is constant over the step and the distance is the exact integral of the
//! speed), and optionally the ground height under each wheel, held over the step; without it
//! each wheel rolls over the terrain profile at s(t) - Δ_k, as in a run. Each step lands
//! exactly on t + h; the adaptive integrators keep their step-size control from one
//! communication step to the next, and f(t, y) is evaluated anew at a step's start only when
//! its inputs change the equations (a new a_x, or held ground).

use crate::control::Controller;
use crate::eom::sizes::for_station_count;
use crate::error::SimulationError;
use crate::integrate::{
    Adaptive, AdaptiveMethod, DormandPrince, IntegrationError, Integrator, IntegratorChoice,
    OdeSystem, Pair, Rk4, Tsitouras,
};
use crate::simulate::{Driven, Formulation, Ground, Observer, WheelPath, Workspace};
use crate::speed::Stretch;
use crate::vehicle::Layout;
use trackride_terrain::{Profile, Track};

/// The inputs of one communication step.
#[derive(Clone, Copy, Debug)]
pub struct StepInputs<'a> {
    /// The forward speed at the end of the step, m/s (finite, ≥ 0), reached linearly.
    pub speed_m_s: f64,
    /// The ground height under each wheel, m, relative to the start level (left 1..n, then
    /// right 1..n; already enveloped), held over the step. None: the terrain profile.
    pub ground_m: Option<&'a [f64]>,
}

/// The vehicle's state and outputs at the current time, in SI units, as plain numbers: the
/// hull's motion about static equilibrium (bounce up, pitch nose-down, roll left up), the
/// driver's acceleration, and one value per station (left 1..n, then right 1..n).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepOutputs {
    pub t_s: f64,
    /// Distance the leading wheel has travelled, m.
    pub distance_m: f64,
    pub speed_m_s: f64,
    /// a_x over the last step, m/s².
    pub longitudinal_acc_m_s2: f64,
    pub bounce_m: f64,
    pub pitch_rad: f64,
    pub roll_rad: f64,
    pub bounce_rate_m_s: f64,
    pub pitch_rate_rad_s: f64,
    pub roll_rate_rad_s: f64,
    pub bounce_acc_m_s2: f64,
    pub pitch_acc_rad_s2: f64,
    pub roll_acc_rad_s2: f64,
    /// Driver's vertical acceleration, m/s² (MODEL.md §7).
    pub driver_acc_m_s2: f64,
    /// Driver's vertical displacement from static, m.
    pub driver_disp_m: f64,
    /// Total arm angle from the downward vertical, rad.
    pub arm_angle_rad: Vec<f64>,
    /// Ground contact force, N (0 when the wheel is off the ground).
    pub pad_force_n: Vec<f64>,
    /// Gas pressure above atmospheric, Pa (0 at a station without a hydro-gas unit).
    pub gas_gauge_pressure_pa: Vec<f64>,
    /// The spring unit's torque about the pivot, resisting bump, N m (gas or torsion bar).
    pub spring_torque_n_m: Vec<f64>,
    /// The ground under each wheel, m.
    pub ground_m: Vec<f64>,
}

impl StepOutputs {
    fn record(&mut self, s: &crate::Sample<'_>) {
        let dof = s.accelerations.len();
        self.t_s = s.t_s;
        self.distance_m = s.distance_m;
        self.speed_m_s = s.speed_m_s;
        self.longitudinal_acc_m_s2 = s.longitudinal_acc_m_s2;
        [self.bounce_m, self.pitch_rad, self.roll_rad] = [s.state[0], s.state[1], s.state[2]];
        [
            self.bounce_rate_m_s,
            self.pitch_rate_rad_s,
            self.roll_rate_rad_s,
        ] = [s.state[dof], s.state[dof + 1], s.state[dof + 2]];
        [
            self.bounce_acc_m_s2,
            self.pitch_acc_rad_s2,
            self.roll_acc_rad_s2,
        ] = [s.accelerations[0], s.accelerations[1], s.accelerations[2]];
        self.driver_acc_m_s2 = s.driver_acc_m_s2;
        self.driver_disp_m = s.driver_disp_m;
        let fill = |v: &mut Vec<f64>, x: &[f64]| {
            v.clear();
            v.extend_from_slice(x);
        };
        fill(&mut self.arm_angle_rad, s.stations.arm_angle_rad());
        fill(&mut self.pad_force_n, s.stations.contact_force_n());
        fill(
            &mut self.gas_gauge_pressure_pa,
            s.stations.gas_gauge_pressure_pa(),
        );
        fill(&mut self.spring_torque_n_m, s.stations.spring_torque_n_m());
        fill(&mut self.ground_m, s.road_m);
    }
}

/// A step that cannot be taken, or a simulator that cannot go on.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum StepError {
    #[error("the communication step must be a finite number of seconds above 0, got {h_s}")]
    Step { h_s: f64 },
    #[error("the speed input must be a finite number of m/s, 0 or more, got {speed_m_s}")]
    Speed { speed_m_s: f64 },
    #[error("the ground input holds {got} heights, one a wheel is {expected}")]
    GroundCount { got: usize, expected: usize },
    #[error("the ground input under wheel {station} is not a finite number ({value})")]
    Ground { station: String, value: f64 },
    #[error(
        "at t = {t_s:.4} s the leading wheel would pass the terrain's end ({length_m:.1} m): a longer run (the scenario's duration_s) builds a longer terrain, or supply the ground as an input"
    )]
    OffTerrain { t_s: f64, length_m: f64 },
    #[error("{0}")]
    Simulation(SimulationError),
    #[error("the simulator stopped at an earlier failure ({0}): build a new one")]
    Stopped(String),
}

/// What a simulator is built from: the equations (with their controller), each wheel's path,
/// the terrain (None: flat ground at the static contact level unless the ground is an input),
/// the integrator and the speed at t = 0.
pub struct SimulatorParts {
    pub model: Box<dyn Formulation + Send>,
    pub controller: Option<Box<dyn Controller + Send>>,
    pub path: WheelPath,
    pub terrain: Option<Profile>,
    pub integrator: IntegratorChoice,
    pub initial_speed_m_s: f64,
}

/// The vehicle at rest in static equilibrium at t = 0, stepped from outside.
pub struct Simulator {
    engine: Box<dyn Engine>,
    outputs: StepOutputs,
    layout: Layout,
    stopped: Option<String>,
}

impl std::fmt::Debug for Simulator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Simulator")
            .field("t_s", &self.outputs.t_s)
            .field("stations", &self.layout.count())
            .finish()
    }
}

impl Simulator {
    /// At rest at t = 0 at `parts.initial_speed_m_s` (finite, ≥ 0).
    pub fn new(parts: SimulatorParts) -> Result<Simulator, StepError> {
        check_speed(parts.initial_speed_m_s)?;
        let layout = parts.model.layout();
        let n = layout.count();
        let states = parts.controller.as_ref().map_or(0, |c| c.states());
        assert!(
            states == 0 || states == n,
            "a controller has no states or one a station"
        );
        let engine: Box<dyn Engine> = for_station_count!(n, |N, L, D, S, C| {
            if states == 0 {
                Box::new(Stepper::<N, D, S, S>::new(parts)) as Box<dyn Engine>
            } else {
                Box::new(Stepper::<N, D, S, C>::new(parts))
            }
        });
        let mut sim = Simulator {
            engine,
            outputs: StepOutputs::default(),
            layout,
            stopped: None,
        };
        sim.engine
            .start(&mut sim.outputs)
            .map_err(StepError::Simulation)?;
        Ok(sim)
    }

    /// The vehicle's stations (the order of the per-station inputs and outputs).
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Advance by `h_s` with `inputs`; the outputs at the new time. A failed step stops the
    /// simulator (its state is not that of any time any more).
    pub fn step(&mut self, h_s: f64, inputs: &StepInputs<'_>) -> Result<&StepOutputs, StepError> {
        if let Some(why) = &self.stopped {
            return Err(StepError::Stopped(why.clone()));
        }
        if !(h_s.is_finite() && h_s > 0.0) {
            return Err(StepError::Step { h_s });
        }
        check_speed(inputs.speed_m_s)?;
        if let Some(g) = inputs.ground_m {
            if g.len() != self.layout.count() {
                return Err(StepError::GroundCount {
                    got: g.len(),
                    expected: self.layout.count(),
                });
            }
            if let Some((k, &value)) = g.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(StepError::Ground {
                    station: self.layout.id(k).to_string(),
                    value,
                });
            }
        }
        match self.engine.step(h_s, inputs, &mut self.outputs) {
            Ok(()) => Ok(&self.outputs),
            // nothing was integrated: the simulator can go on with other inputs
            Err(e @ StepError::OffTerrain { .. }) => Err(e),
            Err(e) => {
                self.stopped = Some(e.to_string());
                Err(e)
            }
        }
    }

    /// The outputs at the current time.
    pub fn outputs(&self) -> &StepOutputs {
        &self.outputs
    }

    /// Hand the current sample to `observer` (the recorders and writers of a run).
    pub fn observe(&self, observer: &mut dyn Observer) {
        self.engine.observe(observer);
    }
}

fn check_speed(speed_m_s: f64) -> Result<(), StepError> {
    if speed_m_s.is_finite() && speed_m_s >= 0.0 {
        Ok(())
    } else {
        Err(StepError::Speed { speed_m_s })
    }
}

/// One build of the stepper, for one station count.
trait Engine: Send {
    /// f at t = 0 and the outputs there.
    fn start(&mut self, out: &mut StepOutputs) -> Result<(), SimulationError>;
    /// One communication step with checked inputs.
    fn step(
        &mut self,
        h: f64,
        inputs: &StepInputs<'_>,
        out: &mut StepOutputs,
    ) -> Result<(), StepError>;
    fn observe(&self, observer: &mut dyn Observer);
}

/// The integrator of a stepper.
enum Stepping<const T: usize> {
    Rk4(Rk4),
    Dopri5(Box<Adaptive<DormandPrince, T>>),
    Tsit5(Box<Adaptive<Tsitouras, T>>),
}

struct Stepper<const N: usize, const D: usize, const S: usize, const T: usize> {
    model: Box<dyn Formulation + Send>,
    controller: Option<Box<dyn Controller + Send>>,
    terrain: Option<Profile>,
    track: [Track; N],
    delay_m: [f64; N],
    work: Workspace<N, D>,
    integrator: Stepping<T>,
    y: [f64; T],
    /// f(t, y) under `motion` and the ground of the last step.
    dy: [f64; T],
    t: f64,
    /// The forward motion of the last step (from t = 0: at rest at the initial speed).
    motion: Stretch,
    /// The speed at `t`, m/s: the last step's input, exactly.
    speed_m_s: f64,
    /// The last step's ground was held from the inputs.
    held: bool,
    /// Index of a sampling controller's next update.
    update: u64,
}

impl<const N: usize, const D: usize, const S: usize, const T: usize> Stepper<N, D, S, T> {
    fn new(parts: SimulatorParts) -> Self {
        let integrator = match parts.integrator {
            IntegratorChoice::Rk4 { step_s } => Stepping::Rk4(Rk4::new(step_s)),
            IntegratorChoice::Adaptive { method, parameters } => match method {
                AdaptiveMethod::Dopri5 => Stepping::Dopri5(Box::new(Adaptive::new(parameters))),
                AdaptiveMethod::Tsit5 => Stepping::Tsit5(Box::new(Adaptive::new(parameters))),
            },
        };
        let mut y = [0.0; T];
        if let Some(c) = &parts.controller {
            c.initial_states(&mut y[S..]);
        }
        Stepper {
            model: parts.model,
            controller: parts.controller,
            terrain: parts.terrain,
            track: std::array::from_fn(|k| parts.path.track[k]),
            delay_m: std::array::from_fn(|k| parts.path.delay_m[k]),
            work: Workspace::new(),
            integrator,
            y,
            dy: [0.0; T],
            t: 0.0,
            motion: Stretch::constant(parts.initial_speed_m_s),
            speed_m_s: parts.initial_speed_m_s,
            held: false,
            update: 1,
        }
    }
}

/// Every adaptive step from `t` to exactly `t_end`.
fn adaptive_to<P: Pair, Y: OdeSystem<T>, const T: usize>(
    int: &mut Adaptive<P, T>,
    sys: &mut Y,
    mut t: f64,
    t_end: f64,
    y: &mut [f64; T],
    dy: &mut [f64; T],
) -> Result<(), IntegrationError<Y::Error>> {
    while t < t_end {
        t = int.step(sys, t, t_end, y, dy)?;
    }
    Ok(())
}

/// Integrate `sys` from `t` to exactly `t_end` (nothing when they are equal).
fn integrate_to<Y: OdeSystem<T>, const T: usize>(
    integrator: &mut Stepping<T>,
    sys: &mut Y,
    t: f64,
    t_end: f64,
    y: &mut [f64; T],
    dy: &mut [f64; T],
) -> Result<(), IntegrationError<Y::Error>> {
    if t_end <= t {
        return Ok(());
    }
    match integrator {
        Stepping::Rk4(int) => int.advance(sys, t, t_end, y, dy),
        Stepping::Dopri5(int) => adaptive_to(int, sys, t, t_end, y, dy),
        Stepping::Tsit5(int) => adaptive_to(int, sys, t, t_end, y, dy),
    }
}

/// The system of a stepper's fields, `ground` chosen by the caller.
macro_rules! driven {
    ($self:ident, $ground:expr) => {
        Driven::<N, D, S, T>::new(
            &*$self.model,
            $self.controller.as_deref().map(|c| c as &dyn Controller),
            $ground,
            $self.motion,
            &mut $self.work,
        )
    };
}

impl<const N: usize, const D: usize, const S: usize, const T: usize> Engine
    for Stepper<N, D, S, T>
{
    fn start(&mut self, out: &mut StepOutputs) -> Result<(), SimulationError> {
        let ground = match &self.terrain {
            Some(profile) => Ground::Profile {
                profile,
                track: self.track,
                delay_m: self.delay_m,
            },
            None => Ground::Held,
        };
        let mut sys = driven!(self, ground);
        sys.update(0.0, &self.y, &mut self.dy)?;
        out.record(&sys.sample(0.0, &self.y));
        Ok(())
    }

    fn step(
        &mut self,
        h: f64,
        inputs: &StepInputs<'_>,
        out: &mut StepOutputs,
    ) -> Result<(), StepError> {
        let (t, t_end) = (self.t, self.t + h);
        let motion = Stretch {
            start_s: t,
            distance_m: self.motion.distance_at(t),
            speed_m_s: self.speed_m_s,
            acc_m_s2: (inputs.speed_m_s - self.speed_m_s) / h,
        };
        let held = inputs.ground_m.is_some();
        let ground = match (inputs.ground_m, &self.terrain) {
            (Some(g), _) => {
                self.work.heights.copy_from_slice(g);
                Ground::Held
            }
            (None, Some(profile)) => {
                let end_m = motion.distance_at(t_end);
                if end_m > profile.length_m() {
                    return Err(StepError::OffTerrain {
                        t_s: t_end,
                        length_m: profile.length_m(),
                    });
                }
                Ground::Profile {
                    profile,
                    track: self.track,
                    delay_m: self.delay_m,
                }
            }
            (None, None) => {
                self.work.heights = [0.0; N];
                Ground::Held
            }
        };
        // f(t, y) from the last step holds unless the equations changed at t
        let unchanged = !held && !self.held && motion.acc_m_s2 == self.motion.acc_m_s2;
        self.motion = motion;
        self.held = held;
        let mut sys = driven!(self, ground);
        let (y, dy, update) = (&mut self.y, &mut self.dy, &mut self.update);
        let integrator = &mut self.integrator;
        let result = (|| {
            if !unchanged {
                sys.rhs(t, y, dy).map_err(IntegrationError::System)?;
            }
            // a sampling controller's updates end integration stretches; one at the end of
            // the step waits for the next step, so that the outputs at t_end see the demands
            // held until then, as a run's samples do
            // (an update within rounding of a communication point, 1e-9 of the step, is at
            // that point: communication points are sums of steps, updates are i / rate)
            let snap = 1e-9 * h;
            let mut t0 = t;
            loop {
                let t_update = sys.update_time_s(*update);
                if t_update >= t_end - snap {
                    break;
                }
                if t_update > t0 + snap {
                    integrate_to(integrator, &mut sys, t0, t_update, y, dy)?;
                    t0 = t_update;
                }
                sys.update_controller(t_update, y);
                sys.rhs(t_update, y, dy).map_err(IntegrationError::System)?;
                *update += 1;
            }
            integrate_to(integrator, &mut sys, t0, t_end, y, dy)
        })();
        result.map_err(|e| StepError::Simulation(sys.error(e)))?;
        out.record(&sys.sample(t_end, y));
        out.speed_m_s = inputs.speed_m_s;
        self.t = t_end;
        self.speed_m_s = inputs.speed_m_s;
        Ok(())
    }

    fn observe(&self, observer: &mut dyn Observer) {
        let sample = self
            .work
            .sample(&*self.model, &self.motion, self.t, &self.y[..S]);
        observer.observe(&sample);
    }
}
