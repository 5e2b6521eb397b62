//! From file names to validated library objects: the scenario, its vehicle, its measured
//! terrain. The paper's example files are built in, so `trackride simulate` (the calibrated
//! case A) and `trackride paper` run from any directory.

use crate::files::Input;
use anyhow::{Context, Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_core::Prepared;
use trackride_core::vehicle::{Vehicle, VehicleSpec};
use trackride_scenario::{Scenario, ScenarioSpec};
use trackride_terrain::measured::{Survey, SurveyGrid};
use trackride_terrain::{Profile, Roughness, TerrainProfiles};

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
    match trackride_study::read_file(path) {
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
    /// How the measured profile's file became its grid.
    pub measured_grid: Option<SurveyGrid>,
}

impl Loaded {
    /// Drive over the measured profile in `file` instead of the scenario's terrain, at the
    /// profile's own resolution.
    pub fn use_terrain_file(&mut self, file: &Path) -> Result<()> {
        let survey = measured_survey(file)?;
        self.measured = Some(survey.profile);
        self.measured_grid = Some(survey.grid);
        self.scenario.terrain.roughness = Roughness::Measured {
            file: file.to_path_buf(),
            resampled: false,
        };
        Ok(())
    }

    /// What the run's terrain is, for the outputs: the kind, the grid the run used and, for a
    /// measured profile, whether it was used as surveyed or resampled.
    pub fn terrain_description(&self, profiles: &TerrainProfiles) -> serde_json::Value {
        let t = &self.scenario.terrain;
        let spacing_m = profiles.raw.spacing_m();
        let mut d = serde_json::json!({ "kind": t.roughness.kind_name(), "spacing_m": spacing_m });
        if let Roughness::Measured { file, resampled } = &t.roughness {
            let survey = self
                .measured_grid
                .map(|g| format!("{g}; "))
                .unwrap_or_default();
            let how = if *resampled {
                format!("resampled onto the scenario's {spacing_m} m grid (terrain.spacing_m)")
            } else {
                format!("used at its own {spacing_m} m spacing")
            };
            d["file"] = serde_json::json!(file.display().to_string());
            d["measured"] = serde_json::json!(format!("{survey}{how}"));
        }
        d
    }
}

pub fn scenario(path: &Path) -> Result<Loaded> {
    let input = read_input(path)?;
    let spec: ScenarioSpec = input.parse_toml()?;
    let scenario = spec.validate().map_err(|e| input.spec_error(&e))?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let vehicle_path = dir.join(&scenario.vehicle);
    let (_, vehicle) = vehicle(&vehicle_path)
        .with_context(|| format!("in the vehicle named by {}", path.display()))?;
    let survey = match &scenario.terrain.roughness {
        Roughness::Measured { file, .. } => Some(measured_survey(&dir.join(file))?),
        _ => None,
    };
    let mut scenario = scenario;
    if let trackride_scenario::Speed::File { path: file, .. } = &scenario.speed {
        let profile = speed_profile(&dir.join(file))?;
        scenario
            .set_speed_profile(profile)
            .map_err(|e| input.spec_error(&e))?;
    }
    Ok(Loaded {
        scenario,
        vehicle_path,
        vehicle,
        measured_grid: survey.as_ref().map(|s| s.grid),
        measured: survey.map(|s| s.profile),
    })
}

/// A speed profile from CSV (`t_s,speed_kmh`; a regular file within
/// `input_file::MAX_CSV_BYTES`); an error names the file and the line.
pub fn speed_profile(path: &Path) -> Result<trackride_core::SpeedProfile> {
    let text =
        trackride_study::input_file::read_text(path, trackride_study::input_file::MAX_CSV_BYTES)
            .with_context(|| format!("cannot read the speed file {}", path.display()))?;
    trackride_scenario::speed::read_csv(&text)
        .map_err(|e| anyhow!("{}:{}: {}", path.display(), e.line, e.reason))
}

/// The texts of a scenario's files as `scenario` reads them (the built-in copies of the
/// shipped examples where the file is missing): the scenario, its vehicle, its measured
/// terrain and its speed profile, when it names them.
pub struct ScenarioFiles {
    pub scenario: String,
    pub vehicle: Vec<u8>,
    pub terrain: Option<Vec<u8>>,
    pub speed: Option<Vec<u8>>,
}

pub fn scenario_files(path: &Path, l: &Loaded) -> Result<ScenarioFiles> {
    let dir = path.parent().unwrap_or(Path::new(""));
    let read = |p: &Path| -> Result<Vec<u8>> {
        std::fs::read(p).with_context(|| format!("cannot read {}", p.display()))
    };
    let terrain = match &l.scenario.terrain.roughness {
        Roughness::Measured { file, .. } => Some(read(&dir.join(file))?),
        _ => None,
    };
    let speed = match &l.scenario.speed {
        trackride_scenario::Speed::File { path: file, .. } => Some(read(&dir.join(file))?),
        _ => None,
    };
    Ok(ScenarioFiles {
        scenario: read_input(path)?.text,
        vehicle: read_input(&l.vehicle_path)?.text.into_bytes(),
        terrain,
        speed,
    })
}

pub fn measured_profile(path: &Path) -> Result<Profile> {
    measured_survey(path).map(|s| s.profile)
}

/// A measured profile from CSV (a regular file within `input_file::MAX_CSV_BYTES`).
pub fn measured_survey(path: &Path) -> Result<Survey> {
    let f = trackride_study::input_file::open(path, trackride_study::input_file::MAX_CSV_BYTES)
        .with_context(|| format!("cannot read the terrain file {}", path.display()))?;
    trackride_terrain::measured::read_survey(f).map_err(|e| anyhow!("{}: {e}", path.display()))
}
