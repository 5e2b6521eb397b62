//! Charts for trackride, as PNG or SVG (chosen by the file's extension), readable without the
//! docs: a title, axis titles with units, a legend under the plot.
//!
//! - [`time_history`]: signals against time.
//! - [`psd`]: power spectral densities on log-log axes.
//! - [`fdp_chart`]: the paper's Figs. 7-8, a one-third-octave spectrum over the nine ISO 2631
//!   (1978/85) fatigue-decreased-proficiency curves, the exposure verdict in the legend.
//! - [`xy_chart`], [`xy_chart_with_spread`]: a metric against a study parameter.
//! - [`category_chart`]: values by category (stations, classes, named sets) with range bars.
//!
//! Each takes a [`ChartTarget`]: a file (PNG or SVG by extension) or an SVG document in memory
//! for a page that embeds it.
//!
//! Text uses the embedded DejaVu Sans (no system fonts). Files are written atomically: on any
//! error nothing is left at the target path, and an older chart there stays intact.

mod axis;
mod category_chart;
mod clip;
mod decimate;
mod error;
mod fdp_chart;
mod font;
mod format;
mod frame;
mod label_layout;
mod legend;
mod line_chart;
mod output;
mod psd;
mod series;
mod stroke;
mod style;
mod target;
mod time_history;
mod trace;
mod xy_chart;

pub use category_chart::{CategorySeries, category_chart};
pub use error::PlotError;
pub use fdp_chart::{FdpSpectrum, fdp_chart};
pub use format::ChartFormat;
pub use psd::psd;
pub use series::{Series, SpreadSeries};
pub use target::ChartTarget;
pub use time_history::{ShadedSpan, TimeHistoryOptions, time_history, time_history_with};
pub use xy_chart::{xy_chart, xy_chart_with_spread};
