//! The simulation loop: a formulation of the equations of motion driven over a terrain
//! profile at a constant speed or along a speed profile (MODEL.md §11), each output sample
//! handed to an `Observer`. RK4 steps land on the output times; the adaptive pairs (Tsit5,
//! Dopri5) step freely and their outputs are read from their continuous extension; both stop
//! where the forward acceleration changes (a stretch of the speed profile ends). The loop runs
//! on fixed-size arrays, one build per station count (`eom::sizes`).

use crate::control::{Actuation, Controller};
use crate::eom::sizes::for_station_count;
use crate::eom::{Excitation, GasExhausted, Model, StationRecords};
use crate::error::SimulationError;
use crate::integrate::{
    Adaptive, AdaptiveMethod, Dopri5, IntegrationError, Integrator, IntegratorChoice,
    IntegratorStats, OdeSystem, Pair, Rk4, Tsit5,
};
use crate::speed::{SpeedProfile, Stretch};
use crate::statics::StaticSolution;
use crate::vehicle::{Layout, Vehicle};
use trackride_terrain::{Profile, Track};

/// Numerical settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunParameters {
    /// The constant forward speed, m/s (`run_along` takes a speed profile instead).
    pub speed_m_s: f64,
    pub duration_s: f64,
    pub output_rate_hz: f64,
    pub integrator: IntegratorChoice,
}

/// Where each station meets the terrain: which track and how far behind the leading wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelPath {
    pub track: Vec<Track>,
    /// Δ_k: static wheel-centre distance behind the leading wheel, m (MODEL.md §6).
    pub delay_m: Vec<f64>,
}

impl WheelPath {
    pub fn new(v: &Vehicle, st: &StaticSolution) -> WheelPath {
        let x: Vec<f64> = v
            .stations
            .iter()
            .zip(&st.stations)
            .map(|(s, ss)| s.pivot_from_rear_m - s.arm_length_m * ss.arm_angle_rad.sin())
            .collect();
        let lead = x.iter().copied().fold(f64::MIN, f64::max);
        WheelPath {
            track: v
                .stations
                .iter()
                .map(|s| match s.id.side {
                    crate::vehicle::Side::Left => Track::Left,
                    crate::vehicle::Side::Right => Track::Right,
                })
                .collect(),
            delay_m: x.iter().map(|x| lead - x).collect(),
        }
    }
    /// Longest delay (leading to trailing wheel), m.
    pub fn wheelbase_m(&self) -> f64 {
        self.delay_m.iter().copied().fold(0.0, f64::max)
    }
}

/// One output sample. Angles in rad, accelerations in m/s² and rad/s².
#[derive(Debug)]
pub struct Sample<'a> {
    pub t_s: f64,
    /// Distance travelled by the leading wheel, m.
    pub distance_m: f64,
    /// Forward speed, m/s.
    pub speed_m_s: f64,
    /// Forward acceleration a_x, m/s² (MODEL.md §11).
    pub longitudinal_acc_m_s2: f64,
    /// [q, q̇] about the static equilibrium (2 (3 + 2n) values).
    pub state: &'a [f64],
    /// q̈ (3 + 2n values).
    pub accelerations: &'a [f64],
    /// Driver's vertical acceleration, m/s².
    pub driver_acc_m_s2: f64,
    /// Driver's vertical displacement from static, m.
    pub driver_disp_m: f64,
    /// Each station's results.
    pub stations: &'a StationRecords,
    /// Terrain height under each wheel, m.
    pub road_m: &'a [f64],
}

/// Receives every output sample (recorders, CSV writers, statistics).
pub trait Observer {
    fn observe(&mut self, sample: &Sample<'_>);
}

impl<A: Observer, B: Observer> Observer for (A, B) {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.observe(s);
        self.1.observe(s);
    }
}

/// An optional observer (e.g. charts only when asked for).
impl<O: Observer> Observer for Option<O> {
    fn observe(&mut self, s: &Sample<'_>) {
        if let Some(o) = self {
            o.observe(s);
        }
    }
}

impl<O: Observer + ?Sized> Observer for &mut O {
    fn observe(&mut self, s: &Sample<'_>) {
        (**self).observe(s)
    }
}

/// An observer that ignores samples.
pub struct Ignore;

impl Observer for Ignore {
    fn observe(&mut self, _: &Sample<'_>) {}
}

/// What a finished run reports about itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunStats {
    pub integrator: IntegratorStats,
    pub samples: u64,
}

/// Equations of motion `q̈ = q̈(y, excitation)` on the state y = [q − q_static, q̇] of
/// MODEL.md §1 (bounce, pitch, roll, 2n arm rotations), with the driver's outputs. The
/// paper's `Model` is one; the multibody reference (trackride-multibody) another: both run
/// through the same loop, integrators and observers.
pub trait Formulation: Sync {
    /// Short name for reports ("paper", "multibody").
    fn name(&self) -> &'static str;
    /// The vehicle's stations.
    fn layout(&self) -> Layout;
    /// Generalised accelerations for state `y` and the excitation (the terrain height under
    /// each wheel, m, and the forward acceleration); one record per station into `out`.
    fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted>;
    /// Driver's vertical acceleration, m/s² (MODEL.md §7).
    fn driver_acceleration(&self, y: &[f64], qdd: &[f64]) -> f64;
    /// Driver's vertical displacement from static, m.
    fn driver_displacement(&self, y: &[f64]) -> f64;
}

impl Formulation for Model {
    fn name(&self) -> &'static str {
        "paper"
    }
    fn layout(&self) -> Layout {
        Model::layout(self)
    }
    #[inline(always)]
    fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        Model::accelerations(self, y, input, qdd, out)
    }
    fn driver_acceleration(&self, _y: &[f64], qdd: &[f64]) -> f64 {
        Model::driver_acceleration(self, qdd)
    }
    fn driver_displacement(&self, y: &[f64]) -> f64 {
        Model::driver_displacement(self, y)
    }
}

/// The paper's equations solved by the generic, dense baseline (`eom::naive`).
pub struct Naive<'a>(pub &'a Model);

impl Formulation for Naive<'_> {
    fn name(&self) -> &'static str {
        "paper (naive dense solve)"
    }
    fn layout(&self) -> Layout {
        self.0.layout()
    }
    fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        crate::eom::naive::accelerations(self.0, y, input, qdd, out)
    }
    fn driver_acceleration(&self, _y: &[f64], qdd: &[f64]) -> f64 {
        self.0.driver_acceleration(qdd)
    }
    fn driver_displacement(&self, y: &[f64]) -> f64 {
        self.0.driver_displacement(y)
    }
}

/// What the ODE system writes at each evaluation and the samples read: the terrain under each
/// wheel, q̈, the station records and the controller's commands.
pub(crate) struct Workspace<const N: usize, const D: usize> {
    pub(crate) actuation: Actuation,
    /// Terrain height under each wheel, m: from the profile at each evaluation, or set by the
    /// caller and held (`Ground::Held`).
    pub(crate) heights: [f64; N],
    pub(crate) qdd: [f64; D],
    pub(crate) stations: StationRecords,
    /// The controller's demands: held between its updates, or the last evaluation's.
    pub(crate) demand: [f64; N],
}

impl<const N: usize, const D: usize> Workspace<N, D> {
    pub(crate) fn new() -> Self {
        Workspace {
            actuation: Actuation::passive(N),
            heights: [0.0; N],
            qdd: [0.0; D],
            stations: StationRecords::new(N),
            demand: [0.0; N],
        }
    }
}

impl<const N: usize, const D: usize> Workspace<N, D> {
    /// The sample at `t` of the vehicle state `vehicle` ([q, q̇]) whose evaluation this holds.
    pub(crate) fn sample<'s>(
        &'s self,
        model: &dyn Formulation,
        motion: &Stretch,
        t: f64,
        vehicle: &'s [f64],
    ) -> Sample<'s> {
        Sample {
            t_s: t,
            distance_m: motion.distance_at(t),
            speed_m_s: motion.speed_at(t),
            longitudinal_acc_m_s2: motion.acc_m_s2,
            state: vehicle,
            accelerations: &self.qdd,
            driver_acc_m_s2: model.driver_acceleration(vehicle, &self.qdd),
            driver_disp_m: model.driver_displacement(vehicle),
            stations: &self.stations,
            road_m: &self.heights,
        }
    }
}

/// Where the ground under the wheels comes from.
#[derive(Clone, Copy)]
pub(crate) enum Ground<'a, const N: usize> {
    /// A terrain profile: station k on its track at s(t) - Δ_k.
    Profile {
        profile: &'a Profile,
        track: [Track; N],
        delay_m: [f64; N],
    },
    /// The heights in the workspace, held (flat ground at the static contact level when 0).
    Held,
}

impl<'a, const N: usize> Ground<'a, N> {
    pub(crate) fn profile(profile: &'a Profile, path: &WheelPath) -> Self {
        Ground::Profile {
            profile,
            track: std::array::from_fn(|k| path.track[k]),
            delay_m: std::array::from_fn(|k| path.delay_m[k]),
        }
    }
}

/// A formulation on its road, with its controller if it has one: the ODE system the
/// integrators see, with `N` stations, `D` degrees of freedom, `S` vehicle states and `T`
/// states in all (the controller's after the vehicle's).
pub(crate) struct Driven<'a, const N: usize, const D: usize, const S: usize, const T: usize> {
    pub(crate) model: &'a dyn Formulation,
    pub(crate) controller: Option<&'a dyn Controller>,
    pub(crate) ground: Ground<'a, N>,
    /// The forward motion in force (one stretch of the speed profile).
    pub(crate) motion: Stretch,
    pub(crate) work: &'a mut Workspace<N, D>,
    /// The controller's update rate, if it samples and holds.
    update_rate_hz: Option<f64>,
}

impl<'a, const N: usize, const D: usize, const S: usize, const T: usize> Driven<'a, N, D, S, T> {
    pub(crate) fn new(
        model: &'a dyn Formulation,
        controller: Option<&'a dyn Controller>,
        ground: Ground<'a, N>,
        motion: Stretch,
        work: &'a mut Workspace<N, D>,
    ) -> Self {
        assert_eq!(
            T - S,
            controller.map_or(0, |c| c.states()),
            "the states of the controller"
        );
        Driven {
            model,
            controller,
            ground,
            motion,
            work,
            update_rate_hz: controller.and_then(|c| c.update_rate_hz()),
        }
    }

    /// A sampling controller's update at `t`: it reads the state and sets the demands held
    /// until the next one.
    pub(crate) fn update_controller(&mut self, t: f64, y: &[f64; T]) {
        if let (Some(c), Some(_)) = (self.controller, self.update_rate_hz) {
            c.demand(t, &y[..S], &mut self.work.demand);
        }
    }

    /// A sampling controller's update at `t`, and f(t, y) under its new demands in `dy`.
    pub(crate) fn update(
        &mut self,
        t: f64,
        y: &[f64; T],
        dy: &mut [f64; T],
    ) -> Result<(), SimulationError> {
        self.update_controller(t, y);
        self.rhs(t, y, dy)
            .map_err(|e| self.error(IntegrationError::System(e)))
    }

    /// Time of the controller's update `i`, s (computed as the output times are, so that an
    /// update and an output sample at the same instant have the same time).
    pub(crate) fn update_time_s(&self, i: u64) -> f64 {
        match self.update_rate_hz {
            Some(rate) => output_time_s(i, rate),
            None => f64::INFINITY,
        }
    }

    /// The output sample at `t` of state `y`, evaluated in `w` (the held ground and the
    /// sampling controller's held demands taken from the system's own workspace), which the
    /// sample borrows; the system's workspace keeps its last stage.
    #[inline(always)]
    pub(crate) fn sample_in<'s>(
        &self,
        w: &'s mut Workspace<N, D>,
        t: f64,
        y: &'s [f64; T],
        dy: &mut [f64; T],
    ) -> Result<Sample<'s>, SimulationError> {
        if matches!(self.ground, Ground::Held) {
            w.heights = self.work.heights;
        }
        if self.update_rate_hz.is_some() {
            w.demand = self.work.demand;
        }
        let (model, controller) = (self.model, self.controller);
        evaluate::<N, D, S, T>(
            model,
            controller,
            &self.ground,
            &self.motion,
            self.update_rate_hz,
            w,
            t,
            y,
            dy,
        )
        .map_err(|e| self.error(IntegrationError::System(e)))?;
        Ok(w.sample(self.model, &self.motion, t, &y[..S]))
    }

    pub(crate) fn sample<'s>(&'s self, t: f64, y: &'s [f64; T]) -> Sample<'s> {
        self.work.sample(self.model, &self.motion, t, &y[..S])
    }

    pub(crate) fn error(&self, e: IntegrationError<Exhausted>) -> SimulationError {
        let layout = self.model.layout();
        match e {
            IntegrationError::System(Exhausted { t, what }) => SimulationError::GasExhausted {
                t_s: t,
                station: layout.id(what.station).to_string(),
                arm_angle_deg: what.arm_angle_rad.to_degrees(),
            },
            IntegrationError::StepUnderflow { t, h } => {
                SimulationError::StepUnderflow { t_s: t, h_s: h }
            }
            IntegrationError::NonFinite { t, index } => SimulationError::NonFinite {
                t_s: t,
                where_: state_name(layout, index),
            },
        }
    }
}

/// The gas of a station was exhausted at time `t`.
pub(crate) struct Exhausted {
    t: f64,
    what: GasExhausted,
}

impl<const N: usize, const D: usize, const S: usize, const T: usize> OdeSystem<T>
    for Driven<'_, N, D, S, T>
{
    type Error = Exhausted;
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &[f64; T], dy: &mut [f64; T]) -> Result<(), Exhausted> {
        let Driven {
            model,
            controller,
            ground,
            motion,
            work,
            update_rate_hz,
        } = self;
        evaluate::<N, D, S, T>(
            *model,
            *controller,
            ground,
            motion,
            *update_rate_hz,
            work,
            t,
            y,
            dy,
        )
    }
    /// Three bits per station (lifted off, on the rebound stop, on the bump stop) and the
    /// controller's switches above them.
    fn regime(&self) -> u128 {
        self.work.stations.regime() | (self.work.actuation.switches as u128) << 72
    }
}

/// f(t, y) on `ground` under `motion` and `controller`, its outputs (terrain, q̈, station
/// records, commands) written into `w`: the system's own workspace for the integrator's
/// stages, another for the output samples inside a step.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn evaluate<const N: usize, const D: usize, const S: usize, const T: usize>(
    model: &dyn Formulation,
    controller: Option<&dyn Controller>,
    ground: &Ground<'_, N>,
    motion: &Stretch,
    update_rate_hz: Option<f64>,
    w: &mut Workspace<N, D>,
    t: f64,
    y: &[f64; T],
    dy: &mut [f64; T],
) -> Result<(), Exhausted> {
    if let Ground::Profile {
        profile,
        track,
        delay_m,
    } = ground
    {
        let s = motion.distance_at(t);
        let at_m: [f64; N] = std::array::from_fn(|k| s - delay_m[k]);
        profile.heights(track, &at_m, &mut w.heights);
    }
    let (vehicle, own) = y.split_at(S);
    let mut input = Excitation::road(&w.heights);
    input.longitudinal_acc_m_s2 = motion.acc_m_s2;
    if let Some(c) = controller {
        w.actuation.switches = match update_rate_hz {
            Some(_) => 0,
            None => c.demand(t, vehicle, &mut w.demand),
        };
        c.apply(&w.demand, own, &mut w.actuation, &mut dy[S..]);
        input.actuation = Some(&w.actuation);
    }
    model
        .accelerations(vehicle, &input, &mut w.qdd, &mut w.stations)
        .map_err(|what| Exhausted { t, what })?;
    dy[..D].copy_from_slice(&y[D..S]);
    dy[D..S].copy_from_slice(&w.qdd);
    Ok(())
}

/// Name of state component `i` for error messages.
fn state_name(layout: Layout, i: usize) -> String {
    let dof = layout.dof();
    let j = i % dof;
    let what = match j {
        0 => "bounce".to_string(),
        1 => "pitch".to_string(),
        2 => "roll".to_string(),
        _ => format!("arm {}", layout.id(j - 3)),
    };
    if i >= dof {
        format!("{what} rate")
    } else {
        what
    }
}

/// Run the paper's model from rest at static equilibrium over `profile` (heights relative
/// to the start level, already enveloped), calling `observer` at t = 0 and every 1/rate after.
pub fn run(
    model: &Model,
    path: &WheelPath,
    profile: &Profile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    run_formulation(model, path, profile, p, observer)
}

/// `run` with the benchmark's naive baseline equations (`eom::naive`): same results to
/// rounding, several times slower. For `trackride bench` only.
#[doc(hidden)]
pub fn run_naive(
    model: &Model,
    path: &WheelPath,
    profile: &Profile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    run_formulation(&Naive(model), path, profile, p, observer)
}

/// `run` for any formulation, each station at its track and delay in `path`.
pub fn run_formulation(
    model: &dyn Formulation,
    path: &WheelPath,
    profile: &Profile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    run_controlled(model, None, path, profile, p, observer)
}

/// `run_formulation` with a controller in the loop (MODEL.md §10): its commands act at each
/// evaluation and its own states are integrated with the vehicle's. A controller has no
/// states, or one a station.
pub fn run_controlled(
    model: &dyn Formulation,
    controller: Option<&dyn Controller>,
    path: &WheelPath,
    profile: &Profile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let speed = SpeedProfile::constant(p.speed_m_s);
    run_along(model, controller, path, profile, &speed, p, observer)
}

/// `run_controlled` along a speed profile (MODEL.md §11) instead of `p.speed_m_s`: station k
/// sees the ground at s(t) - Δ_k and the hull the pitch load of a_x. Constant speed is the
/// same run, bit for bit.
pub fn run_along(
    model: &dyn Formulation,
    controller: Option<&dyn Controller>,
    path: &WheelPath,
    profile: &Profile,
    speed: &SpeedProfile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let needed_m = speed.distance_at(p.duration_s);
    if profile.length_m() < needed_m {
        return Err(SimulationError::TerrainTooShort {
            available_m: profile.length_m(),
            needed_m,
        });
    }
    let states = controller.map_or(0, |c| c.states());
    let n = model.layout().count();
    assert!(
        states == 0 || states == n,
        "a controller has no states or one a station"
    );
    let stretches = speed.stretches();
    for_station_count!(n, |N, L, D, S, C| {
        let mut work = Workspace::<N, D>::new();
        let ground = Ground::profile(profile, path);
        if states == 0 {
            let mut sys =
                Driven::<N, D, S, S>::new(model, controller, ground, stretches[0], &mut work);
            drive(&mut sys, [0.0; S], &stretches[1..], p, observer)
        } else {
            let mut sys =
                Driven::<N, D, S, C>::new(model, controller, ground, stretches[0], &mut work);
            let mut y = [0.0; C];
            controller
                .expect("states come from a controller")
                .initial_states(&mut y[S..]);
            drive(&mut sys, y, &stretches[1..], p, observer)
        }
    })
}

/// Samples a run of `duration_s` at `rate_hz` hands to its observer: t = 0 and every
/// 1/rate after, up to the duration rounded to the sample grid.
pub fn output_samples(duration_s: f64, rate_hz: f64) -> u64 {
    (duration_s * rate_hz).round() as u64 + 1
}

/// Time of output sample `i`, s (the last one is the end of the run).
pub fn output_time_s(i: u64, rate_hz: f64) -> f64 {
    i as f64 / rate_hz
}

/// Free motion on flat ground from the deviation state `y0` (2 (3 + 2n) values), sampled at
/// `rate_hz` (free decay, energy checks).
pub fn free_motion(
    model: &dyn Formulation,
    y0: &[f64],
    duration_s: f64,
    rate_hz: f64,
    integrator: IntegratorChoice,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let p = RunParameters {
        speed_m_s: 0.0,
        duration_s,
        output_rate_hz: rate_hz,
        integrator,
    };
    free_motion_controlled(model, None, y0, &p, observer)
}

/// [`free_motion`] under `controller` (its own states start where it says), with the
/// duration, sample rate and integrator of `p` (its speed is not used).
pub fn free_motion_controlled(
    model: &dyn Formulation,
    controller: Option<&dyn Controller>,
    y0: &[f64],
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let states = controller.map_or(0, |c| c.states());
    let n = model.layout().count();
    assert!(
        states == 0 || states == n,
        "a controller has no states or one a station"
    );
    for_station_count!(n, |N, L, D, S, C| {
        let mut work = Workspace::<N, D>::new();
        let y: [f64; S] = y0.try_into().expect("the state holds 2 (3 + 2n) values");
        let still = Stretch::constant(0.0);
        if states == 0 {
            let mut sys =
                Driven::<N, D, S, S>::new(model, controller, Ground::Held, still, &mut work);
            drive(&mut sys, y, &[], p, observer)
        } else {
            let mut sys =
                Driven::<N, D, S, C>::new(model, controller, Ground::Held, still, &mut work);
            let mut z = [0.0; C];
            z[..S].copy_from_slice(&y);
            controller
                .expect("states come from a controller")
                .initial_states(&mut z[S..]);
            drive(&mut sys, z, &[], p, observer)
        }
    })
}

/// The run from `y` with the system's motion in force at t = 0 and the later `stretches` of
/// the speed profile taking over at their start times.
fn drive<const N: usize, const D: usize, const S: usize, const T: usize>(
    sys: &mut Driven<'_, N, D, S, T>,
    mut y: [f64; T],
    stretches: &[Stretch],
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let (duration_s, rate_hz, integrator) = (p.duration_s, p.output_rate_hz, p.integrator);
    let mut dy = [0.0; T];
    sys.update(0.0, &y, &mut dy)?;
    observer.observe(&sys.sample(0.0, &y));
    let n_out = output_samples(duration_s, rate_hz) - 1;
    let integrator = match integrator {
        IntegratorChoice::Rk4 { step_s } => march(
            Rk4::new(step_s),
            sys,
            &mut y,
            &mut dy,
            stretches,
            n_out,
            rate_hz,
            observer,
        )?,
        IntegratorChoice::Adaptive {
            method,
            parameters: p,
        } => match method {
            AdaptiveMethod::Dopri5 => march_dense_best(
                Dopri5::new(p),
                sys,
                y,
                dy,
                stretches,
                n_out,
                rate_hz,
                observer,
            )?,
            AdaptiveMethod::Tsit5 => march_dense_best(
                Tsit5::new(p),
                sys,
                y,
                dy,
                stretches,
                n_out,
                rate_hz,
                observer,
            )?,
        },
    };
    Ok(RunStats {
        integrator,
        samples: n_out + 1,
    })
}

/// Steps onto each output time; where a stretch of the speed profile starts or a sampling
/// controller updates inside an output interval, onto that instant first.
#[allow(clippy::too_many_arguments)]
fn march<I: Integrator<T>, const N: usize, const D: usize, const S: usize, const T: usize>(
    mut int: I,
    sys: &mut Driven<N, D, S, T>,
    y: &mut [f64; T],
    dy: &mut [f64; T],
    mut stretches: &[Stretch],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    let mut update = 1;
    let mut extra_evaluations = 0;
    for i in 0..n_out {
        let (mut t0, t1) = (output_time_s(i, rate_hz), output_time_s(i + 1, rate_hz));
        let mut observed = false;
        loop {
            let t_stretch = stretches.first().map_or(f64::INFINITY, |s| s.start_s);
            let t_update = sys.update_time_s(update);
            let t_event = t_stretch.min(t_update);
            if t_event > t1 {
                break;
            }
            if t_event > t0 {
                int.advance(sys, t0, t_event, y, dy)
                    .map_err(|e| sys.error(e))?;
                t0 = t_event;
            }
            if let Some((next, rest)) = stretches.split_first()
                && next.start_s == t_event
            {
                // a stretch starting with an update takes over first
                sys.enter(next, t0, y, dy)?;
                stretches = rest;
                continue;
            }
            // an update at the sample's time comes after the sample, which sees the demands
            // held until then
            if t_update == t1 {
                observer.observe(&sys.sample(t1, y));
                observed = true;
            }
            sys.update(t_update, y, dy)?;
            extra_evaluations += 1;
            update += 1;
        }
        if t1 > t0 {
            int.advance(sys, t0, t1, y, dy).map_err(|e| sys.error(e))?;
        }
        if !observed {
            observer.observe(&sys.sample(t1, y));
        }
    }
    let mut stats = int.stats();
    stats.rhs_evaluations += extra_evaluations;
    Ok(stats)
}

impl<const N: usize, const D: usize, const S: usize, const T: usize> Driven<'_, N, D, S, T> {
    /// At `t`, the start of stretch `next` of the speed profile: its motion from here on, and
    /// f(t, y) under it in `dy` (the acceleration changes, so the last stage's value is stale).
    #[inline(never)]
    pub(crate) fn enter(
        &mut self,
        next: &Stretch,
        t: f64,
        y: &[f64; T],
        dy: &mut [f64; T],
    ) -> Result<(), SimulationError> {
        self.motion = *next;
        self.rhs(t, y, dy)
            .map_err(|e| self.error(IntegrationError::System(e)))
    }
}

/// `march_dense` in the AVX2 build where the CPU has it: the integrator's sums over the
/// states run 4 wide instead of 2. No FMA, so the results are bit-identical either way.
#[allow(clippy::too_many_arguments)]
fn march_dense_best<P: Pair, const N: usize, const D: usize, const S: usize, const T: usize>(
    int: Adaptive<P, T>,
    sys: &mut Driven<N, D, S, T>,
    y: [f64; T],
    dy: [f64; T],
    stretches: &[Stretch],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU reports AVX2.
        return unsafe { march_dense_avx2(int, sys, y, dy, stretches, n_out, rate_hz, observer) };
    }
    march_dense(int, sys, y, dy, stretches, n_out, rate_hz, observer)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn march_dense_avx2<
    P: Pair,
    const N: usize,
    const D: usize,
    const S: usize,
    const T: usize,
>(
    int: Adaptive<P, T>,
    sys: &mut Driven<N, D, S, T>,
    y: [f64; T],
    dy: [f64; T],
    stretches: &[Stretch],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    march_dense(int, sys, y, dy, stretches, n_out, rate_hz, observer)
}

/// Free adaptive steps, not bounded by the output grid but ending where a stretch of the speed
/// profile starts, a sampling controller updates or the grid of the step limit passes
/// (`Adaptive::grid_stop`); each output sample is the step's continuous extension at the
/// output time, with the model evaluated there in a workspace of the samples' own, so the
/// system keeps its last stage and a sample at a step end costs no evaluation. Every output
/// is the model's exact response to the interpolated state.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn march_dense<P: Pair, const N: usize, const D: usize, const S: usize, const T: usize>(
    mut int: Adaptive<P, T>,
    sys: &mut Driven<N, D, S, T>,
    mut y: [f64; T],
    mut dy: [f64; T],
    mut stretches: &[Stretch],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    let t_stop = output_time_s(n_out, rate_hz);
    let (mut y_out, mut dy_out) = ([0.0; T], [0.0; T]);
    let mut at_samples = Workspace::<N, D>::new();
    let mut sample_evaluations = 0;
    // a sampling controller's next update: steps end there
    let mut update = 1;
    let mut t_update = sys.update_time_s(update);
    let mut update_evaluations = 0;
    let mut t = 0.0;
    let mut next = 1;
    while next <= n_out {
        let stop = stretches
            .first()
            .map_or(t_stop, |s| s.start_s.min(t_stop))
            .min(t_update)
            .min(int.grid_stop(t));
        let t_new = int
            .step(sys, t, stop, &mut y, &mut dy)
            .map_err(|e| sys.error(e))?;
        while next <= n_out {
            let t_out = output_time_s(next, rate_hz);
            if t_out >= t_new {
                break;
            }
            int.interpolate(t_out, &mut y_out);
            let sample = sys.sample_in(&mut at_samples, t_out, &y_out, &mut dy_out)?;
            observer.observe(&sample);
            sample_evaluations += 1;
            next += 1;
        }
        if let Some((first, rest)) = stretches.split_first()
            && first.start_s == t_new
        {
            // the next stretch from here: its acceleration in the next step's first stage
            sys.enter(first, t_new, &y, &mut dy)?;
            sample_evaluations += 1;
            stretches = rest;
        }
        // the system holds its outputs at (t_new, y): the step's last stage or the entry
        if next <= n_out && output_time_s(next, rate_hz) == t_new {
            observer.observe(&sys.sample(t_new, &y));
            next += 1;
        }
        if t_new == t_update {
            // the new demands act from this instant (a sample here, taken above, sees those
            // held until now, as it would through any lag of the controlled element)
            sys.update(t_new, &y, &mut dy)?;
            update_evaluations += 1;
            update += 1;
            t_update = sys.update_time_s(update);
        }
        t = t_new;
    }
    let mut stats = int.stats();
    stats.rhs_evaluations += sample_evaluations + update_evaluations;
    stats.output_evaluations = sample_evaluations;
    Ok(stats)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::integrate::AdaptiveParameters;

    /// Every output of a run, as bits.
    #[derive(Default)]
    struct Bits(Vec<u64>);

    impl Observer for Bits {
        fn observe(&mut self, s: &Sample<'_>) {
            let values = s.state.iter().chain(s.accelerations).chain(s.road_m);
            self.0.extend(values.map(|v| v.to_bits()));
            self.0
                .extend(s.stations.iter().map(|st| st.contact_force_n.to_bits()));
            self.0
                .push(s.stations.iter().filter(|st| st.lifted_off).count() as u64);
        }
    }

    /// The vector build of the loop (taken on this CPU if it has AVX2) and the portable one
    /// give the same run, bit for bit, on a rough road, with either adaptive pair.
    fn every_build_of_the_loop_gives_the_same_run<P: Pair>() {
        let vehicle = crate::vehicle::VehicleSpec::default().validate().unwrap();
        let p = crate::Prepared::new(vehicle).unwrap();
        let z: Vec<f64> = (0..4000)
            .map(|j| 0.08 * ((j as f64 * 0.21).sin() + (j as f64 * 0.037).cos() - 1.0))
            .collect();
        let right: Vec<f64> = z.iter().map(|v| 0.7 * v).collect();
        let profile = Profile::new(0.05, z, right).unwrap();
        const N: usize = 14;
        const D: usize = 17;
        const S: usize = 34;
        let run = |portable: bool| {
            let mut work = Workspace::<N, D>::new();
            let ground = Ground::profile(&profile, &p.path);
            let mut sys = Driven::<N, D, S, S>::new(
                &p.model,
                None,
                ground,
                Stretch::constant(10.0),
                &mut work,
            );
            let (y, mut dy) = ([0.0; S], [0.0; S]);
            sys.rhs(0.0, &y, &mut dy).map_err(|_| ()).unwrap();
            let int = Adaptive::<P, S>::new(AdaptiveParameters {
                rtol: 1e-3,
                atol: 1e-4,
                ..AdaptiveParameters::default()
            });
            let mut bits = Bits::default();
            let (n_out, rate) = (5000, 500.0);
            let stats = if portable {
                march_dense(int, &mut sys, y, dy, &[], n_out, rate, &mut bits)
            } else {
                march_dense_best(int, &mut sys, y, dy, &[], n_out, rate, &mut bits)
            };
            (stats.map_err(|e| e.to_string()).unwrap(), bits.0)
        };
        let (fast, fast_bits) = run(false);
        let (portable, portable_bits) = run(true);
        assert_eq!(fast, portable);
        assert!(fast.steps > 500, "{}: a real run: {fast:?}", P::NAME);
        assert!(
            fast_bits == portable_bits,
            "{}: the outputs differ",
            P::NAME
        );
    }

    /// Every sample with its time, the state it was taken at and its outputs as bits.
    #[derive(Default)]
    struct Taken(Vec<(f64, Vec<f64>, Vec<u64>)>);

    impl Observer for Taken {
        fn observe(&mut self, s: &Sample<'_>) {
            let mut bits = Bits::default();
            bits.observe(s);
            self.0.push((s.t_s, s.state.to_vec(), bits.0));
        }
    }

    /// At the step limit the steps run on its grid, which the 500 Hz outputs share: a sample
    /// at a step end costs no evaluation, and every sample, at a step end or inside a step,
    /// is the model evaluated afresh at its time and state, bit for bit.
    #[test]
    fn samples_at_step_ends_are_free_and_exact() {
        const N: usize = 14;
        const D: usize = 17;
        const S: usize = 34;
        let vehicle = crate::vehicle::VehicleSpec::default().validate().unwrap();
        let p = crate::Prepared::new(vehicle).unwrap();
        // a gentle road: the steps sit at the limit
        let z: Vec<f64> = (0..4000)
            .map(|j| 0.01 * ((j as f64 * 0.05).sin() + (j as f64 * 0.013).cos() - 1.0))
            .collect();
        let profile = Profile::new(0.05, z.clone(), z).unwrap();
        let ground = Ground::profile(&profile, &p.path);
        let mut work = Workspace::<N, D>::new();
        let mut sys =
            Driven::<N, D, S, S>::new(&p.model, None, ground, Stretch::constant(8.0), &mut work);
        let (y, mut dy) = ([0.0; S], [0.0; S]);
        sys.rhs(0.0, &y, &mut dy).map_err(|_| ()).unwrap();
        let int = Adaptive::<crate::integrate::Tsitouras, S>::new(AdaptiveParameters {
            rtol: 5e-3,
            atol: 5e-4,
            max_step_s: 0.01,
            ..AdaptiveParameters::default()
        });
        let mut taken = Taken::default();
        let n_out = 2500;
        let stats = march_dense(int, &mut sys, y, dy, &[], n_out, 500.0, &mut taken)
            .map_err(|e| e.to_string())
            .unwrap();
        assert_eq!(taken.0.len() as u64, n_out);
        assert!(
            stats.output_evaluations < n_out * 85 / 100,
            "step ends on the output grid: {stats:?}"
        );
        let mut fresh_work = Workspace::<N, D>::new();
        let mut fresh = Driven::<N, D, S, S>::new(
            &p.model,
            None,
            ground,
            Stretch::constant(8.0),
            &mut fresh_work,
        );
        for (t, state, bits) in &taken.0 {
            let y: [f64; S] = state.as_slice().try_into().unwrap();
            let mut dy = [0.0; S];
            fresh.rhs(*t, &y, &mut dy).map_err(|_| ()).unwrap();
            let mut again = Taken::default();
            again.observe(&fresh.sample(*t, &y));
            assert!(&again.0[0].2 == bits, "the sample at {t} s");
        }
    }

    #[test]
    fn every_build_of_the_dopri5_loop_gives_the_same_run() {
        every_build_of_the_loop_gives_the_same_run::<crate::integrate::DormandPrince>();
    }

    #[test]
    fn every_build_of_the_tsit5_loop_gives_the_same_run() {
        every_build_of_the_loop_gives_the_same_run::<crate::integrate::Tsitouras>();
    }
}
