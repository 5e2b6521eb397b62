//! A run's `summary.json` read back by `trackride report` and `trackride plot`: a regular file
//! within `input_file::MAX_JSON_BYTES`, parsed as JSON, every error naming the file.

use anyhow::{Result, anyhow};
use serde_json::Value;
use std::path::Path;
use trackride_study::input_file;

/// The document of the `summary.json` at `path`, read within `limit` bytes; messages name it
/// as `shown`.
pub fn read(path: &Path, shown: &Path, limit: u64) -> Result<Value> {
    let text = input_file::read_text(path, limit)
        .map_err(|e| anyhow!("cannot read {}: {e}", shown.display()))?;
    serde_json::from_str(&text).map_err(|e| anyhow!("{}: {e}", shown.display()))
}

/// The time from which the run's statistics count, s (`statistics_from_s`).
pub fn statistics_from_s(summary: &Value, shown: &Path) -> Result<f64> {
    summary["statistics_from_s"]
        .as_f64()
        .filter(|s| s.is_finite() && *s >= 0.0)
        .ok_or_else(|| {
            anyhow!(
                "{}: no `statistics_from_s` (a non-negative number of seconds): is this a trackride summary.json?",
                shown.display()
            )
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_summary_over_the_limit_is_refused_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        std::fs::write(&path, r#"{"statistics_from_s": 2.0, "pad": "0123456789"}"#).unwrap();
        let shown = Path::new("run/summary.json");
        let e = read(&path, shown, 20).unwrap_err().to_string();
        assert!(e.contains("run/summary.json"), "{e}");
        assert!(e.contains("over the 20 bytes limit"), "{e}");
        let summary = read(&path, shown, 100).unwrap();
        assert_eq!(statistics_from_s(&summary, shown).unwrap(), 2.0);
    }

    #[test]
    fn a_truncated_summary_or_one_without_its_start_time_is_refused_naming_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("summary.json");
        std::fs::write(&path, r#"{"statistics_from_s": 2.0, "inp"#).unwrap();
        let shown = Path::new("run/summary.json");
        let e = read(&path, shown, 100).unwrap_err().to_string();
        assert!(e.starts_with("run/summary.json: EOF"), "{e}");
        for doc in [r#"{"inputs": {}}"#, r#"{"statistics_from_s": -1}"#] {
            std::fs::write(&path, doc).unwrap();
            let summary = read(&path, shown, 100).unwrap();
            let e = statistics_from_s(&summary, shown).unwrap_err().to_string();
            assert!(
                e.contains("run/summary.json: no `statistics_from_s`"),
                "{e}"
            );
        }
    }
}
