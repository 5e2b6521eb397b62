//! Every shipped example file loads and validates, and the paper files hold exactly the
//! MODEL.md defaults.

mod common;

use common::examples;
use trackride_core::vehicle::{CASE_A_PRESSURES_BAR, CASE_B_PRESSURES_BAR, VehicleSpec};
use trackride_scenario::ScenarioSpec;

#[test]
fn every_example_vehicle_and_scenario_validates() {
    let mut n = 0;
    for entry in std::fs::read_dir(examples()).unwrap() {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().into_owned();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let table: toml::Table = toml::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
        if table.contains_key("hull") {
            let spec: VehicleSpec = toml::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            let v = spec.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
            trackride_core::statics::solve(&v).unwrap_or_else(|e| panic!("{name}: {e}"));
            n += 1;
        } else if table.contains_key("vehicle") {
            let spec: ScenarioSpec =
                toml::from_str(&text).unwrap_or_else(|e| panic!("{name}: {e}"));
            spec.validate().unwrap_or_else(|e| panic!("{name}: {e}"));
            assert!(
                path.parent().unwrap().join(&spec.vehicle).exists(),
                "{name}: vehicle {:?} missing",
                spec.vehicle
            );
            n += 1;
        }
    }
    assert!(n >= 8, "only {n} example files checked");
}

#[test]
fn paper_vehicle_files_hold_the_model_defaults() {
    for (file, pressures) in [
        ("paper-vehicle-a.toml", CASE_A_PRESSURES_BAR),
        ("paper-vehicle-b.toml", CASE_B_PRESSURES_BAR),
    ] {
        let text = std::fs::read_to_string(examples().join(file)).unwrap();
        let from_file = toml::from_str::<VehicleSpec>(&text)
            .unwrap()
            .validate()
            .unwrap();
        let mut expected = VehicleSpec::paper(pressures).validate().unwrap();
        expected.name = from_file.name.clone();
        assert_eq!(from_file, expected, "{file}");
    }
}

#[test]
fn paper_case_files_hold_the_model_defaults() {
    for file in ["paper-case-a.toml", "paper-case-b.toml"] {
        let text = std::fs::read_to_string(examples().join(file)).unwrap();
        let s = toml::from_str::<ScenarioSpec>(&text)
            .unwrap()
            .validate()
            .unwrap();
        assert!((s.speed_m_s - 35.0 / 3.6).abs() < 1e-12, "{file}");
        assert_eq!(s.duration_s, 40.0);
        let default_road = trackride_terrain::TerrainSpec::default()
            .validate()
            .unwrap();
        assert_eq!(
            format!("{:?}", s.terrain),
            format!("{default_road:?}"),
            "{file}: the road must be MODEL.md's default"
        );
    }
}
