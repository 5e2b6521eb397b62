//! The cost of the step API (docs/PERFORMANCE.md, docs/COSIM.md): one simulated second of the
//! calibrated case A stepped from outside in 1 ms and in 10 ms communication steps, and the
//! a 6 s run by `ScenarioRun::integrate` for comparison (divide by 6). Run with
//! `cargo bench -p trackride-scenario --bench stepping` (or `--profile ci`).

use std::path::Path;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Ignore, StepInputs};
use trackride_scenario::{ScenarioRun, ScenarioSpec};

fn main() {
    divan::main();
}

fn calibrated_case_a(duration_s: f64) -> ScenarioRun {
    let examples = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let text = std::fs::read_to_string(examples.join("paper-calibrated-case-a.toml")).unwrap();
    let mut scenario = toml::from_str::<ScenarioSpec>(&text)
        .unwrap()
        .validate()
        .unwrap();
    scenario.duration_s = duration_s;
    let vehicle: VehicleSpec =
        toml::from_str(&std::fs::read_to_string(examples.join(&scenario.vehicle)).unwrap())
            .unwrap();
    ScenarioRun::new(scenario, vehicle.validate().unwrap(), None).unwrap()
}

/// One simulated second from t = 5 s (past the fade-in), in steps of `h`.
fn one_second(bencher: divan::Bencher, h: f64) {
    let run = calibrated_case_a(8.0);
    let speed = run.speed.initial_speed_m_s();
    let inputs = StepInputs {
        speed_m_s: speed,
        ground_m: None,
    };
    let steps = (1.0 / h).round() as usize;
    bencher
        .with_inputs(|| {
            let mut sim = run.simulator().unwrap();
            for _ in 0..(5.0 / h).round() as usize {
                sim.step(h, &inputs).unwrap();
            }
            sim
        })
        .bench_local_refs(|sim| {
            for _ in 0..steps {
                divan::black_box(sim.step(h, &inputs).unwrap().driver_acc_m_s2);
            }
        });
}

#[divan::bench(sample_count = 10)]
fn step_1_ms_one_simulated_second(bencher: divan::Bencher) {
    one_second(bencher, 1e-3);
}

#[divan::bench(sample_count = 10)]
fn step_10_ms_one_simulated_second(bencher: divan::Bencher) {
    one_second(bencher, 1e-2);
}

#[divan::bench(sample_count = 10)]
fn run_six_simulated_seconds(bencher: divan::Bencher) {
    let run = calibrated_case_a(6.0);
    bencher.bench_local(|| run.integrate(&mut Ignore).unwrap().stats.samples);
}
