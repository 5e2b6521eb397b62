//! What the tables and charts of a finished study need, without its base files: the varied
//! parameters with their levels, each case's levels, the seeds and the charted metrics.
//! Written beside the results as `study.json`, so a study's directory can be reported on its
//! own (`trackride report DIR`).

use crate::error::StudyError;
use crate::plan::Study;
use crate::study_spec::Combine;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The file name of the layout in a study's output directory.
pub const FILE: &str = "study.json";

/// One varied parameter as the tables and charts show it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LayoutParameter {
    pub name: String,
    /// Its dotted path in the scenario or vehicle file.
    pub path: String,
    /// Level labels in order.
    pub labels: Vec<String>,
    /// Each level's position on a numeric axis (the value itself when `numeric`).
    pub x: Vec<f64>,
    /// True when every level is a number (a numeric axis); false for classes, lists and
    /// named sets (a categorical axis).
    pub numeric: bool,
    /// A log-spaced range: a log axis.
    pub log_scale: bool,
}

/// A study's layout.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StudyLayout {
    pub name: String,
    pub file: PathBuf,
    pub scenario: PathBuf,
    pub combine: Combine,
    pub seeds: Vec<u64>,
    pub parameters: Vec<LayoutParameter>,
    /// Per case (in case order), the level index of each parameter.
    pub cases: Vec<Vec<usize>>,
    /// Names of the charted metrics.
    pub charts: Vec<String>,
}

impl Study {
    /// The study's layout.
    pub fn layout(&self) -> StudyLayout {
        StudyLayout {
            name: self.name.clone(),
            file: self.file.clone(),
            scenario: self.scenario_path.clone(),
            combine: self.combine,
            seeds: self.seeds.clone(),
            parameters: self
                .parameters
                .iter()
                .map(|p| LayoutParameter {
                    name: p.name.clone(),
                    path: p.path.to_string(),
                    labels: p.levels.iter().map(|l| l.label.clone()).collect(),
                    x: p.levels.iter().map(|l| l.x).collect(),
                    numeric: p.numeric,
                    log_scale: p.log_scale,
                })
                .collect(),
            cases: self.cases.iter().map(|c| c.levels.clone()).collect(),
            charts: self
                .charts
                .iter()
                .map(|&m| crate::metrics::METRICS[m].to_string())
                .collect(),
        }
    }
}

impl StudyLayout {
    /// The label of case `case`'s level of parameter `p`.
    pub fn label(&self, case: usize, p: usize) -> &str {
        &self.parameters[p].labels[self.cases[case][p]]
    }

    /// `name=label; …` of a case, in parameter order.
    pub fn case_text(&self, case: usize) -> String {
        self.parameters
            .iter()
            .enumerate()
            .map(|(p, q)| format!("{}={}", q.name, self.label(case, p)))
            .collect::<Vec<_>>()
            .join("; ")
    }

    /// Write `study.json` into `dir` (atomically).
    pub fn write(&self, dir: &Path) -> Result<(), StudyError> {
        let path = dir.join(FILE);
        let text = serde_json::to_string_pretty(self).map_err(|e| StudyError::Write {
            path: path.clone(),
            source: std::io::Error::other(e),
        })?;
        crate::store::write_atomic(&path, text.as_bytes())
    }

    /// Read `study.json` from `dir` (a regular file within `input_file::MAX_JSON_BYTES`).
    pub fn read(dir: &Path) -> Result<StudyLayout, StudyError> {
        let path = dir.join(FILE);
        let text = crate::input_file::read_text(&path, crate::input_file::MAX_JSON_BYTES).map_err(
            |source| StudyError::Read {
                path: path.clone(),
                source,
            },
        )?;
        serde_json::from_str(&text).map_err(|e| StudyError::Parse {
            path,
            reason: e.to_string(),
        })
    }
}
