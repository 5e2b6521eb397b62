//! MODEL.md §8: linearised about the case-A equilibrium, the paper's tank has its bounce mode
//! near 1.0 Hz, pitch near 0.6 Hz, roll near 1.0 Hz and fourteen wheel-hop modes between
//! about 17 and 20 Hz. Quick estimates agree: a gas spring of ~1.55e5 N/m per station gives
//! bounce ≈ 1.05 Hz, and a wheel on the 8e6 N/m pad turning about its pivot hops at
//! √(k_t/m) sin γ / 2π = 22.5 sin γ Hz, 17.4-19.6 Hz for γ = 50-59°.

use trackride_core::Prepared;
use trackride_core::vehicle::VehicleSpec;
use trackride_linear::{LinearisationParameters, ModalInertia, linearise, modal_analysis};

#[test]
fn paper_formulation_has_the_model_md_mode_frequencies() {
    let v = VehicleSpec::default().validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
    assert!(
        lin.step_convergence < 1e-6,
        "the Jacobian changed by {:e} between steps",
        lin.step_convergence
    );
    let w = ModalInertia::of_vehicle(&v, &p.model.static_arm_angles());
    let m = modal_analysis(&lin, &w).unwrap();
    let hz = |label: &str| {
        m.undamped
            .iter()
            .find(|x| x.label == label)
            .unwrap_or_else(|| panic!("no {label}"))
            .frequency_hz
    };
    let (bounce, pitch, roll) = (hz("hull bounce"), hz("hull pitch"), hz("hull roll"));
    println!("bounce {bounce:.3} Hz, pitch {pitch:.3} Hz, roll {roll:.3} Hz");
    assert!((bounce - 1.0).abs() < 0.1, "bounce {bounce}");
    assert!((pitch - 0.6).abs() < 0.06, "pitch {pitch}");
    assert!((roll - 1.0).abs() < 0.1, "roll {roll}");
    let hops: Vec<f64> = m
        .undamped
        .iter()
        .filter(|x| x.label.starts_with("wheel"))
        .map(|x| x.frequency_hz)
        .collect();
    assert_eq!(
        hops.len(),
        14,
        "{:?}",
        m.undamped.iter().map(|x| &x.label).collect::<Vec<_>>()
    );
    for f in &hops {
        assert!((17.0..20.0).contains(f), "wheel hop at {f} Hz");
    }
    // the hop of each wheel follows 22.5 sin γ (the pad dominates the gas spring 50:1)
    for x in m
        .undamped
        .iter()
        .filter(|x| x.label.starts_with("wheel hop"))
    {
        let k = (3..17)
            .max_by(|a, b| x.shape[*a].abs().total_cmp(&x.shape[*b].abs()))
            .unwrap()
            - 3;
        let estimate = (8.0e6_f64 / 400.0).sqrt() / (2.0 * std::f64::consts::PI)
            * p.statics.stations[k].arm_angle_rad.sin();
        assert!(
            (x.frequency_hz / estimate - 1.0).abs() < 0.02,
            "{}: {} Hz vs {estimate}",
            x.label,
            x.frequency_hz
        );
    }
    // 17 oscillatory damped modes, each damped but below critical
    assert_eq!(m.damped.len(), 17);
    assert!(
        m.damped
            .iter()
            .all(|x| x.damping_ratio > 0.05 && x.damping_ratio < 1.0)
    );
}

/// With the CG on the centre line, left and right station k are identical: their hop modes
/// are degenerate and combine into a left/right in-phase and an anti-phase pair, and the
/// labels must say so (one of each per station number).
#[test]
fn symmetric_vehicle_has_paired_left_right_wheel_modes() {
    let mut spec = VehicleSpec::default();
    spec.hull.cg_from_left_m = spec.hull.track_width_m / 2.0;
    let v = spec.validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
    let w = ModalInertia::of_vehicle(&v, &p.model.static_arm_angles());
    let m = modal_analysis(&lin, &w).unwrap();
    let labels: Vec<&str> = m.undamped.iter().map(|x| x.label.as_str()).collect();
    println!("{labels:#?}");
    for n in 1..=7 {
        for phase in ["in phase", "anti-phase"] {
            let label = format!("wheel hop station {n}, left/right {phase}");
            assert_eq!(
                labels.iter().filter(|l| **l == label).count(),
                1,
                "{label} in {labels:?}"
            );
        }
    }
    // roll decouples from bounce and pitch: no bounce energy in the roll mode
    let roll = m.undamped.iter().find(|x| x.label == "hull roll").unwrap();
    assert!(
        roll.energy_share.bounce < 1e-8 && roll.energy_share.pitch < 1e-8,
        "{:?}",
        roll.energy_share
    );
}
