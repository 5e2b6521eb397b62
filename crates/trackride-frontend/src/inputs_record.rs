//! The effective inputs of a run as `summary.json` records them (`inputs`): the command-line
//! overrides as given, and the terrain, output rate and gravity the run actually used, so a
//! run can be told apart from another of the same scenario file and repeated.

use crate::loading::Loaded;
use serde_json::{Map, Value, json};
use std::f64::consts::PI;
use trackride_terrain::iso8608::Iso8608Class;
use trackride_terrain::{Envelope, ObstacleShape, ObstacleTracks, Roughness, Terrain, Tracks};

/// The `inputs` object: `overrides` maps each flag given to its value as typed.
pub fn describe(l: &Loaded, scenario_name: &str, overrides: Map<String, Value>) -> Value {
    let sc = &l.scenario;
    json!({
        "scenario_name": scenario_name,
        "vehicle_name": l.vehicle.name,
        "overrides": overrides,
        "terrain": terrain(&sc.terrain),
        "output_rate_hz": sc.output_rate_hz,
        "gravity_m_s2": l.vehicle.gravity_m_s2,
        "trackride_version": env!("CARGO_PKG_VERSION"),
    })
}

/// The terrain as validated: the roughness model's parameters, tracks, seed, grid, fade-in,
/// envelope and obstacles.
pub fn terrain(t: &Terrain) -> Value {
    let mut m = Map::new();
    m.insert("kind".into(), json!(t.roughness.kind_name()));
    match &t.roughness {
        Roughness::Flat => {}
        Roughness::ShapingFilter { gd_n0_m3, a_per_m } => {
            m.insert("gd_n0_m3".into(), json!(gd_n0_m3));
            m.insert("iso_class".into(), json!(class(*gd_n0_m3)));
            m.insert("n00_cycles_per_m".into(), json!(a_per_m / (2.0 * PI)));
        }
        Roughness::Harmonic {
            gd_n0_m3,
            waviness,
            n_min_cycles_per_m,
            n_max_cycles_per_m,
            components,
        } => {
            m.insert("gd_n0_m3".into(), json!(gd_n0_m3));
            m.insert("iso_class".into(), json!(class(*gd_n0_m3)));
            m.insert("waviness".into(), json!(waviness));
            m.insert("n_min_cycles_per_m".into(), json!(n_min_cycles_per_m));
            m.insert("n_max_cycles_per_m".into(), json!(n_max_cycles_per_m));
            m.insert("components".into(), json!(components));
        }
        Roughness::Measured { file, resampled } => {
            m.insert("file".into(), json!(file.display().to_string()));
            m.insert("resampled".into(), json!(resampled));
        }
    }
    match t.tracks {
        Tracks::Independent => m.insert("tracks".into(), json!("independent")),
        Tracks::Identical => m.insert("tracks".into(), json!("identical")),
        Tracks::Coherent { coherence } => {
            m.insert("coherence".into(), json!(coherence));
            m.insert("tracks".into(), json!("coherent"))
        }
    };
    m.insert("seed".into(), json!(t.seed));
    m.insert("spacing_m".into(), json!(t.spacing_m));
    m.insert("ramp_m".into(), json!(t.ramp_m));
    m.insert(
        "envelope".into(),
        match t.envelope {
            Envelope::None => json!({ "kind": "none" }),
            Envelope::MovingAverage { window_m } => {
                json!({ "kind": "moving-average", "window_m": window_m })
            }
            Envelope::Disc { radius_m, pitch_m } => {
                json!({ "kind": "disc", "radius_m": radius_m, "pitch_m": pitch_m })
            }
        },
    );
    let obstacles: Vec<Value> = t
        .obstacles
        .iter()
        .map(|o| {
            let mut v = match o.shape {
                ObstacleShape::HalfRound { height_m } => {
                    json!({ "kind": "half-round", "height_m": height_m })
                }
                ObstacleShape::Step { height_m } => json!({ "kind": "step", "height_m": height_m }),
                ObstacleShape::Trench { depth_m, width_m } => {
                    json!({ "kind": "trench", "depth_m": depth_m, "width_m": width_m })
                }
                ObstacleShape::Ramp { height_m, length_m } => {
                    json!({ "kind": "ramp", "height_m": height_m, "length_m": length_m })
                }
                ObstacleShape::Washboard {
                    amplitude_m,
                    wavelength_m,
                    cycles,
                } => json!({ "kind": "washboard", "amplitude_m": amplitude_m,
                             "wavelength_m": wavelength_m, "cycles": cycles }),
            };
            v["at_m"] = json!(o.at_m);
            v["tracks"] = json!(match o.tracks {
                ObstacleTracks::Both => "both",
                ObstacleTracks::Left => "left",
                ObstacleTracks::Right => "right",
            });
            v
        })
        .collect();
    m.insert("obstacles".into(), Value::Array(obstacles));
    Value::Object(m)
}

fn class(gd_n0_m3: f64) -> Option<String> {
    Iso8608Class::classify(gd_n0_m3).map(|c| c.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_terrain_record_gives_the_model_s_parameters() {
        let spec: trackride_terrain::spec::TerrainSpec = toml::from_str(
            "kind = \"shaping-filter\"\ngd_n0_m3 = 4096e-6\nn00_cycles_per_m = 0.01\ntracks = \"coherent\"\ncoherence = 0.3\nseed = 7\n[envelope]\nkind = \"none\"\n",
        )
        .unwrap();
        let t = spec.validate().unwrap();
        let v = terrain(&t);
        assert_eq!(v["kind"], "shaping-filter");
        assert_eq!(v["gd_n0_m3"], 4096e-6);
        assert_eq!(v["iso_class"], "E");
        assert!((v["n00_cycles_per_m"].as_f64().unwrap() - 0.01).abs() < 1e-15);
        assert_eq!(v["tracks"], "coherent");
        assert_eq!(v["coherence"], 0.3);
        assert_eq!(v["seed"], 7);
        assert_eq!(v["envelope"]["kind"], "none");
        assert_eq!(v["obstacles"], json!([]));
    }
}
