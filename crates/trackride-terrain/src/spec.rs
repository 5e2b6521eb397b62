//! The `[terrain]` table of a scenario as written in TOML, and its validation into a
//! [`Terrain`] (MODEL.md §6). Every key is optional; the defaults are the paper's road.

use crate::envelope::Envelope;
use crate::iso8608::Iso8608Class;
use crate::obstacle::{Obstacle, ObstacleShape, ObstacleTracks};
use crate::plausible::{self, Range};
use crate::shaping_filter;
use crate::terrain::{Roughness, Terrain, Tracks};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// Grid spacing of generated roads (MODEL.md §6, ASSUMED).
pub const DEFAULT_SPACING_M: f64 = 0.05;
/// Fade-in length (MODEL.md §6).
pub const DEFAULT_RAMP_M: f64 = 20.0;
pub const DEFAULT_SEED: u64 = 1;
/// The paper's road: class H level with variance 0.064 m² (MODEL.md §8).
pub const DEFAULT_CLASS: Iso8608Class = Iso8608Class::H;
pub const DEFAULT_VARIANCE_M2: f64 = 0.064;
/// Harmonic band: the usual ISO 8608 evaluation band.
pub const DEFAULT_N_MIN_CYCLES_PER_M: f64 = 0.011;
pub const DEFAULT_N_MAX_CYCLES_PER_M: f64 = 2.83;
pub const DEFAULT_COMPONENTS: usize = 2000;
pub const DEFAULT_WAVINESS: f64 = 2.0;
/// Road-wheel radius and track pitch of the paper's vehicle (MODEL.md §8, ASSUMED).
pub const DEFAULT_RADIUS_M: f64 = 0.35;
pub const DEFAULT_PITCH_M: f64 = 0.184;
/// Moving-average window when none is given: one track pitch.
pub const DEFAULT_WINDOW_M: f64 = DEFAULT_PITCH_M;
/// Upper bound on `components` (the cost is samples × components).
pub const MAX_COMPONENTS: usize = 1_000_000;

/// The roughness model named by `kind`.
#[derive(Deserialize, Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum RoughnessKind {
    ShapingFilter,
    Harmonic,
    Measured,
    Flat,
}

impl RoughnessKind {
    pub fn name(self) -> &'static str {
        match self {
            RoughnessKind::ShapingFilter => "shaping-filter",
            RoughnessKind::Harmonic => "harmonic",
            RoughnessKind::Measured => "measured",
            RoughnessKind::Flat => "flat",
        }
    }
}

/// The left/right relation named by `tracks`.
#[derive(Deserialize, Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum TracksKind {
    Independent,
    Identical,
    Coherent,
}

/// The envelope named by `[terrain.envelope] kind`.
#[derive(Deserialize, Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum EnvelopeKind {
    None,
    MovingAverage,
    Disc,
}

impl EnvelopeKind {
    pub fn name(self) -> &'static str {
        match self {
            EnvelopeKind::None => "none",
            EnvelopeKind::MovingAverage => "moving-average",
            EnvelopeKind::Disc => "disc",
        }
    }
}

/// `[terrain]` as read from TOML. Absent keys are None and take their kind's default in
/// [`TerrainSpec::validate`]; a key that does not apply to the chosen kind is an error.
#[derive(Deserialize, Serialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct TerrainSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<RoughnessKind>,
    /// ISO 8608 class letter; exclusive with `gd_n0_m3`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub class: Option<Iso8608Class>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gd_n0_m3: Option<f64>,
    /// Shaping filter: target stationary variance; exclusive with `n00_cycles_per_m`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub variance_m2: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n00_cycles_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracks: Option<TracksKind>,
    /// Correlation of left and right, only with `tracks = "coherent"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coherence: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    /// Grid of a generated road; for a measured profile, a grid to resample it onto (absent:
    /// the profile is used at its own resolution).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub spacing_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ramp_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_min_cycles_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_max_cycles_per_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub components: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub waviness: Option<f64>,
    /// Measured profile CSV, relative to the scenario file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub envelope: Option<EnvelopeSpec>,
    /// Discrete obstacles (`[[terrain.obstacles]]`) added to the road before enveloping.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacles: Option<Vec<ObstacleSpec>>,
}

/// `[terrain.envelope]` as read from TOML.
#[derive(Deserialize, Serialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EnvelopeSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<EnvelopeKind>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pitch_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window_m: Option<f64>,
}

impl Default for EnvelopeSpec {
    /// A rigid disc of the paper's road-wheel radius, averaged over one track pitch.
    fn default() -> EnvelopeSpec {
        EnvelopeSpec {
            kind: Some(EnvelopeKind::Disc),
            radius_m: Some(DEFAULT_RADIUS_M),
            pitch_m: Some(DEFAULT_PITCH_M),
            window_m: None,
        }
    }
}

impl Default for TerrainSpec {
    /// The paper's road, every default written out (an empty table validates to the same).
    fn default() -> TerrainSpec {
        TerrainSpec {
            kind: Some(RoughnessKind::ShapingFilter),
            class: Some(DEFAULT_CLASS),
            gd_n0_m3: None,
            variance_m2: Some(DEFAULT_VARIANCE_M2),
            n00_cycles_per_m: None,
            tracks: Some(TracksKind::Independent),
            coherence: None,
            seed: Some(DEFAULT_SEED),
            spacing_m: Some(DEFAULT_SPACING_M),
            ramp_m: Some(DEFAULT_RAMP_M),
            n_min_cycles_per_m: None,
            n_max_cycles_per_m: None,
            components: None,
            waviness: None,
            file: None,
            envelope: Some(EnvelopeSpec::default()),
            obstacles: None,
        }
    }
}

/// A bad `[terrain]` value: the dotted TOML key and why.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{key}: {reason}")]
pub struct SpecError {
    pub key: String,
    pub reason: String,
}

fn error(key: &str, reason: impl Into<String>) -> SpecError {
    SpecError {
        key: format!("terrain.{key}"),
        reason: reason.into(),
    }
}

/// `value` if it lies in its plausible range (docs/RANGES.md), else the error with the range.
fn in_range(key: &str, range: Range, value: f64) -> Result<f64, SpecError> {
    range.check(value).map_err(|reason| error(key, reason))
}

/// Error for a key set under a kind it does not belong to.
fn only_for(key: &str, is_set: bool, kinds: &[&str]) -> Result<(), SpecError> {
    if !is_set {
        return Ok(());
    }
    let list: Vec<String> = kinds.iter().map(|k| format!("\"{k}\"")).collect();
    Err(error(
        key,
        format!(
            "`{}` only applies to kind = {}",
            key.rsplit('.').next().unwrap_or(key),
            list.join(" or ")
        ),
    ))
}

impl TerrainSpec {
    /// Checks every key and fills in the defaults.
    pub fn validate(&self) -> Result<Terrain, SpecError> {
        let kind = self.kind.unwrap_or(RoughnessKind::ShapingFilter);
        let random = matches!(kind, RoughnessKind::ShapingFilter | RoughnessKind::Harmonic);
        let shaping = kind == RoughnessKind::ShapingFilter;
        let harmonic = kind == RoughnessKind::Harmonic;
        let measured = kind == RoughnessKind::Measured;
        const RANDOM: &[&str] = &["shaping-filter", "harmonic"];
        const SHAPING: &[&str] = &["shaping-filter"];
        const HARMONIC: &[&str] = &["harmonic"];

        let not_for_kind = [
            ("class", self.class.is_some(), random, RANDOM),
            ("gd_n0_m3", self.gd_n0_m3.is_some(), random, RANDOM),
            ("tracks", self.tracks.is_some(), random, RANDOM),
            ("coherence", self.coherence.is_some(), random, RANDOM),
            ("seed", self.seed.is_some(), random, RANDOM),
            ("variance_m2", self.variance_m2.is_some(), shaping, SHAPING),
            (
                "n00_cycles_per_m",
                self.n00_cycles_per_m.is_some(),
                shaping,
                SHAPING,
            ),
            (
                "n_min_cycles_per_m",
                self.n_min_cycles_per_m.is_some(),
                harmonic,
                HARMONIC,
            ),
            (
                "n_max_cycles_per_m",
                self.n_max_cycles_per_m.is_some(),
                harmonic,
                HARMONIC,
            ),
            ("components", self.components.is_some(), harmonic, HARMONIC),
            ("waviness", self.waviness.is_some(), harmonic, HARMONIC),
            ("file", self.file.is_some(), measured, &["measured"]),
        ];
        for (key, is_set, applies, kinds) in not_for_kind {
            if !applies {
                only_for(key, is_set, kinds)?;
            }
        }

        let spacing_m = in_range(
            "spacing_m",
            plausible::SPACING_M,
            self.spacing_m.unwrap_or(DEFAULT_SPACING_M),
        )?;
        let ramp_m = in_range(
            "ramp_m",
            plausible::RAMP_M,
            self.ramp_m.unwrap_or(DEFAULT_RAMP_M),
        )?;

        let roughness = match kind {
            RoughnessKind::Flat => Roughness::Flat,
            RoughnessKind::Measured => match &self.file {
                // the profile is used at its own resolution unless the file asks for a grid
                Some(file) if !file.as_os_str().is_empty() => Roughness::Measured {
                    file: file.clone(),
                    resampled: self.spacing_m.is_some(),
                },
                Some(_) => return Err(error("file", "must not be empty")),
                None => return Err(error("file", "is required with kind = \"measured\"")),
            },
            RoughnessKind::ShapingFilter => {
                let gd_n0_m3 = self.level()?;
                let a_per_m = match (self.variance_m2, self.n00_cycles_per_m) {
                    (Some(_), Some(_)) => {
                        return Err(error(
                            "n00_cycles_per_m",
                            "give either `variance_m2` or `n00_cycles_per_m`, not both",
                        ));
                    }
                    (_, Some(n00)) => shaping_filter::a_per_m_for_cut_on(in_range(
                        "n00_cycles_per_m",
                        plausible::CUT_ON_CYCLES_PER_M,
                        n00,
                    )?),
                    (v, None) => {
                        let variance = in_range(
                            "variance_m2",
                            plausible::VARIANCE_M2,
                            v.unwrap_or(DEFAULT_VARIANCE_M2),
                        )?;
                        let a = shaping_filter::a_per_m_for_variance(gd_n0_m3, variance);
                        let n00 = a / (2.0 * std::f64::consts::PI);
                        if !plausible::CUT_ON_CYCLES_PER_M.contains(n00) {
                            return Err(error(
                                "variance_m2",
                                format!(
                                    "{variance} m² at G_d(n0) = {gd_n0_m3} m³ puts the shaping \
                                     filter's cut-on at n00 = {n00:.3e} cycles/m, outside the \
                                     plausible range {}: give n00_cycles_per_m instead",
                                    plausible::CUT_ON_CYCLES_PER_M
                                ),
                            ));
                        }
                        a
                    }
                };
                Roughness::ShapingFilter { gd_n0_m3, a_per_m }
            }
            RoughnessKind::Harmonic => {
                let gd_n0_m3 = self.level()?;
                let waviness = in_range(
                    "waviness",
                    plausible::WAVINESS,
                    self.waviness.unwrap_or(DEFAULT_WAVINESS),
                )?;
                let n_min = in_range(
                    "n_min_cycles_per_m",
                    plausible::BAND_EDGE_CYCLES_PER_M,
                    self.n_min_cycles_per_m
                        .unwrap_or(DEFAULT_N_MIN_CYCLES_PER_M),
                )?;
                let n_max = in_range(
                    "n_max_cycles_per_m",
                    plausible::BAND_EDGE_CYCLES_PER_M,
                    self.n_max_cycles_per_m
                        .unwrap_or(DEFAULT_N_MAX_CYCLES_PER_M),
                )?;
                if n_max <= n_min {
                    return Err(error(
                        "n_max_cycles_per_m",
                        format!("must exceed n_min_cycles_per_m = {n_min} (got {n_max})"),
                    ));
                }
                let nyquist = 0.5 / spacing_m;
                if n_max > nyquist {
                    return Err(error(
                        "n_max_cycles_per_m",
                        format!(
                            "{n_max} cycles/m exceeds the grid's Nyquist frequency \
                             1/(2 spacing_m) = {nyquist} cycles/m"
                        ),
                    ));
                }
                let components = self.components.unwrap_or(DEFAULT_COMPONENTS);
                if !(1..=MAX_COMPONENTS).contains(&components) {
                    return Err(error(
                        "components",
                        format!("must be between 1 and {MAX_COMPONENTS} (got {components})"),
                    ));
                }
                Roughness::Harmonic {
                    gd_n0_m3,
                    waviness,
                    n_min_cycles_per_m: n_min,
                    n_max_cycles_per_m: n_max,
                    components,
                }
            }
        };

        let tracks = match (
            self.tracks.unwrap_or(TracksKind::Independent),
            self.coherence,
        ) {
            (TracksKind::Coherent, Some(c)) => Tracks::Coherent {
                coherence: in_range("coherence", plausible::COHERENCE, c)?,
            },
            (TracksKind::Coherent, None) => {
                return Err(error("coherence", "is required with tracks = \"coherent\""));
            }
            (_, Some(_)) => {
                return Err(error(
                    "coherence",
                    "only applies with tracks = \"coherent\"",
                ));
            }
            (TracksKind::Independent, None) => Tracks::Independent,
            (TracksKind::Identical, None) => Tracks::Identical,
        };

        let obstacles = self.obstacles.as_deref().unwrap_or_default();
        if obstacles.len() > plausible::MAX_OBSTACLES {
            return Err(error(
                "obstacles",
                format!(
                    "{} obstacles: at most {} fit on one road",
                    obstacles.len(),
                    plausible::MAX_OBSTACLES
                ),
            ));
        }
        Ok(Terrain {
            roughness,
            tracks,
            spacing_m,
            ramp_m,
            seed: self.seed.unwrap_or(DEFAULT_SEED),
            envelope: self
                .envelope
                .as_ref()
                .map_or(Ok(default_envelope()), EnvelopeSpec::validate)?,
            obstacles: obstacles
                .iter()
                .enumerate()
                .map(|(i, o)| o.validate(i))
                .collect::<Result<_, _>>()?,
        })
    }

    /// `G_d(n0)` from exactly one of `class` / `gd_n0_m3` (class H when neither is given).
    fn level(&self) -> Result<f64, SpecError> {
        match (self.class, self.gd_n0_m3) {
            (Some(_), Some(_)) => Err(error(
                "gd_n0_m3",
                "give either `class` or `gd_n0_m3`, not both",
            )),
            (Some(class), None) => Ok(class.gd_n0_m3()),
            (None, Some(gd)) => in_range("gd_n0_m3", plausible::GD_N0_M3, gd),
            (None, None) => Ok(DEFAULT_CLASS.gd_n0_m3()),
        }
    }
}

fn default_envelope() -> Envelope {
    Envelope::Disc {
        radius_m: DEFAULT_RADIUS_M,
        pitch_m: DEFAULT_PITCH_M,
    }
}

impl EnvelopeSpec {
    /// Checks the keys of the chosen kind (disc when `kind` is absent) and fills defaults.
    pub fn validate(&self) -> Result<Envelope, SpecError> {
        let kind = self.kind.unwrap_or(EnvelopeKind::Disc);
        let key = |name: &str| format!("envelope.{name}");
        let disc = kind == EnvelopeKind::Disc;
        let average = kind == EnvelopeKind::MovingAverage;
        for (name, is_set, applies, kinds) in [
            ("radius_m", self.radius_m.is_some(), disc, &["disc"]),
            ("pitch_m", self.pitch_m.is_some(), disc, &["disc"]),
            (
                "window_m",
                self.window_m.is_some(),
                average,
                &["moving-average"],
            ),
        ] {
            if !applies {
                only_for(&key(name), is_set, kinds)?;
            }
        }
        Ok(match kind {
            EnvelopeKind::None => Envelope::None,
            EnvelopeKind::MovingAverage => Envelope::MovingAverage {
                window_m: in_range(
                    &key("window_m"),
                    plausible::WINDOW_M,
                    self.window_m.unwrap_or(DEFAULT_WINDOW_M),
                )?,
            },
            EnvelopeKind::Disc => Envelope::Disc {
                radius_m: in_range(
                    &key("radius_m"),
                    plausible::RADIUS_M,
                    self.radius_m.unwrap_or(DEFAULT_RADIUS_M),
                )?,
                pitch_m: in_range(
                    &key("pitch_m"),
                    plausible::PITCH_M,
                    self.pitch_m.unwrap_or(DEFAULT_PITCH_M),
                )?,
            },
        })
    }
}

/// The obstacle named by `kind` in `[[terrain.obstacles]]`.
#[derive(Deserialize, Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ObstacleKind {
    HalfRound,
    Step,
    Trench,
    Ramp,
    Washboard,
}

/// The track lines an obstacle covers, as written in TOML.
#[derive(Deserialize, Serialize, Clone, Copy, Debug, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum ObstacleTracksKind {
    Both,
    Left,
    Right,
}

/// One `[[terrain.obstacles]]` entry as read from TOML; `kind` and `at_m` are required, the
/// dimensions are those of the kind (see [`ObstacleShape`]), `tracks` defaults to both.
#[derive(Deserialize, Serialize, Clone, Debug, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    pub kind: ObstacleKind,
    /// Leading edge, m from the start of the road.
    pub at_m: f64,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tracks: Option<ObstacleTracksKind>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub height_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub depth_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub width_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub wavelength_m: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cycles: Option<u32>,
}

impl ObstacleSpec {
    /// Checks entry `index` of the list: the keys of its kind, each required and in range.
    pub fn validate(&self, index: usize) -> Result<Obstacle, SpecError> {
        let key = |name: &str| format!("obstacles[{index}].{name}");
        let kind_name = match self.kind {
            ObstacleKind::HalfRound => "half-round",
            ObstacleKind::Step => "step",
            ObstacleKind::Trench => "trench",
            ObstacleKind::Ramp => "ramp",
            ObstacleKind::Washboard => "washboard",
        };
        use ObstacleKind::*;
        let fields: [(&str, bool, &[ObstacleKind]); 7] = [
            (
                "height_m",
                self.height_m.is_some(),
                &[HalfRound, Step, Ramp],
            ),
            ("depth_m", self.depth_m.is_some(), &[Trench]),
            ("width_m", self.width_m.is_some(), &[Trench]),
            ("length_m", self.length_m.is_some(), &[Ramp]),
            ("amplitude_m", self.amplitude_m.is_some(), &[Washboard]),
            ("wavelength_m", self.wavelength_m.is_some(), &[Washboard]),
            ("cycles", self.cycles.is_some(), &[Washboard]),
        ];
        for (name, is_set, kinds) in fields {
            let applies = kinds.contains(&self.kind);
            if is_set && !applies {
                return Err(error(
                    &key(name),
                    format!("`{name}` does not apply to kind = \"{kind_name}\""),
                ));
            }
            if !is_set && applies {
                return Err(error(
                    &key(name),
                    format!("is required with kind = \"{kind_name}\""),
                ));
            }
        }
        let req = |v: Option<f64>| v.unwrap_or(f64::NAN);
        let shape = match self.kind {
            HalfRound => ObstacleShape::HalfRound {
                height_m: req(self.height_m),
            },
            Step => ObstacleShape::Step {
                height_m: req(self.height_m),
            },
            Trench => ObstacleShape::Trench {
                depth_m: req(self.depth_m),
                width_m: req(self.width_m),
            },
            Ramp => ObstacleShape::Ramp {
                height_m: req(self.height_m),
                length_m: req(self.length_m),
            },
            Washboard => ObstacleShape::Washboard {
                amplitude_m: req(self.amplitude_m),
                wavelength_m: req(self.wavelength_m),
                cycles: self.cycles.unwrap_or(0),
            },
        };
        let obstacle = Obstacle {
            shape,
            at_m: self.at_m,
            tracks: match self.tracks.unwrap_or(ObstacleTracksKind::Both) {
                ObstacleTracksKind::Both => ObstacleTracks::Both,
                ObstacleTracksKind::Left => ObstacleTracks::Left,
                ObstacleTracksKind::Right => ObstacleTracks::Right,
            },
        };
        obstacle
            .check()
            .map_err(|e| error(&key(e.field), e.reason))?;
        Ok(obstacle)
    }
}
