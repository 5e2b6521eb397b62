//! The time series of a run: one row of named columns per output sample, as
//! `timeseries.csv` writes it and the bindings return it, with the names, units and meanings
//! of the column table ([`columns`](crate::columns)). Per-station columns follow the vehicle:
//! the arm angle, pad force and road height at every station, the gas pressure at the
//! stations with a hydro-gas unit, the bar torque at those with a torsion bar, and the damper
//! power at every station, in that order of quantities. Under a controller (MODEL.md §10), the
//! controlled stations add a semi-active damper's applied coefficient, or an active
//! actuator's force and the power it delivers.

use crate::columns::{self, StationQuantity};
use trackride_control::StationController;
use trackride_core::Sample;
use trackride_core::suspension::Spring;
use trackride_core::units::PA_PER_BAR;
use trackride_core::vehicle::Vehicle;

/// The names of the hull and driver columns ([`columns::HULL`]), in order.
pub const HULL_COLUMNS: [&str; 10] = {
    let mut names = [""; 10];
    let mut k = 0;
    while k < names.len() {
        names[k] = columns::HULL[k].name;
        k += 1;
    }
    names
};

/// Which columns a vehicle's run has, and how a sample fills them.
#[derive(Clone, Debug, PartialEq)]
pub struct SeriesLayout {
    names: Vec<String>,
    /// Stations with a hydro-gas unit, and with a torsion bar.
    gas: Vec<usize>,
    bar: Vec<usize>,
    /// Controlled stations with a semi-active damper, and with an actuator.
    semi_active: Vec<usize>,
    active: Vec<usize>,
    /// The speed columns (a run whose speed varies).
    speed: bool,
}

impl SeriesLayout {
    pub fn new(v: &Vehicle) -> SeriesLayout {
        let kind = |want: fn(&Spring) -> bool| -> Vec<usize> {
            (0..v.stations.len())
                .filter(|&k| want(&v.stations[k].spring))
                .collect()
        };
        let gas = kind(|s| matches!(s, Spring::HydroGas(_)));
        let bar = kind(|s| matches!(s, Spring::TorsionBar(_)));
        let mut names: Vec<String> = HULL_COLUMNS.iter().map(|s| s.to_string()).collect();
        let all: Vec<usize> = (0..v.stations.len()).collect();
        for (q, stations) in [
            (StationQuantity::ArmAngle, &all),
            (StationQuantity::PadForce, &all),
            (StationQuantity::GasPressure, &gas),
            (StationQuantity::Road, &all),
            (StationQuantity::BarTorque, &bar),
            (StationQuantity::DamperPower, &all),
        ] {
            names.extend(stations.iter().map(|&k| q.name(v.stations[k].id)));
        }
        SeriesLayout {
            names,
            gas,
            bar,
            semi_active: Vec::new(),
            active: Vec::new(),
            speed: false,
        }
    }

    /// The columns of `v` under `controller`.
    pub fn with_control(v: &Vehicle, controller: Option<&StationController>) -> SeriesLayout {
        let mut layout = SeriesLayout::new(v);
        let Some(c) = controller else {
            return layout;
        };
        let stations: Vec<usize> = c.stations().collect();
        let active = c.law().is_active();
        let quantities: &[StationQuantity] = if active {
            &[
                StationQuantity::ActuatorForce,
                StationQuantity::ActuatorPower,
            ]
        } else {
            &[StationQuantity::Damping]
        };
        for q in quantities {
            let names = stations.iter().map(|&k| q.name(v.stations[k].id));
            layout.names.extend(names);
        }
        if active {
            layout.active = stations;
        } else {
            layout.semi_active = stations;
        }
        layout
    }

    /// The same columns, and `speed` (m/s) and `longitudinal_acc` (m/s²) last when the speed
    /// varies (MODEL.md §11; a constant-speed run keeps its columns).
    pub fn with_speed(mut self, varies: bool) -> SeriesLayout {
        if varies {
            self.names
                .extend(columns::SPEED.iter().map(|c| c.name.to_string()));
            self.speed = true;
        }
        self
    }

    /// Column names, in order.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// Values per row.
    pub fn len(&self) -> usize {
        self.names.len()
    }

    pub fn is_empty(&self) -> bool {
        self.names.is_empty()
    }

    /// Append the values of one sample, in column order.
    pub fn push_row(&self, s: &Sample<'_>, out: &mut Vec<f64>) {
        let q = s.state;
        let a = s.accelerations;
        out.extend_from_slice(&[
            s.t_s,
            s.distance_m,
            q[0],
            q[1],
            q[2],
            a[0],
            a[1],
            a[2],
            s.driver_acc_m_s2,
            s.driver_disp_m,
        ]);
        let st = s.stations;
        out.extend_from_slice(st.arm_angle_rad());
        out.extend_from_slice(st.contact_force_n());
        let gauge = st.gas_gauge_pressure_pa();
        out.extend(self.gas.iter().map(|&k| gauge[k] / PA_PER_BAR));
        out.extend_from_slice(s.road_m);
        let torque = st.spring_torque_n_m();
        out.extend(self.bar.iter().map(|&k| torque[k]));
        out.extend_from_slice(st.damper_power_w());
        let applied = st.applied_damping_n_s_per_m();
        out.extend(self.semi_active.iter().map(|&k| applied[k]));
        let (force, power) = (st.actuator_force_n(), st.actuator_power_w());
        out.extend(self.active.iter().map(|&k| force[k]));
        out.extend(self.active.iter().map(|&k| power[k]));
        if self.speed {
            out.extend_from_slice(&[s.speed_m_s, s.longitudinal_acc_m_s2]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::vehicle::VehicleSpec;

    #[test]
    fn the_paper_tank_keeps_its_columns_and_a_bar_vehicle_gets_bar_torques() {
        let paper = SeriesLayout::new(&VehicleSpec::default().validate().unwrap());
        let n = paper.names();
        assert_eq!(n[10], "arm_angle_L1_rad");
        assert_eq!(n[10 + 14 + 14], "gas_pressure_L1_bar");
        assert_eq!(n[10 + 3 * 14], "road_L1_m");
        assert_eq!(n[10 + 4 * 14], "damper_power_L1_w");
        assert_eq!(paper.len(), 10 + 5 * 14);
        let m113: VehicleSpec =
            toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
        let bars = SeriesLayout::new(&m113.validate().unwrap());
        assert!(bars.names().iter().all(|c| !c.starts_with("gas_pressure")));
        assert!(bars.names().contains(&"bar_torque_R5_n_m".to_string()));
        assert_eq!(bars.len(), 10 + 5 * 10);
    }
}
