//! `trackride report DIR`: the self-contained `report.html` of a run (`summary.json`,
//! `timeseries.csv`, and `terrain.csv` when present) or of a study (`study.json`,
//! `results.jsonl`), written atomically into the directory.

use crate::files::write_atomic;
use anyhow::{Context, Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_report::{
    REPORT_FILE, RunReportInputs, SweepReportInputs, read_run_record, read_terrain_record,
};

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

/// The report of the run in `dir`, whose files the page and messages name as in `shown`.
pub fn write_run_report(dir: &Path, shown: &Path, out: Option<&Path>) -> Result<PathBuf> {
    let summary_shown = shown.join("summary.json");
    let text = std::fs::read_to_string(dir.join("summary.json"))
        .with_context(|| format!("cannot read {}", summary_shown.display()))?;
    let summary: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| anyhow!("{}: {e}", summary_shown.display()))?;
    write_run_report_with_summary(dir, shown, &summary, out)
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
    let summary_shown = shown.join("summary.json");
    let from_s = summary["statistics_from_s"].as_f64().ok_or_else(|| {
        anyhow!(
            "{}: no `statistics_from_s`: is this a trackride summary.json?",
            summary_shown.display()
        )
    })?;
    let ts_path = dir.join("timeseries.csv");
    let ts_shown = shown.join("timeseries.csv");
    let ts = std::fs::File::open(&ts_path)
        .with_context(|| format!("cannot read {}", ts_shown.display()))?;
    let record = read_run_record(
        std::io::BufReader::with_capacity(1 << 20, ts),
        &ts_shown.display().to_string(),
        from_s,
    )?;
    let terrain_path = dir.join("terrain.csv");
    let terrain_shown = shown.join("terrain.csv");
    let terrain = match std::fs::File::open(&terrain_path) {
        Ok(f) => Some(read_terrain_record(
            std::io::BufReader::new(f),
            &terrain_shown.display().to_string(),
            summary["inputs"]["terrain"]["ramp_m"]
                .as_f64()
                .unwrap_or(0.0),
        )?),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => None,
        Err(e) => return Err(anyhow!("cannot read {}: {e}", terrain_shown.display())),
    };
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
