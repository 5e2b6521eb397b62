//! Tuning a law's gains within bounds: minimise the driver's a_w averaged over every case and
//! seed of the study, subject to no more bump-stop contacts in total over the same runs than
//! the passive vehicle, by the bounded Nelder–Mead of `nelder_mead` (derivative-free: the
//! response has stop impacts, lift-off and switching).
//!
//! The constraint is a feasibility rule written as a penalty: an evaluation's objective is
//! `J = ā_w + P · max(0, N_bump − N_bump,passive)` with `P = 1000 m/s²`, far above any a_w a
//! run that does not fail reaches, so every point with more contacts than passive ranks after
//! every point with no more, and among such points fewer excess contacts rank first. A point
//! whose table does not validate, or whose runs fail, scores +∞.

use super::evaluation::{AW, CaseRuns, bump_stop_total, pooled_mean};
use super::study::Tuning;
use crate::nelder_mead::{self, StopReason};

/// The weight of each bump-stop contact above the passive vehicle's, m/s² of a_w.
pub const EXCESS_CONTACT_PENALTY_M_S2: f64 = 1000.0;

/// What the runs at one point of the search gave.
#[derive(Clone, Debug, PartialEq)]
pub struct Evaluation {
    /// The tuned keys' values.
    pub values: Vec<f64>,
    /// The runs, or why the point could not be run (its table does not validate).
    pub cases: Result<Vec<CaseRuns>, String>,
    /// The seed- and case-averaged a_w, m/s² (NaN when a run lacks it).
    pub aw_mean_m_s2: f64,
    /// Bump-stop contacts over every run.
    pub bump_stops: u64,
    /// Runs that failed or gave no a_w.
    pub missing: usize,
}

impl Evaluation {
    /// The evaluation of runs `cases` made at `values`.
    pub fn of(values: &[f64], cases: Result<Vec<CaseRuns>, String>) -> Evaluation {
        let (aw, missing, bumps) = match &cases {
            Ok(c) => {
                let (aw, missing) = pooled_mean(c, AW);
                (aw, missing, bump_stop_total(c))
            }
            Err(_) => (f64::NAN, 0, 0),
        };
        Evaluation {
            values: values.to_vec(),
            cases,
            aw_mean_m_s2: aw,
            bump_stops: bumps,
            missing,
        }
    }

    /// The objective under the feasibility rule against `passive_bump_stops`.
    pub fn objective(&self, passive_bump_stops: u64) -> f64 {
        if self.cases.is_err() || self.missing > 0 || !self.aw_mean_m_s2.is_finite() {
            return f64::INFINITY;
        }
        let excess = self.bump_stops.saturating_sub(passive_bump_stops);
        self.aw_mean_m_s2 + EXCESS_CONTACT_PENALTY_M_S2 * excess as f64
    }

    /// Whether the point keeps to the constraint (and its runs all gave an a_w).
    pub fn feasible(&self, passive_bump_stops: u64) -> bool {
        self.objective(passive_bump_stops).is_finite() && self.bump_stops <= passive_bump_stops
    }

    /// Why the point scores +∞, if it does.
    pub fn note(&self) -> Option<String> {
        match &self.cases {
            Err(e) => Some(format!("not run: {e}")),
            Ok(cases) if self.missing > 0 => {
                let first = cases
                    .iter()
                    .flat_map(|c| &c.runs)
                    .find_map(|r| match &r.values {
                        Err(e) => Some(format!("seed {}: {e}", r.seed)),
                        Ok(_) => r
                            .comfort_note
                            .as_ref()
                            .map(|n| format!("seed {}: no comfort report: {n}", r.seed)),
                    });
                Some(format!(
                    "{} runs without an a_w{}",
                    self.missing,
                    first.map(|f| format!(", e.g. {f}")).unwrap_or_default()
                ))
            }
            Ok(_) => None,
        }
    }
}

/// One evaluation of the search, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct TuningStep {
    pub values: Vec<f64>,
    pub aw_mean_m_s2: f64,
    pub bump_stops: u64,
    pub objective: f64,
    pub note: Option<String>,
}

/// The end of a tuning.
#[derive(Clone, Debug, PartialEq)]
pub struct TuningOutcome {
    /// The best point found and its runs.
    pub best: Evaluation,
    /// The start.
    pub start: Evaluation,
    /// For each key: whether the best value is within 1 % of the interval from a bound.
    pub at_bound: Vec<bool>,
    pub evaluations: usize,
    pub stop: StopReason,
    pub steps: Vec<TuningStep>,
    pub passive_bump_stops: u64,
}

impl TuningOutcome {
    pub fn feasible(&self) -> bool {
        self.best.feasible(self.passive_bump_stops)
    }
}

/// Search `tuning`'s box from its start; `evaluate` gives the runs at the tuned keys'
/// values, `log` is told of each evaluation.
pub fn tune(
    tuning: &Tuning,
    passive_bump_stops: u64,
    evaluate: &mut dyn FnMut(&[f64]) -> Evaluation,
    log: &mut dyn FnMut(&TuningStep),
) -> TuningOutcome {
    let values_at = |x: &[f64]| -> Vec<f64> {
        tuning
            .keys
            .iter()
            .zip(x)
            .map(|(k, &u)| k.value(u))
            .collect()
    };
    let x0: Vec<f64> = tuning.keys.iter().map(|k| k.unit(k.initial)).collect();
    let mut steps = Vec::new();
    let mut best: Option<Evaluation> = None;
    let mut start: Option<Evaluation> = None;
    let min = nelder_mead::minimise(
        |x| {
            // the start is evaluated at its exact values, not through the unit box
            let values = if start.is_none() {
                tuning.keys.iter().map(|k| k.initial).collect()
            } else {
                values_at(x)
            };
            let e = evaluate(&values);
            let j = e.objective(passive_bump_stops);
            let step = TuningStep {
                values,
                aw_mean_m_s2: e.aw_mean_m_s2,
                bump_stops: e.bump_stops,
                objective: j,
                note: e.note(),
            };
            log(&step);
            steps.push(step);
            let better = best
                .as_ref()
                .is_none_or(|b| j < b.objective(passive_bump_stops));
            if start.is_none() {
                start = Some(e.clone());
            }
            if better {
                best = Some(e);
            }
            j
        },
        &x0,
        &tuning.optimizer,
    );
    let best = best.expect("the search evaluates its start");
    let start = start.expect("the search evaluates its start");
    let at_bound = tuning
        .keys
        .iter()
        .zip(&best.values)
        .map(|(k, &v)| !(0.01..=0.99).contains(&k.unit(v)))
        .collect();
    TuningOutcome {
        best,
        start,
        at_bound,
        evaluations: min.evaluations,
        stop: min.stop,
        steps,
        passive_bump_stops,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control_study::evaluation::{AW, BUMP_STOPS, METRICS, Run};
    use crate::control_study::study::TunedKey;
    use crate::nelder_mead::NelderMeadParameters;

    fn evaluation(values: &[f64], aw: f64, bumps: u64) -> Evaluation {
        let mut v = vec![0.0; METRICS.len()];
        v[AW] = aw;
        v[BUMP_STOPS] = bumps as f64;
        Evaluation {
            values: values.to_vec(),
            cases: Ok(vec![CaseRuns {
                runs: vec![Run {
                    seed: 1,
                    values: Ok(v),
                    comfort_note: None,
                }],
            }]),
            aw_mean_m_s2: aw,
            bump_stops: bumps,
            missing: 0,
        }
    }

    fn tuning(initial: f64) -> Tuning {
        Tuning {
            keys: vec![TunedKey {
                key: "c_sky_n_s_per_m",
                min: 1e3,
                max: 1e5,
                log: true,
                initial,
            }],
            optimizer: NelderMeadParameters {
                initial_step: 0.25,
                f_tolerance: 1e-12,
                x_tolerance: 1e-4,
                max_evaluations: 200,
            },
        }
    }

    /// a_w falls with the gain up to 5e4, but above 2e4 the wheels hit the bump stops more
    /// than passive does: the search ends at the largest feasible gain, not at a_w's minimum.
    #[test]
    fn the_search_keeps_to_the_passive_contacts() {
        let model = |c: f64| {
            let aw = 1.0 + (c.ln() - 5e4f64.ln()).powi(2);
            let bumps = if c > 2e4 { 3 + (c / 1e4) as u64 } else { 2 };
            (aw, bumps)
        };
        let mut count = 0;
        let out = tune(
            &tuning(5e3),
            2,
            &mut |v| {
                count += 1;
                let (aw, b) = model(v[0]);
                evaluation(v, aw, b)
            },
            &mut |_| {},
        );
        assert!(out.feasible(), "{out:?}");
        let c = out.best.values[0];
        assert!((c / 2e4 - 1.0).abs() < 0.01, "ends at {c}");
        assert_eq!(
            out.start.values,
            vec![5e3],
            "starts at the given value exactly"
        );
        assert_eq!(out.steps.len(), count);
        assert_eq!(out.evaluations, count);
        // unconstrained, the same search finds a_w's minimum
        let free = tune(
            &tuning(5e3),
            1000,
            &mut |v| evaluation(v, model(v[0]).0, 0),
            &mut |_| {},
        );
        assert!((free.best.values[0] / 5e4 - 1.0).abs() < 0.01, "{free:?}");
        assert!(!free.at_bound[0]);
    }

    #[test]
    fn failed_points_score_infinity_and_say_why() {
        let mut e = evaluation(&[1.0], 1.0, 0);
        assert_eq!(e.objective(0), 1.0);
        e.bump_stops = 2;
        assert_eq!(e.objective(1), 1.0 + EXCESS_CONTACT_PENALTY_M_S2);
        assert!(!e.feasible(1));
        e.cases = Err("control.c_min_n_s_per_m: above c_max".into());
        assert_eq!(e.objective(5), f64::INFINITY);
        assert!(e.note().unwrap().contains("c_min"));
    }
}
