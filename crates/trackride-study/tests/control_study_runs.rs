//! The control study on a tiny case (the M113-class carrier, 10 s, classes C and D, two
//! speeds, two seeds): its passive rows are plain runs of the same scenario bit for bit, its
//! table's means are the means of the per-seed runs, a tuning stays inside its bounds and
//! keeps to the passive vehicle's bump-stop contacts, bad study files name the key, and the
//! shipped study files load and validate.

mod common;

use common::examples;
use std::path::{Path, PathBuf};
use trackride_scenario::{ScenarioRun, ScenarioSpec};
use trackride_study::control_study::evaluation::{AW, BUMP_STOPS, METRICS};
use trackride_study::control_study::{ControlStudy, DEFAULT_MAX_RUNS};
use trackride_study::read_file;

/// A study file in `dir` on the M113 case, with `laws` appended.
fn write_study(dir: &Path, laws: &str) -> PathBuf {
    let text = format!(
        "name = \"tiny\"\nscenario = {:?}\nspeeds_kmh = [20.0, 40.0]\nroads = [\"C\", \"D\"]\n\
         seeds = [3, 8]\n\n[set]\nduration_s = 10.0\n\n{laws}",
        examples().join("m113-case.toml")
    );
    let path = dir.join("tiny.toml");
    std::fs::write(&path, text).unwrap();
    path
}

/// The driver's a_w and the bump-stop contacts of a plain run of the M113 case at `class`,
/// `speed_kmh`, `seed`, 10 s, with the control table `control` (None: passive).
fn plain_run(class: &str, speed_kmh: f64, seed: u64, control: Option<&str>) -> (f64, u64) {
    let mut t: toml::Table =
        toml::from_str(&std::fs::read_to_string(examples().join("m113-case.toml")).unwrap())
            .unwrap();
    t.insert("duration_s".into(), 10.0.into());
    t.insert("speed_kmh".into(), speed_kmh.into());
    let terrain = t["terrain"].as_table_mut().unwrap();
    terrain.insert("class".into(), class.into());
    terrain.insert("seed".into(), (seed as i64).into());
    if let Some(c) = control {
        t.insert(
            "control".into(),
            toml::Value::Table(toml::from_str(c).unwrap()),
        );
    }
    let spec: ScenarioSpec = t.try_into().unwrap();
    let sc = spec.validate().unwrap();
    let vehicle: trackride_core::vehicle::VehicleSpec =
        toml::from_str(&std::fs::read_to_string(examples().join(&sc.vehicle)).unwrap()).unwrap();
    let out = ScenarioRun::new(sc, vehicle.validate().unwrap(), None)
        .unwrap()
        .run(&mut trackride_core::Ignore)
        .unwrap();
    let bumps = out.summary.stations.iter().map(|s| s.bump_stop_count).sum();
    (out.comfort.unwrap().aw_wk, bumps)
}

const SKYHOOK: &str =
    "law = \"skyhook\"\nc_sky_n_s_per_m = 2e4\nc_min_n_s_per_m = 2e3\nc_max_n_s_per_m = 3e4";

#[test]
fn passive_and_law_rows_are_plain_runs_and_their_seed_means() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_study(
        tmp.path(),
        "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, \
         c_max_n_s_per_m = 3e4 }\n",
    );
    let mut study = ControlStudy::load(&file, &read_file, DEFAULT_MAX_RUNS).unwrap();
    assert_eq!(study.max_runs(), 2 * 2 * 2 * 2);
    let results = study.run(&|_| {}).unwrap();
    assert!(results.warnings.is_empty(), "{:?}", results.warnings);
    assert_eq!(results.laws.len(), 2);
    let rows = results.rows();
    for (li, (law, control)) in [("passive", None), ("skyhook", Some(SKYHOOK))]
        .into_iter()
        .enumerate()
    {
        for (ri, class) in ["C", "D"].into_iter().enumerate() {
            for (si, speed) in [20.0, 40.0].into_iter().enumerate() {
                let ci = ri * 2 + si;
                let case = &results.laws[li].cases[ci];
                let mut plain = Vec::new();
                for (k, seed) in [3u64, 8].into_iter().enumerate() {
                    let (aw, bumps) = plain_run(class, speed, seed, control);
                    let v = case.runs[k].values.as_ref().unwrap();
                    assert_eq!(case.runs[k].seed, seed);
                    // bit for bit
                    assert_eq!(
                        v[AW].to_bits(),
                        aw.to_bits(),
                        "{law} {class} {speed}: {} against {aw}",
                        v[AW]
                    );
                    assert_eq!(v[BUMP_STOPS] as u64, bumps);
                    plain.push(aw);
                }
                let row = rows
                    .iter()
                    .find(|r| r.law == law && r.road == class && r.speed_kmh == speed)
                    .unwrap();
                let mean = row.metrics[METRICS[AW].name].mean.unwrap();
                assert_eq!(mean, (plain[0] + plain[1]) / 2.0, "{law} {class} {speed}");
                let ratio = row.metrics[METRICS[AW].name].ratio_to_passive.unwrap();
                if law == "passive" {
                    assert_eq!(ratio, 1.0);
                }
            }
        }
    }
    // the outputs: every file, finite numbers only, one CSV line per row
    let out = tmp.path().join("out");
    std::fs::create_dir(&out).unwrap();
    let written = results.write(&out).unwrap();
    for name in [
        "control-study.csv",
        "control-study.json",
        "table.txt",
        "chart-aw-vs-speed-class-C.svg",
        "chart-absorbed-power-vs-speed-class-D.svg",
    ] {
        assert!(written.iter().any(|w| w == name), "{name} in {written:?}");
    }
    let csv = std::fs::read_to_string(out.join("control-study.csv")).unwrap();
    assert_eq!(csv.lines().count(), 1 + 2 * 4);
    let json = std::fs::read_to_string(out.join("control-study.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["rows"].as_array().unwrap().len(), 2 * 4);
    assert!(!json.contains("NaN"));
    let svg = std::fs::read_to_string(out.join("chart-aw-vs-speed-class-C.svg")).unwrap();
    assert!(svg.contains("<svg") && svg.contains("skyhook"));
}

#[test]
fn a_tuning_stays_in_its_bounds_and_keeps_to_the_passive_contacts() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_study(
        tmp.path(),
        "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, \
         c_max_n_s_per_m = 3e4 }\n[law.tune]\nmax_evaluations = 5\n\
         [[law.tune.parameter]]\nkey = \"c_sky_n_s_per_m\"\nmin = 5e3\nmax = 8e4\nlog = true\n\
         [[law.tune.parameter]]\nkey = \"c_max_n_s_per_m\"\nmin = 1e4\nmax = 4e4\n",
    );
    let mut study = ControlStudy::load(&file, &read_file, DEFAULT_MAX_RUNS).unwrap();
    let results = study.run(&|_| {}).unwrap();
    assert_eq!(results.tunings.len(), 1);
    let t = &results.tunings[0].outcome;
    assert!(t.steps.len() >= 3, "{} evaluations", t.steps.len());
    for s in &t.steps {
        assert!((5e3..=8e4).contains(&s.values[0]), "{:?}", s.values);
        assert!((1e4..=4e4).contains(&s.values[1]), "{:?}", s.values);
    }
    assert_eq!(t.start.values, vec![2e4, 3e4]);
    let passive_bumps: u64 = results.overall()[0].bump_stop_count_total;
    assert_eq!(t.passive_bump_stops, passive_bumps);
    // the best point is the least objective of the feasible points tried
    let feasible: Vec<_> = t
        .steps
        .iter()
        .filter(|s| s.bump_stops <= passive_bumps && s.objective.is_finite())
        .collect();
    assert!(!feasible.is_empty());
    let least = feasible
        .iter()
        .map(|s| s.aw_mean_m_s2)
        .fold(f64::INFINITY, f64::min);
    assert!(t.feasible());
    assert_eq!(t.best.aw_mean_m_s2, least);
    assert!(t.best.aw_mean_m_s2 <= t.start.aw_mean_m_s2);
    // the tuned row is a run of the best values, in the tuned table
    let tuned = &results.laws[2];
    assert_eq!(tuned.label, "skyhook-tuned");
    assert_eq!(
        tuned.control["c_sky_n_s_per_m"].as_float(),
        Some(t.best.values[0])
    );
    let tables = results.tuned_tables().unwrap();
    assert_eq!(tables[0].0, "tuned-skyhook.toml");
    let parsed: toml::Table = toml::from_str(&tables[0].1).unwrap();
    assert_eq!(
        parsed["control"]["c_max_n_s_per_m"].as_float(),
        Some(t.best.values[1])
    );
}

/// The error of loading the tiny study with `laws`.
fn load_error(laws: &str) -> String {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_study(tmp.path(), laws);
    match ControlStudy::load(&file, &read_file, DEFAULT_MAX_RUNS) {
        Ok(_) => panic!("the study should not load:\n{laws}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_study_files_name_the_file_the_key_and_the_reason() {
    for (laws, key, reason) in [
        (
            "[[law]]\ncontrol = { law = \"skyhok\" }\n",
            "law[0].control.law",
            "did you mean `skyhook`",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 4e4, c_max_n_s_per_m = 3e4 }\n",
            "law[0].control.c_min_n_s_per_m",
            "above",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = -1.0, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n",
            "law[0].control.c_sky_n_s_per_m",
            "",
        ),
        (
            "[[law]]\ncontrol = { law = \"hybrid\", hybrid_sigma = 1.5, c_sky_n_s_per_m = 1e4, c_ground_n_s_per_m = 1e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n",
            "law[0].control.hybrid_sigma",
            "",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4, stations = [\"L9\"] }\n",
            "law[0].control",
            "L9",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n\
             [law.tune]\n[[law.tune.parameter]]\nkey = \"c_sky_n_s_per_m\"\nmin = 3e4\nmax = 1e5\n",
            "law[0].control.c_sky_n_s_per_m",
            "outside the tuning bounds",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n\
             [law.tune]\n[[law.tune.parameter]]\nkey = \"lag_s\"\nmin = 0.0\nmax = 0.1\n",
            "law[0].tune.parameter[0].key",
            "not a gain",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n\
             [law.tune]\n[[law.tune.parameter]]\nkey = \"c_max_n_s_per_m\"\nmin = 1e3\nmax = 1e5\n",
            "law[0].tune.c_min_n_s_per_m",
            "lower corner",
        ),
        (
            "[[law]]\ncontrol = { c_sky_n_s_per_m = 2e4 }\n",
            "law[0].control.law",
            "missing",
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 2e4 }\n",
            "law[0].control.c_min_n_s_per_m",
            "missing",
        ),
        ("", "law", "missing field"),
    ] {
        let e = load_error(laws);
        assert!(e.contains("tiny.toml"), "names the file: {e}");
        assert!(e.contains(&format!("`{key}`")), "names `{key}`: {e}");
        assert!(e.contains(reason), "says {reason:?}: {e}");
    }
}

/// The error of loading `name` in `dir`: a one-road, one-seed study on the M113 case whose
/// speed line is `speeds`, with `body` after it.
fn refusal(dir: &Path, name: &str, speeds: &str, body: &str) -> String {
    let path = dir.join(name);
    std::fs::write(
        &path,
        format!(
            "scenario = {:?}\n{speeds}\nroads = [\"C\"]\nseeds = [1]\n{body}",
            examples().join("m113-case.toml")
        ),
    )
    .unwrap();
    ControlStudy::load(&path, &read_file, DEFAULT_MAX_RUNS)
        .err()
        .unwrap()
        .to_string()
}

#[test]
fn set_keys_the_study_owns_and_unknown_keys_are_refused() {
    let law = "[[law]]\ncontrol = { law = \"on-off-skyhook\", c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n";
    let tmp = tempfile::tempdir().unwrap();
    for (set, key, reason) in [
        ("[set]\nspeed_kmh = 30.0\n", "set.speed_kmh", "speeds_kmh"),
        (
            "[set]\n\"control.law\" = \"skyhook\"\n",
            "set.control.law",
            "control table",
        ),
    ] {
        let e = refusal(
            tmp.path(),
            "set.toml",
            "speeds_kmh = [20.0]",
            &format!("{set}{law}"),
        );
        assert!(e.contains(&format!("`{key}`")) && e.contains(reason), "{e}");
    }
    let e = refusal(tmp.path(), "typo.toml", "speed_kmh = [20.0]", law);
    assert!(
        e.contains("typo.toml") && e.contains("line 2") && e.contains("speeds_kmh"),
        "{e}"
    );
}

#[test]
fn the_shipped_control_studies_load_and_validate() {
    for (name, vehicle, laws, cases) in [
        ("control-study-paper.toml", "paper-vehicle-a.toml", 7, 10),
        ("control-study-m113.toml", "m113-vehicle.toml", 7, 15),
    ] {
        let s = ControlStudy::load(&examples().join(name), &read_file, DEFAULT_MAX_RUNS)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(
            s.vehicle_path.ends_with(vehicle),
            "{name}: {:?}",
            s.vehicle_path
        );
        assert_eq!(s.laws.len(), laws, "{name}");
        assert_eq!(s.cases().len(), cases, "{name}");
        assert!(s.laws.iter().any(|l| l.tuning.is_some()), "{name}");
        // a few minutes on one core at the measured 0.05-0.15 s a run
        assert!(s.max_runs() <= 1600, "{name}: {} runs", s.max_runs());
    }
}

#[test]
fn the_results_do_not_depend_on_the_thread_count() {
    let tmp = tempfile::tempdir().unwrap();
    let file = write_study(
        tmp.path(),
        "[[law]]\ncontrol = { law = \"hybrid\", hybrid_sigma = 0.3, c_sky_n_s_per_m = 2e4, \
         c_ground_n_s_per_m = 1e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n",
    );
    let run = |threads| {
        let mut study = ControlStudy::load(&file, &read_file, DEFAULT_MAX_RUNS).unwrap();
        trackride_study::in_pool(Some(threads), || study.run(&|_| {}))
            .unwrap()
            .unwrap()
    };
    let (one, two) = (run(1), run(2));
    assert_eq!(one.csv().unwrap(), two.csv().unwrap());
    assert_eq!(one, two);
}
