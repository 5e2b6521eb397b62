//! The paper's tank gives the results recorded in golden/paper-cases.json (a change of method
//! that moves them is measured in docs/PERFORMANCE.md and regenerates the file from
//! `trackride simulate` on the frozen copies): every summary value to 1e-9 relative, every
//! count exactly, on the paper's cases A
//! and B (the literal road, on which the tank flies), the calibrated cases A and B, and the
//! calibrated case A through the multibody equations. The scenario and vehicle files are
//! frozen copies in golden/, so that changes to the shipped examples do not move the check.

use serde_json::Value;
use std::path::Path;
use trackride_core::Ignore;
use trackride_core::vehicle::VehicleSpec;
use trackride_scenario::{ModelKind, ScenarioRun, ScenarioSpec};

fn golden() -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden")
}

fn run(file: &str, model: ModelKind) -> trackride_scenario::RunOutput {
    let read = |name: &str| std::fs::read_to_string(golden().join(name)).unwrap();
    let spec: ScenarioSpec = toml::from_str(&read(file)).unwrap();
    let mut scenario = spec.validate().unwrap();
    scenario.model = model;
    let vehicle: VehicleSpec = toml::from_str(&read(scenario.vehicle.to_str().unwrap())).unwrap();
    let run = ScenarioRun::new(scenario, vehicle.validate().unwrap(), None).unwrap();
    run.run(&mut Ignore).unwrap()
}

fn close(what: &str, got: f64, want: f64) {
    assert!(
        (got - want).abs() <= 1e-9 * want.abs(),
        "{what}: {got} now, {want} before"
    );
}

#[test]
fn the_paper_tank_gives_the_same_summaries_as_before() {
    let expected: Value =
        serde_json::from_str(&std::fs::read_to_string(golden().join("paper-cases.json")).unwrap())
            .unwrap();
    for (case, want) in expected.as_object().unwrap() {
        let (file, model) = match case.split_once(' ') {
            Some((file, "multibody")) => (file, ModelKind::Multibody),
            _ => (case.as_str(), ModelKind::Paper),
        };
        let out = run(&format!("{file}.toml"), model);
        let got = serde_json::to_value(&out.summary).unwrap();
        for (key, w) in want.as_object().unwrap() {
            match key.as_str() {
                "stations" => {
                    for (gs, ws) in got["stations"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .zip(w.as_array().unwrap())
                    {
                        for (k, wv) in ws.as_object().unwrap() {
                            let what = format!("{case} {} {k}", ws["station"]);
                            match wv {
                                Value::Number(n) if n.is_f64() => {
                                    close(&what, gs[k].as_f64().unwrap(), n.as_f64().unwrap())
                                }
                                _ => assert_eq!(&gs[k], wv, "{what}"),
                            }
                        }
                    }
                }
                "comfort" => {
                    let c = serde_json::to_value(out.comfort.as_ref().unwrap()).unwrap();
                    for (k, wv) in w.as_object().unwrap() {
                        close(
                            &format!("{case} comfort.{k}"),
                            c[k].as_f64().unwrap(),
                            wv.as_f64().unwrap(),
                        );
                    }
                }
                "samples" => assert_eq!(&got[key], w, "{case} samples"),
                _ => close(
                    &format!("{case} {key}"),
                    got[key].as_f64().unwrap(),
                    w.as_f64().unwrap(),
                ),
            }
        }
        assert_eq!(got["stations"].as_array().unwrap().len(), 14);
    }
}
