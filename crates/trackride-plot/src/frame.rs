//! The common figure: title on top, the plot with grid, tick labels and axis titles, the legend
//! strip below. Sizes the label areas from the measured tick labels so nothing is clipped.

use plotters::chart::{ChartBuilder, ChartContext};
use plotters::coord::Shift;
use plotters::coord::cartesian::Cartesian2d;
use plotters::drawing::{DrawingArea, DrawingAreaErrorKind};
use plotters::element::PathElement;
use plotters::prelude::DrawingBackend;
use plotters::style::{BLACK, Color};

use crate::axis::Axis;
use crate::legend::{Legend, LegendEntry};
use crate::style::{AXIS_LABEL_FONT_PX, TICK_FONT_PX, TITLE_FONT_PX, text};

/// Outcome of a drawing step on backend `DB`.
pub(crate) type DrawResult<DB> =
    Result<(), DrawingAreaErrorKind<<DB as DrawingBackend>::ErrorType>>;

/// The plot a chart draws its data into; coordinates are data units.
pub(crate) type Plot<'a, DB> = ChartContext<'a, DB, Cartesian2d<Axis, Axis>>;

const OUTER_MARGIN_PX: u32 = 14;
/// Smallest gap between neighbouring x tick labels.
const X_LABEL_GAP_PX: u32 = 24;
/// Vertical pitch of y tick labels.
const Y_LABEL_PITCH_PX: u32 = 48;
/// Largest share of the canvas height the legend may take.
const MAX_LEGEND_SHARE: f64 = 0.3;
/// Smallest title font, when a long title has to shrink to fit.
const MIN_TITLE_FONT_PX: f64 = 12.0;

/// What the frame shows around the data.
pub(crate) struct Frame<'t> {
    pub(crate) title: &'t str,
    pub(crate) x_label: &'t str,
    pub(crate) y_label: &'t str,
    pub(crate) x_axis: Axis,
    pub(crate) y_axis: Axis,
    pub(crate) legend: Vec<LegendEntry>,
    /// Room right of the plot for labels placed by the chart itself.
    pub(crate) right_margin_px: u32,
}

fn text_width<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, s: &str, size_px: f64) -> u32 {
    root.estimate_text_size(s, &text(size_px))
        .map(|(w, _)| w)
        .unwrap_or((s.chars().count() as f64 * size_px * 0.6) as u32)
}

impl Frame<'_> {
    /// Draws the frame on `root`, then `body` into the plot, then the plot's border on top.
    pub(crate) fn draw<DB, F>(self, root: &DrawingArea<DB, Shift>, body: F) -> DrawResult<DB>
    where
        DB: DrawingBackend,
        F: FnOnce(&mut Plot<'_, DB>) -> DrawResult<DB>,
    {
        let (width, height) = root.dim_in_pixel();
        let mut title_px = TITLE_FONT_PX;
        while title_px > MIN_TITLE_FONT_PX
            && text_width(root, self.title, title_px) > width - 2 * OUTER_MARGIN_PX
        {
            title_px -= 1.0;
        }
        let title_band = (title_px * 1.8) as u32;
        let x_area = (TICK_FONT_PX * 1.4 + AXIS_LABEL_FONT_PX * 1.6 + 12.0) as u32;
        // The legend starts under the plot's left edge, which depends on the y tick labels,
        // whose number depends on the plot height left by the legend: settle in two rounds.
        let mut y_area = 0;
        let legend_height = (f64::from(height) * MAX_LEGEND_SHARE) as u32;
        let mut legend = Legend::layout(
            root,
            self.legend.clone(),
            width.saturating_sub(2 * OUTER_MARGIN_PX),
            legend_height,
        );
        let mut y_axis = self.y_axis.clone();
        for _ in 0..2 {
            let plot_height = height
                .saturating_sub(legend.height_px() + title_band + x_area + 2 * OUTER_MARGIN_PX)
                .max(50);
            y_axis = self
                .y_axis
                .clone()
                .with_max_labels((plot_height / Y_LABEL_PITCH_PX) as usize);
            let y_tick_w = y_axis
                .major_ticks()
                .iter()
                .map(|t| text_width(root, &y_axis.label(*t), TICK_FONT_PX))
                .max()
                .unwrap_or(0);
            y_area = y_tick_w + 16 + (AXIS_LABEL_FONT_PX * 1.6) as u32;
            let legend_width = width.saturating_sub(2 * OUTER_MARGIN_PX + y_area).max(100);
            legend = Legend::layout(root, self.legend.clone(), legend_width, legend_height);
        }
        let plot_width = width
            .saturating_sub(y_area + 2 * OUTER_MARGIN_PX + self.right_margin_px)
            .max(50);
        let x_axis = fit_x_labels(root, self.x_axis, plot_width);
        // The last x tick label is centred on the plot's right edge: keep room for its half.
        let last_x_label_half = x_axis
            .major_ticks()
            .last()
            .map_or(0, |t| text_width(root, &x_axis.label(*t), TICK_FONT_PX) / 2);
        let right_margin = (OUTER_MARGIN_PX + self.right_margin_px).max(last_x_label_half + 6);

        let (upper, lower) = root.split_vertically(height.saturating_sub(legend.height_px()));
        let mut chart = ChartBuilder::on(&upper)
            .caption(self.title, text(title_px))
            .margin(OUTER_MARGIN_PX)
            .margin_right(right_margin)
            .x_label_area_size(x_area)
            .y_label_area_size(y_area)
            .build_cartesian_2d(x_axis.clone(), y_axis.clone())?;
        chart
            .configure_mesh()
            .x_desc(self.x_label)
            .y_desc(self.y_label)
            .label_style(text(TICK_FONT_PX))
            .axis_desc_style(text(AXIS_LABEL_FONT_PX))
            .bold_line_style(BLACK.mix(0.16))
            .light_line_style(BLACK.mix(0.06))
            .draw()?;

        let plot_left = chart.plotting_area().get_pixel_range().0.start;
        legend.draw(&lower, (plot_left - lower.get_base_pixel().0, 0))?;

        body(&mut chart)?;

        let (x0, x1, y0, y1) = (x_axis.lo(), x_axis.hi(), y_axis.lo(), y_axis.hi());
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(x0, y0), (x1, y0), (x1, y1), (x0, y1), (x0, y0)],
            BLACK.stroke_width(1),
        )))?;
        Ok(())
    }
}

/// The x axis with as many labelled ticks as fit side by side in `plot_width` pixels.
fn fit_x_labels<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    axis: Axis,
    plot_width: u32,
) -> Axis {
    // a categorical axis tries to name every category first
    let mut max_labels = axis
        .category_count()
        .unwrap_or((plot_width / 70) as usize)
        .max(2);
    loop {
        let candidate = axis.clone().with_max_labels(max_labels);
        let ticks = candidate.major_ticks();
        let widest = ticks
            .iter()
            .map(|t| text_width(root, &candidate.label(*t), TICK_FONT_PX))
            .max()
            .unwrap_or(0);
        let needed = ticks.len() as u32 * (widest + X_LABEL_GAP_PX);
        if needed <= plot_width || max_labels <= 2 {
            return candidate;
        }
        max_labels -= 1;
    }
}
