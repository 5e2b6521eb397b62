//! Scenario and vehicle inputs as the Python layer passes them: a path, or the JSON text of a
//! dict with a file's contents; dotted-key assignments as (key, JSON text of the value).

use anyhow::{Result, anyhow};
use std::path::PathBuf;
use trackride_frontend::Source;
use trackride_study::ParamPath;

/// How a dict scenario and a dict vehicle are named in messages and in `summary.json`.
pub const SCENARIO_DICT: &str = "<scenario dict>";
pub const VEHICLE_DICT: &str = "<vehicle dict>";

/// A source from a path or the JSON text of a table (relative paths in a table start from the
/// working directory).
pub fn source(path: Option<String>, json: Option<String>, label: &str) -> Result<Source> {
    match (path, json) {
        (Some(p), None) => Ok(Source::File(PathBuf::from(p))),
        (None, Some(text)) => {
            let value: serde_json::Value =
                serde_json::from_str(&text).map_err(|e| anyhow!("{label}: {e}"))?;
            let table = match toml::Value::try_from(value) {
                Ok(toml::Value::Table(t)) => t,
                Ok(_) => return Err(anyhow!("{label}: must be a dict of the file's keys")),
                Err(e) => return Err(anyhow!("{label}: {e}")),
            };
            Ok(Source::Table {
                label: label.to_string(),
                table,
                dir: PathBuf::new(),
            })
        }
        _ => Err(anyhow!("{label}: give a path or a dict")),
    }
}

/// A scenario and, when either part is given, the vehicle that replaces the one it names.
pub fn scenario_and_vehicle(
    scenario_path: Option<String>,
    scenario_json: Option<String>,
    vehicle_path: Option<String>,
    vehicle_json: Option<String>,
) -> Result<(Source, Option<Source>)> {
    let scenario = source(scenario_path, scenario_json, SCENARIO_DICT)?;
    let vehicle = match (vehicle_path, vehicle_json) {
        (None, None) => None,
        (p, j) => Some(source(p, j, VEHICLE_DICT)?),
    };
    Ok((scenario, vehicle))
}

/// Parsed dotted-key assignments; an unknown path says which keys there are and the nearest.
pub fn assignments(pairs: Vec<(String, String)>) -> Result<Vec<(ParamPath, toml::Value)>> {
    pairs
        .into_iter()
        .map(|(key, json)| {
            let path = ParamPath::parse(&key).map_err(|e| anyhow!("override `{key}`: {e}"))?;
            let value: serde_json::Value =
                serde_json::from_str(&json).map_err(|e| anyhow!("override `{key}`: {e}"))?;
            let value = toml::Value::try_from(value)
                .map_err(|e| anyhow!("override `{key}`: not a value a file can hold: {e}"))?;
            Ok((path, value))
        })
        .collect()
}
