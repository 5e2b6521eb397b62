//! The report reads the stations of any header a run writes with the column table the run
//! names its columns from: every per-station column of the paper tank, the M113 and an M113
//! with a semi-active or an active controller, speed columns included, lands at its station
//! as the quantity it holds, and the stations come in the vehicle's order.

use trackride_core::Prepared;
use trackride_core::vehicle::VehicleSpec;
use trackride_report::{HULL_COLUMNS, StationQuantity, read_run_record};
use trackride_scenario::control::ControlSpec;
use trackride_scenario::{ModelKind, SeriesLayout, VehicleModel};

/// The columns a run of `vehicle` writes under `control` (a `[control]` table, or none).
fn header(vehicle: &str, control: Option<&str>) -> (Vec<String>, Vec<String>) {
    let spec: VehicleSpec = toml::from_str(vehicle).unwrap();
    let prepared = Prepared::new(spec.validate().unwrap()).unwrap();
    let control = control.map(|c| {
        toml::from_str::<ControlSpec>(c)
            .unwrap()
            .validate()
            .unwrap()
    });
    let model = VehicleModel::new(prepared, ModelKind::Paper)
        .unwrap()
        .with_control(control.as_ref())
        .unwrap();
    let v = &model.prepared.vehicle;
    let ids = v.stations.iter().map(|s| s.id.to_string()).collect();
    let layout = SeriesLayout::with_control(v, model.controller.as_ref()).with_speed(true);
    (layout.names().to_vec(), ids)
}

/// A short record under `names`: increasing time, arbitrary finite values.
fn csv(names: &[String]) -> String {
    let mut s = names.join(",") + "\n";
    for i in 0..40 {
        let t = i as f64 * 0.01;
        let row: Vec<String> = (0..names.len())
            .map(|c| if c == 0 { t } else { (c as f64 * t).sin() }.to_string())
            .collect();
        s += &(row.join(",") + "\n");
    }
    s
}

#[test]
fn every_station_column_of_a_run_header_is_read_at_its_station() {
    let paper = include_str!("../../../examples/paper-vehicle-a.toml");
    let m113 = include_str!("../../../examples/m113-vehicle.toml");
    let semi = "law = \"skyhook\"\nc_sky_n_s_per_m = 2e4\nc_min_n_s_per_m = 2e3\nc_max_n_s_per_m = 3e4\nstations = [\"L1\", \"R2\"]";
    let active = "law = \"active-skyhook\"\nc_sky_n_s_per_m = 2e4\nforce_max_n = 2e4";
    let mut quantities = std::collections::BTreeSet::new();
    for (vehicle, control) in [
        (paper, None),
        (m113, None),
        (m113, Some(semi)),
        (m113, Some(active)),
    ] {
        let (names, ids) = header(vehicle, control);
        let r = read_run_record(csv(&names).as_bytes(), "timeseries.csv", 0.0).unwrap();
        let read: Vec<&str> = r.stations.iter().map(|s| s.id.as_str()).collect();
        assert_eq!(read, ids);
        let mut placed = 0;
        for st in &r.stations {
            for &(q, c) in &st.columns {
                assert_eq!(names[c], q.name(&st.id), "{control:?}");
                quantities.insert(q);
                placed += 1;
            }
            assert!(st.column(StationQuantity::PadForce).is_some());
        }
        // all but the hull, driver and speed columns belong to a station
        assert_eq!(placed, names.len() - HULL_COLUMNS.len() - 2, "{control:?}");
    }
    assert_eq!(
        quantities.into_iter().collect::<Vec<_>>(),
        StationQuantity::ALL
    );
}
