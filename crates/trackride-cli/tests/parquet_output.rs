//! `simulate --format parquet` writes timeseries.parquet in place of timeseries.csv: the same
//! columns and rows as the CSV run (t and distance bit for bit, the rest within the CSV's
//! 7 significant digits), the same summary, and only inside the run directory's swap.

mod common;

use common::{ok, trackride};
use parquet::file::reader::{FileReader, SerializedFileReader};
use parquet::record::RowAccessor;

#[test]
fn parquet_run_matches_the_csv_run() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let run = |out: &str, format: &str| {
        let o = trackride(
            &[
                "simulate",
                "--duration",
                "4",
                "--out",
                out,
                "--format",
                format,
            ],
            dir,
        );
        ok(&o);
    };
    run("csv", "csv");
    run("pq", "parquet");
    let files = |d: &str| {
        let mut v: Vec<String> = std::fs::read_dir(dir.join(d))
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .filter(|n| !n.starts_with('.'))
            .collect();
        v.sort();
        v
    };
    assert_eq!(files("pq"), ["summary.json", "timeseries.parquet"]);
    // the statistics do not depend on the file format
    let summary = |d: &str| -> serde_json::Value {
        let mut v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(dir.join(d).join("summary.json")).unwrap())
                .unwrap();
        for volatile in ["wall_time_s", "realtime_factor"] {
            v.as_object_mut().unwrap().remove(volatile);
        }
        v["inputs"] = serde_json::Value::Null;
        v
    };
    assert_eq!(summary("pq"), summary("csv"));

    let csv = std::fs::read_to_string(dir.join("csv/timeseries.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let file = std::fs::File::open(dir.join("pq/timeseries.parquet")).unwrap();
    let reader = SerializedFileReader::new(file).unwrap();
    let schema = reader.metadata().file_metadata().schema_descr();
    let names: Vec<&str> = schema.columns().iter().map(|c| c.name()).collect();
    assert_eq!(names, header);
    let mut rows = 0;
    for (row, line) in reader.get_row_iter(None).unwrap().zip(lines.by_ref()) {
        let row = row.unwrap();
        for (c, cell) in line.split(',').enumerate() {
            let want: f64 = cell.parse().unwrap();
            let got = row.get_double(c).unwrap();
            if c < 2 {
                assert_eq!(got.to_bits(), want.to_bits(), "{} at row {rows}", header[c]);
            } else {
                assert!(
                    (got - want).abs() <= 5e-7 * got.abs(),
                    "{} at row {rows}: {got} against the CSV's {want}",
                    header[c]
                );
            }
        }
        rows += 1;
    }
    assert!(lines.next().is_none(), "the CSV has more rows");
    assert_eq!(rows as i64, reader.metadata().file_metadata().num_rows());
    assert_eq!(rows, 4 * 500 + 1);
}

#[test]
fn parquet_refuses_the_csv_only_options() {
    let tmp = tempfile::tempdir().unwrap();
    for (flag, names) in [("--units-row", "--units-row"), ("--report", "--report")] {
        let o = trackride(
            &[
                "simulate",
                "--duration",
                "4",
                "--format",
                "parquet",
                flag,
                "--out",
                "r",
            ],
            tmp.path(),
        );
        assert_eq!(o.status.code(), Some(1));
        assert!(String::from_utf8_lossy(&o.stderr).contains(names));
        assert!(!tmp.path().join("r").exists(), "nothing written");
    }
}
