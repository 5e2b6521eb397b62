//! Property-based fuzzing of the command line over the shipped example files: a vehicle, a
//! scenario, a study, a measured profile and an acceleration record, each mutated (a key
//! deleted, a value of the wrong type, NaN, ±inf, ±1e300, 0, a negative, 1e-300, a value
//! ten times larger or smaller, a list one longer or shorter, the text truncated, garbage
//! bytes inserted) and run through the commands that read it. Every case must end in one of
//! two ways: exit 1 with a message that names an input file, or exit 0 with only finite
//! numbers in every output (files and printout). Never a panic, a signal or another status.
//!
//! Each case's work is bounded by the runs' settings, not by a clock: simulations of 3 s
//! (`--duration 3`; 8 s in a sweep) with the smallest adaptive step 1e-5 s, roads of 60 m,
//! studies of at most 8 runs (`--max-runs 8`).
//!
//! `FUZZ_REPORT=1` (with `-- --nocapture`) prints each command's outcome.
//! CI runs 300 cases from a fixed seed (about 20 s on two cores). A long run, with other
//! cases each time the seed changes:
//! `PROPTEST_CASES=20000 PROPTEST_RNG_SEED=2 cargo test --release -p trackride-cli --test fuzz_inputs`.

mod common;

use common::{examples, trackride};
use proptest::prelude::*;
use proptest::sample::Index;
use std::path::Path;
use std::process::Output;

fn example(name: &str) -> String {
    std::fs::read_to_string(examples().join(name)).unwrap()
}

/// The file a case mutates.
#[derive(Debug, Clone, Copy)]
enum Target {
    Vehicle,
    Scenario,
    Study,
    MeasuredProfile,
    Record,
}

/// How it is mutated; the indices pick the key, list, line, cell or byte.
#[derive(Debug, Clone)]
enum Mutation {
    DeleteKey(Index),
    WrongType(Index, u8),
    Number(Index, u8),
    ListLength(Index, bool),
    Truncate(Index),
    Garbage(Index, Vec<u8>),
    /// The file as shipped (the fixtures' own check).
    Nothing,
}

/// Replacements for a number (and for any value: a number where a string was).
const NUMBERS: [f64; 11] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    0.0,
    -0.5,
    1e-300,
    -1.0,
    10.0, // as a factor: ten times the value
    0.1,  // as a factor: a tenth of it
];

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        any::<Index>().prop_map(Mutation::DeleteKey),
        (any::<Index>(), 0u8..4).prop_map(|(i, k)| Mutation::WrongType(i, k)),
        (any::<Index>(), 0u8..NUMBERS.len() as u8).prop_map(|(i, k)| Mutation::Number(i, k)),
        (any::<Index>(), any::<bool>()).prop_map(|(i, b)| Mutation::ListLength(i, b)),
        any::<Index>().prop_map(Mutation::Truncate),
        (any::<Index>(), proptest::collection::vec(any::<u8>(), 1..8))
            .prop_map(|(i, g)| Mutation::Garbage(i, g)),
    ]
}

fn target() -> impl Strategy<Value = Target> {
    prop_oneof![
        3 => Just(Target::Vehicle),
        3 => Just(Target::Scenario),
        2 => Just(Target::Study),
        1 => Just(Target::MeasuredProfile),
        1 => Just(Target::Record),
    ]
}

// ---- TOML mutations ----

/// Paths to every value of a TOML tree (table keys and array positions).
fn value_paths(v: &toml::Value, prefix: &mut Vec<Step>, out: &mut Vec<Vec<Step>>) {
    match v {
        toml::Value::Table(t) => {
            for (k, child) in t {
                prefix.push(Step::Key(k.clone()));
                out.push(prefix.clone());
                value_paths(child, prefix, out);
                prefix.pop();
            }
        }
        toml::Value::Array(a) => {
            for (i, child) in a.iter().enumerate() {
                prefix.push(Step::Index(i));
                out.push(prefix.clone());
                value_paths(child, prefix, out);
                prefix.pop();
            }
        }
        _ => {}
    }
}

#[derive(Debug, Clone)]
enum Step {
    Key(String),
    Index(usize),
}

fn at<'a>(root: &'a mut toml::Value, path: &[Step]) -> &'a mut toml::Value {
    path.iter().fold(root, |v, s| match s {
        Step::Key(k) => &mut v[k.as_str()],
        Step::Index(i) => &mut v[*i],
    })
}

/// The TOML text after `m`, or None where `m` does not apply to TOML (then the text is cut
/// or garbled instead by the caller).
fn mutate_toml(text: &str, m: &Mutation) -> Option<String> {
    let mut root: toml::Value = toml::Value::Table(text.parse::<toml::Table>().unwrap());
    let mut paths = Vec::new();
    value_paths(&root, &mut Vec::new(), &mut paths);
    match m {
        Mutation::DeleteKey(i) => {
            let path = i.get(&paths).clone();
            let (last, parent) = path.split_last().unwrap();
            match (at(&mut root, parent), last) {
                (toml::Value::Table(t), Step::Key(k)) => {
                    t.remove(k);
                }
                (toml::Value::Array(a), Step::Index(j)) => {
                    a.remove(*j);
                }
                _ => unreachable!(),
            }
        }
        Mutation::WrongType(i, k) => {
            let path = i.get(&paths).clone();
            let v = at(&mut root, &path);
            *v = match k {
                0 => toml::Value::String("x".into()),
                1 => toml::Value::Boolean(true),
                2 => toml::Value::Table(toml::Table::new()),
                _ => toml::Value::Array(vec![toml::Value::Integer(1)]),
            };
        }
        Mutation::Number(i, k) => {
            let numeric: Vec<&Vec<Step>> = paths
                .iter()
                .filter(|p| {
                    let mut r = root.clone();
                    matches!(
                        at(&mut r, p),
                        toml::Value::Float(_) | toml::Value::Integer(_)
                    )
                })
                .collect();
            let path = if numeric.is_empty() {
                i.get(&paths)
            } else {
                *i.get(&numeric)
            };
            let v = at(&mut root, path);
            let x = NUMBERS[*k as usize];
            let old = v.as_float().or(v.as_integer().map(|n| n as f64));
            *v = toml::Value::Float(match (*k as usize, old) {
                (9 | 10, Some(o)) => o * x,
                _ => x,
            });
        }
        Mutation::ListLength(i, longer) => {
            let arrays: Vec<&Vec<Step>> = paths
                .iter()
                .filter(|p| {
                    let mut r = root.clone();
                    matches!(at(&mut r, p), toml::Value::Array(_))
                })
                .collect();
            if arrays.is_empty() {
                return None;
            }
            let path = (*i.get(&arrays)).clone();
            if let toml::Value::Array(a) = at(&mut root, &path) {
                if *longer {
                    if let Some(last) = a.last().cloned() {
                        a.push(last);
                    }
                } else {
                    a.pop();
                }
            }
        }
        Mutation::Truncate(_) | Mutation::Garbage(..) => return None,
        Mutation::Nothing => return Some(text.to_owned()),
    }
    Some(toml::to_string(&root).unwrap())
}

/// Text-level damage to any file: cut at a byte, or bytes inserted.
fn damage(bytes: &[u8], m: &Mutation) -> Vec<u8> {
    match m {
        Mutation::Truncate(i) => bytes[..i.index(bytes.len())].to_vec(),
        Mutation::Garbage(i, g) => {
            let at = i.index(bytes.len() + 1);
            [&bytes[..at], g.as_slice(), &bytes[at..]].concat()
        }
        _ => unreachable!("only text-level mutations damage bytes"),
    }
}

// ---- CSV mutations ----

fn mutate_csv(text: &str, m: &Mutation) -> Vec<u8> {
    let mut lines: Vec<String> = text.lines().map(str::to_owned).collect();
    let cells = |l: &str| l.split(',').map(str::to_owned).collect::<Vec<_>>();
    match m {
        Mutation::DeleteKey(i) => {
            lines.remove(i.index(lines.len()));
        }
        Mutation::WrongType(i, _) | Mutation::Number(i, _) => {
            let row = i.index(lines.len());
            let mut c = cells(&lines[row]);
            let col = i.index(c.len() * 7 + 3) % c.len();
            c[col] = match m {
                Mutation::Number(_, k) => format!("{}", NUMBERS[*k as usize]),
                _ => "x".into(),
            };
            lines[row] = c.join(",");
        }
        Mutation::ListLength(i, longer) => {
            let row = i.index(lines.len());
            let mut c = cells(&lines[row]);
            if *longer {
                c.push("0.1".into());
            } else {
                c.pop();
            }
            lines[row] = c.join(",");
        }
        Mutation::Truncate(_) | Mutation::Garbage(..) => {
            return damage(text.as_bytes(), m);
        }
        Mutation::Nothing => return text.as_bytes().to_vec(),
    }
    (lines.join("\n") + "\n").into_bytes()
}

// ---- fixtures ----

/// The harness's scenario: the paper's case A driving `v.toml` for 8 s (long enough for the
/// comfort report in a sweep), its adaptive steps kept above 1e-5 s so that a stiff mutated
/// vehicle fails quickly instead of crawling.
fn scenario_text(terrain: &str) -> String {
    let base = example("paper-case-a.toml")
        .replace("vehicle = \"paper-vehicle-a.toml\"", "vehicle = \"v.toml\"");
    let with_step = base
        .replace("[integrator]\n", "[integrator]\nmin_step_s = 1e-5\n")
        .replace("duration_s = 40.0", "duration_s = 8.0");
    match terrain {
        "" => with_step,
        t => {
            let start = with_step.find("[terrain]").unwrap();
            let end = with_step.find("[integrator]").unwrap();
            format!("{}{t}\n{}", &with_step[..start], &with_step[end..])
        }
    }
}

/// The shipped pressure-speed study cut to 2 × 2 cases and one seed over the harness's
/// scenario.
fn study_text() -> String {
    let mut t: toml::Table = example("study-pressure-speed.toml").parse().unwrap();
    t.insert("scenario".into(), "s.toml".into());
    t.insert(
        "seeds".into(),
        toml::Value::Array(vec![toml::Value::Integer(1)]),
    );
    if let Some(toml::Value::Array(ps)) = t.get_mut("parameter") {
        for p in ps.iter_mut() {
            for key in ["values", "sets"] {
                if let Some(toml::Value::Array(a)) = p.get_mut(key) {
                    a.truncate(2);
                }
            }
        }
    }
    toml::to_string(&t).unwrap()
}

/// 60 m of the shipped survey (0.02 m), enough for 3 s at 35 km/h.
fn survey_text() -> String {
    example("road-survey.csv")
        .lines()
        .take(3 + 3001)
        .map(|l| format!("{l}\n"))
        .collect()
}

/// 10 s of a driver's acceleration at 500 Hz.
fn record_text() -> String {
    let mut s = String::from("t,driver_acc\n");
    for i in 0..5001 {
        let t = i as f64 / 500.0;
        s += &format!("{t},{}\n", 2.0 * (7.0 * t).sin() + 0.5 * (31.0 * t).cos());
    }
    s
}

struct Case {
    dir: tempfile::TempDir,
    /// Commands to run, each with the outputs it writes (relative to `dir`).
    commands: Vec<(Vec<String>, Vec<&'static str>)>,
}

fn case(target: Target, m: &Mutation) -> Case {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, bytes: &[u8]| std::fs::write(dir.path().join(name), bytes).unwrap();
    let toml_file = |name: &str, text: String| {
        let bytes = match mutate_toml(&text, m) {
            Some(t) => t.into_bytes(),
            None => match m {
                Mutation::ListLength(..) => text.into_bytes(),
                _ => damage(text.as_bytes(), m),
            },
        };
        write(name, &bytes);
    };
    let args = |a: &[&str]| a.iter().map(|s| s.to_string()).collect::<Vec<_>>();
    let simulate = (
        args(&["simulate", "s.toml", "--duration", "3", "--out", "run"]),
        vec!["run/summary.json", "run/timeseries.csv"],
    );
    let v = example("paper-vehicle-a.toml");
    let commands = match target {
        Target::Vehicle => {
            toml_file("v.toml", v);
            write("s.toml", scenario_text("").as_bytes());
            vec![(args(&["static", "v.toml", "--json"]), vec![]), simulate]
        }
        Target::Scenario => {
            write("v.toml", v.as_bytes());
            toml_file("s.toml", scenario_text(""));
            vec![
                simulate,
                (
                    args(&["terrain", "s.toml", "--out", "road", "--length-m", "60"]),
                    vec!["road/terrain.csv"],
                ),
            ]
        }
        Target::Study => {
            write("v.toml", v.as_bytes());
            write("s.toml", scenario_text("").as_bytes());
            toml_file("study.toml", study_text());
            vec![(
                args(&[
                    "sweep",
                    "study.toml",
                    "--out",
                    "sweep",
                    "--no-charts",
                    "--threads",
                    "1",
                    "--max-runs",
                    "8",
                ]),
                vec![
                    "sweep/results.jsonl",
                    "sweep/results.csv",
                    "sweep/cases.csv",
                ],
            )]
        }
        Target::MeasuredProfile => {
            write("v.toml", v.as_bytes());
            let terrain = "[terrain]\nkind = \"measured\"\nfile = \"road.csv\"\nramp_m = 20.0\n";
            write("s.toml", scenario_text(terrain).as_bytes());
            write("road.csv", &mutate_csv(&survey_text(), m));
            vec![simulate]
        }
        Target::Record => {
            write("series.csv", &mutate_csv(&record_text(), m));
            vec![(
                args(&["comfort", "series.csv", "--column", "driver_acc", "--json"]),
                vec![],
            )]
        }
    };
    Case { dir, commands }
}

// ---- the property ----

const INPUT_NAMES: [&str; 5] = ["v.toml", "s.toml", "study.toml", "road.csv", "series.csv"];

/// A word of a text that reads as a non-finite number (`NaN`, `inf`, `-inf`, `infinity`).
fn non_finite_word(text: &str) -> Option<String> {
    text.split(|c: char| c.is_whitespace() || ",;:()[]{}\"=".contains(c))
        .find(|w| w.parse::<f64>().is_ok_and(|x| !x.is_finite()))
        .map(str::to_owned)
}

/// Every number in a JSON document is finite (a NaN would have become `null`: only the
/// sweep's unavailable metrics may be null).
fn json_is_finite(v: &serde_json::Value, path: &str, nulls_allowed: bool) -> Result<(), String> {
    match v {
        serde_json::Value::Null if !nulls_allowed => Err(format!("null at {path}")),
        serde_json::Value::Array(a) => a
            .iter()
            .enumerate()
            .try_for_each(|(i, x)| json_is_finite(x, &format!("{path}[{i}]"), nulls_allowed)),
        serde_json::Value::Object(o) => o.iter().try_for_each(|(k, x)| {
            json_is_finite(x, &format!("{path}.{k}"), nulls_allowed || k == "metrics")
        }),
        _ => Ok(()),
    }
}

fn check_output(dir: &Path, name: &str) -> Result<(), String> {
    let path = dir.join(name);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{name}: {e}"))?;
    if name.ends_with(".json") {
        let v: serde_json::Value =
            serde_json::from_str(&text).map_err(|e| format!("{name}: {e}"))?;
        json_is_finite(&v, name, false)
    } else if name.ends_with(".jsonl") {
        text.lines().try_for_each(|l| {
            let v: serde_json::Value =
                serde_json::from_str(l).map_err(|e| format!("{name}: {e}"))?;
            json_is_finite(&v, name, false)
        })
    } else {
        // CSV: every cell but the `error` column's diagnoses (which may quote a bad value)
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .from_reader(text.as_bytes());
        for record in reader.records() {
            let record = record.map_err(|e| format!("{name}: {e}"))?;
            for (cell, column) in record.iter().zip(&header) {
                if *column != "error"
                    && let Some(w) = non_finite_word(cell)
                {
                    return Err(format!("{name}: column {column} holds `{w}`"));
                }
            }
        }
        Ok(())
    }
}

fn judge(out: &Output, outputs: &[&str], dir: &Path, cmd: &[String]) -> Result<(), String> {
    let e = String::from_utf8_lossy(&out.stderr);
    if e.contains("panicked") {
        return Err(format!("{cmd:?} panicked: {e}"));
    }
    match out.status.code() {
        Some(1) => {
            let last = e.lines().last().unwrap_or_default();
            if !last.starts_with("error: ") && !e.contains("\nerror: ") && !e.starts_with("error: ")
            {
                return Err(format!("{cmd:?}: exit 1 without an error message: {e}"));
            }
            if !INPUT_NAMES.iter().any(|n| e.contains(n)) {
                return Err(format!("{cmd:?}: the message names no input file: {e}"));
            }
            Ok(())
        }
        Some(0) => {
            let stdout = String::from_utf8_lossy(&out.stdout);
            // a sweep lists its failed runs with their diagnoses, which may quote a bad value
            let printed: String = stdout
                .lines()
                .filter(|l| !l.trim_start().starts_with("failed: "))
                .collect::<Vec<_>>()
                .join("\n");
            if let Some(w) = non_finite_word(&printed) {
                return Err(format!("{cmd:?} printed `{w}`: {stdout}"));
            }
            if cmd.contains(&"--json".to_string()) {
                let v: serde_json::Value = serde_json::from_str(&stdout)
                    .map_err(|err| format!("{cmd:?}: --json printed no JSON ({err})"))?;
                json_is_finite(&v, "stdout", false)?;
            }
            outputs.iter().try_for_each(|o| check_output(dir, o))
        }
        other => Err(format!("{cmd:?} ended with {other:?}: {e}")),
    }
}

/// Cases to run: `PROPTEST_CASES`, 300 by default.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

/// The cases' seed: `PROPTEST_RNG_SEED`, fixed by default so that CI runs the same cases.
fn seed() -> u64 {
    std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8608)
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        rng_seed: proptest::test_runner::RngSeed::Fixed(seed()),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn a_mutated_input_fails_cleanly_or_gives_only_finite_outputs(
        target in target(),
        m in mutation(),
    ) {
        let c = case(target, &m);
        for (cmd, outputs) in &c.commands {
            let out = trackride(cmd, c.dir.path());
            if let Err(why) = judge(&out, outputs, c.dir.path(), cmd) {
                prop_assert!(false, "{target:?} {m:?}: {why}");
            }
            if std::env::var_os("FUZZ_REPORT").is_some() {
                eprintln!("fuzz outcome: {target:?} {} exit {:?}", cmd[0], out.status.code());
            }
        }
    }
}

/// The fixtures themselves run cleanly: the property's successes are real runs.
#[test]
fn the_unmutated_fixtures_run() {
    for target in [
        Target::Vehicle,
        Target::Scenario,
        Target::Study,
        Target::MeasuredProfile,
        Target::Record,
    ] {
        let c = case(target, &Mutation::Nothing);
        for (cmd, outputs) in &c.commands {
            let out = trackride(cmd, c.dir.path());
            assert_eq!(
                out.status.code(),
                Some(0),
                "{cmd:?}: {}",
                String::from_utf8_lossy(&out.stderr)
            );
            judge(&out, outputs, c.dir.path(), cmd).unwrap();
        }
    }
}
