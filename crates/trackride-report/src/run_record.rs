//! A run's `timeseries.csv` read for the report in one pass and bounded memory: per column
//! its statistics over the statistics window and a [`MinMaxTrace`] of the whole record; in
//! full only the four accelerations whose spectra the report draws. Stations and what each
//! holds (gas pressure or bar torque, damper power, …) are found from the header, so any
//! station count and any mix of spring kinds is read the same way.

use crate::error::ReportError;
use crate::min_max_trace::MinMaxTrace;
use std::io::Read;

// The hull and driver columns every time series has, and what a per-station column holds:
// the column table of trackride-scenario (`columns`), listed in docs/OUTPUTS.md.
pub use trackride_scenario::columns::StationQuantity;
pub use trackride_scenario::series::HULL_COLUMNS;

/// Length of the stretch at the start of the statistics window kept at full resolution for
/// the per-station time histories, s, and the most samples it keeps.
pub const ZOOM_S: f64 = 2.0;
const ZOOM_MAX_SAMPLES: usize = 5000;
/// Length of road kept at full resolution after the fade-in ramp, m.
pub const TERRAIN_ZOOM_M: f64 = 25.0;
const TERRAIN_ZOOM_MAX_SAMPLES: usize = 20_000;

/// The columns kept in full (over the statistics window) for their spectra.
pub const SPECTRUM_COLUMNS: [&str; 4] = ["driver_acc", "bounce_acc", "pitch_acc", "roll_acc"];

/// Statistics of one column: over the statistics window, and its first value (t = 0, static
/// equilibrium for the motions).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColumnStats {
    pub first: f64,
    pub min: f64,
    pub max: f64,
    sum: f64,
    sum_sq: f64,
    pub count: u64,
}

impl Default for ColumnStats {
    fn default() -> Self {
        ColumnStats {
            first: f64::NAN,
            min: f64::INFINITY,
            max: f64::NEG_INFINITY,
            sum: 0.0,
            sum_sq: 0.0,
            count: 0,
        }
    }
}

impl ColumnStats {
    fn add(&mut self, v: f64) {
        if v.is_finite() {
            self.min = self.min.min(v);
            self.max = self.max.max(v);
            self.sum += v;
            self.sum_sq += v * v;
            self.count += 1;
        }
    }
    pub fn mean(&self) -> f64 {
        if self.count == 0 {
            f64::NAN
        } else {
            self.sum / self.count as f64
        }
    }
    pub fn rms(&self) -> f64 {
        if self.count == 0 {
            f64::NAN
        } else {
            (self.sum_sq / self.count as f64).sqrt()
        }
    }
    /// Largest magnitude.
    pub fn peak(&self) -> f64 {
        if self.count == 0 {
            f64::NAN
        } else {
            self.min.abs().max(self.max.abs())
        }
    }
}

/// The columns of one station, in the header's order.
#[derive(Clone, Debug, PartialEq)]
pub struct StationColumns {
    pub id: String,
    pub columns: Vec<(StationQuantity, usize)>,
}

impl StationColumns {
    pub fn column(&self, q: StationQuantity) -> Option<usize> {
        self.columns.iter().find(|(k, _)| *k == q).map(|(_, c)| *c)
    }
    /// The side: the letters before the station number ("L" of "L3").
    pub fn side(&self) -> &str {
        let end = self
            .id
            .find(|c: char| c.is_ascii_digit())
            .unwrap_or(self.id.len());
        &self.id[..end]
    }
}

/// The record as the report uses it.
#[derive(Clone, Debug)]
pub struct RunRecord {
    pub names: Vec<String>,
    pub stats: Vec<ColumnStats>,
    /// Every column against time (the `t` column's own trace is unused).
    pub traces: Vec<MinMaxTrace>,
    pub stations: Vec<StationColumns>,
    pub rows: usize,
    pub t_first_s: f64,
    pub t_last_s: f64,
    /// Distance of the leading wheel at the first and last row, m.
    pub distance_first_m: f64,
    pub distance_last_m: f64,
    /// Sample rate from the time column, Hz.
    pub fs_hz: f64,
    /// The statistics window's samples of `SPECTRUM_COLUMNS`, in that order.
    pub window: Vec<Vec<f64>>,
    /// Every column over the first `ZOOM_S` of the statistics window, at full resolution.
    pub zoom: Vec<Vec<f64>>,
    pub statistics_from_s: f64,
    /// True when the file had a units row under its header.
    pub units_row: bool,
}

impl RunRecord {
    /// Index of a column by name.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.names.iter().position(|n| n == name)
    }

    /// Statistics of a column by name.
    pub fn stats_of(&self, name: &str) -> Option<&ColumnStats> {
        self.column(name).map(|c| &self.stats[c])
    }

    /// A column's samples over the zoom stretch (`ZOOM_S` from the statistics start).
    pub fn zoom_of(&self, name: &str) -> Option<&[f64]> {
        self.column(name).map(|c| self.zoom[c].as_slice())
    }

    /// A spectrum column's window samples.
    pub fn window_of(&self, name: &str) -> Option<&[f64]> {
        SPECTRUM_COLUMNS
            .iter()
            .position(|n| *n == name)
            .map(|i| self.window[i].as_slice())
    }

    /// The distance of the leading wheel at time `t_s` (the speed is constant).
    pub fn distance_at(&self, t_s: f64) -> f64 {
        let span = self.t_last_s - self.t_first_s;
        if span > 0.0 {
            self.distance_first_m
                + (self.distance_last_m - self.distance_first_m) * (t_s - self.t_first_s) / span
        } else {
            self.distance_first_m
        }
    }
}

/// Reads `timeseries.csv` (`source` names it in errors); statistics cover `t ≥
/// statistics_from_s`. A units row under the header (`--units-row`) is recognised and skipped.
pub fn read_run_record(
    reader: impl Read,
    source: &str,
    statistics_from_s: f64,
) -> Result<RunRecord, ReportError> {
    let bad = |line: usize, reason: String| ReportError::Input {
        file: source.to_string(),
        line,
        reason,
    };
    let mut csv = csv::ReaderBuilder::new()
        .has_headers(true)
        .from_reader(reader);
    let names: Vec<String> = csv
        .headers()
        .map_err(|e| bad(1, e.to_string()))?
        .iter()
        .map(|h| h.trim().to_string())
        .collect();
    let index = |name: &str| names.iter().position(|n| n == name);
    let mut hull = [0usize; HULL_COLUMNS.len()];
    for (slot, name) in hull.iter_mut().zip(HULL_COLUMNS) {
        *slot = index(name).ok_or_else(|| {
            bad(
                1,
                format!("no column `{name}`: is this a trackride timeseries.csv?"),
            )
        })?;
    }
    let spectrum: Vec<usize> = SPECTRUM_COLUMNS
        .iter()
        .map(|n| index(n).expect("a hull column"))
        .collect();
    let mut stations: Vec<StationColumns> = Vec::new();
    for (c, name) in names.iter().enumerate() {
        if let Some((q, id)) = StationQuantity::of(name) {
            match stations.iter_mut().find(|s| s.id == id) {
                Some(s) => s.columns.push((q, c)),
                None => stations.push(StationColumns {
                    id: id.to_string(),
                    columns: vec![(q, c)],
                }),
            }
        }
    }
    let (t_col, d_col) = (hull[0], hull[1]);
    let mut stats = vec![ColumnStats::default(); names.len()];
    let mut traces = vec![MinMaxTrace::new(); names.len()];
    let mut window: Vec<Vec<f64>> = vec![Vec::new(); SPECTRUM_COLUMNS.len()];
    let mut zoom: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
    let mut values = vec![0.0; names.len()];
    let mut rows = 0usize;
    let mut units_row = false;
    let (mut t_first, mut t_last) = (f64::NAN, f64::NAN);
    let (mut d_first, mut d_last) = (f64::NAN, f64::NAN);
    let mut record = csv::StringRecord::new();
    let mut line = 1usize;
    while csv
        .read_record(&mut record)
        .map_err(|e| bad(line + 1, e.to_string()))?
    {
        line += 1;
        if record.len() != names.len() {
            return Err(bad(
                line,
                format!(
                    "{} fields where the header has {}",
                    record.len(),
                    names.len()
                ),
            ));
        }
        if line == 2 && record.get(t_col).map(str::trim) == Some("s") {
            units_row = true;
            continue;
        }
        for (c, v) in values.iter_mut().enumerate() {
            let cell = record.get(c).unwrap_or("").trim();
            *v = cell.parse::<f64>().map_err(|_| {
                bad(
                    line,
                    format!("column `{}`: `{cell}` is not a number", names[c]),
                )
            })?;
        }
        let t = values[t_col];
        if !t.is_finite() || (t_last.is_finite() && t <= t_last) {
            return Err(bad(
                line,
                format!("time {t} does not follow {t_last}: the time column must increase"),
            ));
        }
        if rows == 0 {
            t_first = t;
            d_first = values[d_col];
            for (s, &v) in stats.iter_mut().zip(&values) {
                s.first = v;
            }
        }
        t_last = t;
        d_last = values[d_col];
        let in_window = t >= statistics_from_s - 1e-9;
        for (c, &v) in values.iter().enumerate() {
            traces[c].push(t, v);
            if in_window {
                stats[c].add(v);
            }
        }
        if in_window {
            for (w, &c) in window.iter_mut().zip(&spectrum) {
                w.push(values[c]);
            }
            if t < statistics_from_s + ZOOM_S && zoom[0].len() < ZOOM_MAX_SAMPLES {
                for (z, &v) in zoom.iter_mut().zip(&values) {
                    z.push(v);
                }
            }
        }
        rows += 1;
    }
    if rows < 16 {
        return Err(bad(
            line,
            format!("only {rows} rows: too short to report on"),
        ));
    }
    let fs_hz = (rows - 1) as f64 / (t_last - t_first);
    Ok(RunRecord {
        names,
        stats,
        traces,
        stations,
        rows,
        t_first_s: t_first,
        t_last_s: t_last,
        distance_first_m: d_first,
        distance_last_m: d_last,
        fs_hz,
        window,
        zoom,
        statistics_from_s,
        units_row,
    })
}

/// `terrain.csv` (`trackride terrain`, `simulate --report`): both tracks raw and enveloped
/// against distance, reduced like the time series.
#[derive(Clone, Debug)]
pub struct TerrainRecord {
    /// left raw, right raw, left enveloped, right enveloped.
    pub traces: [MinMaxTrace; 4],
    pub rows: usize,
    /// Distance and the four profiles over `TERRAIN_ZOOM_M` from the zoom start, in full.
    pub zoom_distance_m: Vec<f64>,
    pub zoom: [Vec<f64>; 4],
}

/// The columns of `terrain.csv` after `distance_m`, in [`TerrainRecord::traces`] order.
pub const TERRAIN_COLUMNS: [&str; 4] =
    ["left_m", "right_m", "left_enveloped_m", "right_enveloped_m"];

/// Reads `terrain.csv`; the stretch from `zoom_from_m` (the end of the fade-in ramp) over
/// `TERRAIN_ZOOM_M` is also kept at full resolution.
pub fn read_terrain_record(
    reader: impl Read,
    source: &str,
    zoom_from_m: f64,
) -> Result<TerrainRecord, ReportError> {
    let bad = |line: usize, reason: String| ReportError::Input {
        file: source.to_string(),
        line,
        reason,
    };
    let mut csv = csv::Reader::from_reader(reader);
    let names: Vec<String> = csv
        .headers()
        .map_err(|e| bad(1, e.to_string()))?
        .iter()
        .map(|h| h.trim().to_string())
        .collect();
    let find = |n: &str| {
        names.iter().position(|h| h == n).ok_or_else(|| {
            bad(
                1,
                format!("no column `{n}`: is this a trackride terrain.csv?"),
            )
        })
    };
    let d = find("distance_m")?;
    let cols = [
        find(TERRAIN_COLUMNS[0])?,
        find(TERRAIN_COLUMNS[1])?,
        find(TERRAIN_COLUMNS[2])?,
        find(TERRAIN_COLUMNS[3])?,
    ];
    let mut traces: [MinMaxTrace; 4] = std::array::from_fn(|_| MinMaxTrace::new());
    let mut rows = 0;
    let mut zoom_distance_m = Vec::new();
    let mut zoom: [Vec<f64>; 4] = std::array::from_fn(|_| Vec::new());
    for (i, rec) in csv.records().enumerate() {
        let rec = rec.map_err(|e| bad(i + 2, e.to_string()))?;
        let num = |c: usize| -> Result<f64, ReportError> {
            let cell = rec.get(c).unwrap_or("").trim();
            cell.parse::<f64>().map_err(|_| {
                bad(
                    i + 2,
                    format!("column `{}`: `{cell}` is not a number", names[c]),
                )
            })
        };
        let x = num(d)?;
        let in_zoom = x >= zoom_from_m
            && x < zoom_from_m + TERRAIN_ZOOM_M
            && zoom_distance_m.len() < TERRAIN_ZOOM_MAX_SAMPLES;
        if in_zoom {
            zoom_distance_m.push(x);
        }
        for ((trace, z), &c) in traces.iter_mut().zip(zoom.iter_mut()).zip(&cols) {
            let v = num(c)?;
            trace.push(x, v);
            if in_zoom {
                z.push(v);
            }
        }
        rows += 1;
    }
    if rows < 2 {
        return Err(bad(rows + 1, "fewer than two rows".into()));
    }
    Ok(TerrainRecord {
        traces,
        rows,
        zoom_distance_m,
        zoom,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A small time series with 3 stations per side, gas pressure at L*, bar torque at R*.
    fn csv(rows: usize, units_row: bool) -> String {
        let mut h: Vec<String> = HULL_COLUMNS.iter().map(|s| s.to_string()).collect();
        let ids = ["L1", "L2", "L3", "R1", "R2", "R3"];
        for id in ids {
            h.push(format!("arm_angle_{id}_rad"));
        }
        for id in ids {
            h.push(format!("pad_force_{id}_n"));
        }
        for id in &ids[..3] {
            h.push(format!("gas_pressure_{id}_bar"));
        }
        for id in &ids[3..] {
            h.push(format!("bar_torque_{id}_n_m"));
        }
        for id in ids {
            h.push(format!("road_{id}_m"));
        }
        let mut s = h.join(",") + "\n";
        if units_row {
            let mut u = vec!["s"; h.len()];
            u[1] = "m";
            s += &(u.join(",") + "\n");
        }
        for i in 0..rows {
            let t = i as f64 * 0.01;
            let mut row = vec![t, t * 10.0];
            row.extend((2..h.len()).map(|c| (c as f64) + (t * c as f64).sin()));
            s += &(row
                .iter()
                .map(|v| v.to_string())
                .collect::<Vec<_>>()
                .join(",")
                + "\n");
        }
        s
    }

    #[test]
    fn stations_and_their_quantities_come_from_the_header() {
        let r = read_run_record(csv(200, false).as_bytes(), "ts.csv", 0.5).unwrap();
        let ids: Vec<&str> = r.stations.iter().map(|s| s.id.as_str()).collect();
        assert_eq!(ids, ["L1", "L2", "L3", "R1", "R2", "R3"]);
        assert!(r.stations[0].column(StationQuantity::GasPressure).is_some());
        assert!(r.stations[0].column(StationQuantity::BarTorque).is_none());
        assert!(r.stations[4].column(StationQuantity::BarTorque).is_some());
        assert_eq!(r.stations[4].side(), "R");
        assert_eq!(r.rows, 200);
        assert!((r.fs_hz - 100.0).abs() < 1e-9);
        // the window starts at t = 0.5 s: 150 samples
        assert_eq!(r.window_of("driver_acc").unwrap().len(), 150);
        assert_eq!(r.stats_of("bounce").unwrap().count, 150);
        assert!((r.distance_at(1.0) - 10.0).abs() < 1e-9);
        // the zoom keeps ZOOM_S (2 s) from 0.5 s: all 150 samples of this short record
        assert_eq!(r.zoom_of("t").unwrap().len(), 150);
        assert_eq!(r.zoom_of("t").unwrap()[0], 0.5);
    }

    #[test]
    fn a_units_row_is_skipped() {
        let a = read_run_record(csv(50, false).as_bytes(), "a", 0.0).unwrap();
        let b = read_run_record(csv(50, true).as_bytes(), "b", 0.0).unwrap();
        assert!(b.units_row && !a.units_row);
        assert_eq!(a.rows, b.rows);
        assert_eq!(a.stats, b.stats);
    }

    #[test]
    fn bad_input_names_the_file_line_and_column() {
        let e = read_run_record("t,distance\n0,0\n".as_bytes(), "x.csv", 0.0).unwrap_err();
        assert!(
            e.to_string().contains("x.csv") && e.to_string().contains("`bounce`"),
            "{e}"
        );
        let text = csv(20, false).replacen("\n0.05,", "\n0.05x,", 1);
        let e = read_run_record(text.as_bytes(), "y.csv", 0.0).unwrap_err();
        let m = e.to_string();
        assert!(m.contains("y.csv:7") && m.contains("`0.05x`"), "{m}");
    }
}
