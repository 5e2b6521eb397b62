//! The analyses beside a run: static equilibrium (`static --json`), linear modes (`modes
//! --json`), ride comfort of any record (`comfort --json`) and a scenario's terrain
//! (`terrain.csv`'s columns), each as the command line computes it.

use crate::failure::{input, to_py};
use crate::run::model;
use crate::sources;
use anyhow::{Result, anyhow};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use trackride_comfort::rotational::{RotationAxis, rotational_comfort};
use trackride_frontend::modes_document::{self, AllWheelsSpeed};
use trackride_frontend::{Source, loading, statics_document};
use trackride_terrain::Track;

fn json_text<T: serde::Serialize>(value: &T, what: &str) -> Result<String> {
    trackride_scenario::finite::check(value, what).map_err(|e| anyhow!("{what}: {e}"))?;
    Ok(serde_json::to_string(value)?)
}

fn vehicle_source(path: Option<String>, json: Option<String>) -> PyResult<Source> {
    sources::source(path, json, sources::VEHICLE_DICT).map_err(to_py)
}

/// The `static --json` document of a vehicle, as JSON text.
#[pyfunction]
#[pyo3(signature = (vehicle_path, vehicle_json, assignments))]
pub fn statics(
    py: Python<'_>,
    vehicle_path: Option<String>,
    vehicle_json: Option<String>,
    assignments: Vec<(String, String)>,
) -> PyResult<String> {
    let source = vehicle_source(vehicle_path, vehicle_json)?;
    py.detach(move || {
        let sets = sources::assignments(assignments)?;
        let vehicle = loading::vehicle_from(&source, &sets)?;
        let p = loading::prepare(&source.name(), vehicle)?;
        json_text(&statics_document::to_json(&p.vehicle, &p.statics), "static")
    })
    .map_err(to_py)
}

/// The `modes --json` document of a vehicle, as JSON text.
#[pyfunction]
#[pyo3(signature = (vehicle_path, vehicle_json, assignments, speed_kmh, model_name))]
pub fn modes(
    py: Python<'_>,
    vehicle_path: Option<String>,
    vehicle_json: Option<String>,
    assignments: Vec<(String, String)>,
    speed_kmh: f64,
    model_name: String,
) -> PyResult<String> {
    let source = vehicle_source(vehicle_path, vehicle_json)?;
    py.detach(move || {
        let sets = sources::assignments(assignments)?;
        let kind = model(&model_name)?;
        let vehicle = loading::vehicle_from(&source, &sets)?;
        let name = source.name();
        let p = loading::prepare(&name, vehicle)?;
        let speed = AllWheelsSpeed::from_kmh(speed_kmh).map_err(|e| anyhow!("speed_kmh: {e}"))?;
        let analysis = modes_document::analyse(&name, &p, kind, speed)?;
        json_text(&analysis.document(&name), "modes")
    })
    .map_err(to_py)
}

/// The `comfort --json` document of an acceleration record sampled at `rate_hz`: vertical
/// (m/s², ISO 2631-1 Wk, FDP, absorbed power) or pitch, roll, yaw (rad/s², We).
#[pyfunction]
#[pyo3(signature = (acc, rate_hz, signal, skip_s))]
pub fn comfort(
    py: Python<'_>,
    acc: PyReadonlyArray1<'_, f64>,
    rate_hz: f64,
    signal: String,
    skip_s: f64,
) -> PyResult<String> {
    let values = acc
        .as_slice()
        .map_err(|_| input("acc: the array is not contiguous: pass numpy.ascontiguousarray(acc)"))?
        .to_vec();
    py.detach(move || {
        if !(skip_s.is_finite() && skip_s >= 0.0) {
            return Err(anyhow!(
                "skip_s: must be a non-negative number, got {skip_s}"
            ));
        }
        if !(rate_hz.is_finite() && rate_hz > 0.0) {
            return Err(anyhow!("rate_hz: must be a positive number, got {rate_hz}"));
        }
        let skip = ((skip_s * rate_hz).round() as usize).min(values.len());
        let values = &values[skip..];
        let axis = match signal.as_str() {
            "vertical" => None,
            "pitch" => Some(RotationAxis::Pitch),
            "roll" => Some(RotationAxis::Roll),
            "yaw" => Some(RotationAxis::Yaw),
            other => {
                return Err(anyhow!(
                    "signal: expected \"vertical\", \"pitch\", \"roll\" or \"yaw\", got {other:?}"
                ));
            }
        };
        match axis {
            None => {
                let r = trackride_comfort::report::vertical_comfort(values, rate_hz)
                    .map_err(|e| anyhow!("acc: {e}"))?;
                json_text(&r, "comfort")
            }
            Some(axis) => {
                let r =
                    rotational_comfort(values, rate_hz, axis).map_err(|e| anyhow!("acc: {e}"))?;
                json_text(&r, "comfort")
            }
        }
    })
    .map_err(to_py)
}

/// A scenario's raw and enveloped profiles over `length_m` (default: what its run needs):
/// the grid spacing and the columns of `terrain.csv`.
#[pyfunction]
#[pyo3(signature = (scenario_path, scenario_json, vehicle_path, vehicle_json, assignments, length_m))]
#[allow(clippy::type_complexity)]
pub fn terrain<'py>(
    py: Python<'py>,
    scenario_path: Option<String>,
    scenario_json: Option<String>,
    vehicle_path: Option<String>,
    vehicle_json: Option<String>,
    assignments: Vec<(String, String)>,
    length_m: Option<f64>,
) -> PyResult<(f64, Vec<(&'static str, Bound<'py, PyArray1<f64>>)>)> {
    let (scenario, vehicle) =
        sources::scenario_and_vehicle(scenario_path, scenario_json, vehicle_path, vehicle_json)
            .map_err(to_py)?;
    let (spacing, columns) = py
        .detach(move || -> Result<(f64, Vec<(&'static str, Vec<f64>)>)> {
            let sets = sources::assignments(assignments)?;
            let l = loading::scenario_from(&scenario, vehicle.as_ref(), &sets)?;
            let sc = &l.scenario;
            let length = match length_m {
                Some(x) if x.is_finite() && x > 0.0 => x,
                Some(x) => return Err(anyhow!("length_m: must be a positive number, got {x}")),
                None => {
                    let prepared = loading::prepare(&l.vehicle_path, l.vehicle.clone())?;
                    prepared.terrain_length_m(sc.speed_m_s, sc.duration_s)
                }
            };
            let profiles = sc
                .terrain
                .build(length, l.measured.as_ref())
                .map_err(|e| anyhow!("{}: terrain: {e}", scenario.name().display()))?;
            let (raw, env) = (&profiles.raw, &profiles.enveloped);
            let spacing = raw.spacing_m();
            let distance: Vec<f64> = (0..raw.len()).map(|i| i as f64 * spacing).collect();
            Ok((
                spacing,
                vec![
                    ("distance_m", distance),
                    ("left_m", raw.track(Track::Left).to_vec()),
                    ("right_m", raw.track(Track::Right).to_vec()),
                    ("left_enveloped_m", env.track(Track::Left).to_vec()),
                    ("right_enveloped_m", env.track(Track::Right).to_vec()),
                ],
            ))
        })
        .map_err(to_py)?;
    Ok((
        spacing,
        columns
            .into_iter()
            .map(|(n, c)| (n, PyArray1::from_vec(py, c)))
            .collect(),
    ))
}
