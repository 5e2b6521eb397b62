//! The report of a parametric study (`sweep --report`, `trackride report DIR` on a study's
//! directory): what was varied, the study table (mean ± s.d. over the seeds per case) and every
//! metric-against-parameter chart, from `study.json` and `results.jsonl`.

use crate::error::ReportError;
use crate::html::{Cell, Page};
use crate::numbers::sig;
use crate::ride_checks::{RideFacts, ride_warnings};
use trackride_plot::ChartTarget;
use trackride_study::StudyLayout;
use trackride_study::charts::{case_statistics, study_charts};
use trackride_study::metrics::{METRICS, metric_axis_title, metric_index};
use trackride_study::store::Row;
use trackride_study::study_spec::Combine;

/// What a study report is made from.
pub struct SweepReportInputs<'a> {
    pub layout: &'a StudyLayout,
    pub rows: &'a [Row],
    /// The version of trackride making the report.
    pub version: &'a str,
}

/// The runs of a study in which the vehicle flies (its wheels off the ground more than half
/// the time on average over the stations, as for a single run), said in one line; empty when
/// none does.
pub fn sweep_warnings(rows: &[Row]) -> Vec<String> {
    let flying: Vec<String> = rows
        .iter()
        .filter(|r| r.status == "ok")
        .filter_map(|r| {
            let stations = r.summary.as_ref()?.get("stations")?.as_array()?;
            let facts = RideFacts {
                lift_off_shares: stations
                    .iter()
                    .map(|st| {
                        (
                            st.get("station")
                                .and_then(|v| v.as_str())
                                .unwrap_or_default()
                                .to_string(),
                            st.get("lift_off_share")
                                .and_then(|v| v.as_f64())
                                .unwrap_or(0.0),
                        )
                    })
                    .collect(),
                pitch_peak_rad: 0.0,
                roll_peak_rad: 0.0,
            };
            (!ride_warnings(&facts).is_empty()).then(|| format!("case {} seed {}", r.case, r.seed))
        })
        .collect();
    if flying.is_empty() {
        return Vec::new();
    }
    vec![format!(
        "in {} of {} runs the vehicle flies (its wheels off the ground more than half the time on average): {}. Their peaks are landings; try smoother roads or lower speeds for those cases.",
        flying.len(),
        rows.len(),
        flying.join(", ")
    )]
}

/// The report as one HTML document.
pub fn sweep_report(inputs: &SweepReportInputs) -> Result<String, ReportError> {
    let l = inputs.layout;
    let rows = inputs.rows;
    let mut page = Page::new();
    page.section("study", "Study");
    let ok = rows.iter().filter(|r| r.status == "ok").count();
    let identity = vec![
        vec![
            Cell::text("study file"),
            Cell::text(l.file.display().to_string()),
        ],
        vec![
            Cell::text("base scenario"),
            Cell::text(l.scenario.display().to_string()),
        ],
        vec![
            Cell::text("combination"),
            Cell::text(match l.combine {
                Combine::Cartesian => "every combination of the levels (cartesian)",
                Combine::Zip => "the k-th level of every parameter together (zip)",
            }),
        ],
        vec![
            Cell::text("terrain seeds"),
            Cell::text(
                l.seeds
                    .iter()
                    .map(u64::to_string)
                    .collect::<Vec<_>>()
                    .join(", "),
            ),
        ],
        vec![
            Cell::text("runs"),
            Cell::text(format!(
                "{} cases × {} seeds: {} runs, {ok} ok, {} failed",
                l.cases.len(),
                l.seeds.len(),
                rows.len(),
                rows.len() - ok
            )),
        ],
    ];
    page.table("identity", &["", ""], &identity);
    for w in sweep_warnings(rows) {
        page.warning(&w);
    }
    let parameters: Vec<Vec<Cell>> = l
        .parameters
        .iter()
        .map(|p| {
            vec![
                Cell::text(&p.name),
                Cell::text(&p.path),
                Cell::text(p.labels.join(", ")),
                Cell::text(if p.numeric {
                    if p.log_scale {
                        "numeric, log-spaced"
                    } else {
                        "numeric"
                    }
                } else {
                    "categorical"
                }),
            ]
        })
        .collect();
    page.table(
        "parameters",
        &["parameter", "path in the files", "levels", "axis"],
        &parameters,
    );

    page.section("table", "Study table");
    let stats = case_statistics(l, rows);
    let metrics: Vec<usize> = l
        .charts
        .iter()
        .filter_map(|m| metric_index(m).ok())
        .collect();
    let mut header: Vec<String> = vec!["case".into()];
    header.extend(l.parameters.iter().map(|p| p.name.clone()));
    header.push("runs ok".into());
    header.extend(metrics.iter().map(|&m| metric_axis_title(METRICS[m])));
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let table: Vec<Vec<Cell>> = stats
        .iter()
        .enumerate()
        .map(|(c, st)| {
            let mut row = vec![Cell::num(c.to_string())];
            row.extend((0..l.parameters.len()).map(|p| Cell::text(l.label(c, p))));
            let of_case = rows.iter().filter(|r| r.case == c);
            row.push(Cell::num(format!(
                "{}/{}",
                of_case.clone().filter(|r| r.status == "ok").count(),
                of_case.count()
            )));
            row.extend(metrics.iter().map(|&m| {
                let (mean, sd) = st[m];
                Cell::num(format!("{} ± {}", sig(mean, 3), sig(sd, 2)))
            }));
            row
        })
        .collect();
    page.table("study-table", &header, &table);
    page.note("Mean ± sample standard deviation over the terrain seeds of each case; results.csv has every run, cases.csv every metric.");

    page.section("charts", "Charts");
    let charts = study_charts(l, rows);
    if charts.is_empty() {
        page.note(
            "No parameter has more than one level, or no run gave a value: nothing to chart.",
        );
    }
    for (i, c) in charts.iter().enumerate() {
        let mut svg = String::new();
        c.draw(ChartTarget::Svg {
            name: &c.file_stem,
            out: &mut svg,
        })?;
        page.figure(
            &format!("chart-{i}-{}", c.file_stem.trim_start_matches("chart-")),
            &svg,
            &format!(
                "{} against {}: mean ± s.d. over the seeds{}.",
                metric_axis_title(&c.metric),
                c.parameter,
                match l.combine {
                    Combine::Zip => ", the zipped parameters moving together",
                    Combine::Cartesian if l.parameters.len() > 1 =>
                        ", one line per combination of the other parameters",
                    Combine::Cartesian => "",
                }
            ),
        );
    }

    let failed: Vec<&Row> = rows.iter().filter(|r| r.status != "ok").collect();
    if !failed.is_empty() {
        page.section("failed", "Failed runs");
        let cells: Vec<Vec<Cell>> = failed
            .iter()
            .map(|r| {
                vec![
                    Cell::num(r.case.to_string()),
                    Cell::num(r.seed.to_string()),
                    Cell::text(&r.key),
                    Cell::text(r.error.clone().unwrap_or_default()),
                ]
            })
            .collect();
        page.table(
            "failed-runs",
            &["case", "seed", "parameters", "error"],
            &cells,
        );
    }
    Ok(page.finish(
        &format!("trackride study report: {}", l.name),
        &format!(
            "Made by trackride {} from study.json and results.jsonl.",
            inputs.version
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    fn row(case: usize, shares: &[f64]) -> Row {
        let stations: Vec<serde_json::Value> = shares
            .iter()
            .enumerate()
            .map(|(k, s)| serde_json::json!({ "station": format!("L{}", k + 1), "lift_off_share": s }))
            .collect();
        Row {
            case,
            seed: 1,
            key: String::new(),
            fingerprint: String::new(),
            parameters: BTreeMap::new(),
            status: "ok".into(),
            error: None,
            metrics: BTreeMap::new(),
            summary: Some(serde_json::json!({ "stations": stations })),
            comfort: None,
        }
    }

    #[test]
    fn flying_runs_of_a_study_are_named() {
        let rows = [
            row(0, &[0.1, 0.2]),
            row(1, &[0.9, 0.8]),
            row(2, &[0.6, 0.3]),
        ];
        let w = sweep_warnings(&rows);
        assert_eq!(w.len(), 1);
        assert!(
            w[0].contains("in 1 of 3 runs") && w[0].contains("case 1 seed 1"),
            "{}",
            w[0]
        );
        assert!(sweep_warnings(&rows[..1]).is_empty());
    }
}
