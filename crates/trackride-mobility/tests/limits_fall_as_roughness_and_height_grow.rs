//! For the paper's tank (both charging pressures) the ride-limited speeds must fall as the
//! course gets rougher and the half-round higher: a smoother course allows a higher 6 W speed,
//! a lower obstacle a higher 2.5 g speed.

use trackride_core::Prepared;
use trackride_core::vehicle::VehicleSpec;
use trackride_mobility::{
    AbsorbedPowerParameters, Course, LimitSearch, M_PER_IN, ObstacleCrossing, RmsCourse,
};
use trackride_scenario::{ModelKind, VehicleModel};
use trackride_terrain::ObstacleShape;

fn vehicle(toml_text: &str) -> VehicleModel {
    let spec: VehicleSpec = toml::from_str(toml_text).unwrap();
    paper(Prepared::new(spec.validate().unwrap()).unwrap())
}

fn paper(p: Prepared) -> VehicleModel {
    VehicleModel::new(p, ModelKind::Paper).unwrap()
}

fn cases() -> [(&'static str, VehicleModel); 2] {
    [
        (
            "85/75 bar",
            vehicle(include_str!("../../../examples/paper-vehicle-a.toml")),
        ),
        (
            "110/105 bar",
            vehicle(include_str!("../../../examples/paper-vehicle-b.toml")),
        ),
    ]
}

fn strictly_decreasing(v: &[f64]) -> bool {
    v.windows(2).all(|w| w[1] < w[0])
}

#[test]
fn obstacle_limited_speed_falls_with_half_round_height() {
    let search = LimitSearch {
        tolerance_kmh: 0.5,
        ..LimitSearch::default()
    };
    for (name, tank) in cases() {
        let speeds: Vec<f64> = [7.0, 8.0, 10.0, 12.0]
            .iter()
            .map(|h| {
                let c = ObstacleCrossing::new(ObstacleShape::HalfRound {
                    height_m: h * M_PER_IN,
                });
                c.limit(&tank, &search)
                    .unwrap()
                    .speed_kmh
                    .expect("2.5 g is reached below 80 km/h")
            })
            .collect();
        eprintln!("{name}: 2.5 g speeds for 7, 8, 10, 12 in: {speeds:.1?} km/h");
        assert!(strictly_decreasing(&speeds), "{name}: {speeds:?}");
    }
}

#[test]
fn six_watt_speed_falls_with_course_roughness() {
    let search = LimitSearch {
        tolerance_kmh: 0.5,
        ..LimitSearch::default()
    };
    let params = AbsorbedPowerParameters {
        seeds: vec![1, 2],
        statistics_s: 8.0,
        ..AbsorbedPowerParameters::default()
    };
    for (name, tank) in cases() {
        let speeds: Vec<f64> = [1.0, 2.0, 4.0]
            .iter()
            .map(|rms| {
                let course = Course::Rms(RmsCourse::new(rms * M_PER_IN).unwrap());
                params
                    .limit(&tank, &course, &search)
                    .unwrap()
                    .speed_kmh
                    .expect("6 W is reached below 80 km/h")
            })
            .collect();
        eprintln!("{name}: 6 W speeds for 1, 2, 4 in RMS: {speeds:.1?} km/h");
        assert!(strictly_decreasing(&speeds), "{name}: {speeds:?}");
    }
}
