//! docs/OUTPUTS.md lists every column of `timeseries.csv`, every key of `summary.json` and of
//! `static --json` that a run writes, with its unit; docs/STUDIES.md every study metric with
//! the unit the charts use. A new output without a line in the docs fails here.

mod common;

use common::{examples, ok, repo, scenario, trackride};
use std::collections::BTreeSet;
use std::path::Path;
use trackride_scenario::columns::{HULL, Meaning, SPEED, StationQuantity, meaning_of};

/// The first-column names (`` `name` ``) of every table row in a document.
fn documented(doc: &str) -> BTreeSet<String> {
    doc.lines()
        .filter_map(|l| l.strip_prefix("| `"))
        .filter_map(|l| l.split('`').next())
        .map(str::to_string)
        .collect()
}

/// A column or key with its station id written as `<id>`.
fn generic(name: &str) -> String {
    let mut out = Vec::new();
    for part in name.split('_') {
        let is_id = part.len() >= 2
            && matches!(part.as_bytes()[0], b'L' | b'R')
            && part[1..].chars().all(|c| c.is_ascii_digit());
        out.push(if is_id { "<id>" } else { part });
    }
    out.join("_")
}

/// Every key path of a JSON value: `a.b`, lists of objects as `a[].b`, dynamic flag keys of
/// `inputs.overrides` as `<flag>`.
fn paths(v: &serde_json::Value, prefix: &str, out: &mut BTreeSet<String>) {
    match v {
        serde_json::Value::Object(m) => {
            for (k, x) in m {
                let key = if prefix == "inputs.overrides" {
                    "<flag>"
                } else {
                    k.as_str()
                };
                let p = if prefix.is_empty() {
                    key.to_string()
                } else {
                    format!("{prefix}.{key}")
                };
                paths(x, &p, out);
            }
        }
        serde_json::Value::Array(a) if a.iter().any(|x| x.is_object()) => {
            for x in a {
                paths(x, &format!("{prefix}[]"), out);
            }
        }
        _ => {
            out.insert(prefix.to_string());
        }
    }
}

/// Runs whose outputs between them have every kind of column and key: the paper's tank
/// (hydro-gas, piston dampers) and the M113 (torsion bars, rotary dampers).
const RUNS: &[(&str, &str)] = &[
    ("paper", "paper-calibrated-case-a.toml"),
    ("m113", "m113-case.toml"),
];

/// `[control]` tables whose runs between them write every control column: a semi-active
/// damper's coefficient, an actuator's force and power.
const CONTROLLED: &[(&str, &str)] = &[
    (
        "semi-active",
        "law = \"skyhook\"\nc_sky_n_s_per_m = 2e4\nc_min_n_s_per_m = 2e3\nc_max_n_s_per_m = 3e4\nstations = [\"L1\", \"R1\"]\n",
    ),
    (
        "active",
        "law = \"active-skyhook\"\nc_sky_n_s_per_m = 2e4\nforce_max_n = 2e4\nstations = [\"L1\", \"R1\"]\n",
    ),
];

/// The columns of a written `timeseries.csv`.
fn header(run_dir: &Path) -> Vec<String> {
    let csv = std::fs::read_to_string(run_dir.join("timeseries.csv")).unwrap();
    let first = csv.lines().next().unwrap();
    first.split(',').map(str::to_string).collect()
}

#[test]
fn every_output_is_documented() {
    let doc = std::fs::read_to_string(repo().join("docs/OUTPUTS.md")).unwrap();
    let listed = documented(&doc);
    let tmp = tempfile::tempdir().unwrap();
    for (out, scenario) in RUNS {
        let scenario = examples().join(scenario);
        ok(&trackride(
            &[
                "simulate",
                scenario.to_str().unwrap(),
                "--duration",
                "8",
                "--seed",
                "2",
                "--out",
                out,
            ],
            tmp.path(),
        ));
        let missing: Vec<String> = header(&tmp.path().join(out))
            .iter()
            .map(|c| generic(c))
            .filter(|c| !listed.contains(c))
            .collect();
        assert!(
            missing.is_empty(),
            "{scenario:?}: timeseries.csv columns not in docs/OUTPUTS.md: {missing:?}"
        );

        let mut keys = BTreeSet::new();
        let summary: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(tmp.path().join(out).join("summary.json")).unwrap(),
        )
        .unwrap();
        paths(&summary, "", &mut keys);
        let missing: Vec<&String> = keys.iter().filter(|k| !listed.contains(*k)).collect();
        assert!(
            missing.is_empty(),
            "{scenario:?}: summary.json keys not in docs/OUTPUTS.md: {missing:?}"
        );
    }

    for vehicle in ["paper-vehicle-a.toml", "m113-vehicle.toml"] {
        let vehicle = examples().join(vehicle);
        let o = ok(&trackride(
            &["static", vehicle.to_str().unwrap(), "--json"],
            tmp.path(),
        ));
        let statics: serde_json::Value = serde_json::from_str(&o).unwrap();
        let mut keys = BTreeSet::new();
        paths(&statics, "", &mut keys);
        let missing: Vec<&String> = keys.iter().filter(|k| !listed.contains(*k)).collect();
        assert!(
            missing.is_empty(),
            "{vehicle:?}: static --json keys not in docs/OUTPUTS.md: {missing:?}"
        );
        assert_eq!(statics["stations"][0]["id"], "L1");
    }
}

#[test]
fn every_study_metric_is_documented_with_its_unit() {
    let doc = std::fs::read_to_string(repo().join("docs/STUDIES.md")).unwrap();
    for (name, _, unit) in trackride_study::metrics::METRIC_INFO {
        let row = doc
            .lines()
            .find(|l| l.starts_with(&format!("| `{name}` |")))
            .unwrap_or_else(|| panic!("docs/STUDIES.md has no row for {name}"));
        let doc_unit = row.split('|').nth(2).unwrap().trim();
        let normalised = unit.replace("¹·⁷⁵", "^1.75");
        assert_eq!(doc_unit, normalised, "{name}");
    }
}

/// Every column a run writes, with and without a controller, has its unit and meaning in the
/// column table, and the per-station ones name a station of the vehicle.
#[test]
fn every_column_written_is_in_the_column_table() {
    let tmp = tempfile::tempdir().unwrap();
    for (out, scenario) in RUNS {
        let scenario = examples().join(scenario);
        let args = [
            "simulate",
            scenario.to_str().unwrap(),
            "--duration",
            "3",
            "--out",
            out,
        ];
        ok(&trackride(&args, tmp.path()));
    }
    let m113 = examples().join("m113-vehicle.toml");
    for (out, control) in CONTROLLED {
        let extra = format!("duration_s = 3.0\n[control]\n{control}");
        let s = scenario(tmp.path(), &m113, &extra);
        ok(&trackride(
            &["simulate", s.to_str().unwrap(), "--out", out],
            tmp.path(),
        ));
    }
    let mut seen = BTreeSet::new();
    for (out, _) in RUNS.iter().chain(CONTROLLED) {
        for c in header(&tmp.path().join(out)) {
            let m = meaning_of(&c).unwrap_or_else(|| panic!("{out}: `{c}` is in no table"));
            assert!(!m.unit.is_empty() && !m.description.is_empty(), "{c}");
            if let Some((q, id)) = StationQuantity::of(&c) {
                let side = id.starts_with('L') || id.starts_with('R');
                assert!(side && id[1..].parse::<u32>().is_ok(), "{out}: `{c}`");
                seen.insert(q);
            }
        }
    }
    assert_eq!(
        seen.into_iter().collect::<Vec<_>>(),
        StationQuantity::ALL,
        "the runs write every per-station quantity"
    );
}

/// docs/OUTPUTS.md's table of `timeseries.csv` is the column table: the same columns in the
/// same order, each with its units-row unit and its meaning.
#[test]
fn the_documented_time_series_columns_are_the_column_table() {
    let doc = std::fs::read_to_string(repo().join("docs/OUTPUTS.md")).unwrap();
    let section = doc
        .split("## `timeseries.csv`")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .expect("docs/OUTPUTS.md has a timeseries.csv section");
    let documented: Vec<[String; 3]> = section
        .lines()
        .filter(|l| l.starts_with("| `"))
        .map(|l| {
            let cells: Vec<&str> = l.split('|').map(str::trim).collect();
            [cells[1], cells[3], cells[4]].map(|c| c.trim_matches('`').to_string())
        })
        .collect();
    let row = |name: String, m: Meaning| [name, m.unit.to_string(), m.description.to_string()];
    let table: Vec<[String; 3]> = HULL
        .iter()
        .chain(&SPEED)
        .map(|c| row(c.name.to_string(), c.meaning))
        .chain(StationQuantity::ALL.map(|q| row(q.name("<id>"), q.column().meaning)))
        .collect();
    for (doc_row, table_row) in documented.iter().zip(&table) {
        assert_eq!(
            doc_row, table_row,
            "docs/OUTPUTS.md against the column table"
        );
    }
    let names = |rows: &[[String; 3]]| rows.iter().map(|r| r[0].clone()).collect::<Vec<_>>();
    assert_eq!(names(&documented), names(&table));
}
