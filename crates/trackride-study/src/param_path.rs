//! A parameter named by its dotted path in the scenario or vehicle TOML
//! (`speed_kmh`, `terrain.class`, `suspension.charging_pressure_bar`), and setting it in a
//! parsed file before that file is deserialised, so every key the files accept can be varied.

use crate::key_suggestion::nearest;
use serde::de::DeserializeOwned;
use std::fmt;
use std::sync::OnceLock;
use trackride_core::vehicle::VehicleSpec;
use trackride_scenario::ScenarioSpec;

/// Top-level keys of a scenario file (`ScenarioSpec`), read from the spec itself so that keys
/// added to it later are accepted here too.
pub fn scenario_keys() -> &'static [String] {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(spec_keys::<ScenarioSpec>)
}

/// Top-level keys of a vehicle file (`VehicleSpec`).
pub fn vehicle_keys() -> &'static [String] {
    static KEYS: OnceLock<Vec<String>> = OnceLock::new();
    KEYS.get_or_init(spec_keys::<VehicleSpec>)
}

/// The field names a `deny_unknown_fields` spec lists when it meets an unknown key.
fn spec_keys<T: DeserializeOwned>() -> Vec<String> {
    let message = match toml::from_str::<T>("__probe__ = 0") {
        Err(e) => e.message().to_string(),
        Ok(_) => String::new(),
    };
    let expected = message.split_once("expected").map_or("", |(_, rest)| rest);
    expected
        .split('`')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// Keys of `[terrain]` that exclude each other (MODEL.md §6): setting one removes the other, so
/// a study can vary `terrain.gd_n0_m3` over a base file that names a `class`.
const EXCLUSIVE: &[(&str, &str)] = &[("class", "gd_n0_m3"), ("variance_m2", "n00_cycles_per_m")];

/// Which file a path lives in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FileKind {
    Scenario,
    Vehicle,
}

/// A parsed parameter path: the file and the keys inside it.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct ParamPath {
    pub file: FileKind,
    pub keys: Vec<String>,
}

impl ParamPath {
    /// `scenario.` / `vehicle.` prefixes choose the file explicitly; otherwise the first key
    /// decides (`name` exists in both and needs a prefix; `vehicle` alone is the scenario's
    /// vehicle file).
    pub fn parse(text: &str) -> Result<ParamPath, String> {
        let keys: Vec<String> = text.split('.').map(|k| k.trim().to_string()).collect();
        if keys.iter().any(|k| k.is_empty()) {
            return Err(format!(
                "`{text}` has an empty key; write keys separated by single dots"
            ));
        }
        let (file, keys) = match keys[0].as_str() {
            "scenario" if keys.len() > 1 => (FileKind::Scenario, keys[1..].to_vec()),
            "vehicle" if keys.len() > 1 => (FileKind::Vehicle, keys[1..].to_vec()),
            "name" => {
                return Err(
                    "`name` is a key of both files: write `scenario.name` or `vehicle.name`".into(),
                );
            }
            first if has(scenario_keys(), first) => (FileKind::Scenario, keys),
            first if has(vehicle_keys(), first) => (FileKind::Vehicle, keys),
            first => {
                return Err(format!(
                    "unknown parameter path `{text}`: `{first}` is neither a scenario key ({}) nor a vehicle key ({}){}",
                    scenario_keys().join(", "),
                    vehicle_keys().join(", "),
                    nearest(
                        first,
                        scenario_keys()
                            .iter()
                            .chain(vehicle_keys())
                            .map(String::as_str)
                    )
                ));
            }
        };
        let top = match file {
            FileKind::Scenario => scenario_keys(),
            FileKind::Vehicle => vehicle_keys(),
        };
        if !has(top, &keys[0]) {
            return Err(format!(
                "unknown parameter path `{text}`: the {file} file has no key `{}`{}",
                keys[0],
                nearest(&keys[0], top.iter().map(String::as_str))
            ));
        }
        Ok(ParamPath { file, keys })
    }

    /// Set the value in `root` (the parsed file), creating missing tables on the way.
    pub fn set(&self, root: &mut toml::Table, value: toml::Value) -> Result<(), String> {
        let (leaf, parents) = self
            .keys
            .split_last()
            .expect("a parsed path has at least one key");
        let mut table = root;
        for (depth, key) in parents.iter().enumerate() {
            let entry = table
                .entry(key.clone())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            table = match entry {
                toml::Value::Table(t) => t,
                other => {
                    return Err(format!(
                        "`{}` is {} in the {} file, not a table, so `{self}` cannot be set",
                        self.keys[..=depth].join("."),
                        kind_name(other),
                        self.file
                    ));
                }
            };
        }
        if self.file == FileKind::Scenario && parents.len() == 1 && parents[0] == "terrain" {
            for (a, b) in EXCLUSIVE {
                let other = if leaf == a {
                    Some(b)
                } else if leaf == b {
                    Some(a)
                } else {
                    None
                };
                if let Some(other) = other {
                    table.remove(*other);
                }
            }
        }
        table.insert(leaf.clone(), value);
        Ok(())
    }
}

impl fmt::Display for FileKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            FileKind::Scenario => "scenario",
            FileKind::Vehicle => "vehicle",
        })
    }
}

impl fmt::Display for ParamPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let joined = self.keys.join(".");
        let ambiguous = self.keys.len() == 1 && self.keys[0] == "name"
            || (self.file == FileKind::Vehicle && has(scenario_keys(), &self.keys[0]));
        if ambiguous {
            write!(f, "{}.{joined}", self.file)
        } else {
            f.write_str(&joined)
        }
    }
}

fn has(keys: &[String], key: &str) -> bool {
    keys.iter().any(|k| k == key)
}

fn kind_name(v: &toml::Value) -> &'static str {
    match v {
        toml::Value::String(_) => "a string",
        toml::Value::Integer(_) => "an integer",
        toml::Value::Float(_) => "a number",
        toml::Value::Boolean(_) => "a boolean",
        toml::Value::Datetime(_) => "a date",
        toml::Value::Array(_) => "an array",
        toml::Value::Table(_) => "a table",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn top_level_keys_come_from_the_specs() {
        for k in [
            "name",
            "vehicle",
            "speed_kmh",
            "duration_s",
            "terrain",
            "integrator",
            "output",
        ] {
            assert!(has(scenario_keys(), k), "{k} in {:?}", scenario_keys());
        }
        for k in [
            "name",
            "hull",
            "stations",
            "suspension",
            "damper",
            "driver",
            "gravity_m_s2",
            "lift_off",
        ] {
            assert!(has(vehicle_keys(), k), "{k} in {:?}", vehicle_keys());
        }
    }

    #[test]
    fn paths_resolve_to_their_file() {
        assert_eq!(
            ParamPath::parse("speed_kmh").unwrap().file,
            FileKind::Scenario
        );
        assert_eq!(
            ParamPath::parse("terrain.class").unwrap().keys,
            vec!["terrain", "class"]
        );
        let p = ParamPath::parse("suspension.charging_pressure_bar").unwrap();
        assert_eq!(p.file, FileKind::Vehicle);
        let v = ParamPath::parse("vehicle.name").unwrap();
        assert_eq!(
            (v.file, v.keys.clone()),
            (FileKind::Vehicle, vec!["name".to_string()])
        );
        assert_eq!(
            ParamPath::parse("vehicle").unwrap().file,
            FileKind::Scenario
        );
        assert!(ParamPath::parse("name").unwrap_err().contains("both"));
        let e = ParamPath::parse("suspenion.x").unwrap_err();
        assert!(e.contains("unknown parameter path"), "{e}");
        assert!(e.contains("(did you mean `suspension`?)"), "{e}");
        let e = ParamPath::parse("vehicle.dampr.coefficient_n_s_per_m").unwrap_err();
        assert!(e.contains("(did you mean `damper`?)"), "{e}");
        assert!(ParamPath::parse("vehicle.speed_kmh").is_err());
        assert!(ParamPath::parse("terrain..class").is_err());
    }

    #[test]
    fn set_creates_tables_and_replaces_exclusive_keys() {
        let mut t: toml::Table =
            toml::from_str("speed_kmh = 35.0\n[terrain]\nclass = \"H\"\nvariance_m2 = 0.064\n")
                .unwrap();
        ParamPath::parse("terrain.gd_n0_m3")
            .unwrap()
            .set(&mut t, toml::Value::Float(4096e-6))
            .unwrap();
        ParamPath::parse("terrain.envelope.kind")
            .unwrap()
            .set(&mut t, "none".into())
            .unwrap();
        let terrain = t["terrain"].as_table().unwrap();
        assert!(!terrain.contains_key("class"));
        assert_eq!(terrain["gd_n0_m3"].as_float(), Some(4096e-6));
        assert_eq!(terrain["variance_m2"].as_float(), Some(0.064));
        assert_eq!(terrain["envelope"]["kind"].as_str(), Some("none"));
        let err = ParamPath::parse("speed_kmh.x")
            .unwrap()
            .set(&mut t, 1.into())
            .unwrap_err();
        assert!(err.contains("not a table"), "{err}");
    }
}
