//! Calibration: fit chosen parameters, each within bounds, to target metrics by weighted least
//! squares on log ratios, `J = Σ wᵢ ln²(mᵢ / tᵢ)` with mᵢ the mean over fixed seeds, minimised
//! by Nelder–Mead in the box of the bounds (derivative-free: the response has impacts and
//! lift-off, so it is not smooth).

use crate::error::StudyError;
use crate::inputs::{BaseInputs, Materialised, Reader};
use crate::metrics::{METRICS, collect, mean_std, metric_index};
use crate::nelder_mead::{self, Minimum, NelderMeadParameters, StopReason};
use crate::param_path::ParamPath;
use crate::simulate::{self, Ignore};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The calibration file (`examples/calibration-*.toml`).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CalibrationSpec {
    #[serde(default)]
    pub name: String,
    /// Terrain seeds every evaluation runs over (fixed, so the objective is deterministic).
    pub seeds: Vec<u64>,
    /// Values set in every case before the fitted ones (e.g. a shorter `duration_s`).
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
    #[serde(default)]
    pub optimizer: OptimizerSpec,
    #[serde(rename = "case")]
    pub cases: Vec<CaseSpec>,
    #[serde(rename = "parameter")]
    pub parameters: Vec<FitParameterSpec>,
    #[serde(rename = "target")]
    pub targets: Vec<TargetSpec>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OptimizerSpec {
    #[serde(default = "default_max_evaluations")]
    pub max_evaluations: usize,
    /// Edge of the starting simplex as a fraction of each bound interval.
    #[serde(default = "default_initial_step")]
    pub initial_step: f64,
    /// Stop when every vertex is within this fraction of the bound interval of the best.
    #[serde(default = "default_x_tolerance")]
    pub x_tolerance: f64,
}

fn default_max_evaluations() -> usize {
    120
}
fn default_initial_step() -> f64 {
    0.25
}
fn default_x_tolerance() -> f64 {
    1e-3
}

impl Default for OptimizerSpec {
    fn default() -> Self {
        OptimizerSpec {
            max_evaluations: default_max_evaluations(),
            initial_step: default_initial_step(),
            x_tolerance: default_x_tolerance(),
        }
    }
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CaseSpec {
    pub name: String,
    /// Scenario, relative to the calibration file.
    pub scenario: PathBuf,
    /// Values set in this case only.
    #[serde(default)]
    pub set: BTreeMap<String, toml::Value>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitParameterSpec {
    pub path: String,
    pub min: f64,
    pub max: f64,
    /// Start (default: the geometric or arithmetic middle of the bounds).
    #[serde(default)]
    pub initial: Option<f64>,
    /// Search in ln(value): for scale parameters spanning a wide range.
    #[serde(default)]
    pub log: bool,
    /// Cases it applies to (default: all).
    #[serde(default)]
    pub cases: Option<Vec<String>>,
    /// Why these bounds are plausible (copied into the report).
    #[serde(default)]
    pub reason: String,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TargetSpec {
    pub case: String,
    pub metric: String,
    pub value: f64,
    #[serde(default = "default_weight")]
    pub weight: f64,
}

fn default_weight() -> f64 {
    1.0
}

struct FitParameter {
    path: ParamPath,
    min: f64,
    max: f64,
    log: bool,
    cases: Vec<usize>,
    initial: f64,
    reason: String,
}

impl FitParameter {
    fn value(&self, u: f64) -> f64 {
        if self.log {
            (self.min.ln() + u * (self.max.ln() - self.min.ln())).exp()
        } else {
            self.min + u * (self.max - self.min)
        }
    }
    fn unit(&self, v: f64) -> f64 {
        let u = if self.log {
            (v.ln() - self.min.ln()) / (self.max.ln() - self.min.ln())
        } else {
            (v - self.min) / (self.max - self.min)
        };
        u.clamp(0.0, 1.0)
    }
}

struct Target {
    case: usize,
    metric: usize,
    value: f64,
    weight: f64,
}

struct FitCase<'r> {
    name: String,
    base: BaseInputs<'r>,
    fixed: Vec<(ParamPath, toml::Value)>,
}

/// A validated calibration problem.
pub struct Calibration<'r> {
    pub name: String,
    pub file: PathBuf,
    seeds: Vec<u64>,
    cases: Vec<FitCase<'r>>,
    parameters: Vec<FitParameter>,
    targets: Vec<Target>,
    optimizer: NelderMeadParameters,
}

/// One fitted parameter in the report.
#[derive(Clone, Debug, Serialize)]
pub struct FittedParameter {
    pub path: String,
    pub value: f64,
    pub initial: f64,
    pub min: f64,
    pub max: f64,
    /// True when the fit ended within 1 % of the interval from a bound.
    pub at_bound: bool,
    pub cases: Vec<String>,
    pub reason: String,
}

/// One target in the report: the mean over the seeds and its spread.
#[derive(Clone, Debug, Serialize)]
pub struct TargetResult {
    pub case: String,
    pub metric: String,
    pub target: f64,
    pub achieved: f64,
    pub spread: f64,
    pub ratio: f64,
    pub weight: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct FitReport {
    pub name: String,
    pub seeds: Vec<u64>,
    /// J at the fitted values, evaluated again (equal to the smallest J the simplex found).
    pub objective: f64,
    pub initial_objective: f64,
    pub evaluations: usize,
    pub stop: StopReason,
    pub parameters: Vec<FittedParameter>,
    pub targets: Vec<TargetResult>,
    /// Every metric's mean over the seeds per case at the fitted point.
    pub case_metrics: BTreeMap<String, BTreeMap<String, f64>>,
}

/// The fitted files of one case.
#[derive(Clone, Debug)]
pub struct FittedCase {
    pub name: String,
    pub inputs: Materialised,
}

fn parse_sets(
    file: &Path,
    field: &str,
    set: &BTreeMap<String, toml::Value>,
) -> Result<Vec<(ParamPath, toml::Value)>, StudyError> {
    set.iter()
        .map(|(k, v)| {
            Ok((
                ParamPath::parse(k)
                    .map_err(|r| StudyError::invalid(file, format!("{field}.{k}"), r))?,
                v.clone(),
            ))
        })
        .collect()
}

impl<'r> Calibration<'r> {
    pub fn load(file: &Path, reader: &'r Reader) -> Result<Calibration<'r>, StudyError> {
        let text = reader(file).map_err(|source| StudyError::Read {
            path: file.to_path_buf(),
            source,
        })?;
        let spec: CalibrationSpec = toml::from_str(&text).map_err(|e| StudyError::Parse {
            path: file.to_path_buf(),
            reason: e.to_string(),
        })?;
        Calibration::from_spec(&spec, file, reader)
    }

    pub fn from_spec(
        spec: &CalibrationSpec,
        file: &Path,
        reader: &'r Reader,
    ) -> Result<Calibration<'r>, StudyError> {
        let dir = file.parent().unwrap_or(Path::new(""));
        let bad = |field: String, reason: String| StudyError::invalid(file, field, reason);
        if spec.seeds.is_empty() {
            return Err(bad("seeds".into(), "needs at least one seed".into()));
        }
        if spec.cases.is_empty() || spec.parameters.is_empty() || spec.targets.is_empty() {
            return Err(bad(
                "case".into(),
                "needs at least one [[case]], [[parameter]] and [[target]]".into(),
            ));
        }
        let common = parse_sets(file, "set", &spec.set)?;
        let mut cases = Vec::new();
        for (i, c) in spec.cases.iter().enumerate() {
            if spec.cases[..i].iter().any(|o| o.name == c.name) {
                return Err(bad(
                    format!("case[{i}].name"),
                    format!("`{}` is used twice", c.name),
                ));
            }
            let mut fixed = common.clone();
            fixed.extend(parse_sets(file, &format!("case[{i}].set"), &c.set)?);
            cases.push(FitCase {
                name: c.name.clone(),
                base: BaseInputs::load(&dir.join(&c.scenario), reader)?,
                fixed,
            });
        }
        let case_index = |field: String, name: &str| {
            cases.iter().position(|c| c.name == name).ok_or_else(|| {
                bad(
                    field,
                    format!(
                        "no case `{name}`; the cases are {}",
                        cases
                            .iter()
                            .map(|c| c.name.as_str())
                            .collect::<Vec<_>>()
                            .join(", ")
                    ),
                )
            })
        };
        let mut parameters = Vec::new();
        for (i, p) in spec.parameters.iter().enumerate() {
            let field = |f: &str| format!("parameter[{i}].{f}");
            let path = ParamPath::parse(&p.path).map_err(|r| bad(field("path"), r))?;
            if !(p.min.is_finite() && p.max.is_finite() && p.min < p.max) {
                return Err(bad(
                    field("min"),
                    format!("needs finite min < max, got {} and {}", p.min, p.max),
                ));
            }
            if p.log && p.min <= 0.0 {
                return Err(bad(
                    field("min"),
                    format!("log = true needs min > 0, got {}", p.min),
                ));
            }
            let initial = p.initial.unwrap_or(if p.log {
                (p.min * p.max).sqrt()
            } else {
                0.5 * (p.min + p.max)
            });
            if !(initial >= p.min && initial <= p.max) {
                return Err(bad(
                    field("initial"),
                    format!("{initial} is outside [{}, {}]", p.min, p.max),
                ));
            }
            let applies = match &p.cases {
                Some(names) => names
                    .iter()
                    .map(|n| case_index(field("cases"), n))
                    .collect::<Result<Vec<_>, _>>()?,
                None => (0..cases.len()).collect(),
            };
            parameters.push(FitParameter {
                path,
                min: p.min,
                max: p.max,
                log: p.log,
                cases: applies,
                initial,
                reason: p.reason.clone(),
            });
        }
        let mut targets = Vec::new();
        for (i, t) in spec.targets.iter().enumerate() {
            let field = |f: &str| format!("target[{i}].{f}");
            let case = case_index(field("case"), &t.case)?;
            let metric = metric_index(&t.metric).map_err(|r| bad(field("metric"), r))?;
            if !(t.value.is_finite() && t.value > 0.0) {
                return Err(bad(
                    field("value"),
                    format!("a log-ratio target must be positive, got {}", t.value),
                ));
            }
            if !(t.weight.is_finite() && t.weight >= 0.0) {
                return Err(bad(
                    field("weight"),
                    format!("must be finite and ≥ 0, got {}", t.weight),
                ));
            }
            targets.push(Target {
                case,
                metric,
                value: t.value,
                weight: t.weight,
            });
        }
        let o = &spec.optimizer;
        if !(o.initial_step > 0.0 && o.initial_step <= 1.0) {
            return Err(bad(
                "optimizer.initial_step".into(),
                format!("must be in (0, 1], got {}", o.initial_step),
            ));
        }
        if !(o.x_tolerance > 0.0 && o.x_tolerance < 1.0) {
            return Err(bad(
                "optimizer.x_tolerance".into(),
                format!("must be in (0, 1), got {}", o.x_tolerance),
            ));
        }
        if o.max_evaluations == 0 {
            return Err(bad(
                "optimizer.max_evaluations".into(),
                "must be at least 1".into(),
            ));
        }
        let optimizer = NelderMeadParameters {
            initial_step: o.initial_step,
            f_tolerance: 1e-10,
            x_tolerance: o.x_tolerance,
            max_evaluations: o.max_evaluations,
        };
        let name = if spec.name.is_empty() {
            file.file_stem().map_or_else(
                || "calibration".into(),
                |s| s.to_string_lossy().into_owned(),
            )
        } else {
            spec.name.clone()
        };
        let mut cal = Calibration {
            name,
            file: file.to_path_buf(),
            seeds: spec.seeds.clone(),
            cases,
            parameters,
            targets,
            optimizer,
        };
        // Every case must validate at the start point and at both corners of the box.
        for u in [None, Some(0.0), Some(1.0)] {
            let x: Vec<f64> = cal
                .parameters
                .iter()
                .map(|p| u.unwrap_or_else(|| p.unit(p.initial)))
                .collect();
            cal.materialise(&x)?;
        }
        Ok(cal)
    }

    /// Every case's files at unit-box point `x`.
    fn materialise(&mut self, x: &[f64]) -> Result<Vec<Materialised>, StudyError> {
        let values: Vec<f64> = self
            .parameters
            .iter()
            .zip(x)
            .map(|(p, &u)| p.value(u))
            .collect();
        self.materialise_values(&values)
    }

    /// Every case's files with the parameters at `values`.
    fn materialise_values(&mut self, values: &[f64]) -> Result<Vec<Materialised>, StudyError> {
        let mut out = Vec::new();
        for (ci, case) in self.cases.iter_mut().enumerate() {
            let mut a = case.fixed.clone();
            for (p, v) in self.parameters.iter().zip(values) {
                if p.cases.contains(&ci) {
                    a.push((p.path.clone(), toml::Value::Float(*v)));
                }
            }
            let label = format!(
                "{} at {}",
                case.name,
                self.parameters
                    .iter()
                    .zip(values)
                    .map(|(p, v)| format!("{}={v:.6e}", p.path))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
            out.push(case.base.materialise(&label, &a)?);
        }
        Ok(out)
    }

    /// Mean and spread over the seeds of every metric, per case; Err when a run failed.
    fn evaluate(&self, cases: &[Materialised]) -> Result<Vec<Vec<(f64, f64)>>, String> {
        let jobs: Vec<(usize, u64)> = (0..cases.len())
            .flat_map(|c| self.seeds.iter().map(move |&s| (c, s)))
            .collect();
        let runs: Vec<Result<Vec<f64>, String>> = jobs
            .par_iter()
            .map(|&(c, seed)| {
                simulate::run(&cases[c], seed, &mut Ignore)
                    .map(|o| collect(&o.summary, o.comfort.as_ref()))
                    .map_err(|e| format!("case {} seed {seed}: {e}", self.cases[c].name))
            })
            .collect();
        let runs: Vec<Vec<f64>> = runs.into_iter().collect::<Result<_, _>>()?;
        Ok((0..cases.len())
            .map(|c| {
                let of_case: Vec<&Vec<f64>> = jobs
                    .iter()
                    .zip(&runs)
                    .filter(|((cc, _), _)| *cc == c)
                    .map(|(_, r)| r)
                    .collect();
                (0..METRICS.len())
                    .map(|m| mean_std(&of_case.iter().map(|r| r[m]).collect::<Vec<_>>()))
                    .collect()
            })
            .collect())
    }

    fn objective(&self, stats: &[Vec<(f64, f64)>]) -> f64 {
        self.targets
            .iter()
            .map(|t| {
                let m = stats[t.case][t.metric].0;
                if m.is_finite() && m > 0.0 {
                    t.weight * (m / t.value).ln().powi(2)
                } else {
                    f64::INFINITY
                }
            })
            .sum()
    }

    /// The most objective evaluations the fit makes (one more follows at the fitted point).
    pub fn max_evaluations(&self) -> usize {
        self.optimizer.max_evaluations
    }

    /// Run the fit. `log` receives one line per evaluation (objective and values).
    pub fn run(
        &mut self,
        log: &mut dyn FnMut(&str),
    ) -> Result<(FitReport, Vec<FittedCase>), StudyError> {
        let x0: Vec<f64> = self.parameters.iter().map(|p| p.unit(p.initial)).collect();
        let optimizer = self.optimizer;
        let mut initial_objective = f64::NAN;
        let mut count = 0usize;
        let mut fatal: Option<StudyError> = None;
        let min: Minimum = {
            let this = &mut *self;
            nelder_mead::minimise(
                |x| {
                    count += 1;
                    let values: Vec<String> = this
                        .parameters
                        .iter()
                        .zip(x)
                        .map(|(p, &u)| format!("{}={:.5e}", p.path, p.value(u)))
                        .collect();
                    let cases = match this.materialise(x) {
                        Ok(c) => c,
                        Err(e) => {
                            log(&format!("#{count}: {} invalid: {e}", values.join(" ")));
                            return f64::INFINITY;
                        }
                    };
                    let j = match this.evaluate(&cases) {
                        Ok(stats) => this.objective(&stats),
                        Err(e) => {
                            log(&format!("#{count}: {} failed: {e}", values.join(" ")));
                            f64::INFINITY
                        }
                    };
                    if count == 1 {
                        initial_objective = j;
                        if !j.is_finite() && fatal.is_none() {
                            fatal = Some(StudyError::Case { case: "initial point".into(), reason: "the runs at the initial values fail or give non-positive targets".into() });
                        }
                    }
                    log(&format!("#{count}: J = {j:.6} at {}", values.join(" ")));
                    j
                },
                &x0,
                &optimizer,
            )
        };
        if let Some(e) = fatal {
            return Err(e);
        }
        // the fitted values as the fitted files hold them: in full, so that the files
        // reproduce the fit exactly (J is rough at the scale of a rounding: a few per cent)
        let written: Vec<f64> = self
            .parameters
            .iter()
            .zip(&min.x)
            .map(|(p, &u)| p.value(u))
            .collect();
        let cases = self.materialise_values(&written)?;
        let stats = self.evaluate(&cases).map_err(|reason| StudyError::Case {
            case: "fitted point".into(),
            reason,
        })?;
        let report = FitReport {
            name: self.name.clone(),
            seeds: self.seeds.clone(),
            objective: self.objective(&stats),
            initial_objective,
            evaluations: min.evaluations + 1,
            stop: min.stop,
            parameters: self
                .parameters
                .iter()
                .zip(&min.x)
                .zip(&written)
                .map(|((p, &u), &value)| FittedParameter {
                    path: p.path.to_string(),
                    value,
                    initial: p.initial,
                    min: p.min,
                    max: p.max,
                    at_bound: !(0.01..=0.99).contains(&u),
                    cases: p
                        .cases
                        .iter()
                        .map(|&c| self.cases[c].name.clone())
                        .collect(),
                    reason: p.reason.clone(),
                })
                .collect(),
            targets: self
                .targets
                .iter()
                .map(|t| {
                    let (m, s) = stats[t.case][t.metric];
                    TargetResult {
                        case: self.cases[t.case].name.clone(),
                        metric: METRICS[t.metric].into(),
                        target: t.value,
                        achieved: m,
                        spread: s,
                        ratio: m / t.value,
                        weight: t.weight,
                    }
                })
                .collect(),
            case_metrics: self
                .cases
                .iter()
                .zip(&stats)
                .map(|(c, st)| {
                    (
                        c.name.clone(),
                        METRICS
                            .iter()
                            .zip(st)
                            .map(|(m, (v, _))| (m.to_string(), *v))
                            .collect(),
                    )
                })
                .collect(),
        };
        let fitted = self
            .cases
            .iter()
            .zip(cases)
            .map(|(c, inputs)| FittedCase {
                name: c.name.clone(),
                inputs,
            })
            .collect();
        Ok((report, fitted))
    }
}

impl FitReport {
    /// Plain-text fit report.
    pub fn text(&self) -> String {
        let mut s = format!(
            "calibration {}: J = {:.5} (from {:.5}) after {} evaluations ({:?}), seeds {:?}\n\nparameters\n",
            self.name,
            self.objective,
            self.initial_objective,
            self.evaluations,
            self.stop,
            self.seeds
        );
        for p in &self.parameters {
            s += &format!(
                "  {:<40} {:>12.6e}  (start {:.4e}, bounds [{:.4e}, {:.4e}]{}) cases {}\n",
                p.path,
                p.value,
                p.initial,
                p.min,
                p.max,
                if p.at_bound { ", AT A BOUND" } else { "" },
                p.cases.join(",")
            );
            if !p.reason.is_empty() {
                s += &format!("      bounds: {}\n", p.reason);
            }
        }
        s += "\ntargets                                      target     achieved  (± s.d.)    ratio  weight\n";
        for t in &self.targets {
            s += &format!(
                "  {:<4} {:<34} {:>10.4} {:>12.4} {:>9.4} {:>8.3} {:>7.2}\n",
                t.case, t.metric, t.target, t.achieved, t.spread, t.ratio, t.weight
            );
        }
        s
    }
}

/// The fitted files as TOML text: (vehicle, scenario). The scenario is named `scenario_name`
/// (its own name, so its runs do not land in the base scenario's output directory) and names
/// `vehicle_file`; the vehicle's name says which calibration fitted it.
pub fn fitted_files(
    case: &FittedCase,
    scenario_name: &str,
    calibration: &str,
    vehicle_file: &str,
    header: &str,
) -> Result<(String, String), StudyError> {
    let mut scenario = case.inputs.scenario_toml.clone();
    scenario.insert("name".into(), toml::Value::String(scenario_name.into()));
    scenario.insert("vehicle".into(), toml::Value::String(vehicle_file.into()));
    let mut vehicle = case.inputs.vehicle_toml.clone();
    let base_name = vehicle
        .get("name")
        .and_then(toml::Value::as_str)
        .unwrap_or("vehicle")
        .to_string();
    vehicle.insert(
        "name".into(),
        toml::Value::String(format!("{base_name}, fitted by {calibration}")),
    );
    let ser = |t: &toml::Table| {
        toml::to_string(t).map_err(|e| StudyError::Case {
            case: case.name.clone(),
            reason: e.to_string(),
        })
    };
    Ok((
        format!("{header}{}", ser(&vehicle)?),
        format!("{header}{}", ser(&scenario)?),
    ))
}
