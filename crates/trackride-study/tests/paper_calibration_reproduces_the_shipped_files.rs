//! The shipped calibrated files are what `trackride calibrate examples/calibration-paper.toml`
//! writes: the fit, from the starting values in that file, ends at exactly the values the
//! files hold (every fitted key, bit for bit), and docs/CALIBRATION.md states its objective
//! and evaluation count. A change to the model that moves the fit fails here; regenerate the
//! files with that command (docs/CALIBRATION.md) and commit them with the change.

mod common;

use common::repo;
use std::path::Path;
use trackride_study::calibrate::Calibration;
use trackride_study::read_file;

fn table(path: &Path) -> toml::Table {
    std::fs::read_to_string(path).unwrap().parse().unwrap()
}

/// `a` and `b` with the keys that name things (not the model) taken out.
fn without_names(mut t: toml::Table) -> toml::Table {
    t.remove("name");
    t.remove("vehicle");
    t
}

#[test]
fn the_paper_calibration_ends_at_the_shipped_values() {
    let examples = repo().join("examples");
    let mut cal = Calibration::load(&examples.join("calibration-paper.toml"), &read_file).unwrap();
    let (report, fitted) = cal.run(&mut |_| {}).unwrap();
    for (case, stem) in fitted.iter().zip(["a", "b"]) {
        let scenario = table(&examples.join(format!("paper-calibrated-case-{stem}.toml")));
        let vehicle = table(&examples.join(format!("paper-calibrated-{stem}.toml")));
        assert_eq!(
            without_names(case.inputs.scenario_toml.clone()),
            without_names(scenario),
            "case {}: the fitted scenario differs from paper-calibrated-case-{stem}.toml\n{}",
            case.name,
            report.text()
        );
        assert_eq!(
            without_names(case.inputs.vehicle_toml.clone()),
            without_names(vehicle),
            "case {}: the fitted vehicle differs from paper-calibrated-{stem}.toml\n{}",
            case.name,
            report.text()
        );
    }
    let doc = std::fs::read_to_string(repo().join("docs/CALIBRATION.md")).unwrap();
    let stated = format!(
        "J = {:.3} after {} evaluations",
        report.objective, report.evaluations
    );
    assert!(
        doc.contains(&stated),
        "docs/CALIBRATION.md does not say `{stated}`"
    );
}
