//! A sweep's files are a pure function of the study: byte-identical whatever the thread
//! count, however often the sweep is killed (SIGKILL) and resumed, and each row's summary and
//! comfort report equal to a standalone `simulate` of the same case. The study is the shipped
//! examples/study-pressure-speed.toml (10 cases × 3 seeds of 40 s): the records of its five
//! speeds have different lengths, so a comfort analysis whose FFT plans depended on what the
//! process had analysed before gave other last digits in other thread orders.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::Duration;

const FILES: [&str; 3] = ["results.jsonl", "results.csv", "cases.csv"];

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples")
        .canonicalize()
        .unwrap()
}

fn study() -> PathBuf {
    examples().join("study-pressure-speed.toml")
}

fn sweep(out: &Path, threads: usize) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_trackride"));
    c.arg("sweep")
        .arg(study())
        .arg("--out")
        .arg(out)
        .args(["--threads", &threads.to_string(), "--no-charts"])
        .stdout(Stdio::null())
        .stderr(Stdio::piped());
    c
}

fn run_sweep(out: &Path, threads: usize) {
    let o = sweep(out, threads).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// The uninterrupted one-thread sweep, made once for the tests of this file.
fn reference() -> &'static Path {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap().keep().join("threads-1");
        run_sweep(&dir, 1);
        dir
    })
}

fn assert_same_files(a: &Path, b: &Path, what: &str) {
    for name in FILES {
        let (x, y) = (
            std::fs::read(a.join(name)).unwrap(),
            std::fs::read(b.join(name)).unwrap(),
        );
        assert!(x == y, "{name} differs: {what}");
    }
}

fn rows(path: &Path) -> usize {
    std::fs::read_to_string(path.join("results.jsonl"))
        .map(|t| t.lines().count())
        .unwrap_or(0)
}

#[test]
fn any_thread_count_gives_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    for threads in [2, 4] {
        let out = tmp.path().join(format!("threads-{threads}"));
        run_sweep(&out, threads);
        assert_same_files(reference(), &out, &format!("--threads {threads} against 1"));
    }
}

/// Killed with SIGKILL after 1, 9 and 20 of its 30 runs were stored (and so at whatever point
/// the other worker was), then resumed with another thread count: the same bytes as a sweep
/// that was never interrupted.
#[test]
fn a_killed_and_resumed_sweep_gives_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    for (trial, after) in [1usize, 9, 20].into_iter().enumerate() {
        let out = tmp.path().join(format!("killed-{trial}"));
        let mut child = sweep(&out, 2).spawn().unwrap();
        while rows(&out) < after && child.try_wait().unwrap().is_none() {
            std::thread::sleep(Duration::from_millis(2));
        }
        child.kill().unwrap();
        child.wait().unwrap();
        let kept = rows(&out);
        assert!(
            (after..30).contains(&kept),
            "the sweep was to be killed part-way, after {after} rows: it had {kept}"
        );
        run_sweep(&out, 1 + trial);
        assert_same_files(
            reference(),
            &out,
            &format!(
                "killed after {kept} rows, resumed with {} threads",
                1 + trial
            ),
        );
    }
}

/// `simulate` of a case (pressure set A is the calibrated vehicle's own) in a fresh process
/// gives the sweep's row: the same summary and comfort report, to the bit.
#[test]
fn simulate_gives_the_sweep_row_of_the_same_case() {
    let tmp = tempfile::tempdir().unwrap();
    let rows: Vec<serde_json::Value> = std::fs::read_to_string(reference().join("results.jsonl"))
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    for (speed, seed) in [(25.0, 2), (15.0, 1), (35.0, 3)] {
        let o = Command::new(env!("CARGO_BIN_EXE_trackride"))
            .arg("simulate")
            .arg(examples().join("paper-calibrated-case-a.toml"))
            .args([
                "--speed-kmh",
                &format!("{speed}"),
                "--seed",
                &seed.to_string(),
            ])
            .args(["--json", "--out"])
            .arg(tmp.path().join(format!("{speed}-{seed}")))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let single: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let key = format!("pressure set=A; speed_kmh={speed:?}");
        let row = rows
            .iter()
            .find(|r| r["key"] == key.as_str() && r["seed"] == seed)
            .unwrap_or_else(|| panic!("no row {key}, seed {seed}"));
        assert_eq!(
            single["comfort"], row["comfort"],
            "{key}, seed {seed}: comfort"
        );
        for (k, v) in row["summary"].as_object().unwrap() {
            assert_eq!(&single[k], v, "{key}, seed {seed}: summary `{k}`");
        }
    }
}
