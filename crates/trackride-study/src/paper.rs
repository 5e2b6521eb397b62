//! The paper's Sections 3.1-3.2: both pressure cases over the same seeds, Table 2 beside the
//! published values with the ratio ours/paper, the Table 2 checks, and the data
//! and charts of Figs. 3-8 (bounce displacement at the CG and the driver, bounce acceleration
//! PSD, FDP chart).

use crate::error::StudyError;
use crate::inputs::Materialised;
use crate::metrics::{METRICS, collect, mean_std};
use crate::simulate;
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use trackride_comfort::fdp::fdp_limit_m_s2;
use trackride_comfort::report::ComfortReport;
use trackride_comfort::spectrum::welch;
use trackride_core::{Observer, Sample};
use trackride_plot::{FdpSpectrum, Series, fdp_chart, psd, time_history};

/// Table 2's rows: label, metric name, paper case A, paper case B. The FDP times are read
/// off the paper's Figs. 7-8 ("about 24 h" and "about 4 h").
pub const TABLE2: [(&str, &str, f64, f64); 7] = [
    ("driver acc. peak (g)", "driver_acc_peak_g", 1.26, 2.77),
    ("driver acc. RMS (g)", "driver_acc_rms_g", 0.19, 0.42),
    ("pitch acc. peak (rad/s²)", "pitch_acc_peak", 2.0, 4.22),
    ("pitch acc. RMS (rad/s²)", "pitch_acc_rms", 0.29, 0.67),
    ("roll acc. peak (rad/s²)", "roll_acc_peak", 6.55, 12.45),
    ("roll acc. RMS (rad/s²)", "roll_acc_rms", 1.0, 2.01),
    ("FDP exposure (h)", "fdp_exposure_hours", 24.0, 4.0),
];

/// Tolerances of the Table 2 checks: RMS within ±30 %, peaks within ±50 %, FDP A ≥ 16 h and
/// B ≤ 8 h.
pub const RMS_TOLERANCE: f64 = 0.30;
pub const PEAK_TOLERANCE: f64 = 0.50;
pub const FDP_A_MIN_HOURS: f64 = 16.0;
pub const FDP_B_MAX_HOURS: f64 = 8.0;

/// Time histories of the first seed, for the figures.
#[derive(Clone, Debug, Default)]
pub struct Traces {
    pub t_s: Vec<f64>,
    pub bounce_m: Vec<f64>,
    pub driver_disp_m: Vec<f64>,
    pub bounce_acc_m_s2: Vec<f64>,
    pub driver_acc_m_s2: Vec<f64>,
}

impl Observer for Traces {
    fn observe(&mut self, s: &Sample<'_>) {
        self.t_s.push(s.t_s);
        self.bounce_m.push(s.state[0]);
        self.driver_disp_m.push(s.driver_disp_m);
        self.bounce_acc_m_s2.push(s.accelerations[0]);
        self.driver_acc_m_s2.push(s.driver_acc_m_s2);
    }
}

/// One pressure case over the seeds.
#[derive(Clone, Debug)]
pub struct CaseResult {
    pub name: String,
    pub seeds: Vec<u64>,
    /// Per seed, metric values in `METRICS` order.
    pub runs: Vec<Vec<f64>>,
    /// (mean, sample s.d.) over the seeds per metric.
    pub stats: Vec<(f64, f64)>,
    pub traces: Traces,
    /// Statistics start of the first seed, s.
    pub statistics_from_s: f64,
    pub output_rate_hz: f64,
    pub comfort: Option<ComfortReport>,
}

impl CaseResult {
    pub fn mean(&self, metric: &str) -> f64 {
        METRICS
            .iter()
            .position(|m| *m == metric)
            .map_or(f64::NAN, |i| self.stats[i].0)
    }
}

/// One seed's metrics and, for the first seed, its traces, statistics start and comfort report.
type SeedRun = (Vec<f64>, Option<(Traces, f64, Option<ComfortReport>)>);

/// Run `inputs` over `seeds` in parallel, calling `finished` as each seed's run ends (a
/// progress display); traces and the comfort report from the first seed.
pub fn run_case_observed(
    name: &str,
    inputs: &Materialised,
    seeds: &[u64],
    finished: &(dyn Fn() + Sync),
) -> Result<CaseResult, StudyError> {
    let outs: Vec<Result<SeedRun, String>> = seeds
        .par_iter()
        .enumerate()
        .map(|(k, &seed)| {
            let mut traces = Traces::default();
            let out = if k == 0 {
                simulate::run(inputs, seed, &mut traces)
            } else {
                simulate::run(inputs, seed, &mut simulate::Ignore)
            };
            finished();
            out.map(|o| {
                let values = collect(&o.summary, o.comfort.as_ref());
                (
                    values,
                    (k == 0).then_some((traces, o.summary.statistics_from_s, o.comfort)),
                )
            })
            .map_err(|e| format!("seed {seed}: {e}"))
        })
        .collect();
    let mut runs = Vec::new();
    let mut first = None;
    for o in outs {
        let (values, f) = o.map_err(|reason| StudyError::Case {
            case: name.to_string(),
            reason,
        })?;
        runs.push(values);
        if f.is_some() {
            first = f;
        }
    }
    let (traces, statistics_from_s, comfort) = first.expect("seeds is not empty");
    let stats = (0..METRICS.len())
        .map(|m| mean_std(&runs.iter().map(|r| r[m]).collect::<Vec<_>>()))
        .collect();
    Ok(CaseResult {
        name: name.into(),
        seeds: seeds.to_vec(),
        runs,
        stats,
        traces,
        statistics_from_s,
        output_rate_hz: inputs.scenario.output_rate_hz,
        comfort,
    })
}

/// One Table 2 check.
#[derive(Clone, Debug, Serialize)]
pub struct Check {
    pub what: String,
    pub pass: bool,
}

/// RMS ±30 %, peaks ±50 % of the paper, B above A on all six, FDP A ≥ 16 h, B ≤ 8 h.
pub fn checks(a: &CaseResult, b: &CaseResult) -> Vec<Check> {
    let mut out = Vec::new();
    for (label, metric, pa, pb) in &TABLE2[..6] {
        let tol = if metric.ends_with("rms") || metric.ends_with("rms_g") {
            RMS_TOLERANCE
        } else {
            PEAK_TOLERANCE
        };
        for (case, paper) in [(a, *pa), (b, *pb)] {
            let r = case.mean(metric) / paper;
            out.push(Check {
                what: format!(
                    "{} {label}: ratio {r:.2} within ±{:.0} %",
                    case.name,
                    tol * 100.0
                ),
                pass: (r - 1.0).abs() <= tol,
            });
        }
        out.push(Check {
            what: format!("B > A for {label}"),
            pass: b.mean(metric) > a.mean(metric),
        });
    }
    let fa = a.mean("fdp_exposure_hours");
    let fb = b.mean("fdp_exposure_hours");
    out.push(Check {
        what: format!("{} FDP {fa:.1} h ≥ {FDP_A_MIN_HOURS} h", a.name),
        pass: fa >= FDP_A_MIN_HOURS,
    });
    out.push(Check {
        what: format!("{} FDP {fb:.1} h ≤ {FDP_B_MAX_HOURS} h", b.name),
        pass: fb <= FDP_B_MAX_HOURS,
    });
    out
}

/// Table 2 beside the paper: mean ± s.d. over the seeds and the ratio ours/paper.
pub fn table(title: &str, a: &CaseResult, b: &CaseResult) -> String {
    let mut s = format!("{title}: seeds {:?}\n", a.seeds);
    s += &format!(
        "  {:<26} {:>16} {:>7} {:>6}   {:>16} {:>7} {:>6}\n",
        "", "case A (ours)", "paper", "ratio", "case B (ours)", "paper", "ratio"
    );
    for (label, metric, pa, pb) in TABLE2 {
        let i = METRICS
            .iter()
            .position(|m| *m == metric)
            .expect("Table 2 metrics are metrics");
        let cell = |c: &CaseResult| format!("{:.3} ± {:.3}", c.stats[i].0, c.stats[i].1);
        s += &format!(
            "  {:<26} {:>16} {:>7.2} {:>6.2}   {:>16} {:>7.2} {:>6.2}\n",
            label,
            cell(a),
            pa,
            a.stats[i].0 / pa,
            cell(b),
            pb,
            b.stats[i].0 / pb
        );
    }
    s
}

/// The overall RMS (m/s², the report's unweighted `rms`) at which a signal with this report's
/// one-third-octave shape, scaled, would just reach an FDP time of `hours` (old ISO 2631
/// curves, bands 1-80 Hz): shows whether an RMS and an FDP time can hold together.
pub fn rms_for_fdp_hours(report: &ComfortReport, hours: f64) -> f64 {
    let worst = report
        .third_octave
        .iter()
        .filter(|b| b.fc_hz >= 1.0 - 1e-9 && b.fc_hz <= 80.0)
        .map(|b| b.rms / fdp_limit_m_s2(hours, b.fc_hz))
        .fold(0.0, f64::max);
    report.rms / worst
}

fn pow2_at_most(n: usize, cap: usize) -> usize {
    let mut p = 4;
    while p * 2 <= n && p * 2 <= cap {
        p *= 2;
    }
    p
}

/// Figs. 3-8 analogues for one case (`tag` = "a" or "b"): bounce displacement at the CG and
/// the driver against time, bounce acceleration PSD at both points (after the fade-in), FDP chart.
pub fn write_figures(dir: &Path, tag: &str, c: &CaseResult) -> Result<Vec<PathBuf>, StudyError> {
    let tr = &c.traces;
    let mm = |v: &[f64]| v.iter().map(|x| x * 1e3).collect::<Vec<_>>();
    let (cg, drv) = (mm(&tr.bounce_m), mm(&tr.driver_disp_m));
    let mut written = Vec::new();
    let p = dir.join(format!("fig-bounce-displacement-{tag}.png"));
    time_history(
        &p,
        &format!("{}: bounce displacement, seed {}", c.name, c.seeds[0]),
        "displacement (mm)",
        &[
            Series {
                label: "at the CG",
                x: &tr.t_s,
                y: &cg,
            },
            Series {
                label: "at the driver",
                x: &tr.t_s,
                y: &drv,
            },
        ],
    )?;
    written.push(p);
    let from = tr
        .t_s
        .iter()
        .position(|&t| t >= c.statistics_from_s - 1e-9)
        .unwrap_or(0);
    let n = tr.t_s.len() - from;
    if n >= 8 {
        let seg = pow2_at_most(n, 4096);
        let fs = c.output_rate_hz;
        let w = |x: &[f64]| {
            welch(&x[from..], fs, seg).map_err(|e| StudyError::Case {
                case: c.name.clone(),
                reason: format!("PSD: {e}"),
            })
        };
        let (pcg, pdrv) = (w(&tr.bounce_acc_m_s2)?, w(&tr.driver_acc_m_s2)?);
        let p = dir.join(format!("fig-bounce-acc-psd-{tag}.png"));
        psd(
            &p,
            &format!("{}: bounce acceleration PSD, seed {}", c.name, c.seeds[0]),
            "PSD ((m/s²)²/Hz)",
            (0.1_f64.max(pcg.df_hz()), 80.0_f64.min(fs / 2.0)),
            &[
                Series {
                    label: "at the CG",
                    x: &pcg.freq_hz,
                    y: &pcg.density,
                },
                Series {
                    label: "at the driver",
                    x: &pdrv.freq_hz,
                    y: &pdrv.density,
                },
            ],
        )?;
        written.push(p);
    }
    if let Some(r) = &c.comfort {
        let fc: Vec<f64> = r.third_octave.iter().map(|b| b.fc_hz).collect();
        let rms: Vec<f64> = r.third_octave.iter().map(|b| b.rms).collect();
        let label = format!("driver, {}", c.name);
        let p = dir.join(format!("fig-fdp-{tag}.png"));
        fdp_chart(
            &p,
            &format!(
                "{}: ISO 2631 fatigue-decreased proficiency, seed {}",
                c.name, c.seeds[0]
            ),
            &[FdpSpectrum {
                label: &label,
                fc_hz: &fc,
                rms_m_s2: &rms,
                exposure_hours: r.fdp_exposure_hours,
                limiting_band_hz: r.fdp_limiting_band_hz,
            }],
        )?;
        written.push(p);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_table_has_b_above_a_except_fdp() {
        // The paper's own Table 2: the stiffer case B is worse on every acceleration.
        for (_, _, a, b) in &TABLE2[..6] {
            assert!(b > a);
        }
        assert!(TABLE2[6].2 > TABLE2[6].3);
        for (_, m, _, _) in TABLE2 {
            assert!(METRICS.contains(&m));
        }
    }

    #[test]
    fn rms_for_fdp_hours_scales_a_tone_onto_the_curve() {
        // A 5 Hz tone of RMS 0.5 m/s²: one band; the 16 h curve is 0.212 m/s² there, so the
        // tone meets 16 h at RMS 0.212 (the band holds nearly all of the tone's power).
        let fs = 200.0;
        let x: Vec<f64> = (0..(60.0 * fs) as usize)
            .map(|i| 0.5 * 2f64.sqrt() * (2.0 * std::f64::consts::PI * 5.0 * i as f64 / fs).sin())
            .collect();
        let r = trackride_comfort::report::vertical_comfort(&x, fs).unwrap();
        let v = rms_for_fdp_hours(&r, 16.0);
        assert!((v - 0.212).abs() < 0.005, "{v}");
        assert!(r.fdp_exposure_hours < 16.0);
    }

    #[test]
    fn segment_is_the_largest_power_of_two_that_fits() {
        assert_eq!(pow2_at_most(10_000, 4096), 4096);
        assert_eq!(pow2_at_most(3000, 4096), 2048);
        assert_eq!(pow2_at_most(5, 4096), 4);
    }
}
