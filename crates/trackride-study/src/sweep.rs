//! Running a study: every missing (case, seed) run in parallel, each stored as it finishes,
//! then the ordered files, the per-case table and the charts.

use crate::charts;
use crate::error::StudyError;
use crate::metrics::{self, METRICS};
use crate::plan::{Case, Study};
use crate::progress::{Progress, ProgressMode};
use crate::shard::{self, Shard};
use crate::simulate::{self, Ignore};
use crate::store::{Row, Store};
use rayon::prelude::*;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct SweepOptions {
    /// Worker threads (None: all cores). Results do not depend on it.
    pub threads: Option<usize>,
    /// Stop starting runs once this many have finished in this call (tests use it to
    /// interrupt a sweep; the files are then left as a killed sweep leaves them).
    pub stop_after_runs: Option<usize>,
    pub progress: ProgressMode,
    /// Draw the metric-against-parameter charts when the sweep completes.
    pub charts: bool,
    /// Run one slice of the study only (`shard`).
    pub shard: Option<Shard>,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            threads: None,
            stop_after_runs: None,
            progress: ProgressMode::Quiet,
            charts: true,
            shard: None,
        }
    }
}

/// What a sweep did.
#[derive(Clone, Debug)]
pub struct SweepReport {
    pub total_runs: usize,
    /// Runs found done in the output directory.
    pub skipped: usize,
    /// Runs made by this call.
    pub ran: usize,
    pub failed: usize,
    pub complete: bool,
    /// Every stored row in (case, seed) order.
    pub rows: Vec<Row>,
}

/// One run's row: parameters by name, the metrics, the full summary and comfort report.
pub fn run_row(study: &Study, case: &Case, seed: u64) -> Row {
    let parameters = study
        .parameters
        .iter()
        .zip(&case.levels)
        .map(|(p, &k)| (p.name.clone(), p.levels[k].label.clone()))
        .collect();
    let mut row = Row {
        case: case.index,
        seed,
        key: case.key.clone(),
        fingerprint: case.fingerprint.clone(),
        parameters,
        status: "ok".into(),
        error: None,
        metrics: METRICS.iter().map(|m| (m.to_string(), None)).collect(),
        summary: None,
        comfort: None,
    };
    match simulate::run(&case.inputs, seed, &mut Ignore) {
        Ok(out) => {
            let values = metrics::collect(&out.summary, out.comfort.as_ref());
            row.metrics = METRICS
                .iter()
                .zip(values)
                .map(|(m, v)| (m.to_string(), v.is_finite().then_some(v)))
                .collect();
            row.summary = serde_json::to_value(&out.summary).ok();
            row.comfort = out
                .comfort
                .as_ref()
                .and_then(|c| serde_json::to_value(c).ok());
            row.error = out.comfort_note.map(|n| format!("comfort: {n}"));
        }
        Err(e) => {
            row.status = "failed".into();
            row.error = Some(e);
        }
    }
    row
}

/// Run what is missing of `study` into `out_dir`.
pub fn sweep(
    study: &Study,
    out_dir: &Path,
    options: &SweepOptions,
) -> Result<SweepReport, StudyError> {
    let store = Store::open_shard(out_dir, study, options.shard)?;
    let todo: Vec<(&Case, u64)> = runs(study, options.shard)
        .into_iter()
        .filter(|(c, s)| !store.has(&c.key, *s))
        .collect();
    let total = options
        .shard
        .map_or(study.run_count(), |s| s.size(study.run_count()));
    let skipped = total - todo.len();
    let progress = Progress::new(options.progress, total, skipped);
    let started = AtomicUsize::new(0);
    let ran = AtomicUsize::new(0);
    let limit = options.stop_after_runs.unwrap_or(usize::MAX);
    let work = || {
        todo.par_iter().try_for_each(|&(case, seed)| {
            if started.fetch_add(1, Ordering::SeqCst) >= limit {
                return Ok(());
            }
            let t0 = Instant::now();
            let row = run_row(study, case, seed);
            let line = match &row.error {
                Some(e) if row.status != "ok" => {
                    format!("{} seed {seed}: failed: {e}", display_key(&case.key))
                }
                _ => format!(
                    "{} seed {seed}: driver RMS {:.3} g ({:.1} s)",
                    display_key(&case.key),
                    row.metrics["driver_acc_rms_g"].unwrap_or(f64::NAN),
                    t0.elapsed().as_secs_f64()
                ),
            };
            store.append(row)?;
            ran.fetch_add(1, Ordering::SeqCst);
            progress.finished(store.len(), &line);
            Ok::<(), StudyError>(())
        })
    };
    let result = in_pool(options.threads, work)?;
    progress.end();
    result?;
    let complete = store.len() == total;
    let rows = store.sorted_rows(study);
    if complete {
        finish(study, &store, out_dir, options.charts, options.shard)?;
    }
    let failed = rows.iter().filter(|r| r.status != "ok").count();
    Ok(SweepReport {
        total_runs: total,
        skipped,
        ran: ran.into_inner(),
        failed,
        complete,
        rows,
    })
}

/// The (case, seed) runs of `study` in order, or those of one shard.
pub fn runs(study: &Study, shard: Option<Shard>) -> Vec<(&Case, u64)> {
    study
        .cases
        .iter()
        .flat_map(|c| study.seeds.iter().map(move |&s| (c, s)))
        .enumerate()
        .filter(|(k, _)| shard.is_none_or(|s| s.contains(*k)))
        .map(|(_, r)| r)
        .collect()
}

/// The files of a study whose runs are all in `store`: both results files rewritten in
/// order, `study.json`, and `cases.csv` and the charts (when `charts`), or, for a shard,
/// `shard.json` (the per-case table and the charts come with the merge).
pub fn finish(
    study: &Study,
    store: &Store,
    out_dir: &Path,
    charts: bool,
    shard: Option<Shard>,
) -> Result<(), StudyError> {
    let rows = store.sorted_rows(study);
    store.close(study)?;
    let layout = study.layout();
    layout.write(out_dir)?;
    match shard {
        Some(s) => shard::write_record(out_dir, study, s)?,
        None => {
            charts::write_case_table(&layout, &rows, out_dir)?;
            if charts {
                charts::write_charts(&layout, &rows, out_dir)?;
            }
        }
    }
    Ok(())
}

/// Run `f` on a pool of `threads` workers (None: rayon's global pool, all cores).
pub fn in_pool<R: Send>(
    threads: Option<usize>,
    f: impl FnOnce() -> R + Send,
) -> Result<R, StudyError> {
    match threads {
        Some(n) => Ok(rayon::ThreadPoolBuilder::new()
            .num_threads(n.max(1))
            .build()
            .map_err(|e| StudyError::invalid(Path::new("--threads"), "threads", e.to_string()))?
            .install(f)),
        None => Ok(f()),
    }
}

fn display_key(key: &str) -> &str {
    if key.is_empty() { "base" } else { key }
}
