//! Writing a chart: a file atomically (render into a temporary file in the target's directory,
//! then rename it over the target, so a failure never leaves a half-written chart), or an SVG
//! document into memory.

use std::io::Write;
use std::path::{Path, PathBuf};

use plotters::coord::Shift;
use plotters::drawing::{DrawingArea, IntoDrawingArea};
use plotters::prelude::{BitMapBackend, DrawingBackend, SVGBackend};
use plotters::style::WHITE;
use tempfile::NamedTempFile;

use crate::frame::DrawResult;
use crate::stroke::Joins;
use crate::target::{ChartTarget, scalable};
use crate::{ChartFormat, PlotError, font};

/// A validated chart, ready to draw on any plotters backend.
pub(crate) trait Chart {
    /// Canvas size in pixels.
    fn canvas_px(&self) -> (u32, u32);
    fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        joins: Joins,
    ) -> DrawResult<DB>;
}

/// Renders `chart` to `target`.
pub(crate) fn write_chart(target: ChartTarget, chart: &impl Chart) -> Result<(), PlotError> {
    let path = target.error_path();
    let format = target.format()?;
    font::ensure_registered().map_err(|reason| render_error(&path, reason))?;
    match target {
        ChartTarget::Svg { out, .. } => {
            let svg = render_svg(&path, chart)?;
            *out = scalable(&svg, chart.canvas_px());
            Ok(())
        }
        ChartTarget::File(path) => write_file(path, format, chart),
    }
}

fn render_svg(path: &Path, chart: &impl Chart) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, chart.canvas_px()).into_drawing_area();
        draw_on(&root, chart, Joins::Native).map_err(|reason| render_error(path, reason))?;
    }
    Ok(svg)
}

fn write_file(path: &Path, format: ChartFormat, chart: &impl Chart) -> Result<(), PlotError> {
    let temp = temporary_beside(path, format)?;
    match format {
        ChartFormat::Png => {
            let root = BitMapBackend::new(temp.path(), chart.canvas_px()).into_drawing_area();
            draw_on(&root, chart, Joins::SegmentBySegment)
                .map_err(|reason| render_error(path, reason))?;
        }
        ChartFormat::Svg => {
            let svg = render_svg(path, chart)?;
            let mut file = temp.as_file();
            file.write_all(svg.as_bytes())
                .and_then(|()| file.flush())
                .map_err(|source| io_error(path, source))?;
        }
    }
    temp.persist(path)
        .map_err(|e| io_error(path, e.error))
        .map(|_| ())
}

fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &impl Chart,
    joins: Joins,
) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    chart.draw(root, joins).map_err(|e| e.to_string())?;
    root.present().map_err(|e| e.to_string())
}

/// A new empty file next to `path`, with the format's extension (the PNG encoder picks the
/// format from it) and ordinary permissions; deleted again if it is never persisted.
fn temporary_beside(path: &Path, format: ChartFormat) -> Result<NamedTempFile, PlotError> {
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let mut builder = tempfile::Builder::new();
    builder
        .prefix(".trackride-plot-")
        .suffix(format.extension());
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        builder.permissions(std::fs::Permissions::from_mode(0o666));
    }
    builder
        .tempfile_in(dir)
        .map_err(|source| io_error(path, source))
}

fn render_error(path: &Path, reason: impl Into<String>) -> PlotError {
    PlotError::Render {
        path: path.to_path_buf(),
        reason: reason.into(),
    }
}

fn io_error(path: &Path, source: std::io::Error) -> PlotError {
    PlotError::Io {
        path: path.to_path_buf(),
        source,
    }
}
