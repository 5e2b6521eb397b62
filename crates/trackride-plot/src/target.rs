//! Where a chart goes: a file (PNG or SVG, by its extension) or an SVG document in memory, for
//! a page that embeds its charts inline.

use std::path::{Path, PathBuf};

use crate::{ChartFormat, PlotError};

/// The destination of a chart.
pub enum ChartTarget<'a> {
    /// A file; the extension chooses PNG or SVG. Written atomically.
    File(&'a Path),
    /// An SVG document written into `out` (replacing its contents) with a `viewBox` and no
    /// fixed size, so it scales to the width of its container; `name` names the chart in errors.
    Svg { name: &'a str, out: &'a mut String },
}

impl ChartTarget<'_> {
    /// The path errors name: the file, or the SVG chart's name.
    pub(crate) fn error_path(&self) -> PathBuf {
        match self {
            ChartTarget::File(p) => p.to_path_buf(),
            ChartTarget::Svg { name, .. } => PathBuf::from(*name),
        }
    }

    /// The output format, checked before anything is drawn.
    pub(crate) fn format(&self) -> Result<ChartFormat, PlotError> {
        match self {
            ChartTarget::File(p) => ChartFormat::from_path(p),
            ChartTarget::Svg { .. } => Ok(ChartFormat::Svg),
        }
    }
}

impl<'a> From<&'a Path> for ChartTarget<'a> {
    fn from(p: &'a Path) -> Self {
        ChartTarget::File(p)
    }
}

impl<'a> From<&'a PathBuf> for ChartTarget<'a> {
    fn from(p: &'a PathBuf) -> Self {
        ChartTarget::File(p.as_path())
    }
}

/// Makes plotters' SVG scalable: its root element carries a `viewBox` and also `width` and
/// `height` in pixels; this drops the fixed size, so the chart takes the width of its
/// container (the page's style) and keeps its aspect ratio.
pub(crate) fn scalable(svg: &str, (width, height): (u32, u32)) -> String {
    let fixed = format!("width=\"{width}\" height=\"{height}\" ");
    let scalable = String::new();
    match svg.find("<svg") {
        Some(start) => {
            let head_end = svg[start..].find('>').map_or(svg.len(), |e| start + e);
            let head = &svg[start..head_end];
            if head.contains(&fixed) {
                let mut out = String::with_capacity(svg.len() + 32);
                out.push_str(&svg[..start]);
                out.push_str(&head.replacen(&fixed, &scalable, 1));
                out.push_str(&svg[head_end..]);
                out
            } else {
                svg.to_string()
            }
        }
        None => svg.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_root_loses_its_fixed_size_and_keeps_its_view_box() {
        let s = "<svg width=\"1000\" height=\"650\" viewBox=\"0 0 1000 650\" xmlns=\"x\">\n<rect width=\"1000\" height=\"650\"/></svg>";
        let out = scalable(s, (1000, 650));
        assert!(
            out.starts_with("<svg viewBox=\"0 0 1000 650\" xmlns"),
            "{out}"
        );
        // only the root changes
        assert!(
            out.contains("<rect width=\"1000\" height=\"650\"/>"),
            "{out}"
        );
        assert_eq!(scalable("no svg here", (1, 1)), "no svg here");
    }
}
