//! One run of a materialised case over one terrain seed: statics, terrain, integration with
//! the scenario's equations (the paper's or the multibody reference), summary and the
//! driver's comfort report. A run that produces a non-finite number fails, naming it
//! (`finite`): no NaN or infinity reaches a result.

use crate::finite::{self, FiniteWatch};
use crate::inputs::Materialised;
use trackride_comfort::report::{ComfortReport, vertical_comfort};
use trackride_core::{Observer, Prepared, RunParameters, Sample, Summary, SummaryBuilder};

/// What a run gives.
#[derive(Clone, Debug)]
pub struct RunOutput {
    pub summary: Summary,
    /// None when the statistics window is too short for the report (it needs ≥ 4.4 s).
    pub comfort: Option<ComfortReport>,
    pub comfort_note: Option<String>,
    pub driver_acc_m_s2: Vec<f64>,
    pub prepared: Prepared,
}

/// An observer that ignores samples.
pub struct Ignore;

impl Observer for Ignore {
    fn observe(&mut self, _: &Sample<'_>) {}
}

/// Run `m` over the terrain of `seed` (it replaces the scenario's seed). Errors are messages:
/// a failed run is a result of the study, not a reason to stop it.
pub fn run(m: &Materialised, seed: u64, observer: &mut dyn Observer) -> Result<RunOutput, String> {
    let sc = &m.scenario;
    let prepared = Prepared::new(m.vehicle.clone()).map_err(|e| e.to_string())?;
    let mut terrain = sc.terrain.clone();
    terrain.seed = seed;
    let length = prepared.terrain_length_m(sc.speed_m_s, sc.duration_s);
    let profiles = terrain
        .build(length, m.measured.as_deref())
        .map_err(|e| format!("terrain: {e}"))?;
    let params = RunParameters {
        speed_m_s: sc.speed_m_s,
        duration_s: sc.duration_s,
        output_rate_hz: sc.output_rate_hz,
        integrator: sc.integrator,
    };
    let from_s = prepared.statistics_start_s(terrain.ramp_m, sc.speed_m_s);
    if from_s >= sc.duration_s {
        return Err(format!(
            "the run ends ({:.2} s) before every wheel is past the fade-in ramp ({from_s:.2} s): increase duration_s",
            sc.duration_s
        ));
    }
    let mut builder = SummaryBuilder::new(from_s, prepared.vehicle.gravity_m_s2);
    let mut watch = FiniteWatch::default();
    let mut observers = (&mut builder, (&mut watch, observer));
    trackride_validate::run::run_model(
        sc.model,
        &prepared,
        &profiles.enveloped,
        &params,
        &mut observers,
    )
    .map_err(|e| e.to_string())?;
    watch.check().map_err(|e| e.to_string())?;
    let summary = builder.finish();
    finite::check(&summary, "summary").map_err(|e| e.to_string())?;
    let driver_acc_m_s2 = builder.into_driver_acc();
    // a report with a non-finite number is no report: the note says why
    let (comfort, comfort_note) = match vertical_comfort(&driver_acc_m_s2, sc.output_rate_hz) {
        Ok(r) => match finite::check(&r, "comfort") {
            Ok(()) => (Some(r), None),
            Err(e) => (None, Some(e.to_string())),
        },
        Err(e) => (None, Some(e.to_string())),
    };
    Ok(RunOutput {
        summary,
        comfort,
        comfort_note,
        driver_acc_m_s2,
        prepared,
    })
}
