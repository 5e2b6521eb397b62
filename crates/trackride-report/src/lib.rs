//! trackride-report: one self-contained HTML page per run or study, an engineer can send on:
//! the run's identity, warnings, the Table-2 block (beside the paper's values for its cases),
//! ride comfort with the verdicts, the contacts, and charts as inline SVG (trackride-plot);
//! inline style, no scripts, nothing fetched, printable.
//!
//! - [`read_run_record`], [`read_terrain_record`]: a run's `timeseries.csv` and `terrain.csv`
//!   read in one pass and bounded memory; stations found from the header.
//! - [`run_report`]: the page of one run, from those and its `summary.json`.
//! - [`sweep_report`]: the page of a parametric study, from its layout and result rows.
//! - [`ride_warnings`]: a run that flies or turns over, said in words (also printed by
//!   `trackride simulate`).
//!
//! The library builds strings; the command line reads and writes the files.

mod error;
mod html;
mod min_max_trace;
mod numbers;
mod ride_checks;
mod run_record;
mod run_report;
mod sweep_report;

pub use error::ReportError;
pub use ride_checks::{ATTITUDE_LIMIT_DEG, LIFT_OFF_SHARE_LIMIT, RideFacts, ride_warnings};
pub use run_record::{
    ColumnStats, HULL_COLUMNS, RunRecord, StationColumns, StationQuantity, TerrainRecord,
    read_run_record, read_terrain_record,
};
pub use run_report::{RunReportInputs, paper_case, run_report};
pub use sweep_report::{SweepReportInputs, sweep_report, sweep_warnings};

/// The file name of a report in a run's or a study's directory.
pub const REPORT_FILE: &str = "report.html";
