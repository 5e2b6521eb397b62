//! What the tests of this crate share: the repository and its examples, and small, fast
//! fixtures: the paper's vehicle on a class-E-level road (smooth, non-chaotic response), 6 s
//! runs with a 5 m fade-in, RK4 at 2 ms, output at 200 Hz.
#![allow(dead_code)] // each test binary uses a part of the fixtures

use std::path::{Path, PathBuf};

/// The workspace root.
pub fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The shipped examples.
pub fn examples() -> PathBuf {
    repo().join("examples")
}

pub fn vehicle_path() -> PathBuf {
    examples().join("paper-vehicle-a.toml")
}

pub fn scenario_text(duration_s: f64) -> String {
    format!(
        r#"name = "test"
vehicle = "{}"
speed_kmh = 35.0
duration_s = {duration_s:?}

[terrain]
kind = "shaping-filter"
gd_n0_m3 = 4096e-6
n00_cycles_per_m = 0.01
tracks = "independent"
seed = 1
ramp_m = 5.0

[integrator]
method = "rk4"
step_s = 0.002

[output]
rate_hz = 200.0
"#,
        vehicle_path().display()
    )
}

/// Writes `scenario.toml` and `study.toml` (with `study_body` after the scenario line) into
/// `dir`; returns the study's path.
pub fn write_study(dir: &Path, study_body: &str) -> PathBuf {
    std::fs::write(dir.join("scenario.toml"), scenario_text(6.0)).unwrap();
    let p = dir.join("study.toml");
    std::fs::write(
        &p,
        format!("name = \"test-study\"\nscenario = \"scenario.toml\"\n{study_body}"),
    )
    .unwrap();
    p
}

/// Two speeds × two damper values, two seeds: 8 runs.
pub const SMALL_STUDY: &str = r#"
seeds = [1, 2]
[[parameter]]
path = "speed_kmh"
values = [25.0, 35.0]
[[parameter]]
path = "damper.coefficient_n_s_per_m"
name = "damper"
range = { from = 3e5, to = 5e5, steps = 2 }
"#;
