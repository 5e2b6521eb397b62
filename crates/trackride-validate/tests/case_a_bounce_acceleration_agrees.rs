//! Case A (85/75 bar, 35 km/h, 40 s, independent tracks, disc enveloping) driven through
//! both formulations over the same terrain: the RMS bounce acceleration at the CG must agree
//! within 10 %. On MODEL.md's default class-H road the comparison is not meaningful (the tank
//! flies ~85 % of the time and the multibody hull, free to rotate exactly, somersaults for
//! some seeds; see docs/MULTIBODY.md §8), so it is made on moderate roads: the class-E level
//! (paper-like RMS values) and the class-G level (the level that matches the paper's 0.064 m²
//! over the ISO band), three seeds each, and on the shipped calibrated case A.

use trackride_core::IntegratorChoice;
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Prepared, RunParameters};
use trackride_terrain::TerrainSpec;
use trackride_validate::compare::{ComparisonParameters, compare};

fn rms_bounce(gd_n0_m3: f64, seed: u64) -> (f64, f64) {
    let v = VehicleSpec::default().validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    let spec: TerrainSpec = toml::from_str(&format!(
        "kind = \"shaping-filter\"\ngd_n0_m3 = {gd_n0_m3}\nn00_cycles_per_m = 0.064\nseed = {seed}\ntracks = \"independent\"\n[envelope]\nkind = \"disc\"\n"
    ))
    .unwrap();
    let terrain = spec.validate().unwrap();
    let speed = 35.0 / 3.6;
    let profiles = terrain
        .build(p.terrain_length_m(speed, 40.0), None)
        .unwrap();
    let params = RunParameters {
        speed_m_s: speed,
        duration_s: 40.0,
        output_rate_hz: 500.0,
        integrator: IntegratorChoice::dopri5(AdaptiveParameters {
            rtol: 1e-6,
            atol: 1e-6,
            max_step_s: 0.002,
            ..AdaptiveParameters::default()
        }),
    };
    let r = compare(
        &v,
        &profiles.enveloped,
        &params,
        p.statistics_start_s(terrain.ramp_m, speed),
        &ComparisonParameters::default(),
    )
    .unwrap();
    (
        r.paper.summary.bounce_acc_rms_m_s2,
        r.multibody.summary.bounce_acc_rms_m_s2,
    )
}

#[test]
fn rms_bounce_acceleration_agrees_within_10_percent_on_moderate_roads() {
    for gd in [4096e-6, 65536e-6] {
        for seed in 1..=3 {
            let (paper, multibody) = rms_bounce(gd, seed);
            let diff = multibody / paper - 1.0;
            println!(
                "G_d = {gd:e} m³, seed {seed}: paper {paper:.3} m/s², multibody {multibody:.3} m/s² ({:+.1} %)",
                100.0 * diff
            );
            assert!(
                diff.abs() < 0.10,
                "G_d {gd}, seed {seed}: paper {paper}, multibody {multibody}"
            );
        }
    }
}

/// The shipped calibrated case A (examples/paper-calibrated-case-a.toml: its vehicle, its
/// class E/F road with its cut-on, its integrator and output rate), as `trackride validate` runs it.
#[test]
fn shipped_calibrated_case_a_agrees_within_10_percent() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples");
    let read = |name: &str| std::fs::read_to_string(dir.join(name)).unwrap();
    let sc: trackride_scenario::ScenarioSpec =
        toml::from_str(&read("paper-calibrated-case-a.toml")).unwrap();
    let sc = sc.validate().unwrap();
    let vs: VehicleSpec = toml::from_str(&read(sc.vehicle.to_str().unwrap())).unwrap();
    let v = vs.validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    let profiles = sc
        .terrain
        .build(p.terrain_length_m(sc.speed_m_s, sc.duration_s), None)
        .unwrap();
    let params = RunParameters {
        speed_m_s: sc.speed_m_s,
        duration_s: sc.duration_s,
        output_rate_hz: sc.output_rate_hz,
        integrator: sc.integrator,
    };
    let from = p.statistics_start_s(sc.terrain.ramp_m, sc.speed_m_s);
    let r = compare(
        &v,
        &profiles.enveloped,
        &params,
        from,
        &ComparisonParameters::default(),
    )
    .unwrap();
    let (a, b) = (
        r.paper.summary.bounce_acc_rms_m_s2,
        r.multibody.summary.bounce_acc_rms_m_s2,
    );
    println!("calibrated case A: paper {a:.3} m/s², multibody {b:.3} m/s²");
    assert!((b / a - 1.0).abs() < 0.10, "paper {a}, multibody {b}");
    // and the hulls stayed upright: the comparison is meaningful
    assert!(r.multibody.max_abs_pitch_rad < 0.5 && r.multibody.max_abs_roll_rad < 0.5);
}
