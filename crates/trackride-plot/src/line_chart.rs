//! The chart behind `time_history`, `psd` and `xy_chart`: lines, optional markers and error
//! bars on two axes, one colour per series, and a legend.

use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::element::{Circle, PathElement, Rectangle};
use plotters::prelude::DrawingBackend;
use plotters::style::{Color, RGBColor};

use crate::axis::Axis;
use crate::clip::clip_polyline;
use crate::frame::{DrawResult, Frame, Plot};
use crate::legend::LegendEntry;
use crate::output::Chart;
use crate::series::Series;
use crate::stroke::{Joins, draw_runs};
use crate::style::{CANVAS_PX, LINE_PX, MARKER_PX, series_colour};
use crate::trace::{line_runs, visible_points};

/// One drawn series and its optional error-bar half-heights.
pub(crate) struct Curve<'a> {
    pub(crate) series: Series<'a>,
    pub(crate) spread: Option<&'a [f64]>,
}

pub(crate) struct LineChart<'a> {
    pub(crate) title: &'a str,
    pub(crate) x_label: &'a str,
    pub(crate) y_label: &'a str,
    pub(crate) x_axis: Axis,
    pub(crate) y_axis: Axis,
    pub(crate) curves: Vec<Curve<'a>>,
    pub(crate) markers: bool,
    /// A shaded span of x (drawn behind the data) with its legend text.
    pub(crate) shade: Option<(f64, f64, &'a str)>,
}

/// Colour of a shaded span and its opacity (the grid shows through), and the same shade on
/// white for the legend swatch: 255 - 0.16 × (255 - 110) = 232.
const SHADE_COLOUR: RGBColor = RGBColor(110, 110, 110);
const SHADE_ALPHA: f64 = 0.16;
const SHADE_ON_WHITE: RGBColor = RGBColor(232, 232, 232);
/// Height of the shaded span's legend swatch.
const SHADE_SWATCH_PX: u32 = 12;

/// Half-width of an error bar's caps.
const CAP_PX: f64 = 5.0;

impl Chart for LineChart<'_> {
    fn canvas_px(&self) -> (u32, u32) {
        CANVAS_PX
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        joins: Joins,
    ) -> DrawResult<DB> {
        let mut legend: Vec<LegendEntry> = self
            .curves
            .iter()
            .enumerate()
            .map(|(i, c)| LegendEntry {
                text: c.series.label.to_string(),
                colour: series_colour(i),
                line_px: LINE_PX,
                marker: self.markers,
            })
            .collect();
        if let Some((_, _, label)) = self.shade {
            legend.push(LegendEntry {
                text: label.to_string(),
                colour: SHADE_ON_WHITE,
                line_px: SHADE_SWATCH_PX,
                marker: false,
            });
        }
        let frame = Frame {
            title: self.title,
            x_label: self.x_label,
            y_label: self.y_label,
            x_axis: self.x_axis.clone(),
            y_axis: self.y_axis.clone(),
            legend,
            right_margin_px: 0,
        };
        frame.draw(root, |plot| {
            if let Some((from, to, _)) = self.shade {
                let (lo, hi) = (from.max(self.x_axis.lo()), to.min(self.x_axis.hi()));
                if hi > lo {
                    plot.draw_series(std::iter::once(Rectangle::new(
                        [(lo, self.y_axis.lo()), (hi, self.y_axis.hi())],
                        SHADE_COLOUR.mix(SHADE_ALPHA).filled(),
                    )))?;
                }
            }
            for (i, curve) in self.curves.iter().enumerate() {
                self.draw_curve(plot, curve, i, joins)?;
            }
            Ok(())
        })
    }
}

impl LineChart<'_> {
    fn draw_curve<DB: DrawingBackend>(
        &self,
        plot: &mut Plot<'_, DB>,
        curve: &Curve,
        index: usize,
        joins: Joins,
    ) -> DrawResult<DB> {
        let colour = series_colour(index);
        let (x, y) = (curve.series.x, curve.series.y);
        let (width_px, _) = plot.plotting_area().dim_in_pixel();
        if let Some(spread) = curve.spread {
            let bars = error_bars(x, y, spread, &self.x_axis, &self.y_axis, width_px);
            plot.draw_series(
                bars.into_iter()
                    .map(|bar| PathElement::new(bar, colour.stroke_width(1))),
            )?;
        }
        let runs = line_runs(x, y, &self.x_axis, &self.y_axis, width_px as usize);
        draw_runs(plot, runs, colour.stroke_width(LINE_PX), joins)?;
        if self.markers {
            plot.draw_series(
                visible_points(x, y, &self.x_axis, &self.y_axis)
                    .map(|p| Circle::new(p, MARKER_PX, colour.filled())),
            )?;
        }
        Ok(())
    }
}

/// The visible parts of the bars `y ± spread` with their caps, in data units. A lower end that
/// a log axis cannot show runs to the bottom of the plot.
fn error_bars(
    x: &[f64],
    y: &[f64],
    spread: &[f64],
    x_axis: &Axis,
    y_axis: &Axis,
    width_px: u32,
) -> Vec<Vec<(f64, f64)>> {
    let cap = CAP_PX / f64::from(width_px.max(1));
    let mut unit_runs = Vec::new();
    for ((&xi, &yi), &si) in x.iter().zip(y).zip(spread) {
        if !(x_axis.accepts(xi) && y_axis.accepts(yi)) || si <= 0.0 {
            continue;
        }
        let u = x_axis.to_unit(xi);
        let top = y_axis.to_unit(yi + si);
        let bottom = if y_axis.accepts(yi - si) {
            y_axis.to_unit(yi - si)
        } else {
            -1.0
        };
        clip_polyline(&[(u, bottom), (u, top)], &mut unit_runs);
        clip_polyline(&[(u - cap, top), (u + cap, top)], &mut unit_runs);
        if bottom > -1.0 {
            clip_polyline(&[(u - cap, bottom), (u + cap, bottom)], &mut unit_runs);
        }
    }
    unit_runs
        .into_iter()
        .map(|run| {
            run.into_iter()
                .map(|(u, v)| (x_axis.value_at(u), y_axis.value_at(v)))
                .collect()
        })
        .collect()
}
