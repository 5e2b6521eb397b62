//! The study's charts: per road, the driver's a_w and the absorbed power against speed, one
//! line per law (mean ± s.d. over the seeds).

use super::ControlStudyResults;
use super::evaluation::{ABSORBED_POWER, AW, METRICS};
use crate::error::StudyError;
use std::path::Path;
use trackride_plot::{Series, SpreadSeries, xy_chart_with_spread};

/// One chart: its file stem, the metric and the road.
#[derive(Clone, Debug, PartialEq)]
pub struct ChartSpec {
    pub file_stem: String,
    pub metric: usize,
    pub road: usize,
}

/// The charts of a study with `roads`: a_w then absorbed power, each road in turn.
pub fn chart_specs(roads: &[String]) -> Vec<ChartSpec> {
    [(AW, "aw"), (ABSORBED_POWER, "absorbed-power")]
        .iter()
        .flat_map(|&(metric, stem)| {
            roads.iter().enumerate().map(move |(road, r)| ChartSpec {
                file_stem: format!("chart-{stem}-vs-speed-class-{r}"),
                metric,
                road,
            })
        })
        .collect()
}

/// One line of a chart: a law's means and spreads, points in increasing speed.
struct Line {
    label: String,
    x: Vec<f64>,
    mean: Vec<f64>,
    std: Vec<f64>,
}

impl ControlStudyResults {
    fn lines(&self, spec: &ChartSpec) -> Vec<Line> {
        let n = self.speeds_kmh.len();
        let mut order: Vec<usize> = (0..n).collect();
        order.sort_by(|a, b| self.speeds_kmh[*a].total_cmp(&self.speeds_kmh[*b]));
        self.laws
            .iter()
            .map(|law| {
                let mut line = Line {
                    label: law.label.clone(),
                    x: Vec::new(),
                    mean: Vec::new(),
                    std: Vec::new(),
                };
                for &k in &order {
                    let (m, s) = law.cases[spec.road * n + k].stats(spec.metric);
                    line.x.push(self.speeds_kmh[k]);
                    line.mean.push(m);
                    line.std.push(if s.is_finite() { s } else { 0.0 });
                }
                line
            })
            .collect()
    }

    /// Draw `spec` to `path` (SVG or PNG by its extension; the study writes SVG).
    pub fn draw_chart(&self, spec: &ChartSpec, path: &Path) -> Result<(), StudyError> {
        let lines = self.lines(spec);
        let series: Vec<SpreadSeries> = lines
            .iter()
            .map(|l| SpreadSeries {
                series: Series {
                    label: &l.label,
                    x: &l.x,
                    y: &l.mean,
                },
                spread: &l.std,
            })
            .collect();
        let m = &METRICS[spec.metric];
        let title = format!(
            "{}: {} against speed, ISO 8608 class {} road (mean ± s.d. over {} seeds)",
            self.name,
            m.what,
            self.roads[spec.road],
            self.seeds.len()
        );
        xy_chart_with_spread(
            path,
            &title,
            "speed (km/h)",
            &format!("{} ({})", m.what, m.unit),
            &series,
            false,
            false,
        )?;
        Ok(())
    }
}
