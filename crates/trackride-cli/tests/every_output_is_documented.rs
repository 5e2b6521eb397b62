//! docs/OUTPUTS.md lists every column of `timeseries.csv`, every key of `summary.json` and of
//! `static --json` that a run writes, with its unit; docs/STUDIES.md every study metric with
//! the unit the charts use. A new output without a line in the docs fails here.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;

fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn trackride(args: &[&str], cwd: &Path) -> std::process::Output {
    let o = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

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

#[test]
fn every_output_is_documented() {
    let doc = std::fs::read_to_string(repo().join("docs/OUTPUTS.md")).unwrap();
    let listed = documented(&doc);
    let tmp = tempfile::tempdir().unwrap();
    let examples = repo().join("examples");
    for (out, scenario) in RUNS {
        let scenario = examples.join(scenario);
        trackride(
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
        );
        let csv = std::fs::read_to_string(tmp.path().join(out).join("timeseries.csv")).unwrap();
        let header = csv.lines().next().unwrap();
        let missing: Vec<String> = header
            .split(',')
            .map(generic)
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
        let vehicle = examples.join(vehicle);
        let o = trackride(&["static", vehicle.to_str().unwrap(), "--json"], tmp.path());
        let statics: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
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
