//! The files of a finished control study: `control-study.csv`, `control-study.json`,
//! `table.txt`, `tuned-<label>.toml` for each tuned law, and the charts (docs/CONTROL.md).

use super::ControlStudyResults;
use super::charts::chart_specs;
use super::evaluation::METRICS;
use super::table::{OverallRow, TableRow, finite, four_places};
use super::tuning::EXCESS_CONTACT_PENALTY_M_S2;
use crate::error::StudyError;
use crate::nelder_mead::StopReason;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub const CSV: &str = "control-study.csv";
pub const JSON: &str = "control-study.json";
pub const TEXT: &str = "table.txt";

/// The file of a tuned law's `[control]` table.
pub fn tuned_file(label: &str) -> String {
    format!("tuned-{label}.toml")
}

#[derive(Serialize)]
struct MetricInfo {
    name: &'static str,
    what: &'static str,
    unit: &'static str,
}

#[derive(Serialize)]
struct LawInfo<'a> {
    label: &'a str,
    control_law: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    tuned_from: Option<&'a str>,
    control: &'a toml::Table,
    #[serde(skip_serializing_if = "<[_]>::is_empty")]
    ignored_keys: &'a [&'static str],
}

#[derive(Serialize)]
struct TunedParameter {
    key: &'static str,
    min: f64,
    max: f64,
    log: bool,
    initial: f64,
    value: f64,
    at_bound: bool,
}

#[derive(Serialize)]
struct Point {
    aw_wk_m_s2_mean: Option<f64>,
    bump_stop_count_total: u64,
    objective: Option<f64>,
}

#[derive(Serialize)]
struct Step {
    values: Vec<f64>,
    aw_wk_m_s2_mean: Option<f64>,
    bump_stop_count_total: u64,
    objective: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    note: Option<String>,
}

#[derive(Serialize)]
struct TuningReport {
    law: String,
    tuned_law: String,
    control_law: &'static str,
    passive_bump_stop_count_total: u64,
    feasible: bool,
    evaluations: usize,
    stop: StopReason,
    parameters: Vec<TunedParameter>,
    start: Point,
    best: Point,
    steps: Vec<Step>,
}

#[derive(Serialize)]
struct Report<'a> {
    name: &'a str,
    study_file: &'a Path,
    scenario: &'a Path,
    vehicle: &'a Path,
    vehicle_name: &'a str,
    speeds_kmh: &'a [f64],
    roads: &'a [String],
    seeds: &'a [u64],
    set: &'a BTreeMap<String, toml::Value>,
    metrics: Vec<MetricInfo>,
    tuning_rule: String,
    laws: Vec<LawInfo<'a>>,
    overall: Vec<OverallRow>,
    rows: Vec<TableRow>,
    tunings: Vec<TuningReport>,
    warnings: &'a [String],
}

fn write_err(path: &Path, e: impl std::fmt::Display) -> StudyError {
    StudyError::Write {
        path: path.to_path_buf(),
        source: std::io::Error::other(e.to_string()),
    }
}

/// How the tunings treat the bump-stop constraint, in words (also in the JSON).
pub fn tuning_rule() -> String {
    format!(
        "minimise the driver's a_w averaged over every road, speed and seed; a point with more \
         bump-stop contacts in total than the passive vehicle over the same runs scores a_w + \
         {EXCESS_CONTACT_PENALTY_M_S2} m/s² per excess contact (so it ranks after every point \
         with no more); a point that does not validate or whose runs fail scores +inf"
    )
}

impl ControlStudyResults {
    /// The JSON report.
    pub fn json(&self) -> Result<String, serde_json::Error> {
        let tunings = self
            .tunings
            .iter()
            .map(|t| {
                let o = &t.outcome;
                let point = |e: &super::tuning::Evaluation| Point {
                    aw_wk_m_s2_mean: finite(e.aw_mean_m_s2),
                    bump_stop_count_total: e.bump_stops,
                    objective: finite(e.objective(o.passive_bump_stops)),
                };
                TuningReport {
                    law: t.label.clone(),
                    tuned_law: super::study::tuned_label(&t.label),
                    control_law: t.kind.name(),
                    passive_bump_stop_count_total: o.passive_bump_stops,
                    feasible: o.feasible(),
                    evaluations: o.evaluations,
                    stop: o.stop,
                    parameters: t
                        .keys
                        .iter()
                        .zip(&o.best.values)
                        .zip(&o.at_bound)
                        .map(|((k, &value), &at_bound)| TunedParameter {
                            key: k.key,
                            min: k.min,
                            max: k.max,
                            log: k.log,
                            initial: k.initial,
                            value,
                            at_bound,
                        })
                        .collect(),
                    start: point(&o.start),
                    best: point(&o.best),
                    steps: o
                        .steps
                        .iter()
                        .map(|s| Step {
                            values: s.values.clone(),
                            aw_wk_m_s2_mean: finite(s.aw_mean_m_s2),
                            bump_stop_count_total: s.bump_stops,
                            objective: finite(s.objective),
                            note: s.note.clone(),
                        })
                        .collect(),
                }
            })
            .collect();
        let report = Report {
            name: &self.name,
            study_file: &self.study_file,
            scenario: &self.scenario,
            vehicle: &self.vehicle,
            vehicle_name: &self.vehicle_name,
            speeds_kmh: &self.speeds_kmh,
            roads: &self.roads,
            seeds: &self.seeds,
            set: &self.set,
            metrics: METRICS
                .iter()
                .map(|m| MetricInfo {
                    name: m.name,
                    what: m.what,
                    unit: m.unit,
                })
                .collect(),
            tuning_rule: tuning_rule(),
            laws: self
                .laws
                .iter()
                .map(|l| LawInfo {
                    label: &l.label,
                    control_law: l.kind.name(),
                    tuned_from: l.tuned_from.as_deref(),
                    control: &l.control,
                    ignored_keys: &l.ignored_keys,
                })
                .collect(),
            overall: self.overall(),
            rows: self.rows(),
            tunings,
            warnings: &self.warnings,
        };
        serde_json::to_string_pretty(&report)
    }

    /// `tuned-<label>.toml`: each tuned law's `[control]` table, in full precision, with a
    /// header saying what it gave; (file name, text).
    pub fn tuned_tables(&self) -> Result<Vec<(String, String)>, toml::ser::Error> {
        let roads = self.roads.join(", ");
        let speeds: Vec<String> = self.speeds_kmh.iter().map(|v| v.to_string()).collect();
        let seeds: Vec<String> = self.seeds.iter().map(u64::to_string).collect();
        let passive_aw =
            super::evaluation::pooled_mean(&self.laws[0].cases, super::evaluation::AW).0;
        self.tunings
            .iter()
            .map(|t| {
                let o = &t.outcome;
                let tuned = self
                    .laws
                    .iter()
                    .find(|l| l.tuned_from.as_deref() == Some(t.label.as_str()))
                    .expect("every tuning has its tuned law");
                let doc = toml::Table::from_iter([(
                    "control".to_string(),
                    toml::Value::Table(tuned.control.clone()),
                )]);
                let header = format!(
                    "# The [control] table of `{}` tuned by the control study `{}` ({}):\n\
                     # mean driver a_w {} m/s² (start {}, passive {}), {} bump-stop \
                     contacts (passive {}){}\n\
                     # over ISO 8608 classes {roads} at {} km/h, seeds {}.\n",
                    t.label,
                    self.name,
                    self.study_file.display(),
                    four_places(o.best.aw_mean_m_s2),
                    four_places(o.start.aw_mean_m_s2),
                    four_places(passive_aw),
                    o.best.bump_stops,
                    o.passive_bump_stops,
                    if o.feasible() {
                        ""
                    } else {
                        ": MORE THAN PASSIVE"
                    },
                    speeds.join(", "),
                    seeds.join(", ")
                );
                Ok((
                    tuned_file(&t.label),
                    format!("{header}{}", toml::to_string(&doc)?),
                ))
            })
            .collect()
    }

    /// Write every file into `dir` (which exists): the table as CSV, JSON and text, each tuned
    /// law's table, the SVG charts; the names written, in order.
    pub fn write(&self, dir: &Path) -> Result<Vec<String>, StudyError> {
        let mut written = Vec::new();
        let mut put = |name: String, bytes: &[u8]| -> Result<(), StudyError> {
            crate::store::write_atomic(&dir.join(&name), bytes)?;
            written.push(name);
            Ok(())
        };
        let csv = self.csv().map_err(|e| write_err(&dir.join(CSV), e))?;
        put(CSV.into(), &csv)?;
        let json = self.json().map_err(|e| write_err(&dir.join(JSON), e))?;
        put(JSON.into(), json.as_bytes())?;
        put(TEXT.into(), self.text().as_bytes())?;
        let tuned = self
            .tuned_tables()
            .map_err(|e| write_err(&dir.join("tuned.toml"), e))?;
        for (name, text) in tuned {
            put(name, text.as_bytes())?;
        }
        for spec in chart_specs(&self.roads) {
            let name = format!("{}.svg", spec.file_stem);
            let path: PathBuf = dir.join(&name);
            self.draw_chart(&spec, &path)?;
            written.push(name);
        }
        Ok(written)
    }
}
