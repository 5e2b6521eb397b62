//! From file names (or tables given in memory) to validated library objects: the scenario,
//! its vehicle, its measured terrain, with dotted-key assignments applied before the files are
//! read. The paper's example files are built in, so `trackride simulate` (the calibrated case
//! A) and `trackride paper` run from any directory.

use crate::input::{Input, suggestion};
use anyhow::{Context, Result, anyhow};
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};
use trackride_core::vehicle::{Vehicle, VehicleSpec};
use trackride_core::{Prepared, SpecError};
use trackride_scenario::{Scenario, ScenarioRun, ScenarioSpec, Speed};
use trackride_study::{FileKind, ParamPath, input_file};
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

/// A vehicle from a file or a table, with `assignments` (vehicle keys) set in it first.
pub fn vehicle_from(source: &Source, assignments: &[(ParamPath, toml::Value)]) -> Result<Vehicle> {
    let sets = of_file(assignments, FileKind::Vehicle);
    validated(source, &sets, |spec: VehicleSpec| spec.validate())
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

    /// The run of the scenario (the file `path`, for messages): its vehicle in equilibrium,
    /// its terrain built, ready to integrate or to step.
    pub fn run(&self, path: &Path) -> Result<ScenarioRun> {
        let prepared = prepare(&self.vehicle_path, self.vehicle.clone())?;
        ScenarioRun::from_prepared(self.scenario.clone(), prepared, self.measured.as_ref())
            .map_err(|e| anyhow!("{}: {e}", path.display()))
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

/// The files a scenario names, found where `scenario` looks for them: relative to the
/// scenario's directory (absolute names as they are).
pub struct NamedFiles {
    pub vehicle: PathBuf,
    /// The measured profile (`terrain.file`), if it names one.
    pub terrain: Option<PathBuf>,
    /// The speed profile (`speed.file`), if it names one.
    pub speed: Option<PathBuf>,
}

impl NamedFiles {
    /// The files `scenario`, read from a file in `dir`, names.
    pub fn of(dir: &Path, scenario: &Scenario) -> NamedFiles {
        NamedFiles {
            vehicle: dir.join(&scenario.vehicle),
            terrain: match &scenario.terrain.roughness {
                Roughness::Measured { file, .. } => Some(dir.join(file)),
                _ => None,
            },
            speed: match &scenario.speed {
                Speed::File { path, .. } => Some(dir.join(path)),
                _ => None,
            },
        }
    }
}

pub fn scenario(path: &Path) -> Result<Loaded> {
    scenario_from(&Source::File(path.to_path_buf()), None, &[])
}

/// Where a scenario or a vehicle comes from: a file (a missing `examples/paper-*.toml` is the
/// built-in copy), or a table given in memory, named `label` in messages, whose relative paths
/// are relative to `dir`.
#[derive(Clone, Debug)]
pub enum Source {
    File(PathBuf),
    Table {
        label: String,
        table: toml::Table,
        dir: PathBuf,
    },
}

impl Source {
    /// How messages and `summary.json` name it.
    pub fn name(&self) -> PathBuf {
        match self {
            Source::File(p) => p.clone(),
            Source::Table { label, .. } => PathBuf::from(label),
        }
    }

    /// The directory its relative paths start from.
    pub fn dir(&self) -> PathBuf {
        match self {
            Source::File(p) => p.parent().unwrap_or(Path::new("")).to_path_buf(),
            Source::Table { dir, .. } => dir.clone(),
        }
    }

    fn spec_error(&self, input: Option<&Input>, e: &SpecError) -> anyhow::Error {
        match input {
            Some(i) => i.spec_error(e),
            None => anyhow!("{}: {e}", self.name().display()),
        }
    }
}

/// The assignments to keys of `file`.
fn of_file(
    assignments: &[(ParamPath, toml::Value)],
    file: FileKind,
) -> Vec<&(ParamPath, toml::Value)> {
    assignments.iter().filter(|(p, _)| p.file == file).collect()
}

/// The document of `source` with `sets` applied, deserialised into `T`; an error names the
/// key (its dotted path), an unknown key gets a "did you mean".
fn parse_with<T: DeserializeOwned>(
    source: &Source,
    sets: &[&(ParamPath, toml::Value)],
) -> Result<(T, Option<Input>)> {
    let (mut table, input) = match source {
        Source::File(path) => {
            let input = read_input(path)?;
            (input.parse_toml::<toml::Table>()?, Some(input))
        }
        Source::Table { table, .. } => (table.clone(), None),
    };
    for (p, v) in sets {
        p.set(&mut table, v.clone())
            .map_err(|e| anyhow!("{}: {e}", source.name().display()))?;
    }
    // the path to the failing key, which a table (unlike a file's text) cannot point at
    let spec = serde_path_to_error::deserialize(toml::Value::Table(table)).map_err(
        |e: serde_path_to_error::Error<toml::de::Error>| {
            let message = e.inner().message().to_string();
            let key = e.path().to_string();
            let key = if key.is_empty() || key == "." {
                String::new()
            } else {
                format!("`{key}`: ")
            };
            anyhow!(
                "{}: {key}{message}{}",
                source.name().display(),
                suggestion(&message)
            )
        },
    )?;
    Ok((spec, input))
}

/// The document of `source` with `sets` applied, validated by `validate`. A file without
/// assignments is parsed from its text, so an error names its line and column.
fn validated<S: DeserializeOwned, T>(
    source: &Source,
    sets: &[&(ParamPath, toml::Value)],
    validate: impl FnOnce(S) -> Result<T, SpecError>,
) -> Result<T> {
    if let (Source::File(path), true) = (source, sets.is_empty()) {
        let input = read_input(path)?;
        return validate(input.parse_toml()?).map_err(|e| input.spec_error(&e));
    }
    let (spec, input) = parse_with(source, sets)?;
    validate(spec).map_err(|e| source.spec_error(input.as_ref(), &e))
}

/// A scenario with everything it refers to, loaded and validated: from `source`, its vehicle
/// from `vehicle` when given (else the file the scenario names, relative to it), with
/// `assignments` (scenario and vehicle keys by their dotted paths) set first.
pub fn scenario_from(
    source: &Source,
    vehicle: Option<&Source>,
    assignments: &[(ParamPath, toml::Value)],
) -> Result<Loaded> {
    let sets = of_file(assignments, FileKind::Scenario);
    let name = source.name();
    let mut scenario = validated(source, &sets, |spec: ScenarioSpec| spec.validate())?;
    let named = NamedFiles::of(&source.dir(), &scenario);
    let (vehicle_path, vehicle) = match vehicle {
        Some(v) => (v.name(), vehicle_from(v, assignments)?),
        None => {
            let v = vehicle_from(&Source::File(named.vehicle.clone()), assignments)
                .with_context(|| format!("in the vehicle named by {}", name.display()))?;
            (named.vehicle, v)
        }
    };
    let survey = named.terrain.as_deref().map(measured_survey).transpose()?;
    if let Some(file) = &named.speed {
        scenario
            .set_speed_profile(speed_profile(file)?)
            .map_err(|e| source.spec_error(None, &e))?;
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
    let text = input_file::read_text(path, input_file::MAX_CSV_BYTES)
        .with_context(|| format!("cannot read the speed file {}", path.display()))?;
    trackride_scenario::speed::read_csv(&text)
        .map_err(|e| anyhow!("{}:{}: {}", path.display(), e.line, e.reason))
}

/// The texts of a scenario's files as `scenario` reads them (where it finds them, within its
/// size limits, the built-in copies of the shipped examples where the file is missing): the
/// scenario, its vehicle, its measured terrain and its speed profile, when it names them.
pub struct ScenarioFiles {
    pub scenario: String,
    pub vehicle: Vec<u8>,
    pub terrain: Option<Vec<u8>>,
    pub speed: Option<Vec<u8>>,
}

pub fn scenario_files(path: &Path, l: &Loaded) -> Result<ScenarioFiles> {
    let named = NamedFiles::of(&Source::File(path.to_path_buf()).dir(), &l.scenario);
    let read = |p: &Path, what: &str| -> Result<Vec<u8>> {
        input_file::read_bytes(p, input_file::MAX_CSV_BYTES)
            .with_context(|| format!("cannot read the {what} file {}", p.display()))
    };
    let terrain = named.terrain.as_deref().map(|p| read(p, "terrain"));
    let speed = named.speed.as_deref().map(|p| read(p, "speed"));
    Ok(ScenarioFiles {
        scenario: read_input(path)?.text,
        vehicle: read_input(&l.vehicle_path)?.text.into_bytes(),
        terrain: terrain.transpose()?,
        speed: speed.transpose()?,
    })
}

pub fn measured_profile(path: &Path) -> Result<Profile> {
    measured_survey(path).map(|s| s.profile)
}

/// A measured profile from CSV (a regular file within `input_file::MAX_CSV_BYTES`).
pub fn measured_survey(path: &Path) -> Result<Survey> {
    let f = input_file::open(path, input_file::MAX_CSV_BYTES)
        .with_context(|| format!("cannot read the terrain file {}", path.display()))?;
    trackride_terrain::measured::read_survey(f).map_err(|e| anyhow!("{}: {e}", path.display()))
}
