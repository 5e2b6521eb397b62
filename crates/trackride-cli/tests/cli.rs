//! The command line as a user meets it: the paper's case runs out of the box with the
//! documented outputs, and bad input fails with a message naming the file, the key and the
//! reason, a non-zero exit, no panic and no partial output.

mod common;

use common::{examples, fails_with, ok, scenario, stderr, trackride};
use std::path::{Path, PathBuf};

fn vehicle_with(dir: &Path, from: &str, to: &str) -> PathBuf {
    let text = std::fs::read_to_string(examples().join("paper-vehicle-a.toml")).unwrap();
    assert!(
        text.contains(from),
        "fixture: `{from}` not in the vehicle file"
    );
    let p = dir.join("v.toml");
    std::fs::write(&p, text.replacen(from, to, 1)).unwrap();
    p
}

#[test]
fn simulate_runs_the_paper_case_and_writes_its_outputs() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &["simulate", "--duration", "8", "--out", "run", "--json"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "driver_acc_peak_g",
        "driver_acc_rms_g",
        "pitch_acc_peak",
        "pitch_acc_rms",
        "roll_acc_peak",
        "roll_acc_rms",
        "realtime_factor",
    ] {
        assert!(
            j[key].as_f64().is_some_and(|x| x.is_finite() && x > 0.0),
            "{key}: {}",
            j[key]
        );
    }
    assert!(j["comfort"]["aw_wk"].as_f64().unwrap() > 0.0);
    let csv = std::fs::read_to_string(tmp.path().join("run/timeseries.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    for col in [
        "t",
        "bounce",
        "pitch",
        "roll",
        "bounce_acc",
        "pitch_acc",
        "roll_acc",
        "driver_acc",
        "arm_angle_L1_rad",
        "pad_force_R7_n",
        "gas_pressure_L4_bar",
    ] {
        assert!(header.contains(&col), "missing column {col}");
    }
    assert_eq!(
        csv.lines().count(),
        1 + 8 * 500 + 1,
        "header + samples at 500 Hz from t = 0 to 8 s"
    );
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("run/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["driver_acc_rms_g"], j["driver_acc_rms_g"]);
}

#[test]
fn static_json_has_the_documented_keys() {
    let tmp = tempfile::tempdir().unwrap();
    let v = examples().join("paper-vehicle-b.toml");
    let o = trackride(&["static", v.to_str().unwrap(), "--json"], tmp.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let st = j["stations"].as_array().unwrap();
    assert_eq!(st.len(), 14);
    assert_eq!(st[0]["side"], "left");
    assert_eq!(st[13]["side"], "right");
    assert_eq!(st[13]["station"], 7);
    for s in st {
        assert!(s["arm_angle_deg"].as_f64().unwrap() > 30.0);
        assert!(s["wheel_load_n"].as_f64().unwrap() > 0.0);
        assert!(s["gas_pressure_bar"].as_f64().unwrap() > 100.0);
        assert_eq!(s["topped_out"], false);
    }
    assert!(j["hull"]["pitch_deg"].is_f64() && j["hull"]["roll_deg"].is_f64());
}

#[test]
fn malformed_toml_names_file_and_line() {
    let tmp = tempfile::tempdir().unwrap();
    let v = vehicle_with(tmp.path(), "mass_kg = 50200.0", "mass_kg = = 50200.0");
    let o = trackride(&["static", v.to_str().unwrap()], tmp.path());
    fails_with(&o, &["v.toml:12:11", "expected"]);
}

#[test]
fn a_typo_in_a_key_suggests_the_right_one() {
    let tmp = tempfile::tempdir().unwrap();
    let v = vehicle_with(tmp.path(), "mass_kg = 50200.0", "mas_kg = 50200.0");
    let o = trackride(&["static", v.to_str().unwrap()], tmp.path());
    fails_with(
        &o,
        &["v.toml", "unknown field `mas_kg`", "did you mean `mass_kg`"],
    );
}

#[test]
fn a_negative_mass_names_the_key_and_station() {
    let tmp = tempfile::tempdir().unwrap();
    let v = vehicle_with(
        tmp.path(),
        "unsprung_mass_kg = 400.0",
        "unsprung_mass_kg = { left = [400, 400, -400, 400, 400, 400, 400], right = [400, 400, 400, 400, 400, 400, 400] }",
    );
    let o = trackride(&["static", v.to_str().unwrap()], tmp.path());
    fails_with(
        &o,
        &[
            "v.toml",
            "stations.unsprung_mass_kg",
            "L3",
            "plausible range",
        ],
    );
    // the same error through a scenario leaves no output behind
    let s = scenario(tmp.path(), &v, "");
    let o = trackride(&["simulate", s.to_str().unwrap(), "--out", "o"], tmp.path());
    fails_with(&o, &["stations.unsprung_mass_kg"]);
    assert!(!tmp.path().join("o").exists());
}

#[test]
fn a_bad_scenario_value_and_a_wrong_list_length_are_named() {
    let tmp = tempfile::tempdir().unwrap();
    let s = scenario(
        tmp.path(),
        &examples().join("paper-vehicle-a.toml"),
        "speed_kmh = -5\n",
    );
    fails_with(
        &trackride(&["simulate", s.to_str().unwrap()], tmp.path()),
        &["s.toml", "speed_kmh", "plausible range 0.5 to 150 km/h"],
    );
    let v = vehicle_with(
        tmp.path(),
        "[85.0, 85.0, 75.0, 75.0, 75.0, 85.0, 85.0]",
        "[85.0, 85.0, 75.0, 75.0, 75.0, 85.0]",
    );
    fails_with(
        &trackride(&["static", v.to_str().unwrap()], tmp.path()),
        &["v.toml", "6 values", "has 7"],
    );
}

#[test]
fn a_non_numeric_terrain_cell_names_line_and_column_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let csv = tmp.path().join("road.csv");
    std::fs::write(
        &csv,
        "distance_m,left_m,right_m\n0,0,0\n1,0.01,abc\n2,0,0\n",
    )
    .unwrap();
    let o = trackride(
        &[
            "simulate",
            "--terrain-file",
            csv.to_str().unwrap(),
            "--out",
            "o",
        ],
        tmp.path(),
    );
    fails_with(&o, &["road.csv", "line 3", "right_m"]);
    assert!(!tmp.path().join("o").exists());
}

#[test]
fn a_missing_file_is_named() {
    let tmp = tempfile::tempdir().unwrap();
    fails_with(
        &trackride(&["static", "nope.toml"], tmp.path()),
        &["cannot read nope.toml"],
    );
    fails_with(
        &trackride(&["simulate", "nope.toml"], tmp.path()),
        &["cannot read nope.toml"],
    );
    fails_with(
        &trackride(&["comfort", "nope.csv", "--column", "a"], tmp.path()),
        &["nope.csv"],
    );
}

#[test]
fn a_numerical_failure_names_time_and_station_and_leaves_no_partial_output() {
    // fixed-step RK4 at 2 ms on the paper's rough road: a bump-stop impact overshoots the gas
    // spring's singularity and the run must stop cleanly, saying when and where
    let tmp = tempfile::tempdir().unwrap();
    let s = scenario(
        tmp.path(),
        &examples().join("paper-vehicle-a.toml"),
        "duration_s = 10\n[integrator]\nmethod = \"rk4\"\nstep_s = 0.002\n",
    );
    let o = trackride(&["simulate", s.to_str().unwrap(), "--out", "o"], tmp.path());
    fails_with(
        &o,
        &[
            "simulation failed at t = ",
            "station R1",
            "exhausted the gas",
        ],
    );
    assert!(
        !tmp.path().join("o").exists(),
        "the output directory must not be left behind"
    );
}

#[test]
fn comfort_reads_a_csv_and_rejects_non_uniform_time() {
    let tmp = tempfile::tempdir().unwrap();
    let good = tmp.path().join("a.csv");
    let mut text = String::from("t,az\n");
    for i in 0..5000 {
        let t = i as f64 / 500.0;
        text += &format!("{t},{}\n", (2.0 * std::f64::consts::PI * 4.0 * t).sin());
    }
    std::fs::write(&good, &text).unwrap();
    let o = trackride(
        &[
            "comfort",
            good.to_str().unwrap(),
            "--column",
            "az",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    for key in [
        "aw_wk",
        "vdv",
        "mtvv",
        "crest_factor",
        "comfort",
        "fdp_exposure_hours",
        "fdp_limiting_band_hz",
        "absorbed_power_w",
        "third_octave",
    ] {
        assert!(!j[key].is_null(), "missing {key}");
    }
    let bad = tmp.path().join("b.csv");
    std::fs::write(&bad, text.replacen("\n0.01,", "\n0.0105,", 1)).unwrap();
    fails_with(
        &trackride(
            &["comfort", bad.to_str().unwrap(), "--column", "az"],
            tmp.path(),
        ),
        &["b.csv"],
    );
    fails_with(
        &trackride(
            &["comfort", good.to_str().unwrap(), "--column", "ay"],
            tmp.path(),
        ),
        &["ay"],
    );
}

#[test]
fn simulate_plots_and_plot_draw_the_charts() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &["simulate", "--duration", "8", "--out", "run", "--plots"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = trackride(
        &["plot", "run/timeseries.csv", "--out", "again"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    for dir in ["run", "again"] {
        for chart in ["displacement", "driver_acc", "psd", "fdp"] {
            let png = std::fs::read(tmp.path().join(dir).join(format!("{chart}.png"))).unwrap();
            assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{dir}/{chart}.png");
            let svg =
                std::fs::read_to_string(tmp.path().join(dir).join(format!("{chart}.svg"))).unwrap();
            assert!(svg.contains("<svg"), "{dir}/{chart}.svg");
        }
    }
    let fdp = std::fs::read_to_string(tmp.path().join("run/fdp.svg")).unwrap();
    assert!(
        fdp.contains("FDP exposure"),
        "the FDP chart states its verdict"
    );
    fails_with(
        &trackride(&["plot", "run/summary.json"], tmp.path()),
        &["summary.json"],
    );
}

#[test]
fn plot_draws_the_speed_and_pitch_of_a_run_whose_speed_varies() {
    let tmp = tempfile::tempdir().unwrap();
    let braking = examples().join("paper-braking.toml");
    ok(&trackride(
        &[
            "simulate",
            braking.to_str().unwrap(),
            "--units-row",
            "--out",
            "run",
        ],
        tmp.path(),
    ));
    let printed = ok(&trackride(
        &["plot", "run/timeseries.csv", "--out", "again"],
        tmp.path(),
    ));
    for chart in ["displacement", "fdp", "speed", "pitch"] {
        assert!(printed.contains(&format!("{chart}.png")), "{printed}");
        let svg =
            std::fs::read_to_string(tmp.path().join("again").join(format!("{chart}.svg"))).unwrap();
        assert!(svg.contains("<svg"), "{chart}.svg");
    }
    let speed = std::fs::read_to_string(tmp.path().join("again/speed.svg")).unwrap();
    assert!(speed.contains("forward speed"), "the speed chart");
    // a run at constant speed has no speed column and no speed chart
    ok(&trackride(
        &["simulate", "--duration", "8", "--out", "flat"],
        tmp.path(),
    ));
    ok(&trackride(&["plot", "flat/timeseries.csv"], tmp.path()));
    assert!(!tmp.path().join("flat/speed.png").exists());
    assert!(tmp.path().join("flat/fdp.png").exists());
}

#[test]
fn simulate_report_and_report_of_the_run_make_the_same_page() {
    let tmp = tempfile::tempdir().unwrap();
    ok(&trackride(
        &["simulate", "--duration", "8", "--report", "--out", "run"],
        tmp.path(),
    ));
    let page = tmp.path().join("run/report.html");
    let made_by_simulate = std::fs::read(&page).unwrap();
    std::fs::remove_file(&page).unwrap();
    ok(&trackride(&["report", "run"], tmp.path()));
    let made_by_report = std::fs::read(&page).unwrap();
    assert!(
        made_by_simulate == made_by_report,
        "the page of `simulate --report` differs from `report` of its directory"
    );
    assert!(String::from_utf8_lossy(&made_by_report).contains("run/summary.json"));
}

#[test]
fn fmu_packs_the_scenario_with_the_files_it_names() {
    let tmp = tempfile::tempdir().unwrap();
    let (case, data) = (tmp.path().join("case"), tmp.path().join("data"));
    std::fs::create_dir_all(&case).unwrap();
    std::fs::create_dir_all(&data).unwrap();
    std::fs::copy(examples().join("road-survey.csv"), data.join("road.csv")).unwrap();
    std::fs::write(data.join("speed.csv"), "t_s,speed_kmh\n0,30\n6,20\n10,20\n").unwrap();
    let vehicle = examples().join("paper-vehicle-a.toml");
    let s = case.join("s.toml");
    let text = |terrain: &str| {
        format!(
            "vehicle = {:?}\nduration_s = 10.0\n[speed]\nfile = \"../data/speed.csv\"\n\
             [terrain]\nkind = \"measured\"\nfile = {terrain:?}\nramp_m = 10.0\n",
            vehicle.to_str().unwrap()
        )
    };
    std::fs::write(&s, text("../data/road.csv")).unwrap();
    // any file stands in for the shared library: it is packed, not loaded
    let library = data.join("library.so");
    std::fs::write(&library, b"library").unwrap();
    let (scenario, library) = (s.to_str().unwrap(), library.to_str().unwrap());
    let pack = |out: &str| {
        let args = ["fmu", scenario, "--out", out, "--library", library];
        trackride(&args, tmp.path())
    };
    let o = pack("s.fmu");
    assert!(o.status.success(), "{}", stderr(&o));
    let fmu = std::fs::read(tmp.path().join("s.fmu")).unwrap();
    assert_eq!(&fmu[..4], b"PK\x03\x04", "a ZIP archive");
    for name in [
        "modelDescription.xml",
        "resources/scenario.toml",
        "resources/vehicle.toml",
        "resources/terrain.csv",
        "resources/speed.csv",
    ] {
        assert!(
            fmu.windows(name.len()).any(|w| w == name.as_bytes()),
            "{name} is not in the FMU"
        );
    }
    fails_with(&pack("s.zip"), &["--out", "s.zip", ".fmu"]);
    std::fs::write(&s, text("../data")).unwrap();
    fails_with(
        &pack("t.fmu"),
        &["cannot read the terrain file", "data", "directory"],
    );
    assert!(
        !tmp.path().join("t.fmu").exists(),
        "no FMU from a bad scenario"
    );
}

#[test]
fn modes_json_lists_the_hull_and_wheel_hop_modes() {
    let tmp = tempfile::tempdir().unwrap();
    let v = examples().join("paper-vehicle-a.toml");
    let o = trackride(&["modes", v.to_str().unwrap(), "--json"], tmp.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let modes = j["modes"].as_array().unwrap();
    let freq = |word: &str| {
        modes
            .iter()
            .find(|m| m["label"].as_str().unwrap().contains(word))
            .unwrap_or_else(|| panic!("no {word} mode in {modes:?}"))["frequency_hz"]
            .as_f64()
            .unwrap()
    };
    for m in modes {
        assert!(m["damping_ratio"].is_f64() && m["shape"].is_array());
    }
    // the damped hull modes sit a little below MODEL.md's undamped 1.0 / 0.6 / 1.0 Hz
    assert!((0.7..1.2).contains(&freq("bounce")));
    assert!((0.4..0.7).contains(&freq("pitch")));
    assert!((0.7..1.2).contains(&freq("roll")));
    assert!((15.0..21.0).contains(&freq("hop")));
    for (bad, shown) in [("0", "0"), ("-20", "-20"), ("nan", "NaN")] {
        fails_with(
            &trackride(
                &["modes", v.to_str().unwrap(), &format!("--speed-kmh={bad}")],
                tmp.path(),
            ),
            &[&format!(
                "--speed-kmh: must be a positive number, got {shown}"
            )],
        );
    }
}

#[test]
fn the_multibody_model_is_selectable() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &[
            "simulate",
            "--duration",
            "8",
            "--model",
            "multibody",
            "--json",
            "--out",
            "mb",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["model"], "multibody");
    assert!(j["driver_acc_rms_g"].as_f64().unwrap() > 0.0);
}

#[test]
fn argument_errors_exit_with_status_one_and_help_with_zero() {
    let tmp = tempfile::tempdir().unwrap();
    for args in [
        &["simulate", "--no-such-flag"][..],
        &["simulate", "--duration", "ten"],
        &["no-such-command"],
        &[],
    ] {
        let o = trackride(args, tmp.path());
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"));
    }
    let o = trackride(&["simulate", "--help"], tmp.path());
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains("--report"));
}

#[test]
fn summary_records_the_effective_inputs_and_overrides() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &[
            "simulate",
            "--duration",
            "6",
            "--seed",
            "3",
            "--envelope",
            "moving-average",
            "--out",
            "run",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("run/summary.json")).unwrap(),
    )
    .unwrap();
    let inputs = &s["inputs"];
    assert_eq!(inputs["overrides"]["--duration"], "6");
    assert_eq!(inputs["overrides"]["--seed"], "3");
    assert_eq!(inputs["overrides"]["--envelope"], "moving-average");
    assert_eq!(inputs["terrain"]["seed"], 3);
    assert_eq!(inputs["terrain"]["envelope"]["kind"], "moving-average");
    assert!(inputs["terrain"]["envelope"]["window_m"].as_f64().unwrap() > 0.0);
    assert_eq!(inputs["terrain"]["iso_class"], "E");
    assert_eq!(inputs["scenario_name"], "paper-calibrated-case-a");
    assert_eq!(inputs["output_rate_hz"], 500.0);
    assert_eq!(inputs["trackride_version"], env!("CARGO_PKG_VERSION"));
    assert_eq!(s["duration_s"], 6.0);
    assert!(
        s["warnings"].as_array().unwrap().is_empty(),
        "{}",
        s["warnings"]
    );
    // one value per key: no duplicates left in the comfort report
    assert!(s["comfort"].get("basic_method_sufficient").is_none());
    assert!(s["comfort"]["basic_method"].get("crest_factor").is_none());
}

#[test]
fn the_flying_road_is_named_with_a_warning() {
    let tmp = tempfile::tempdir().unwrap();
    let flying = examples().join("paper-case-a.toml");
    let o = trackride(
        &[
            "simulate",
            flying.to_str().unwrap(),
            "--duration",
            "10",
            "--out",
            "run",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("warning: the wheels are off the ground more than half the time"),
        "{e}"
    );
    assert!(e.contains("Try"), "{e}");
    let s: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(tmp.path().join("run/summary.json")).unwrap(),
    )
    .unwrap();
    assert!(!s["warnings"].as_array().unwrap().is_empty());
}

#[test]
fn a_units_row_is_written_on_request_and_read_by_plot_and_comfort() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &["simulate", "--duration", "8", "--units-row", "--out", "run"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let csv = std::fs::read_to_string(tmp.path().join("run/timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let units: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header.len(), units.len());
    for (column, unit) in [
        ("t", "s"),
        ("pitch_acc", "rad/s^2"),
        ("driver_acc", "m/s^2"),
        ("pad_force_L1_n", "N"),
        ("gas_pressure_R7_bar", "bar"),
        ("arm_angle_L4_rad", "rad"),
    ] {
        let i = header.iter().position(|h| *h == column).unwrap();
        assert_eq!(units[i], unit, "{column}");
    }
    let ts = tmp.path().join("run/timeseries.csv");
    let o = trackride(
        &[
            "comfort",
            ts.to_str().unwrap(),
            "--column",
            "driver_acc",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let o = trackride(&["plot", ts.to_str().unwrap()], tmp.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let o = trackride(
        &["report", tmp.path().join("run").to_str().unwrap()],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
}

#[test]
fn comfort_weights_a_rotational_column_with_we() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(&["simulate", "--duration", "8", "--out", "run"], tmp.path());
    assert!(o.status.success(), "{}", stderr(&o));
    let ts = tmp.path().join("run/timeseries.csv");
    let o = trackride(
        &[
            "comfort",
            ts.to_str().unwrap(),
            "--column",
            "pitch_acc",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["axis"], "pitch");
    assert_eq!(j["k_m_per_rad"], 0.4);
    assert!(j["aw_we_rad_s2"].as_f64().unwrap() > 0.0);
    assert!(
        j.get("fdp_exposure_hours").is_none(),
        "no FDP time for a rotation"
    );
    let text = trackride(
        &["comfort", ts.to_str().unwrap(), "--column", "pitch_acc"],
        tmp.path(),
    );
    let out = String::from_utf8_lossy(&text.stdout).into_owned();
    assert!(out.contains("We") && out.contains("rad/s²"), "{out}");
    // asked explicitly, the vertical analysis is still available
    let o = trackride(
        &[
            "comfort",
            ts.to_str().unwrap(),
            "--column",
            "pitch_acc",
            "--signal",
            "vertical",
            "--json",
        ],
        tmp.path(),
    );
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert!(j["aw_wk"].as_f64().unwrap() > 0.0);
}

#[test]
fn a_run_into_a_used_directory_removes_what_it_did_not_write() {
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &[
            "simulate",
            "--duration",
            "8",
            "--plots",
            "--report",
            "--out",
            "run",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let dir = tmp.path().join("run");
    for f in ["psd.png", "fdp.svg", "report.html", "terrain.csv"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    std::fs::write(dir.join("my-notes.txt"), "keep me").unwrap();
    std::fs::create_dir(dir.join("analysis")).unwrap();
    std::fs::write(dir.join("analysis/fit.txt"), "mine").unwrap();
    let o = trackride(&["simulate", "--duration", "6", "--out", "run"], tmp.path());
    assert!(o.status.success(), "{}", stderr(&o));
    for f in ["psd.png", "fdp.svg", "report.html", "terrain.csv"] {
        assert!(!dir.join(f).exists(), "{f} is left from the earlier run");
    }
    assert!(dir.join("timeseries.csv").exists() && dir.join("summary.json").exists());
    assert!(
        dir.join("my-notes.txt").exists(),
        "files the run does not own stay"
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("analysis/fit.txt")).unwrap(),
        "mine",
        "and so do directories"
    );
}

#[test]
fn calibrate_names_its_fitted_scenarios_after_the_calibration() {
    let tmp = tempfile::tempdir().unwrap();
    let cal = tmp.path().join("cal.toml");
    std::fs::write(
        &cal,
        format!(
            "name = \"quick\"\nseeds = [1]\n[optimizer]\nmax_evaluations = 2\n[[case]]\nname = \"A\"\nscenario = {:?}\n[[parameter]]\npath = \"driver.x_m\"\nmin = 1.0\nmax = 3.0\n[[target]]\ncase = \"A\"\nmetric = \"driver_acc_rms_g\"\nvalue = 0.2\n",
            examples().join("paper-calibrated-case-a.toml").to_str().unwrap()
        ),
    )
    .unwrap();
    let o = trackride(
        &["calibrate", cal.to_str().unwrap(), "--out", "fit"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let scenario: toml::Table = std::fs::read_to_string(tmp.path().join("fit/a-scenario.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(scenario["name"].as_str(), Some("quick-a"));
    assert_eq!(scenario["vehicle"].as_str(), Some("a-vehicle.toml"));
    let vehicle: toml::Table = std::fs::read_to_string(tmp.path().join("fit/a-vehicle.toml"))
        .unwrap()
        .parse()
        .unwrap();
    assert!(
        vehicle["name"]
            .as_str()
            .unwrap()
            .ends_with("fitted by quick"),
        "{}",
        vehicle["name"]
    );
}
