//! From file names to validated library objects: the scenario, its vehicle, its measured
//! terrain. The paper's example files are built in, so `trackride simulate` (the calibrated
//! case A) and `trackride paper` run from any directory.

use crate::files::Input;
use anyhow::{Context, Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_core::vehicle::{Vehicle, VehicleSpec};
use trackride_core::{Prepared, Scenario, ScenarioSpec};
use trackride_terrain::Profile;

/// The built-in copies of the shipped paper examples, by file name.
const BUILT_IN: &[(&str, &str)] = &[
    (
        "paper-calibrated-case-a.toml",
        include_str!("../../../examples/paper-calibrated-case-a.toml"),
    ),
    (
        "paper-calibrated-case-b.toml",
        include_str!("../../../examples/paper-calibrated-case-b.toml"),
    ),
    (
        "paper-calibrated-a.toml",
        include_str!("../../../examples/paper-calibrated-a.toml"),
    ),
    (
        "paper-calibrated-b.toml",
        include_str!("../../../examples/paper-calibrated-b.toml"),
    ),
    (
        "paper-case-a.toml",
        include_str!("../../../examples/paper-case-a.toml"),
    ),
    (
        "paper-case-b.toml",
        include_str!("../../../examples/paper-case-b.toml"),
    ),
    (
        "paper-vehicle-a.toml",
        include_str!("../../../examples/paper-vehicle-a.toml"),
    ),
    (
        "paper-vehicle-b.toml",
        include_str!("../../../examples/paper-vehicle-b.toml"),
    ),
    (
        "calibration-paper.toml",
        include_str!("../../../examples/calibration-paper.toml"),
    ),
];

/// The scenario run when none is given: the paper's case A as its Table 2 reports it (the
/// calibrated road, docs/CALIBRATION.md).
pub const DEFAULT_SCENARIO: &str = "examples/paper-calibrated-case-a.toml";

/// The built-in copy of a shipped example with this path's file name.
fn built_in(path: &Path) -> Option<&'static str> {
    let name = path.file_name().and_then(|n| n.to_str())?;
    BUILT_IN.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// Read a file; a missing `examples/paper-*.toml` falls back to the built-in copy.
fn read_input(path: &Path) -> Result<Input> {
    if !path.exists()
        && let Some(text) = built_in(path)
    {
        return Ok(Input {
            path: path.to_path_buf(),
            text: text.to_string(),
        });
    }
    Input::read(path)
}

/// A file's text for the study library's reader, with the same fallback to the built-in
/// copies of the examples.
pub fn read_with_built_ins(path: &Path) -> std::io::Result<String> {
    match std::fs::read_to_string(path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
            built_in(path).map(str::to_string).ok_or(e)
        }
        other => other,
    }
}

pub fn vehicle(path: &Path) -> Result<(Input, Vehicle)> {
    let input = read_input(path)?;
    let spec: VehicleSpec = input.parse_toml()?;
    let vehicle = spec.validate().map_err(|e| input.spec_error(&e))?;
    Ok((input, vehicle))
}

pub fn prepare(path: &Path, vehicle: Vehicle) -> Result<Prepared> {
    Prepared::new(vehicle).map_err(|e| anyhow!("{}: {e}", path.display()))
}

/// A scenario with everything it refers to, loaded and validated.
pub struct Loaded {
    pub scenario: Scenario,
    pub vehicle_path: PathBuf,
    pub vehicle: Vehicle,
    pub measured: Option<Profile>,
}

pub fn scenario(path: &Path) -> Result<Loaded> {
    let input = read_input(path)?;
    let spec: ScenarioSpec = input.parse_toml()?;
    let scenario = spec.validate().map_err(|e| input.spec_error(&e))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let vehicle_path = dir.join(&scenario.vehicle);
    let (_, vehicle) = vehicle(&vehicle_path)
        .with_context(|| format!("in the vehicle named by {}", path.display()))?;
    let measured = match &scenario.terrain.roughness {
        trackride_terrain::Roughness::Measured { file } => Some(measured_profile(&dir.join(file))?),
        _ => None,
    };
    Ok(Loaded {
        scenario,
        vehicle_path,
        vehicle,
        measured,
    })
}

pub fn measured_profile(path: &Path) -> Result<Profile> {
    let f = std::fs::File::open(path)
        .with_context(|| format!("cannot read the terrain file {}", path.display()))?;
    trackride_terrain::measured::read_csv(f).map_err(|e| anyhow!("{}: {e}", path.display()))
}
