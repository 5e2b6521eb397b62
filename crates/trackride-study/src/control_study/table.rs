//! The study's table: per law × road × speed the seed mean and sample standard deviation of
//! every compared quantity and the mean's ratio to the passive vehicle's at the same road and
//! speed; per law the same pooled over every case and seed; as CSV rows, JSON and text.

use super::ControlStudyResults;
use super::evaluation::{AW, METRICS, bump_stop_total, pooled_mean};
use serde::Serialize;
use std::collections::BTreeMap;
use trackride_scenario::control::LawKind;

/// A quantity's statistics in a row; None where undefined (no run has it; a ratio to a
/// passive value of 0).
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct MetricStats {
    pub mean: Option<f64>,
    pub std: Option<f64>,
    pub ratio_to_passive: Option<f64>,
}

/// A law at one road and speed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TableRow {
    pub law: String,
    pub control_law: &'static str,
    pub road: String,
    pub speed_kmh: f64,
    pub runs: usize,
    pub runs_ok: usize,
    pub metrics: BTreeMap<&'static str, MetricStats>,
}

/// A law over every road, speed and seed.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct OverallRow {
    pub law: String,
    pub control_law: &'static str,
    pub runs: usize,
    pub runs_ok: usize,
    /// Bump-stop contacts summed over every run (the tuning's constraint).
    pub bump_stop_count_total: u64,
    /// Means over every run that has the quantity (no spread: cases differ by design).
    pub metrics: BTreeMap<&'static str, MetricStats>,
}

/// `x` to four places, or "–" when it is not finite (a point whose runs failed).
pub(crate) fn four_places(x: f64) -> String {
    finite(x).map_or("–".into(), |v| format!("{v:.4}"))
}

/// `x` when it is finite, else `None` (a null in the CSV and JSON outputs).
pub(crate) fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn ratio(x: f64, passive: f64) -> Option<f64> {
    finite(x / passive).filter(|_| passive != 0.0 && x.is_finite())
}

/// The CSV columns, in order.
pub fn csv_columns() -> Vec<String> {
    let mut c: Vec<String> = ["law", "control_law", "road", "speed_kmh", "runs", "runs_ok"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    for m in METRICS {
        for suffix in ["mean", "std", "ratio"] {
            c.push(format!("{}_{suffix}", m.name));
        }
    }
    c
}

impl ControlStudyResults {
    /// Every law at every case, law by law, road by road, speeds in the study's order.
    pub fn rows(&self) -> Vec<TableRow> {
        let passive = &self.laws[0];
        let mut rows = Vec::new();
        for law in &self.laws {
            for (ci, case) in law.cases.iter().enumerate() {
                let (road, speed) = (ci / self.speeds_kmh.len(), ci % self.speeds_kmh.len());
                let metrics = METRICS
                    .iter()
                    .enumerate()
                    .map(|(m, metric)| {
                        let (mean, std) = case.stats(m);
                        let (passive_mean, _) = passive.cases[ci].stats(m);
                        (
                            metric.name,
                            MetricStats {
                                mean: finite(mean),
                                std: finite(std),
                                ratio_to_passive: ratio(mean, passive_mean),
                            },
                        )
                    })
                    .collect();
                rows.push(TableRow {
                    law: law.label.clone(),
                    control_law: law.kind.name(),
                    road: self.roads[road].clone(),
                    speed_kmh: self.speeds_kmh[speed],
                    runs: case.runs.len(),
                    runs_ok: case.ok(),
                    metrics,
                });
            }
        }
        rows
    }

    /// Every law pooled over its cases and seeds.
    pub fn overall(&self) -> Vec<OverallRow> {
        let passive = &self.laws[0];
        self.laws
            .iter()
            .map(|law| OverallRow {
                law: law.label.clone(),
                control_law: law.kind.name(),
                runs: law.cases.iter().map(|c| c.runs.len()).sum(),
                runs_ok: law.cases.iter().map(|c| c.ok()).sum(),
                bump_stop_count_total: bump_stop_total(&law.cases),
                metrics: METRICS
                    .iter()
                    .enumerate()
                    .map(|(m, metric)| {
                        let mean = pooled_mean(&law.cases, m).0;
                        let passive_mean = pooled_mean(&passive.cases, m).0;
                        (
                            metric.name,
                            MetricStats {
                                mean: finite(mean),
                                std: None,
                                ratio_to_passive: ratio(mean, passive_mean),
                            },
                        )
                    })
                    .collect(),
            })
            .collect()
    }

    /// `control-study.csv`: `csv_columns`, one line per `rows` entry; empty cells where a
    /// value is undefined.
    pub fn csv(&self) -> Result<Vec<u8>, csv::Error> {
        let mut w = csv::Writer::from_writer(Vec::new());
        w.write_record(csv_columns())?;
        let cell = |x: Option<f64>| x.map_or(String::new(), |v| format!("{v}"));
        for r in self.rows() {
            let mut rec = vec![
                r.law.clone(),
                r.control_law.to_string(),
                r.road.clone(),
                format!("{}", r.speed_kmh),
                r.runs.to_string(),
                r.runs_ok.to_string(),
            ];
            for m in METRICS {
                let s = r.metrics[m.name];
                rec.extend([cell(s.mean), cell(s.std), cell(s.ratio_to_passive)]);
            }
            w.write_record(&rec)?;
        }
        w.into_inner().map_err(|e| e.into_error().into())
    }

    /// The printed table: a_w by road and speed for every law, the pooled comparison, and
    /// the tunings.
    pub fn text(&self) -> String {
        let rows = self.rows();
        let width = self
            .laws
            .iter()
            .map(|l| l.label.len())
            .max()
            .unwrap_or(7)
            .max(7)
            + 2;
        let mut s = format!(
            "control study {}: {}\n{} roads × {} speeds × {} seeds ({}); values are means over the seeds\n",
            self.name,
            self.vehicle_name,
            self.roads.len(),
            self.speeds_kmh.len(),
            self.seeds.len(),
            self.seeds
                .iter()
                .map(u64::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        );
        for road in &self.roads {
            s += &format!(
                "\nclass {road} road: driver a_w (ISO 2631-1 Wk, m/s²), and × passive\n{:<width$}",
                "law"
            );
            for v in &self.speeds_kmh {
                s += &format!("{:>16}", format!("{v} km/h"));
            }
            s += "\n";
            for law in &self.laws {
                s += &format!("{:<width$}", law.label);
                for r in rows
                    .iter()
                    .filter(|r| r.law == law.label && &r.road == road)
                {
                    let st = r.metrics[METRICS[AW].name];
                    let text = match (st.mean, st.ratio_to_passive) {
                        (Some(m), Some(q)) if law.kind != LawKind::Passive => {
                            format!("{m:.3} ×{q:.2}")
                        }
                        (Some(m), _) => format!("{m:.3}      "),
                        (None, _) => "–      ".to_string(),
                    };
                    s += &format!("{text:>16}");
                }
                s += "\n";
            }
        }
        s += &format!(
            "\nover every road, speed and seed (× passive)\n{:<width$}{:>15}{:>15}{:>15}{:>15}{:>15}{:>8}{:>10}{:>10}{:>10}{:>10}\n{:<width$}{:>15}{:>15}{:>15}{:>15}{:>15}{:>8}{:>10}{:>10}{:>10}{:>10}\n",
            "law",
            "a_w",
            "driver RMS",
            "abs. power",
            "pitch acc",
            "roll acc",
            "bump",
            "lift-off",
            "dyn.load",
            "damper",
            "actuator",
            "",
            "m/s²",
            "g",
            "W",
            "rad/s²",
            "rad/s²",
            "stops",
            "max",
            "max",
            "kW",
            "kW",
        );
        for o in self.overall() {
            let both = |name: &str, digits: usize| {
                let st = o.metrics[name];
                match (st.mean, st.ratio_to_passive) {
                    (Some(m), Some(q)) => format!("{m:.digits$} ×{q:.2}"),
                    (Some(m), None) => format!("{m:.digits$}      "),
                    (None, _) => "–".into(),
                }
            };
            let plain = |name: &str, scale: f64, digits: usize| {
                o.metrics[name]
                    .mean
                    .map_or("–".into(), |m| format!("{:.digits$}", m * scale))
            };
            s += &format!(
                "{:<width$}{:>15}{:>15}{:>15}{:>15}{:>15}{:>8}{:>10}{:>10}{:>10}{:>10}\n",
                o.law,
                both("aw_wk_m_s2", 3),
                both("driver_acc_rms_g", 3),
                both("absorbed_power_w", 2),
                both("pitch_acc_rms", 3),
                both("roll_acc_rms", 3),
                o.bump_stop_count_total,
                plain("lift_off_share_max", 1.0, 3),
                plain("dynamic_load_rms_ratio_max", 1.0, 3),
                plain("damper_power_mean_w", 1e-3, 1),
                plain("actuator_power_mean_w", 1e-3, 2),
            );
        }
        for t in &self.tunings {
            let o = &t.outcome;
            s += &format!(
                "\ntuning {}: {} evaluations ({}); minimise the mean a_w with no more bump-stop \
                 contacts than passive ({})\n",
                t.label,
                o.evaluations,
                match o.stop {
                    crate::nelder_mead::StopReason::Converged => "converged",
                    crate::nelder_mead::StopReason::MaxEvaluations => "budget spent",
                },
                o.passive_bump_stops
            );
            for ((k, v), at) in t.keys.iter().zip(&o.best.values).zip(&o.at_bound) {
                s += &format!(
                    "  {:<24} {:>12.5e} (from {:.5e}; bounds {:e} to {:e}{}){}\n",
                    k.key,
                    v,
                    k.initial,
                    k.min,
                    k.max,
                    if k.log { ", log" } else { "" },
                    if *at { "  AT A BOUND" } else { "" }
                );
            }
            s += &format!(
                "  a_w {} -> {} m/s², bump-stop contacts {} -> {}{}\n",
                four_places(o.start.aw_mean_m_s2),
                four_places(o.best.aw_mean_m_s2),
                o.start.bump_stops,
                o.best.bump_stops,
                if o.feasible() {
                    ""
                } else {
                    "  (MORE THAN PASSIVE: no feasible point found)"
                }
            );
        }
        for w in &self.warnings {
            s += &format!("\nwarning: {w}");
        }
        if !self.warnings.is_empty() {
            s += "\n";
        }
        s
    }
}
