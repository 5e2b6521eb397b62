//! `trackride control-study`: a tiny study writes its table, charts and tuned table into the
//! output directory in one piece and prints the table; a bad study file fails with exit
//! status 1, a message naming the file, the key and the reason, no panic and no output.

mod common;

use common::{examples, trackride};
use std::path::{Path, PathBuf};
use std::process::Output;

fn study(dir: &Path, laws: &str) -> PathBuf {
    let path = dir.join("study.toml");
    std::fs::write(
        &path,
        format!(
            "scenario = {:?}\nspeeds_kmh = [20.0, 30.0]\nroads = [\"C\"]\nseeds = [1]\n\
             [set]\nduration_s = 10.0\n{laws}",
            examples().join("m113-case.toml")
        ),
    )
    .unwrap();
    path
}

/// `trackride control-study FILE --out OUT`, run in `dir`.
fn control_study(file: &Path, out: &Path, dir: &Path) -> Output {
    trackride(
        &[
            "control-study",
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
        dir,
    )
}

#[test]
fn a_tiny_study_writes_its_outputs_and_prints_its_table() {
    let tmp = tempfile::tempdir().unwrap();
    let file = study(
        tmp.path(),
        "[[law]]\ncontrol = { law = \"on-off-skyhook\", c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 2e4 }\n\
         [law.tune]\nmax_evaluations = 3\n[[law.tune.parameter]]\nkey = \"c_max_n_s_per_m\"\n\
         min = 6e3\nmax = 4e4\n",
    );
    let out = tmp.path().join("out");
    let o = control_study(&file, &out, tmp.path());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&o.stdout);
    for s in [
        "class C road",
        "passive",
        "on-off-skyhook-tuned",
        "tuning on-off-skyhook",
    ] {
        assert!(stdout.contains(s), "`{s}` in {stdout}");
    }
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    for n in [
        "control-study.csv",
        "control-study.json",
        "table.txt",
        "tuned-on-off-skyhook.toml",
        "chart-aw-vs-speed-class-C.svg",
        "chart-absorbed-power-vs-speed-class-C.svg",
    ] {
        assert!(names.iter().any(|x| x == n), "{n} in {names:?}");
    }
    // nothing left beside it but the lock
    let beside: Vec<String> = std::fs::read_dir(tmp.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".tmp-"))
        .collect();
    assert!(beside.is_empty(), "{beside:?}");
    let table = std::fs::read_to_string(out.join("table.txt")).unwrap();
    assert!(stdout.contains(&table));
}

#[test]
fn a_bad_study_fails_with_the_key_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    for (laws, fragments) in [
        (
            "[[law]]\ncontrol = { law = \"groundhok\" }\n",
            &[
                "study.toml",
                "`law[0].control.law`",
                "did you mean `groundhook`",
            ][..],
        ),
        (
            "[[law]]\ncontrol = { law = \"hybrid\", hybrid_sigma = -0.1, c_sky_n_s_per_m = 1e4, c_ground_n_s_per_m = 1e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4 }\n",
            &["study.toml", "`law[0].control.hybrid_sigma`"][..],
        ),
        (
            "[[law]]\ncontrol = { law = \"skyhook\", c_sky_n_s_per_m = 1e4, c_min_n_s_per_m = 2e3, c_max_n_s_per_m = 3e4, lag_s = -1.0 }\n",
            &["study.toml", "`law[0].control.lag_s`"][..],
        ),
    ] {
        let file = study(tmp.path(), laws);
        let out = tmp.path().join("bad-out");
        let o = control_study(&file, &out, tmp.path());
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{e}");
        assert!(!e.contains("panicked"), "{e}");
        for f in fragments {
            assert!(e.contains(f), "`{f}` in {e}");
        }
        assert!(!out.exists());
    }
    let o = trackride(&["control-study", "no-such-study.toml"], tmp.path());
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{e}");
    assert!(e.contains("no-such-study.toml"), "{e}");
}
