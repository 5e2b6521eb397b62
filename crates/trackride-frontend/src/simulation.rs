//! A scenario run as `trackride simulate` and `trackride.simulate` make it, and its
//! `summary.json`: the core summary with the run's identity (scenario, vehicle, speed, seed,
//! model, terrain, effective inputs, control), the attitude peaks and ride warnings, the wall
//! times, the ride comfort and the integrator's counters. One implementation, so both front
//! ends give the same document for the same inputs (all but the wall-clock keys
//! `realtime_factor` and `wall_time_s` are a pure function of the inputs).

use crate::attitude_peaks::AttitudePeaks;
use crate::inputs_record;
use crate::loading::{self, Loaded};
use crate::overrides::RunOverrides;
use anyhow::{Result, anyhow};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};
use std::time::Instant;
use trackride_core::units::M_S_PER_KMH;
use trackride_core::{IntegratorChoice, Observer, Prepared};
use trackride_report::RideFacts;
use trackride_scenario::control::ControlReport;
use trackride_scenario::{Integrated, RunOutput, ScenarioRun};

/// A failure of the integration itself (the vehicle's motion, not its inputs: gas exhausted
/// in an impact, a non-finite number), told apart from input errors by the Python package.
#[derive(Debug)]
pub struct SimulationFailed(pub String);

impl std::fmt::Display for SimulationFailed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SimulationFailed {}

/// A scenario loaded, its overrides applied and checked, its vehicle in equilibrium: ready
/// for its terrain.
pub struct Ready {
    pub loaded: Loaded,
    /// The scenario as named in messages and in `summary.json`.
    pub scenario_path: PathBuf,
    /// The scenario's `name`, else its file's stem.
    pub name: String,
    pub prepared: Prepared,
    flags: Map<String, Value>,
}

impl Ready {
    /// Apply `overrides` to `loaded` (the scenario of `scenario_path`); `settings` names them
    /// in the error of a run they make impossible ("the command line's settings").
    pub fn load(
        scenario_path: &Path,
        mut loaded: Loaded,
        overrides: &RunOverrides,
        settings: &str,
    ) -> Result<Ready> {
        overrides.apply(&mut loaded)?;
        let sc = &loaded.scenario;
        let name = if sc.name.is_empty() {
            scenario_path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .unwrap_or_else(|| "run".into())
        } else {
            sc.name.clone()
        };
        loaded
            .scenario
            .check_run()
            .map_err(|e| anyhow!("{} (with {settings}): {e}", scenario_path.display()))?;
        if let Some(file) = &overrides.terrain_file {
            loaded.use_terrain_file(file)?;
        }
        let prepared = loading::prepare(&loaded.vehicle_path, loaded.vehicle.clone())?;
        Ok(Ready {
            loaded,
            scenario_path: scenario_path.to_path_buf(),
            name,
            prepared,
            flags: overrides.flags(),
        })
    }

    /// Length of the driver's record the comfort analysis will get (to plan it ahead).
    pub fn comfort_samples(&self) -> usize {
        ScenarioRun::comfort_samples(&self.loaded.scenario, &self.prepared)
    }

    /// Build the equations and the terrain (timed: `wall_time_s.terrain`).
    pub fn build(self) -> Result<Simulation> {
        let t = Instant::now();
        let run = ScenarioRun::from_prepared(
            self.loaded.scenario.clone(),
            self.prepared,
            self.loaded.measured.as_ref(),
        )
        .map_err(|e| anyhow!("{}: {e}", self.scenario_path.display()))?;
        Ok(Simulation {
            loaded: self.loaded,
            scenario_path: self.scenario_path,
            name: self.name,
            flags: self.flags,
            run,
            terrain_s: t.elapsed().as_secs_f64(),
        })
    }
}

/// A scenario ready to integrate.
pub struct Simulation {
    pub loaded: Loaded,
    pub scenario_path: PathBuf,
    pub name: String,
    flags: Map<String, Value>,
    pub run: ScenarioRun,
    /// Wall time of the terrain generation, s.
    pub terrain_s: f64,
}

/// A finished integration, with the attitude peaks and its wall time.
pub struct Finished {
    pub integrated: Integrated,
    pub peaks: AttitudePeaks,
    /// Wall time of the integration, s.
    pub run_s: f64,
}

/// A run with its ride comfort assessed.
pub struct Assessed {
    pub output: RunOutput,
    pub peaks: AttitudePeaks,
    pub run_s: f64,
    /// Wall time of the comfort analysis, s.
    pub post_s: f64,
}

impl Finished {
    /// The ride comfort of the driver's record (timed: `wall_time_s.comfort`).
    pub fn assess(self) -> Assessed {
        let t = Instant::now();
        let output = self.integrated.assess();
        Assessed {
            output,
            peaks: self.peaks,
            run_s: self.run_s,
            post_s: t.elapsed().as_secs_f64(),
        }
    }
}

/// `summary.json` as a value, and its ride warnings.
pub struct SummaryDocument {
    pub value: Value,
    pub warnings: Vec<String>,
    pub control: Option<ControlReport>,
}

impl Simulation {
    /// Integrate from rest; `observer` sees every sample. A failure of the integration is a
    /// [`SimulationFailed`] naming the scenario.
    pub fn integrate(&self, observer: &mut dyn Observer) -> Result<Finished> {
        let mut peaks = AttitudePeaks::new(self.run.statistics_from_s);
        let t = Instant::now();
        let result = self.run.integrate(&mut (&mut peaks, observer));
        let run_s = t.elapsed().as_secs_f64();
        let integrated = result.map_err(|e| {
            anyhow::Error::new(SimulationFailed(format!(
                "{}: {e}",
                self.scenario_path.display()
            )))
        })?;
        Ok(Finished {
            integrated,
            peaks,
            run_s,
        })
    }

    /// The run's `summary.json`.
    pub fn document(&self, a: &Assessed) -> Result<SummaryDocument> {
        let l = &self.loaded;
        let sc = &self.run.scenario;
        let (summary, comfort, stats) = (&a.output.summary, &a.output.comfort, &a.output.stats);
        let method = sc.integrator.name();
        let step = match sc.integrator {
            IntegratorChoice::Rk4 { step_s } => json!({ "step_s": step_s }),
            IntegratorChoice::Adaptive { parameters: p, .. } => {
                json!({ "rtol": p.rtol, "atol": p.atol, "max_step_s": p.max_step_s })
            }
        };
        let mut report = serde_json::to_value(summary)?;
        let obj = report
            .as_object_mut()
            .ok_or_else(|| anyhow!("the run's summary is not a JSON object"))?;
        obj.insert(
            "scenario".into(),
            json!(self.scenario_path.display().to_string()),
        );
        obj.insert(
            "vehicle".into(),
            json!(l.vehicle_path.display().to_string()),
        );
        obj.insert("speed_kmh".into(), json!(sc.speed_m_s / M_S_PER_KMH));
        if !self.run.speed.is_constant() {
            obj.insert(
                "speed_profile".into(),
                speed_summary(&self.run.speed, sc.duration_s),
            );
        }
        obj.insert("seed".into(), json!(sc.terrain.seed));
        obj.insert("model".into(), json!(sc.model));
        obj.insert("terrain".into(), l.terrain_description(&self.run.profiles));
        obj.insert(
            "inputs".into(),
            inputs_record::describe(l, &self.name, self.flags.clone()),
        );
        let control = ControlReport::of(&self.run.vehicle, sc.control.as_ref());
        if let Some(c) = &control {
            obj.insert("control".into(), serde_json::to_value(c)?);
        }
        obj.insert("realtime_factor".into(), json!(sc.duration_s / a.run_s));
        obj.insert("pitch_peak_rad".into(), json!(a.peaks.pitch_rad));
        obj.insert("roll_peak_rad".into(), json!(a.peaks.roll_rad));
        let warnings = trackride_report::ride_warnings(&RideFacts {
            lift_off_shares: summary
                .stations
                .iter()
                .map(|c| (c.station.clone(), c.lift_off_share))
                .collect(),
            pitch_peak_rad: a.peaks.pitch_rad,
            roll_peak_rad: a.peaks.roll_rad,
        });
        obj.insert("warnings".into(), json!(warnings));
        obj.insert(
            "wall_time_s".into(),
            json!({ "terrain": self.terrain_s, "integration": a.run_s, "comfort": a.post_s }),
        );
        match comfort {
            Ok(c) => obj.insert("comfort".into(), serde_json::to_value(c)?),
            Err(e) => obj.insert("comfort_error".into(), json!(e)),
        };
        obj.insert(
            "integrator".into(),
            json!({ "method": method, "settings": step, "steps": stats.integrator.steps,
                    "rejected_steps": stats.integrator.rejected, "rhs_evaluations": stats.integrator.rhs_evaluations }),
        );
        Ok(SummaryDocument {
            value: report,
            warnings,
            control,
        })
    }
}

/// `summary.json`'s `speed_profile`: the profile's extremes and the distance driven.
fn speed_summary(p: &trackride_core::SpeedProfile, duration_s: f64) -> Value {
    json!({
        "initial_kmh": p.initial_speed_m_s() / M_S_PER_KMH,
        "final_kmh": p.speed_at(duration_s) / M_S_PER_KMH,
        "max_kmh": p.max_speed_m_s() / M_S_PER_KMH,
        "max_abs_acc_m_s2": p.max_abs_acc_m_s2(),
        "distance_m": p.distance_at(duration_s),
    })
}
