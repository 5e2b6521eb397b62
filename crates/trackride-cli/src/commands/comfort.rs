//! `trackride comfort FILE.csv --column NAME`: ride comfort of an acceleration record,
//! measured or simulated: a vertical one by ISO 2631-1:1997 (Wk), the old ISO 2631 FDP and
//! absorbed power; a rotational one (pitch, roll, yaw) by ISO 2631-1's rotational weighting We.

use anyhow::{Context, Result, anyhow};
use std::path::PathBuf;
use trackride_comfort::rotational::{RotationAxis, rotational_comfort};

#[derive(clap::Args)]
pub struct Args {
    /// CSV file with a header row and uniformly sampled rows.
    file: PathBuf,
    /// Column holding the acceleration: vertical in m/s² (e.g. driver_acc in a trackride
    /// timeseries.csv) or rotational in rad/s² (pitch_acc, roll_acc).
    #[arg(long)]
    column: String,
    /// What the column holds [default: pitch, roll or yaw when its name says so, else vertical].
    #[arg(long, value_enum, value_name = "KIND")]
    signal: Option<SignalArg>,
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

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum SignalArg {
    /// Vertical acceleration, m/s²: Wk, FDP, absorbed power.
    Vertical,
    /// Pitch acceleration, rad/s²: We, k = 0.40 m/rad.
    Pitch,
    /// Roll acceleration, rad/s²: We, k = 0.63 m/rad.
    Roll,
    /// Yaw acceleration, rad/s²: We, k = 0.20 m/rad.
    Yaw,
}

/// The signal a column holds by its name: a rotation when it names one.
fn signal_of(column: &str) -> SignalArg {
    let c = column.to_ascii_lowercase();
    if c.contains("pitch") {
        SignalArg::Pitch
    } else if c.contains("roll") {
        SignalArg::Roll
    } else if c.contains("yaw") {
        SignalArg::Yaw
    } else {
        SignalArg::Vertical
    }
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
    let signal = a.signal.unwrap_or_else(|| signal_of(&a.column));
    let values = &samples.values[skip..];
    let axis = match signal {
        SignalArg::Vertical => None,
        SignalArg::Pitch => Some(RotationAxis::Pitch),
        SignalArg::Roll => Some(RotationAxis::Roll),
        SignalArg::Yaw => Some(RotationAxis::Yaw),
    };
    let why = if a.signal.is_some() {
        "as --signal says"
    } else {
        "by its name; --signal sets it"
    };
    let Some(axis) = axis else {
        let report = trackride_comfort::report::vertical_comfort(values, samples.fs_hz)
            .map_err(|e| anyhow!("{}: column `{}`: {e}", a.file.display(), a.column))?;
        crate::json_output::finite(&report, &a.file)?;
        if a.json {
            println!("{}", crate::json_output::pretty(&report, &a.file)?);
        } else {
            println!(
                "ride comfort of `{}` in {} ({:.1} Hz, {:.1} s), a vertical acceleration ({why})",
                a.column,
                a.file.display(),
                samples.fs_hz,
                report.duration_s
            );
            print!("{}", report.to_text());
        }
        return Ok(());
    };
    let report = rotational_comfort(values, samples.fs_hz, axis)
        .map_err(|e| anyhow!("{}: column `{}`: {e}", a.file.display(), a.column))?;
    crate::json_output::finite(&report, &a.file)?;
    if a.json {
        println!("{}", crate::json_output::pretty(&report, &a.file)?);
    } else {
        println!(
            "ride comfort of `{}` in {} ({:.1} Hz, {:.1} s), a {} acceleration in rad/s² ({why}): ISO 2631-1's rotational weighting We",
            a.column,
            a.file.display(),
            samples.fs_hz,
            report.duration_s,
            axis.name()
        );
        print!("{}", report.to_text());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_are_known_by_their_column_names() {
        assert_eq!(signal_of("pitch_acc"), SignalArg::Pitch);
        assert_eq!(signal_of("roll_acc"), SignalArg::Roll);
        assert_eq!(signal_of("Yaw rate"), SignalArg::Yaw);
        assert_eq!(signal_of("driver_acc"), SignalArg::Vertical);
        assert_eq!(signal_of("bounce_acc"), SignalArg::Vertical);
    }
}
