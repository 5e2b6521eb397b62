//! The `[control]` table of a scenario (MODEL.md §10): which law at which stations, with its
//! gains and the limits of its dampers or actuators. Absent, or `law = "passive"`: the
//! passive vehicle. Each law takes its own keys; keys of other laws are checked against their
//! ranges and otherwise not used (a study can then switch `control.law` alone), and the run
//! names them (`ignored_keys`).

use serde::{Deserialize, Serialize};
use trackride_control::laws::{ActiveSkyhook, Groundhook, Hybrid, Law, OnOffSkyhook, Skyhook};
use trackride_control::{Actuators, LqrWeights, StationController, design_lqr};
use trackride_core::vehicle::Layout;
use trackride_core::{Formulation, Prepared, SpecError};
use trackride_terrain::Range;

/// The law names of scenario files.
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum LawKind {
    #[default]
    Passive,
    Skyhook,
    Groundhook,
    Hybrid,
    OnOffSkyhook,
    ActiveSkyhook,
    Lqr,
}

impl LawKind {
    /// The name a scenario file gives the law (`"on-off-skyhook"`).
    pub fn name(self) -> &'static str {
        match self {
            LawKind::Passive => "passive",
            LawKind::Skyhook => "skyhook",
            LawKind::Groundhook => "groundhook",
            LawKind::Hybrid => "hybrid",
            LawKind::OnOffSkyhook => "on-off-skyhook",
            LawKind::ActiveSkyhook => "active-skyhook",
            LawKind::Lqr => "lqr",
        }
    }

    /// The `[control]` keys the law takes (the others are reported as `ignored_keys`).
    pub fn keys(self) -> &'static [&'static str] {
        match self {
            LawKind::Passive => &[],
            LawKind::Skyhook => &[
                "c_sky_n_s_per_m",
                "c_min_n_s_per_m",
                "c_max_n_s_per_m",
                "lag_s",
                "update_rate_hz",
            ],
            LawKind::Groundhook => &[
                "c_ground_n_s_per_m",
                "c_min_n_s_per_m",
                "c_max_n_s_per_m",
                "lag_s",
                "update_rate_hz",
            ],
            LawKind::Hybrid => &[
                "hybrid_sigma",
                "c_sky_n_s_per_m",
                "c_ground_n_s_per_m",
                "c_min_n_s_per_m",
                "c_max_n_s_per_m",
                "lag_s",
                "update_rate_hz",
            ],
            LawKind::OnOffSkyhook => &[
                "c_min_n_s_per_m",
                "c_max_n_s_per_m",
                "lag_s",
                "update_rate_hz",
            ],
            LawKind::ActiveSkyhook => {
                &["c_sky_n_s_per_m", "force_max_n", "lag_s", "update_rate_hz"]
            }
            LawKind::Lqr => &[
                "force_max_n",
                "lag_s",
                "update_rate_hz",
                "lqr_weight_driver_acc",
                "lqr_weight_travel",
                "lqr_weight_force",
            ],
        }
    }
}

/// Which stations carry the controlled element: `"all"` or a list of names (`["L1", "R1"]`).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(untagged)]
pub enum StationsSpec {
    All(String),
    Named(Vec<String>),
}

impl Default for StationsSpec {
    fn default() -> Self {
        StationsSpec::All("all".into())
    }
}

/// `[control]` as written.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ControlSpec {
    #[serde(default)]
    pub law: LawKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_sky_n_s_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_ground_n_s_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hybrid_sigma: Option<f64>,
    /// Semi-active bounds, vertical-equivalent at the wheel, N s/m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_min_n_s_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub c_max_n_s_per_m: Option<f64>,
    /// First-order response of the variable damper or actuator, s (default 0).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lag_s: Option<f64>,
    /// Active laws: the actuator's largest force, N.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_max_n: Option<f64>,
    /// How often the controller reads the state and updates its demands, Hz, holding them in
    /// between (default `DEFAULT_UPDATE_RATE_HZ`); 0: at every evaluation of the equations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub update_rate_hz: Option<f64>,
    #[serde(default)]
    pub stations: StationsSpec,
    /// LQR weights: per (m/s²)² of driver acceleration, per m² of wheel travel, per N² of
    /// force (defaults: `LqrWeights::default`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lqr_weight_driver_acc: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lqr_weight_travel: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lqr_weight_force: Option<f64>,
}

/// Plausible ranges of the control keys.
pub mod ranges {
    use trackride_terrain::Range;
    pub const DAMPING_N_S_PER_M: Range = Range::new(0.0, 1.0e7, "N s/m");
    pub const SIGMA: Range = Range::new(0.0, 1.0, "");
    pub const LAG_S: Range = Range::new(0.0, 1.0, "s");
    pub const FORCE_MAX_N: Range = Range::new(1.0, 1.0e7, "N");
    pub const WEIGHT: Range = Range::new(0.0, 1.0e12, "");
    pub const FORCE_WEIGHT: Range = Range::new(1e-20, 1.0e12, "");
    /// A controller's update rate (0 stands for continuous and is accepted besides).
    pub const UPDATE_RATE_HZ: Range = Range::new(10.0, 1.0e5, "Hz");
}

/// The controller's update rate when the table does not give one, Hz: a digital semi-active
/// damper controller's usual rate, and fast against the wheel-hop modes (10-25 Hz).
pub const DEFAULT_UPDATE_RATE_HZ: f64 = 1000.0;

/// A validated `[control]` table, before it meets a vehicle.
#[derive(Clone, Debug, PartialEq)]
pub struct Control {
    pub law: LawKind,
    c_sky: f64,
    c_ground: f64,
    sigma: f64,
    pub actuators: Actuators,
    pub stations: StationsSpec,
    pub weights: LqrWeights,
    /// Keys given that the law does not use.
    pub ignored_keys: Vec<&'static str>,
}

/// Keys a law needs.
fn required_of(law: LawKind) -> &'static [&'static str] {
    match law {
        LawKind::Passive => &[],
        LawKind::Skyhook => &["c_sky_n_s_per_m", "c_min_n_s_per_m", "c_max_n_s_per_m"],
        LawKind::Groundhook => &["c_ground_n_s_per_m", "c_min_n_s_per_m", "c_max_n_s_per_m"],
        LawKind::Hybrid => &[
            "hybrid_sigma",
            "c_sky_n_s_per_m",
            "c_ground_n_s_per_m",
            "c_min_n_s_per_m",
            "c_max_n_s_per_m",
        ],
        LawKind::OnOffSkyhook => &["c_min_n_s_per_m", "c_max_n_s_per_m"],
        LawKind::ActiveSkyhook => &["c_sky_n_s_per_m", "force_max_n"],
        LawKind::Lqr => &["force_max_n"],
    }
}

fn key(name: &str) -> String {
    format!("control.{name}")
}

impl ControlSpec {
    fn values(&self) -> [(&'static str, Option<f64>); 11] {
        [
            ("c_sky_n_s_per_m", self.c_sky_n_s_per_m),
            ("c_ground_n_s_per_m", self.c_ground_n_s_per_m),
            ("hybrid_sigma", self.hybrid_sigma),
            ("c_min_n_s_per_m", self.c_min_n_s_per_m),
            ("c_max_n_s_per_m", self.c_max_n_s_per_m),
            ("lag_s", self.lag_s),
            ("force_max_n", self.force_max_n),
            ("lqr_weight_driver_acc", self.lqr_weight_driver_acc),
            ("lqr_weight_travel", self.lqr_weight_travel),
            ("lqr_weight_force", self.lqr_weight_force),
            ("update_rate_hz", self.update_rate_hz),
        ]
    }

    pub fn validate(&self) -> Result<Control, SpecError> {
        let law = self.law;
        let allowed = law.keys();
        let mut ignored_keys = Vec::new();
        for (name, value) in self.values() {
            let Some(x) = value else { continue };
            if !allowed.contains(&name) {
                ignored_keys.push(name);
            }
            let range = match name {
                "hybrid_sigma" => ranges::SIGMA,
                "lag_s" => ranges::LAG_S,
                "force_max_n" => ranges::FORCE_MAX_N,
                "lqr_weight_force" => ranges::FORCE_WEIGHT,
                "update_rate_hz" if x == 0.0 => continue,
                "update_rate_hz" => ranges::UPDATE_RATE_HZ,
                n if n.starts_with("lqr_weight") => ranges::WEIGHT,
                _ => ranges::DAMPING_N_S_PER_M,
            };
            in_range(&key(name), range, x)?;
        }
        for name in required_of(law) {
            if self.values().iter().any(|(n, v)| n == name && v.is_none()) {
                return Err(SpecError::new(
                    key(name),
                    format!("missing: the law `{}` needs it", law.name()),
                ));
            }
        }
        if law == LawKind::Passive && self.stations != StationsSpec::default() {
            ignored_keys.push("stations");
        }
        if let StationsSpec::All(s) = &self.stations
            && s != "all"
        {
            return Err(SpecError::new(
                "control.stations",
                format!(
                    "must be \"all\" or a list of stations such as [\"L1\", \"R1\"], got \"{s}\""
                ),
            ));
        }
        let (c_min, c_max) = (
            self.c_min_n_s_per_m.unwrap_or(0.0),
            self.c_max_n_s_per_m.unwrap_or(0.0),
        );
        let bounds_used = allowed.contains(&"c_min_n_s_per_m");
        if bounds_used && c_min > c_max {
            return Err(SpecError::new(
                "control.c_min_n_s_per_m",
                format!("{c_min} N s/m is above control.c_max_n_s_per_m = {c_max} N s/m"),
            ));
        }
        let d = LqrWeights::default();
        Ok(Control {
            law,
            c_sky: self.c_sky_n_s_per_m.unwrap_or(0.0),
            c_ground: self.c_ground_n_s_per_m.unwrap_or(0.0),
            sigma: self.hybrid_sigma.unwrap_or(0.0),
            actuators: Actuators {
                c_min_n_s_per_m: c_min,
                c_max_n_s_per_m: c_max,
                force_max_n: self.force_max_n.unwrap_or(0.0),
                lag_s: self.lag_s.unwrap_or(0.0),
                update_rate_hz: match self.update_rate_hz {
                    Some(0.0) => None,
                    Some(r) => Some(r),
                    None => Some(DEFAULT_UPDATE_RATE_HZ),
                },
            },
            stations: self.stations.clone(),
            weights: LqrWeights {
                driver_acc: self.lqr_weight_driver_acc.unwrap_or(d.driver_acc),
                travel: self.lqr_weight_travel.unwrap_or(d.travel),
                force: self.lqr_weight_force.unwrap_or(d.force),
            },
            ignored_keys,
        })
    }
}

fn in_range(key: &str, range: Range, x: f64) -> Result<f64, SpecError> {
    range.check(x).map_err(|reason| SpecError::new(key, reason))
}

/// Why a control table could not be built for a vehicle.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ControlError {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error("`control.law`: the LQR design failed: {0}")]
    Design(String),
}

impl Control {
    /// The controlled stations of a vehicle with `layout`.
    pub fn station_indices(&self, layout: Layout) -> Result<Vec<usize>, SpecError> {
        match &self.stations {
            StationsSpec::All(_) => Ok((0..layout.count()).collect()),
            StationsSpec::Named(names) => {
                let mut out = Vec::with_capacity(names.len());
                for name in names {
                    let k = layout.parse(name).ok_or_else(|| {
                        SpecError::new(
                            "control.stations",
                            format!(
                                "no station `{name}` on this vehicle (it has L1-L{n} and R1-R{n})",
                                n = layout.per_side()
                            ),
                        )
                    })?;
                    if out.contains(&k) {
                        return Err(SpecError::new(
                            "control.stations",
                            format!("`{name}` is listed twice"),
                        ));
                    }
                    out.push(k);
                }
                Ok(out)
            }
        }
    }

    /// The controller for `prepared` run by `equations` (LQR is designed on their linear
    /// model); None for the passive vehicle.
    pub fn build(
        &self,
        prepared: &Prepared,
        equations: &dyn Formulation,
    ) -> Result<Option<(StationController, Option<trackride_control::LqrDesign>)>, ControlError>
    {
        let stations = self.station_indices(prepared.vehicle.layout)?;
        let mut design = None;
        let law = match self.law {
            LawKind::Passive => return Ok(None),
            LawKind::Skyhook => Law::Skyhook(Skyhook {
                c_sky_n_s_per_m: self.c_sky,
            }),
            LawKind::Groundhook => Law::Groundhook(Groundhook {
                c_ground_n_s_per_m: self.c_ground,
            }),
            LawKind::Hybrid => Law::Hybrid(Hybrid {
                sigma: self.sigma,
                c_sky_n_s_per_m: self.c_sky,
                c_ground_n_s_per_m: self.c_ground,
            }),
            LawKind::OnOffSkyhook => Law::OnOffSkyhook(OnOffSkyhook {
                c_min_n_s_per_m: self.actuators.c_min_n_s_per_m,
                c_max_n_s_per_m: self.actuators.c_max_n_s_per_m,
            }),
            LawKind::ActiveSkyhook => Law::ActiveSkyhook(ActiveSkyhook {
                c_sky_n_s_per_m: self.c_sky,
            }),
            LawKind::Lqr => {
                let d = design_lqr(equations, prepared, &stations, &self.weights)
                    .map_err(|e| ControlError::Design(e.to_string()))?;
                let law = Law::Lqr(d.feedback.clone());
                design = Some(d);
                law
            }
        };
        let controller = StationController::new(law, self.actuators, prepared, &stations);
        Ok(Some((controller, design)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(text: &str) -> Result<Control, SpecError> {
        toml::from_str::<ControlSpec>(text)
            .map_err(|e| SpecError::new("toml", e.to_string()))?
            .validate()
    }

    #[test]
    fn bad_control_tables_name_their_key() {
        let e = spec("law = \"skyhook\"\nc_sky_n_s_per_m = 6e4\nc_min_n_s_per_m = 5e4\nc_max_n_s_per_m = 1e4")
            .unwrap_err();
        assert_eq!(e.key, "control.c_min_n_s_per_m");
        let e = spec("law = \"skyhook\"\nc_sky_n_s_per_m = -1.0\nc_min_n_s_per_m = 0.0\nc_max_n_s_per_m = 1e4")
            .unwrap_err();
        assert_eq!(e.key, "control.c_sky_n_s_per_m");
        let e = spec("law = \"hybrid\"\nhybrid_sigma = 1.5\nc_sky_n_s_per_m = 1.0\nc_ground_n_s_per_m = 1.0\nc_min_n_s_per_m = 0.0\nc_max_n_s_per_m = 1.0")
            .unwrap_err();
        assert_eq!(e.key, "control.hybrid_sigma");
        let e = spec(
            "law = \"on-off-skyhook\"\nc_min_n_s_per_m = 0.0\nc_max_n_s_per_m = 1.0\nlag_s = -0.01",
        )
        .unwrap_err();
        assert_eq!(e.key, "control.lag_s");
        let e =
            spec("law = \"skyhook\"\nc_min_n_s_per_m = 0.0\nc_max_n_s_per_m = 1.0").unwrap_err();
        assert_eq!(e.key, "control.c_sky_n_s_per_m");
        assert!(e.reason.contains("missing"));
        // another law's keys are range-checked, then named as not used
        let c = spec("law = \"lqr\"\nforce_max_n = 1e4\nc_sky_n_s_per_m = 1.0").unwrap();
        assert_eq!(c.ignored_keys, ["c_sky_n_s_per_m"]);
        let e = spec("law = \"lqr\"\nforce_max_n = 1e4\nc_sky_n_s_per_m = -1.0").unwrap_err();
        assert_eq!(e.key, "control.c_sky_n_s_per_m");
        assert!(toml::from_str::<ControlSpec>("law = \"skyhok\"").is_err());
        let c = spec("law = \"skyhook\"\nc_sky_n_s_per_m = 6e4\nc_min_n_s_per_m = 5e3\nc_max_n_s_per_m = 6e4\nstations = [\"L1\", \"R9\"]").unwrap();
        let e = c.station_indices(Layout::PAPER).unwrap_err();
        assert!(e.reason.contains("R9") && e.reason.contains("L1-L7"), "{e}");
        assert_eq!(spec("").unwrap().law, LawKind::Passive);
    }
}

/// What a run's controller is, for its summary: the law, the stations, the limits and, for
/// LQR, the gain and the closed-loop modes of the linear model.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ControlReport {
    pub law: &'static str,
    pub stations: Vec<String>,
    pub c_min_n_s_per_m: f64,
    pub c_max_n_s_per_m: f64,
    pub force_max_n: f64,
    pub lag_s: f64,
    /// The controller's update rate, Hz (0: at every evaluation).
    pub update_rate_hz: f64,
    /// Keys of the `[control]` table the law does not use.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub ignored_keys: Vec<&'static str>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub lqr: Option<LqrReport>,
}

/// An LQR design as reported.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LqrReport {
    pub weights: LqrWeights,
    /// Each controlled station's gain row, N per state unit, over the deviation state
    /// [X, θ, ϕ, ψ_1..ψ_2n, then their rates] (MODEL.md §1).
    pub gain: Vec<StationGain>,
    /// Oscillatory modes of the linear model with and without the feedback.
    pub closed_loop_modes: Vec<ModeSummary>,
    pub open_loop_modes: Vec<ModeSummary>,
    pub riccati_relative_residual: f64,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct StationGain {
    pub id: String,
    pub gain: Vec<f64>,
}

#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ModeSummary {
    pub label: String,
    pub frequency_hz: f64,
    pub damping_ratio: f64,
}

impl ControlReport {
    /// The report of `vehicle`'s controller, built from `control`, if it has one.
    pub fn of(vehicle: &crate::VehicleModel, control: Option<&Control>) -> Option<ControlReport> {
        let c = vehicle.controller.as_ref()?;
        let v = &vehicle.prepared.vehicle;
        let a = c.actuators();
        let modes = |m: &trackride_linear::ModalAnalysis| {
            m.damped
                .iter()
                .map(|m| ModeSummary {
                    label: m.label.clone(),
                    frequency_hz: m.frequency_hz,
                    damping_ratio: m.damping_ratio,
                })
                .collect()
        };
        Some(ControlReport {
            law: c.law().name(),
            stations: c.stations().map(|k| v.stations[k].id.to_string()).collect(),
            c_min_n_s_per_m: a.c_min_n_s_per_m,
            c_max_n_s_per_m: a.c_max_n_s_per_m,
            force_max_n: a.force_max_n,
            lag_s: a.lag_s,
            update_rate_hz: a.update_rate_hz.unwrap_or(0.0),
            ignored_keys: control.map(|c| c.ignored_keys.clone()).unwrap_or_default(),
            lqr: vehicle.design.as_ref().map(|d| LqrReport {
                weights: vehicle.design_weights.unwrap_or_default(),
                gain: d
                    .stations
                    .iter()
                    .map(|&k| StationGain {
                        id: v.stations[k].id.to_string(),
                        gain: d.feedback.gain.row(k).iter().copied().collect(),
                    })
                    .collect(),
                closed_loop_modes: modes(&d.closed_loop),
                open_loop_modes: modes(&d.open_loop),
                riccati_relative_residual: d.solution.relative_residual,
            }),
        })
    }
}
