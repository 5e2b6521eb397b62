//! Every command works for a vehicle of any station count and unit kind: the M113-class
//! carrier (5 stations a side, torsion bars, rotary dampers) and the hypothetical 6-station
//! vehicle (torsion bars, asymmetric piston dampers at some stations) through `static`,
//! `simulate` (both equations, with charts), `terrain`, `modes`, `validate`, `sweep`,
//! `calibrate`, `ride-limit` and `bench`, with outputs sized to the vehicle; and a vehicle
//! with no equilibrium inside its travel fails with the station, the key to change and the file.

mod common;

use common::{examples, ok, trackride};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// A short copy of a shipped case (`duration_s` s) in `dir`, its vehicle named absolutely.
fn short_case(dir: &Path, case: &str, duration_s: f64) -> PathBuf {
    let text = std::fs::read_to_string(examples().join(case)).unwrap();
    let table: toml::Table = toml::from_str(&text).unwrap();
    let vehicle = examples().join(table["vehicle"].as_str().unwrap());
    let mut table = table;
    table.insert("vehicle".into(), vehicle.to_str().unwrap().into());
    table.insert("duration_s".into(), duration_s.into());
    let path = dir.join(case);
    std::fs::write(&path, toml::to_string(&table).unwrap()).unwrap();
    path
}

#[test]
fn the_m113_and_the_six_station_vehicle_run_through_every_command() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    for (case, vehicle, per_side) in [
        ("m113-case.toml", "m113-vehicle.toml", 5),
        (
            "hypothetical-ifv-case.toml",
            "hypothetical-ifv-vehicle.toml",
            6,
        ),
    ] {
        let n = 2 * per_side;
        let v = examples().join(vehicle);
        let v = v.to_str().unwrap();
        // static: one row per station, bar torques and no gas
        let st: Value = serde_json::from_str(&ok(&trackride(&["static", v, "--json"], d))).unwrap();
        let stations = st["stations"].as_array().unwrap();
        assert_eq!(stations.len(), n, "{vehicle}");
        assert!(stations.iter().all(|s| s["unit"] == "torsion-bar"
            && s["bar_torque_n_m"].as_f64().unwrap() > 0.0
            && s.get("gas_pressure_bar").is_none()));
        assert_eq!(stations[n - 1]["id"], format!("R{per_side}"));

        let sc = short_case(d, case, 6.0);
        let sc = sc.to_str().unwrap();
        for model in ["paper", "multibody"] {
            let out = d.join(format!("{case}-{model}"));
            let out_s = out.to_str().unwrap();
            ok(&trackride(
                &["simulate", sc, "--out", out_s, "--model", model, "--plots"],
                d,
            ));
            let csv = std::fs::read_to_string(out.join("timeseries.csv")).unwrap();
            let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
            let last = format!("R{per_side}");
            for col in [
                "arm_angle",
                "pad_force",
                "road",
                "bar_torque",
                "damper_power",
            ] {
                let count = header.iter().filter(|h| h.starts_with(col)).count();
                assert_eq!(count, n, "{vehicle}: {col} columns");
                assert!(
                    header
                        .iter()
                        .any(|h| h.starts_with(col) && h.contains(&last))
                );
            }
            assert!(!header.iter().any(|h| h.starts_with("gas_pressure")));
            let rows = csv.lines().count() - 1;
            assert_eq!(rows, 3001, "{vehicle}: 6 s at 500 Hz");
            let summary: Value =
                serde_json::from_str(&std::fs::read_to_string(out.join("summary.json")).unwrap())
                    .unwrap();
            assert_eq!(summary["stations"].as_array().unwrap().len(), n);
            assert!(summary["damper_power_mean_w"].as_f64().unwrap() > 0.0);
            assert!(out.join("driver_acc.png").exists(), "{vehicle}: charts");
        }
        ok(&trackride(
            &["terrain", sc, "--out", d.join("terrain").to_str().unwrap()],
            d,
        ));
        for model in ["paper", "multibody"] {
            let modes: Value = serde_json::from_str(&ok(&trackride(
                &["modes", v, "--json", "--model", model],
                d,
            )))
            .unwrap();
            let undamped = modes["undamped_modes"].as_array().unwrap();
            assert_eq!(
                undamped.len(),
                3 + n,
                "{vehicle} {model}: one mode a coordinate"
            );
        }
        let validation = ok(&trackride(
            &[
                "validate",
                sc,
                "--out",
                d.join("validate").to_str().unwrap(),
            ],
            d,
        ));
        assert!(validation.contains("hull bounce"), "{validation}");
        ok(&trackride(
            &[
                "bench",
                sc,
                "--duration",
                "4",
                "--repeats",
                "1",
                "--no-baseline",
            ],
            d,
        ));
    }

    // a sweep and a calibration over the M113 (long enough for the comfort analysis)
    let sc = short_case(d, "m113-case.toml", 10.0);
    let study = d.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "name = \"m113-speeds\"\nscenario = {:?}\nseeds = [1]\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [20.0, 30.0]\n",
            sc.to_str().unwrap()
        ),
    )
    .unwrap();
    let out = d.join("sweep");
    ok(&trackride(
        &[
            "sweep",
            study.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
            "--no-charts",
        ],
        d,
    ));
    let rows = std::fs::read_to_string(out.join("results.jsonl")).unwrap();
    assert_eq!(rows.lines().count(), 2);
    for row in rows.lines() {
        let row: Value = serde_json::from_str(row).unwrap();
        assert!(row["error"].is_null(), "{row}");
        assert_eq!(row["summary"]["stations"].as_array().unwrap().len(), 10);
    }
    let calibration = d.join("calibration.toml");
    std::fs::write(
        &calibration,
        format!(
            "name = \"m113-bars\"\nseeds = [1]\n[optimizer]\nmax_evaluations = 4\n[[case]]\nname = \"A\"\nscenario = {:?}\n[[parameter]]\npath = \"suspension.bar_rate_n_m_per_rad\"\nmin = 2.0e4\nmax = 4.0e4\ninitial = 2.5e4\nreason = \"test\"\n[[target]]\ncase = \"A\"\nmetric = \"driver_acc_rms_g\"\nvalue = 0.2\n",
            sc.to_str().unwrap()
        ),
    )
    .unwrap();
    let o = trackride(
        &[
            "calibrate",
            calibration.to_str().unwrap(),
            "--out",
            d.join("calibration").to_str().unwrap(),
        ],
        d,
    );
    ok(&o);
    let m113 = examples().join("m113-vehicle.toml");
    let limits = ok(&trackride(
        &[
            "ride-limit",
            m113.to_str().unwrap(),
            "--courses",
            "1in",
            "--obstacles",
            "6in",
            "--seeds",
            "1",
            "--statistics-s",
            "5",
            "--out",
            d.join("ride-limit").to_str().unwrap(),
        ],
        d,
    ));
    assert!(
        limits.contains("6 W") || limits.contains("km/h"),
        "{limits}"
    );
}

#[test]
fn a_bar_too_soft_to_carry_the_load_names_the_station_the_key_and_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(examples().join("m113-vehicle.toml")).unwrap();
    let soft = text.replacen(
        "bar_rate_n_m_per_rad = 2.5e4",
        "bar_rate_n_m_per_rad = 2.0e3",
        1,
    );
    assert_ne!(soft, text);
    let v = dir.path().join("soft.toml");
    std::fs::write(&v, soft).unwrap();
    let o = trackride(&["static", v.to_str().unwrap()], dir.path());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && !e.contains("panicked"), "{e}");
    for fragment in ["soft.toml", "bump stop", "bar_rate_n_m_per_rad", "L1"] {
        assert!(e.contains(fragment), "lacks `{fragment}`: {e}");
    }
}

/// A scenario's vehicle path may be absolute as well as relative to the scenario file, in a
/// run and in a sweep over that scenario.
#[test]
fn a_vehicle_path_may_be_absolute() {
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(examples().join("m113-case.toml")).unwrap();
    let absolute = examples().join("m113-vehicle.toml").canonicalize().unwrap();
    let moved = text.replacen(
        "vehicle = \"m113-vehicle.toml\"",
        &format!("vehicle = {:?}", absolute.to_str().unwrap()),
        1,
    );
    assert_ne!(moved, text);
    let scenario = dir.path().join("elsewhere.toml");
    std::fs::write(&scenario, moved).unwrap();
    let o = trackride(
        &[
            "simulate",
            scenario.to_str().unwrap(),
            "--duration",
            "6",
            "--out",
            "run",
        ],
        dir.path(),
    );
    ok(&o);
    let study = dir.path().join("study.toml");
    std::fs::write(
        &study,
        "name = \"abs\"\nscenario = \"elsewhere.toml\"\nseeds = [1]\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [20.0, 30.0]\n[[parameter]]\npath = \"duration_s\"\nvalues = [6.0]\n",
    )
    .unwrap();
    ok(&trackride(
        &["sweep", study.to_str().unwrap(), "--out", "sweep"],
        dir.path(),
    ));
}
