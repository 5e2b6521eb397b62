//! `trackride report DIR`: the self-contained `report.html` of a run (`summary.json`,
//! `timeseries.csv`, and `terrain.csv` when present) or of a study (`study.json`,
//! `results.jsonl`), written atomically into the directory. Every file is read within the
//! limits of the command line's inputs (`input_file`).

use crate::files::write_atomic;
use crate::run_summary;
use anyhow::{Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_report::{
    REPORT_FILE, RunReportInputs, SweepReportInputs, read_run_record, read_terrain_record,
};
use trackride_study::input_file;

#[derive(clap::Args)]
pub struct Args {
    /// A run's output directory (summary.json, timeseries.csv) or a study's (study.json,
    /// results.jsonl).
    dir: PathBuf,
    /// Where to write the page [default: DIR/report.html].
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub fn run(a: Args) -> Result<()> {
    let path = write_report(&a.dir, a.out.as_deref())?;
    println!("wrote {}", path.display());
    Ok(())
}

/// The report of whatever `dir` holds, at `out` or `dir/report.html`.
pub fn write_report(dir: &Path, out: Option<&Path>) -> Result<PathBuf> {
    if dir.join(trackride_study::layout::FILE).exists() {
        write_sweep_report(dir, out)
    } else if dir.join("summary.json").exists() {
        write_run_report(dir, dir, out)
    } else if !dir.is_dir() {
        Err(anyhow!("{}: no such directory", dir.display()))
    } else {
        Err(anyhow!(
            "{}: neither a run's output (summary.json and timeseries.csv, from `trackride simulate`) nor a finished study's (study.json and results.jsonl, from `trackride sweep`)",
            dir.display()
        ))
    }
}

/// How many bytes of each of a run's files the report reads at most: a larger file (or one
/// that grows past it while it is read) fails, naming the file and the limit.
#[derive(Clone, Copy, Debug)]
pub struct ReadLimits {
    /// `summary.json`.
    pub summary_bytes: u64,
    /// `timeseries.csv` and `terrain.csv`, each.
    pub csv_bytes: u64,
}

impl ReadLimits {
    /// The limits of every input the command line reads (`input_file`).
    pub const INPUTS: ReadLimits = ReadLimits {
        summary_bytes: input_file::MAX_JSON_BYTES,
        csv_bytes: input_file::MAX_CSV_BYTES,
    };
}

/// The report of the run in `dir`, whose files the page and messages name as in `shown`.
pub fn write_run_report(dir: &Path, shown: &Path, out: Option<&Path>) -> Result<PathBuf> {
    write_run_report_within(dir, shown, out, ReadLimits::INPUTS)
}

/// [`write_run_report`], reading each file within `limits`.
fn write_run_report_within(
    dir: &Path,
    shown: &Path,
    out: Option<&Path>,
    limits: ReadLimits,
) -> Result<PathBuf> {
    let summary = run_summary::read(
        &dir.join("summary.json"),
        &shown.join("summary.json"),
        limits.summary_bytes,
    )?;
    write_report_of_run(dir, shown, &summary, out, limits)
}

/// The report of the run in `dir` with `summary`, the document of its `summary.json` (given
/// by the run that has just made it); the page and messages name the files as in `shown` (a
/// run being written is in its temporary directory).
pub fn write_run_report_with_summary(
    dir: &Path,
    shown: &Path,
    summary: &serde_json::Value,
    out: Option<&Path>,
) -> Result<PathBuf> {
    write_report_of_run(dir, shown, summary, out, ReadLimits::INPUTS)
}

fn write_report_of_run(
    dir: &Path,
    shown: &Path,
    summary: &serde_json::Value,
    out: Option<&Path>,
    limits: ReadLimits,
) -> Result<PathBuf> {
    let summary_shown = shown.join("summary.json");
    let from_s = run_summary::statistics_from_s(summary, &summary_shown)?;
    // both files are opened (and their kind and size checked) before either is read
    let ts_shown = shown.join("timeseries.csv");
    let ts = input_file::open(&dir.join("timeseries.csv"), limits.csv_bytes)
        .map_err(|e| anyhow!("cannot read {}: {e}", ts_shown.display()))?;
    let terrain_path = dir.join("terrain.csv");
    let terrain_shown = shown.join("terrain.csv");
    let terrain = match input_file::open(&terrain_path, limits.csv_bytes) {
        Ok(f) => Some(f),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(anyhow!("cannot read {}: {e}", terrain_shown.display())),
    };
    let record = read_run_record(
        std::io::BufReader::with_capacity(1 << 20, ts),
        &ts_shown.display().to_string(),
        from_s,
    )?;
    let terrain = terrain
        .map(|f| {
            read_terrain_record(
                std::io::BufReader::new(f),
                &terrain_shown.display().to_string(),
                summary["inputs"]["terrain"]["ramp_m"]
                    .as_f64()
                    .unwrap_or(0.0),
            )
        })
        .transpose()?;
    let html = trackride_report::run_report(&RunReportInputs {
        summary,
        summary_source: &summary_shown.display().to_string(),
        record: &record,
        terrain: terrain.as_ref(),
        version: env!("CARGO_PKG_VERSION"),
    })?;
    let path = out.map_or_else(|| dir.join(REPORT_FILE), Path::to_path_buf);
    write_atomic(&path, html.as_bytes())?;
    Ok(path)
}

/// The report of a finished study's directory.
pub fn write_sweep_report(dir: &Path, out: Option<&Path>) -> Result<PathBuf> {
    let layout = trackride_study::StudyLayout::read(dir)?;
    let rows = trackride_study::store::read_rows(dir)?;
    let html = trackride_report::sweep_report(&SweepReportInputs {
        layout: &layout,
        rows: &rows,
        version: env!("CARGO_PKG_VERSION"),
    })?;
    let path = out.map_or_else(|| dir.join(REPORT_FILE), Path::to_path_buf);
    write_atomic(&path, html.as_bytes())?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUMMARY: &str = r#"{"statistics_from_s": 2.0}"#;

    /// The message of a report of `dir` read within `limits`, which must fail.
    fn refusal(dir: &Path, limits: ReadLimits) -> String {
        let e = write_run_report_within(dir, Path::new("run"), None, limits).unwrap_err();
        assert!(!dir.join(REPORT_FILE).exists(), "a page was written");
        format!("{e:#}")
    }

    #[test]
    fn each_file_of_a_run_is_read_within_its_limit() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        let limits = ReadLimits {
            summary_bytes: 64,
            csv_bytes: 100,
        };
        std::fs::write(dir.join("summary.json"), format!("{SUMMARY:<65}")).unwrap();
        let e = refusal(dir, limits);
        assert!(
            e.contains("cannot read run/summary.json: it is 65 bytes, over the 64 bytes limit"),
            "{e}"
        );
        std::fs::write(dir.join("summary.json"), SUMMARY).unwrap();
        std::fs::write(dir.join("timeseries.csv"), vec![b'1'; 101]).unwrap();
        let e = refusal(dir, limits);
        assert!(
            e.contains("cannot read run/timeseries.csv: it is 101 bytes, over the 100 bytes limit"),
            "{e}"
        );
        // the terrain is refused by its size before the time series is read
        std::fs::write(dir.join("timeseries.csv"), "t\n").unwrap();
        std::fs::write(dir.join("terrain.csv"), vec![b'1'; 101]).unwrap();
        let e = refusal(dir, limits);
        assert!(
            e.contains("cannot read run/terrain.csv: it is 101 bytes, over the 100 bytes limit"),
            "{e}"
        );
        // within the limits the files are read, and the time series is the first found wanting
        std::fs::write(dir.join("terrain.csv"), "distance_m\n").unwrap();
        let e = refusal(dir, limits);
        assert!(e.contains("run/timeseries.csv"), "{e}");
        assert!(!e.contains("limit"), "{e}");
    }

    #[cfg(unix)]
    #[test]
    fn devices_in_place_of_a_run_file_are_refused() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path();
        std::fs::write(dir.join("summary.json"), SUMMARY).unwrap();
        std::os::unix::fs::symlink("/dev/zero", dir.join("timeseries.csv")).unwrap();
        let e = refusal(dir, ReadLimits::INPUTS);
        assert!(
            e.contains("cannot read run/timeseries.csv: it is not a regular file"),
            "{e}"
        );
    }
}
