//! A study can vary the scenario's `model`: the multibody reference and the paper's equations
//! both run, agree closely on a moderate road (they describe the same vehicle) and are not
//! the same computation.

mod common;

use trackride_study::{ProgressMode, Study, SweepOptions, read_file, sweep};

#[test]
fn paper_and_multibody_models_both_run_and_agree() {
    let tmp = tempfile::tempdir().unwrap();
    let body =
        "seeds = [1]\n[[parameter]]\npath = \"model\"\nvalues = [\"paper\", \"multibody\"]\n";
    let study = Study::load(&common::write_study(tmp.path(), body), &read_file).unwrap();
    let options = SweepOptions {
        threads: Some(2),
        stop_after_runs: None,
        progress: ProgressMode::Quiet,
        charts: false,
        shard: None,
    };
    let r = sweep(&study, &tmp.path().join("out"), &options).unwrap();
    assert_eq!(
        r.failed,
        0,
        "{:?}",
        r.rows.iter().map(|row| &row.error).collect::<Vec<_>>()
    );
    let rms: Vec<f64> = r
        .rows
        .iter()
        .map(|row| row.metrics["driver_acc_rms_g"].unwrap())
        .collect();
    assert!(rms[0] != rms[1], "the model switch changed nothing");
    assert!(
        (rms[1] / rms[0] - 1.0).abs() < 0.05,
        "paper {} g vs multibody {} g",
        rms[0],
        rms[1]
    );
}
