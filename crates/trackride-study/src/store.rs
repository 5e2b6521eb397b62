//! The results of a sweep on disk: `results.jsonl` (one JSON object per run, the source of
//! truth) and `results.csv`, both appended as runs finish, and rewritten in (case, seed) order
//! when a sweep opens them and when it completes. A killed sweep loses at most the line being
//! written; reopening drops that line, keeps every complete row and skips those runs. A lock
//! file in the directory (`.trackride-sweep.lock`, held while the store is open and released
//! by the system if the process dies) keeps a second sweep from appending to the same files.

use crate::error::StudyError;
use crate::metrics::METRICS;
use crate::plan::Study;
use crate::shard::Shard;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::fs::{File, OpenOptions};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

pub const JSONL: &str = "results.jsonl";
pub const CSV: &str = "results.csv";
/// The lock against a concurrent sweep into the same directory.
pub const LOCK: &str = ".trackride-sweep.lock";

/// One run as stored. `metrics` is keyed by the names in `METRICS` (null = not available).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Row {
    pub case: usize,
    pub seed: u64,
    pub key: String,
    pub fingerprint: String,
    pub parameters: BTreeMap<String, String>,
    /// "ok" or "failed".
    pub status: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    pub metrics: BTreeMap<String, Option<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub summary: Option<serde_json::Value>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub comfort: Option<serde_json::Value>,
}

impl Row {
    /// Metric values in `METRICS` order, NaN where missing.
    pub fn metric_values(&self) -> Vec<f64> {
        METRICS
            .iter()
            .map(|m| self.metrics.get(*m).copied().flatten().unwrap_or(f64::NAN))
            .collect()
    }
}

struct Writers {
    jsonl: File,
    csv: csv::Writer<File>,
}

/// Open results of one study in one directory.
pub struct Store {
    dir: PathBuf,
    columns: Vec<String>,
    rows: Mutex<Vec<Row>>,
    writers: Mutex<Option<Writers>>,
    /// Held while the store is open.
    _lock: File,
}

fn write_err(path: &Path) -> impl Fn(std::io::Error) -> StudyError + '_ {
    move |source| StudyError::Write {
        path: path.to_path_buf(),
        source,
    }
}

fn csv_err(path: &Path, e: csv::Error) -> StudyError {
    StudyError::Write {
        path: path.to_path_buf(),
        source: std::io::Error::other(e),
    }
}

impl Store {
    /// Open `dir` for `study`: read earlier rows (dropping a torn last line), reject rows of
    /// another study or of changed base files, rewrite both files in order, open them to append.
    pub fn open(dir: &Path, study: &Study) -> Result<Store, StudyError> {
        Store::open_shard(dir, study, None)
    }

    /// As `open`, for the runs of one shard (rows of other shards are refused); `None`: the
    /// whole study.
    pub fn open_shard(
        dir: &Path,
        study: &Study,
        shard: Option<Shard>,
    ) -> Result<Store, StudyError> {
        std::fs::create_dir_all(dir).map_err(write_err(dir))?;
        let lock_path = dir.join(LOCK);
        let lock = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .map_err(write_err(&lock_path))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(std::fs::TryLockError::WouldBlock) => {
                return Err(StudyError::Busy {
                    path: dir.to_path_buf(),
                });
            }
            Err(std::fs::TryLockError::Error(e)) => return Err(write_err(&lock_path)(e)),
        }
        // under the lock, a temporary file of a rewrite is a dead sweep's
        for name in [JSONL, CSV, "cases.csv"] {
            let _ = std::fs::remove_file(tmp_path(&dir.join(name)));
        }
        let names: Vec<String> = study.parameters.iter().map(|p| p.name.clone()).collect();
        let columns = columns(&names);
        let n_seeds = study.seeds.len();
        let expected: HashMap<(&str, u64), (usize, &str)> = study
            .cases
            .iter()
            .flat_map(|c| {
                study.seeds.iter().enumerate().filter_map(move |(k, &s)| {
                    let run = c.index * n_seeds + k;
                    shard
                        .is_none_or(|sh| sh.contains(run))
                        .then_some(((c.key.as_str(), s), (c.index, c.fingerprint.as_str())))
                })
            })
            .collect();
        let jsonl_path = dir.join(JSONL);
        let mut rows: Vec<Row> = Vec::new();
        if jsonl_path.exists() {
            let f = crate::input_file::open(&jsonl_path, crate::input_file::MAX_CSV_BYTES)
                .map_err(|source| StudyError::Read {
                    path: jsonl_path.clone(),
                    source,
                })?;
            for line in BufReader::new(f).lines() {
                let line = line.map_err(|source| StudyError::Read {
                    path: jsonl_path.clone(),
                    source,
                })?;
                // A line that does not parse was cut by a kill: that run is simply redone.
                let Ok(mut row) = serde_json::from_str::<Row>(&line) else {
                    continue;
                };
                let Some(&(case, fingerprint)) = expected.get(&(row.key.as_str(), row.seed)) else {
                    let part = match shard {
                        Some(sh) => format!("shard {sh} of the study"),
                        None => "the study".to_string(),
                    };
                    return Err(StudyError::Foreign {
                        path: jsonl_path,
                        reason: format!(
                            "holds a run (`{}`, seed {}) that is not in {part} {}: use another --out",
                            row.key,
                            row.seed,
                            study.file.display()
                        ),
                    });
                };
                if row.fingerprint != fingerprint {
                    return Err(StudyError::Foreign {
                        path: jsonl_path,
                        reason: format!(
                            "the run `{}`, seed {} was made from other base files (the scenario or vehicle changed): use another --out",
                            row.key, row.seed
                        ),
                    });
                }
                row.case = case;
                if !rows.iter().any(|r| r.key == row.key && r.seed == row.seed) {
                    rows.push(row);
                }
            }
        }
        let store = Store {
            dir: dir.to_path_buf(),
            columns,
            rows: Mutex::new(rows),
            writers: Mutex::new(None),
            _lock: lock,
        };
        store.rewrite(study)?;
        let open = |name: &str| {
            OpenOptions::new()
                .append(true)
                .open(dir.join(name))
                .map_err(write_err(dir))
        };
        let csv = csv::WriterBuilder::new()
            .has_headers(false)
            .from_writer(open(CSV)?);
        *store
            .writers
            .lock()
            .expect("no panic while holding the lock") = Some(Writers {
            jsonl: open(JSONL)?,
            csv,
        });
        Ok(store)
    }

    /// Whether (key, seed) is already stored.
    pub fn has(&self, key: &str, seed: u64) -> bool {
        self.rows
            .lock()
            .expect("no panic while holding the lock")
            .iter()
            .any(|r| r.key == key && r.seed == seed)
    }

    pub fn len(&self) -> usize {
        self.rows
            .lock()
            .expect("no panic while holding the lock")
            .len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Append a finished run to both files (flushed, so a kill after this keeps it).
    pub fn append(&self, row: Row) -> Result<(), StudyError> {
        let line = serde_json::to_string(&row).map_err(|e| StudyError::Write {
            path: self.dir.join(JSONL),
            source: std::io::Error::other(e),
        })?;
        let record = self.record(&row);
        let mut guard = self
            .writers
            .lock()
            .expect("no panic while holding the lock");
        let Some(w) = guard.as_mut() else {
            return Err(StudyError::Write {
                path: self.dir.join(JSONL),
                source: std::io::Error::other("the results were closed"),
            });
        };
        let jsonl_path = self.dir.join(JSONL);
        w.jsonl
            .write_all(format!("{line}\n").as_bytes())
            .map_err(write_err(&jsonl_path))?;
        w.jsonl.flush().map_err(write_err(&jsonl_path))?;
        let csv_path = self.dir.join(CSV);
        w.csv
            .write_record(&record)
            .map_err(|e| csv_err(&csv_path, e))?;
        w.csv.flush().map_err(write_err(&csv_path))?;
        self.rows
            .lock()
            .expect("no panic while holding the lock")
            .push(row);
        Ok(())
    }

    fn record(&self, row: &Row) -> Vec<String> {
        record(&self.columns, row)
    }

    /// The stored rows in (case, seed-position) order.
    pub fn sorted_rows(&self, study: &Study) -> Vec<Row> {
        let mut rows = self
            .rows
            .lock()
            .expect("no panic while holding the lock")
            .clone();
        let seed_pos = |s: u64| {
            study
                .seeds
                .iter()
                .position(|&x| x == s)
                .unwrap_or(usize::MAX)
        };
        rows.sort_by_key(|r| (r.case, seed_pos(r.seed)));
        rows
    }

    /// Final ordered rewrite; the store takes no more rows.
    pub fn close(&self, study: &Study) -> Result<(), StudyError> {
        *self
            .writers
            .lock()
            .expect("no panic while holding the lock") = None;
        self.rewrite(study)
    }

    /// Rewrite both files from the rows held, in order, atomically.
    fn rewrite(&self, study: &Study) -> Result<(), StudyError> {
        write_ordered(&self.dir, &self.columns, &self.sorted_rows(study))
    }
}

/// The columns of `results.csv` for a study varying the parameters `names`.
pub fn columns(names: &[String]) -> Vec<String> {
    let mut columns: Vec<String> = vec!["case".into(), "seed".into()];
    columns.extend(names.iter().cloned());
    columns.push("status".into());
    columns.extend(METRICS.iter().map(|m| m.to_string()));
    columns.push("error".into());
    columns
}

/// One line of `results.csv`.
fn record(columns: &[String], row: &Row) -> Vec<String> {
    let mut r = vec![row.case.to_string(), row.seed.to_string()];
    r.extend(
        columns[2..]
            .iter()
            .take_while(|c| *c != "status")
            .map(|c| row.parameters.get(c).cloned().unwrap_or_default()),
    );
    r.push(row.status.clone());
    r.extend(METRICS.iter().map(|m| {
        row.metrics
            .get(*m)
            .copied()
            .flatten()
            .map(|v| format!("{v}"))
            .unwrap_or_default()
    }));
    r.push(row.error.clone().unwrap_or_default());
    r
}

/// Write `results.jsonl` and `results.csv` of `rows` (in the order given) into `dir`,
/// each atomically.
pub fn write_ordered(dir: &Path, columns: &[String], rows: &[Row]) -> Result<(), StudyError> {
    let mut jsonl = String::new();
    for r in rows {
        jsonl.push_str(&serde_json::to_string(r).map_err(|e| StudyError::Write {
            path: dir.join(JSONL),
            source: std::io::Error::other(e),
        })?);
        jsonl.push('\n');
    }
    let csv_path = dir.join(CSV);
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(columns).map_err(|e| csv_err(&csv_path, e))?;
    for r in rows {
        w.write_record(record(columns, r))
            .map_err(|e| csv_err(&csv_path, e))?;
    }
    let csv_bytes = w.into_inner().map_err(|e| StudyError::Write {
        path: csv_path.clone(),
        source: std::io::Error::other(e.to_string()),
    })?;
    write_atomic(&dir.join(JSONL), jsonl.as_bytes())?;
    write_atomic(&csv_path, &csv_bytes)?;
    Ok(())
}

/// Write through a temporary file and rename, so a kill never leaves a half-written file.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), StudyError> {
    let tmp = tmp_path(path);
    std::fs::write(&tmp, bytes).map_err(write_err(path))?;
    std::fs::rename(&tmp, path).map_err(write_err(path))
}

/// The temporary name `write_atomic` writes `path` under.
fn tmp_path(path: &Path) -> PathBuf {
    path.with_extension(format!(
        "{}.tmp",
        path.extension().and_then(|e| e.to_str()).unwrap_or("")
    ))
}

/// The rows of a finished study's `results.jsonl` in `dir`, as stored (in case, seed order once
/// the study completed); a line that does not parse is skipped, as [`Store::open`] does. The
/// file is read within `input_file::MAX_CSV_BYTES`.
pub fn read_rows(dir: &Path) -> Result<Vec<Row>, StudyError> {
    let path = dir.join(JSONL);
    let text = crate::input_file::read_text(&path, crate::input_file::MAX_CSV_BYTES).map_err(
        |source| StudyError::Read {
            path: path.clone(),
            source,
        },
    )?;
    Ok(text
        .lines()
        .filter_map(|l| serde_json::from_str::<Row>(l).ok())
        .collect())
}
