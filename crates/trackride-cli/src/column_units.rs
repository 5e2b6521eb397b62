//! The unit of every `timeseries.csv` column (docs/OUTPUTS.md), for the optional units row
//! under the header (`simulate --units-row`). Per-station columns carry their unit in their
//! name (`pad_force_<id>_n`); the hull and driver columns keep their short names.

/// The hull and driver columns (`SeriesLayout`'s `HULL_COLUMNS`) and their units.
const HULL: &[(&str, &str)] = &[
    ("t", "s"),
    ("distance", "m"),
    ("bounce", "m"),
    ("pitch", "rad"),
    ("roll", "rad"),
    ("bounce_acc", "m/s^2"),
    ("pitch_acc", "rad/s^2"),
    ("roll_acc", "rad/s^2"),
    ("driver_acc", "m/s^2"),
    ("driver_disp", "m"),
    ("speed", "m/s"),
    ("longitudinal_acc", "m/s^2"),
];

/// Per-station column prefixes, the unit suffix of their names, and the unit as written in
/// the units row.
const STATION: &[(&str, &str, &str)] = &[
    ("arm_angle_", "_rad", "rad"),
    ("pad_force_", "_n", "N"),
    ("gas_pressure_", "_bar", "bar"),
    ("bar_torque_", "_n_m", "N m"),
    ("damper_power_", "_w", "W"),
    ("road_", "_m", "m"),
    ("damping_", "_n_s_per_m", "N s/m"),
    ("actuator_force_", "_n", "N"),
    ("actuator_power_", "_w", "W"),
];

/// The unit of a column, or None for a name trackride does not write.
pub fn unit_of(column: &str) -> Option<&'static str> {
    if let Some((_, u)) = HULL.iter().find(|(n, _)| *n == column) {
        return Some(u);
    }
    STATION.iter().find_map(|(prefix, suffix, unit)| {
        let id = column.strip_prefix(prefix)?.strip_suffix(suffix)?;
        (!id.is_empty() && id.chars().all(|c| c.is_ascii_alphanumeric())).then_some(*unit)
    })
}

/// The units row for a header: one unit per column ("" for an unknown one).
pub fn units_row(header: &[String]) -> Vec<&'static str> {
    header.iter().map(|c| unit_of(c).unwrap_or("")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::vehicle::VehicleSpec;
    use trackride_scenario::SeriesLayout;

    #[test]
    fn every_column_written_has_a_unit() {
        for c in trackride_scenario::series::HULL_COLUMNS {
            assert!(unit_of(c).is_some(), "no unit for {c}");
        }
        let m113: VehicleSpec =
            toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
        for spec in [VehicleSpec::default(), m113] {
            let layout = SeriesLayout::new(&spec.validate().unwrap()).with_speed(true);
            for c in layout.names() {
                assert!(unit_of(c).is_some(), "no unit for {c}");
            }
        }
        assert_eq!(unit_of("damping_L2_n_s_per_m"), Some("N s/m"));
        assert_eq!(unit_of("actuator_force_R1_n"), Some("N"));
        assert_eq!(unit_of("actuator_power_R1_w"), Some("W"));
        assert_eq!(unit_of("pad_force_R12_n"), Some("N"));
        assert_eq!(unit_of("bar_torque_L3_n_m"), Some("N m"));
        assert_eq!(unit_of("road_L1_m"), Some("m"));
        assert_eq!(unit_of("gas_pressure__bar"), None);
        assert_eq!(unit_of("speed_kmh"), None);
        let row = units_row(&["t".to_string(), "pitch_acc".to_string()]);
        assert_eq!(row, ["s", "rad/s^2"]);
    }
}
