//! Shock metrics of single crossings. On flat ground the tank rests in static equilibrium, so a
//! half-round of height zero must give no acceleration, no stop contact and no lift-off. An
//! obstacle under one track only must roll the hull; the same obstacle under both tracks of a
//! left-right symmetric tank must not.

use trackride_core::{Prepared, vehicle::VehicleSpec};
use trackride_mobility::shock::StationShock;
use trackride_mobility::{M_PER_IN, ObstacleCrossing, ShockMetrics};
use trackride_scenario::{ModelKind, VehicleModel};
use trackride_terrain::{ObstacleShape, ObstacleTracks};

fn tank() -> VehicleModel {
    VehicleModel::new(
        Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap(),
        ModelKind::Paper,
    )
    .unwrap()
}

#[test]
fn a_zero_height_half_round_gives_no_shock() {
    let tank = tank();
    let flat = ObstacleCrossing::new(ObstacleShape::HalfRound { height_m: 0.0 });
    let real = ObstacleCrossing::new(ObstacleShape::HalfRound {
        height_m: 6.0 * M_PER_IN,
    });
    for v in [5.0, 30.0] {
        let m = flat.cross(&tank, v).unwrap().unwrap();
        assert!(
            m.peak_driver_acc_g < 1e-9 && m.peak_filtered_driver_acc_g < 1e-9,
            "{m:?}"
        );
        assert!(
            m.peak_pitch_acc_rad_s2 < 1e-9 && m.peak_roll_acc_rad_s2 < 1e-9,
            "{m:?}"
        );
        assert!(!m.bump_stop_contact && !m.lift_off);
        // The pad loads stay the static ones, below those over a real obstacle.
        let r = real.cross(&tank, v).unwrap().unwrap();
        assert!(r.peak_filtered_driver_acc_g > 0.1, "{r:?}");
        for (a, b) in m.stations.iter().zip(&r.stations) {
            assert!(
                a.peak_pad_load_n < b.peak_pad_load_n,
                "{} {} vs {}",
                a.station,
                a.peak_pad_load_n,
                b.peak_pad_load_n
            );
        }
    }
}

/// The paper's tank with its CG moved onto the centre line (the paper puts it 12 mm off).
fn symmetric_tank() -> VehicleModel {
    let mut spec = VehicleSpec::default();
    spec.hull.cg_from_left_m = 0.5 * spec.hull.track_width_m;
    paper(Prepared::new(spec.validate().unwrap()).unwrap())
}

fn paper(p: Prepared) -> VehicleModel {
    VehicleModel::new(p, ModelKind::Paper).unwrap()
}

fn roll_peaks(tank: &VehicleModel, shape: ObstacleShape) -> [ShockMetrics; 3] {
    [
        ObstacleTracks::Both,
        ObstacleTracks::Left,
        ObstacleTracks::Right,
    ]
    .map(|tracks| {
        ObstacleCrossing {
            tracks,
            ..ObstacleCrossing::new(shape)
        }
        .cross(tank, 20.0)
        .unwrap()
        .unwrap()
    })
}

#[test]
fn an_obstacle_under_one_track_rolls_the_hull() {
    let shape = ObstacleShape::HalfRound {
        height_m: 8.0 * M_PER_IN,
    };
    let [both, left, right] = roll_peaks(&symmetric_tank(), shape);
    eprintln!(
        "symmetric tank, 8 in half-round at 20 km/h: roll acc peak {:.3e} (both), {:.3} (left), {:.3} (right) rad/s²",
        both.peak_roll_acc_rad_s2, left.peak_roll_acc_rad_s2, right.peak_roll_acc_rad_s2
    );
    assert!(left.peak_roll_acc_rad_s2 > 1.0);
    assert!(both.peak_roll_acc_rad_s2 < 1e-6 * left.peak_roll_acc_rad_s2);
    // Mirror images: the same roll magnitude either side.
    assert!((left.peak_roll_acc_rad_s2 / right.peak_roll_acc_rad_s2 - 1.0).abs() < 1e-6);
    // Only the stations on the obstacle's side see more than their static load.
    let (l, r) = left.stations.split_at(7);
    let max = |s: &[StationShock]| s.iter().map(|s| s.peak_pad_load_n).fold(0.0, f64::max);
    assert!(max(l) > 1.5 * max(r), "left {} right {}", max(l), max(r));

    // The paper's tank (CG 12 mm left of centre) rolls a little on a two-track obstacle too.
    let [both, left, _] = roll_peaks(&tank(), shape);
    eprintln!(
        "paper tank: {:.3} (both), {:.3} (left) rad/s²",
        both.peak_roll_acc_rad_s2, left.peak_roll_acc_rad_s2
    );
    assert!(left.peak_roll_acc_rad_s2 > 4.0 * both.peak_roll_acc_rad_s2);
}

#[test]
fn bad_crossing_settings_name_the_field() {
    let tank = tank();
    let ok = ObstacleCrossing::new(ObstacleShape::HalfRound { height_m: 0.1 });
    let cases = [
        (
            ObstacleCrossing {
                approach_m: -1.0,
                ..ok.clone()
            },
            "approach_m",
        ),
        (
            ObstacleCrossing {
                shape: ObstacleShape::HalfRound { height_m: f64::NAN },
                ..ok.clone()
            },
            "height_m",
        ),
        (
            ObstacleCrossing {
                corner_hz: 600.0,
                ..ok.clone()
            },
            "corner_hz",
        ),
        (
            ObstacleCrossing {
                settle_s: 0.0,
                ..ok.clone()
            },
            "settle_s",
        ),
    ];
    for (c, field) in cases {
        match c.cross(&tank, 10.0) {
            Err(trackride_mobility::MobilityError::InvalidParameter { field: f, .. }) => {
                assert_eq!(f, field)
            }
            other => panic!("{field}: {other:?}"),
        }
    }
    assert!(ok.cross(&tank, -5.0).is_err());
}
