//! The one path from a scenario to a finished run, shared by every front end: the prepared
//! vehicle (statics), the equations the scenario names, the terrain, the run with the caller's
//! observers, the Table-2 summary, and the ride comfort of the driver's acceleration.

use crate::finite::{self, FiniteWatch};
use crate::model::VehicleModel;
use crate::{RunError, Scenario};
use trackride_comfort::report::{ComfortReport, vertical_comfort};
use trackride_core::vehicle::Vehicle;
use trackride_core::{
    Formulation, Observer, Prepared, RunParameters, RunStats, Summary, SummaryBuilder,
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
    /// Statistics start once every wheel is past the fade-in ramp, s.
    pub statistics_from_s: f64,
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
        let statistics_from_s =
            prepared.statistics_start_s(scenario.terrain.ramp_m, scenario.speed_m_s);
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
        let length = prepared.terrain_length_m(scenario.speed_m_s, scenario.duration_s);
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
            statistics_from_s,
        })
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
        let from = prepared.statistics_start_s(scenario.terrain.ramp_m, scenario.speed_m_s);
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
        let stats = self.vehicle.run(
            &self.profiles.enveloped,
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
