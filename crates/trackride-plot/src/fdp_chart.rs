//! The paper's Figs. 7-8: the nine fatigue-decreased-proficiency curves of ISO 2631 (1978/85)
//! (MODEL.md §7, from `trackride_comfort::fdp`) on log-log axes over 1-80 Hz, each labelled with
//! its exposure time, and one-third-octave RMS spectra over them with the verdict in the legend.

use std::path::Path;

use plotters::coord::Shift;
use plotters::drawing::DrawingArea;
use plotters::element::{Circle, PathElement, Text};
use plotters::prelude::DrawingBackend;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{Color, RGBColor};
use trackride_comfort::fdp::{DURATIONS_H, F_MAX_HZ, F_MIN_HZ, fdp_limit_m_s2};

use crate::axis::{Axis, Scale, general};
use crate::frame::{DrawResult, Frame, Plot};
use crate::label_layout::spread_apart;
use crate::legend::LegendEntry;
use crate::output::{Chart, write_chart};
use crate::series::{bounds, check_pair};
use crate::stroke::{Joins, draw_runs};
use crate::style::{
    CURVE_LABEL_FONT_PX, FDP_CANVAS_PX, LINE_PX, MARKER_PX, REFERENCE_COLOUR, series_colour, text,
};
use crate::trace::{line_runs, visible_points};
use crate::{ChartTarget, PlotError};

/// One one-third-octave spectrum and its FDP verdict (as `trackride_comfort::fdp::exposure`
/// gives it: 24 h means "24 h or more", 1 min "1 min or less").
#[derive(Debug, Clone, Copy)]
pub struct FdpSpectrum<'a> {
    /// Who and which case, e.g. "driver, case A"; starts the legend's verdict.
    pub label: &'a str,
    /// Band centres, Hz.
    pub fc_hz: &'a [f64],
    /// Band RMS vertical acceleration, m/s²; non-positive bands are not drawn.
    pub rms_m_s2: &'a [f64],
    /// Permissible exposure time, hours.
    pub exposure_hours: f64,
    /// Centre of the band closest to its curve, Hz.
    pub limiting_band_hz: f64,
}

/// Points of each FDP curve; the corners at 4 and 8 Hz are added exactly.
const CURVE_POINTS: usize = 160;
/// The lowest y shown is at most this many decades below the 24 h curve: bands far below
/// every boundary do not affect the verdict, and plain tick labels (0.001 …) stay readable.
const MAX_DECADES_BELOW_CURVES: f64 = 2.0;
/// Radius of the ring marking the limiting band.
const RING_PX: i32 = 9;

/// FDP chart: the nine ISO 2631 (1978/85) curves (24 h … 1 min) on log-log axes 1-80 Hz, each
/// labelled with its duration, and each spectrum (markers and line) over them; the legend
/// states each verdict, e.g. "driver, case A: FDP exposure 23.1 h (limiting band 5.0 Hz)", and
/// a ring marks the limiting band.
pub fn fdp_chart<'a>(
    target: impl Into<ChartTarget<'a>>,
    title: &str,
    spectra: &[FdpSpectrum],
) -> Result<(), PlotError> {
    let target = target.into();
    let path = &target.error_path();
    target.format()?;
    if spectra.is_empty() {
        return Err(PlotError::NoSeries {
            path: path.to_path_buf(),
        });
    }
    for (i, s) in spectra.iter().enumerate() {
        validate(path, i, s)?;
    }
    let curves: Vec<(String, Vec<f64>, Vec<f64>)> = DURATIONS_H
        .iter()
        .map(|&t| {
            let f = curve_frequencies();
            let a = f.iter().map(|&f| fdp_limit_m_s2(t, f)).collect();
            (duration_label(t), f, a)
        })
        .collect();
    let finite = |v: &f64| v.is_finite() && *v > 0.0;
    let (curve_lo, curve_hi) = bounds(
        curves
            .iter()
            .flat_map(|c| c.2.iter().copied().filter(finite)),
    )
    .unwrap_or((0.1, 30.0));
    let (spec_lo, spec_hi) = bounds(spectra.iter().flat_map(|s| in_chart(s).map(|p| p.1)))
        .unwrap_or((curve_lo, curve_hi));
    let y_lo = spec_lo
        .min(curve_lo)
        .max(curve_lo * 10f64.powf(-MAX_DECADES_BELOW_CURVES));
    let chart = FdpChart {
        title,
        spectra,
        curves,
        x_axis: Axis::exact(Scale::Log10, F_MIN_HZ, F_MAX_HZ),
        y_axis: Axis::fit(Scale::Log10, y_lo, spec_hi.max(curve_hi), 0.03),
    };
    write_chart(target, &chart)
}

fn validate(path: &Path, index: usize, s: &FdpSpectrum) -> Result<(), PlotError> {
    check_pair(
        path,
        s.label,
        ("fc_hz", s.fc_hz.len()),
        ("rms_m_s2", s.rms_m_s2.len()),
    )?;
    if in_chart(s).next().is_none() {
        return Err(PlotError::NoPlottableData {
            path: path.to_path_buf(),
            label: s.label.to_string(),
            reason: "no band with centre in 1-80 Hz has a positive finite RMS",
        });
    }
    let positive = |field: &str, v: f64, unit: &str| {
        if v.is_finite() && v > 0.0 {
            Ok(())
        } else {
            Err(PlotError::InvalidParameter {
                path: path.to_path_buf(),
                field: format!("spectra[{index}].{field}"),
                reason: format!("must be a positive number of {unit}; got {v}"),
            })
        }
    };
    positive("exposure_hours", s.exposure_hours, "hours")?;
    positive("limiting_band_hz", s.limiting_band_hz, "Hz")
}

/// Bands of `s` the chart can show.
fn in_chart<'s>(s: &'s FdpSpectrum) -> impl Iterator<Item = (f64, f64)> + 's {
    s.fc_hz
        .iter()
        .zip(s.rms_m_s2)
        .map(|(f, a)| (*f, *a))
        .filter(|(f, a)| {
            f.is_finite()
                && *f >= F_MIN_HZ * (1.0 - 1e-9)
                && *f <= F_MAX_HZ
                && a.is_finite()
                && *a > 0.0
        })
}

/// Log-spaced frequencies over 1-80 Hz with the curves' corners at 4 and 8 Hz.
fn curve_frequencies() -> Vec<f64> {
    let ratio = F_MAX_HZ / F_MIN_HZ;
    let mut f: Vec<f64> = (0..CURVE_POINTS)
        .map(|i| F_MIN_HZ * ratio.powf(i as f64 / (CURVE_POINTS - 1) as f64))
        .chain([4.0, 8.0])
        .collect();
    f.sort_by(f64::total_cmp);
    f.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
    f
}

/// "24 h", "2.5 h", "25 min", "1 min".
pub(crate) fn duration_label(hours: f64) -> String {
    if hours >= 1.0 {
        format!("{} h", general(hours))
    } else {
        format!("{} min", (hours * 60.0).round())
    }
}

/// The verdict's time: "23.1 h", "40 min", or the chart's ends "≥ 24 h" and "≤ 1 min".
pub(crate) fn exposure_text(hours: f64) -> String {
    let longest = DURATIONS_H[0];
    let shortest = DURATIONS_H[DURATIONS_H.len() - 1];
    if hours >= longest * (1.0 - 1e-9) {
        format!("\u{2265} {}", duration_label(longest))
    } else if hours <= shortest * (1.0 + 1e-9) {
        format!("\u{2264} {}", duration_label(shortest))
    } else if hours * 60.0 >= 59.5 {
        format!("{hours:.1} h")
    } else {
        format!("{:.0} min", hours * 60.0)
    }
}

/// The legend text of one spectrum.
pub(crate) fn verdict(s: &FdpSpectrum) -> String {
    let body = format!(
        "FDP exposure {} (limiting band {:.1} Hz)",
        exposure_text(s.exposure_hours),
        s.limiting_band_hz
    );
    if s.label.is_empty() {
        body
    } else {
        format!("{}: {body}", s.label)
    }
}

struct FdpChart<'a> {
    title: &'a str,
    spectra: &'a [FdpSpectrum<'a>],
    /// Label, frequencies and limits of each FDP curve.
    curves: Vec<(String, Vec<f64>, Vec<f64>)>,
    x_axis: Axis,
    y_axis: Axis,
}

impl Chart for FdpChart<'_> {
    fn canvas_px(&self) -> (u32, u32) {
        FDP_CANVAS_PX
    }

    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        joins: Joins,
    ) -> DrawResult<DB> {
        let label_width = self
            .curves
            .iter()
            .map(|c| {
                root.estimate_text_size(&c.0, &text(CURVE_LABEL_FONT_PX))
                    .map_or(60, |(w, _)| w)
            })
            .max()
            .unwrap_or(60);
        let mut legend: Vec<LegendEntry> = self
            .spectra
            .iter()
            .enumerate()
            .map(|(i, s)| LegendEntry {
                text: verdict(s),
                colour: series_colour(i),
                line_px: LINE_PX,
                marker: true,
            })
            .collect();
        legend.push(LegendEntry {
            text: "ISO 2631 (1978/85) fatigue-decreased proficiency boundaries, \
                   labelled with the exposure time"
                .to_string(),
            colour: REFERENCE_COLOUR,
            line_px: 1,
            marker: false,
        });
        let frame = Frame {
            title: self.title,
            x_label: "frequency (Hz)",
            y_label: "one-third-octave RMS acceleration (m/s²)",
            x_axis: self.x_axis.clone(),
            y_axis: self.y_axis.clone(),
            legend,
            right_margin_px: label_width + 14,
        };
        frame.draw(root, |plot| {
            self.draw_curves(root, plot)?;
            for (i, s) in self.spectra.iter().enumerate() {
                self.draw_spectrum(plot, s, series_colour(i), joins)?;
            }
            Ok(())
        })
    }
}

impl FdpChart<'_> {
    /// The nine curves, and their labels right of the plot at the height of each curve's end.
    fn draw_curves<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        plot: &mut Plot<'_, DB>,
    ) -> DrawResult<DB> {
        let (width_px, _) = plot.plotting_area().dim_in_pixel();
        let (x_px, y_px) = plot.plotting_area().get_pixel_range();
        for (_, f, a) in &self.curves {
            let runs = line_runs(f, a, &self.x_axis, &self.y_axis, width_px as usize);
            plot.draw_series(
                runs.into_iter()
                    .map(|run| PathElement::new(run, REFERENCE_COLOUR.stroke_width(1))),
            )?;
        }
        let ends: Vec<i32> = self
            .curves
            .iter()
            .map(|(_, f, a)| {
                let end = a.last().copied().unwrap_or(self.y_axis.hi());
                let end = end.clamp(self.y_axis.lo(), self.y_axis.hi());
                plot.backend_coord(&(*f.last().unwrap_or(&F_MAX_HZ), end)).1
            })
            .collect();
        let gap = (CURVE_LABEL_FONT_PX * 1.15).ceil() as i32;
        let placed = spread_apart(&ends, gap, y_px.start + gap / 2, y_px.end - gap / 2);
        let style = text(CURVE_LABEL_FONT_PX)
            .color(&RGBColor(70, 70, 70))
            .pos(Pos::new(HPos::Left, VPos::Center));
        let right = x_px.end;
        for ((label, _, _), (&end, &at)) in self.curves.iter().zip(ends.iter().zip(&placed)) {
            root.draw(&PathElement::new(
                vec![(right, end), (right + 5, end), (right + 9, at)],
                REFERENCE_COLOUR.stroke_width(1),
            ))?;
            root.draw(&Text::new(label.clone(), (right + 12, at), style.clone()))?;
        }
        Ok(())
    }

    fn draw_spectrum<DB: DrawingBackend>(
        &self,
        plot: &mut Plot<'_, DB>,
        s: &FdpSpectrum,
        colour: RGBColor,
        joins: Joins,
    ) -> DrawResult<DB> {
        let (width_px, _) = plot.plotting_area().dim_in_pixel();
        let runs = line_runs(
            s.fc_hz,
            s.rms_m_s2,
            &self.x_axis,
            &self.y_axis,
            width_px as usize,
        );
        draw_runs(plot, runs, colour.stroke_width(LINE_PX), joins)?;
        let points: Vec<(f64, f64)> =
            visible_points(s.fc_hz, s.rms_m_s2, &self.x_axis, &self.y_axis).collect();
        plot.draw_series(
            points
                .iter()
                .map(|&p| Circle::new(p, MARKER_PX, colour.filled())),
        )?;
        let limiting = points
            .iter()
            .filter(|p| (p.0 / s.limiting_band_hz - 1.0).abs() < 0.02)
            .min_by(|a, b| {
                (a.0 - s.limiting_band_hz)
                    .abs()
                    .total_cmp(&(b.0 - s.limiting_band_hz).abs())
            });
        if let Some(&p) = limiting {
            plot.draw_series(std::iter::once(Circle::new(
                p,
                RING_PX,
                colour.stroke_width(2),
            )))?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn durations_read_as_on_the_iso_chart() {
        let labels: Vec<_> = DURATIONS_H.iter().map(|h| duration_label(*h)).collect();
        assert_eq!(
            labels,
            [
                "24 h", "16 h", "8 h", "4 h", "2.5 h", "1 h", "25 min", "16 min", "1 min"
            ]
        );
    }

    #[test]
    fn verdict_states_time_and_band_and_the_chart_ends() {
        let s = FdpSpectrum {
            label: "driver, case A",
            fc_hz: &[5.0],
            rms_m_s2: &[0.2],
            exposure_hours: 23.1,
            limiting_band_hz: 10f64.powf(0.7),
        };
        assert_eq!(
            verdict(&s),
            "driver, case A: FDP exposure 23.1 h (limiting band 5.0 Hz)"
        );
        assert_eq!(exposure_text(24.0), "≥ 24 h");
        assert_eq!(exposure_text(1.0 / 60.0), "≤ 1 min");
        assert_eq!(exposure_text(0.5), "30 min");
        assert_eq!(exposure_text(4.04), "4.0 h");
    }

    #[test]
    fn curve_grid_spans_the_chart_and_holds_the_corners() {
        let f = curve_frequencies();
        assert_eq!(f.first(), Some(&F_MIN_HZ));
        assert!((f.last().unwrap() - F_MAX_HZ).abs() < 1e-9);
        assert!(f.contains(&4.0) && f.contains(&8.0));
        assert!(f.windows(2).all(|w| w[0] < w[1]));
    }
}
