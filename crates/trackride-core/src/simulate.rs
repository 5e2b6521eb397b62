//! The simulation loop: the model driven over a terrain profile at constant speed, each output
//! sample handed to an `Observer`. RK4 steps land on the output times; the adaptive pairs
//! (Tsit5, Dopri5) step freely and their outputs are read from their continuous extension.

use crate::eom::{DOF, GasExhausted, Model, STATE, StationState};
use crate::error::SimulationError;
use crate::integrate::{
    Adaptive, AdaptiveMethod, Dopri5, IntegrationError, Integrator, IntegratorStats, OdeSystem,
    Pair, Rk4, Tsit5,
};
use crate::scenario::IntegratorChoice;
use crate::statics::StaticSolution;
use crate::vehicle::{STATIONS, STATIONS_PER_SIDE, StationId, Vehicle};
use trackride_terrain::{Profile, Track};

/// Numerical settings of a run.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunParameters {
    pub speed_m_s: f64,
    pub duration_s: f64,
    pub output_rate_hz: f64,
    pub integrator: IntegratorChoice,
}

/// Where each station meets the terrain: which track and how far behind the leading wheel.
#[derive(Clone, Debug, PartialEq)]
pub struct WheelPath {
    pub track: [Track; STATIONS],
    /// Δ_k: static wheel-centre distance behind the leading wheel, m (MODEL.md §6).
    pub delay_m: [f64; STATIONS],
}

impl WheelPath {
    pub fn new(v: &Vehicle, st: &StaticSolution) -> WheelPath {
        let x: [f64; STATIONS] = std::array::from_fn(|k| {
            let s = &v.stations[k];
            s.pivot_from_rear_m - s.arm_length_m * st.stations[k].arm_angle_rad.sin()
        });
        let lead = x.iter().copied().fold(f64::MIN, f64::max);
        WheelPath {
            track: std::array::from_fn(|k| {
                if k < STATIONS_PER_SIDE {
                    Track::Left
                } else {
                    Track::Right
                }
            }),
            delay_m: std::array::from_fn(|k| lead - x[k]),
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
    /// [q, q̇] about the static equilibrium.
    pub state: &'a [f64; STATE],
    pub accelerations: &'a [f64; DOF],
    /// Driver's vertical acceleration, m/s².
    pub driver_acc_m_s2: f64,
    /// Driver's vertical displacement from static, m.
    pub driver_disp_m: f64,
    pub stations: &'a [StationState; STATIONS],
    /// Terrain height under each wheel, m.
    pub road_m: &'a [f64; STATIONS],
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

/// What a finished run reports about itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunStats {
    pub integrator: IntegratorStats,
    pub samples: u64,
}

/// Equations of motion `q̈ = q̈(y, road)` on the state y = [q − q_static, q̇] of MODEL.md §1
/// (bounce, pitch, roll, 14 arm rotations), with the driver's outputs. The paper's `Model`
/// is one; the multibody reference of trackride-validate is another: both run through the
/// same loop, integrators and observers.
pub trait Formulation {
    /// Short name for reports ("paper", "multibody").
    fn name(&self) -> &'static str;
    /// Generalised accelerations for state `y` and the terrain height under each wheel (m).
    fn accelerations(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted>;
    /// Driver's vertical acceleration, m/s² (MODEL.md §7).
    fn driver_acceleration(&self, y: &[f64; STATE], qdd: &[f64; DOF]) -> f64;
    /// Driver's vertical displacement from static, m.
    fn driver_displacement(&self, y: &[f64; STATE]) -> f64;
}

impl Formulation for Model {
    fn name(&self) -> &'static str {
        "paper"
    }
    #[inline(always)]
    fn accelerations(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        Model::accelerations(self, y, road_m, qdd, out)
    }
    fn driver_acceleration(&self, _y: &[f64; STATE], qdd: &[f64; DOF]) -> f64 {
        Model::driver_acceleration(self, qdd)
    }
    fn driver_displacement(&self, y: &[f64; STATE]) -> f64 {
        Model::driver_displacement(self, y)
    }
}

/// The paper's equations solved by the benchmark's dense baseline (`eom::naive`).
struct Naive<'a>(&'a Model);

impl Formulation for Naive<'_> {
    fn name(&self) -> &'static str {
        "paper (naive dense solve)"
    }
    fn accelerations(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        crate::eom::naive::accelerations(self.0, y, road_m, qdd, out)
    }
    fn driver_acceleration(&self, _y: &[f64; STATE], qdd: &[f64; DOF]) -> f64 {
        self.0.driver_acceleration(qdd)
    }
    fn driver_displacement(&self, y: &[f64; STATE]) -> f64 {
        self.0.driver_displacement(y)
    }
}

/// A formulation on its road: the ODE system the integrators see.
struct Driven<'a, F: ?Sized> {
    model: &'a F,
    /// None: flat ground at the static contact level.
    road: Option<(&'a Profile, &'a WheelPath)>,
    speed_m_s: f64,
    heights: [f64; STATIONS],
    qdd: [f64; DOF],
    stations: [StationState; STATIONS],
}

impl<F: Formulation + ?Sized> Driven<'_, F> {
    #[inline(always)]
    fn road_at(&mut self, t: f64) {
        if let Some((profile, path)) = self.road {
            let s = self.speed_m_s * t;
            let at_m: [f64; STATIONS] = std::array::from_fn(|k| s - path.delay_m[k]);
            profile.heights(&path.track, &at_m, &mut self.heights);
        }
    }

    fn sample<'s>(&'s self, t: f64, y: &'s [f64; STATE]) -> Sample<'s> {
        Sample {
            t_s: t,
            distance_m: self.speed_m_s * t,
            state: y,
            accelerations: &self.qdd,
            driver_acc_m_s2: self.model.driver_acceleration(y, &self.qdd),
            driver_disp_m: self.model.driver_displacement(y),
            stations: &self.stations,
            road_m: &self.heights,
        }
    }
}

/// The gas of a station was exhausted at time `t`.
struct Exhausted {
    t: f64,
    what: GasExhausted,
}

impl<F: Formulation + ?Sized> OdeSystem<STATE> for Driven<'_, F> {
    type Error = Exhausted;
    #[inline(always)]
    fn rhs(&mut self, t: f64, y: &[f64; STATE], dy: &mut [f64; STATE]) -> Result<(), Exhausted> {
        self.road_at(t);
        self.model
            .accelerations(y, &self.heights, &mut self.qdd, &mut self.stations)
            .map_err(|what| Exhausted { t, what })?;
        dy[..DOF].copy_from_slice(&y[DOF..]);
        dy[DOF..].copy_from_slice(&self.qdd);
        Ok(())
    }
    /// Three bits per station: lifted off, on the rebound stop, on the bump stop.
    fn regime(&self) -> u64 {
        self.stations.iter().enumerate().fold(0, |bits, (k, s)| {
            let b = s.lifted_off as u64
                | (s.on_rebound_stop as u64) << 1
                | (s.on_bump_stop as u64) << 2;
            bits | b << (3 * k)
        })
    }
}

/// Name of state component `i` for error messages.
fn state_name(i: usize) -> String {
    let j = i % DOF;
    let what = match j {
        0 => "bounce".to_string(),
        1 => "pitch".to_string(),
        2 => "roll".to_string(),
        _ => format!("arm {}", StationId::from_index(j - 3)),
    };
    if i >= DOF {
        format!("{what} rate")
    } else {
        what
    }
}

impl SimulationError {
    fn from_system(e: Exhausted) -> Self {
        SimulationError::from(IntegrationError::System(e))
    }
}

impl From<IntegrationError<Exhausted>> for SimulationError {
    fn from(e: IntegrationError<Exhausted>) -> Self {
        match e {
            IntegrationError::System(Exhausted { t, what }) => SimulationError::GasExhausted {
                t_s: t,
                station: StationId::from_index(what.station).to_string(),
                arm_angle_deg: what.arm_angle_rad.to_degrees(),
            },
            IntegrationError::StepUnderflow { t, h } => {
                SimulationError::StepUnderflow { t_s: t, h_s: h }
            }
            IntegrationError::NonFinite { t, index } => SimulationError::NonFinite {
                t_s: t,
                where_: state_name(index),
            },
        }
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
pub fn run_formulation<F: Formulation + ?Sized>(
    model: &F,
    path: &WheelPath,
    profile: &Profile,
    p: &RunParameters,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let needed_m = p.speed_m_s * p.duration_s;
    if profile.length_m() < needed_m {
        return Err(SimulationError::TerrainTooShort {
            available_m: profile.length_m(),
            needed_m,
        });
    }
    let mut sys = Driven {
        model,
        road: Some((profile, path)),
        speed_m_s: p.speed_m_s,
        heights: [0.0; STATIONS],
        qdd: [0.0; DOF],
        stations: [StationState::default(); STATIONS],
    };
    drive(
        &mut sys,
        [0.0; STATE],
        p.duration_s,
        p.output_rate_hz,
        p.integrator,
        observer,
    )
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

/// Free motion on flat ground from the deviation state `y0`, sampled at `rate_hz` (free
/// decay, energy checks).
pub fn free_motion<F: Formulation + ?Sized>(
    model: &F,
    y0: &[f64; STATE],
    duration_s: f64,
    rate_hz: f64,
    integrator: IntegratorChoice,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let mut sys = Driven {
        model,
        road: None,
        speed_m_s: 0.0,
        heights: [0.0; STATIONS],
        qdd: [0.0; DOF],
        stations: [StationState::default(); STATIONS],
    };
    drive(&mut sys, *y0, duration_s, rate_hz, integrator, observer)
}

fn drive<F: Formulation + ?Sized>(
    sys: &mut Driven<'_, F>,
    mut y: [f64; STATE],
    duration_s: f64,
    rate_hz: f64,
    integrator: IntegratorChoice,
    observer: &mut dyn Observer,
) -> Result<RunStats, SimulationError> {
    let mut dy = [0.0; STATE];
    sys.rhs(0.0, &y, &mut dy)
        .map_err(SimulationError::from_system)?;
    observer.observe(&sys.sample(0.0, &y));
    let n_out = output_samples(duration_s, rate_hz) - 1;
    let integrator = match integrator {
        IntegratorChoice::Rk4 { step_s } => march(
            Rk4::new(step_s),
            sys,
            &mut y,
            &mut dy,
            n_out,
            rate_hz,
            observer,
        )?,
        IntegratorChoice::Adaptive {
            method,
            parameters: p,
        } => match method {
            AdaptiveMethod::Dopri5 => {
                march_dense_best(Dopri5::new(p), sys, y, dy, n_out, rate_hz, observer)?
            }
            AdaptiveMethod::Tsit5 => {
                march_dense_best(Tsit5::new(p), sys, y, dy, n_out, rate_hz, observer)?
            }
        },
    };
    Ok(RunStats {
        integrator,
        samples: n_out + 1,
    })
}

fn march<I: Integrator<STATE>, F: Formulation + ?Sized>(
    mut int: I,
    sys: &mut Driven<F>,
    y: &mut [f64; STATE],
    dy: &mut [f64; STATE],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    for i in 0..n_out {
        let (t0, t1) = (output_time_s(i, rate_hz), output_time_s(i + 1, rate_hz));
        int.advance(sys, t0, t1, y, dy)?;
        observer.observe(&sys.sample(t1, y));
    }
    Ok(int.stats())
}

/// `march_dense` in the AVX2 build where the CPU has it: the integrator's sums over the 34
/// states run 4 wide instead of 2. No FMA, so the results are bit-identical either way.
fn march_dense_best<P: Pair, F: Formulation + ?Sized>(
    int: Adaptive<P, STATE>,
    sys: &mut Driven<F>,
    y: [f64; STATE],
    dy: [f64; STATE],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU reports AVX2.
        return unsafe { march_dense_avx2(int, sys, y, dy, n_out, rate_hz, observer) };
    }
    march_dense(int, sys, y, dy, n_out, rate_hz, observer)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn march_dense_avx2<P: Pair, F: Formulation + ?Sized>(
    int: Adaptive<P, STATE>,
    sys: &mut Driven<F>,
    y: [f64; STATE],
    dy: [f64; STATE],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    march_dense(int, sys, y, dy, n_out, rate_hz, observer)
}

/// Free adaptive steps, not bounded by the output grid; each output sample is the step's
/// continuous extension at the output time, with the model evaluated there (one evaluation per
/// sample that does not fall on a step end), so every output is the model's exact response to
/// the interpolated state.
#[inline(always)]
fn march_dense<P: Pair, F: Formulation + ?Sized>(
    mut int: Adaptive<P, STATE>,
    sys: &mut Driven<F>,
    mut y: [f64; STATE],
    mut dy: [f64; STATE],
    n_out: u64,
    rate_hz: f64,
    observer: &mut dyn Observer,
) -> Result<IntegratorStats, SimulationError> {
    let t_stop = output_time_s(n_out, rate_hz);
    let (mut y_out, mut dy_out) = ([0.0; STATE], [0.0; STATE]);
    let mut sample_evaluations = 0;
    let mut t = 0.0;
    let mut next = 1;
    while next <= n_out {
        let t_new = int.step(sys, t, t_stop, &mut y, &mut dy)?;
        // the system still holds its outputs at (t_new, y) from the step's last stage
        let mut holds_step_end = true;
        while next <= n_out {
            let t_out = output_time_s(next, rate_hz);
            if t_out > t_new {
                break;
            }
            if t_out == t_new {
                if !holds_step_end {
                    sys.rhs(t_out, &y, &mut dy_out)
                        .map_err(SimulationError::from_system)?;
                    sample_evaluations += 1;
                }
                observer.observe(&sys.sample(t_out, &y));
            } else {
                holds_step_end = false;
                int.interpolate(t_out, &mut y_out);
                sys.rhs(t_out, &y_out, &mut dy_out)
                    .map_err(SimulationError::from_system)?;
                sample_evaluations += 1;
                observer.observe(&sys.sample(t_out, &y_out));
            }
            next += 1;
        }
        t = t_new;
    }
    let mut stats = int.stats();
    stats.rhs_evaluations += sample_evaluations;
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
        let run = |portable: bool| {
            let mut sys = Driven {
                model: &p.model,
                road: Some((&profile, &p.path)),
                speed_m_s: 10.0,
                heights: [0.0; STATIONS],
                qdd: [0.0; DOF],
                stations: [StationState::default(); STATIONS],
            };
            let (y, mut dy) = ([0.0; STATE], [0.0; STATE]);
            sys.rhs(0.0, &y, &mut dy).map_err(|_| ()).unwrap();
            let int = Adaptive::<P, STATE>::new(AdaptiveParameters {
                rtol: 1e-3,
                atol: 1e-4,
                ..AdaptiveParameters::default()
            });
            let mut bits = Bits::default();
            let (n_out, rate) = (5000, 500.0);
            let stats = if portable {
                march_dense(int, &mut sys, y, dy, n_out, rate, &mut bits)
            } else {
                march_dense_best(int, &mut sys, y, dy, n_out, rate, &mut bits)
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

    #[test]
    fn every_build_of_the_dopri5_loop_gives_the_same_run() {
        every_build_of_the_loop_gives_the_same_run::<crate::integrate::DormandPrince>();
    }

    #[test]
    fn every_build_of_the_tsit5_loop_gives_the_same_run() {
        every_build_of_the_loop_gives_the_same_run::<crate::integrate::Tsitouras>();
    }
}
