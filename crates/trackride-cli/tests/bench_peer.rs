//! `trackride bench --peer` without an interpreter that has numpy and SciPy says that the peer
//! was not run and why, and still gives trackride's ladder of tolerances against the
//! converged reference, ending at the first tolerance within 0.1 % pointwise.

mod common;

use common::{ok, trackride};

#[test]
fn without_scipy_the_peer_is_named_as_not_run() {
    let tmp = tempfile::tempdir().unwrap();
    let o = ok(&trackride(
        &[
            "bench",
            "--peer",
            "--duration",
            "4",
            "--repeats",
            "1",
            "--python",
            "/nonexistent/python3",
            "--json",
        ],
        tmp.path(),
    ));
    let v: serde_json::Value = serde_json::from_str(&o).unwrap();
    let why = v["peer"]["not_run"].as_str().unwrap();
    assert!(why.contains("/nonexistent/python3"), "{why}");
    let rungs = v["trackride"]["rungs"].as_array().unwrap();
    assert!(rungs.len() >= 2);
    let largest = |r: &serde_json::Value| r["max_error_rel"].as_f64().unwrap();
    // the ladder tightens until the 0.1 % target is met, and only then stops
    assert!(largest(rungs.last().unwrap()) <= 1e-3);
    assert!(rungs[..rungs.len() - 1].iter().all(|r| largest(r) > 1e-3));
    for t in v["targets"].as_array().unwrap() {
        assert!(t["trackride_rtol"].as_f64().is_some(), "{t}");
        assert!(t["peer_over_trackride"].is_null(), "{t}");
    }
}
