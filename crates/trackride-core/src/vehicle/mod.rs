//! Vehicle description: the TOML spec (`spec`), per-station values and the station layout
//! (`per_station`), the plausible range of every value (`limits`), and the validated model
//! (`Vehicle`) that the statics and dynamics use. Validation (`validate`) rejects impossible
//! and implausible values, naming the key, the station and the reason.

pub mod limits;
mod per_station;
pub mod spec;
mod validate;

pub use per_station::{
    Layout, MAX_PER_SIDE, MAX_STATIONS, MIN_PER_SIDE, PerStation, Side, StationId,
};
pub use spec::{
    CASE_A_PRESSURES_BAR, CASE_B_PRESSURES_BAR, DamperKind, DamperSpec, DriverSpec, HullSpec,
    KinematicsSpec, SpringKind, StationsSpec, SuspensionSpec, VehicleSpec,
};

use crate::suspension::{Damper, Spring, Stops};

/// The sprung mass.
#[derive(Clone, Debug, PartialEq)]
pub struct Hull {
    pub mass_kg: f64,
    pub pitch_inertia_kg_m2: f64,
    pub roll_inertia_kg_m2: f64,
    pub cg_from_rear_m: f64,
    pub track_width_m: f64,
    pub cg_from_left_m: f64,
    /// h_cg: the CG's height above the ground at statics, m (MODEL.md §11).
    pub h_cg_m: f64,
}

/// One road-wheel station: trailing arm and wheel, its spring unit, damper and stops.
#[derive(Clone, Debug, PartialEq)]
pub struct Station {
    pub id: StationId,
    /// l_i, m.
    pub pivot_from_rear_m: f64,
    /// d_i, m.
    pub pivot_below_cg_m: f64,
    /// b_k: lateral offset from the CG, +left (MODEL.md §1), m.
    pub lateral_offset_m: f64,
    /// L, m.
    pub arm_length_m: f64,
    /// m, kg.
    pub unsprung_mass_kg: f64,
    /// k_t, N/m.
    pub pad_stiffness_n_per_m: f64,
    pub spring: Spring,
    pub damper: Damper,
    pub stops: Stops,
}

impl Station {
    /// Longitudinal distance of the pivot ahead of the CG, m.
    pub fn pivot_ahead_of_cg_m(&self, hull: &Hull) -> f64 {
        self.pivot_from_rear_m - hull.cg_from_rear_m
    }
}

/// A validated vehicle. Built only through `VehicleSpec::validate`.
#[derive(Clone, Debug, PartialEq)]
pub struct Vehicle {
    pub name: String,
    pub layout: Layout,
    pub hull: Hull,
    /// Left 1..n, then right 1..n.
    pub stations: Vec<Station>,
    pub driver_x_m: f64,
    pub driver_y_m: f64,
    pub gravity_m_s2: f64,
    pub lift_off: bool,
}

impl Vehicle {
    /// Total mass, hull plus the unsprung masses, kg.
    pub fn total_mass_kg(&self) -> f64 {
        self.hull.mass_kg
            + self
                .stations
                .iter()
                .map(|s| s.unsprung_mass_kg)
                .sum::<f64>()
    }
    /// Weight, N.
    pub fn weight_n(&self) -> f64 {
        self.total_mass_kg() * self.gravity_m_s2
    }
    /// Stations (both sides).
    pub fn station_count(&self) -> usize {
        self.stations.len()
    }
}
