//! trackride-core: the non-linear ride model of a tracked vehicle with trailing-arm
//! suspension (Banerjee, Balamurugan & Krishnakumar, ICOVP 2015), generalised to any station
//! count and unit kind as specified in MODEL.md: vehicle description (`vehicle`), the force
//! laws between hull and arm (`suspension`: hydro-gas units, torsion bars, piston and rotary
//! dampers, stops), static equilibrium (`statics`), the equations of motion (`eom`),
//! integrators (`integrate`), the simulation loop with its observers (`simulate`) and the run
//! statistics (`summary`).
//!
//! ```no_run
//! use trackride_core::{Prepared, vehicle::VehicleSpec};
//! let prepared = Prepared::new(VehicleSpec::default().validate()?)?;
//! println!("static pitch {:.3}°", prepared.statics.pitch_rad.to_degrees());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

pub mod control;
pub mod eom;
pub mod error;
pub mod integrate;
pub mod simulate;
pub mod speed;
pub mod statics;
pub mod stepping;
pub mod summary;
pub mod suspension;
pub mod units;
pub mod vehicle;

pub use eom::{Excitation, StationRecords, StationState};
pub use error::{SimulationError, SpecError, StaticError};
pub use integrate::IntegratorChoice;
pub use simulate::{Formulation, Ignore, Observer, RunParameters, RunStats, Sample, WheelPath};
pub use speed::{SpeedProfile, Stretch};
pub use stepping::{Simulator, StepError, StepInputs, StepOutputs};
pub use summary::{Recorder, Summary, SummaryBuilder};

use eom::Model;
use statics::StaticSolution;
use trackride_terrain::Profile;
use vehicle::Vehicle;

/// A vehicle ready to run: validated, in static equilibrium, with its model and wheel path.
#[derive(Clone, Debug)]
pub struct Prepared {
    pub vehicle: Vehicle,
    pub statics: StaticSolution,
    pub model: Model,
    pub path: WheelPath,
}

impl Prepared {
    pub fn new(vehicle: Vehicle) -> Result<Prepared, StaticError> {
        let statics = statics::solve(&vehicle)?;
        let model = Model::new(&vehicle, &statics);
        let path = WheelPath::new(&vehicle, &statics);
        Ok(Prepared {
            vehicle,
            statics,
            model,
            path,
        })
    }

    /// Terrain length a run needs, m (the leading wheel's travel plus a margin).
    pub fn terrain_length_m(&self, speed_m_s: f64, duration_s: f64) -> f64 {
        self.terrain_length_for_course_m(speed_m_s * duration_s)
    }

    /// Terrain length a run needs whose leading wheel travels `course_m`, m.
    pub fn terrain_length_for_course_m(&self, course_m: f64) -> f64 {
        course_m + 10.0
    }

    /// First time at which every wheel is past the fade-in ramp: statistics start here.
    pub fn statistics_start_s(&self, ramp_m: f64, speed_m_s: f64) -> f64 {
        (ramp_m + self.path.wheelbase_m()) / speed_m_s
    }

    /// Run over an (enveloped) profile with the given settings; `observer` sees every sample.
    pub fn run(
        &self,
        profile: &Profile,
        params: &RunParameters,
        observer: &mut dyn Observer,
    ) -> Result<RunStats, SimulationError> {
        simulate::run(&self.model, &self.path, profile, params, observer)
    }

    /// Run and summarise: the Table-2 statistics after `stats_from_s`, and the driver's
    /// acceleration history there (m/s²) for the comfort analysis.
    pub fn run_summary(
        &self,
        profile: &Profile,
        params: &RunParameters,
        stats_from_s: f64,
        observer: &mut dyn Observer,
    ) -> Result<(Summary, Vec<f64>, RunStats), SimulationError> {
        let mut builder =
            SummaryBuilder::new(stats_from_s, self.vehicle.gravity_m_s2, self.vehicle.layout);
        let stats = self.run(profile, params, &mut (&mut builder, observer))?;
        let summary = builder.finish();
        Ok((summary, builder.into_driver_acc(), stats))
    }
}
