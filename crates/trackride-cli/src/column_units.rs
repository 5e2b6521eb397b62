//! The unit of every `timeseries.csv` column for the optional units row under the header
//! (`simulate --units-row`) and the units in `timeseries.parquet`'s metadata, from the column
//! table of trackride-scenario (`columns`, listed in docs/OUTPUTS.md).

use trackride_scenario::columns::meaning_of;

/// The units row for a header: one unit per column ("" for an unknown one).
pub fn units_row(header: &[String]) -> Vec<&'static str> {
    header
        .iter()
        .map(|c| meaning_of(c).map_or("", |m| m.unit))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::vehicle::VehicleSpec;
    use trackride_scenario::SeriesLayout;

    #[test]
    fn every_column_written_has_a_unit() {
        let m113: VehicleSpec =
            toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
        for spec in [VehicleSpec::default(), m113] {
            let layout = SeriesLayout::new(&spec.validate().unwrap()).with_speed(true);
            let row = units_row(layout.names());
            assert_eq!(row.len(), layout.len());
            for (c, u) in layout.names().iter().zip(row) {
                assert!(!u.is_empty(), "no unit for {c}");
            }
        }
        let header = ["t", "pitch_acc", "bar_torque_L3_n_m", "speed_kmh"].map(String::from);
        assert_eq!(units_row(&header), ["s", "rad/s^2", "N m", ""]);
    }
}
