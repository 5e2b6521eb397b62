//! Metric-against-parameter charts for studies: line and markers, optional error bars.

use crate::axis::{Axis, Scale};
use crate::line_chart::{Curve, LineChart};
use crate::output::write_chart;
use crate::series::{Series, SpreadSeries, bounds, check_pair, check_shapes, merge};
use crate::{ChartTarget, PlotError};

/// Fraction of each axis span (in decades on a log axis) added around the data.
const PAD: f64 = 0.05;

/// Line-and-marker chart of `y` against `x`, each axis linear or base-10 log. Points a log
/// axis cannot show (non-positive) are skipped.
pub fn xy_chart<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[Series],
    log_x: bool,
    log_y: bool,
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    check_shapes(path, series)?;
    let curves = series
        .iter()
        .map(|s| Curve {
            series: *s,
            spread: None,
        })
        .collect();
    draw_xy(target, title, (x_label, y_label), curves, (log_x, log_y))
}

/// As [`xy_chart`], with an error bar `y[i] ± spread[i]` at every point.
pub fn xy_chart_with_spread<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    x_label: &str,
    y_label: &str,
    series: &[SpreadSeries],
    log_x: bool,
    log_y: bool,
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    let plain: Vec<Series> = series.iter().map(|s| s.series).collect();
    check_shapes(path, &plain)?;
    for s in series {
        check_pair(
            path,
            s.series.label,
            ("y", s.series.y.len()),
            ("spread", s.spread.len()),
        )?;
        if let Some(i) = s.spread.iter().position(|v| !(v.is_finite() && *v >= 0.0)) {
            return Err(PlotError::InvalidParameter {
                path: path.to_path_buf(),
                field: format!("spread[{i}] of series {:?}", s.series.label),
                reason: format!("must be finite and non-negative; got {}", s.spread[i]),
            });
        }
    }
    let curves = series
        .iter()
        .map(|s| Curve {
            series: s.series,
            spread: Some(s.spread),
        })
        .collect();
    draw_xy(target, title, (x_label, y_label), curves, (log_x, log_y))
}

fn scale(log: bool) -> Scale {
    if log { Scale::Log10 } else { Scale::Linear }
}

fn draw_xy(
    target: ChartTarget,
    title: &str,
    (x_label, y_label): (&str, &str),
    curves: Vec<Curve>,
    (log_x, log_y): (bool, bool),
) -> Result<(), PlotError> {
    let path = &target.error_path();
    let (x_scale, y_scale) = (scale(log_x), scale(log_y));
    let accept = |s: Scale, v: f64| v.is_finite() && (s == Scale::Linear || v > 0.0);
    let (mut x_all, mut y_all) = (None, None);
    for c in &curves {
        let spread = c.spread.unwrap_or(&[]);
        let points: Vec<(f64, f64, f64)> = (0..c.series.x.len())
            .map(|i| {
                (
                    c.series.x[i],
                    c.series.y[i],
                    spread.get(i).copied().unwrap_or(0.0),
                )
            })
            .filter(|(x, y, _)| accept(x_scale, *x) && accept(y_scale, *y))
            .collect();
        let (Some(xb), Some(yb)) = (
            bounds(points.iter().map(|p| p.0)),
            bounds(
                points
                    .iter()
                    .flat_map(|p| [p.1 - p.2, p.1 + p.2])
                    .filter(|v| accept(y_scale, *v)),
            ),
        ) else {
            return Err(PlotError::NoPlottableData {
                path: path.to_path_buf(),
                label: c.series.label.to_string(),
                reason: if log_x || log_y {
                    "no point is finite (and positive on the log axes)"
                } else {
                    "no point is finite"
                },
            });
        };
        x_all = Some(merge(x_all, xb));
        y_all = Some(merge(y_all, yb));
    }
    let (Some((x_lo, x_hi)), Some((y_lo, y_hi))) = (x_all, y_all) else {
        return Err(PlotError::NoSeries {
            path: path.to_path_buf(),
        });
    };
    let chart = LineChart {
        title,
        x_label,
        y_label,
        x_axis: Axis::fit(x_scale, x_lo, x_hi, PAD),
        y_axis: Axis::fit(y_scale, y_lo, y_hi, PAD),
        curves,
        markers: true,
        shade: None,
    };
    write_chart(target, &chart)
}
