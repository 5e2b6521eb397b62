//! A sweep stopped part-way (here: after k runs, then a torn half line appended as a kill in
//! mid-write leaves it) and run again must end with every (case, seed) exactly once and files
//! byte-identical to an uninterrupted sweep; and the thread count must not change a byte.

mod common;

use std::collections::HashSet;
use trackride_study::store::{CSV, JSONL};
use trackride_study::{ProgressMode, Study, SweepOptions, read_file, sweep};

fn options(threads: Option<usize>, stop: Option<usize>) -> SweepOptions {
    SweepOptions {
        threads,
        stop_after_runs: stop,
        progress: ProgressMode::Quiet,
        charts: false,
        shard: None,
    }
}

#[test]
fn killed_and_resumed_sweep_equals_uninterrupted() {
    let tmp = tempfile::tempdir().unwrap();
    let study = Study::load(
        &common::write_study(tmp.path(), common::SMALL_STUDY),
        &read_file,
    )
    .unwrap();
    assert_eq!(study.run_count(), 8);

    let whole = tmp.path().join("whole");
    let r = sweep(&study, &whole, &options(Some(2), None)).unwrap();
    assert!(r.complete && r.ran == 8 && r.failed == 0, "{r:?}");

    let cut = tmp.path().join("cut");
    let r = sweep(&study, &cut, &options(Some(2), Some(3))).unwrap();
    assert!(!r.complete && (3..8).contains(&r.ran), "{r:?}");
    let partial = std::fs::read_to_string(cut.join(JSONL)).unwrap();
    assert_eq!(partial.lines().count(), r.ran);
    let mut f = std::fs::OpenOptions::new()
        .append(true)
        .open(cut.join(JSONL))
        .unwrap();
    std::io::Write::write_all(&mut f, b"{\"case\":3,\"seed\":2,\"key\":\"spe").unwrap();
    drop(f);

    let again = sweep(&study, &cut, &options(Some(2), None)).unwrap();
    assert!(again.complete);
    assert_eq!(
        again.skipped, r.ran,
        "earlier rows are kept, the torn line is not"
    );
    assert_eq!(again.ran, 8 - r.ran);
    let keys: HashSet<(String, u64)> = again
        .rows
        .iter()
        .map(|row| (row.key.clone(), row.seed))
        .collect();
    assert_eq!(keys.len(), 8, "every run exactly once");

    for name in [JSONL, CSV, "cases.csv"] {
        let a = std::fs::read(whole.join(name)).unwrap();
        let b = std::fs::read(cut.join(name)).unwrap();
        assert!(
            a == b,
            "{name} differs between the uninterrupted and the resumed sweep"
        );
    }
    // A third call has nothing to do and changes nothing.
    let third = sweep(&study, &cut, &options(None, None)).unwrap();
    assert_eq!((third.ran, third.skipped), (0, 8));
    assert_eq!(
        std::fs::read(whole.join(JSONL)).unwrap(),
        std::fs::read(cut.join(JSONL)).unwrap()
    );
}

#[test]
fn one_thread_equals_all_threads() {
    let tmp = tempfile::tempdir().unwrap();
    let study = Study::load(
        &common::write_study(tmp.path(), common::SMALL_STUDY),
        &read_file,
    )
    .unwrap();
    let one = tmp.path().join("one");
    let all = tmp.path().join("all");
    sweep(&study, &one, &options(Some(1), None)).unwrap();
    let r = sweep(&study, &all, &options(Some(4), None)).unwrap();
    for name in [JSONL, CSV, "cases.csv"] {
        assert!(
            std::fs::read(one.join(name)).unwrap() == std::fs::read(all.join(name)).unwrap(),
            "{name} depends on the thread count"
        );
    }
    // The rows are real runs: the faster case has the larger driver RMS on this road, and
    // seeds differ.
    let rms = |case: usize, seed: u64| {
        r.rows
            .iter()
            .find(|row| row.case == case && row.seed == seed)
            .unwrap()
            .metrics["driver_acc_rms_g"]
            .unwrap()
    };
    assert!(rms(0, 1) != rms(0, 2));
    assert!(
        rms(2, 1) > rms(0, 1),
        "35 km/h should ride harder than 25 km/h: {} vs {}",
        rms(2, 1),
        rms(0, 1)
    );
}

#[test]
fn a_changed_base_file_is_not_mixed_with_old_results() {
    let tmp = tempfile::tempdir().unwrap();
    let body = "seeds = [1]\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [30.0]\n";
    let path = common::write_study(tmp.path(), body);
    let out = tmp.path().join("out");
    let study = Study::load(&path, &read_file).unwrap();
    sweep(&study, &out, &options(Some(1), None)).unwrap();
    std::fs::write(tmp.path().join("scenario.toml"), common::scenario_text(7.0)).unwrap();
    let changed = Study::load(&path, &read_file).unwrap();
    let err = sweep(&changed, &out, &options(Some(1), None))
        .unwrap_err()
        .to_string();
    assert!(err.contains("other base files"), "{err}");
}

/// Two sweeps into one directory would interleave their rows: the second is refused while
/// the first holds the directory, and may run once it is done.
#[test]
fn a_second_sweep_into_the_same_directory_is_refused_while_one_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let path = common::write_study(
        tmp.path(),
        "seeds = [1]\n[[parameter]]\npath = \"speed_kmh\"\nvalues = [30.0]\n",
    );
    let study = Study::load(&path, &read_file).unwrap();
    let out = tmp.path().join("out");
    let held = trackride_study::store::Store::open(&out, &study).unwrap();
    let e = sweep(&study, &out, &options(Some(1), None)).unwrap_err();
    assert!(matches!(e, trackride_study::StudyError::Busy { .. }), "{e}");
    drop(held);
    assert!(
        sweep(&study, &out, &options(Some(1), None))
            .unwrap()
            .complete
    );
}
