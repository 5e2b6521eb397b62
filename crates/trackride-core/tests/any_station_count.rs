//! The model for any station count: 2 to 12 stations per side, torsion bars and rotary
//! dampers. Static loads carry the weight for every count; a left/right symmetric vehicle
//! rests level and, on identical tracks, never rolls.

mod common;
use common::*;

#[test]
fn static_loads_carry_the_weight_for_every_station_count() {
    for n in 2..=12 {
        let v = torsion_bar_vehicle(n).validate().unwrap();
        let p = match trackride_core::Prepared::new(v) {
            Ok(p) => p,
            Err(e) => panic!("n = {n}: {e}"),
        };
        let w = p.vehicle.weight_n();
        let loads: f64 = p.statics.stations.iter().map(|s| s.wheel_load_n).sum();
        assert_eq!(p.statics.stations.len(), 2 * n);
        assert!((loads - w).abs() < 1e-9 * w, "n = {n}: {loads} N for {w} N");
        assert!(
            p.statics.residuals.iter().all(|r| r.abs() < 1e-9 * w),
            "n = {n}"
        );
        for s in &p.statics.stations {
            assert!(!s.topped_out && !s.hanging, "n = {n}: {s:?}");
            let deg = s.arm_angle_rad.to_degrees();
            assert!((45.0..95.0).contains(&deg), "n = {n}: {} at {deg}°", s.id);
        }
    }
}

#[test]
fn a_symmetric_five_station_torsion_bar_vehicle_rests_level_and_never_rolls_on_identical_tracks() {
    let p = prepared(torsion_bar_vehicle(5));
    assert!(p.statics.roll_rad.abs() < 1e-12, "{}", p.statics.roll_rad);
    for k in 0..5 {
        let (l, r) = (&p.statics.stations[k], &p.statics.stations[k + 5]);
        assert!((l.wheel_load_n - r.wheel_load_n).abs() < 1e-9 * l.wheel_load_n);
        assert!((l.arm_angle_rad - r.arm_angle_rad).abs() < 1e-12);
    }
    let road = terrain(&format!("{MODERATE_ROAD}tracks = \"identical\"\n"), 200.0);
    let (s, rec) = run(&p, &road, &params(15.0, dopri(1e-6)));
    assert!(
        s.driver_acc_rms_g > 0.05,
        "the road must excite the vehicle (driver RMS {} g)",
        s.driver_acc_rms_g
    );
    for (k, (y, a)) in rec.state.iter().zip(&rec.accelerations).enumerate() {
        assert!(
            y[2].abs() <= 1e-12 && a[2].abs() <= 1e-12,
            "sample {k}: roll {:e} rad, roll acc {:e} rad/s²",
            y[2],
            a[2]
        );
        for i in 0..5 {
            assert!(
                (y[3 + i] - y[8 + i]).abs() <= 1e-12,
                "sample {k}, station {i}"
            );
        }
    }
    // the dampers work: power is dissipated, never supplied
    assert!(s.damper_power_mean_w > 0.0);
    assert!(rec.damper_power_w.iter().flatten().all(|p| *p >= 0.0));
}
