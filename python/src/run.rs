//! `simulate`: a scenario run through the command line's own path (the same loading,
//! overrides, run and `summary.json`), its time series kept in memory column by column, in
//! full precision, under the names of `timeseries.csv`.

use crate::failure::to_py;
use crate::sources;
use anyhow::{Result, anyhow};
use numpy::PyArray1;
use pyo3::prelude::*;
use std::path::PathBuf;
use std::time::Instant;
use trackride_core::{Observer, Sample};
use trackride_frontend::{Ready, RunOverrides, loading};
use trackride_scenario::{ModelKind, SeriesLayout};
use trackride_terrain::spec::EnvelopeKind;

/// Every sample's row of `layout`, stored by column.
struct SeriesRecorder {
    layout: SeriesLayout,
    row: Vec<f64>,
    columns: Vec<Vec<f64>>,
}

impl SeriesRecorder {
    fn new(layout: SeriesLayout, samples: usize) -> SeriesRecorder {
        let columns = (0..layout.len())
            .map(|_| Vec::with_capacity(samples))
            .collect();
        SeriesRecorder {
            row: Vec::with_capacity(layout.len()),
            layout,
            columns,
        }
    }
}

impl Observer for SeriesRecorder {
    fn observe(&mut self, s: &Sample<'_>) {
        self.row.clear();
        self.layout.push_row(s, &mut self.row);
        for (column, &x) in self.columns.iter_mut().zip(&self.row) {
            column.push(x);
        }
    }
}

/// What a finished run hands back.
struct Finished {
    summary_json: String,
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
    engine_s: f64,
}

fn envelope(name: &str) -> Result<EnvelopeKind> {
    match name {
        "none" => Ok(EnvelopeKind::None),
        "moving-average" => Ok(EnvelopeKind::MovingAverage),
        "disc" => Ok(EnvelopeKind::Disc),
        other => Err(anyhow!(
            "envelope: expected one of \"none\", \"moving-average\", \"disc\", got {other:?}"
        )),
    }
}

pub fn model(name: &str) -> Result<ModelKind> {
    match name {
        "paper" => Ok(ModelKind::Paper),
        "multibody" => Ok(ModelKind::Multibody),
        other => Err(anyhow!(
            "model: expected \"paper\" or \"multibody\", got {other:?}"
        )),
    }
}

/// The run options as the Python layer passes them.
pub struct Options {
    pub terrain_file: Option<String>,
    pub envelope: Option<String>,
    pub duration_s: Option<f64>,
    pub speed_kmh: Option<f64>,
    pub seed: Option<u64>,
    pub model: Option<String>,
    pub keep_series: bool,
}

fn run(
    scenario: trackride_frontend::Source,
    vehicle: Option<trackride_frontend::Source>,
    assignments: Vec<(String, String)>,
    o: Options,
) -> Result<Finished> {
    let t0 = Instant::now();
    let assignments = sources::assignments(assignments)?;
    let overrides = RunOverrides {
        terrain_file: o.terrain_file.map(PathBuf::from),
        envelope: o.envelope.as_deref().map(envelope).transpose()?,
        duration_s: o.duration_s,
        speed_kmh: o.speed_kmh,
        seed: o.seed,
        model: o.model.as_deref().map(model).transpose()?,
    };
    let loaded = loading::scenario_from(&scenario, vehicle.as_ref(), &assignments)?;
    let ready = Ready::load(&scenario.name(), loaded, &overrides, "the overrides")?;
    let sim = ready.build()?;
    let run = &sim.run;
    let layout =
        SeriesLayout::with_control(&run.prepared().vehicle, run.vehicle.controller.as_ref())
            .with_speed(!run.speed.is_constant());
    let names = layout.names().to_vec();
    let samples = if o.keep_series {
        (run.scenario.duration_s * run.scenario.output_rate_hz) as usize + 2
    } else {
        0
    };
    let mut recorder = o.keep_series.then(|| SeriesRecorder::new(layout, samples));
    let finished = sim.integrate(&mut recorder)?;
    let assessed = finished.assess();
    let document = sim.document(&assessed)?;
    trackride_scenario::finite::check(&document.value, "summary")
        .map_err(|e| anyhow!("summary: {e}"))?;
    let summary_json = serde_json::to_string_pretty(&document.value)?;
    Ok(Finished {
        summary_json,
        names,
        columns: recorder.map(|r| r.columns).unwrap_or_default(),
        engine_s: t0.elapsed().as_secs_f64(),
    })
}

/// Run a scenario: (summary.json text, column names, columns, seconds spent in the library).
#[pyfunction]
#[pyo3(signature = (scenario_path, scenario_json, vehicle_path, vehicle_json, assignments, terrain_file, envelope, duration_s, speed_kmh, seed, model, keep_series))]
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn simulate<'py>(
    py: Python<'py>,
    scenario_path: Option<String>,
    scenario_json: Option<String>,
    vehicle_path: Option<String>,
    vehicle_json: Option<String>,
    assignments: Vec<(String, String)>,
    terrain_file: Option<String>,
    envelope: Option<String>,
    duration_s: Option<f64>,
    speed_kmh: Option<f64>,
    seed: Option<u64>,
    model: Option<String>,
    keep_series: bool,
) -> PyResult<(String, Vec<String>, Vec<Bound<'py, PyArray1<f64>>>, f64)> {
    let (scenario, vehicle) =
        sources::scenario_and_vehicle(scenario_path, scenario_json, vehicle_path, vehicle_json)
            .map_err(to_py)?;
    let options = Options {
        terrain_file,
        envelope,
        duration_s,
        speed_kmh,
        seed,
        model,
        keep_series,
    };
    let f = py
        .detach(move || run(scenario, vehicle, assignments, options))
        .map_err(to_py)?;
    let columns = f
        .columns
        .into_iter()
        .map(|c| PyArray1::from_vec(py, c))
        .collect();
    Ok((f.summary_json, f.names, columns, f.engine_s))
}
