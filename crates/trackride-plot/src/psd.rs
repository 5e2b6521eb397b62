//! Power spectral densities on log-log axes.

use crate::axis::{Axis, Scale};
use crate::line_chart::{Curve, LineChart};
use crate::output::write_chart;
use crate::series::{Series, check_shapes, joint_bounds};
use crate::{ChartTarget, PlotError};

/// Decades shown below the highest value: a simulated PSD can fall to 10⁻³⁰ above its
/// filters, which would squash everything of interest into the top of the chart.
const MAX_DECADES_BELOW_PEAK: f64 = 12.0;

/// Log-log PSD chart, "frequency (Hz)" against `y_label` (e.g. "PSD ((m/s²)²/Hz)"), over
/// `f_range_hz = (lowest, highest)`. Non-positive values cannot be shown on log axes and are
/// skipped (breaking the line); so are points outside the range.
pub fn psd<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    y_label: &str,
    f_range_hz: (f64, f64),
    series: &[Series],
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    let (f_lo, f_hi) = f_range_hz;
    if !(f_lo.is_finite() && f_hi.is_finite() && f_lo > 0.0 && f_hi > f_lo) {
        return Err(PlotError::InvalidParameter {
            path: path.to_path_buf(),
            field: "f_range_hz".to_string(),
            reason: format!(
                "must be (lowest, highest) with 0 < lowest < highest, finite; got ({f_lo}, {f_hi})"
            ),
        });
    }
    check_shapes(path, series)?;
    let in_band = move |f: f64| f.is_finite() && f >= f_lo && f <= f_hi;
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let (_, (y_lo, y_hi)) = joint_bounds(
        path,
        series,
        in_band,
        positive,
        "no positive finite value inside f_range_hz",
    )?;
    let y_lo = y_lo.max(y_hi * 10f64.powf(-MAX_DECADES_BELOW_PEAK));
    let chart = LineChart {
        title,
        x_label: "frequency (Hz)",
        y_label,
        x_axis: Axis::exact(Scale::Log10, f_lo, f_hi),
        y_axis: Axis::fit(Scale::Log10, y_lo, y_hi, 0.0),
        curves: series
            .iter()
            .map(|s| Curve {
                series: *s,
                spread: None,
            })
            .collect(),
        markers: false,
        shade: None,
    };
    write_chart(target, &chart)
}
