//! The settings a run may take over from its scenario file (the `simulate` flags, the Python
//! package's keyword arguments): each checked against the range of the key it replaces and
//! recorded in `summary.json` (`inputs.overrides`) under its flag, as given.

use crate::loading::Loaded;
use anyhow::{Result, anyhow};
use serde_json::{Map, Value, json};
use std::path::PathBuf;
use trackride_core::units::M_S_PER_KMH;
use trackride_scenario::ModelKind;
use trackride_scenario::spec::ranges;
use trackride_terrain::spec::{EnvelopeKind, EnvelopeSpec};

/// Overrides of a scenario's settings; `None` keeps the file's value.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RunOverrides {
    /// Drive over this measured profile (CSV: distance_m,left_m,right_m) instead.
    pub terrain_file: Option<PathBuf>,
    /// Wheel enveloping of this kind, with that kind's default parameters.
    pub envelope: Option<EnvelopeKind>,
    /// Simulated time, s.
    pub duration_s: Option<f64>,
    pub speed_kmh: Option<f64>,
    /// Terrain seed.
    pub seed: Option<u64>,
    pub model: Option<ModelKind>,
}

/// The name of a model as the flag and the scenario file spell it.
pub fn model_name(kind: ModelKind) -> &'static str {
    match kind {
        ModelKind::Paper => "paper",
        ModelKind::Multibody => "multibody",
    }
}

/// An override within the range of the scenario key it replaces.
fn in_range(flag: &str, range: trackride_terrain::Range, x: f64) -> Result<f64> {
    trackride_scenario::spec::in_range(flag, range, x)
        .map_err(|e| anyhow!("{}: {}", e.key, e.reason))
}

impl RunOverrides {
    /// The overrides given, by flag (`--duration`, `--speed-kmh`, …), each value as the
    /// command line takes it: the record in `summary.json`.
    pub fn flags(&self) -> Map<String, Value> {
        let mut m = Map::new();
        let mut put = |flag: &str, v: Option<String>| {
            if let Some(v) = v {
                m.insert(flag.into(), json!(v));
            }
        };
        put(
            "--terrain-file",
            self.terrain_file.as_ref().map(|p| p.display().to_string()),
        );
        put("--envelope", self.envelope.map(|e| e.name().to_string()));
        put("--duration", self.duration_s.map(|x| x.to_string()));
        put("--speed-kmh", self.speed_kmh.map(|x| x.to_string()));
        put("--seed", self.seed.map(|x| x.to_string()));
        put("--model", self.model.map(|m| model_name(m).to_string()));
        m
    }

    /// Set the overrides in the loaded scenario, each checked against its key's range (the
    /// terrain file is read later, by [`crate::simulation::Ready::load`]).
    pub fn apply(&self, l: &mut Loaded) -> Result<()> {
        let sc = &mut l.scenario;
        if let Some(d) = self.duration_s {
            sc.duration_s = in_range("--duration", ranges::DURATION_S, d)?;
        }
        if let Some(v) = self.speed_kmh {
            sc.set_constant_speed(in_range("--speed-kmh", ranges::SPEED_KMH, v)? * M_S_PER_KMH);
        }
        if let Some(m) = self.model {
            sc.model = m;
        }
        if let Some(seed) = self.seed {
            sc.terrain.seed = seed;
        }
        if let Some(kind) = self.envelope {
            let spec = EnvelopeSpec {
                kind: Some(kind),
                radius_m: None,
                pitch_m: None,
                window_m: None,
            };
            sc.terrain.envelope = spec
                .validate()
                .map_err(|e| anyhow!("--envelope: {}", e.reason))?;
        }
        Ok(())
    }
}
