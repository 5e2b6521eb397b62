//! The bracketing root search over speed must land where a fine direct sweep of the same metric
//! first crosses the threshold (linear interpolation between sweep points): for the 2.5 g
//! half-round criterion and for the 6 W absorbed-power criterion on the paper's tank.

use trackride_core::{Prepared, vehicle::VehicleSpec};
use trackride_mobility::{
    AbsorbedPowerParameters, Course, LimitSearch, LimitStatus, M_PER_IN, ObstacleCrossing,
    RmsCourse,
};
use trackride_scenario::{ModelKind, VehicleModel};
use trackride_terrain::ObstacleShape;

fn tank() -> VehicleModel {
    let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
    VehicleModel::new(p, ModelKind::Paper).unwrap()
}

/// First crossing of `threshold` by `metric` over `speeds`, interpolated linearly.
fn sweep_crossing(speeds: &[f64], threshold: f64, mut metric: impl FnMut(f64) -> f64) -> f64 {
    let mut prev = (speeds[0], metric(speeds[0]));
    assert!(
        prev.1 < threshold,
        "the sweep must start below the threshold"
    );
    for &v in &speeds[1..] {
        let m = metric(v);
        if m >= threshold {
            return prev.0 + (threshold - prev.1) * (v - prev.0) / (m - prev.1);
        }
        prev = (v, m);
    }
    panic!("no crossing in the sweep");
}

#[test]
fn half_round_limit_equals_the_sweep_crossing() {
    let tank = tank();
    let crossing = ObstacleCrossing::new(ObstacleShape::HalfRound {
        height_m: 10.0 * M_PER_IN,
    });
    let speeds: Vec<f64> = (0..=70).map(|i| 5.0 + 0.5 * f64::from(i)).collect();
    let swept = sweep_crossing(&speeds, 2.5, |v| {
        crossing
            .cross(&tank, v)
            .unwrap()
            .unwrap()
            .peak_filtered_driver_acc_g
    });
    let search = LimitSearch {
        tolerance_kmh: 0.05,
        ..LimitSearch::default()
    };
    let limit = crossing.limit(&tank, &search).unwrap();
    assert_eq!(limit.status, LimitStatus::Reached);
    let found = limit.speed_kmh.unwrap();
    eprintln!(
        "10 in half-round: sweep {swept:.3} km/h, search {found:.3} km/h in {} runs",
        limit.evaluations.len()
    );
    assert!(
        (found - swept).abs() < 0.25,
        "search {found} vs sweep {swept}"
    );
    assert!(limit.evaluations.len() < speeds.len() / 3);
}

#[test]
fn six_watt_limit_equals_the_sweep_crossing() {
    let tank = tank();
    let course = Course::Rms(RmsCourse::new(2.0 * M_PER_IN).unwrap());
    let params = AbsorbedPowerParameters {
        seeds: vec![1, 2],
        statistics_s: 8.0,
        ..AbsorbedPowerParameters::default()
    };
    let speeds: Vec<f64> = (0..=15).map(|i| 10.0 + f64::from(i)).collect();
    let swept = sweep_crossing(&speeds, 6.0, |v| {
        params.absorbed_power(&tank, &course, v).unwrap().mean_w
    });
    let search = LimitSearch {
        tolerance_kmh: 0.05,
        ..LimitSearch::default()
    };
    let limit = params.limit(&tank, &course, &search).unwrap();
    let found = limit.speed_kmh.unwrap();
    eprintln!(
        "2 in RMS: sweep {swept:.3} km/h, search {found:.3} km/h in {} runs",
        limit.evaluations.len()
    );
    // The sweep interpolates linearly over 1 km/h steps of a curved metric.
    assert!(
        (found - swept).abs() < 0.4,
        "search {found} vs sweep {swept}"
    );
}
