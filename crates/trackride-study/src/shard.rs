//! Studies split for batch schedulers: the i-th of N deterministic slices of a study's runs
//! (`trackride sweep STUDY --shard i/N`), each run into its own directory, and the merge of
//! the finished slices into the files an unsharded sweep writes, byte for byte
//! (`trackride merge DIR... --out DIR`).
//!
//! Run k of the (case, seed) list (cases in order, each case's seeds in the study's order)
//! belongs to shard (k mod N) + 1: the slices interleave, so cases whose cost grows along a
//! parameter spread evenly over the shards. A finished shard holds its rows, the study's
//! layout (`study.json`) and `shard.json`: which slice it is and the study's identity (its
//! name and an FNV-1a hash of every case's key and base-file fingerprint and of the seeds),
//! which the merge checks.

use crate::charts;
use crate::error::StudyError;
use crate::layout::StudyLayout;
use crate::plan::Study;
use crate::store::{self, Row};
use serde::{Deserialize, Serialize};
use std::fmt;
use std::path::{Path, PathBuf};

/// The file that marks a finished shard's directory.
pub const FILE: &str = "shard.json";

/// One of `count` slices; `index` counts from 1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    pub index: usize,
    pub count: usize,
}

impl Shard {
    /// `i/N` with 1 ≤ i ≤ N.
    pub fn parse(text: &str) -> Result<Shard, String> {
        let form = || format!("`{text}` is not a shard: write i/N, e.g. 1/4 (shards 1/4 to 4/4)");
        let (i, n) = text.trim().split_once('/').ok_or_else(form)?;
        let (i, n): (usize, usize) = (
            i.trim().parse().map_err(|_| form())?,
            n.trim().parse().map_err(|_| form())?,
        );
        if n == 0 {
            return Err(format!("`{text}`: the number of shards must be at least 1"));
        }
        if i == 0 || i > n {
            return Err(format!(
                "`{text}`: shards are numbered from 1 to {n} (1/{n} to {n}/{n}), not {i}"
            ));
        }
        Ok(Shard { index: i, count: n })
    }

    /// Whether run `k` (its position in the (case, seed) list) is in this slice.
    pub fn contains(&self, k: usize) -> bool {
        k % self.count == self.index - 1
    }

    /// How many of `total` runs the slice holds.
    pub fn size(&self, total: usize) -> usize {
        (0..total).filter(|&k| self.contains(k)).count()
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

/// What `shard.json` records.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardRecord {
    pub study: String,
    /// [`identity`] of the study.
    pub identity: String,
    pub shard: Shard,
    /// Runs in the whole study.
    pub runs: usize,
    /// Runs in this shard.
    pub shard_runs: usize,
}

/// FNV-1a of the study's name, every case's key and fingerprint, and the seeds: two studies
/// of the same identity run the same cases from the same base files.
pub fn identity(study: &Study) -> String {
    let mut text = format!("{}\n", study.name);
    for c in &study.cases {
        text.push_str(&format!("{}\t{}\n", c.key, c.fingerprint));
    }
    for s in &study.seeds {
        text.push_str(&format!("{s},"));
    }
    crate::inputs::fnv1a_hex(&text)
}

/// The position of a row in the (case, seed) list of `layout`.
fn run_index(layout: &StudyLayout, row: &Row) -> Option<usize> {
    let s = layout.seeds.iter().position(|&x| x == row.seed)?;
    (row.case < layout.cases.len()).then_some(row.case * layout.seeds.len() + s)
}

/// Write `shard.json` of a finished shard.
pub fn write_record(dir: &Path, study: &Study, shard: Shard) -> Result<(), StudyError> {
    let record = ShardRecord {
        study: study.name.clone(),
        identity: identity(study),
        shard,
        runs: study.run_count(),
        shard_runs: shard.size(study.run_count()),
    };
    let path = dir.join(FILE);
    let text = serde_json::to_string_pretty(&record).map_err(|e| StudyError::Write {
        path: path.clone(),
        source: std::io::Error::other(e),
    })?;
    store::write_atomic(&path, text.as_bytes())
}

fn read_record(dir: &Path) -> Result<ShardRecord, StudyError> {
    let path = dir.join(FILE);
    let text = crate::input_file::read_text(&path, crate::input_file::MAX_JSON_BYTES).map_err(|e| {
        let reason = if e.kind() == std::io::ErrorKind::NotFound {
            format!(
                "no {FILE}: not a finished shard (the directory of `trackride sweep --shard i/N`, written when its last run is done)"
            )
        } else {
            format!("cannot read {FILE}: {e}")
        };
        StudyError::Foreign {
            path: dir.to_path_buf(),
            reason,
        }
    })?;
    serde_json::from_str(&text).map_err(|e| StudyError::Parse {
        path,
        reason: e.to_string(),
    })
}

/// What a merge did.
#[derive(Clone, Debug)]
pub struct MergeReport {
    pub study: String,
    pub shards: usize,
    /// Every row in (case, seed) order.
    pub rows: Vec<Row>,
}

/// A layout with its file paths left out: shards run from other working directories name
/// the same study file differently.
fn same_study(a: &StudyLayout, b: &StudyLayout) -> bool {
    let strip = |l: &StudyLayout| StudyLayout {
        file: PathBuf::new(),
        scenario: PathBuf::new(),
        ..l.clone()
    };
    strip(a) == strip(b)
}

/// Merge the finished shards in `dirs` into `out`: they must be shards of one study made
/// from the same base files, each slice once (no overlap) and every slice there (no gap).
/// Writes `results.jsonl`, `results.csv`, `cases.csv` and `study.json` (and the charts when
/// `charts`) as an unsharded sweep of the study does.
pub fn merge(dirs: &[PathBuf], out: &Path, charts: bool) -> Result<MergeReport, StudyError> {
    let Some(first_dir) = dirs.first() else {
        return Err(StudyError::Foreign {
            path: out.to_path_buf(),
            reason: "no shard directories to merge".into(),
        });
    };
    let mut shards: Vec<(PathBuf, ShardRecord, StudyLayout)> = Vec::new();
    for d in dirs {
        let record = read_record(d)?;
        let layout = StudyLayout::read(d)?;
        shards.push((d.clone(), record, layout));
    }
    let (_, first, first_layout) = &shards[0];
    for (d, r, l) in &shards[1..] {
        let foreign = |reason: String| StudyError::Foreign {
            path: d.clone(),
            reason,
        };
        if r.study != first.study {
            return Err(foreign(format!(
                "a shard of the study `{}`, but {} is a shard of `{}`: merge shards of one study",
                r.study,
                first_dir.display(),
                first.study
            )));
        }
        if r.identity != first.identity || !same_study(l, first_layout) {
            return Err(foreign(format!(
                "a shard of `{}` made from other cases or base files than {} (the study or its scenario or vehicle changed between the shards): rerun the shards from the same files",
                r.study,
                first_dir.display()
            )));
        }
        if r.shard.count != first.shard.count {
            return Err(foreign(format!(
                "shard {} of a split into {}, but {} is shard {} of {}: merge the shards of one split",
                r.shard,
                r.shard.count,
                first_dir.display(),
                first.shard,
                first.shard.count
            )));
        }
    }
    let n = first.shard.count;
    for i in 1..=n {
        let with: Vec<&PathBuf> = shards
            .iter()
            .filter(|(_, r, _)| r.shard.index == i)
            .map(|(d, _, _)| d)
            .collect();
        if with.len() > 1 {
            return Err(StudyError::Foreign {
                path: with[1].clone(),
                reason: format!(
                    "overlap: shard {i}/{n} is also in {}: give each shard once",
                    with[0].display()
                ),
            });
        }
        if with.is_empty() {
            let given: Vec<String> = shards.iter().map(|(_, r, _)| r.shard.to_string()).collect();
            return Err(StudyError::Foreign {
                path: out.to_path_buf(),
                reason: format!(
                    "gap: shard {i}/{n} is missing (given: {}): run it, or give its directory",
                    given.join(", ")
                ),
            });
        }
    }
    let mut rows: Vec<(usize, Row)> = Vec::new();
    for (d, r, l) in &shards {
        let shard_rows = store::read_rows(d)?;
        for row in shard_rows {
            let k = run_index(l, &row)
                .filter(|&k| r.shard.contains(k))
                .ok_or_else(|| StudyError::Foreign {
                    path: d.join(store::JSONL),
                    reason: format!(
                        "holds the run `{}`, seed {}, which is not in shard {}",
                        row.key, row.seed, r.shard
                    ),
                })?;
            if rows.iter().any(|(j, _)| *j == k) {
                return Err(StudyError::Foreign {
                    path: d.join(store::JSONL),
                    reason: format!(
                        "overlap: the run `{}`, seed {} appears twice",
                        row.key, row.seed
                    ),
                });
            }
            rows.push((k, row));
        }
        let held = rows.iter().filter(|(k, _)| r.shard.contains(*k)).count();
        if held != r.shard_runs {
            return Err(StudyError::Foreign {
                path: d.join(store::JSONL),
                reason: format!(
                    "gap: holds {held} of the {} runs of shard {}: rerun that shard to finish it",
                    r.shard_runs, r.shard
                ),
            });
        }
    }
    if rows.len() != first.runs {
        return Err(StudyError::Foreign {
            path: out.to_path_buf(),
            reason: format!(
                "gap: the shards hold {} of the study's {} runs",
                rows.len(),
                first.runs
            ),
        });
    }
    rows.sort_by_key(|(k, _)| *k);
    let rows: Vec<Row> = rows.into_iter().map(|(_, r)| r).collect();
    std::fs::create_dir_all(out).map_err(|source| StudyError::Write {
        path: out.to_path_buf(),
        source,
    })?;
    let names: Vec<String> = first_layout
        .parameters
        .iter()
        .map(|p| p.name.clone())
        .collect();
    store::write_ordered(out, &store::columns(&names), &rows)?;
    first_layout.write(out)?;
    charts::write_case_table(first_layout, &rows, out)?;
    if charts {
        charts::write_charts(first_layout, &rows, out)?;
    }
    Ok(MergeReport {
        study: first.study.clone(),
        shards: n,
        rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_specs_are_checked() {
        assert_eq!(Shard::parse("2/4"), Ok(Shard { index: 2, count: 4 }));
        assert!(Shard::parse("3/2").unwrap_err().contains("from 1 to 2"));
        assert!(Shard::parse("0/4").unwrap_err().contains("from 1 to 4"));
        assert!(Shard::parse("1/0").unwrap_err().contains("at least 1"));
        assert!(Shard::parse("two").unwrap_err().contains("i/N"));
    }

    #[test]
    fn the_slices_cover_every_run_once() {
        for n in 1..6 {
            for k in 0..23 {
                let owners = (1..=n)
                    .filter(|&i| Shard { index: i, count: n }.contains(k))
                    .count();
                assert_eq!(owners, 1, "run {k} of {n} shards");
            }
            let sizes: usize = (1..=n).map(|i| Shard { index: i, count: n }.size(23)).sum();
            assert_eq!(sizes, 23);
        }
    }
}
