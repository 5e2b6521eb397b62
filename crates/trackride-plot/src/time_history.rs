//! Time histories: several series against a shared "time (s)" axis (or another running
//! variable, such as distance along a road), optionally with a shaded span.

use crate::axis::{Axis, Scale};
use crate::line_chart::{Curve, LineChart};
use crate::output::write_chart;
use crate::series::{Series, check_shapes, joint_bounds};
use crate::{ChartTarget, PlotError};

/// Fraction of the value span added above and below the data.
const Y_PAD: f64 = 0.05;

/// A span of the running variable drawn shaded behind the data, e.g. a run's fade-in that the
/// statistics leave out; `label` is its legend text.
#[derive(Debug, Clone, Copy)]
pub struct ShadedSpan<'a> {
    pub from: f64,
    pub to: f64,
    pub label: &'a str,
}

/// What [`time_history_with`] draws beyond the series.
#[derive(Debug, Clone, Copy)]
pub struct TimeHistoryOptions<'a> {
    /// Title of the x axis, with its unit.
    pub x_label: &'a str,
    pub shaded: Option<ShadedSpan<'a>>,
}

impl Default for TimeHistoryOptions<'_> {
    fn default() -> Self {
        TimeHistoryOptions {
            x_label: "time (s)",
            shaded: None,
        }
    }
}

/// Line chart of time histories (`x` in seconds), several series on one axes. The time axis
/// spans the data exactly; long records are reduced to the pixel columns before drawing.
pub fn time_history<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    y_label: &str,
    series: &[Series],
) -> Result<(), PlotError> {
    time_history_with(
        target,
        title,
        y_label,
        series,
        &TimeHistoryOptions::default(),
    )
}

/// As [`time_history`], with another x-axis title and an optional shaded span (a span with
/// non-finite ends or `to <= from` is an error; one outside the data is not drawn).
pub fn time_history_with<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    y_label: &str,
    series: &[Series],
    options: &TimeHistoryOptions,
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    check_shapes(path, series)?;
    if let Some(s) = options.shaded
        && !(s.from.is_finite() && s.to.is_finite() && s.to > s.from)
    {
        return Err(PlotError::InvalidParameter {
            path: path.clone(),
            field: "shaded".to_string(),
            reason: format!(
                "must span from < to, both finite; got {} to {}",
                s.from, s.to
            ),
        });
    }
    let ((t_lo, t_hi), (y_lo, y_hi)) = joint_bounds(
        path,
        series,
        f64::is_finite,
        f64::is_finite,
        "no point has both a finite time and a finite value",
    )?;
    let x_axis = if t_hi > t_lo {
        Axis::exact(Scale::Linear, t_lo, t_hi)
    } else {
        Axis::fit(Scale::Linear, t_lo, t_hi, 0.0)
    };
    let chart = LineChart {
        title,
        x_label: options.x_label,
        y_label,
        x_axis,
        y_axis: Axis::fit(Scale::Linear, y_lo, y_hi, Y_PAD),
        curves: series
            .iter()
            .map(|s| Curve {
                series: *s,
                spread: None,
            })
            .collect(),
        markers: false,
        shade: options.shaded.map(|s| (s.from, s.to, s.label)),
    };
    write_chart(target, &chart)
}
