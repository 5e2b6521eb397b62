//! The numbers a control study compares, per run, and running a law over every case and
//! seed in parallel (each run a pure function of its files and seed, collected in order, so
//! the results do not depend on the thread count).

use crate::inputs::Materialised;
use crate::metrics::mean_std;
use crate::simulate::{self, Ignore};
use rayon::prelude::*;

/// A compared quantity: its column name, what it is, its unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Metric {
    pub name: &'static str,
    pub what: &'static str,
    pub unit: &'static str,
}

const fn metric(name: &'static str, what: &'static str, unit: &'static str) -> Metric {
    Metric { name, what, unit }
}

/// The compared quantities, in column order.
pub const METRICS: &[Metric] = &[
    metric(
        "aw_wk_m_s2",
        "driver's ISO 2631-1 Wk-weighted RMS acceleration a_w",
        "m/s²",
    ),
    metric(
        "driver_acc_rms_g",
        "driver's vertical acceleration, RMS",
        "g",
    ),
    metric("absorbed_power_w", "driver's absorbed power", "W"),
    metric("pitch_acc_rms", "pitch acceleration, RMS", "rad/s²"),
    metric("roll_acc_rms", "roll acceleration, RMS", "rad/s²"),
    metric(
        "bump_stop_count",
        "bump-stop contacts, all stations together",
        "count",
    ),
    metric(
        "lift_off_share_max",
        "largest share of time a wheel is off the ground",
        "share, 0-1",
    ),
    metric(
        "dynamic_load_rms_ratio_max",
        "largest RMS dynamic pad load over the static load",
        "ratio",
    ),
    metric(
        "damper_power_mean_w",
        "mean power all dampers dissipate together",
        "W",
    ),
    metric(
        "actuator_power_mean_w",
        "mean power the actuators deliver together, F_a (v_s − v_w)",
        "W",
    ),
];

/// Index of a-w in `METRICS`: the tuning's objective.
pub const AW: usize = 0;
/// Index of the bump-stop contacts in `METRICS`: the tuning's constraint.
pub const BUMP_STOPS: usize = 5;
/// Index of the absorbed power in `METRICS`.
pub const ABSORBED_POWER: usize = 2;

/// `METRICS` of one run; the comfort values are NaN when the record gave no comfort report.
pub fn run_values(out: &simulate::RunOutput) -> Vec<f64> {
    let s = &out.summary;
    let bump: u64 = s.stations.iter().map(|c| c.bump_stop_count).sum();
    let lift = s
        .stations
        .iter()
        .map(|c| c.lift_off_share)
        .fold(0.0, f64::max);
    let comfort = |f: fn(&trackride_comfort::report::ComfortReport) -> f64| {
        out.comfort.as_ref().map_or(f64::NAN, f)
    };
    vec![
        comfort(|c| c.aw_wk),
        s.driver_acc_rms_g,
        comfort(|c| c.absorbed_power_w),
        s.pitch_acc_rms,
        s.roll_acc_rms,
        bump as f64,
        lift,
        s.dynamic_load_rms_ratio_max,
        s.damper_power_mean_w,
        s.actuator_power_mean_w,
    ]
}

/// One run: its `METRICS`, or why it failed (or why its record gave no comfort report).
#[derive(Clone, Debug, PartialEq)]
pub struct Run {
    pub seed: u64,
    pub values: Result<Vec<f64>, String>,
    /// Why the run has no comfort report (its a_w and absorbed power are then missing).
    pub comfort_note: Option<String>,
}

/// A law at one (road, speed): its runs, one a seed, in seed order.
#[derive(Clone, Debug, PartialEq)]
pub struct CaseRuns {
    pub runs: Vec<Run>,
}

impl CaseRuns {
    pub fn ok(&self) -> usize {
        self.runs.iter().filter(|r| r.values.is_ok()).count()
    }

    /// Mean and sample standard deviation over the seeds of metric `m` (NaN when no run has
    /// it; the deviation is 0 for a single run).
    pub fn stats(&self, m: usize) -> (f64, f64) {
        mean_std(&self.values_of(m))
    }

    /// Metric `m` of every run that has it, in seed order.
    pub fn values_of(&self, m: usize) -> Vec<f64> {
        self.runs
            .iter()
            .filter_map(|r| r.values.as_ref().ok())
            .map(|v| v[m])
            .filter(|v| v.is_finite())
            .collect()
    }
}

/// Run every case over every seed; `finished` is told of each run as it ends (from the
/// worker threads), with a line describing it.
pub fn run_cases(
    cases: &[(String, Materialised)],
    seeds: &[u64],
    finished: &(dyn Fn(&str) + Sync),
) -> Vec<CaseRuns> {
    let jobs: Vec<(usize, u64)> = (0..cases.len())
        .flat_map(|c| seeds.iter().map(move |&s| (c, s)))
        .collect();
    let runs: Vec<Run> = jobs
        .par_iter()
        .map(|&(c, seed)| {
            let (label, m) = &cases[c];
            let run = match simulate::run(m, seed, &mut Ignore) {
                Ok(out) => Run {
                    seed,
                    values: Ok(run_values(&out)),
                    comfort_note: out.comfort_note.clone(),
                },
                Err(e) => Run {
                    seed,
                    values: Err(e),
                    comfort_note: None,
                },
            };
            let line = match &run.values {
                Ok(v) if v[AW].is_finite() => {
                    format!("{label}, seed {seed}: a_w {:.3} m/s²", v[AW])
                }
                Ok(_) => format!("{label}, seed {seed}: no ride-comfort report"),
                Err(e) => format!("{label}, seed {seed}: failed: {e}"),
            };
            finished(&line);
            run
        })
        .collect();
    let mut runs = runs.into_iter();
    (0..cases.len())
        .map(|_| CaseRuns {
            runs: runs.by_ref().take(seeds.len()).collect(),
        })
        .collect()
}

/// The seed- and case-average of metric `m` over every run of `cases`, and the number of
/// runs that lack it (failed, or without a comfort report).
pub fn pooled_mean(cases: &[CaseRuns], m: usize) -> (f64, usize) {
    let mut sum = 0.0;
    let mut n = 0usize;
    let mut missing = 0usize;
    for c in cases {
        for r in &c.runs {
            match r.values.as_ref().map(|v| v[m]) {
                Ok(x) if x.is_finite() => {
                    sum += x;
                    n += 1;
                }
                _ => missing += 1,
            }
        }
    }
    (if n == 0 { f64::NAN } else { sum / n as f64 }, missing)
}

/// Bump-stop contacts over every run of `cases` (failed runs count none).
pub fn bump_stop_total(cases: &[CaseRuns]) -> u64 {
    cases
        .iter()
        .flat_map(|c| &c.runs)
        .filter_map(|r| r.values.as_ref().ok())
        .map(|v| v[BUMP_STOPS] as u64)
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, values: Result<Vec<f64>, String>) -> Run {
        Run {
            seed,
            values,
            comfort_note: None,
        }
    }

    fn values(aw: f64, bumps: f64) -> Vec<f64> {
        let mut v = vec![0.0; METRICS.len()];
        v[AW] = aw;
        v[BUMP_STOPS] = bumps;
        v
    }

    #[test]
    fn pooled_means_and_totals_count_every_run() {
        let cases = vec![
            CaseRuns {
                runs: vec![run(1, Ok(values(1.0, 2.0))), run(2, Ok(values(2.0, 0.0)))],
            },
            CaseRuns {
                runs: vec![
                    run(1, Ok(values(3.0, 5.0))),
                    run(2, Err("gas exhausted".into())),
                ],
            },
        ];
        assert_eq!(pooled_mean(&cases, AW), (2.0, 1));
        assert_eq!(bump_stop_total(&cases), 7);
        assert_eq!(cases[0].stats(AW), (1.5, 0.5f64.sqrt()));
        assert_eq!(cases[1].ok(), 1);
    }

    #[test]
    fn metric_names_are_unique_and_indices_name_them() {
        for (i, m) in METRICS.iter().enumerate() {
            assert!(METRICS[..i].iter().all(|o| o.name != m.name), "{}", m.name);
        }
        assert_eq!(METRICS[AW].name, "aw_wk_m_s2");
        assert_eq!(METRICS[BUMP_STOPS].name, "bump_stop_count");
        assert_eq!(METRICS[ABSORBED_POWER].name, "absorbed_power_w");
    }
}
