//! The control study (`trackride control-study STUDY.toml`): the passive vehicle against each
//! control law of MODEL.md §10 over speeds, ISO 8608 road classes and terrain seeds, with
//! optional tuning of a law's gains within bounds (`tuning`), and its table, charts and
//! tuned `[control]` tables (docs/CONTROL.md).
//!
//! - [`spec`]: the study file; [`study`]: its validation, before anything runs.
//! - [`evaluation`]: the compared quantities and the parallel runs.
//! - [`tuning`]: the constrained Nelder–Mead search.
//! - [`table`]: per law × road × speed, seed means and spreads and their ratio to passive.
//! - [`charts`], [`output`]: the files.

pub mod charts;
pub mod evaluation;
pub mod output;
pub mod spec;
pub mod study;
pub mod table;
pub mod tuning;

pub use spec::ControlStudySpec;
pub use study::{ControlStudy, DEFAULT_MAX_RUNS};

use crate::error::StudyError;
use evaluation::{CaseRuns, bump_stop_total, run_cases};
use study::{StudyLaw, tuned_label};
use trackride_scenario::control::LawKind;
use tuning::{Evaluation, TuningOutcome, TuningStep, tune};

/// What a running study tells its caller (from worker threads, hence `Sync`).
#[derive(Clone, Copy, Debug)]
pub enum Progress<'a> {
    /// A run finished: what it was and its a_w.
    Run(&'a str),
    /// A tuning evaluation finished: the law, the values and the objective.
    Evaluation(&'a str),
}

/// One row group of the results: a law (or a tuned law) at every case.
#[derive(Clone, Debug, PartialEq)]
pub struct LawResult {
    pub label: String,
    pub kind: LawKind,
    /// The `[control]` table its runs used.
    pub control: toml::Table,
    /// For a tuned law: the label of the law it was tuned from.
    pub tuned_from: Option<String>,
    pub ignored_keys: Vec<&'static str>,
    /// Per case (`ControlStudy::cases` order).
    pub cases: Vec<CaseRuns>,
}

/// A finished tuning and the law it tuned.
#[derive(Clone, Debug, PartialEq)]
pub struct TuningResult {
    pub label: String,
    pub kind: LawKind,
    pub keys: Vec<study::TunedKey>,
    pub outcome: TuningOutcome,
}

/// Everything a finished control study gives.
#[derive(Clone, Debug, PartialEq)]
pub struct ControlStudyResults {
    pub name: String,
    pub study_file: std::path::PathBuf,
    pub scenario: std::path::PathBuf,
    pub vehicle: std::path::PathBuf,
    pub vehicle_name: String,
    pub speeds_kmh: Vec<f64>,
    /// Class letters.
    pub roads: Vec<String>,
    pub seeds: Vec<u64>,
    pub set: std::collections::BTreeMap<String, toml::Value>,
    /// The passive vehicle first, then each law, a tuned law right after the law it tunes.
    pub laws: Vec<LawResult>,
    pub tunings: Vec<TuningResult>,
    /// Runs that failed, and laws whose tables hold keys they do not use, or whose tuning ends
    /// with more bump-stop contacts than passive.
    pub warnings: Vec<String>,
}

impl ControlStudy<'_> {
    /// The runs of `law_table` at every case over every seed, or why the table cannot be run.
    fn runs_of(
        &mut self,
        control: &toml::Table,
        label: &str,
        progress: &(dyn Fn(Progress<'_>) + Sync),
    ) -> Result<Vec<CaseRuns>, StudyError> {
        let cases = self
            .cases()
            .into_iter()
            .map(|c| {
                Ok((
                    self.case_label(label, c),
                    self.materialise(control, c, label)?,
                ))
            })
            .collect::<Result<Vec<_>, StudyError>>()?;
        Ok(run_cases(&cases, &self.seeds, &|line| {
            progress(Progress::Run(line))
        }))
    }

    /// The evaluation of `law` with its tuned keys at `values`.
    fn evaluate(
        &mut self,
        law: &StudyLaw,
        values: &[f64],
        progress: &(dyn Fn(Progress<'_>) + Sync),
    ) -> Evaluation {
        let label = tuned_label(&law.label);
        let cases = self
            .runs_of(&law.table_with(values), &label, progress)
            .map_err(|e| e.to_string());
        Evaluation::of(values, cases)
    }

    /// Run the study: the passive vehicle, each law, each tuning.
    pub fn run(
        &mut self,
        progress: &(dyn Fn(Progress<'_>) + Sync),
    ) -> Result<ControlStudyResults, StudyError> {
        let mut warnings = Vec::new();
        let passive_law = self.laws[0].clone();
        let passive = self.runs_of(&passive_law.control, &passive_law.label, progress)?;
        // the baseline must be whole: every run done, with its comfort report
        for (c, case) in self.cases().into_iter().zip(&passive) {
            for r in &case.runs {
                let why = match (&r.values, &r.comfort_note) {
                    (Err(e), _) => Some(format!("the run failed: {e}")),
                    (Ok(_), Some(note)) => Some(format!(
                        "its record gives no ride-comfort report ({note}): lengthen duration_s"
                    )),
                    _ => None,
                };
                if let Some(why) = why {
                    return Err(StudyError::Case {
                        case: format!("{}, seed {}", self.case_label("passive", c), r.seed),
                        reason: format!("{why}; every comparison needs the passive run"),
                    });
                }
            }
        }
        let passive_bumps = bump_stop_total(&passive);
        let mut laws = vec![LawResult {
            label: passive_law.label.clone(),
            kind: LawKind::Passive,
            control: passive_law.control.clone(),
            tuned_from: None,
            ignored_keys: passive_law.ignored_keys.clone(),
            cases: passive,
        }];
        let mut tunings = Vec::new();
        for li in 1..self.laws.len() {
            let law = self.laws[li].clone();
            if !law.ignored_keys.is_empty() {
                warnings.push(format!(
                    "{}: the law `{}` does not use {}",
                    law.label,
                    law.kind.name(),
                    law.ignored_keys.join(", ")
                ));
            }
            let given = self.runs_of(&law.control, &law.label, progress)?;
            laws.push(LawResult {
                label: law.label.clone(),
                kind: law.kind,
                control: law.control.clone(),
                tuned_from: None,
                ignored_keys: law.ignored_keys.clone(),
                cases: given.clone(),
            });
            let Some(tuning) = law.tuning.clone() else {
                continue;
            };
            // the start is the given table when it holds every tuned key: its runs are done
            let start: Vec<f64> = tuning.keys.iter().map(|k| k.initial).collect();
            let mut cache: Vec<Evaluation> = Vec::new();
            if law.table_with(&start) == law.control {
                cache.push(Evaluation::of(&start, Ok(given)));
            }
            let label = law.label.clone();
            let outcome = tune(
                &tuning,
                passive_bumps,
                &mut |values| {
                    if let Some(e) = cache.iter().find(|e| e.values == values) {
                        return e.clone();
                    }
                    let e = self.evaluate(&law, values, progress);
                    cache.push(e.clone());
                    e
                },
                &mut |step: &TuningStep| {
                    progress(Progress::Evaluation(&step_line(&label, &tuning, step)))
                },
            );
            let Ok(best_cases) = outcome.best.cases.clone() else {
                return Err(StudyError::Case {
                    case: format!("{} tuning", law.label),
                    reason: outcome.best.note().unwrap_or_default(),
                });
            };
            if !outcome.best.objective(passive_bumps).is_finite() {
                return Err(StudyError::Case {
                    case: format!("{} tuning", law.label),
                    reason: format!(
                        "no point of the search could be evaluated: {}",
                        outcome.best.note().unwrap_or_default()
                    ),
                });
            }
            if !outcome.feasible() {
                warnings.push(format!(
                    "{}: no point the tuning tried keeps to the passive vehicle's {} bump-stop \
                     contacts; the best has {}",
                    tuned_label(&law.label),
                    passive_bumps,
                    outcome.best.bump_stops
                ));
            }
            laws.push(LawResult {
                label: tuned_label(&law.label),
                kind: law.kind,
                control: law.table_with(&outcome.best.values),
                tuned_from: Some(law.label.clone()),
                ignored_keys: law.ignored_keys.clone(),
                cases: best_cases,
            });
            tunings.push(TuningResult {
                label: law.label.clone(),
                kind: law.kind,
                keys: tuning.keys.clone(),
                outcome,
            });
        }
        let cases = self.cases();
        for l in &laws {
            for (c, case) in cases.iter().zip(&l.cases) {
                for r in &case.runs {
                    if let Err(e) = &r.values {
                        warnings.push(format!(
                            "{}, seed {}: failed: {e}",
                            self.case_label(&l.label, *c),
                            r.seed
                        ));
                    }
                }
            }
        }
        Ok(ControlStudyResults {
            name: self.name.clone(),
            study_file: self.file.clone(),
            scenario: self.scenario_path.clone(),
            vehicle: self.vehicle_path.clone(),
            vehicle_name: self.vehicle_name.clone(),
            speeds_kmh: self.speeds_kmh.clone(),
            roads: self.roads.iter().map(|r| r.label()).collect(),
            seeds: self.seeds.clone(),
            set: self.set.clone(),
            laws,
            tunings,
            warnings,
        })
    }
}

/// "skyhook: c_sky_n_s_per_m = 6.0000e4: a_w 0.8123 m/s², 12 bump-stop contacts, J = 0.8123".
fn step_line(label: &str, tuning: &study::Tuning, step: &TuningStep) -> String {
    let values: Vec<String> = tuning
        .keys
        .iter()
        .zip(&step.values)
        .map(|(k, v)| format!("{} = {v:.4e}", k.key))
        .collect();
    match &step.note {
        Some(note) => format!("{label}: {}: {note}", values.join(", ")),
        None => format!(
            "{label}: {}: a_w {:.4} m/s², {} bump-stop contacts, J = {:.4}",
            values.join(", "),
            step.aw_mean_m_s2,
            step.bump_stops,
            step.objective
        ),
    }
}
