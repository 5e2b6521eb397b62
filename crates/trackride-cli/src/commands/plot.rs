//! `trackride plot DIR/timeseries.csv`: the charts of a run, from its files.

use crate::charts;
use crate::run_summary;
use anyhow::{Result, anyhow};
use std::path::{Path, PathBuf};
use trackride_study::input_file;

#[derive(clap::Args)]
pub struct Args {
    /// A timeseries.csv written by `trackride simulate`.
    timeseries: PathBuf,
    /// Output directory [default: beside the CSV].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Leave the first S seconds out of the spectra [default: statistics_from_s of summary.json beside the CSV, else 0].
    #[arg(long, value_name = "S")]
    skip_s: Option<f64>,
    /// Chart title prefix [default: the directory name].
    #[arg(long)]
    title: Option<String>,
}

pub fn run(a: Args) -> Result<()> {
    let dir = a
        .timeseries
        .parent()
        .map(|p| p.to_path_buf())
        .unwrap_or_default();
    let skip = match a.skip_s {
        Some(s) if s.is_finite() && s >= 0.0 => s,
        Some(s) => return Err(anyhow!("--skip-s: must be a non-negative number, got {s}")),
        None => summary_start(&dir)?,
    };
    let (c, speed_pitch) = charts::read_csv(&a.timeseries)?;
    let dt = (c.t_s[c.t_s.len() - 1] - c.t_s[0]) / (c.t_s.len() - 1) as f64;
    let out = a.out.unwrap_or(dir.clone());
    std::fs::create_dir_all(&out).map_err(|e| anyhow!("cannot create {}: {e}", out.display()))?;
    let label = a.title.unwrap_or_else(|| {
        dir.file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "run".into())
    });
    let mut files = charts::write(&out, &label, &c, 1.0 / dt, skip)?;
    if let Some(sp) = &speed_pitch {
        files.extend(charts::write_speed_pitch(&out, &label, sp)?);
    }
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(())
}

/// `statistics_from_s` of the `summary.json` in `dir`, 0 without one; a summary that is
/// there but cannot be read (a device, too large, not JSON, no start time) fails, naming it.
fn summary_start(dir: &Path) -> Result<f64> {
    let path = dir.join("summary.json");
    if matches!(path.try_exists(), Ok(false)) {
        return Ok(0.0);
    }
    run_summary::read(&path, &path, input_file::MAX_JSON_BYTES)
        .and_then(|summary| run_summary::statistics_from_s(&summary, &path))
        .map_err(|e| anyhow!("{e:#} (or give the start with --skip-s)"))
}
