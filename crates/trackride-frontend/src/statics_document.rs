//! The static equilibrium of a vehicle as `trackride static --json` prints it and
//! `trackride.static` returns it: per station the arm angle, wheel rise, bump travel, load
//! and the quantities of its unit kind (gas pressure and volume, or bar torque); the hull's
//! attitude; the weight and the largest force residual.

use serde::Serialize;
use trackride_core::statics::StaticSolution;
use trackride_core::units::{M3_PER_L, PA_PER_BAR};
use trackride_core::vehicle::{Side, Vehicle};

#[derive(Serialize)]
pub struct StationJson {
    /// The station's name ("L1"; docs/OUTPUTS.md).
    pub id: String,
    pub side: Side,
    pub station: usize,
    /// "hydro-gas" or "torsion-bar".
    pub unit: &'static str,
    /// "piston" or "rotary".
    pub damper: &'static str,
    pub arm_angle_deg: f64,
    pub wheel_rise_mm: f64,
    pub bump_travel_mm: f64,
    pub wheel_load_n: f64,
    /// The unit's torque about the pivot, resisting bump.
    pub spring_torque_n_m: f64,
    /// Hydro-gas units only.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gas_pressure_bar: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gas_volume_l: Option<f64>,
    /// Torsion bars only: the bar's torque (the same as spring_torque_n_m).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bar_torque_n_m: Option<f64>,
    pub topped_out: bool,
    /// The wheel carries no load at rest.
    pub hanging: bool,
}

#[derive(Serialize)]
pub struct HullJson {
    pub pitch_deg: f64,
    pub roll_deg: f64,
    pub heave_mm: f64,
}

#[derive(Serialize)]
pub struct StaticJson {
    pub vehicle: String,
    pub weight_n: f64,
    pub max_residual_n: f64,
    pub stations: Vec<StationJson>,
    pub hull: HullJson,
}

/// The document of `v` at its equilibrium `st`.
pub fn to_json(v: &Vehicle, st: &StaticSolution) -> StaticJson {
    StaticJson {
        vehicle: v.name.clone(),
        weight_n: v.weight_n(),
        max_residual_n: st.residuals.iter().fold(0.0, |m, r| m.max(r.abs())),
        stations: st
            .stations
            .iter()
            .zip(&v.stations)
            .map(|(s, station)| {
                let bar = matches!(
                    station.spring,
                    trackride_core::suspension::Spring::TorsionBar(_)
                );
                StationJson {
                    id: s.id.to_string(),
                    side: s.id.side,
                    station: s.id.number,
                    unit: station.spring.kind(),
                    damper: station.damper.kind(),
                    arm_angle_deg: s.arm_angle_rad.to_degrees(),
                    wheel_rise_mm: s.wheel_rise_m * 1e3,
                    bump_travel_mm: s.bump_travel_m * 1e3,
                    wheel_load_n: s.wheel_load_n,
                    spring_torque_n_m: s.spring_torque_n_m,
                    gas_pressure_bar: s.gas_gauge_pressure_pa.map(|p| p / PA_PER_BAR),
                    gas_volume_l: s.gas.map(|g| g.volume_m3 / M3_PER_L),
                    bar_torque_n_m: bar.then_some(s.spring_torque_n_m),
                    topped_out: s.topped_out,
                    hanging: s.hanging,
                }
            })
            .collect(),
        hull: HullJson {
            pitch_deg: st.pitch_rad.to_degrees(),
            roll_deg: st.roll_rad.to_degrees(),
            heave_mm: st.heave_m * 1e3,
        },
    }
}
