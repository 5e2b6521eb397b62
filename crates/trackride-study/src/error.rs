//! Errors of the study crate: bad study or calibration files (found before any case runs),
//! unusable base files, and result-store problems.

use std::path::PathBuf;

#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// A study or calibration file value that cannot be used: the file, the field, why.
    #[error("{file}: `{field}`: {reason}")]
    Invalid {
        file: PathBuf,
        field: String,
        reason: String,
    },
    /// A base scenario or vehicle that does not parse or validate once a case's parameters
    /// are applied.
    #[error("case {case}: {reason}")]
    Case { case: String, reason: String },
    #[error("cannot read {path}")]
    Read {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("cannot write {path}")]
    Write {
        path: PathBuf,
        source: std::io::Error,
    },
    #[error("{path}: {reason}")]
    Parse { path: PathBuf, reason: String },
    /// The output directory holds results that do not belong to this study.
    #[error("{path}: {reason}")]
    Foreign { path: PathBuf, reason: String },
    /// Another sweep holds the output directory.
    #[error("{path}: another sweep is writing there: wait for it to finish, or give another --out")]
    Busy { path: PathBuf },
    #[error("chart {0}")]
    Plot(#[from] trackride_plot::PlotError),
}

impl StudyError {
    pub(crate) fn invalid(
        file: &std::path::Path,
        field: impl Into<String>,
        reason: impl Into<String>,
    ) -> Self {
        StudyError::Invalid {
            file: file.to_path_buf(),
            field: field.into(),
            reason: reason.into(),
        }
    }
}
