//! The scenario's files as the FMU's resources, and the run read back from them: the
//! scenario (its file names rewritten to the resources' own), its vehicle, its measured
//! terrain and its speed profile, each checked as `trackride simulate` checks it. An error
//! names the resource file and the reason.

use std::path::{Path, PathBuf};
use trackride_core::vehicle::VehicleSpec;
use trackride_scenario::{ScenarioRun, ScenarioSpec, Speed};
use trackride_terrain::Roughness;

/// The scenario inside `resources/`.
pub const SCENARIO_FILE: &str = "scenario.toml";
/// Its vehicle.
pub const VEHICLE_FILE: &str = "vehicle.toml";
/// Its measured terrain (`terrain.file`), if it has one.
pub const TERRAIN_FILE: &str = "terrain.csv";
/// Its speed profile (`speed.file`), if it is in a file.
pub const SPEED_FILE: &str = "speed.csv";
/// The largest resource file read, bytes (a measured road of a few million samples).
pub const MAX_RESOURCE_BYTES: u64 = 1 << 30;

/// A resource that cannot be used: the file and why.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{}: {reason}", file.display())]
pub struct ResourceError {
    pub file: PathBuf,
    pub reason: String,
}

impl ResourceError {
    fn new(file: &Path, reason: impl Into<String>) -> Self {
        ResourceError {
            file: file.to_path_buf(),
            reason: reason.into(),
        }
    }
}

/// The files of a scenario, as the FMU carries them (name, contents).
#[derive(Clone, Debug, PartialEq)]
pub struct Resources {
    pub files: Vec<(&'static str, Vec<u8>)>,
}

impl Resources {
    /// From the scenario file's text and the contents of the files it names: the vehicle,
    /// the measured terrain and the speed profile (when it names them). The scenario's names
    /// of them become the resources' own.
    pub fn new(
        scenario_text: &str,
        vehicle: Vec<u8>,
        terrain_csv: Option<Vec<u8>>,
        speed_csv: Option<Vec<u8>>,
    ) -> Result<Resources, String> {
        let mut table: toml::Table = toml::from_str(scenario_text).map_err(|e| e.to_string())?;
        table.insert("vehicle".into(), VEHICLE_FILE.into());
        let mut files = vec![(VEHICLE_FILE, vehicle)];
        for (section, name, contents) in [
            ("terrain", TERRAIN_FILE, terrain_csv),
            ("speed", SPEED_FILE, speed_csv),
        ] {
            let Some(contents) = contents else { continue };
            let t = table
                .get_mut(section)
                .and_then(|t| t.as_table_mut())
                .filter(|t| t.contains_key("file"))
                .ok_or_else(|| format!("the scenario names no `{section}.file`"))?;
            t.insert("file".into(), name.into());
            files.push((name, contents));
        }
        let scenario = toml::to_string(&table).map_err(|e| e.to_string())?;
        files.insert(0, (SCENARIO_FILE, scenario.into_bytes()));
        Ok(Resources { files })
    }
}

fn read(path: &Path) -> Result<Vec<u8>, ResourceError> {
    let meta = std::fs::metadata(path).map_err(|e| ResourceError::new(path, e.to_string()))?;
    if !meta.is_file() {
        return Err(ResourceError::new(path, "not a regular file"));
    }
    if meta.len() > MAX_RESOURCE_BYTES {
        return Err(ResourceError::new(
            path,
            format!(
                "{} bytes, over the limit of {MAX_RESOURCE_BYTES}",
                meta.len()
            ),
        ));
    }
    std::fs::read(path).map_err(|e| ResourceError::new(path, e.to_string()))
}

fn text(path: &Path) -> Result<String, ResourceError> {
    String::from_utf8(read(path)?).map_err(|_| ResourceError::new(path, "not UTF-8 text"))
}

/// The run of the scenario in the resources directory `dir`, ready to step.
pub fn load_run(dir: &Path) -> Result<ScenarioRun, ResourceError> {
    let scenario_path = dir.join(SCENARIO_FILE);
    let spec: ScenarioSpec = toml::from_str(&text(&scenario_path)?)
        .map_err(|e| ResourceError::new(&scenario_path, e.message().to_string()))?;
    let mut scenario = spec
        .validate()
        .map_err(|e| ResourceError::new(&scenario_path, e.to_string()))?;
    let vehicle_path = dir.join(&scenario.vehicle);
    let vehicle = toml::from_str::<VehicleSpec>(&text(&vehicle_path)?)
        .map_err(|e| ResourceError::new(&vehicle_path, e.message().to_string()))?
        .validate()
        .map_err(|e| ResourceError::new(&vehicle_path, e.to_string()))?;
    let measured = match &scenario.terrain.roughness {
        Roughness::Measured { file, .. } => {
            let path = dir.join(file);
            let bytes = read(&path)?;
            let survey = trackride_terrain::measured::read_survey(bytes.as_slice())
                .map_err(|e| ResourceError::new(&path, e.to_string()))?;
            Some(survey.profile)
        }
        _ => None,
    };
    if let Speed::File { path, .. } = &scenario.speed {
        let path = dir.join(path);
        let profile = trackride_scenario::speed::read_csv(&text(&path)?)
            .map_err(|e| ResourceError::new(&path, e.to_string()))?;
        scenario
            .set_speed_profile(profile)
            .map_err(|e| ResourceError::new(&scenario_path, e.to_string()))?;
    }
    ScenarioRun::new(scenario, vehicle, measured.as_ref())
        .map_err(|e| ResourceError::new(&scenario_path, e.to_string()))
}
