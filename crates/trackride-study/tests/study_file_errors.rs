//! Bad study files fail in `Study::load`, before any case runs, with a message naming the
//! field or path and the reason.

mod common;

use trackride_study::{Study, read_file};

fn load_error(body: &str) -> String {
    let tmp = tempfile::tempdir().unwrap();
    let path = common::write_study(tmp.path(), body);
    match Study::load(&path, &read_file) {
        Ok(_) => panic!("the study should not load:\n{body}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn unknown_parameter_path() {
    let e = load_error("[[parameter]]\npath = \"suspenion.piston_area_m2\"\nvalues = [0.01]\n");
    assert!(
        e.contains("parameter[0].path") && e.contains("unknown parameter path"),
        "{e}"
    );
    let e = load_error("[[parameter]]\npath = \"suspension.piston_aera_m2\"\nvalues = [0.01]\n");
    assert!(e.contains("unknown field `piston_aera_m2`"), "{e}");
}

#[test]
fn empty_range_and_empty_values() {
    let e = load_error(
        "[[parameter]]\npath = \"speed_kmh\"\nrange = { from = 10.0, to = 40.0, steps = 0 }\n",
    );
    assert!(
        e.contains("parameter[0].range") && e.contains("empty"),
        "{e}"
    );
    let e = load_error("[[parameter]]\npath = \"speed_kmh\"\nvalues = []\n");
    assert!(e.contains("empty"), "{e}");
}

#[test]
fn type_mismatch() {
    let e = load_error("[[parameter]]\npath = \"speed_kmh\"\nvalues = [\"fast\"]\n");
    assert!(
        e.contains("speed_kmh=fast") && e.contains("invalid type"),
        "{e}"
    );
    let e = load_error("[[parameter]]\npath = \"speed_kmh.limit\"\nvalues = [1.0]\n");
    assert!(e.contains("not a table"), "{e}");
}

#[test]
fn invalid_value_found_in_a_later_case() {
    // The first case is fine; the third has a negative speed: still an error before running.
    let e = load_error("[[parameter]]\npath = \"speed_kmh\"\nvalues = [20.0, 30.0, -5.0]\n");
    assert!(
        e.contains("speed_kmh=-5") && e.contains("plausible range 0.5 to 150 km/h"),
        "{e}"
    );
}

#[test]
fn zip_needs_equal_counts() {
    let e = load_error(
        "combine = \"zip\"\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [20.0, 30.0]\n[[parameter]]\npath = \"terrain.seed\"\nvalues = [1]\n",
    );
    assert!(e.contains("zip"), "{e}");
}

#[test]
fn valid_study_expands_sets_and_paths() {
    let tmp = tempfile::tempdir().unwrap();
    let body = r#"
seed_count = 3
[[parameter]]
path = "suspension.charging_pressure_bar"
name = "pressure set"
sets = [
  { label = "A", value = [85.0, 85.0, 75.0, 75.0, 75.0, 85.0, 85.0] },
  { label = "B", value = [110.0, 110.0, 105.0, 105.0, 105.0, 110.0, 110.0] },
]
[[parameter]]
path = "terrain.class"
values = ["D", "E"]
"#;
    let s = Study::load(&common::write_study(tmp.path(), body), &read_file).unwrap();
    assert_eq!((s.cases.len(), s.seeds.clone()), (4, vec![1, 2, 3]));
    assert_eq!(s.cases[3].key, "pressure set=B; terrain.class=E");
    let v = &s.cases[2].inputs.vehicle;
    assert!(format!("{:?}", v).contains("105"), "set B applied");
    // terrain.class replaced the base file's gd_n0_m3 (they exclude each other).
    assert!(
        !s.cases[0].inputs.scenario_toml["terrain"]
            .as_table()
            .unwrap()
            .contains_key("gd_n0_m3")
    );
}

/// A study that would expand into more runs than the limit is refused before anything is
/// built (a billion-step range would otherwise take gigabytes first), with the count in the
/// message; the limit can be raised.
#[test]
fn a_study_over_the_run_limit_is_refused_with_its_count() {
    for (body, count) in [
        (
            "[[parameter]]\npath = \"speed_kmh\"\nrange = { from = 10.0, to = 40.0, steps = 1000000000 }\n",
            "1000000000 cases × 1 seeds = 1000000000 runs",
        ),
        (
            "seed_count = 100000000\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [30.0]\n",
            "1 cases × 100000000 seeds = 100000000 runs",
        ),
        (
            "[[parameter]]\npath = \"speed_kmh\"\nrange = { from = 10.0, to = 40.0, steps = 10000 }\n\
             [[parameter]]\npath = \"damper.coefficient_n_s_per_m\"\nrange = { from = 1e5, to = 1e6, steps = 10000 }\n",
            "100000000 cases × 1 seeds = 100000000 runs",
        ),
    ] {
        let e = load_error(body);
        assert!(e.contains(count), "{e}");
        assert!(
            e.contains("over the limit of 10000") && e.contains("--max-runs"),
            "{e}"
        );
    }
    let tmp = tempfile::tempdir().unwrap();
    let path = common::write_study(
        tmp.path(),
        "seeds = [1, 2, 3]\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [20.0, 30.0]\n",
    );
    let e = Study::load_with_limit(&path, &read_file, 5)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("2 cases × 3 seeds = 6 runs, over the limit of 5"),
        "{e}"
    );
    assert_eq!(
        Study::load_with_limit(&path, &read_file, 6)
            .unwrap()
            .run_count(),
        6
    );
}

/// The study's name names its output directory: a path is refused.
#[test]
fn a_study_name_that_is_a_path_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    common::write_study(tmp.path(), "");
    for name in ["../../x", "/tmp/x", ".."] {
        let p = tmp.path().join("named.toml");
        std::fs::write(
            &p,
            format!("name = {name:?}\nscenario = \"scenario.toml\"\n"),
        )
        .unwrap();
        let e = Study::load(&p, &read_file).unwrap_err().to_string();
        assert!(e.contains("`name`") && e.contains("plain file name"), "{e}");
    }
}

/// A device or an oversized file named as the base scenario is refused before it is read.
#[test]
fn a_device_as_the_base_scenario_is_refused() {
    let tmp = tempfile::tempdir().unwrap();
    let p = tmp.path().join("study.toml");
    std::fs::write(&p, "scenario = \"/dev/zero\"\n").unwrap();
    let e = Study::load(&p, &read_file).unwrap_err();
    let text = format!("{e}: {}", std::error::Error::source(&e).unwrap());
    assert!(
        text.contains("/dev/zero") && text.contains("not a regular file"),
        "{text}"
    );
}
