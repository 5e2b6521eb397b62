//! A control-study file checked in full before anything runs: the base scenario with the
//! study's values at every road × speed, each law's `[control]` table validated and its
//! controller built on the vehicle (station names, the LQR design), each tuning's bounds
//! checked at its start and at both corners of its box, and the work bounded.

use super::spec::{ControlStudySpec, LawSpec, TuneSpec};
use crate::error::StudyError;
use crate::inputs::{BaseInputs, Materialised, Reader};
use crate::key_suggestion::{did_you_mean, toml_error};
use crate::nelder_mead::NelderMeadParameters;
use crate::param_path::ParamPath;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use trackride_scenario::ScenarioRun;
use trackride_scenario::control::{ControlSpec, LawKind};
use trackride_terrain::iso8608::Iso8608Class;

/// Most runs a control study may make unless the caller raises the limit (the command's
/// `--max-runs`), counting every tuning evaluation at its budget.
pub const DEFAULT_MAX_RUNS: u64 = crate::plan::DEFAULT_MAX_RUNS;

/// Most evaluations one tuning may have.
pub const MAX_EVALUATIONS: usize = 1000;

/// Keys a tuning may vary: the laws' gains. The damper's or actuator's limits and response
/// (`force_max_n`, `lag_s`, `update_rate_hz`) describe the hardware and stay as given.
const TUNABLE: &[&str] = &[
    "c_sky_n_s_per_m",
    "c_ground_n_s_per_m",
    "hybrid_sigma",
    "c_min_n_s_per_m",
    "c_max_n_s_per_m",
    "lqr_weight_driver_acc",
    "lqr_weight_travel",
    "lqr_weight_force",
];

/// A road of the study: an ISO 8608 class.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Road {
    pub class: Iso8608Class,
}

impl Road {
    /// The class letter, "D".
    pub fn label(&self) -> String {
        let index = Iso8608Class::ALL
            .iter()
            .position(|c| *c == self.class)
            .expect("every class is in ALL");
        char::from(b'A' + index as u8).to_string()
    }
}

/// One tuned key and its bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct TunedKey {
    pub key: &'static str,
    pub min: f64,
    pub max: f64,
    pub log: bool,
    pub initial: f64,
}

impl TunedKey {
    /// The value at `u` in [0, 1] (geometric with `log`).
    pub fn value(&self, u: f64) -> f64 {
        if self.log {
            (self.min.ln() + u * (self.max.ln() - self.min.ln())).exp()
        } else {
            self.min + u * (self.max - self.min)
        }
    }

    /// Where `v` lies in the unit interval of the bounds.
    pub fn unit(&self, v: f64) -> f64 {
        let u = if self.log {
            (v.ln() - self.min.ln()) / (self.max.ln() - self.min.ln())
        } else {
            (v - self.min) / (self.max - self.min)
        };
        u.clamp(0.0, 1.0)
    }
}

/// A law's tuning: the keys, their bounds and the search settings.
#[derive(Clone, Debug, PartialEq)]
pub struct Tuning {
    pub keys: Vec<TunedKey>,
    pub optimizer: NelderMeadParameters,
}

impl Tuning {
    /// Most objective evaluations the search can make: its budget, plus the last step's
    /// (a shrink evaluates every vertex but the best).
    pub fn evaluation_bound(&self) -> usize {
        self.optimizer.max_evaluations + self.keys.len() + 2
    }
}

/// One law of the study.
#[derive(Clone, Debug, PartialEq)]
pub struct StudyLaw {
    pub label: String,
    /// The law's place in the file's `[[law]]` list (None: the passive baseline, not listed).
    pub entry: Option<usize>,
    pub kind: LawKind,
    /// The `[control]` table as given (`law` included).
    pub control: toml::Table,
    /// Keys of the table that the law does not use.
    pub ignored_keys: Vec<&'static str>,
    pub tuning: Option<Tuning>,
}

impl StudyLaw {
    /// The control table with `values` of the tuned keys set.
    pub fn table_with(&self, values: &[f64]) -> toml::Table {
        let mut t = self.control.clone();
        if let Some(tuning) = &self.tuning {
            for (k, v) in tuning.keys.iter().zip(values) {
                t.insert(k.key.to_string(), toml::Value::Float(*v));
            }
        }
        t
    }
}

/// A validated control study, ready to run.
pub struct ControlStudy<'r> {
    pub name: String,
    pub file: PathBuf,
    pub scenario_path: PathBuf,
    pub vehicle_path: PathBuf,
    pub vehicle_name: String,
    pub speeds_kmh: Vec<f64>,
    pub roads: Vec<Road>,
    pub seeds: Vec<u64>,
    /// `set` as written.
    pub set: BTreeMap<String, toml::Value>,
    set_paths: Vec<(ParamPath, toml::Value)>,
    /// The passive vehicle first, then the listed laws in order.
    pub laws: Vec<StudyLaw>,
    base: BaseInputs<'r>,
}

/// A (road, speed) pair, by index; cases run road by road, speeds in the order given.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CaseIndex {
    pub road: usize,
    pub speed: usize,
}

fn validate_label(file: &Path, field: &str, label: &str) -> Result<(), StudyError> {
    let plain = !label.is_empty()
        && label.len() <= 64
        && label
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_' || c == '.')
        && !label.starts_with('.');
    if plain {
        Ok(())
    } else {
        Err(StudyError::invalid(
            file,
            field,
            format!(
                "{label:?} names files (tuned-<label>.toml): use letters, digits, '-', '_' or \
                 '.', not starting with '.', at most 64 characters"
            ),
        ))
    }
}

/// The `[control]` table of a law checked on its own: the law named, every key known and in
/// its range, the keys it needs present.
fn check_control(
    file: &Path,
    field: &str,
    table: &toml::Table,
) -> Result<(LawKind, Vec<&'static str>), StudyError> {
    if !table.contains_key("law") {
        return Err(StudyError::invalid(
            file,
            format!("{field}.law"),
            "missing: name the law (passive, skyhook, groundhook, hybrid, on-off-skyhook, \
             active-skyhook or lqr)",
        ));
    }
    let spec: ControlSpec =
        toml::Value::Table(table.clone())
            .try_into()
            .map_err(|e: toml::de::Error| {
                let message = e.message().to_string();
                let field = if message.starts_with("unknown variant") {
                    format!("{field}.law")
                } else {
                    field.to_string()
                };
                StudyError::invalid(file, field, format!("{message}{}", did_you_mean(&message)))
            })?;
    let control = spec.validate().map_err(|e| {
        let key = e.key.strip_prefix("control.").unwrap_or(&e.key);
        StudyError::invalid(file, format!("{field}.{key}"), e.reason)
    })?;
    Ok((control.law, control.ignored_keys))
}

fn check_tuning(
    file: &Path,
    field: &str,
    kind: LawKind,
    control: &toml::Table,
    tune: &TuneSpec,
) -> Result<Tuning, StudyError> {
    let bad = |f: String, reason: String| StudyError::invalid(file, f, reason);
    if kind == LawKind::Passive {
        return Err(bad(
            field.to_string(),
            "the passive vehicle has no gains to tune".into(),
        ));
    }
    if tune.parameters.is_empty() {
        return Err(bad(
            format!("{field}.parameter"),
            "empty: name at least one key to tune ([[law.tune.parameter]])".into(),
        ));
    }
    if tune.max_evaluations == 0 || tune.max_evaluations > MAX_EVALUATIONS {
        return Err(bad(
            format!("{field}.max_evaluations"),
            format!(
                "must be 1 to {MAX_EVALUATIONS}, got {}",
                tune.max_evaluations
            ),
        ));
    }
    if !(tune.initial_step > 0.0 && tune.initial_step <= 1.0) {
        return Err(bad(
            format!("{field}.initial_step"),
            format!("must be in (0, 1], got {}", tune.initial_step),
        ));
    }
    if !(tune.x_tolerance > 0.0 && tune.x_tolerance < 1.0) {
        return Err(bad(
            format!("{field}.x_tolerance"),
            format!("must be in (0, 1), got {}", tune.x_tolerance),
        ));
    }
    let mut keys = Vec::new();
    for (j, p) in tune.parameters.iter().enumerate() {
        let pf = |f: &str| format!("{field}.parameter[{j}].{f}");
        let Some(&key) = TUNABLE.iter().find(|k| **k == p.key) else {
            let reason = if kind.keys().contains(&p.key.as_str()) {
                format!(
                    "`{}` describes the damper or actuator, not a gain of the law: set it in \
                     the law's control table; the gains are {}",
                    p.key,
                    TUNABLE.join(", ")
                )
            } else {
                format!(
                    "`{}` is not a gain; the gains are {}",
                    p.key,
                    TUNABLE.join(", ")
                )
            };
            return Err(bad(pf("key"), reason));
        };
        if !kind.keys().contains(&key) {
            let gains: Vec<&str> = kind
                .keys()
                .iter()
                .copied()
                .filter(|k| TUNABLE.contains(k))
                .collect();
            return Err(bad(
                pf("key"),
                format!(
                    "the law `{}` does not take `{key}`; its gains are {}",
                    kind.name(),
                    gains.join(", ")
                ),
            ));
        }
        if keys.iter().any(|k: &TunedKey| k.key == key) {
            return Err(bad(pf("key"), format!("`{key}` is tuned twice")));
        }
        if !(p.min.is_finite() && p.max.is_finite() && p.min < p.max) {
            return Err(bad(
                pf("min"),
                format!("needs finite min < max, got {} and {}", p.min, p.max),
            ));
        }
        if p.log && p.min <= 0.0 {
            return Err(bad(
                pf("min"),
                format!("log = true needs min > 0, got {}", p.min),
            ));
        }
        let given = control
            .get(key)
            .and_then(|v| v.as_float().or_else(|| v.as_integer().map(|i| i as f64)));
        let (initial, from) = match (p.initial, given) {
            (Some(x), _) => (x, pf("initial")),
            (None, Some(x)) => (
                x,
                format!("{}.control.{key}", field.trim_end_matches(".tune")),
            ),
            (None, None) if p.log => ((p.min * p.max).sqrt(), pf("initial")),
            (None, None) => (0.5 * (p.min + p.max), pf("initial")),
        };
        if !(initial >= p.min && initial <= p.max) {
            return Err(bad(
                from,
                format!(
                    "the start {initial} is outside the tuning bounds [{}, {}]",
                    p.min, p.max
                ),
            ));
        }
        keys.push(TunedKey {
            key,
            min: p.min,
            max: p.max,
            log: p.log,
            initial,
        });
    }
    Ok(Tuning {
        keys,
        optimizer: NelderMeadParameters {
            initial_step: tune.initial_step,
            f_tolerance: 1e-10,
            x_tolerance: tune.x_tolerance,
            max_evaluations: tune.max_evaluations,
        },
    })
}

/// Runs the study file asks for at most, counted before anything is built (saturating).
fn planned_runs(spec: &ControlStudySpec) -> (u128, u128) {
    let passive_listed = spec
        .laws
        .iter()
        .any(|l| l.control.get("law").and_then(toml::Value::as_str) == Some("passive"));
    let laws = spec.laws.len() as u128 + u128::from(!passive_listed);
    let evaluations: u128 = spec
        .laws
        .iter()
        .filter_map(|l| l.tune.as_ref())
        .map(|t| (t.max_evaluations as u128).saturating_add(t.parameters.len() as u128 + 2))
        .fold(0u128, u128::saturating_add);
    let per_law = (spec.roads.len() as u128)
        .saturating_mul(spec.speeds_kmh.len() as u128)
        .saturating_mul(spec.seeds.len() as u128);
    (
        laws.saturating_add(evaluations),
        per_law.saturating_mul(laws.saturating_add(evaluations)),
    )
}

impl<'r> ControlStudy<'r> {
    /// Parse and validate `file`, refusing more than `max_runs` runs. Nothing is simulated;
    /// every error of the file is found here.
    pub fn load(
        file: &Path,
        reader: &'r Reader,
        max_runs: u64,
    ) -> Result<ControlStudy<'r>, StudyError> {
        let text = reader(file).map_err(|source| StudyError::Read {
            path: file.to_path_buf(),
            source,
        })?;
        let spec: ControlStudySpec = toml::from_str(&text).map_err(|e| StudyError::Parse {
            path: file.to_path_buf(),
            reason: toml_error(&text, &e),
        })?;
        ControlStudy::from_spec(&spec, file, reader, max_runs)
    }

    pub fn from_spec(
        spec: &ControlStudySpec,
        file: &Path,
        reader: &'r Reader,
        max_runs: u64,
    ) -> Result<ControlStudy<'r>, StudyError> {
        let bad = |field: &str, reason: String| StudyError::invalid(file, field, reason);
        trackride_scenario::spec::check_name(&spec.name).map_err(|e| bad("name", e.reason))?;
        for (field, empty) in [
            ("speeds_kmh", spec.speeds_kmh.is_empty()),
            ("roads", spec.roads.is_empty()),
            ("seeds", spec.seeds.is_empty()),
            ("law", spec.laws.is_empty()),
        ] {
            if empty {
                return Err(bad(field, "empty: the study needs at least one".into()));
            }
        }
        for (k, v) in spec.speeds_kmh.iter().enumerate() {
            trackride_scenario::spec::ranges::SPEED_KMH
                .check(*v)
                .map_err(|r| bad(&format!("speeds_kmh[{k}]"), r))?;
            if spec.speeds_kmh[..k].contains(v) {
                return Err(bad(
                    &format!("speeds_kmh[{k}]"),
                    format!("{v} km/h appears twice"),
                ));
            }
        }
        for (k, r) in spec.roads.iter().enumerate() {
            if spec.roads[..k].contains(r) {
                return Err(bad(
                    &format!("roads[{k}]"),
                    format!("class {} appears twice", Road { class: *r }.label()),
                ));
            }
        }
        for (k, s) in spec.seeds.iter().enumerate() {
            if spec.seeds[..k].contains(s) {
                return Err(bad(
                    &format!("seeds[{k}]"),
                    format!("seed {s} appears twice"),
                ));
            }
        }
        let (laws_counted, runs) = planned_runs(spec);
        if runs > u128::from(max_runs) {
            return Err(bad(
                "law",
                format!(
                    "the study asks for up to {runs} runs ({laws_counted} laws and tuning \
                     evaluations × {} roads × {} speeds × {} seeds), over the limit of \
                     {max_runs}: narrow it, lower the tunings' max_evaluations, or raise the \
                     limit (--max-runs)",
                    spec.roads.len(),
                    spec.speeds_kmh.len(),
                    spec.seeds.len()
                ),
            ));
        }
        let mut set_paths = Vec::new();
        for (key, value) in &spec.set {
            let field = format!("set.{key}");
            let path = ParamPath::parse(key).map_err(|r| bad(&field, r))?;
            let keys: Vec<&str> = path.keys.iter().map(String::as_str).collect();
            let owner = match (path.file, keys.as_slice()) {
                (crate::FileKind::Scenario, ["speed_kmh"]) => Some("speeds_kmh"),
                (crate::FileKind::Scenario, ["terrain", "class" | "gd_n0_m3"]) => Some("roads"),
                (crate::FileKind::Scenario, ["terrain", "seed"]) => Some("seeds"),
                (crate::FileKind::Scenario, ["control", ..]) => Some("each law's control table"),
                _ => None,
            };
            if let Some(owner) = owner {
                return Err(bad(
                    &field,
                    format!("the study sets `{key}` itself, from {owner}"),
                ));
            }
            set_paths.push((path, value.clone()));
        }

        // the laws: passive first (listed or not), each table checked on its own
        let mut laws: Vec<StudyLaw> = Vec::new();
        let mut passive: Option<StudyLaw> = None;
        for (i, l) in spec.laws.iter().enumerate() {
            let law = Self::law(file, i, l)?;
            if law.kind == LawKind::Passive {
                if passive.is_some() {
                    return Err(bad(
                        &format!("law[{i}].control.law"),
                        "the passive vehicle is listed twice (it is the baseline of every \
                         comparison, listed or not)"
                            .into(),
                    ));
                }
                passive = Some(law);
                continue;
            }
            laws.push(law);
        }
        let passive = passive.unwrap_or_else(|| StudyLaw {
            label: "passive".into(),
            entry: None,
            kind: LawKind::Passive,
            control: toml::Table::from_iter([("law".to_string(), "passive".into())]),
            ignored_keys: Vec::new(),
            tuning: None,
        });
        laws.insert(0, passive);
        // labels: unique, and none equal to another's tuned row
        let mut names: Vec<String> = Vec::new();
        for law in &laws {
            let mut own = vec![law.label.clone()];
            if law.tuning.is_some() {
                own.push(tuned_label(&law.label));
            }
            for name in own {
                if names.contains(&name) {
                    let field = law
                        .entry
                        .map_or("law".to_string(), |i| format!("law[{i}].label"));
                    return Err(bad(
                        &field,
                        format!(
                            "the label `{name}` is used twice (a tuned law's row is \
                             `<label>-tuned`): give the laws distinct labels"
                        ),
                    ));
                }
                names.push(name);
            }
        }

        let base = BaseInputs::load(
            &file.parent().unwrap_or(Path::new("")).join(&spec.scenario),
            reader,
        )?;
        let name = if spec.name.is_empty() {
            file.file_stem().map_or_else(
                || "control-study".into(),
                |s| s.to_string_lossy().into_owned(),
            )
        } else {
            spec.name.clone()
        };
        let mut study = ControlStudy {
            name,
            file: file.to_path_buf(),
            scenario_path: base.scenario_path.clone(),
            base,
            vehicle_path: PathBuf::new(),
            vehicle_name: String::new(),
            speeds_kmh: spec.speeds_kmh.clone(),
            roads: spec.roads.iter().map(|&class| Road { class }).collect(),
            seeds: spec.seeds.clone(),
            set: spec.set.clone(),
            set_paths,
            laws,
        };

        // every case of the passive vehicle materialises and can be set up (statics, the
        // fade-in within the run, the terrain)
        let passive_table = study.laws[0].control.clone();
        for case in study.cases() {
            let m = study.materialise(&passive_table, case, "passive")?;
            if study.vehicle_name.is_empty() {
                study.vehicle_name = m.vehicle.name.clone();
                study.vehicle_path = m.vehicle_path.clone();
            }
            ScenarioRun::new(m.scenario, m.vehicle, m.measured.as_deref()).map_err(|e| {
                StudyError::Case {
                    case: study.case_label("passive", case),
                    reason: e.to_string(),
                }
            })?;
        }
        // every law at every case (the set values with its table), and its controller on the
        // vehicle at the first case, at the tuning's start and at both corners of its box
        let first = study.cases()[0];
        for li in 1..study.laws.len() {
            let law = study.laws[li].clone();
            let i = law.entry.unwrap_or(li);
            for case in study.cases() {
                study.materialise(&law.control, case, &law.label)?;
            }
            let mut points: Vec<(String, Vec<f64>)> = Vec::new();
            if let Some(t) = &law.tuning {
                points.push(("start".into(), t.keys.iter().map(|k| k.initial).collect()));
                points.push((
                    "lower corner".into(),
                    t.keys.iter().map(|k| k.min).collect(),
                ));
                points.push((
                    "upper corner".into(),
                    t.keys.iter().map(|k| k.max).collect(),
                ));
            } else {
                points.push(("given values".into(), Vec::new()));
            }
            for (what, values) in points {
                let table = law.table_with(&values);
                let field = if law.tuning.is_some() {
                    format!("law[{i}].tune")
                } else {
                    format!("law[{i}].control")
                };
                let at = if values.is_empty() {
                    String::new()
                } else {
                    let t = law.tuning.as_ref().expect("points with values are tuned");
                    format!(
                        " at the tuning's {what} ({})",
                        t.keys
                            .iter()
                            .zip(&values)
                            .map(|(k, v)| format!("{} = {v}", k.key))
                            .collect::<Vec<_>>()
                            .join(", ")
                    )
                };
                check_control(file, &field, &table).map_err(|e| match e {
                    StudyError::Invalid { field, reason, .. } => {
                        bad(&field, format!("{reason}{at}"))
                    }
                    other => other,
                })?;
                let m = study.materialise(&table, first, &law.label)?;
                ScenarioRun::new(m.scenario, m.vehicle, m.measured.as_deref())
                    .map_err(|e| bad(&field, format!("{e}{at}")))?;
            }
        }
        Ok(study)
    }

    fn law(file: &Path, i: usize, l: &LawSpec) -> Result<StudyLaw, StudyError> {
        let field = format!("law[{i}].control");
        let (kind, ignored_keys) = check_control(file, &field, &l.control)?;
        let label = l.label.clone().unwrap_or_else(|| kind.name().to_string());
        validate_label(file, &format!("law[{i}].label"), &label)?;
        let tuning = match &l.tune {
            Some(t) => Some(check_tuning(
                file,
                &format!("law[{i}].tune"),
                kind,
                &l.control,
                t,
            )?),
            None => None,
        };
        Ok(StudyLaw {
            label,
            entry: Some(i),
            kind,
            control: l.control.clone(),
            ignored_keys,
            tuning,
        })
    }

    /// Every (road, speed), road by road.
    pub fn cases(&self) -> Vec<CaseIndex> {
        (0..self.roads.len())
            .flat_map(|road| (0..self.speeds_kmh.len()).map(move |speed| CaseIndex { road, speed }))
            .collect()
    }

    /// "skyhook, class D, 25 km/h".
    pub fn case_label(&self, law: &str, c: CaseIndex) -> String {
        format!(
            "{law}, class {}, {} km/h",
            self.roads[c.road].label(),
            self.speeds_kmh[c.speed]
        )
    }

    /// The files of case `c` with the control table `control`.
    pub fn materialise(
        &mut self,
        control: &toml::Table,
        c: CaseIndex,
        law_label: &str,
    ) -> Result<Materialised, StudyError> {
        let mut a = self.set_paths.clone();
        let path = |p: &str| ParamPath::parse(p).expect("the study's own paths parse");
        a.push((
            path("terrain.class"),
            toml::Value::String(self.roads[c.road].label()),
        ));
        a.push((
            path("speed_kmh"),
            toml::Value::Float(self.speeds_kmh[c.speed]),
        ));
        a.push((path("control"), toml::Value::Table(control.clone())));
        let label = self.case_label(law_label, c);
        self.base.materialise(&label, &a)
    }

    /// Most runs the study can make: every law at every case and seed, every tuning at its
    /// evaluation bound.
    pub fn max_runs(&self) -> usize {
        let per_law = self.cases().len() * self.seeds.len();
        let evaluations: usize = self
            .laws
            .iter()
            .filter_map(|l| l.tuning.as_ref())
            .map(Tuning::evaluation_bound)
            .sum();
        per_law * (self.laws.len() + evaluations)
    }
}

/// The label of a law's tuned row.
pub fn tuned_label(label: &str) -> String {
    format!("{label}-tuned")
}
