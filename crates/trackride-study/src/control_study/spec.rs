//! The control-study file as written in TOML (`examples/control-study-*.toml`).

use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::PathBuf;
use trackride_terrain::iso8608::Iso8608Class;

/// The passive vehicle against each listed law, over every road × speed, each over every seed.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ControlStudySpec {
    /// The study's name (default: the file's stem); it names `out/<name>`.
    #[serde(default)]
    pub name: String,
    /// Base scenario, relative to the study file; it names the vehicle.
    pub scenario: PathBuf,
    /// Forward speeds, km/h (set as `speed_kmh`).
    pub speeds_kmh: Vec<f64>,
    /// ISO 8608 road classes (set as `terrain.class`, replacing the scenario's level).
    pub roads: Vec<Iso8608Class>,
    /// Terrain seeds every case runs over; the tables give their mean and spread.
    pub seeds: Vec<u64>,
    /// Values set in every case before the study's own (dotted paths, as a sweep's; a table
    /// value replaces the whole table at its path).
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    /// The laws compared with the passive vehicle.
    #[serde(rename = "law")]
    pub laws: Vec<LawSpec>,
}

/// One law: its `[control]` table and, optionally, the tuning of some of its gains.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LawSpec {
    /// The law's name in tables, charts and file names (default: the law).
    #[serde(default)]
    pub label: Option<String>,
    /// The scenario's `[control]` table for this law (MODEL.md §10, docs/CONTROL.md).
    pub control: toml::Table,
    #[serde(default)]
    pub tune: Option<TuneSpec>,
}

/// Tune gains of the law within bounds: minimise the driver's a_w averaged over every case and
/// seed, with no more bump-stop contacts in total than the passive vehicle.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuneSpec {
    /// Most evaluations of the objective (each runs every case over every seed).
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    /// Edge of the starting simplex as a fraction of each bound interval.
    #[serde(default = "default_initial_step")]
    pub initial_step: f64,
    /// Stop when every vertex is within this fraction of the bound interval of the best.
    #[serde(default = "default_x_tolerance")]
    pub x_tolerance: f64,
    #[serde(rename = "parameter")]
    pub parameters: Vec<TuneParameterSpec>,
}

/// One tuned key of the law's `[control]` table and its bounds.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TuneParameterSpec {
    pub key: String,
    pub min: f64,
    pub max: f64,
    /// Search in ln(value): for gains spanning a wide range.
    #[serde(default)]
    pub log: bool,
    /// Start (default: the value in the law's table, else the middle of the bounds).
    #[serde(default)]
    pub initial: Option<f64>,
}

fn default_max_evaluations() -> usize {
    30
}
fn default_initial_step() -> f64 {
    0.25
}
fn default_x_tolerance() -> f64 {
    0.01
}
