//! Studies from Python: a whole sweep on all cores (`sweep_local`, the command line's
//! `trackride sweep`), or a sweep whose runs are computed elsewhere: a `StudySession` holds
//! the study's result files in its output directory (locked, resumable, as `trackride sweep`
//! keeps them) and stores the rows that `run_chunk` computes on cluster workers.

use crate::failure::to_py;
use anyhow::{Result, anyhow};
use pyo3::prelude::*;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use trackride_frontend::loading::read_with_built_ins;
use trackride_study::store::{Row, Store};
use trackride_study::{ProgressMode, Study, SweepOptions, shard, sweep};

fn load(study_path: &Path, max_runs: u64) -> Result<Study> {
    Ok(Study::load_with_limit(
        study_path,
        &read_with_built_ins,
        max_runs,
    )?)
}

fn default_out(study: &Study, out: Option<String>) -> PathBuf {
    out.map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from("out").join(&study.name))
}

fn rows_json(rows: &[Row]) -> Result<String> {
    Ok(serde_json::to_string(rows)?)
}

/// Run the study's missing runs on `threads` threads (all cores by default) into `out`:
/// (the output directory, every row in (case, seed) order as JSON text).
#[pyfunction]
#[pyo3(signature = (study_path, out, threads, charts, max_runs))]
pub fn sweep_local(
    py: Python<'_>,
    study_path: String,
    out: Option<String>,
    threads: Option<usize>,
    charts: bool,
    max_runs: u64,
) -> PyResult<(String, String)> {
    py.detach(move || {
        let study = load(Path::new(&study_path), max_runs)?;
        let out = default_out(&study, out);
        let options = SweepOptions {
            threads,
            stop_after_runs: None,
            progress: ProgressMode::Quiet,
            charts,
            shard: None,
        };
        let report = sweep(&study, &out, &options)?;
        Ok((out.display().to_string(), rows_json(&report.rows)?))
    })
    .map_err(to_py)
}

/// The study last loaded by this process's `run_chunk` (a cluster worker runs many chunks of
/// one study): its file, run limit, identity.
type Cached = (PathBuf, u64, String, Arc<Study>);
static LOADED: Mutex<Option<Cached>> = Mutex::new(None);

fn cached_study(path: &Path, max_runs: u64, identity: &str) -> Result<Arc<Study>> {
    let mut slot = LOADED
        .lock()
        .map_err(|_| anyhow!("the study cache was poisoned by a panic"))?;
    if let Some((p, m, id, study)) = slot.as_ref()
        && p == path
        && *m == max_runs
        && id == identity
    {
        return Ok(study.clone());
    }
    let study = Arc::new(load(path, max_runs)?);
    let id = shard::identity(&study);
    if id != identity {
        return Err(anyhow!(
            "{}: the study's cases or base files read here differ from those of the sweep that sent this work (identity {id}, expected {identity}): the workers must see the same files",
            path.display()
        ));
    }
    *slot = Some((path.to_path_buf(), max_runs, id, study.clone()));
    Ok(study)
}

/// Compute the runs `runs` (positions in the study's (case, seed) list) of the study at
/// `study_path`, whose identity must be `identity`: one JSON row per run, in the order given.
#[pyfunction]
#[pyo3(signature = (study_path, runs, identity, max_runs))]
pub fn run_chunk(
    py: Python<'_>,
    study_path: String,
    runs: Vec<usize>,
    identity: String,
    max_runs: u64,
) -> PyResult<Vec<String>> {
    py.detach(move || {
        let study = cached_study(Path::new(&study_path), max_runs, &identity)?;
        let n = study.seeds.len();
        runs.iter()
            .map(|&k| {
                let case = study.cases.get(k / n).ok_or_else(|| {
                    anyhow!("run {k} is not in the study ({} runs)", study.run_count())
                })?;
                let row = trackride_study::sweep::run_row(&study, case, study.seeds[k % n]);
                Ok(serde_json::to_string(&row)?)
            })
            .collect::<Result<Vec<String>>>()
    })
    .map_err(to_py)
}

/// A study's results directory, open for rows computed elsewhere.
#[pyclass(module = "trackride._core")]
pub struct StudySession {
    study: Study,
    out: PathBuf,
    identity: String,
    store: Option<Store>,
}

impl StudySession {
    fn store(&self) -> Result<&Store> {
        self.store.as_ref().ok_or_else(|| released(&self.out))
    }
}

/// The error for a study whose results were already written and released.
fn released(out: &Path) -> anyhow::Error {
    anyhow!(
        "{}: the study's results are already written and released",
        out.display()
    )
}

#[pymethods]
impl StudySession {
    /// Load and check the study, open (and lock) its results in `out` [default:
    /// out/<study name>]; rows stored there before are kept.
    #[new]
    #[pyo3(signature = (study_path, out, max_runs))]
    fn new(
        py: Python<'_>,
        study_path: String,
        out: Option<String>,
        max_runs: u64,
    ) -> PyResult<Self> {
        py.detach(move || {
            let study = load(Path::new(&study_path), max_runs)?;
            let out = default_out(&study, out);
            let store = Store::open(&out, &study)?;
            Ok(StudySession {
                identity: shard::identity(&study),
                study,
                out,
                store: Some(store),
            })
        })
        .map_err(to_py)
    }

    #[getter]
    fn name(&self) -> String {
        self.study.name.clone()
    }

    #[getter]
    fn out(&self) -> String {
        self.out.display().to_string()
    }

    /// The study's identity (its cases, base files and seeds), which the workers check.
    #[getter]
    fn identity(&self) -> String {
        self.identity.clone()
    }

    /// Runs in the study.
    #[getter]
    fn total(&self) -> usize {
        self.study.run_count()
    }

    /// Runs stored so far.
    #[getter]
    fn done(&self) -> PyResult<usize> {
        Ok(self.store().map_err(to_py)?.len())
    }

    /// Positions in the (case, seed) list of the runs not yet stored, in order.
    fn todo(&self) -> PyResult<Vec<usize>> {
        let store = self.store().map_err(to_py)?;
        Ok(trackride_study::sweep::runs(&self.study, None)
            .into_iter()
            .enumerate()
            .filter(|(_, (case, seed))| !store.has(&case.key, *seed))
            .map(|(k, _)| k)
            .collect())
    }

    /// Store rows (JSON text from `run_chunk`), each flushed to both results files; a row of
    /// another study or of other base files is refused, one already stored is skipped.
    fn append(&self, py: Python<'_>, lines: Vec<String>) -> PyResult<()> {
        let store = self.store().map_err(to_py)?;
        py.detach(|| -> Result<()> {
            for line in &lines {
                let row: Row = serde_json::from_str(line)
                    .map_err(|e| anyhow!("{}: a row that does not parse: {e}", self.out.display()))?;
                let case = self
                    .study
                    .cases
                    .iter()
                    .find(|c| c.key == row.key)
                    .filter(|c| c.index == row.case && self.study.seeds.contains(&row.seed));
                match case {
                    Some(c) if c.fingerprint == row.fingerprint => {}
                    _ => {
                        return Err(anyhow!(
                            "{}: the run `{}`, seed {} does not belong to this study or was made from other base files",
                            self.out.display(),
                            row.key,
                            row.seed
                        ));
                    }
                }
                if !store.has(&row.key, row.seed) {
                    store.append(row)?;
                }
            }
            Ok(())
        })
        .map_err(to_py)
    }

    /// When every run is stored: write the ordered files, `study.json`, `cases.csv` and (when
    /// `charts`) the charts, release the directory, and return every row as JSON text.
    fn finish(&mut self, py: Python<'_>, charts: bool) -> PyResult<String> {
        let stored = self.store().map_err(to_py)?.len();
        if stored != self.study.run_count() {
            return Err(to_py(anyhow!(
                "{}: {stored} of the study's {} runs are stored: the sweep is not complete",
                self.out.display(),
                self.study.run_count()
            )));
        }
        let store = self
            .store
            .take()
            .ok_or_else(|| to_py(released(&self.out)))?;
        let (study, out) = (&self.study, &self.out);
        py.detach(|| -> Result<String> {
            trackride_study::sweep::finish(study, &store, out, charts, None)?;
            rows_json(&store.sorted_rows(study))
        })
        .map_err(to_py)
    }

    /// Release the directory without finishing (the rows stored stay; a later sweep resumes).
    fn close(&mut self) {
        self.store = None;
    }
}
