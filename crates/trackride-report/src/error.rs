//! The one error type of the crate.

/// Why a report could not be made.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// An input file (time series, terrain, summary) is not what a run writes.
    #[error("{file}:{line}: {reason}")]
    Input {
        file: String,
        line: usize,
        reason: String,
    },
    /// `summary.json` lacks a key the report needs, or holds the wrong kind of value.
    #[error("{file}: `{key}`: {reason}")]
    Summary {
        file: String,
        key: String,
        reason: String,
    },
    /// A chart could not be drawn.
    #[error(transparent)]
    Chart(#[from] trackride_plot::PlotError),
    /// A spectrum could not be computed.
    #[error("{what}: {reason}")]
    Spectrum { what: String, reason: String },
}
