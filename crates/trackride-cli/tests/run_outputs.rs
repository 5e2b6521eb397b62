//! A run's outputs are replaced together or not at all: a run writes into a temporary
//! directory beside `--out` and swaps it in whole; a killed run leaves the previous outputs
//! as they were, an interrupted one (SIGINT, SIGTERM) also removes its temporary files, the
//! next run removes those of a killed one, and a second run into the same place is refused
//! while the first writes. A reader that closes stdout early is not an error.

mod common;

use common::{examples, stderr, trackride};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::Duration;

/// A long run of the paper's case into `out` (600 s: it is stopped long before its end).
fn long_run(cwd: &Path, out: &str) -> Child {
    Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(["simulate", "--duration", "600", "--out", out])
        .current_dir(cwd)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap()
}

/// Entries of `dir` whose names start with `prefix`.
fn entries(dir: &Path, prefix: &str) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with(prefix))
        .collect()
}

/// Waits until the run's temporary directory holds at least `bytes` of time series.
fn wait_for_temporary(cwd: &Path, name: &str, bytes: u64, child: &mut Child) -> PathBuf {
    loop {
        assert!(child.try_wait().unwrap().is_none(), "the run ended early");
        if let Some(tmp) = entries(cwd, &format!(".{name}.tmp-")).pop() {
            let len = std::fs::metadata(tmp.join("timeseries.csv")).map_or(0, |m| m.len());
            if len >= bytes {
                return tmp;
            }
        }
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn signal(child: &Child, sig: libc::c_int) {
    let pid = libc::pid_t::try_from(child.id()).unwrap();
    // SAFETY: kill(2) takes two integers and touches no memory of ours.
    assert_eq!(unsafe { libc::kill(pid, sig) }, 0);
}

#[test]
fn a_killed_run_leaves_the_previous_outputs_whole_and_the_next_run_cleans_up() {
    let tmp = tempfile::tempdir().unwrap();
    let cwd = tmp.path();
    let first = trackride(&["simulate", "--duration", "6", "--out", "run"], cwd);
    assert!(first.status.success(), "{}", stderr(&first));
    let read = |name: &str| std::fs::read(cwd.join("run").join(name)).unwrap();
    let (series, summary) = (read("timeseries.csv"), read("summary.json"));

    // killed at several points of writing its (much longer) time series
    for bytes in [1, 1 << 20, 8 << 20] {
        let mut child = long_run(cwd, "run");
        let partial = wait_for_temporary(cwd, "run", bytes, &mut child);
        child.kill().unwrap();
        child.wait().unwrap();
        assert!(partial.exists(), "SIGKILL leaves the temporary directory");
        assert_eq!(read("timeseries.csv"), series, "killed after {bytes} bytes");
        assert_eq!(read("summary.json"), summary, "killed after {bytes} bytes");
    }
    let next = trackride(&["simulate", "--duration", "7", "--out", "run"], cwd);
    assert!(next.status.success(), "{}", stderr(&next));
    assert!(
        entries(cwd, ".run.tmp-").is_empty(),
        "the next run removes what killed runs left"
    );
    let j: serde_json::Value = serde_json::from_slice(&read("summary.json")).unwrap();
    assert_eq!(j["duration_s"], 7.0, "the new outputs are in place");
    let rows = String::from_utf8(read("timeseries.csv"))
        .unwrap()
        .lines()
        .count();
    assert_eq!(rows, 1 + 3501, "and the series beside it is the new run's");
}

#[test]
fn an_interrupted_run_removes_its_temporary_files_and_keeps_the_previous_outputs() {
    let tmp = tempfile::tempdir().unwrap();
    let cwd = tmp.path();
    let first = trackride(&["simulate", "--duration", "6", "--out", "run"], cwd);
    assert!(first.status.success(), "{}", stderr(&first));
    let summary = std::fs::read(cwd.join("run/summary.json")).unwrap();
    for (sig, code) in [(libc::SIGINT, 130), (libc::SIGTERM, 143)] {
        let mut child = long_run(cwd, "run");
        wait_for_temporary(cwd, "run", 1 << 20, &mut child);
        signal(&child, sig);
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(code), "signal {sig}");
        assert!(
            entries(cwd, ".run.tmp-").is_empty(),
            "signal {sig}: nothing left"
        );
        assert_eq!(
            std::fs::read(cwd.join("run/summary.json")).unwrap(),
            summary
        );
    }
}

#[test]
fn a_second_run_into_the_same_directory_is_refused_while_the_first_writes() {
    let tmp = tempfile::tempdir().unwrap();
    let cwd = tmp.path();
    let mut child = long_run(cwd, "run");
    wait_for_temporary(cwd, "run", 1, &mut child);
    let second = trackride(&["simulate", "--duration", "6", "--out", "run"], cwd);
    child.kill().unwrap();
    child.wait().unwrap();
    assert_eq!(second.status.code(), Some(1));
    let e = stderr(&second);
    assert!(e.contains("another trackride run is writing there"), "{e}");
    // once the first is gone the directory is free again
    let third = trackride(&["simulate", "--duration", "6", "--out", "run"], cwd);
    assert!(third.status.success(), "{}", stderr(&third));
}

#[test]
fn a_directory_of_other_files_is_not_replaced() {
    let tmp = tempfile::tempdir().unwrap();
    std::fs::create_dir(tmp.path().join("notes")).unwrap();
    std::fs::write(tmp.path().join("notes/plan.txt"), "keep").unwrap();
    let o = trackride(
        &["simulate", "--duration", "6", "--out", "notes"],
        tmp.path(),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("plan.txt"), "{}", stderr(&o));
    assert_eq!(
        std::fs::read_to_string(tmp.path().join("notes/plan.txt")).unwrap(),
        "keep"
    );
}

/// Spawns `args` with stdout a pipe whose reader is gone before the command prints.
fn with_closed_stdout(args: &[&str], cwd: &Path) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .current_dir(cwd)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    child.wait_with_output().unwrap()
}

#[test]
fn a_closed_stdout_ends_the_printing_not_the_command() {
    let tmp = tempfile::tempdir().unwrap();
    let cwd = tmp.path();
    let study = cwd.join("study.toml");
    std::fs::write(
        &study,
        format!(
            "scenario = {:?}\nseeds = [1]\n[[parameter]]\npath = \"duration_s\"\nvalues = [6.0]\n",
            examples().join("paper-case-a.toml").to_str().unwrap()
        ),
    )
    .unwrap();
    let vehicle = examples().join("paper-vehicle-a.toml");
    for args in [
        vec!["simulate", "--duration", "6", "--out", "run"],
        vec!["simulate", "--duration", "6", "--out", "run-json", "--json"],
        vec![
            "sweep",
            study.to_str().unwrap(),
            "--out",
            "sweep",
            "--no-charts",
        ],
        vec!["modes", vehicle.to_str().unwrap()],
        vec!["static", vehicle.to_str().unwrap()],
    ] {
        let o = with_closed_stdout(&args, cwd);
        assert_eq!(o.status.code(), Some(0), "{args:?}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            !e.contains("Broken pipe") && !e.contains("panicked") && !e.contains("error"),
            "{args:?}: quiet, got {e}"
        );
    }
    assert!(cwd.join("run/summary.json").exists() && cwd.join("run/timeseries.csv").exists());
    assert!(cwd.join("run-json/summary.json").exists());
    assert!(cwd.join("sweep/results.csv").exists());
}
