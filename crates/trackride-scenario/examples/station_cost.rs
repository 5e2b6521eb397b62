//! Cost of a run against the vehicle's station count: the same road, speed and duration (the
//! calibrated case A scenario) with fixed RK4 steps of 1 ms, so every vehicle makes the same
//! number of evaluations, for the paper's tank (7 stations a side) and the M113 (5), or the
//! vehicle files given. Statistics only, no files. For instruction counts run it under
//! callgrind (docs/PERFORMANCE.md, "Station count"):
//!
//! ```sh
//! cargo build --profile ci -p trackride-scenario --example station_cost
//! valgrind --tool=callgrind target/ci/examples/station_cost examples/paper-calibrated-a.toml
//! valgrind --tool=callgrind target/ci/examples/station_cost examples/m113-vehicle.toml
//! ```

use std::path::{Path, PathBuf};
use std::time::Instant;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{IntegratorChoice, SummaryBuilder};
use trackride_scenario::{ScenarioRun, ScenarioSpec};

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut files: Vec<PathBuf> = std::env::args().skip(1).map(PathBuf::from).collect();
    if files.is_empty() {
        files = vec![
            examples().join("paper-calibrated-a.toml"),
            examples().join("m113-vehicle.toml"),
        ];
    }
    let scenario_text = std::fs::read_to_string(examples().join("paper-calibrated-case-a.toml"))?;
    for file in files {
        let spec: ScenarioSpec = toml::from_str(&scenario_text)?;
        let mut scenario = spec.validate()?;
        scenario.integrator = IntegratorChoice::Rk4 { step_s: 1e-3 };
        let vehicle: VehicleSpec = toml::from_str(&std::fs::read_to_string(&file)?)?;
        let vehicle = vehicle
            .validate()
            .map_err(|e| format!("{}: {e}", file.display()))?;
        let stations = vehicle.stations.len();
        let run = ScenarioRun::new(scenario, vehicle, None)?;
        let p = run.prepared();
        let mut b = SummaryBuilder::statistics_only(
            run.statistics_from_s,
            p.vehicle.gravity_m_s2,
            p.vehicle.layout,
        );
        let t0 = Instant::now();
        let stats = p.run(&run.profiles.enveloped, &run.params, &mut b)?;
        let wall = t0.elapsed().as_secs_f64();
        let evaluations = stats.integrator.rhs_evaluations;
        println!(
            "{}: {stations} stations, {} s, rk4 1 ms: {evaluations} evaluations in {:.1} ms ({:.0} ns each), driver RMS {:.4} g",
            file.display(),
            run.params.duration_s,
            wall * 1e3,
            wall * 1e9 / evaluations as f64,
            b.finish().driver_acc_rms_g
        );
    }
    Ok(())
}
