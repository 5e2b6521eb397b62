//! Values by category (stations, classes, named parameter sets) on a categorical x axis: a
//! marker per category and series, with an optional range bar (min to max, mean ± s.d.).

use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::element::{Circle, PathElement};
use plotters::prelude::DrawingBackend;
use plotters::style::Color;

use crate::axis::{Axis, Scale};
use crate::frame::{DrawResult, Frame};
use crate::legend::LegendEntry;
use crate::output::{Chart, write_chart};
use crate::series::{bounds, check_pair};
use crate::stroke::Joins;
use crate::style::{CANVAS_PX, LINE_PX, MARKER_PX, series_colour};
use crate::{ChartTarget, PlotError};

/// One series over the categories: a marker at `y[k]` for category `k` and, when `range` is
/// given, a bar from `range.0[k]` to `range.1[k]`. Non-finite values are not drawn.
#[derive(Debug, Clone, Copy)]
pub struct CategorySeries<'a> {
    /// Legend text.
    pub label: &'a str,
    pub y: &'a [f64],
    pub range: Option<(&'a [f64], &'a [f64])>,
}

/// Fraction of a category's slot that the markers of all series share, side by side.
const DODGE_WIDTH: f64 = 0.5;
/// Fraction of the value span added above and below the data.
const PAD: f64 = 0.05;
/// Half-width of a range bar's caps, as a fraction of a slot.
const CAP_SLOT: f64 = 0.06;

/// Chart of values by category: `categories` name the x positions in order; each series has
/// one value (and optionally one range) per category; markers of several series sit side by
/// side within their category. `log_y` draws the values on a base-10 log axis (non-positive
/// values are then not drawn).
pub fn category_chart<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    (x_label, y_label): (&str, &str),
    categories: &[&str],
    series: &[CategorySeries],
    log_y: bool,
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    if series.is_empty() || categories.is_empty() {
        return Err(PlotError::NoSeries { path: path.clone() });
    }
    let scale = if log_y { Scale::Log10 } else { Scale::Linear };
    let accept = |v: &f64| v.is_finite() && (!log_y || *v > 0.0);
    let mut y_all: Option<(f64, f64)> = None;
    for s in series {
        check_pair(
            path,
            s.label,
            ("categories", categories.len()),
            ("y", s.y.len()),
        )?;
        if let Some((lo, hi)) = s.range {
            check_pair(path, s.label, ("y", s.y.len()), ("range.0", lo.len()))?;
            check_pair(path, s.label, ("y", s.y.len()), ("range.1", hi.len()))?;
        }
        let values =
            s.y.iter()
                .chain(
                    s.range
                        .iter()
                        .flat_map(|(lo, hi)| lo.iter().chain(hi.iter())),
                )
                .copied()
                .filter(accept);
        let Some(b) = bounds(values) else {
            return Err(PlotError::NoPlottableData {
                path: path.clone(),
                label: s.label.to_string(),
                reason: if log_y {
                    "no value is finite and positive"
                } else {
                    "no value is finite"
                },
            });
        };
        y_all = Some(crate::series::merge(y_all, b));
    }
    let (y_lo, y_hi) = y_all.expect("at least one series");
    let chart = CategoryChart {
        title,
        x_label,
        y_label,
        x_axis: Axis::categories(categories),
        y_axis: Axis::fit(scale, y_lo, y_hi, PAD),
        series,
    };
    write_chart(target, &chart)
}

struct CategoryChart<'a> {
    title: &'a str,
    x_label: &'a str,
    y_label: &'a str,
    x_axis: Axis,
    y_axis: Axis,
    series: &'a [CategorySeries<'a>],
}

impl CategoryChart<'_> {
    /// x of series `i` of `n` within category `k`.
    fn dodged(k: usize, i: usize, n: usize) -> f64 {
        if n <= 1 {
            k as f64
        } else {
            k as f64 - DODGE_WIDTH / 2.0 + DODGE_WIDTH * i as f64 / (n - 1) as f64
        }
    }
}

impl Chart for CategoryChart<'_> {
    fn canvas_px(&self) -> (u32, u32) {
        CANVAS_PX
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        _joins: Joins,
    ) -> DrawResult<DB> {
        let legend = self
            .series
            .iter()
            .enumerate()
            .map(|(i, s)| LegendEntry {
                text: s.label.to_string(),
                colour: series_colour(i),
                line_px: LINE_PX,
                marker: true,
            })
            .collect();
        let frame = Frame {
            title: self.title,
            x_label: self.x_label,
            y_label: self.y_label,
            x_axis: self.x_axis.clone(),
            y_axis: self.y_axis.clone(),
            legend,
            right_margin_px: 0,
        };
        let n = self.series.len();
        let shown = |v: f64| self.y_axis.accepts(v);
        frame.draw(root, |plot| {
            for (i, s) in self.series.iter().enumerate() {
                let colour = series_colour(i);
                if let Some((lo, hi)) = s.range {
                    let mut bars = Vec::new();
                    for (k, (&a, &b)) in lo.iter().zip(hi).enumerate() {
                        if !(shown(a) && shown(b)) {
                            continue;
                        }
                        let x = Self::dodged(k, i, n);
                        bars.push(vec![(x, a), (x, b)]);
                        bars.push(vec![(x - CAP_SLOT, a), (x + CAP_SLOT, a)]);
                        bars.push(vec![(x - CAP_SLOT, b), (x + CAP_SLOT, b)]);
                    }
                    plot.draw_series(
                        bars.into_iter()
                            .map(|bar| PathElement::new(bar, colour.stroke_width(LINE_PX))),
                    )?;
                }
                plot.draw_series(s.y.iter().enumerate().filter(|(_, v)| shown(**v)).map(
                    |(k, &v)| {
                        Circle::new((Self::dodged(k, i, n), v), MARKER_PX + 1, colour.filled())
                    },
                ))?;
            }
            Ok(())
        })
    }
}
