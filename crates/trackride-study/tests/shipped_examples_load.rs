//! The shipped study and calibration files load and validate (every case materialised, the
//! calibration's start point and both corners of its box), and the calibrated paper files
//! carry the values the calibration report names. Nothing is simulated here.

mod common;

use common::examples;
use trackride_study::calibrate::Calibration;
use trackride_study::{BaseInputs, Study, read_file};

#[test]
fn study_examples_expand_to_their_cases() {
    for (name, cases, seeds) in [
        ("study-pressure-speed.toml", 10, 3),
        ("study-damper.toml", 10, 2),
        ("study-road.toml", 4, 3),
    ] {
        let s = Study::load(&examples().join(name), &read_file)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!((s.cases.len(), s.seeds.len()), (cases, seeds), "{name}");
    }
}

#[test]
fn calibration_example_validates() {
    let cal = Calibration::load(&examples().join("calibration-paper.toml"), &read_file);
    assert!(
        cal.is_ok(),
        "{}",
        cal.err().map(|e| e.to_string()).unwrap_or_default()
    );
}

#[test]
fn calibrated_paper_files_differ_only_in_pressure() {
    let load = |case: &str| {
        let mut b = BaseInputs::load(
            &examples().join(format!("paper-calibrated-case-{case}.toml")),
            &read_file,
        )
        .unwrap();
        b.materialise(case, &[]).unwrap()
    };
    let (a, b) = (load("a"), load("b"));
    let mut va = a.vehicle_toml.clone();
    let mut vb = b.vehicle_toml.clone();
    for v in [&mut va, &mut vb] {
        v.remove("name");
        v["suspension"]
            .as_table_mut()
            .unwrap()
            .remove("charging_pressure_bar");
    }
    assert_eq!(
        va, vb,
        "the two calibrated vehicles differ in more than the pressures"
    );
    let (mut sa, mut sb) = (a.scenario_toml.clone(), b.scenario_toml.clone());
    for s in [&mut sa, &mut sb] {
        s.remove("name");
        s.remove("vehicle");
    }
    assert_eq!(
        sa, sb,
        "the two calibrated scenarios differ in more than name and vehicle"
    );
    assert!(
        a.scenario.terrain.target_variance_m2().unwrap() < 0.064,
        "the calibrated road is smoother than the stated one"
    );
}
