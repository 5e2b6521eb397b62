//! Per-case aggregates over the seeds (`cases.csv`: mean and sample standard deviation of
//! every metric) and charts of each charted metric against the varied parameters: a numeric
//! axis for numbers, a categorical one for classes, lists and named sets; a zipped study
//! against its first parameter only (the others move with it).

use crate::error::StudyError;
use crate::layout::StudyLayout;
use crate::metrics::{METRICS, mean_std, metric_axis_title, metric_index, metric_info};
use crate::store::{Row, write_atomic};
use crate::study_spec::Combine;
use std::path::{Path, PathBuf};
use trackride_plot::{
    CategorySeries, ChartTarget, PlotError, Series, SpreadSeries, category_chart,
    xy_chart_with_spread,
};

/// Mean and spread of every metric for each case, in case order.
pub fn case_statistics(layout: &StudyLayout, rows: &[Row]) -> Vec<Vec<(f64, f64)>> {
    (0..layout.cases.len())
        .map(|c| {
            let ok: Vec<Vec<f64>> = rows
                .iter()
                .filter(|r| r.case == c && r.status == "ok")
                .map(Row::metric_values)
                .collect();
            (0..METRICS.len())
                .map(|m| mean_std(&ok.iter().map(|v| v[m]).collect::<Vec<_>>()))
                .collect()
        })
        .collect()
}

fn io(path: &Path, e: impl std::fmt::Display) -> StudyError {
    StudyError::Write {
        path: path.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    }
}

/// `cases.csv`: one line per case, its parameters, runs ok/total, then `<metric>_mean`,
/// `<metric>_std` pairs.
pub fn write_case_table(layout: &StudyLayout, rows: &[Row], dir: &Path) -> Result<(), StudyError> {
    let path = dir.join("cases.csv");
    let stats = case_statistics(layout, rows);
    let mut w = csv::Writer::from_writer(Vec::new());
    let mut header: Vec<String> = vec!["case".into()];
    header.extend(layout.parameters.iter().map(|p| p.name.clone()));
    header.extend(["runs_ok".to_string(), "runs".to_string()]);
    for m in METRICS {
        header.push(format!("{m}_mean"));
        header.push(format!("{m}_std"));
    }
    w.write_record(&header).map_err(|e| io(&path, e))?;
    for (c, st) in stats.iter().enumerate() {
        let mut rec = vec![c.to_string()];
        rec.extend((0..layout.parameters.len()).map(|p| layout.label(c, p).to_string()));
        let of_case = rows.iter().filter(|r| r.case == c);
        rec.push(
            of_case
                .clone()
                .filter(|r| r.status == "ok")
                .count()
                .to_string(),
        );
        rec.push(of_case.count().to_string());
        for (m, s) in st {
            rec.push(if m.is_finite() {
                format!("{m}")
            } else {
                String::new()
            });
            rec.push(if s.is_finite() {
                format!("{s}")
            } else {
                String::new()
            });
        }
        w.write_record(&rec).map_err(|e| io(&path, e))?;
    }
    let bytes = w.into_inner().map_err(|e| io(&path, e))?;
    write_atomic(&path, &bytes)
}

fn file_part(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect()
}

/// How a study chart's x axis places the cases.
#[derive(Clone, Debug, PartialEq)]
pub enum StudyAxis {
    /// The parameter's values; `log` for a log-spaced range.
    Numeric { log: bool },
    /// One slot per level, named by the level's label (x holds the slot index).
    Categories(Vec<String>),
}

/// One line of a study chart: a group of cases that differ only in the charted parameter.
#[derive(Clone, Debug, PartialEq)]
pub struct StudySeries {
    pub label: String,
    pub x: Vec<f64>,
    /// Mean over the seeds and the sample standard deviation (0 when unknown).
    pub mean: Vec<f64>,
    pub std: Vec<f64>,
}

/// A chart of one metric against one parameter, ready to draw to a file or into a page.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyChart {
    /// `chart-<metric>-vs-<parameter>` (the file name without its extension).
    pub file_stem: String,
    pub metric: String,
    pub parameter: String,
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub axis: StudyAxis,
    pub series: Vec<StudySeries>,
}

impl StudyChart {
    /// Draw the chart: mean ± s.d. markers and lines on a numeric axis, markers and bars in
    /// category slots on a categorical one.
    pub fn draw<'a>(&self, target: impl Into<ChartTarget<'a>>) -> Result<(), PlotError> {
        match &self.axis {
            StudyAxis::Numeric { log } => {
                let series: Vec<SpreadSeries> = self
                    .series
                    .iter()
                    .map(|s| SpreadSeries {
                        series: Series {
                            label: &s.label,
                            x: &s.x,
                            y: &s.mean,
                        },
                        spread: &s.std,
                    })
                    .collect();
                xy_chart_with_spread(
                    target,
                    &self.title,
                    &self.x_label,
                    &self.y_label,
                    &series,
                    *log,
                    false,
                )
            }
            StudyAxis::Categories(names) => {
                let per_slot = |s: &StudySeries, f: &dyn Fn(f64, f64) -> f64| {
                    let mut v = vec![f64::NAN; names.len()];
                    for ((x, m), sd) in s.x.iter().zip(&s.mean).zip(&s.std) {
                        if let Some(slot) = v.get_mut(*x as usize) {
                            *slot = f(*m, *sd);
                        }
                    }
                    v
                };
                let columns: Vec<(Vec<f64>, Vec<f64>, Vec<f64>)> = self
                    .series
                    .iter()
                    .map(|s| {
                        (
                            per_slot(s, &|m, _| m),
                            per_slot(s, &|m, sd| m - sd),
                            per_slot(s, &|m, sd| m + sd),
                        )
                    })
                    .collect();
                let series: Vec<CategorySeries> = self
                    .series
                    .iter()
                    .zip(&columns)
                    .map(|(s, (y, lo, hi))| CategorySeries {
                        label: &s.label,
                        y,
                        range: Some((lo, hi)),
                    })
                    .collect();
                let names: Vec<&str> = names.iter().map(String::as_str).collect();
                category_chart(
                    target,
                    &self.title,
                    (&self.x_label, &self.y_label),
                    &names,
                    &series,
                    false,
                )
            }
        }
    }
}

/// Every chart of a study: each charted metric against each parameter with more than one
/// level (a zipped study: against its first parameter only), one line per combination of the
/// other parameters. Metrics no case has a value for are left out.
pub fn study_charts(layout: &StudyLayout, rows: &[Row]) -> Vec<StudyChart> {
    let stats = case_statistics(layout, rows);
    let charted: Vec<usize> = layout
        .charts
        .iter()
        .filter_map(|m| metric_index(m).ok())
        .collect();
    let against: Vec<usize> = match layout.combine {
        Combine::Zip => vec![0],
        Combine::Cartesian => (0..layout.parameters.len()).collect(),
    };
    let mut out = Vec::new();
    for pi in against {
        let Some(p) = layout.parameters.get(pi) else {
            continue;
        };
        if p.labels.len() < 2 {
            continue;
        }
        let zipped_with: Vec<&str> = match layout.combine {
            Combine::Zip => layout.parameters[1..]
                .iter()
                .map(|q| q.name.as_str())
                .collect(),
            Combine::Cartesian => Vec::new(),
        };
        // Group cases by the levels of the other parameters (one group when zipped).
        let mut groups: Vec<(Vec<usize>, Vec<usize>)> = Vec::new();
        for (ci, levels) in layout.cases.iter().enumerate() {
            let others: Vec<usize> = match layout.combine {
                Combine::Zip => Vec::new(),
                Combine::Cartesian => levels
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != pi)
                    .map(|(_, &k)| k)
                    .collect(),
            };
            match groups.iter_mut().find(|(o, _)| *o == others) {
                Some((_, members)) => members.push(ci),
                None => groups.push((others, vec![ci])),
            }
        }
        let labels: Vec<String> = groups
            .iter()
            .map(|(others, _)| {
                let named: Vec<String> = layout
                    .parameters
                    .iter()
                    .enumerate()
                    .filter(|(i, _)| *i != pi)
                    .zip(others)
                    .map(|((_, q), &k)| format!("{}={}", q.name, q.labels[k]))
                    .collect();
                if named.is_empty() {
                    layout.name.clone()
                } else {
                    named.join(", ")
                }
            })
            .collect();
        let axis = if p.numeric {
            StudyAxis::Numeric { log: p.log_scale }
        } else {
            StudyAxis::Categories(
                (0..p.labels.len())
                    .map(|k| {
                        // a zipped study names every parameter's level in the slot
                        let mut parts = vec![p.labels[k].clone()];
                        if layout.combine == Combine::Zip {
                            parts.extend(
                                layout.parameters[1..]
                                    .iter()
                                    .map(|q| q.labels.get(k).cloned().unwrap_or_default()),
                            );
                        }
                        parts.join(" · ")
                    })
                    .collect(),
            )
        };
        let x_label = if zipped_with.is_empty() {
            p.name.clone()
        } else if p.numeric {
            format!("{} (with {} zipped)", p.name, zipped_with.join(", "))
        } else {
            format!("{} · {}", p.name, zipped_with.join(" · "))
        };
        for &m in &charted {
            let series: Vec<StudySeries> = groups
                .iter()
                .zip(&labels)
                .map(|((_, members), label)| {
                    let mut s = StudySeries {
                        label: label.clone(),
                        x: Vec::new(),
                        mean: Vec::new(),
                        std: Vec::new(),
                    };
                    for &ci in members {
                        let (mean, std) = stats[ci][m];
                        let level = layout.cases[ci][pi];
                        s.x.push(if p.numeric { p.x[level] } else { level as f64 });
                        s.mean.push(mean);
                        s.std.push(if std.is_finite() { std } else { 0.0 });
                    }
                    s
                })
                .collect();
            if series.iter().all(|s| s.mean.iter().all(|v| !v.is_finite())) {
                continue;
            }
            let (what, _) = metric_info(METRICS[m]);
            out.push(StudyChart {
                file_stem: format!("chart-{}-vs-{}", METRICS[m], file_part(&p.name)),
                metric: METRICS[m].to_string(),
                parameter: p.name.clone(),
                title: format!(
                    "{}: {what} against {} (mean ± s.d. over {} seeds)",
                    layout.name,
                    p.name,
                    layout.seeds.len()
                ),
                x_label: x_label.clone(),
                y_label: metric_axis_title(METRICS[m]),
                axis: axis.clone(),
                series,
            });
        }
    }
    out
}

/// `chart-<metric>-vs-<parameter>.png` for every chart of [`study_charts`].
pub fn write_charts(
    layout: &StudyLayout,
    rows: &[Row],
    dir: &Path,
) -> Result<Vec<PathBuf>, StudyError> {
    let mut written = Vec::new();
    for chart in study_charts(layout, rows) {
        let path = dir.join(format!("{}.png", chart.file_stem));
        chart.draw(&path)?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::layout::LayoutParameter;
    use std::collections::BTreeMap;

    fn layout(combine: Combine) -> StudyLayout {
        let class = LayoutParameter {
            name: "terrain.class".into(),
            path: "terrain.class".into(),
            labels: vec!["C".into(), "D".into(), "E".into()],
            x: vec![0.0, 1.0, 2.0],
            numeric: false,
            log_scale: false,
        };
        let speed = LayoutParameter {
            name: "speed_kmh".into(),
            path: "speed_kmh".into(),
            labels: vec!["40".into(), "30".into(), "20".into()],
            x: vec![40.0, 30.0, 20.0],
            numeric: true,
            log_scale: false,
        };
        let cases = match combine {
            Combine::Zip => (0..3).map(|k| vec![k, k]).collect(),
            Combine::Cartesian => (0..3)
                .flat_map(|a| (0..3).map(move |b| vec![a, b]))
                .collect(),
        };
        StudyLayout {
            name: "road".into(),
            file: "s.toml".into(),
            scenario: "c.toml".into(),
            combine,
            seeds: vec![1, 2],
            parameters: vec![class, speed],
            cases,
            charts: vec!["driver_acc_rms_g".into()],
        }
    }

    fn rows(l: &StudyLayout) -> Vec<Row> {
        let mut out = Vec::new();
        for c in 0..l.cases.len() {
            for (k, seed) in l.seeds.iter().enumerate() {
                let mut metrics: BTreeMap<String, Option<f64>> =
                    METRICS.iter().map(|m| (m.to_string(), None)).collect();
                metrics.insert(
                    "driver_acc_rms_g".into(),
                    Some(0.1 * (c + 1) as f64 + 0.01 * k as f64),
                );
                out.push(Row {
                    case: c,
                    seed: *seed,
                    key: l.case_text(c),
                    fingerprint: String::new(),
                    parameters: BTreeMap::new(),
                    status: "ok".into(),
                    error: None,
                    metrics,
                    summary: None,
                    comfort: None,
                });
            }
        }
        out
    }

    #[test]
    fn a_categorical_parameter_gets_a_categorical_axis_and_units_on_y() {
        let l = layout(Combine::Cartesian);
        let charts = study_charts(&l, &rows(&l));
        assert_eq!(charts.len(), 2, "one chart per parameter");
        let class = &charts[0];
        assert_eq!(
            class.axis,
            StudyAxis::Categories(vec!["C".into(), "D".into(), "E".into()])
        );
        assert_eq!(class.y_label, "driver vertical acceleration, RMS (g)");
        assert_eq!(class.series.len(), 3, "one line per speed");
        assert_eq!(class.series[0].x, vec![0.0, 1.0, 2.0]);
        // case (class C, speed 40) is case 0: mean of 0.1 and 0.11
        assert!((class.series[0].mean[0] - 0.105).abs() < 1e-12);
        let speed = &charts[1];
        assert_eq!(speed.axis, StudyAxis::Numeric { log: false });
        assert_eq!(speed.series[0].x, vec![40.0, 30.0, 20.0]);
    }

    #[test]
    fn a_zipped_study_is_charted_against_its_first_parameter_only() {
        let l = layout(Combine::Zip);
        let charts = study_charts(&l, &rows(&l));
        assert_eq!(charts.len(), 1);
        let c = &charts[0];
        assert_eq!(c.series.len(), 1);
        assert_eq!(
            c.axis,
            StudyAxis::Categories(vec!["C · 40".into(), "D · 30".into(), "E · 20".into()])
        );
        assert_eq!(c.x_label, "terrain.class · speed_kmh");
        let dir = tempfile::tempdir().unwrap();
        let files = write_charts(&l, &rows(&l), dir.path()).unwrap();
        assert_eq!(files.len(), 1);
        assert!(files[0].ends_with("chart-driver_acc_rms_g-vs-terrain-class.png"));
    }
}
