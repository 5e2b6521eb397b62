//! One run of a materialised case over one terrain seed, through the scenario crate's run
//! path (statics, the scenario's equations, terrain, summary and the driver's comfort report;
//! a run that produces a non-finite number fails, naming it).

use crate::inputs::Materialised;
use trackride_comfort::report::ComfortReport;
use trackride_core::{Observer, Summary};
use trackride_scenario::ScenarioRun;

pub use trackride_core::Ignore;

/// What a run gives.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub summary: Summary,
    /// None when the statistics window is too short for the report (it needs ≥ 4.4 s).
    pub comfort: Option<ComfortReport>,
    pub comfort_note: Option<String>,
    pub driver_acc_m_s2: Vec<f64>,
}

/// Run `m` over the terrain of `seed` (it replaces the scenario's seed). Errors are messages:
/// a failed run is a result of the study, not a reason to stop it.
pub fn run(m: &Materialised, seed: u64, observer: &mut dyn Observer) -> Result<RunOutput, String> {
    let mut scenario = m.scenario.clone();
    scenario.terrain.seed = seed;
    let run = ScenarioRun::new(scenario, m.vehicle.clone(), m.measured.as_deref())
        .map_err(|e| e.to_string())?;
    let out = run.run(observer).map_err(|e| e.to_string())?;
    let (comfort, comfort_note) = match out.comfort {
        Ok(r) => (Some(r), None),
        Err(e) => (None, Some(e)),
    };
    Ok(RunOutput {
        summary: out.summary,
        comfort,
        comfort_note,
        driver_acc_m_s2: out.driver_acc_m_s2,
    })
}
