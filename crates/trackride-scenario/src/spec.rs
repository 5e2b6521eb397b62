//! A run: which vehicle, how fast, how long, over what terrain, with which equations,
//! integrator and output rate. `ScenarioSpec` is the TOML file; `Scenario` the validated run.

use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use trackride_core::IntegratorChoice;
use trackride_core::SpecError;
use trackride_core::integrate::{AdaptiveMethod, AdaptiveParameters};
use trackride_core::units::M_S_PER_KMH;
use trackride_terrain::{Terrain, TerrainSpec};

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    #[serde(default)]
    pub name: String,
    /// Vehicle file, relative to the scenario file (or absolute).
    pub vehicle: PathBuf,
    /// Which equations: the paper's (default) or the independent multibody reference.
    #[serde(default)]
    pub model: ModelKind,
    /// Constant forward speed, km/h.
    #[serde(default = "default_speed")]
    pub speed_kmh: f64,
    /// Simulated time, s, including the fade-in ramp.
    #[serde(default = "default_duration")]
    pub duration_s: f64,
    #[serde(default)]
    pub terrain: TerrainSpec,
    #[serde(default)]
    pub integrator: IntegratorSpec,
    #[serde(default)]
    pub output: OutputSpec,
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
}

impl Default for IntegratorSpec {
    fn default() -> Self {
        IntegratorSpec {
            method: MethodSpec::default(),
            step_s: default_step(),
            rtol: default_rtol(),
            atol: default_atol(),
            event_step_s: None,
        }
    }
}

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct OutputSpec {
    /// Sample rate of the written time histories and of all statistics, Hz.
    #[serde(default = "default_rate")]
    pub rate_hz: f64,
}

impl Default for OutputSpec {
    fn default() -> Self {
        OutputSpec {
            rate_hz: default_rate(),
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
    pub speed_m_s: f64,
    pub duration_s: f64,
    pub terrain: Terrain,
    pub integrator: IntegratorChoice,
    pub output_rate_hz: f64,
}

/// An adaptive method's relative tolerance: positive and tight enough to mean something.
pub fn relative_tolerance(key: &str, rtol: f64) -> Result<f64, SpecError> {
    let rtol = positive(key, rtol)?;
    if rtol >= 0.1 {
        return Err(SpecError::new(
            key,
            format!("{rtol} is too loose to mean anything; use 1e-2 or less"),
        ));
    }
    Ok(rtol)
}

fn positive(key: &str, x: f64) -> Result<f64, SpecError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(SpecError::new(
            key,
            format!("must be a positive number, got {x}"),
        ))
    }
}

impl IntegratorSpec {
    pub fn validate(&self) -> Result<IntegratorChoice, SpecError> {
        let step_s = positive("integrator.step_s", self.step_s)?;
        let method = match self.method {
            MethodSpec::Rk4 => return Ok(IntegratorChoice::Rk4 { step_s }),
            MethodSpec::Dopri5 => AdaptiveMethod::Dopri5,
            MethodSpec::Tsit5 => AdaptiveMethod::Tsit5,
        };
        let rtol = relative_tolerance("integrator.rtol", self.rtol)?;
        let atol = positive("integrator.atol", self.atol)?;
        let event_step_s = match self.event_step_s {
            Some(h) => positive("integrator.event_step_s", h)?,
            None => f64::INFINITY,
        };
        Ok(IntegratorChoice::Adaptive {
            method,
            parameters: AdaptiveParameters {
                rtol,
                atol,
                max_step_s: step_s,
                min_step_s: 1e-12,
                event_step_s,
            },
        })
    }
}

impl ScenarioSpec {
    pub fn validate(&self) -> Result<Scenario, SpecError> {
        let speed_kmh = positive("speed_kmh", self.speed_kmh)?;
        let duration_s = positive("duration_s", self.duration_s)?;
        let rate = positive("output.rate_hz", self.output.rate_hz)?;
        let integrator = self.integrator.validate()?;
        let terrain = self.terrain.validate()?;
        Ok(Scenario {
            name: self.name.clone(),
            vehicle: self.vehicle.clone(),
            model: self.model,
            speed_m_s: speed_kmh * M_S_PER_KMH,
            duration_s,
            terrain,
            integrator,
            output_rate_hz: rate,
        })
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

    #[test]
    fn an_unknown_method_is_refused() {
        let err = toml::from_str::<IntegratorSpec>("method = \"tsit6\"").unwrap_err();
        let text = err.to_string();
        assert!(text.contains("tsit5") && text.contains("dopri5"), "{text}");
    }
}
