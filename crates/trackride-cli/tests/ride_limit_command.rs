//! `trackride ride-limit` as a user meets it: a small run prints the documented JSON
//! (`absorbed_power_limit` of `{rms_in, speed_kmh}`, `obstacle_limit` of `{height_in,
//! speed_kmh}`), writes its CSV, JSON and charts, and bad arguments fail with a message that
//! names the flag, without a panic.

mod common;

use common::{fails_with, ok, trackride};

#[test]
fn a_small_study_prints_the_documented_json_and_writes_every_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("rl");
    let o = trackride(
        &[
            "ride-limit",
            "examples/paper-vehicle-a.toml",
            "--courses",
            "2in",
            "--obstacles",
            "254mm",
            "--seeds",
            "1",
            "--statistics-s",
            "4",
            "--scan-step-kmh",
            "15",
            "--tolerance-kmh",
            "2",
            "--json",
            "--out",
            out.to_str().unwrap(),
        ],
        dir.path(),
    );
    ok(&o);
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let ap = &v["absorbed_power_limit"][0];
    assert!((ap["rms_in"].as_f64().unwrap() - 2.0).abs() < 1e-12);
    let speed = ap["speed_kmh"]
        .as_f64()
        .expect("6 W is reached on a 2 in course");
    assert!((5.0..80.0).contains(&speed), "{speed}");
    let ob = &v["obstacle_limit"][0];
    assert!((ob["height_in"].as_f64().unwrap() - 10.0).abs() < 1e-12);
    assert!(ob["speed_kmh"].as_f64().is_some(), "{ob}");
    assert!(ob["shock"]["peak_filtered_driver_acc_g"].as_f64().unwrap() > 2.0);
    for f in [
        "absorbed-power-limit.csv",
        "obstacle-limit.csv",
        "ride-limit.json",
        "absorbed-power-limit.png",
        "obstacle-limit.png",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    let csv = std::fs::read_to_string(out.join("absorbed-power-limit.csv")).unwrap();
    assert_eq!(csv.lines().count(), 2, "{csv}");
}

#[test]
fn bad_arguments_name_the_flag() {
    let dir = tempfile::tempdir().unwrap();
    fails_with(
        &trackride(&["ride-limit", "--courses", "rough"], dir.path()),
        &["--courses"],
    );
    fails_with(
        &trackride(&["ride-limit", "--obstacles=-3in"], dir.path()),
        &["--obstacles"],
    );
    fails_with(
        &trackride(&["ride-limit", "--v-max-kmh", "2"], dir.path()),
        &["--v-max-kmh"],
    );
    fails_with(
        &trackride(&["ride-limit", "--seeds", "0"], dir.path()),
        &["--seeds"],
    );
    fails_with(
        &trackride(&["ride-limit", "--courses", "missing.csv"], dir.path()),
        &["missing.csv"],
    );
    assert!(
        !dir.path().join("out").exists(),
        "no output directory on failure"
    );
}
