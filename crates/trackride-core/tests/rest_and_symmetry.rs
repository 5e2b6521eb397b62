//! Invariants of the equations of motion: a vehicle released at its static equilibrium on flat
//! ground stays there, and a left/right symmetric vehicle on identical tracks never rolls.

mod common;
use common::*;
use trackride_core::vehicle::VehicleSpec;

#[test]
fn stays_at_rest_on_flat_ground_for_10_s() {
    let p = prepared(VehicleSpec::default());
    let road = terrain("kind = \"flat\"\n", 200.0);
    for integrator in [
        dopri(1e-6),
        trackride_core::IntegratorChoice::Rk4 { step_s: 0.002 },
    ] {
        let (_, rec) = run(&p, &road, &params(10.0, integrator));
        assert_eq!(rec.t_s.len(), 5001);
        for (t, a) in rec.t_s.iter().zip(&rec.accelerations) {
            let worst = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(worst <= 1e-9, "t = {t}: |q̈| = {worst:e}");
        }
    }
}

#[test]
fn identical_tracks_on_a_symmetric_vehicle_give_no_roll() {
    let mut spec = VehicleSpec::default();
    spec.hull.cg_from_left_m = spec.hull.track_width_m / 2.0;
    let p = prepared(spec);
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
    }
    // and the left and right arms move together
    for y in &rec.state {
        for i in 0..7 {
            assert!((y[3 + i] - y[10 + i]).abs() <= 1e-12);
        }
    }
}

#[test]
fn independent_tracks_do_roll_the_vehicle() {
    let p = prepared(VehicleSpec::default());
    let road = terrain(MODERATE_ROAD, 200.0);
    let (s, _) = run(&p, &road, &params(15.0, dopri(1e-6)));
    assert!(s.roll_acc_rms > 0.1, "roll acc RMS {}", s.roll_acc_rms);
}
