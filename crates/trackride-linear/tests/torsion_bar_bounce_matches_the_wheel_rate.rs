//! A torsion bar of rate k_tb on a trailing arm of length L at static angle ρ gives the wheel
//! the vertical rate k_w = k_tb / (L sin ρ)² (MODEL.md §9), less the preload term
//! (N - m g) L cos ρ / (L sin ρ)² of the static moment. A vehicle whose arms rest horizontal
//! (ρ = 90°: no preload term, the wheel moves straight up and down) and whose stations stand
//! symmetrically about the CG bounces as two masses: the hull M on the 2n wheel rates, the 2n
//! unsprung masses m on the pad stiffnesses k_t. Its linear bounce mode must have the
//! frequency of that two-mass system within 1 %.

use std::f64::consts::PI;
use trackride_core::Prepared;
use trackride_core::vehicle::{DamperKind, PerStation, VehicleSpec};
use trackride_linear::{LinearisationParameters, ModalInertia, linearise, modal_analysis};

const N: usize = 5;
const M: f64 = 9000.0;
const M_WHEEL: f64 = 110.0;
const ARM: f64 = 0.32;
const K_BAR: f64 = 2.5e4;
const K_PAD: f64 = 2.0e6;
const G: f64 = 9.81;

fn vehicle() -> VehicleSpec {
    let mut s = VehicleSpec::default();
    // wheel centres (pivot - L at ρ = 90°) at ±0.8, ±1.6 m and 0 about the CG
    let pivots: Vec<f64> = (0..N).map(|i| 2.0 + ARM + 0.8 * (2.0 - i as f64)).collect();
    s.hull.mass_kg = M;
    s.hull.pitch_inertia_kg_m2 = 3.0e4;
    s.hull.roll_inertia_kg_m2 = 1.2e4;
    s.hull.cg_from_rear_m = 2.0;
    s.hull.track_width_m = 2.2;
    s.hull.cg_from_left_m = 1.1;
    s.stations.pivot_from_rear_m = PerStation::both_sides(pivots);
    s.stations.pivot_below_cg_m = PerStation::uniform(0.5);
    s.stations.arm_length_m = PerStation::uniform(ARM);
    s.stations.unsprung_mass_kg = PerStation::uniform(M_WHEEL);
    s.stations.pad_stiffness_n_per_m = PerStation::uniform(K_PAD);
    s.stations.rebound_angle_deg = PerStation::uniform(60.0);
    s.stations.bump_angle_deg = PerStation::uniform(120.0);
    s.suspension.kinematics = None;
    s.suspension.lever_arm_m = None;
    s.suspension.stop_stiffness_n_m_per_rad = PerStation::uniform(2.0e5);
    // the bar balances the static net wheel load (N - m g) L at 90°
    let net = (M + 2.0 * N as f64 * M_WHEEL) * G / (2.0 * N as f64) - M_WHEEL * G;
    let free = 90.0 - (net * ARM / K_BAR).to_degrees();
    s.suspension
        .set_torsion_bars(PerStation::uniform(K_BAR), PerStation::uniform(free));
    s.damper.kind = PerStation::uniform(DamperKind::Rotary);
    s.damper.coefficient_n_s_per_m = None;
    s.damper.coefficient_n_m_s_per_rad = Some(PerStation::uniform(0.0));
    s
}

#[test]
fn bounce_of_a_symmetric_torsion_bar_vehicle_matches_the_analytic_wheel_rate() {
    let v = vehicle().validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    for s in &p.statics.stations {
        assert!(
            (s.arm_angle_rad.to_degrees() - 90.0).abs() < 0.01,
            "{} rests at {:.4}°",
            s.id,
            s.arm_angle_rad.to_degrees()
        );
    }
    let rho = p.statics.stations[0].arm_angle_rad;
    let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
    let w = ModalInertia::of_vehicle(&v, &p.model.static_arm_angles());
    let modes = modal_analysis(&lin, &w).unwrap();
    let bounce = modes
        .undamped
        .iter()
        .find(|m| m.label == "hull bounce")
        .expect("a bounce mode")
        .frequency_hz;
    // two masses: the hull on the wheel rates, the wheels on the pads
    let k_w = K_BAR / (ARM * rho.sin()).powi(2);
    let n = 2.0 * N as f64;
    let (ks, kt, mw) = (n * k_w, n * K_PAD, n * M_WHEEL);
    let (a, b, c) = (M * mw, -(ks * (M + mw) + kt * M), ks * kt);
    let omega2 = (-b - (b * b - 4.0 * a * c).sqrt()) / (2.0 * a);
    let analytic = omega2.sqrt() / (2.0 * PI);
    println!(
        "bounce: linear model {bounce:.4} Hz, two-mass analytic {analytic:.4} Hz (k_w {k_w:.0} N/m)"
    );
    assert!(
        (bounce / analytic - 1.0).abs() < 0.01,
        "linear {bounce} Hz, analytic {analytic} Hz"
    );
}
