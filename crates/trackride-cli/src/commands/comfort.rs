//! `trackride comfort FILE.csv --column NAME`: ride comfort of an acceleration record,
//! measured or simulated (ISO 2631-1:1997, old ISO 2631 FDP, absorbed power).

use anyhow::{Context, Result, anyhow};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// CSV file with a header row and uniformly sampled rows.
    file: PathBuf,
    /// Column holding the vertical acceleration, m/s² (e.g. driver_acc in a trackride timeseries.csv).
    #[arg(long)]
    column: String,
    /// Time column, s.
    #[arg(long, default_value = "t")]
    time_column: String,
    /// Leave out the first S seconds (e.g. a fade-in).
    #[arg(long, value_name = "S", default_value_t = 0.0)]
    skip_s: f64,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let f = trackride_study::input_file::open(&a.file, trackride_study::input_file::MAX_CSV_BYTES)
        .with_context(|| format!("cannot read {}", a.file.display()))?;
    let samples = trackride_comfort::samples::read_column(f, &a.time_column, &a.column)
        .map_err(|e| anyhow!("{}: {e}", a.file.display()))?;
    if !(a.skip_s.is_finite() && a.skip_s >= 0.0) {
        return Err(anyhow!(
            "--skip-s: must be a non-negative number, got {}",
            a.skip_s
        ));
    }
    let skip = ((a.skip_s * samples.fs_hz).round() as usize).min(samples.values.len());
    let report =
        trackride_comfort::report::vertical_comfort(&samples.values[skip..], samples.fs_hz)
            .map_err(|e| anyhow!("{}: column `{}`: {e}", a.file.display(), a.column))?;
    crate::json_output::finite(&report, &a.file)?;
    if a.json {
        println!("{}", crate::json_output::pretty(&report, &a.file)?);
    } else {
        println!(
            "ride comfort of `{}` in {} ({:.1} Hz, {:.1} s)",
            a.column,
            a.file.display(),
            samples.fs_hz,
            report.duration_s
        );
        print!("{}", report.to_text());
    }
    Ok(())
}
