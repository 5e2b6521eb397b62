//! `timeseries.csv`: one row per output sample, streamed to disk as the run goes (memory
//! stays flat), committed only when the run succeeds. Units: SI (m, rad, m/s², rad/s², N);
//! gas pressures in bar gauge, as the column names say.
//!
//! Time and distance are written as the shortest text that reads back to the same f64; every
//! other column as the shortest text of its nearest f32 (about 7 significant digits: 0.01 N on
//! a 100 kN force), which halves the file and its formatting time. The summary and the
//! comfort analysis use the full values.

use crate::files::AtomicFile;
use anyhow::{Context, Result, anyhow};
use std::io::Write;
use std::path::Path;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;
use trackride_core::vehicle::{STATIONS, StationId};
use trackride_core::{Observer, Sample};

/// Column names, in order.
pub fn header() -> Vec<String> {
    let mut h: Vec<String> = [
        "t",
        "distance",
        "bounce",
        "pitch",
        "roll",
        "bounce_acc",
        "pitch_acc",
        "roll_acc",
        "driver_acc",
        "driver_disp",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for (what, unit) in [
        ("arm_angle", "rad"),
        ("pad_force", "n"),
        ("gas_pressure", "bar"),
        ("road", "m"),
    ] {
        h.extend(StationId::all().map(|id| format!("{what}_{id}_{unit}")));
    }
    h
}

/// Values per row, in `header()` order.
const COLUMNS: usize = 10 + 4 * STATIONS;
/// Rows handed to the writer thread at a time.
const BATCH_ROWS: usize = 512;
/// Batches in flight: bounds the memory however long the run.
const BATCHES_IN_FLIGHT: usize = 4;

/// Streams samples to a CSV file. The simulation thread only copies each sample's numbers into
/// a batch; a writer thread formats them (ryu, shortest round-trip) and writes, so formatting
/// runs beside the integration instead of after it. Batches are recycled: no allocation per
/// row and memory bounded by `BATCHES_IN_FLIGHT`.
pub struct TimeseriesCsv {
    batch: Vec<f64>,
    full: Option<SyncSender<Vec<f64>>>,
    empty: Receiver<Vec<f64>>,
    writer: Option<JoinHandle<std::io::Result<AtomicFile>>>,
}

impl TimeseriesCsv {
    pub fn create(path: &Path) -> Result<TimeseriesCsv> {
        let mut file = AtomicFile::create(path)?;
        writeln!(file.file(), "{}", header().join(","))?;
        let (full, batches) = sync_channel::<Vec<f64>>(BATCHES_IN_FLIGHT);
        let (recycle, empty) = sync_channel::<Vec<f64>>(BATCHES_IN_FLIGHT + 2);
        let writer = std::thread::Builder::new()
            .name("timeseries.csv".into())
            .spawn(move || write_batches(file, batches, recycle))
            .context("cannot start the timeseries writer thread")?;
        Ok(TimeseriesCsv {
            batch: Vec::with_capacity(BATCH_ROWS * COLUMNS),
            full: Some(full),
            empty,
            writer: Some(writer),
        })
    }

    /// Flush the last rows, wait for the writer and move the file into place.
    pub fn commit(mut self) -> Result<()> {
        self.send();
        self.full = None;
        let writer = self.writer.take().expect("the writer runs until commit");
        let file = writer
            .join()
            .map_err(|_| anyhow!("the timeseries writer thread panicked"))??;
        file.commit()
    }

    fn send(&mut self) {
        if self.batch.is_empty() {
            return;
        }
        let next = self
            .empty
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(BATCH_ROWS * COLUMNS));
        let batch = std::mem::replace(&mut self.batch, next);
        if let Some(tx) = &self.full {
            // a failed send means the writer stopped on an I/O error, reported by `commit`
            if tx.send(batch).is_err() {
                self.full = None;
            }
        }
    }
}

impl Drop for TimeseriesCsv {
    /// Without a commit the writer stops and its temporary file is removed.
    fn drop(&mut self) {
        self.full = None;
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
    }
}

fn write_batches(
    mut file: AtomicFile,
    batches: Receiver<Vec<f64>>,
    recycle: SyncSender<Vec<f64>>,
) -> std::io::Result<AtomicFile> {
    let mut b = ryu::Buffer::new();
    let mut line = Vec::with_capacity(64 * COLUMNS);
    for mut batch in batches {
        for row in batch.chunks_exact(COLUMNS) {
            line.clear();
            for (i, &x) in row.iter().enumerate() {
                if i > 0 {
                    line.push(b',');
                }
                // t and distance in full; the responses in single precision (module doc)
                let text = if i < 2 {
                    b.format(x)
                } else {
                    b.format(x as f32)
                };
                line.extend_from_slice(text.as_bytes());
            }
            line.push(b'\n');
            file.file().write_all(&line)?;
        }
        batch.clear();
        let _ = recycle.try_send(batch);
    }
    Ok(file)
}

impl Observer for TimeseriesCsv {
    fn observe(&mut self, s: &Sample<'_>) {
        let q = s.state;
        let a = s.accelerations;
        self.batch.extend_from_slice(&[
            s.t_s,
            s.distance_m,
            q[0],
            q[1],
            q[2],
            a[0],
            a[1],
            a[2],
            s.driver_acc_m_s2,
            s.driver_disp_m,
        ]);
        self.batch
            .extend(s.stations.iter().map(|st| st.arm_angle_rad));
        self.batch
            .extend(s.stations.iter().map(|st| st.contact_force_n));
        self.batch
            .extend(s.stations.iter().map(|st| st.gas_gauge_pressure_pa * 1e-5));
        self.batch.extend_from_slice(s.road_m);
        if self.batch.len() >= BATCH_ROWS * COLUMNS {
            self.send();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::eom::{DOF, STATE, StationState};

    #[test]
    fn rows_round_trip_in_header_order_across_batches() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        let mut csv = TimeseriesCsv::create(&path).unwrap();
        let rows = BATCH_ROWS * 2 + 7;
        for i in 0..rows {
            let x = i as f64;
            let state: [f64; STATE] = std::array::from_fn(|j| x + j as f64 * 0.1);
            let acc: [f64; DOF] = std::array::from_fn(|j| -x - j as f64 * 1e-3);
            let st = [StationState {
                arm_angle_rad: 0.5,
                contact_force_n: x * 3.0,
                gas_gauge_pressure_pa: 2e6,
                ..Default::default()
            }; STATIONS];
            let road = [x * 1e-7; STATIONS];
            csv.observe(&Sample {
                t_s: x / 500.0,
                distance_m: x,
                state: &state,
                accelerations: &acc,
                driver_acc_m_s2: 1.0 / (x + 3.0),
                driver_disp_m: -x,
                stations: &st,
                road_m: &road,
            });
        }
        assert!(!path.exists(), "the file appears only on commit");
        csv.commit().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), header().join(","));
        let body: Vec<&str> = lines.collect();
        assert_eq!(body.len(), rows);
        for (i, l) in body.iter().enumerate() {
            let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(v.len(), COLUMNS);
            let x = i as f64;
            assert_eq!(v[0], x / 500.0);
            assert_eq!(v[2], x);
            let single = |v: f64| v as f32 as f64;
            assert_eq!(
                v[8] as f32,
                (1.0 / (x + 3.0)) as f32,
                "the f32 round trip is exact"
            );
            assert!((v[8] - 1.0 / (x + 3.0)).abs() <= 1e-7 * v[8].abs());
            assert_eq!(single(v[10 + STATIONS]), single(x * 3.0));
            assert_eq!(v[10 + 2 * STATIONS], 20.0);
            assert_eq!(v[COLUMNS - 1] as f32, (x * 1e-7) as f32);
        }
    }

    #[test]
    fn dropping_without_commit_leaves_no_file() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("t.csv");
        drop(TimeseriesCsv::create(&path).unwrap());
        assert_eq!(
            std::fs::read_dir(dir.path()).unwrap().count(),
            0,
            "the temporary file is removed"
        );
    }
}
