//! The base files of a study (a scenario and the vehicle it names) kept as parsed TOML, and
//! the validated run they give once a case's parameters are set in them.

use crate::error::StudyError;
use crate::param_path::{FileKind, ParamPath};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use trackride_core::vehicle::{Vehicle, VehicleSpec};
use trackride_scenario::{Scenario, ScenarioSpec};
use trackride_terrain::{Profile, Roughness};

/// Reads a text file; the CLI passes one that falls back to built-in copies of the examples.
pub type Reader = dyn Fn(&Path) -> std::io::Result<String> + Sync;

/// A regular file of at most `input_file::MAX_TOML_BYTES`, as text.
pub fn read_file(path: &Path) -> std::io::Result<String> {
    crate::input_file::read_text(path, crate::input_file::MAX_TOML_BYTES)
}

/// A base scenario and the vehicle files it (or a case) names, parsed but not deserialised.
pub struct BaseInputs<'r> {
    pub scenario_path: PathBuf,
    scenario: toml::Table,
    vehicles: HashMap<PathBuf, toml::Table>,
    measured: HashMap<PathBuf, Arc<Profile>>,
    reader: &'r Reader,
}

/// One case's files after its parameters were applied, and the validated objects.
#[derive(Clone, Debug)]
pub struct Materialised {
    pub scenario_toml: toml::Table,
    pub vehicle_toml: toml::Table,
    /// The vehicle file the scenario names, resolved against the scenario's directory.
    pub vehicle_path: PathBuf,
    pub scenario: Scenario,
    pub vehicle: Vehicle,
    pub measured: Option<Arc<Profile>>,
}

impl Materialised {
    /// FNV-1a of both files as applied: two rows with the same key but another fingerprint
    /// come from changed base files.
    pub fn fingerprint(&self) -> String {
        let text = format!(
            "{}\n--\n{}",
            toml::to_string(&self.scenario_toml).unwrap_or_default(),
            toml::to_string(&self.vehicle_toml).unwrap_or_default()
        );
        fnv1a_hex(&text)
    }
}

/// The 64-bit FNV-1a hash of `text` as 16 hex digits: a stable fingerprint of a file's
/// contents, the same in every build and process.
pub(crate) fn fnv1a_hex(text: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

fn parse_table(path: &Path, text: &str) -> Result<toml::Table, StudyError> {
    text.parse::<toml::Table>().map_err(|e| StudyError::Parse {
        path: path.to_path_buf(),
        reason: e.to_string(),
    })
}

impl<'r> BaseInputs<'r> {
    pub fn load(scenario_path: &Path, reader: &'r Reader) -> Result<BaseInputs<'r>, StudyError> {
        let text = reader(scenario_path).map_err(|source| StudyError::Read {
            path: scenario_path.to_path_buf(),
            source,
        })?;
        let scenario = parse_table(scenario_path, &text)?;
        Ok(BaseInputs {
            scenario_path: scenario_path.to_path_buf(),
            scenario,
            vehicles: HashMap::new(),
            measured: HashMap::new(),
            reader,
        })
    }

    fn dir(&self) -> &Path {
        self.scenario_path.parent().unwrap_or(Path::new(""))
    }

    fn vehicle_table(&mut self, path: &Path) -> Result<toml::Table, StudyError> {
        if let Some(t) = self.vehicles.get(path) {
            return Ok(t.clone());
        }
        let text = (self.reader)(path).map_err(|source| StudyError::Read {
            path: path.to_path_buf(),
            source,
        })?;
        let t = parse_table(path, &text)?;
        self.vehicles.insert(path.to_path_buf(), t.clone());
        Ok(t)
    }

    fn measured_profile(&mut self, path: &Path) -> Result<Arc<Profile>, StudyError> {
        if let Some(p) = self.measured.get(path) {
            return Ok(p.clone());
        }
        let f =
            crate::input_file::open(path, crate::input_file::MAX_CSV_BYTES).map_err(|source| {
                StudyError::Read {
                    path: path.to_path_buf(),
                    source,
                }
            })?;
        let p =
            Arc::new(
                trackride_terrain::measured::read_csv(f).map_err(|e| StudyError::Parse {
                    path: path.to_path_buf(),
                    reason: e.to_string(),
                })?,
            );
        self.measured.insert(path.to_path_buf(), p.clone());
        Ok(p)
    }

    /// Apply `(path, value)` pairs in order and validate both files; `label` names the case in
    /// errors. Unknown keys and type mismatches are caught here by the specs' own serde rules.
    pub fn materialise(
        &mut self,
        label: &str,
        assignments: &[(ParamPath, toml::Value)],
    ) -> Result<Materialised, StudyError> {
        let case_err = |reason: String| StudyError::Case {
            case: label.to_string(),
            reason,
        };
        let mut scenario_toml = self.scenario.clone();
        for (p, v) in assignments
            .iter()
            .filter(|(p, _)| p.file == FileKind::Scenario)
        {
            p.set(&mut scenario_toml, v.clone()).map_err(case_err)?;
        }
        let spec: ScenarioSpec = toml::Value::Table(scenario_toml.clone())
            .try_into()
            .map_err(|e: toml::de::Error| {
                case_err(format!("{}: {}", self.scenario_path.display(), e.message()))
            })?;
        let scenario = spec
            .validate()
            .map_err(|e| case_err(format!("{}: {e}", self.scenario_path.display())))?;
        let vehicle_path = self.dir().join(&scenario.vehicle);
        let mut vehicle_toml = self.vehicle_table(&vehicle_path)?;
        for (p, v) in assignments
            .iter()
            .filter(|(p, _)| p.file == FileKind::Vehicle)
        {
            p.set(&mut vehicle_toml, v.clone()).map_err(case_err)?;
        }
        let vspec: VehicleSpec = toml::Value::Table(vehicle_toml.clone())
            .try_into()
            .map_err(|e: toml::de::Error| {
                case_err(format!("{}: {}", vehicle_path.display(), e.message()))
            })?;
        let vehicle = vspec
            .validate()
            .map_err(|e| case_err(format!("{}: {e}", vehicle_path.display())))?;
        let measured = match &scenario.terrain.roughness {
            Roughness::Measured { file, .. } => {
                Some(self.measured_profile(&self.dir().join(file))?)
            }
            _ => None,
        };
        Ok(Materialised {
            scenario_toml,
            vehicle_toml,
            vehicle_path,
            scenario,
            vehicle,
            measured,
        })
    }
}
