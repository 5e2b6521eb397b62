//! Reading a uniformly sampled signal from a CSV with a time column.

use std::io::Read;

use thiserror::Error;

/// Relative tolerance on each time step against the mean step.
pub const TIME_STEP_RELATIVE_TOLERANCE: f64 = 1e-6;

/// A uniformly sampled signal.
#[derive(Debug, Clone, PartialEq)]
pub struct Samples {
    /// Sample rate, 1 / mean time step ((t_last − t_first) / (N − 1)).
    pub fs_hz: f64,
    /// Time of the first sample, s.
    pub start_time_s: f64,
    pub values: Vec<f64>,
}

/// Why a CSV could not be read as a signal; lines are 1-based and count the header.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SamplesError {
    #[error("{}malformed CSV: {reason}", line.map(|l| format!("line {l}: ")).unwrap_or_default())]
    Csv { line: Option<u64>, reason: String },
    #[error("no {role} column named \"{column}\" in the header (columns: {available})")]
    MissingColumn {
        role: &'static str,
        column: String,
        available: String,
    },
    #[error("line {line}, column \"{column}\": \"{value}\" is not a number")]
    NotNumeric {
        line: u64,
        column: String,
        value: String,
    },
    #[error("line {line}, column \"{column}\": {value} is not finite")]
    NonFinite {
        line: u64,
        column: String,
        value: f64,
    },
    #[error("{rows} data rows: at least 2 are needed to know the sample rate")]
    TooFewRows { rows: usize },
    #[error(
        "line {line}, column \"{column}\": time {time_s} s does not increase (previous {previous_s} s)"
    )]
    NonIncreasingTime {
        line: u64,
        column: String,
        previous_s: f64,
        time_s: f64,
    },
    #[error(
        "line {line}, column \"{column}\": time step {step_s:.6e} s differs from the typical \
         (median) step {median_step_s:.6e} s by more than {tolerance_s:.2e} s; the data must be \
         uniformly sampled (resample it first)"
    )]
    NonUniformTime {
        line: u64,
        column: String,
        step_s: f64,
        median_step_s: f64,
        tolerance_s: f64,
    },
}

/// Read the column `column` of a CSV (header required, fields trimmed) sampled at the times in
/// `time_column` (seconds), and the sample rate. A units row under the header (a first row in
/// which no field is a number, as `trackride simulate --units-row` writes) is skipped.
///
/// Sampling must be uniform: each step may differ from the median step by at most
/// 1e-6 × mean step plus the printed resolution of its two timestamps (a time written with d
/// decimals carries ±½·10⁻ᵈ of rounding; the resolution of a row is the finest among it and the
/// 8 rows either side, since "0.02" may be 0.0200 with its zeros dropped). Times printed no
/// finer than the step itself ("%.3f" at 1 kHz) cannot reveal one dropped sample: such data are
/// also a valid rounding of a slightly slower uniform rate.
pub fn read_column<R: Read>(
    r: R,
    time_column: &str,
    column: &str,
) -> Result<Samples, SamplesError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(true)
        .trim(csv::Trim::All)
        .from_reader(r);
    let header = reader.headers().map_err(csv_error)?.clone();
    let find = |name: &str, role| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| SamplesError::MissingColumn {
                role,
                column: name.to_string(),
                available: header.iter().collect::<Vec<_>>().join(", "),
            })
    };
    let (ti, vi) = (find(time_column, "time")?, find(column, "value")?);

    let mut times = Vec::new();
    let mut quanta = Vec::new();
    let mut lines = Vec::new();
    let mut values = Vec::new();
    for (k, record) in reader.records().enumerate() {
        let record = record.map_err(csv_error)?;
        if k == 0 && record.iter().all(|f| f.parse::<f64>().is_err()) {
            continue;
        }
        let line = record.position().map_or(0, |p| p.line());
        let cell = |i: usize, name: &str| -> Result<(f64, &str), SamplesError> {
            let text = record.get(i).unwrap_or("");
            let value: f64 = text.parse().map_err(|_| SamplesError::NotNumeric {
                line,
                column: name.to_string(),
                value: text.to_string(),
            })?;
            if !value.is_finite() {
                return Err(SamplesError::NonFinite {
                    line,
                    column: name.to_string(),
                    value,
                });
            }
            Ok((value, text))
        };
        let (t, t_text) = cell(ti, time_column)?;
        let (v, _) = cell(vi, column)?;
        if let Some(&prev) = times.last()
            && t <= prev
        {
            return Err(SamplesError::NonIncreasingTime {
                line,
                column: time_column.to_string(),
                previous_s: prev,
                time_s: t,
            });
        }
        times.push(t);
        quanta.push(printed_resolution(t_text));
        lines.push(line);
        values.push(v);
    }
    if values.len() < 2 {
        return Err(SamplesError::TooFewRows { rows: values.len() });
    }

    let n = times.len();
    let mut steps: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let median_step_s = steps[steps.len() / 2];
    let resolution = local_resolution(&quanta);
    for i in 1..n {
        let step_s = times[i] - times[i - 1];
        let tolerance_s = TIME_STEP_RELATIVE_TOLERANCE * median_step_s
            + 0.5 * (resolution[i] + resolution[i - 1]);
        if (step_s - median_step_s).abs() > tolerance_s {
            return Err(SamplesError::NonUniformTime {
                line: lines[i],
                column: time_column.to_string(),
                step_s,
                median_step_s,
                tolerance_s,
            });
        }
    }
    let mean_step_s = (times[n - 1] - times[0]) / (n - 1) as f64;
    Ok(Samples {
        fs_hz: 1.0 / mean_step_s,
        start_time_s: times[0],
        values,
    })
}

/// Rows either side whose printed resolution is pooled (see `read_column`).
const RESOLUTION_NEIGHBOURS: usize = 8;

/// Finest printed resolution among each row's neighbours: a writer that drops trailing zeros
/// prints 0.02 for 0.0200, so one cell alone overstates its rounding.
fn local_resolution(quanta: &[f64]) -> Vec<f64> {
    (0..quanta.len())
        .map(|i| {
            let lo = i.saturating_sub(RESOLUTION_NEIGHBOURS);
            let hi = (i + RESOLUTION_NEIGHBOURS + 1).min(quanta.len());
            quanta[lo..hi].iter().copied().fold(f64::INFINITY, f64::min)
        })
        .collect()
}

/// Unit of the last printed digit of a number: "0.001" → 1e-3, "12" → 1, "2.50e-3" → 1e-5.
fn printed_resolution(text: &str) -> f64 {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (text, 0),
    };
    let decimals = mantissa.find('.').map_or(0, |i| mantissa.len() - i - 1) as i32;
    10f64.powi(exponent - decimals)
}

fn csv_error(e: csv::Error) -> SamplesError {
    SamplesError::Csv {
        line: e.position().map(|p| p.line()),
        reason: e.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn printed_resolution_of_common_forms() {
        assert_eq!(printed_resolution("0.001"), 1e-3);
        assert_eq!(printed_resolution("12"), 1.0);
        assert!((printed_resolution("2.50e-3") - 1e-5).abs() < 1e-20);
        assert!((printed_resolution("1E2") - 100.0).abs() < 1e-12);
    }

    #[test]
    fn resolution_is_pooled_over_neighbours() {
        let q = [1.0, 1e-2, 1e-3, 1e-2, 1e-2];
        assert_eq!(local_resolution(&q), vec![1e-3; 5]);
    }

    #[test]
    fn a_units_row_under_the_header_is_skipped() {
        let text = "t,a\ns,m/s^2\n0,1\n0.5,2\n1,3\n";
        let s = read_column(text.as_bytes(), "t", "a").unwrap();
        assert_eq!(s.values, vec![1.0, 2.0, 3.0]);
        assert!((s.fs_hz - 2.0).abs() < 1e-12);
        // a non-numeric value in a data row is still an error
        let bad = "t,a\n0,1\n0.5,x\n";
        assert!(matches!(
            read_column(bad.as_bytes(), "t", "a"),
            Err(SamplesError::NotNumeric { line: 3, .. })
        ));
    }

    #[test]
    fn reads_rounded_timestamps_at_their_true_rate() {
        // 3 kHz written with 4 decimals: steps alternate 0.0003 and 0.0004.
        let mut csv = String::from("t,a\n");
        for i in 0..300 {
            csv.push_str(&format!("{:.4},{}\n", i as f64 / 3000.0, i));
        }
        let s = read_column(csv.as_bytes(), "t", "a").unwrap();
        assert!((s.fs_hz / 3000.0 - 1.0).abs() < 1e-3);
        assert_eq!(s.values.len(), 300);
        assert_eq!(s.values[299], 299.0);
    }
}
