//! The one path from a scenario to a finished run, shared by every front end: the prepared
//! vehicle (statics), the equations the scenario names, the terrain, the run with the caller's
//! observers, the Table-2 summary, and the ride comfort of the driver's acceleration.

use crate::finite::{self, FiniteWatch};
use crate::model::VehicleModel;
use crate::{RunError, Scenario};
use trackride_comfort::report::{ComfortReport, vertical_comfort};
use trackride_core::control::Controller;
use trackride_core::stepping::SimulatorParts;
use trackride_core::vehicle::Vehicle;
use trackride_core::{
    Formulation, Observer, Prepared, RunParameters, RunStats, Simulator, SpeedProfile, Summary,
    SummaryBuilder,
};
use trackride_terrain::{Profile, TerrainProfiles};

/// A scenario made ready to run: vehicle in equilibrium, equations built, terrain generated.
#[derive(Clone, Debug)]
pub struct ScenarioRun {
    pub scenario: Scenario,
    /// The vehicle in equilibrium and the equations the scenario names.
    pub vehicle: VehicleModel,
    /// The road before and after enveloping.
    pub profiles: TerrainProfiles,
    pub params: RunParameters,
    /// The forward speed over time (MODEL.md §11): constant, or the scenario's profile.
    pub speed: SpeedProfile,
    /// Statistics start once every wheel is past the fade-in ramp, s.
    pub statistics_from_s: f64,
}

/// When every wheel of `prepared` is past the fade-in ramp on the scenario's speed profile, s.
fn statistics_start(
    scenario: &Scenario,
    prepared: &Prepared,
    speed: &SpeedProfile,
) -> Result<f64, RunError> {
    let needed_m = scenario.terrain.ramp_m + prepared.path.wheelbase_m();
    speed
        .time_at_distance(needed_m)
        .ok_or(RunError::NeverPastRamp {
            distance_m: speed.distance_at(f64::MAX),
            ramp_m: scenario.terrain.ramp_m,
            needed_m,
        })
}

/// A finished integration, before the ride-comfort analysis of its driver record.
#[derive(Clone, Debug)]
pub struct Integrated {
    pub summary: Summary,
    /// The driver's vertical acceleration over the statistics window, m/s² (empty when the
    /// run kept statistics only).
    pub driver_acc_m_s2: Vec<f64>,
    pub stats: RunStats,
    pub output_rate_hz: f64,
}

impl Integrated {
    /// The ride comfort of the driver's record (ISO 2631-1, VDV, FDP, absorbed power). A
    /// report with a non-finite number is no report: the error says why.
    pub fn assess(self) -> RunOutput {
        let comfort = if self.driver_acc_m_s2.is_empty() {
            Err("statistics only: no driver record kept".to_string())
        } else {
            vertical_comfort(&self.driver_acc_m_s2, self.output_rate_hz)
                .map_err(|e| e.to_string())
                .and_then(|r| {
                    finite::check(&r, "comfort")
                        .map(|()| r)
                        .map_err(|e| e.to_string())
                })
        };
        RunOutput {
            summary: self.summary,
            comfort,
            driver_acc_m_s2: self.driver_acc_m_s2,
            stats: self.stats,
        }
    }
}

/// What a finished run gives.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub summary: Summary,
    /// The driver's comfort report, or why the record could not give one (it needs ≥ 4.4 s).
    pub comfort: Result<ComfortReport, String>,
    /// The driver's vertical acceleration over the statistics window, m/s² (empty when the
    /// run kept statistics only).
    pub driver_acc_m_s2: Vec<f64>,
    pub stats: RunStats,
}

impl ScenarioRun {
    /// Prepare `scenario` for `vehicle`; `measured` is the profile of a measured terrain.
    pub fn new(
        scenario: Scenario,
        vehicle: Vehicle,
        measured: Option<&Profile>,
    ) -> Result<ScenarioRun, RunError> {
        let prepared = Prepared::new(vehicle)?;
        Self::from_prepared(scenario, prepared, measured)
    }

    /// As `new`, for a vehicle already in equilibrium.
    pub fn from_prepared(
        scenario: Scenario,
        prepared: Prepared,
        measured: Option<&Profile>,
    ) -> Result<ScenarioRun, RunError> {
        let speed = scenario.speed_profile().map_err(RunError::Speed)?;
        let statistics_from_s = statistics_start(&scenario, &prepared, &speed)?;
        if statistics_from_s >= scenario.duration_s {
            return Err(RunError::TooShort {
                duration_s: scenario.duration_s,
                ramp_m: scenario.terrain.ramp_m,
                statistics_from_s,
            });
        }
        let vehicle =
            VehicleModel::new(prepared, scenario.model)?.with_control(scenario.control.as_ref())?;
        let prepared = &vehicle.prepared;
        let length = prepared.terrain_length_for_course_m(speed.distance_at(scenario.duration_s));
        let profiles = scenario.terrain.build(length, measured)?;
        let params = RunParameters {
            speed_m_s: scenario.speed_m_s,
            duration_s: scenario.duration_s,
            output_rate_hz: scenario.output_rate_hz,
            integrator: scenario.integrator,
        };
        Ok(ScenarioRun {
            scenario,
            vehicle,
            profiles,
            params,
            speed,
            statistics_from_s,
        })
    }

    /// A co-simulation of this run (MODEL.md §11): the vehicle at rest at t = 0 at the
    /// scenario's initial speed, on the run's terrain, with its equations, controller and
    /// integrator, stepped from outside. Stepped with the scenario's own speeds it gives the
    /// run's time histories (docs/COSIM.md gives the agreement measured).
    pub fn simulator(&self) -> Result<Simulator, RunError> {
        Ok(Simulator::new(self.simulator_parts())?)
    }

    /// What `simulator` builds its simulator from (owned copies of the run's equations,
    /// controller, wheel paths and terrain).
    pub fn simulator_parts(&self) -> SimulatorParts {
        let model: Box<dyn Formulation + Send> = match &self.vehicle.equations {
            crate::Equations::Paper => Box::new(self.prepared().model.clone()),
            crate::Equations::Multibody(m) => Box::new((**m).clone()),
        };
        let controller = self
            .vehicle
            .controller
            .clone()
            .map(|c| Box::new(c) as Box<dyn Controller + Send>);
        SimulatorParts {
            model,
            controller,
            path: self.prepared().path.clone(),
            terrain: Some(self.profiles.enveloped.clone()),
            integrator: self.params.integrator,
            initial_speed_m_s: self.speed.initial_speed_m_s(),
        }
    }

    /// The formulation this run integrates.
    pub fn formulation(&self) -> &dyn Formulation {
        self.vehicle.formulation()
    }

    pub fn prepared(&self) -> &Prepared {
        &self.vehicle.prepared
    }

    /// The static contact forces, N, one a station.
    fn static_loads(&self) -> Vec<f64> {
        self.prepared()
            .statics
            .stations
            .iter()
            .map(|s| s.wheel_load_n)
            .collect()
    }

    /// A summary builder for this run's statistics window (keeping the driver's record).
    pub fn summary_builder(&self) -> SummaryBuilder {
        let v = &self.prepared().vehicle;
        SummaryBuilder::new(self.statistics_from_s, v.gravity_m_s2, v.layout)
            .with_static_loads(self.static_loads())
    }

    /// Length of the driver's record the comfort analysis of `scenario` on `prepared` will
    /// get (to plan the analysis ahead, before the terrain is built).
    pub fn comfort_samples(scenario: &Scenario, prepared: &Prepared) -> usize {
        let from = scenario
            .speed_profile()
            .ok()
            .and_then(|speed| statistics_start(scenario, prepared, &speed).ok())
            .unwrap_or(scenario.duration_s);
        SummaryBuilder::new(from, prepared.vehicle.gravity_m_s2, prepared.vehicle.layout)
            .kept_samples(scenario.duration_s, scenario.output_rate_hz)
    }

    /// Run from rest over the enveloped road (`observer` sees every sample) and assess the
    /// driver's ride comfort.
    pub fn run(&self, observer: &mut dyn Observer) -> Result<RunOutput, RunError> {
        Ok(self.integrate(observer)?.assess())
    }

    /// The integration of `run`, without the comfort analysis.
    pub fn integrate(&self, observer: &mut dyn Observer) -> Result<Integrated, RunError> {
        let mut builder = self.summary_builder();
        self.run_with(&mut builder, observer)
    }

    /// As `integrate`, keeping only the statistics (constant memory however long the run).
    pub fn integrate_statistics(
        &self,
        observer: &mut dyn Observer,
    ) -> Result<Integrated, RunError> {
        let v = &self.prepared().vehicle;
        let mut builder =
            SummaryBuilder::statistics_only(self.statistics_from_s, v.gravity_m_s2, v.layout)
                .with_static_loads(self.static_loads());
        self.run_with(&mut builder, observer)
    }

    fn run_with(
        &self,
        builder: &mut SummaryBuilder,
        observer: &mut dyn Observer,
    ) -> Result<Integrated, RunError> {
        // no NaN or infinity reaches an output: a run that produces one fails, naming it
        let mut watch = FiniteWatch::default();
        let stats = self.vehicle.run_along(
            &self.profiles.enveloped,
            &self.speed,
            &self.params,
            &mut (&mut *builder, (&mut watch, observer)),
        )?;
        watch
            .check()
            .map_err(|e| RunError::NonFinite(e.to_string()))?;
        let summary = builder.finish();
        finite::check(&summary, "summary").map_err(|e| RunError::NonFinite(e.to_string()))?;
        Ok(Integrated {
            summary,
            driver_acc_m_s2: builder.take_driver_acc(),
            stats,
            output_rate_hz: self.params.output_rate_hz,
        })
    }
}
