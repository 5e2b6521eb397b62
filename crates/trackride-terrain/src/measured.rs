//! Measured road profiles from CSV: a header with `distance_m,left_m,right_m` (any order, other
//! columns ignored, `#` comment lines skipped), then one row per station along the road.

use crate::profile::Profile;
use std::io::Read;

/// Most samples a resampled profile may have (5000 km at 0.05 m).
const MAX_SAMPLES: usize = 100_000_000;

/// A required CSV column.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Column {
    Distance,
    Left,
    Right,
}

impl Column {
    pub const ALL: [Column; 3] = [Column::Distance, Column::Left, Column::Right];

    pub fn name(self) -> &'static str {
        match self {
            Column::Distance => "distance_m",
            Column::Left => "left_m",
            Column::Right => "right_m",
        }
    }
}

impl std::fmt::Display for Column {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// What is wrong at a [`MeasuredError`]'s line.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MeasuredErrorKind {
    #[error("a header line naming the columns distance_m,left_m,right_m is required")]
    MissingHeader,
    #[error("the header has no column {0}")]
    MissingColumn(Column),
    #[error("the header names column {0} twice")]
    DuplicateColumn(Column),
    #[error("the row has no cell for this column")]
    MissingCell,
    #[error("`{text}` is not a number")]
    NotANumber { text: String },
    #[error("`{text}` is not a finite number")]
    NotFinite { text: String },
    #[error("distance {value_m} m does not increase on the previous row's {previous_m} m")]
    NotIncreasing { previous_m: f64, value_m: f64 },
    #[error("a profile needs at least 2 data rows, found {rows}")]
    TooFewRows { rows: usize },
    #[error(
        "resampling at the median step {step_m:.6} m would need {samples:.0} samples (limit {limit})"
    )]
    TooManySamples {
        step_m: f64,
        samples: f64,
        limit: usize,
    },
    #[error("cannot read the CSV: {message}")]
    Read { message: String },
}

/// A CSV problem with its 1-based line (the header is line 1) and, where it applies, the column.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("line {line}{}: {kind}", column_suffix(*.column))]
pub struct MeasuredError {
    pub line: u64,
    pub column: Option<Column>,
    pub kind: MeasuredErrorKind,
}

fn column_suffix(column: Option<Column>) -> String {
    column.map(|c| format!(", column {c}")).unwrap_or_default()
}

impl MeasuredError {
    fn at(line: u64, column: Option<Column>, kind: MeasuredErrorKind) -> MeasuredError {
        MeasuredError { line, column, kind }
    }
}

/// Reads a measured profile. Distances must be strictly increasing; they are shifted so the
/// first row is s = 0. Rows on a uniform step (to 1e-9 relative) are taken as they are;
/// otherwise both tracks are resampled linearly onto a grid at the median step.
pub fn read_csv<R: Read>(r: R) -> Result<Profile, MeasuredError> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(r);
    let read_error = |e: csv::Error| {
        let line = e.position().map_or(0, csv::Position::line);
        MeasuredError::at(
            line,
            None,
            MeasuredErrorKind::Read {
                message: e.to_string(),
            },
        )
    };
    let line_of = |rec: &csv::StringRecord| rec.position().map_or(0, csv::Position::line);

    let mut record = csv::StringRecord::new();
    if !reader.read_record(&mut record).map_err(read_error)? {
        return Err(MeasuredError::at(1, None, MeasuredErrorKind::MissingHeader));
    }
    let header_line = line_of(&record);
    let index = header_indices(&record, header_line)?;

    let (mut distance, mut left, mut right) = (Vec::new(), Vec::new(), Vec::new());
    let mut last_line = header_line;
    while reader.read_record(&mut record).map_err(read_error)? {
        let line = line_of(&record);
        let cell = |column: Column| -> Result<f64, MeasuredError> {
            let i = index[column as usize];
            let text = record.get(i).ok_or_else(|| {
                MeasuredError::at(line, Some(column), MeasuredErrorKind::MissingCell)
            })?;
            let value: f64 = text.parse().map_err(|_| {
                let kind = MeasuredErrorKind::NotANumber {
                    text: text.to_owned(),
                };
                MeasuredError::at(line, Some(column), kind)
            })?;
            if !value.is_finite() {
                let kind = MeasuredErrorKind::NotFinite {
                    text: text.to_owned(),
                };
                return Err(MeasuredError::at(line, Some(column), kind));
            }
            Ok(value)
        };
        let d = cell(Column::Distance)?;
        if let Some(&previous_m) = distance.last()
            && d <= previous_m
        {
            let kind = MeasuredErrorKind::NotIncreasing {
                previous_m,
                value_m: d,
            };
            return Err(MeasuredError::at(line, Some(Column::Distance), kind));
        }
        left.push(cell(Column::Left)?);
        right.push(cell(Column::Right)?);
        distance.push(d);
        last_line = line;
    }
    if distance.len() < 2 {
        let kind = MeasuredErrorKind::TooFewRows {
            rows: distance.len(),
        };
        return Err(MeasuredError::at(last_line, None, kind));
    }
    uniform_profile(&distance, left, right).map_err(|kind| MeasuredError::at(last_line, None, kind))
}

/// Column positions in `Column::ALL` order, or the header error.
fn header_indices(header: &csv::StringRecord, line: u64) -> Result<[usize; 3], MeasuredError> {
    if header.iter().all(|cell| cell.parse::<f64>().is_ok()) {
        return Err(MeasuredError::at(
            line,
            None,
            MeasuredErrorKind::MissingHeader,
        ));
    }
    let mut index = [0; 3];
    for column in Column::ALL {
        let mut hits = header
            .iter()
            .enumerate()
            .filter(|(_, h)| *h == column.name());
        let (i, _) = hits.next().ok_or_else(|| {
            MeasuredError::at(line, Some(column), MeasuredErrorKind::MissingColumn(column))
        })?;
        if hits.next().is_some() {
            let kind = MeasuredErrorKind::DuplicateColumn(column);
            return Err(MeasuredError::at(line, Some(column), kind));
        }
        index[column as usize] = i;
    }
    Ok(index)
}

/// The profile on a uniform grid at the median step from the first distance.
fn uniform_profile(
    distance: &[f64],
    left: Vec<f64>,
    right: Vec<f64>,
) -> Result<Profile, MeasuredErrorKind> {
    let mut steps: Vec<f64> = distance.windows(2).map(|w| w[1] - w[0]).collect();
    steps.sort_by(f64::total_cmp);
    let mid = steps.len() / 2;
    let step_m = if steps.len() % 2 == 1 {
        steps[mid]
    } else {
        0.5 * (steps[mid - 1] + steps[mid])
    };
    let uniform = steps.iter().all(|h| (h - step_m).abs() <= 1e-9 * step_m);
    let (left, right) = if uniform {
        (left, right)
    } else {
        let span_m = distance[distance.len() - 1] - distance[0];
        let samples = (span_m / step_m * (1.0 + 1e-12)).floor() + 1.0;
        if samples > MAX_SAMPLES as f64 {
            return Err(MeasuredErrorKind::TooManySamples {
                step_m,
                samples,
                limit: MAX_SAMPLES,
            });
        }
        resample(distance, &left, &right, step_m, samples as usize)
    };
    Profile::new(step_m, left, right).map_err(|e| MeasuredErrorKind::Read {
        message: e.to_string(),
    })
}

/// Linear interpolation of both tracks at `distance[0] + k · step_m`, k < samples.
fn resample(
    distance: &[f64],
    left: &[f64],
    right: &[f64],
    step_m: f64,
    samples: usize,
) -> (Vec<f64>, Vec<f64>) {
    let mut out_left = Vec::with_capacity(samples);
    let mut out_right = Vec::with_capacity(samples);
    let last = distance.len() - 1;
    let mut j = 0;
    for k in 0..samples {
        let d = (distance[0] + k as f64 * step_m).min(distance[last]);
        while j + 1 < last && distance[j + 1] < d {
            j += 1;
        }
        let f = ((d - distance[j]) / (distance[j + 1] - distance[j])).clamp(0.0, 1.0);
        out_left.push(left[j] + f * (left[j + 1] - left[j]));
        out_right.push(right[j] + f * (right[j + 1] - right[j]));
    }
    (out_left, out_right)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::Track;
    use approx::assert_relative_eq;

    #[test]
    fn uniform_rows_are_taken_as_they_are() {
        let csv = "distance_m,left_m,right_m\n10.0,0.1,-0.1\n10.1,0.2,-0.2\n10.2,0.15,0.0\n";
        let p = read_csv(csv.as_bytes()).unwrap();
        assert_eq!(p.len(), 3);
        assert_relative_eq!(p.spacing_m(), 0.1, max_relative = 1e-12);
        assert_eq!(p.track(Track::Left), &[0.1, 0.2, 0.15]);
        assert_eq!(p.track(Track::Right), &[-0.1, -0.2, 0.0]);
    }

    #[test]
    fn columns_may_come_in_any_order_with_extras_and_comments() {
        let csv = "# survey 3\nright_m, note ,distance_m,left_m\n1,a,0,2\n3,b,0.5,4\n";
        let p = read_csv(csv.as_bytes()).unwrap();
        assert_eq!(p.track(Track::Left), &[2.0, 4.0]);
        assert_eq!(p.track(Track::Right), &[1.0, 3.0]);
        assert_eq!(p.spacing_m(), 0.5);
    }

    #[test]
    fn non_uniform_rows_are_resampled_at_the_median_step() {
        // Steps 0.1, 0.1, 0.3, 0.1 → median 0.1; a linear road resamples exactly.
        let d = [0.0, 0.1, 0.2, 0.5, 0.6];
        let mut csv = String::from("distance_m,left_m,right_m\n");
        for x in d {
            csv += &format!("{x},{},{}\n", 2.0 * x, -x);
        }
        let p = read_csv(csv.as_bytes()).unwrap();
        assert_relative_eq!(p.spacing_m(), 0.1, max_relative = 1e-12);
        assert_eq!(p.len(), 7);
        for (k, (&l, &r)) in p
            .track(Track::Left)
            .iter()
            .zip(p.track(Track::Right))
            .enumerate()
        {
            let s = k as f64 * p.spacing_m();
            assert_relative_eq!(l, 2.0 * s, epsilon = 1e-12);
            assert_relative_eq!(r, -s, epsilon = 1e-12);
        }
    }

    #[test]
    fn errors_name_line_column_and_reason() {
        let err = |text: &str| read_csv(text.as_bytes()).unwrap_err();
        let e = err("distance_m,left_m\n0,1\n");
        assert_eq!((e.line, e.column), (1, Some(Column::Right)));
        assert_eq!(e.kind, MeasuredErrorKind::MissingColumn(Column::Right));

        let e = err("distance_m,left_m,right_m\n0,1,2\n0.1,x1,2\n");
        assert_eq!((e.line, e.column), (3, Some(Column::Left)));
        assert_eq!(e.to_string(), "line 3, column left_m: `x1` is not a number");

        let e = err("distance_m,left_m,right_m\n0,1,2\n0.1,1,2\n0.05,1,2\n");
        assert_eq!((e.line, e.column), (4, Some(Column::Distance)));
        assert!(matches!(e.kind, MeasuredErrorKind::NotIncreasing { .. }));

        let e = err("0,1,2\n0.1,1,2\n");
        assert_eq!((e.line, e.kind), (1, MeasuredErrorKind::MissingHeader));

        let e = err("distance_m,left_m,right_m\n0,1,2\n");
        assert_eq!(e.kind, MeasuredErrorKind::TooFewRows { rows: 1 });

        let e = err("distance_m,left_m,right_m\n0,1,2\n1,1\n");
        assert_eq!(
            (e.line, e.column, e.kind),
            (3, Some(Column::Right), MeasuredErrorKind::MissingCell)
        );

        let e = err("distance_m,left_m,right_m\n0,1,2\n1,inf,2\n");
        assert_eq!((e.line, e.column), (3, Some(Column::Left)));

        assert_eq!(err("").kind, MeasuredErrorKind::MissingHeader);
        let e = err("distance_m,left_m,right_m,left_m\n");
        assert_eq!(e.kind, MeasuredErrorKind::DuplicateColumn(Column::Left));
    }
}
