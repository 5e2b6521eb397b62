//! A run's time series: one row per output sample, streamed to disk as the run goes (memory
//! stays flat), into the run's temporary directory (`run_dir`), which only a successful run
//! swaps in. Units: SI (m, rad, m/s², rad/s², N); gas pressures in bar gauge, as the column
//! names say (docs/OUTPUTS.md). Two formats (`simulate --format`):
//!
//! - `timeseries.csv`: time and distance are written as the shortest text that reads back to
//!   the same f64, so a row can be found by its exact time; every other column to 7
//!   significant digits (`%.7g`, error at most 5e-7 of the value, 0.05 N on a 100 kN force:
//!   far below the 1e-3 tolerance of the integration and about single precision), which keeps
//!   the file half the size of full precision and formats about 5 times faster than the
//!   shortest round-trip text (`decimal`).
//! - `timeseries.parquet`: the same columns in the same order as Parquet DOUBLE columns, every
//!   value the full f64 the summary and the comfort analysis use, uncompressed (PLAIN
//!   encoding, no dictionary, no statistics), in row groups of `PARQUET_ROW_GROUP_ROWS` rows; the units in the
//!   file's key-value metadata under `trackride.units` (a JSON object, column name to unit).

use crate::decimal;
use crate::run_dir::OutputFile;
use anyhow::{Context, Result, anyhow};
use parquet::basic::{Repetition, Type as PhysicalType};
use parquet::data_type::DoubleType;
use parquet::file::metadata::KeyValue;
use parquet::file::properties::{EnabledStatistics, WriterProperties};
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use std::io::Write;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, SyncSender, sync_channel};
use std::thread::JoinHandle;
use trackride_core::{Observer, Sample};
use trackride_scenario::SeriesLayout;

/// Rows handed to the writer thread at a time.
const BATCH_ROWS: usize = 512;
/// Batches in flight: bounds the memory however long the run.
const BATCHES_IN_FLIGHT: usize = 4;
/// Longest text of `t` or `distance` (ryu's f64 text, e.g. `-1.2345678901234567e-308`).
const EXACT_LONGEST: usize = 24;
/// Rows per Parquet row group: the writer holds one group (8 B per value: 2.6 MB for the
/// paper tank's 80 columns), so memory stays bounded however long the run.
pub const PARQUET_ROW_GROUP_ROWS: usize = 4096;
/// The key of the units in a Parquet file's key-value metadata.
pub const PARQUET_UNITS_KEY: &str = "trackride.units";

/// How the time series is written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SeriesFormat {
    /// `timeseries.csv`; with `units_row`, a second line gives each column's unit.
    Csv { units_row: bool },
    /// `timeseries.parquet`, units in the metadata.
    Parquet,
}

impl SeriesFormat {
    /// The file name in the run directory.
    pub fn file_name(self) -> &'static str {
        match self {
            SeriesFormat::Csv { .. } => "timeseries.csv",
            SeriesFormat::Parquet => "timeseries.parquet",
        }
    }
}

/// Bytes a row of `columns` values may take as text, with its separators and the room
/// `decimal::write_list` needs.
fn row_bytes(columns: usize) -> usize {
    2 * (EXACT_LONGEST + 1) + decimal::list_bytes(columns - 2)
}

/// Streams samples to a time-series file. The simulation thread only copies each sample's
/// numbers into a batch; a writer thread formats them (module doc) and writes them, so
/// formatting runs beside the integration instead of after it. Batches are recycled: no
/// allocation per row and memory bounded by `BATCHES_IN_FLIGHT`.
pub struct Timeseries {
    layout: SeriesLayout,
    batch: Vec<f64>,
    full: Option<SyncSender<Vec<f64>>>,
    empty: Receiver<Vec<f64>>,
    writer: Option<JoinHandle<(OutputFile, std::io::Result<()>)>>,
}

impl Timeseries {
    /// A file for the columns of `layout` (`SeriesLayout::with_control` of the run) in
    /// `format`.
    pub fn create(
        mut file: OutputFile,
        layout: SeriesLayout,
        format: SeriesFormat,
    ) -> Result<Timeseries> {
        let columns = layout.len();
        let (full, batches) = sync_channel::<Vec<f64>>(BATCHES_IN_FLIGHT);
        let (recycle, empty) = sync_channel::<Vec<f64>>(BATCHES_IN_FLIGHT + 2);
        let spawn = std::thread::Builder::new().name(format.file_name().into());
        let writer = match format {
            SeriesFormat::Csv { units_row } => {
                writeln!(file.writer(), "{}", layout.names().join(","))
                    .map_err(|e| file.error(e))?;
                if units_row {
                    let units = crate::column_units::units_row(layout.names()).join(",");
                    writeln!(file.writer(), "{units}").map_err(|e| file.error(e))?;
                }
                spawn.spawn(move || write_csv_batches(file, columns, batches, recycle))
            }
            SeriesFormat::Parquet => {
                let names = layout.names().to_vec();
                spawn.spawn(move || write_parquet_batches(file, &names, batches, recycle))
            }
        }
        .context("cannot start the timeseries writer thread")?;
        Ok(Timeseries {
            layout,
            batch: Vec::with_capacity(BATCH_ROWS * columns),
            full: Some(full),
            empty,
            writer: Some(writer),
        })
    }

    /// Flush the last rows and wait for the writer; an error names the file.
    pub fn commit(mut self) -> Result<()> {
        self.send();
        self.full = None;
        let writer = self.writer.take().expect("the writer runs until commit");
        let (file, written) = writer
            .join()
            .map_err(|_| anyhow!("the timeseries writer thread panicked"))?;
        written.map_err(|e| file.error(e))?;
        file.finish()
    }

    fn send(&mut self) {
        if self.batch.is_empty() {
            return;
        }
        let next = self
            .empty
            .try_recv()
            .unwrap_or_else(|_| Vec::with_capacity(BATCH_ROWS * self.layout.len()));
        let batch = std::mem::replace(&mut self.batch, next);
        if let Some(tx) = &self.full {
            // a failed send means the writer stopped on an I/O error, reported by `commit`
            if tx.send(batch).is_err() {
                self.full = None;
            }
        }
    }
}

impl Drop for Timeseries {
    /// Without a commit the writer stops (the run's temporary directory goes with the run).
    fn drop(&mut self) {
        self.full = None;
        if let Some(w) = self.writer.take() {
            let _ = w.join();
        }
    }
}

fn write_csv_batches(
    mut file: OutputFile,
    columns: usize,
    batches: Receiver<Vec<f64>>,
    recycle: SyncSender<Vec<f64>>,
) -> (OutputFile, std::io::Result<()>) {
    let mut exact = ryu::Buffer::new();
    let mut text = Vec::new(); // sized by `format_rows`
    // whole batches go straight to the file, past the (then empty) buffer: one copy less
    let mut written = file.writer().flush();
    for mut batch in batches {
        if written.is_ok() {
            let len = format_rows(&batch, columns, &mut text, &mut exact);
            written = file.writer().get_mut().write_all(&text[..len]);
        }
        batch.clear();
        let _ = recycle.try_send(batch);
    }
    (file, written)
}

/// The Parquet schema of a time series: one required DOUBLE column per name, in order.
fn parquet_schema(names: &[String]) -> parquet::errors::Result<Type> {
    let fields = names
        .iter()
        .map(|n| {
            Type::primitive_type_builder(n, PhysicalType::DOUBLE)
                .with_repetition(Repetition::REQUIRED)
                .build()
                .map(Arc::new)
        })
        .collect::<parquet::errors::Result<Vec<_>>>()?;
    Type::group_type_builder("trackride_timeseries")
        .with_fields(fields)
        .build()
}

/// The units of `names` as the JSON object stored under `PARQUET_UNITS_KEY`.
fn parquet_units(names: &[String]) -> String {
    let units = crate::column_units::units_row(names);
    let map: serde_json::Map<String, serde_json::Value> = names
        .iter()
        .zip(units)
        .map(|(n, u)| (n.clone(), serde_json::Value::from(u)))
        .collect();
    serde_json::Value::Object(map).to_string()
}

fn write_parquet_batches(
    mut file: OutputFile,
    names: &[String],
    batches: Receiver<Vec<f64>>,
    recycle: SyncSender<Vec<f64>>,
) -> (OutputFile, std::io::Result<()>) {
    let mut columns: Vec<Vec<f64>> = (0..names.len())
        .map(|_| Vec::with_capacity(PARQUET_ROW_GROUP_ROWS))
        .collect();
    let written = (|| -> parquet::errors::Result<()> {
        let props = WriterProperties::builder()
            .set_dictionary_enabled(false)
            .set_statistics_enabled(EnabledStatistics::None)
            .set_key_value_metadata(Some(vec![KeyValue::new(
                PARQUET_UNITS_KEY.to_string(),
                parquet_units(names),
            )]))
            .build();
        let schema = Arc::new(parquet_schema(names)?);
        let mut w = SerializedFileWriter::new(file.writer(), schema, Arc::new(props))?;
        let mut failed = None;
        for mut batch in batches {
            if failed.is_none() {
                for row in batch.chunks_exact(names.len()) {
                    for (c, &x) in columns.iter_mut().zip(row) {
                        c.push(x);
                    }
                    if columns[0].len() == PARQUET_ROW_GROUP_ROWS
                        && let Err(e) = write_row_group(&mut w, &mut columns)
                    {
                        failed = Some(e);
                        break;
                    }
                }
            }
            batch.clear();
            let _ = recycle.try_send(batch);
        }
        if let Some(e) = failed {
            return Err(e);
        }
        if !columns[0].is_empty() {
            write_row_group(&mut w, &mut columns)?;
        }
        w.close().map(drop)
    })();
    (file, written.map_err(std::io::Error::other))
}

/// Write the rows held in `columns` as one row group and empty them.
fn write_row_group<W: Write + Send>(
    w: &mut SerializedFileWriter<W>,
    columns: &mut [Vec<f64>],
) -> parquet::errors::Result<()> {
    let mut group = w.next_row_group()?;
    for c in columns.iter_mut() {
        let mut col = group
            .next_column()?
            .expect("the schema has a column for every value of a row");
        col.typed::<DoubleType>().write_batch(c, None, None)?;
        col.close()?;
        c.clear();
    }
    group.close().map(drop)
}

/// Formats whole rows of `columns` values as CSV lines into `text` (grown if needed) and
/// returns the length of the text.
fn format_rows(
    values: &[f64],
    columns: usize,
    text: &mut Vec<u8>,
    exact: &mut ryu::Buffer,
) -> usize {
    let rows = values.len() / columns;
    let row_bytes = row_bytes(columns);
    if text.len() < rows * row_bytes {
        text.resize(rows * row_bytes, 0);
    }
    let mut pos = 0;
    for row in values.chunks_exact(columns) {
        // t and distance in full (module doc)
        for &x in &row[..2] {
            let s = exact.format(x).as_bytes();
            text[pos..pos + s.len()].copy_from_slice(s);
            text[pos + s.len()] = b',';
            pos += s.len() + 1;
        }
        pos += decimal::write_list(&row[2..], b',', &mut text[pos..]);
        text[pos - 1] = b'\n';
    }
    pos
}

impl Observer for Timeseries {
    fn observe(&mut self, s: &Sample<'_>) {
        self.layout.push_row(s, &mut self.batch);
        if self.batch.len() >= BATCH_ROWS * self.layout.len() {
            self.send();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::run_dir::RunDir;
    use trackride_core::vehicle::VehicleSpec;
    use trackride_core::{StationRecords, StationState};

    /// The paper tank's layout: 14 stations, 17 degrees of freedom.
    const STATIONS: usize = 14;
    const DOF: usize = 17;
    const STATE: usize = 34;
    const COLUMNS: usize = 10 + 5 * STATIONS;
    const CSV: SeriesFormat = SeriesFormat::Csv { units_row: false };

    fn paper_layout() -> SeriesLayout {
        let layout = SeriesLayout::new(&VehicleSpec::default().validate().unwrap());
        assert_eq!(layout.len(), COLUMNS);
        layout
    }

    #[test]
    fn rows_round_trip_in_header_order_across_batches() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunDir::create(&dir.path().join("run")).unwrap();
        let path = run.join("t.csv");
        let layout = paper_layout();
        let mut csv =
            Timeseries::create(run.create_file("t.csv").unwrap(), layout.clone(), CSV).unwrap();
        let rows = BATCH_ROWS * 2 + 7;
        for i in 0..rows {
            let x = i as f64;
            let state: [f64; STATE] = std::array::from_fn(|j| x + j as f64 * 0.1);
            let acc: [f64; DOF] = std::array::from_fn(|j| -x - j as f64 * 1e-3);
            let mut st = StationRecords::new(STATIONS);
            for k in 0..STATIONS {
                st.set(
                    k,
                    StationState {
                        arm_angle_rad: 0.5,
                        contact_force_n: x * 3.0,
                        gas_gauge_pressure_pa: 2e6,
                        damper_power_w: x * 1e-7,
                        ..Default::default()
                    },
                );
            }
            let mut road = [x * 1e-7; STATIONS];
            road[0] = -x - 0.456_789_123;
            csv.observe(&Sample {
                t_s: x / 500.0,
                distance_m: distance(x),
                speed_m_s: 10.0,
                longitudinal_acc_m_s2: 0.0,
                state: &state,
                accelerations: &acc,
                driver_acc_m_s2: 1.0 / (x + 3.0),
                driver_disp_m: -x,
                stations: &st,
                road_m: &road,
            });
        }
        csv.commit().unwrap();
        let text = std::fs::read_to_string(&path).unwrap();
        let mut lines = text.lines();
        assert_eq!(lines.next().unwrap(), layout.names().join(","));
        let body: Vec<&str> = lines.collect();
        assert_eq!(body.len(), rows);
        let close = |got: f64, want: f64| {
            assert!(
                (got - want).abs() <= 5e-7 * want.abs(),
                "{got} for {want}: 7 significant digits"
            )
        };
        for (i, l) in body.iter().enumerate() {
            let v: Vec<f64> = l.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(v.len(), COLUMNS);
            let x = i as f64;
            assert_eq!(v[0], x / 500.0, "t reads back exactly");
            assert_eq!(v[1], distance(x), "distance reads back exactly");
            assert_eq!(v[2], x);
            close(v[3], x + 0.1);
            close(v[8], 1.0 / (x + 3.0));
            assert_eq!(v[10 + STATIONS], x * 3.0);
            assert_eq!(v[10 + 2 * STATIONS], 20.0);
            close(v[COLUMNS - 1], x * 1e-7);
            close(v[10 + 3 * STATIONS], -x - 0.456_789_123);
        }
    }

    /// Rows of a run-like sample stream with values of every magnitude the columns hold.
    fn observe_rows(w: &mut Timeseries, rows: usize) {
        for i in 0..rows {
            let x = i as f64;
            let state: [f64; STATE] = std::array::from_fn(|j| (x + j as f64).sin() * 1e-2);
            let acc: [f64; DOF] = std::array::from_fn(|j| (x * 0.37 + j as f64).cos() * 3.0);
            let mut st = StationRecords::new(STATIONS);
            for k in 0..STATIONS {
                st.set(
                    k,
                    StationState {
                        arm_angle_rad: 0.5 + 1e-3 * (x + k as f64).sin(),
                        contact_force_n: if i % 7 == 0 { 0.0 } else { 5e4 + x / 3.0 },
                        gas_gauge_pressure_pa: 8.5e6 + x * 1.1,
                        damper_power_w: x * 1e-7 / 3.0,
                        ..Default::default()
                    },
                );
            }
            let road = std::array::from_fn::<f64, STATIONS, _>(|k| -(x + k as f64) * 1e-5 / 7.0);
            w.observe(&Sample {
                t_s: x / 500.0,
                distance_m: distance(x),
                state: &state,
                accelerations: &acc,
                driver_acc_m_s2: 1.0 / (x + 3.0),
                driver_disp_m: -x * 1e-4,
                stations: &st,
                road_m: &road,
                speed_m_s: 10.0 - x * 1e-4,
                longitudinal_acc_m_s2: -0.5,
            });
        }
    }

    /// timeseries.parquet holds the CSV's columns in its order, the units row as metadata,
    /// one row group per `PARQUET_ROW_GROUP_ROWS` rows, and values that format to the CSV's
    /// text byte for byte (t and distance equal to the CSV's exact values bit for bit).
    #[test]
    fn parquet_holds_the_csv_values_bit_for_bit() {
        use parquet::file::reader::{FileReader, SerializedFileReader};
        use parquet::record::RowAccessor;
        let dir = tempfile::tempdir().unwrap();
        let run = RunDir::create(&dir.path().join("run")).unwrap();
        let layout = paper_layout();
        let rows = 2 * PARQUET_ROW_GROUP_ROWS + 3;
        for format in [CSV, SeriesFormat::Parquet] {
            let file = run.create_file(format.file_name()).unwrap();
            let mut w = Timeseries::create(file, layout.clone(), format).unwrap();
            observe_rows(&mut w, rows);
            w.commit().unwrap();
        }
        let reader =
            SerializedFileReader::new(std::fs::File::open(run.join("timeseries.parquet")).unwrap())
                .unwrap();
        let meta = reader.metadata();
        assert_eq!(meta.num_row_groups(), 3);
        assert_eq!(meta.file_metadata().num_rows(), rows as i64);
        let fields = meta.file_metadata().schema_descr().columns().to_vec();
        let names: Vec<&str> = fields.iter().map(|c| c.name()).collect();
        assert_eq!(names, layout.names());
        let kv = meta.file_metadata().key_value_metadata().unwrap();
        let units = kv.iter().find(|k| k.key == PARQUET_UNITS_KEY).unwrap();
        let units: serde_json::Value =
            serde_json::from_str(units.value.as_deref().unwrap()).unwrap();
        for (name, unit) in layout
            .names()
            .iter()
            .zip(crate::column_units::units_row(layout.names()))
        {
            assert_eq!(units[name], unit, "{name}");
        }
        let csv = std::fs::read_to_string(run.join("timeseries.csv")).unwrap();
        let mut lines = csv.lines().skip(1);
        let mut exact = ryu::Buffer::new();
        let mut text = Vec::new();
        let mut n = 0;
        for row in reader.get_row_iter(None).unwrap() {
            let row = row.unwrap();
            let values: Vec<f64> = (0..COLUMNS).map(|c| row.get_double(c).unwrap()).collect();
            let line = lines.next().unwrap();
            let cells: Vec<f64> = line.split(',').map(|c| c.parse().unwrap()).collect();
            assert_eq!(values[0].to_bits(), cells[0].to_bits(), "t, row {n}");
            assert_eq!(values[1].to_bits(), cells[1].to_bits(), "distance, row {n}");
            let len = format_rows(&values, COLUMNS, &mut text, &mut exact);
            assert_eq!(&text[..len], format!("{line}\n").as_bytes(), "row {n}");
            n += 1;
        }
        assert_eq!(n, rows);
        assert!(lines.next().is_none());
    }

    /// A full disk fails a Parquet file's commit with an error naming the file.
    #[test]
    fn a_parquet_write_error_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunDir::create(&dir.path().join("run")).unwrap();
        let full = OutputFile::to_device(
            std::path::Path::new("/dev/full"),
            run.shown("timeseries.parquet"),
        );
        let mut w = Timeseries::create(full, paper_layout(), SeriesFormat::Parquet).unwrap();
        observe_rows(&mut w, 3 * PARQUET_ROW_GROUP_ROWS);
        let e = w.commit().unwrap_err().to_string();
        assert!(e.contains("run/timeseries.parquet"), "{e}");
    }

    /// A distance with all 17 digits in use, so that a rounded text would not read back.
    fn distance(x: f64) -> f64 {
        x * (1.0 + 1.0 / 3.0) + std::f64::consts::PI
    }

    /// A full disk fails the commit with an error that names the file, not only the cause.
    #[test]
    fn a_write_error_names_the_file() {
        let dir = tempfile::tempdir().unwrap();
        let run = RunDir::create(&dir.path().join("run")).unwrap();
        let full = OutputFile::to_device(
            std::path::Path::new("/dev/full"),
            run.shown("timeseries.csv"),
        );
        let mut csv = Timeseries::create(full, paper_layout(), CSV).unwrap();
        csv.batch
            .extend(std::iter::repeat_n(1.0, BATCH_ROWS * 2 * COLUMNS));
        csv.send();
        let e = csv.commit().unwrap_err().to_string();
        assert!(
            e.contains("run/timeseries.csv") && e.contains("No space left"),
            "{e}"
        );
    }

    /// The writers' own speed on 50,000 rows like those of a run, formatted and written to a
    /// file, CSV and Parquet: `cargo test --release -p trackride-cli writer_speed -- --ignored
    /// --nocapture`.
    #[test]
    #[ignore = "a measurement, not a check"]
    fn writer_speed() {
        let rows = 50_000;
        let layout = paper_layout();
        let mut values = Vec::with_capacity(rows * COLUMNS);
        let mut r = 0x2545_f491_4f6c_dd1du64;
        let mut noise = move || {
            r ^= r << 13;
            r ^= r >> 7;
            r ^= r << 17;
            (r >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for i in 0..rows {
            let t = i as f64 / 500.0;
            values.extend([t, t * 9.722_222_222_222_222]);
            values.extend((0..8).map(|_| noise() * 2.0));
            for scale in [0.5, 1e5, 1e2, 0.3, 1e3] {
                values.extend((0..STATIONS).map(|_| {
                    let v = noise() * scale + scale;
                    if scale == 1e5 && v < 2e4 { 0.0 } else { v }
                }));
            }
        }
        let mut text = Vec::new();
        let mut exact = ryu::Buffer::new();
        let mut format_s = Vec::new();
        let mut bytes = 0;
        for _ in 0..7 {
            let t0 = std::time::Instant::now();
            bytes = 0;
            for batch in values.chunks(BATCH_ROWS * COLUMNS) {
                bytes += format_rows(batch, COLUMNS, &mut text, &mut exact);
            }
            format_s.push(t0.elapsed().as_secs_f64());
        }
        let dir = tempfile::tempdir().unwrap();
        let median = crate::commands::bench::median;
        let n = (rows * COLUMNS) as f64;
        let f = median(format_s);
        println!(
            "{rows} x {COLUMNS} values, {bytes} bytes of CSV: format {:.1} ms ({:.1} ns/number)",
            f * 1e3,
            f / n * 1e9
        );
        for format in [CSV, SeriesFormat::Parquet] {
            let mut total_s = Vec::new();
            for i in 0..7 {
                // a new file each time: a rename over an existing file costs more than the
                // writing on ext4, which starts the replaced file's writeback in the rename
                let t0 = std::time::Instant::now();
                let run = RunDir::create(&dir.path().join(format!("{format:?}{i}"))).unwrap();
                let file = run.create_file(format.file_name()).unwrap();
                let mut w = Timeseries::create(file, layout.clone(), format).unwrap();
                for batch in values.chunks(BATCH_ROWS * COLUMNS) {
                    w.batch.extend_from_slice(batch);
                    w.send();
                }
                w.commit().unwrap();
                run.commit().unwrap();
                total_s.push(t0.elapsed().as_secs_f64());
            }
            let t = median(total_s);
            println!(
                "{}: format + write + commit {:.1} ms ({:.1} ns/number)",
                format.file_name(),
                t * 1e3,
                t / n * 1e9
            );
        }
    }
}
