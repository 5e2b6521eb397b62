//! The vehicle file as written by users (TOML), before validation. MODEL.md §8-9 give the
//! defaults; `VehicleSpec::default()` is the paper's tank with the charging pressures of
//! case A. Keys that belong to one unit or damper kind are optional here; validation asks
//! for them where a station has that kind and refuses them where none has.

use super::per_station::PerStation;
use serde::{Deserialize, Serialize};

#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct VehicleSpec {
    #[serde(default)]
    pub name: String,
    pub hull: HullSpec,
    pub stations: StationsSpec,
    pub suspension: SuspensionSpec,
    pub damper: DamperSpec,
    #[serde(default)]
    pub driver: DriverSpec,
    /// Gravitational acceleration, m/s².
    #[serde(default = "default_gravity")]
    pub gravity_m_s2: f64,
    /// Let a wheel leave the ground (contact force clipped at zero). ASSUMED default true;
    /// the paper's linear pad spring is `false` (MODEL.md §3).
    #[serde(default = "default_true")]
    pub lift_off: bool,
}

/// The sprung mass (hull and turret), paper Table 1.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct HullSpec {
    /// M, kg.
    pub mass_kg: f64,
    /// I, about the CG, kg m².
    pub pitch_inertia_kg_m2: f64,
    /// J, about the CG, kg m².
    pub roll_inertia_kg_m2: f64,
    /// l_CG: CG distance forward of the hull's rear end, m.
    pub cg_from_rear_m: f64,
    /// B_1: lateral distance between the left and right stations, m.
    pub track_width_m: f64,
    /// B_CG: lateral distance from the left stations to the CG, m.
    pub cg_from_left_m: f64,
    /// h_cg: height of the sprung mass's CG above the ground at statics, m (MODEL.md §11;
    /// ASSUMED 1.2 m for the paper tank). Only speed changes use it.
    #[serde(default = "default_h_cg")]
    pub h_cg_m: f64,
}

/// Road-wheel stations and trailing arms (per-station values).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StationsSpec {
    /// n: stations per side, 2..12. Optional: the per-station lists give it too.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub count: Option<usize>,
    /// l_i: arm pivot distance forward of the hull's rear end, m (station 1 is the front).
    pub pivot_from_rear_m: PerStation<f64>,
    /// d_i: vertical distance of the arm pivot below the CG, m.
    pub pivot_below_cg_m: PerStation<f64>,
    /// L: arm length, pivot to wheel centre, m.
    pub arm_length_m: PerStation<f64>,
    /// m: arm + wheel + track share, lumped at the wheel centre, kg.
    pub unsprung_mass_kg: PerStation<f64>,
    /// k_t: road wheel tyre + track pad stiffness, N/m.
    pub pad_stiffness_n_per_m: PerStation<f64>,
    /// α: arm angle from the downward vertical at full rebound, degrees.
    pub rebound_angle_deg: PerStation<f64>,
    /// γ_bump: arm angle at which the bump stop engages, degrees (ASSUMED 78° for the paper tank).
    pub bump_angle_deg: PerStation<f64>,
}

/// Actuator kinematics of a piston line (MODEL.md §3).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum KinematicsSpec {
    /// x = L0 (cos α - cos γ), r = L0 sin γ.
    #[default]
    Lever,
    /// x = L0 (γ - α), r = L0.
    ConstantArm,
}

/// The spring unit kinds (MODEL.md §9).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum SpringKind {
    /// Hydro-gas unit (MODEL.md §3).
    #[default]
    HydroGas,
    /// Torsion bar, T = k_tb (γ - γ_free).
    TorsionBar,
}

/// The damper kinds (MODEL.md §9).
#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum DamperKind {
    /// Along the piston line, torque c r(γ)² ψ̇.
    #[default]
    Piston,
    /// At the pivot, torque c_rot ψ̇.
    Rotary,
}

/// Spring units and end stops. The hydro-gas keys (MODEL.md §3; construction ASSUMED) apply
/// where `kind` is "hydro-gas", the torsion-bar keys where it is "torsion-bar"; `kinematics`
/// and `lever_arm_m` (the piston line) where a station has a hydro-gas unit or a piston damper.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct SuspensionSpec {
    /// Unit kind per station: "hydro-gas" (default) or "torsion-bar".
    #[serde(default = "default_spring_kind")]
    pub kind: PerStation<SpringKind>,
    /// Rebound and bump stop stiffness about the pivot, N m/rad (ASSUMED 2e6 for the paper tank).
    pub stop_stiffness_n_m_per_rad: PerStation<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<KinematicsSpec>,
    /// L0: actuator lever (perpendicular distance from the piston line to the pivot), m.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lever_arm_m: Option<PerStation<f64>>,
    /// A: piston area, m² (ASSUMED 0.0115 for the paper tank).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub piston_area_m2: Option<PerStation<f64>>,
    /// V_c: gas volume at full rebound, litres (ASSUMED 1.33).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gas_volume_l: Option<PerStation<f64>>,
    /// P_c: gauge charging pressure at full rebound, bar.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub charging_pressure_bar: Option<PerStation<f64>>,
    /// Polytropic index of slow (static) compression (ASSUMED 1.0, isothermal).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_static: Option<f64>,
    /// Polytropic index of ride motion about the static state (ASSUMED 1.4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub n_ride: Option<f64>,
    /// Atmospheric pressure, bar absolute (1.013).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub atmospheric_pressure_bar: Option<f64>,
    /// k_tb: torsion-bar rate, N m/rad.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar_rate_n_m_per_rad: Option<PerStation<f64>>,
    /// γ_free: arm angle at which the bar carries no torque, degrees.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bar_free_angle_deg: Option<PerStation<f64>>,
}

impl SuspensionSpec {
    /// Every station on a torsion bar of `rate_n_m_per_rad`, free at `free_angle_deg`, and the
    /// hydro-gas unit's keys removed (MODEL.md §9). `kinematics` and `lever_arm_m` stay: they
    /// also serve piston dampers.
    pub fn set_torsion_bars(
        &mut self,
        rate_n_m_per_rad: PerStation<f64>,
        free_angle_deg: PerStation<f64>,
    ) {
        self.kind = PerStation::uniform(SpringKind::TorsionBar);
        self.piston_area_m2 = None;
        self.gas_volume_l = None;
        self.charging_pressure_bar = None;
        self.n_static = None;
        self.n_ride = None;
        self.atmospheric_pressure_bar = None;
        self.bar_rate_n_m_per_rad = Some(rate_n_m_per_rad);
        self.bar_free_angle_deg = Some(free_angle_deg);
    }
}

/// Dampers (MODEL.md §9): a coefficient for both directions of the arm's motion, or separate
/// bump and rebound coefficients; 0 is no damper at that station.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DamperSpec {
    /// Damper kind per station: "piston" (default) or "rotary".
    #[serde(default = "default_damper_kind")]
    pub kind: PerStation<DamperKind>,
    /// Piston dampers: c, N s/m along the piston, both directions (paper Table 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coefficient_n_s_per_m: Option<PerStation<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_coefficient_n_s_per_m: Option<PerStation<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_coefficient_n_s_per_m: Option<PerStation<f64>>,
    /// Rotary dampers: c_rot, N m s/rad at the pivot, both directions.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coefficient_n_m_s_per_rad: Option<PerStation<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_coefficient_n_m_s_per_rad: Option<PerStation<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_coefficient_n_m_s_per_rad: Option<PerStation<f64>>,
}

/// Driver's seat point for the reported vertical acceleration (ASSUMED 2.0 m ahead of the CG).
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct DriverSpec {
    /// Distance ahead of the CG, m.
    #[serde(default = "default_driver_x")]
    pub x_m: f64,
    /// Lateral offset from the CG, m, positive to the left.
    #[serde(default)]
    pub y_m: f64,
}

impl Default for DriverSpec {
    fn default() -> Self {
        DriverSpec {
            x_m: default_driver_x(),
            y_m: 0.0,
        }
    }
}

fn default_gravity() -> f64 {
    9.81
}
fn default_true() -> bool {
    true
}
fn default_h_cg() -> f64 {
    1.2
}
fn default_driver_x() -> f64 {
    2.0
}
fn default_spring_kind() -> PerStation<SpringKind> {
    PerStation::Uniform(SpringKind::HydroGas)
}
fn default_damper_kind() -> PerStation<DamperKind> {
    PerStation::Uniform(DamperKind::Piston)
}

/// Charging pressures of the paper's case A (85 bar at stations 1, 2, 6, 7; 75 bar at 3-5).
pub const CASE_A_PRESSURES_BAR: [f64; 7] = [85.0, 85.0, 75.0, 75.0, 75.0, 85.0, 85.0];
/// Charging pressures of the paper's case B (110 / 105 bar).
pub const CASE_B_PRESSURES_BAR: [f64; 7] = [110.0, 110.0, 105.0, 105.0, 105.0, 110.0, 110.0];

impl VehicleSpec {
    /// The paper's tank (Table 1 plus the ASSUMED values of MODEL.md §8) with the given
    /// charging pressures (front to rear, both sides).
    pub fn paper(charging_pressure_bar: [f64; 7]) -> Self {
        let first_differs = |a: f64, b: f64| PerStation::both_sides([a, b, b, b, b, b, b]);
        VehicleSpec {
            name: String::new(),
            hull: HullSpec {
                mass_kg: 50200.0,
                pitch_inertia_kg_m2: 4.5e5,
                roll_inertia_kg_m2: 6.8e4,
                cg_from_rear_m: 2.67,
                track_width_m: 2.25,
                cg_from_left_m: 1.137,
                h_cg_m: default_h_cg(),
            },
            stations: StationsSpec {
                count: None,
                pivot_from_rear_m: PerStation::both_sides([
                    5.44, 4.62, 3.79, 2.97, 2.15, 1.32, 0.50,
                ]),
                pivot_below_cg_m: first_differs(0.25, 0.3),
                arm_length_m: PerStation::uniform(0.55),
                unsprung_mass_kg: PerStation::uniform(400.0),
                pad_stiffness_n_per_m: PerStation::uniform(8.0e6),
                rebound_angle_deg: first_differs(20.36, 32.0),
                bump_angle_deg: PerStation::uniform(78.0),
            },
            suspension: SuspensionSpec {
                kind: default_spring_kind(),
                stop_stiffness_n_m_per_rad: PerStation::uniform(2.0e6),
                kinematics: Some(KinematicsSpec::Lever),
                lever_arm_m: Some(PerStation::uniform(0.137)),
                piston_area_m2: Some(PerStation::uniform(0.0115)),
                gas_volume_l: Some(PerStation::uniform(1.33)),
                charging_pressure_bar: Some(PerStation::both_sides(charging_pressure_bar)),
                n_static: Some(1.0),
                n_ride: Some(1.4),
                atmospheric_pressure_bar: Some(1.013),
                bar_rate_n_m_per_rad: None,
                bar_free_angle_deg: None,
            },
            damper: DamperSpec {
                kind: default_damper_kind(),
                coefficient_n_s_per_m: Some(PerStation::uniform(4.0e5)),
                bump_coefficient_n_s_per_m: None,
                rebound_coefficient_n_s_per_m: None,
                coefficient_n_m_s_per_rad: None,
                bump_coefficient_n_m_s_per_rad: None,
                rebound_coefficient_n_m_s_per_rad: None,
            },
            driver: DriverSpec::default(),
            gravity_m_s2: 9.81,
            lift_off: true,
        }
    }
}

impl Default for VehicleSpec {
    fn default() -> Self {
        VehicleSpec::paper(CASE_A_PRESSURES_BAR)
    }
}
