//! A run: which vehicle, how fast, how long, over what terrain, with which equations,
//! integrator and output rate. `ScenarioSpec` is the TOML file; `Scenario` the validated run,
//! every setting within its plausible range ([`ranges`], docs/RANGES.md).

pub use crate::speed::Speed;
use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use trackride_core::IntegratorChoice;
use trackride_core::SpecError;
use trackride_core::SpeedProfile;
use trackride_core::integrate::{AdaptiveMethod, AdaptiveParameters};
use trackride_core::units::M_S_PER_KMH;
use trackride_terrain::{Range, Terrain, TerrainSpec};

/// Plausible ranges of a scenario's settings (docs/RANGES.md); the terrain's are in
/// `trackride_terrain::plausible`.
pub mod ranges {
    use trackride_terrain::Range;
    pub const SPEED_KMH: Range = Range::new(0.5, 150.0, "km/h");
    /// Simulated time (up to a day).
    pub const DURATION_S: Range = Range::new(0.01, 86_400.0, "s");
    /// Output rate: the ride's content lies below 100 Hz; impacts want a few kHz at most.
    pub const RATE_HZ: Range = Range::new(50.0, 10_000.0, "Hz");
    /// RK4 step, or the largest adaptive step.
    pub const STEP_S: Range = Range::new(1e-5, 0.1, "s");
    pub const RTOL: Range = Range::new(1e-12, 0.05, "");
    /// Absolute tolerance, state units (m, rad, m/s, rad/s).
    pub const ATOL: Range = Range::new(1e-15, 1.0, "");
    pub const EVENT_STEP_S: Range = Range::new(1e-6, 0.1, "s");
    /// Smallest adaptive step before a run fails (it bounds a run's work).
    pub const MIN_STEP_S: Range = Range::new(1e-15, 1e-3, "s");
    /// Output samples a run may write, `output.max_samples` (about 1.3 GB of timeseries.csv
    /// for the default 2 000 000).
    pub const DEFAULT_MAX_SAMPLES: u64 = 2_000_000;
    pub const MAX_SAMPLES: Range = Range::new(1.0, 1e9, "samples");
}

/// `value` within `range`, else the error naming `key` and the range.
pub fn in_range(key: &str, range: Range, value: f64) -> Result<f64, SpecError> {
    range
        .check(value)
        .map_err(|reason| SpecError::new(key, reason))
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    /// The run's name, used as the name of its output directory (`out/<name>`): a file name,
    /// never a path.
    #[serde(default)]
    pub name: String,
    /// Vehicle file, relative to the scenario file (or absolute).
    pub vehicle: PathBuf,
    /// Which equations: the paper's (default) or the independent multibody reference.
    #[serde(default)]
    pub model: ModelKind,
    /// Constant forward speed, km/h (35 when neither this nor `[speed]` is given).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed_kmh: Option<f64>,
    /// A speed profile instead of `speed_kmh` (MODEL.md §11).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<crate::speed::SpeedSpec>,
    /// Simulated time, s, including the fade-in ramp.
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    #[serde(default)]
    pub terrain: TerrainSpec,
    #[serde(default)]
    pub integrator: IntegratorSpec,
    #[serde(default)]
    pub output: OutputSpec,
    /// A controller at the stations (MODEL.md §10); absent: the passive vehicle.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub control: Option<crate::control::ControlSpec>,
}

/// The formulation of the equations of motion.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ModelKind {
    /// The paper's eqs. 1-17 about static equilibrium (MODEL.md §4).
    #[default]
    Paper,
    /// The Lagrangian multibody reference of trackride-validate (docs/MULTIBODY.md).
    Multibody,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MethodSpec {
    /// Fixed-step classic Runge–Kutta.
    Rk4,
    /// Adaptive Dormand–Prince 5(4): the default, robust through bump-stop and landing impacts.
    #[default]
    Dopri5,
    /// Adaptive Tsitouras 5(4). Where the tank stays on the ground it reaches Dopri5's
    /// accuracy at a five times looser tolerance, in 13 % fewer evaluations (the calibrated
    /// case files use it so); on a flying road, at the same cost, it is several times less
    /// accurate than Dopri5 (docs/PERFORMANCE.md).
    Tsit5,
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct IntegratorSpec {
    #[serde(default)]
    pub method: MethodSpec,
    /// RK4: the largest step, s (rounded down so whole steps fill each output interval).
    /// Adaptive methods: the largest step the controller may take (outputs between steps come
    /// from its continuous extension, with the model evaluated at each output time).
    #[serde(default = "default_step")]
    pub step_s: f64,
    /// Adaptive methods' relative tolerance.
    #[serde(default = "default_rtol")]
    pub rtol: f64,
    /// Adaptive methods' absolute tolerance (state units: m, rad, m/s, rad/s).
    #[serde(default = "default_atol")]
    pub atol: f64,
    /// Adaptive methods: the largest step across a contact made or lost (lift-off, landing, a
    /// stop); absent: no limit. 1e-3 resolves the landings of a flying tank
    /// (docs/PERFORMANCE.md).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub event_step_s: Option<f64>,
    /// Adaptive methods: the smallest step; a run that needs a smaller one fails (it bounds
    /// the work of a run). Absent: 1e-12 s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub min_step_s: Option<f64>,
}

impl Default for IntegratorSpec {
    fn default() -> Self {
        IntegratorSpec {
            method: MethodSpec::default(),
            step_s: default_step(),
            rtol: default_rtol(),
            atol: default_atol(),
            event_step_s: None,
            min_step_s: None,
        }
    }
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Sample rate of the written time histories and of all statistics, Hz.
    #[serde(default = "default_rate")]
    pub rate_hz: f64,
    /// Most output samples a run may write (duration × rate + 1); raise it for longer or
    /// finer records. Absent: `ranges::DEFAULT_MAX_SAMPLES`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_samples: Option<u64>,
}

impl Default for OutputSpec {
    fn default() -> Self {
        OutputSpec {
            rate_hz: default_rate(),
            max_samples: None,
        }
    }
}

fn default_speed() -> f64 {
    35.0
}
fn default_duration() -> f64 {
    40.0
}
/// The defaults of a run (`IntegratorChoice::run_default`: Dopri5, rtol 1e-3, atol 1e-4,
/// steps ≤ 10 ms; within 0.11 % of a converged reference on every Table-2 RMS value of the
/// calibrated case A, docs/PERFORMANCE.md). The adaptive methods' outputs are interpolated,
/// so the output interval does not bound their steps; RK4 lands on every output time, so its
/// step is at most the output interval.
fn run_default() -> AdaptiveParameters {
    match IntegratorChoice::run_default() {
        IntegratorChoice::Adaptive { parameters, .. } => parameters,
        IntegratorChoice::Rk4 { .. } => unreachable!("the default integrator is adaptive"),
    }
}
fn default_step() -> f64 {
    run_default().max_step_s
}
fn default_rtol() -> f64 {
    run_default().rtol
}
fn default_atol() -> f64 {
    run_default().atol
}
fn default_rate() -> f64 {
    500.0
}

/// A validated scenario.
#[derive(Clone, Debug)]
pub struct Scenario {
    pub name: String,
    pub vehicle: PathBuf,
    pub model: ModelKind,
    /// The speed at t = 0, m/s: the run's constant speed unless `speed` is a profile.
    pub speed_m_s: f64,
    /// The speed setting: constant, or a profile (MODEL.md §11).
    pub speed: Speed,
    pub duration_s: f64,
    pub terrain: Terrain,
    pub integrator: IntegratorChoice,
    pub output_rate_hz: f64,
    /// Most output samples the run may write (`output.max_samples`).
    pub max_output_samples: u64,
    /// The controller, if any (validated, not yet built for a vehicle).
    pub control: Option<crate::control::Control>,
}

impl Scenario {
    /// The speed profile of the run (a constant speed is one); an error when the profile is
    /// in a file that has not been read yet.
    pub fn speed_profile(&self) -> Result<SpeedProfile, SpecError> {
        match &self.speed {
            Speed::Constant(v) => Ok(SpeedProfile::constant(*v)),
            Speed::Profile(p)
            | Speed::File {
                profile: Some(p), ..
            } => Ok(p.clone()),
            Speed::File {
                path,
                profile: None,
            } => Err(SpecError::new(
                "speed.file",
                format!("the speed profile in {} has not been read", path.display()),
            )),
        }
    }

    /// The profile read from `speed.file`, checked against the run.
    pub fn set_speed_profile(&mut self, profile: SpeedProfile) -> Result<(), SpecError> {
        let Speed::File { path, .. } = &self.speed else {
            return Err(SpecError::new(
                "speed.file",
                "the scenario names no speed file",
            ));
        };
        self.speed_m_s = profile.initial_speed_m_s();
        self.speed = Speed::File {
            path: path.clone(),
            profile: Some(profile),
        };
        self.check_run()
    }

    /// A constant speed in place of the scenario's (`--speed-kmh`), m/s.
    pub fn set_constant_speed(&mut self, speed_m_s: f64) {
        self.speed_m_s = speed_m_s;
        self.speed = Speed::Constant(speed_m_s);
    }

    /// Whether the speed changes during the run.
    pub fn speed_varies(&self) -> bool {
        self.speed_profile().is_ok_and(|p| !p.is_constant())
    }

    /// The distance the leading wheel travels in the run, m.
    pub fn course_m(&self) -> f64 {
        match self.speed_profile() {
            Ok(p) => p.distance_at(self.duration_s),
            Err(_) => self.speed_m_s * self.duration_s,
        }
    }

    /// The checks that tie settings together, again after a caller changed a setting (a
    /// command-line override): the record fits `max_output_samples`, and every obstacle lies
    /// on the course the leading wheel travels.
    pub fn check_run(&self) -> Result<(), SpecError> {
        let samples =
            trackride_core::simulate::output_samples(self.duration_s, self.output_rate_hz);
        if samples > self.max_output_samples {
            return Err(SpecError::new(
                "output.rate_hz",
                format!(
                    "{} Hz over {} s is {samples} output samples, over the limit of {} \
                     (output.max_samples): lower rate_hz or duration_s, or raise \
                     output.max_samples",
                    self.output_rate_hz, self.duration_s, self.max_output_samples
                ),
            ));
        }
        if let Ok(profile) = self.speed_profile()
            && !profile.is_constant()
            && profile.end_s() < self.duration_s
        {
            let key = match self.speed {
                Speed::File { .. } => "speed.file",
                _ => "speed.profile",
            };
            return Err(SpecError::new(
                key,
                format!(
                    "the profile ends at {} s, before the end of the run (duration_s = {} s): \
                     a profile covers the whole run, with no gap at its end",
                    profile.end_s(),
                    self.duration_s
                ),
            ));
        }
        // (a profile still in its file is checked when it has been read)
        let course_m = match self.speed_profile() {
            Ok(p) => p.distance_at(self.duration_s),
            Err(_) => return Ok(()),
        };
        if let Some((i, o)) = self
            .terrain
            .obstacles
            .iter()
            .enumerate()
            .find(|(_, o)| o.at_m > course_m)
        {
            return Err(SpecError::new(
                format!("terrain.obstacles[{i}].at_m"),
                format!(
                    "{} m lies past the end of the course: the leading wheel travels {:.1} m \
                     in {} s{}",
                    o.at_m,
                    course_m,
                    self.duration_s,
                    match self.speed {
                        Speed::Constant(v) => format!(" at {} km/h", v / M_S_PER_KMH),
                        _ => " along the speed profile".to_string(),
                    }
                ),
            ));
        }
        Ok(())
    }
}

/// A run's `name`: empty (the file's name is used) or a plain file name, since it names the
/// output directory; a path (`../x`, `/tmp/x`) would write elsewhere.
pub fn check_name(name: &str) -> Result<(), SpecError> {
    let bad = name.contains(['/', '\\'])
        || name == "."
        || name == ".."
        || name.chars().any(char::is_control)
        || name.len() > 200;
    if bad {
        return Err(SpecError::new(
            "name",
            format!(
                "{name:?} names the output directory out/<name>: it must be a plain file name \
                 (no / or \\, not . or .., no control characters, at most 200 bytes)"
            ),
        ));
    }
    Ok(())
}

/// An adaptive method's relative tolerance: tight enough to mean something, not so tight that
/// rounding decides the steps.
pub fn relative_tolerance(key: &str, rtol: f64) -> Result<f64, SpecError> {
    in_range(key, ranges::RTOL, rtol)
}

impl IntegratorSpec {
    pub fn validate(&self) -> Result<IntegratorChoice, SpecError> {
        let step_s = in_range("integrator.step_s", ranges::STEP_S, self.step_s)?;
        let method = match self.method {
            MethodSpec::Rk4 => return Ok(IntegratorChoice::Rk4 { step_s }),
            MethodSpec::Dopri5 => AdaptiveMethod::Dopri5,
            MethodSpec::Tsit5 => AdaptiveMethod::Tsit5,
        };
        let rtol = relative_tolerance("integrator.rtol", self.rtol)?;
        let atol = in_range("integrator.atol", ranges::ATOL, self.atol)?;
        let event_step_s = match self.event_step_s {
            Some(h) => in_range("integrator.event_step_s", ranges::EVENT_STEP_S, h)?,
            None => f64::INFINITY,
        };
        let min_step_s = match self.min_step_s {
            Some(h) => in_range("integrator.min_step_s", ranges::MIN_STEP_S, h)?,
            None => 1e-12,
        };
        if min_step_s > step_s.min(event_step_s) {
            return Err(SpecError::new(
                "integrator.min_step_s",
                format!(
                    "{min_step_s} s is above the largest step ({} s)",
                    step_s.min(event_step_s)
                ),
            ));
        }
        Ok(IntegratorChoice::Adaptive {
            method,
            parameters: AdaptiveParameters {
                rtol,
                atol,
                max_step_s: step_s,
                min_step_s,
                event_step_s,
            },
        })
    }
}

impl ScenarioSpec {
    pub fn validate(&self) -> Result<Scenario, SpecError> {
        check_name(&self.name)?;
        let speed = match (&self.speed, self.speed_kmh) {
            (Some(_), Some(_)) => {
                return Err(SpecError::new(
                    "speed_kmh",
                    "give either `speed_kmh` or a `[speed]` profile, not both",
                ));
            }
            (Some(spec), None) => spec.validate()?,
            (None, v) => Speed::Constant(
                in_range("speed_kmh", ranges::SPEED_KMH, v.unwrap_or(default_speed()))?
                    * M_S_PER_KMH,
            ),
        };
        let speed_m_s = match &speed {
            Speed::Constant(v) => *v,
            Speed::Profile(p) => p.initial_speed_m_s(),
            // until the file is read (`Scenario::set_speed_profile`)
            Speed::File { .. } => 0.0,
        };
        let duration_s = in_range("duration_s", ranges::DURATION_S, self.duration_s)?;
        let rate = in_range("output.rate_hz", ranges::RATE_HZ, self.output.rate_hz)?;
        let max_samples = self
            .output
            .max_samples
            .unwrap_or(ranges::DEFAULT_MAX_SAMPLES);
        in_range(
            "output.max_samples",
            ranges::MAX_SAMPLES,
            max_samples as f64,
        )?;
        let integrator = self.integrator.validate()?;
        let terrain = self.terrain.validate()?;
        let scenario = Scenario {
            name: self.name.clone(),
            vehicle: self.vehicle.clone(),
            model: self.model,
            speed_m_s,
            speed,
            duration_s,
            terrain,
            integrator,
            output_rate_hz: rate,
            max_output_samples: max_samples,
            control: match &self.control {
                Some(c) => {
                    Some(c.validate()?).filter(|c| c.law != crate::control::LawKind::Passive)
                }
                None => None,
            },
        };
        scenario.check_run()?;
        Ok(scenario)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn integrator(toml_body: &str) -> Result<IntegratorChoice, SpecError> {
        let spec: IntegratorSpec = toml::from_str(toml_body).expect("integrator TOML");
        spec.validate()
    }

    fn adaptive(method: AdaptiveMethod, rtol: f64, atol: f64, event: f64) -> IntegratorChoice {
        IntegratorChoice::Adaptive {
            method,
            parameters: AdaptiveParameters {
                rtol,
                atol,
                max_step_s: 0.01,
                min_step_s: 1e-12,
                event_step_s: event,
            },
        }
    }

    #[test]
    fn the_default_is_dopri5_at_1e_3_and_tsit5_takes_the_same_defaults() {
        let dopri5 = adaptive(AdaptiveMethod::Dopri5, 1e-3, 1e-4, f64::INFINITY);
        assert_eq!(integrator("").unwrap(), dopri5);
        assert_eq!(IntegratorChoice::run_default(), dopri5);
        assert_eq!(IntegratorSpec::default().validate().unwrap(), dopri5);
        let tsit5 = adaptive(AdaptiveMethod::Tsit5, 1e-3, 1e-4, f64::INFINITY);
        assert_eq!(integrator("method = \"tsit5\"").unwrap(), tsit5);
        assert_eq!((dopri5.name(), tsit5.name()), ("dopri5", "tsit5"));
    }

    #[test]
    fn both_adaptive_methods_take_the_same_settings() {
        let settings = "rtol = 1e-4\natol = 2e-5\nevent_step_s = 1e-3\n";
        for (name, method) in [
            ("tsit5", AdaptiveMethod::Tsit5),
            ("dopri5", AdaptiveMethod::Dopri5),
        ] {
            let i = integrator(&format!("method = \"{name}\"\n{settings}")).unwrap();
            assert_eq!(i, adaptive(method, 1e-4, 2e-5, 1e-3));
            assert_eq!(i.name(), name);
            let bad = integrator(&format!("method = \"{name}\"\nrtol = 0.5\n")).unwrap_err();
            assert_eq!(bad.key, "integrator.rtol");
        }
        assert_eq!(
            integrator("method = \"rk4\"\nstep_s = 0.002\n").unwrap(),
            IntegratorChoice::Rk4 { step_s: 0.002 }
        );
    }

    fn scenario(extra: &str) -> Result<Scenario, SpecError> {
        let spec: ScenarioSpec =
            toml::from_str(&format!("vehicle = \"v.toml\"\n{extra}")).expect("scenario TOML");
        spec.validate()
    }

    /// Settings that parse but mean nothing, or that would make a run spin or write
    /// gigabytes, are refused with the range or the limit, and how to raise it.
    #[test]
    fn implausible_settings_are_refused_with_their_range() {
        assert!(scenario("").is_ok());
        for (text, key, why) in [
            ("speed_kmh = 1e300", "speed_kmh", "0.5 to 150 km/h"),
            ("duration_s = 1e300", "duration_s", "0.01 to 86400 s"),
            (
                "[output]\nrate_hz = 1e-300",
                "output.rate_hz",
                "50 to 10000 Hz",
            ),
            (
                "[output]\nrate_hz = 1e9",
                "output.rate_hz",
                "50 to 10000 Hz",
            ),
            (
                "duration_s = 3600.0\n[output]\nrate_hz = 1000.0",
                "output.rate_hz",
                "3600001 output samples, over the limit of 2000000 (output.max_samples)",
            ),
            (
                "[integrator]\nstep_s = 1e-300",
                "integrator.step_s",
                "1e-5 to 0.1 s",
            ),
            (
                "[integrator]\natol = 1e300",
                "integrator.atol",
                "1e-15 to 1",
            ),
            (
                "[integrator]\nrtol = 0.5",
                "integrator.rtol",
                "1e-12 to 0.05",
            ),
            (
                "[integrator]\nmin_step_s = 0.05",
                "integrator.min_step_s",
                "1e-15 to 0.001 s",
            ),
            (
                "[integrator]\nmin_step_s = 1e-4\nevent_step_s = 1e-5",
                "integrator.min_step_s",
                "above the largest step",
            ),
            ("name = \"../../x\"", "name", "plain file name"),
            ("name = \"/tmp/x\"", "name", "plain file name"),
            ("name = \"..\"", "name", "plain file name"),
            (
                "[[terrain.obstacles]]\nkind = \"half-round\"\nat_m = 600.0\nheight_m = 0.2",
                "terrain.obstacles[0].at_m",
                "past the end of the course",
            ),
        ] {
            let e = scenario(text).unwrap_err();
            assert_eq!(e.key, key, "{text}");
            assert!(e.reason.contains(why), "{text}: {e}");
        }
        let long =
            scenario("duration_s = 3600.0\n[output]\nrate_hz = 1000.0\nmax_samples = 4000000");
        assert_eq!(long.unwrap().max_output_samples, 4_000_000);
        assert!(scenario("name = \"case A, 85 bar\"").is_ok());
    }

    #[test]
    fn an_unknown_method_is_refused() {
        let err = toml::from_str::<IntegratorSpec>("method = \"tsit6\"").unwrap_err();
        let text = err.to_string();
        assert!(text.contains("tsit5") && text.contains("dopri5"), "{text}");
    }
}
