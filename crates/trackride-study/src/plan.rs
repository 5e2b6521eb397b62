//! A study expanded into cases and checked in full before anything runs: every case's files
//! are materialised and validated, so a bad path, value or range fails at once.

use crate::error::StudyError;
use crate::inputs::{BaseInputs, Materialised, Reader};
use crate::metrics::{METRICS, metric_index};
use crate::param_path::ParamPath;
use crate::study_spec::{Combine, ParameterSpec, StudySpec};
use std::path::{Path, PathBuf};

/// Metrics charted when the study names none: Table 2 and the FDP time.
pub const DEFAULT_CHARTS: &[&str] = &[
    "driver_acc_peak_g",
    "driver_acc_rms_g",
    "pitch_acc_peak",
    "pitch_acc_rms",
    "roll_acc_peak",
    "roll_acc_rms",
    "fdp_exposure_hours",
];

/// Most runs (cases × seeds) a study may have unless the caller raises the limit (the
/// command's `--max-runs`): every case is built and validated before anything runs, so a
/// runaway range would take gigabytes before the first run.
pub const DEFAULT_MAX_RUNS: u64 = 10_000;

/// One value a parameter takes.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    pub label: String,
    pub value: toml::Value,
    /// Position on a chart's x axis: the number itself, or the level's index for
    /// strings, lists and named sets.
    pub x: f64,
}

#[derive(Clone, Debug)]
pub struct Parameter {
    pub name: String,
    pub path: ParamPath,
    pub levels: Vec<Level>,
    /// True when `x` is the value (numbers), false when it is the level's index.
    pub numeric: bool,
    /// A log-spaced range: charts use a log x axis.
    pub log_scale: bool,
}

/// One combination of levels (index per parameter), its key and its validated files.
#[derive(Clone, Debug)]
pub struct Case {
    pub index: usize,
    pub levels: Vec<usize>,
    /// `name=label; …`, unique in the study; with the seed it keys a result row.
    pub key: String,
    /// `Materialised::fingerprint` of `inputs`.
    pub fingerprint: String,
    pub inputs: Materialised,
}

/// A validated study: parameters, cases, seeds and the charted metrics.
#[derive(Clone, Debug)]
pub struct Study {
    pub name: String,
    pub file: PathBuf,
    pub scenario_path: PathBuf,
    pub combine: Combine,
    pub parameters: Vec<Parameter>,
    pub cases: Vec<Case>,
    pub seeds: Vec<u64>,
    pub charts: Vec<usize>,
}

fn label_of(v: &toml::Value) -> String {
    match v {
        toml::Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

fn parameter(file: &Path, i: usize, p: &ParameterSpec) -> Result<Parameter, StudyError> {
    let field = |f: &str| format!("parameter[{i}].{f}");
    let path =
        ParamPath::parse(&p.path).map_err(|r| StudyError::invalid(file, field("path"), r))?;
    let given = [p.values.is_some(), p.range.is_some(), p.sets.is_some()]
        .iter()
        .filter(|b| **b)
        .count();
    if given != 1 {
        return Err(StudyError::invalid(
            file,
            field("values"),
            format!("give exactly one of values, range, sets (got {given})"),
        ));
    }
    let mut numeric = true;
    let levels: Vec<Level> = if let Some(values) = &p.values {
        numeric = values.iter().all(|v| v.is_float() || v.is_integer());
        values
            .iter()
            .enumerate()
            .map(|(k, v)| Level {
                label: label_of(v),
                value: v.clone(),
                x: v.as_float()
                    .or_else(|| v.as_integer().map(|n| n as f64))
                    .unwrap_or(k as f64),
            })
            .collect()
    } else if let Some(range) = &p.range {
        let values = range
            .values()
            .map_err(|r| StudyError::invalid(file, field("range"), r))?;
        values
            .into_iter()
            .map(|x| Level {
                label: format!("{x}"),
                value: toml::Value::Float(x),
                x,
            })
            .collect()
    } else {
        numeric = false;
        let sets = p.sets.as_deref().unwrap_or_default();
        for (k, s) in sets.iter().enumerate() {
            if s.label.trim().is_empty() || sets[..k].iter().any(|o| o.label == s.label) {
                return Err(StudyError::invalid(
                    file,
                    field(&format!("sets[{k}].label")),
                    format!("labels must be non-empty and distinct, got {:?}", s.label),
                ));
            }
        }
        sets.iter()
            .enumerate()
            .map(|(k, s)| Level {
                label: s.label.clone(),
                value: s.value.clone(),
                x: k as f64,
            })
            .collect()
    };
    if levels.is_empty() {
        return Err(StudyError::invalid(
            file,
            field("values"),
            "empty: a parameter needs at least one value",
        ));
    }
    for (k, l) in levels.iter().enumerate() {
        if levels[..k].iter().any(|o| o.label == l.label) {
            return Err(StudyError::invalid(
                file,
                field("values"),
                format!("the value {} appears twice", l.label),
            ));
        }
    }
    Ok(Parameter {
        name: p.name.clone().unwrap_or_else(|| path.to_string()),
        path,
        levels,
        numeric,
        log_scale: p.range.is_some_and(|r| r.log),
    })
}

/// Level indices of every case: row-major cartesian product (the last parameter fastest), or zipped.
fn combinations(parameters: &[Parameter], combine: Combine) -> Vec<Vec<usize>> {
    match combine {
        Combine::Zip => {
            let n = parameters.first().map_or(1, |p| p.levels.len());
            (0..n).map(|k| vec![k; parameters.len()]).collect()
        }
        Combine::Cartesian => parameters.iter().fold(vec![Vec::new()], |acc, p| {
            acc.iter()
                .flat_map(|prefix| {
                    (0..p.levels.len()).map(move |k| [prefix.as_slice(), &[k]].concat())
                })
                .collect()
        }),
    }
}

/// Runs the study file asks for, counted before anything is expanded: (cases, seeds, runs),
/// saturating.
fn planned_runs(spec: &StudySpec) -> (u128, u128, u128) {
    let levels = |p: &ParameterSpec| -> u128 {
        if let Some(v) = &p.values {
            v.len() as u128
        } else if let Some(r) = &p.range {
            r.steps as u128
        } else {
            p.sets.as_ref().map_or(1, |s| s.len() as u128)
        }
    };
    let cases = match spec.combine {
        Combine::Zip => spec.parameters.iter().map(levels).max().unwrap_or(1),
        Combine::Cartesian => spec
            .parameters
            .iter()
            .fold(1u128, |n, p| n.saturating_mul(levels(p))),
    };
    let seeds = match (&spec.seeds, spec.seed_count) {
        (Some(s), _) => s.len() as u128,
        (None, Some(n)) => u128::from(n),
        (None, None) => 1,
    };
    (cases, seeds, cases.saturating_mul(seeds))
}

impl Study {
    /// Parse, expand and validate `study_file` with at most `DEFAULT_MAX_RUNS` runs. Nothing
    /// runs; every error is found here.
    pub fn load(study_file: &Path, reader: &Reader) -> Result<Study, StudyError> {
        Study::load_with_limit(study_file, reader, DEFAULT_MAX_RUNS)
    }

    /// As `load`, refusing a study of more than `max_runs` runs (cases × seeds) before it is
    /// expanded.
    pub fn load_with_limit(
        study_file: &Path,
        reader: &Reader,
        max_runs: u64,
    ) -> Result<Study, StudyError> {
        let text = reader(study_file).map_err(|source| StudyError::Read {
            path: study_file.to_path_buf(),
            source,
        })?;
        let spec: StudySpec = toml::from_str(&text).map_err(|e| StudyError::Parse {
            path: study_file.to_path_buf(),
            reason: e.to_string(),
        })?;
        let dir = study_file.parent().unwrap_or(Path::new(""));
        Study::from_spec(
            &spec,
            study_file,
            &dir.join(&spec.scenario),
            reader,
            max_runs,
        )
    }

    pub fn from_spec(
        spec: &StudySpec,
        file: &Path,
        scenario_path: &Path,
        reader: &Reader,
        max_runs: u64,
    ) -> Result<Study, StudyError> {
        trackride_scenario::spec::check_name(&spec.name)
            .map_err(|e| StudyError::invalid(file, "name", e.reason))?;
        let (cases, seeds, runs) = planned_runs(spec);
        if runs > u128::from(max_runs) {
            return Err(StudyError::invalid(
                file,
                "parameter",
                format!(
                    "the study asks for {cases} cases × {seeds} seeds = {runs} runs, over the \
                     limit of {max_runs}: narrow it, or raise the limit (--max-runs)"
                ),
            ));
        }
        let parameters: Vec<Parameter> = spec
            .parameters
            .iter()
            .enumerate()
            .map(|(i, p)| parameter(file, i, p))
            .collect::<Result<_, _>>()?;
        for (i, p) in parameters.iter().enumerate() {
            if let Some(j) = parameters[..i].iter().position(|o| o.path == p.path) {
                return Err(StudyError::invalid(
                    file,
                    format!("parameter[{i}].path"),
                    format!("`{}` is already varied by parameter[{j}]", p.path),
                ));
            }
            if parameters[..i].iter().any(|o| o.name == p.name) {
                return Err(StudyError::invalid(
                    file,
                    format!("parameter[{i}].name"),
                    format!("the name `{}` is used twice", p.name),
                ));
            }
        }
        if spec.combine == Combine::Zip
            && let Some(bad) = parameters
                .iter()
                .position(|p| p.levels.len() != parameters[0].levels.len())
        {
            return Err(StudyError::invalid(
                file,
                format!("parameter[{bad}]"),
                format!(
                    "combine = \"zip\" needs equal counts: {} has {} values, {} has {}",
                    parameters[0].name,
                    parameters[0].levels.len(),
                    parameters[bad].name,
                    parameters[bad].levels.len()
                ),
            ));
        }
        let seeds = match (&spec.seeds, spec.seed_count) {
            (Some(_), Some(_)) => {
                return Err(StudyError::invalid(
                    file,
                    "seed_count",
                    "give seeds or seed_count, not both",
                ));
            }
            (Some(s), None) => s.clone(),
            (None, Some(n)) => (1..=n).collect(),
            (None, None) => Vec::new(),
        };
        for (k, s) in seeds.iter().enumerate() {
            if seeds[..k].contains(s) {
                return Err(StudyError::invalid(
                    file,
                    "seeds",
                    format!("seed {s} appears twice"),
                ));
            }
        }
        let charts = match &spec.charts {
            Some(names) => names
                .iter()
                .map(|n| metric_index(n).map_err(|r| StudyError::invalid(file, "charts", r)))
                .collect::<Result<_, _>>()?,
            None => DEFAULT_CHARTS
                .iter()
                .map(|n| {
                    METRICS
                        .iter()
                        .position(|m| m == n)
                        .expect("default charts are metrics")
                })
                .collect(),
        };

        let mut base = BaseInputs::load(scenario_path, reader)?;
        let mut cases = Vec::new();
        for (index, levels) in combinations(&parameters, spec.combine)
            .into_iter()
            .enumerate()
        {
            let key = parameters
                .iter()
                .zip(&levels)
                .map(|(p, &k)| format!("{}={}", p.name, p.levels[k].label))
                .collect::<Vec<_>>()
                .join("; ");
            let assignments: Vec<_> = parameters
                .iter()
                .zip(&levels)
                .map(|(p, &k)| (p.path.clone(), p.levels[k].value.clone()))
                .collect();
            let label = if key.is_empty() {
                "base".to_string()
            } else {
                key.clone()
            };
            let inputs = base.materialise(&label, &assignments)?;
            cases.push(Case {
                index,
                levels,
                key,
                fingerprint: inputs.fingerprint(),
                inputs,
            });
        }
        let seeds = if seeds.is_empty() {
            vec![cases[0].inputs.scenario.terrain.seed]
        } else {
            seeds
        };
        let name = if spec.name.is_empty() {
            file.file_stem()
                .map_or_else(|| "study".into(), |s| s.to_string_lossy().into_owned())
        } else {
            spec.name.clone()
        };
        Ok(Study {
            name,
            file: file.to_path_buf(),
            scenario_path: scenario_path.to_path_buf(),
            combine: spec.combine,
            parameters,
            cases,
            seeds,
            charts,
        })
    }

    /// Runs in the study: cases × seeds.
    pub fn run_count(&self) -> usize {
        self.cases.len() * self.seeds.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(name: &str, n: usize) -> Parameter {
        Parameter {
            name: name.into(),
            path: ParamPath::parse("speed_kmh").unwrap(),
            levels: (0..n)
                .map(|k| Level {
                    label: k.to_string(),
                    value: toml::Value::Integer(k as i64),
                    x: k as f64,
                })
                .collect(),
            numeric: true,
            log_scale: false,
        }
    }

    #[test]
    fn cartesian_is_row_major_and_zip_pairs() {
        let ps = [p("a", 2), p("b", 3)];
        let c = combinations(&ps, Combine::Cartesian);
        assert_eq!(
            c,
            vec![
                vec![0, 0],
                vec![0, 1],
                vec![0, 2],
                vec![1, 0],
                vec![1, 1],
                vec![1, 2]
            ]
        );
        let ps = [p("a", 3), p("b", 3)];
        assert_eq!(
            combinations(&ps, Combine::Zip),
            vec![vec![0, 0], vec![1, 1], vec![2, 2]]
        );
        assert_eq!(
            combinations(&[], Combine::Cartesian),
            vec![Vec::<usize>::new()]
        );
    }
}
