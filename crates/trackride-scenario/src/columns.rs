//! The columns of a run's time series, each named once with its unit and meaning: the columns
//! every run has, the speed columns of a run whose speed varies, and the per-station
//! quantities named `<prefix><station id><suffix>`. [`SeriesLayout`](crate::SeriesLayout)
//! names its columns from this table, the command line takes the units row and the Parquet
//! units from it, and the report finds the stations of a header with its affixes.
//! docs/OUTPUTS.md lists the same table (test `every_output_is_documented`).

/// A column's unit as the units row writes it (ASCII: `m/s^2`, `N m`), and what it holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Meaning {
    pub unit: &'static str,
    pub description: &'static str,
}

/// A column named once per run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Column {
    pub name: &'static str,
    pub meaning: Meaning,
}

const fn column(name: &'static str, unit: &'static str, description: &'static str) -> Column {
    Column {
        name,
        meaning: Meaning { unit, description },
    }
}

/// The time, distance, hull and driver columns every run starts with, in order.
pub const HULL: [Column; 10] = [
    column("t", "s", "time"),
    column("distance", "m", "distance travelled by the leading wheel"),
    column(
        "bounce",
        "m",
        "vertical displacement of the hull's CG, up positive",
    ),
    column("pitch", "rad", "hull pitch, nose down positive"),
    column("roll", "rad", "hull roll, left side up positive"),
    column("bounce_acc", "m/s^2", "vertical acceleration of the CG"),
    column("pitch_acc", "rad/s^2", "pitch acceleration"),
    column("roll_acc", "rad/s^2", "roll acceleration"),
    column(
        "driver_acc",
        "m/s^2",
        "the driver's vertical acceleration (Table 2, ride comfort)",
    ),
    column("driver_disp", "m", "the driver's vertical displacement"),
];

/// The columns a run whose speed varies ends with (MODEL.md §11), in order.
pub const SPEED: [Column; 2] = [
    column(
        "speed",
        "m/s",
        "forward speed (runs whose speed varies, `[speed]`; MODEL.md §11)",
    ),
    column(
        "longitudinal_acc",
        "m/s^2",
        "forward acceleration a_x, braking negative (runs whose speed varies)",
    ),
];

/// What a per-station column holds; its column is `<prefix><station id><suffix>`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum StationQuantity {
    /// Total arm angle from the downward vertical, rad.
    ArmAngle,
    /// Ground contact force under the wheel, N.
    PadForce,
    /// Gas pressure of a hydro-gas unit, bar gauge.
    GasPressure,
    /// Torque of a torsion bar, N·m.
    BarTorque,
    /// Terrain height under the wheel, m.
    Road,
    /// Power the damper dissipates, W.
    DamperPower,
    /// Coefficient a semi-active damper applies, N·s/m (MODEL.md §10).
    Damping,
    /// Force of an active actuator along the strut, N.
    ActuatorForce,
    /// Power an active actuator delivers, W.
    ActuatorPower,
}

/// One per-station quantity's column: the name around the station id, and its meaning.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StationColumn {
    pub prefix: &'static str,
    pub suffix: &'static str,
    pub meaning: Meaning,
}

const fn station(
    prefix: &'static str,
    suffix: &'static str,
    unit: &'static str,
    description: &'static str,
) -> StationColumn {
    StationColumn {
        prefix,
        suffix,
        meaning: Meaning { unit, description },
    }
}

impl StationQuantity {
    pub const ALL: [StationQuantity; 9] = [
        StationQuantity::ArmAngle,
        StationQuantity::PadForce,
        StationQuantity::GasPressure,
        StationQuantity::BarTorque,
        StationQuantity::Road,
        StationQuantity::DamperPower,
        StationQuantity::Damping,
        StationQuantity::ActuatorForce,
        StationQuantity::ActuatorPower,
    ];

    /// The table of the per-station columns.
    pub const fn column(self) -> StationColumn {
        match self {
            StationQuantity::ArmAngle => station(
                "arm_angle_",
                "_rad",
                "rad",
                "total trailing-arm angle from the downward vertical (not a deviation)",
            ),
            StationQuantity::PadForce => station(
                "pad_force_",
                "_n",
                "N",
                "ground contact force under the wheel (0 when it is off the ground)",
            ),
            StationQuantity::GasPressure => station(
                "gas_pressure_",
                "_bar",
                "bar",
                "gas pressure of the station's hydro-gas unit",
            ),
            StationQuantity::BarTorque => station(
                "bar_torque_",
                "_n_m",
                "N m",
                "torque of the station's torsion bar (stations sprung by a torsion bar, instead of gas pressure)",
            ),
            StationQuantity::Road => station(
                "road_",
                "_m",
                "m",
                "enveloped terrain height under the wheel",
            ),
            StationQuantity::DamperPower => station(
                "damper_power_",
                "_w",
                "W",
                "power the station's damper dissipates (≥ 0; every station)",
            ),
            StationQuantity::Damping => station(
                "damping_",
                "_n_s_per_m",
                "N s/m",
                "the coefficient a semi-active damper applies (controlled stations, MODEL.md §10)",
            ),
            StationQuantity::ActuatorForce => station(
                "actuator_force_",
                "_n",
                "N",
                "an active actuator's force along the strut, extending positive (controlled stations)",
            ),
            StationQuantity::ActuatorPower => station(
                "actuator_power_",
                "_w",
                "W",
                "power the actuator delivers, F_a (v_s − v_w): positive when it drives the motion",
            ),
        }
    }

    /// The column of this quantity at station `id`.
    pub fn name(self, id: impl std::fmt::Display) -> String {
        let StationColumn { prefix, suffix, .. } = self.column();
        format!("{prefix}{id}{suffix}")
    }

    /// The station id if `column` is this quantity's column of a station (an id is one or
    /// more ASCII letters and digits).
    pub fn station_of(self, column: &str) -> Option<&str> {
        let StationColumn { prefix, suffix, .. } = self.column();
        let id = column.strip_prefix(prefix)?.strip_suffix(suffix)?;
        let plausible = !id.is_empty() && id.chars().all(|c| c.is_ascii_alphanumeric());
        plausible.then_some(id)
    }

    /// The quantity and station of a per-station column, or None.
    pub fn of(column: &str) -> Option<(StationQuantity, &str)> {
        StationQuantity::ALL
            .into_iter()
            .find_map(|q| Some((q, q.station_of(column)?)))
    }
}

/// The unit and meaning of a column, or None for a name trackride does not write.
pub fn meaning_of(column: &str) -> Option<Meaning> {
    if let Some(c) = HULL.iter().chain(&SPEED).find(|c| c.name == column) {
        return Some(c.meaning);
    }
    StationQuantity::of(column).map(|(q, _)| q.column().meaning)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn columns_are_found_by_name_and_stations_by_their_affixes() {
        assert_eq!(meaning_of("pitch_acc").unwrap().unit, "rad/s^2");
        assert_eq!(meaning_of("longitudinal_acc").unwrap().unit, "m/s^2");
        assert_eq!(meaning_of("damping_L2_n_s_per_m").unwrap().unit, "N s/m");
        assert_eq!(meaning_of("actuator_force_R1_n").unwrap().unit, "N");
        assert_eq!(meaning_of("actuator_power_R1_w").unwrap().unit, "W");
        assert_eq!(meaning_of("pad_force_R12_n").unwrap().unit, "N");
        assert_eq!(meaning_of("bar_torque_L3_n_m").unwrap().unit, "N m");
        assert_eq!(meaning_of("road_L1_m").unwrap().unit, "m");
        assert_eq!(meaning_of("gas_pressure__bar"), None);
        assert_eq!(meaning_of("gas_pressure_L-1_bar"), None);
        assert_eq!(meaning_of("speed_kmh"), None);
        assert_eq!(
            StationQuantity::of("bar_torque_R5_n_m"),
            Some((StationQuantity::BarTorque, "R5"))
        );
        assert_eq!(
            StationQuantity::of("actuator_force_L7_n"),
            Some((StationQuantity::ActuatorForce, "L7"))
        );
    }

    #[test]
    fn each_station_column_belongs_to_one_quantity_and_names_round_trip() {
        for q in StationQuantity::ALL {
            for id in ["L1", "R12", "X3a"] {
                let name = q.name(id);
                let owners: Vec<StationQuantity> = StationQuantity::ALL
                    .into_iter()
                    .filter(|k| k.station_of(&name).is_some())
                    .collect();
                assert_eq!(owners, [q], "{name}");
                assert_eq!(StationQuantity::of(&name), Some((q, id)));
                assert_eq!(meaning_of(&name), Some(q.column().meaning));
            }
            assert!(
                HULL.iter()
                    .chain(&SPEED)
                    .all(|c| q.station_of(c.name).is_none())
            );
            // no prefix begins another: a column can be read as one quantity only
            for k in StationQuantity::ALL.into_iter().filter(|&k| k != q) {
                assert!(
                    !q.column().prefix.starts_with(k.column().prefix),
                    "{q:?} {k:?}"
                );
            }
        }
    }
}
