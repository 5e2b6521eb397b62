//! A sampling controller with the integrator's event-step control (`event_step_s`, as in
//! examples/paper-case-a.toml): the steps end at the controller's 1 kHz update times, which
//! lie a rounding error more or less than `event_step_s = 1e-3` s apart, and a step of that
//! length across a contact change is taken, not retried at the same length without end.

mod common;

use common::example;
use trackride_scenario::{ScenarioRun, ScenarioSpec};

#[test]
fn a_sampled_controller_runs_with_event_steps() {
    let mut t: toml::Table = example("paper-case-a.toml");
    t.insert("duration_s".into(), 2.0.into());
    let terrain = t["terrain"].as_table_mut().unwrap();
    terrain.insert("class".into(), "D".into());
    terrain.remove("variance_m2");
    terrain.insert("n00_cycles_per_m".into(), 0.01.into());
    terrain.insert("ramp_m".into(), 2.0.into());
    assert_eq!(t["integrator"]["event_step_s"].as_float(), Some(1e-3));
    t.insert(
        "control".into(),
        toml::Value::Table(
            toml::from_str(
                "law = \"skyhook\"\nc_sky_n_s_per_m = 6e4\nc_min_n_s_per_m = 1e4\n\
                 c_max_n_s_per_m = 6e4",
            )
            .unwrap(),
        ),
    );
    let spec: ScenarioSpec = t.try_into().unwrap();
    let sc = spec.validate().unwrap();
    let vehicle: trackride_core::vehicle::VehicleSpec = example(&sc.vehicle);
    let out = ScenarioRun::new(sc, vehicle.validate().unwrap(), None)
        .unwrap()
        .run(&mut trackride_core::Ignore)
        .unwrap();
    // one step and its 7 evaluations per 1 ms update, a few rejections besides
    let stats = out.stats.integrator;
    println!("{stats:?}");
    assert!(stats.steps >= 2000, "{stats:?}");
    assert!(stats.rhs_evaluations < 40_000, "{stats:?}");
}
