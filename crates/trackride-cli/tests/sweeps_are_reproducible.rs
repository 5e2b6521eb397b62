//! A sweep's files are a pure function of the study: byte-identical whatever the thread
//! count, however often the sweep is killed (SIGKILL) and resumed, and each row's summary and
//! comfort report equal to a standalone `simulate` of the same case. The study is the shipped
//! examples/study-pressure-speed.toml (10 cases × 3 seeds of 40 s): the records of its five
//! speeds have different lengths, so a comfort analysis whose FFT plans depended on what the
//! process had analysed before gave other last digits in other thread orders.

mod common;

use common::{examples, ok, trackride};
use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::sync::OnceLock;
use std::time::Duration;

const FILES: [&str; 3] = ["results.jsonl", "results.csv", "cases.csv"];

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
    ok(&o);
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
        ok(&o);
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

/// Shard `spec` of the study, one thread, into `out`.
fn run_shard(out: &Path, spec: &str) -> Output {
    let study = study();
    let args: [&OsStr; 8] = [
        "sweep".as_ref(),
        study.as_os_str(),
        "--shard".as_ref(),
        spec.as_ref(),
        "--out".as_ref(),
        out.as_os_str(),
        "--threads".as_ref(),
        "1".as_ref(),
    ];
    trackride(&args, out.parent().unwrap())
}

fn shard(out: &Path, spec: &str) {
    ok(&run_shard(out, spec));
}

fn merge(dirs: &[PathBuf], out: &Path) -> Output {
    let mut args: Vec<&OsStr> = vec!["merge".as_ref()];
    args.extend(dirs.iter().map(|d| d.as_os_str()));
    args.extend(["--out".as_ref(), out.as_os_str(), "--no-charts".as_ref()]);
    trackride(&args, out.parent().unwrap())
}

/// Three shards (10, 10 and 10 of the 30 runs, interleaved), one of them killed part-way and
/// resumed, merged in another order: the bytes of the unsharded sweep.
#[test]
fn sharded_and_merged_gives_the_same_bytes() {
    let tmp = tempfile::tempdir().unwrap();
    let dirs: Vec<PathBuf> = (1..=3)
        .map(|i| tmp.path().join(format!("shard-{i}")))
        .collect();
    shard(&dirs[0], "1/3");
    shard(&dirs[2], "3/3");
    // shard 2/3 killed after 3 of its 10 runs, then resumed
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .arg("sweep")
        .arg(study())
        .args(["--shard", "2/3", "--threads", "1", "--out"])
        .arg(&dirs[1])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    while rows(&dirs[1]) < 3 && child.try_wait().unwrap().is_none() {
        std::thread::sleep(Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(rows(&dirs[1]) < 10, "shard 2/3 was to be killed part-way");
    assert!(!dirs[1].join("shard.json").exists());
    // an unfinished shard is a gap
    let o = merge(&dirs, &tmp.path().join("early"));
    assert_eq!(o.status.code(), Some(1));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("not a finished shard"), "{err}");
    shard(&dirs[1], "2/3");
    assert_eq!(rows(&dirs[1]), 10);
    let merged = tmp.path().join("merged");
    let o = merge(
        &[dirs[2].clone(), dirs[0].clone(), dirs[1].clone()],
        &merged,
    );
    ok(&o);
    assert_same_files(reference(), &merged, "shards 1-3/3 merged");

    // a missing shard is a gap, one given twice an overlap
    let o = merge(&dirs[..2], &tmp.path().join("gap"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.code() == Some(1) && err.contains("gap: shard 3/3 is missing"),
        "{err}"
    );
    let twice = [
        dirs[0].clone(),
        dirs[1].clone(),
        dirs[2].clone(),
        dirs[0].clone(),
    ];
    let o = merge(&twice, &tmp.path().join("overlap"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        o.status.code() == Some(1) && err.contains("overlap: shard 1/3"),
        "{err}"
    );
}

#[test]
fn bad_shard_specs_and_foreign_shards_are_refused() {
    let tmp = tempfile::tempdir().unwrap();
    for (spec, says) in [
        ("3/2", "numbered from 1 to 2"),
        ("0/4", "numbered from 1 to 4"),
        ("1/0", "at least 1"),
        ("a/b", "write i/N"),
    ] {
        let out = tmp.path().join("never");
        let o = run_shard(&out, spec);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "--shard {spec}: {err}");
        assert!(
            err.contains("--shard") && err.contains(says),
            "--shard {spec}: {err}"
        );
        assert!(!out.exists(), "--shard {spec} wrote {}", out.display());
    }
    // shard 2/2 of another study (the damper study) beside shard 1/2 of this one
    let ours = tmp.path().join("ours");
    shard(&ours, "1/2");
    let theirs = tmp.path().join("theirs");
    let o = trackride::<&OsStr>(
        &[
            "sweep".as_ref(),
            examples().join("study-damper.toml").as_os_str(),
            "--shard".as_ref(),
            "2/2".as_ref(),
            "--out".as_ref(),
            theirs.as_os_str(),
            "--no-charts".as_ref(),
        ],
        tmp.path(),
    );
    ok(&o);
    let o = merge(&[ours, theirs], &tmp.path().join("merged"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(err.contains("merge shards of one study"), "{err}");
}
