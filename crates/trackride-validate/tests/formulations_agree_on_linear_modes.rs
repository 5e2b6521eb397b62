//! The paper's force balances and the Lagrangian multibody model are two derivations of the
//! same vehicle: their linear modes, paired by shape, must agree within 2 % wherever the
//! paper's simplifications do not matter. Where they do, the difference must be the one the
//! simplification predicts: the roll mode of the multibody model is softened by the preload
//! term Σ(N_k - m g) h_k of exact rotation (wheel centres h_k below the CG); putting the wheel
//! centres at CG height removes the term, and then roll agrees within 2 % too. The wheel-hop
//! modes differ by up to ~2.2 % because the multibody pad acts through the arm's angle to the
//! world vertical, γ + θ, including the static pitch the paper's S_k = L sin γ_k leaves out:
//! each must match the ratio sin(γ_k + θ)_multibody / sin ρ_k,paper within 0.5 %. The same
//! holds for the M113-class carrier (torsion bars, rotary dampers, staggered sides), whose
//! smaller pitch inertia lets the preload term soften pitch too.

use trackride_core::Prepared;
use trackride_core::vehicle::{PerStation, Vehicle, VehicleSpec};
use trackride_multibody::{MultibodyModel, MultibodyOptions};
use trackride_validate::compare::linear_comparison;

fn m113() -> Vehicle {
    let text = include_str!("../../../examples/m113-vehicle.toml");
    toml::from_str::<VehicleSpec>(text)
        .unwrap()
        .validate()
        .unwrap()
}

/// The multibody frequency the preload term predicts for `topic` ("roll", "pitch").
fn predicted(c: &trackride_validate::compare::LinearComparison, topic: &str) -> f64 {
    c.explanations
        .iter()
        .find(|e| e.topic == topic)
        .and_then(|e| e.predicted_multibody_hz)
        .unwrap_or_else(|| panic!("no {topic} prediction"))
}

fn check_pairs(v: &Vehicle, skip_roll: bool) -> Vec<(String, f64, f64)> {
    let c = linear_comparison(v).unwrap();
    let paper = Prepared::new(v.clone()).unwrap();
    let mb = MultibodyModel::new(v, MultibodyOptions::for_vehicle(v)).unwrap();
    let mut out = Vec::new();
    for p in &c.undamped {
        assert!(p.mac > 0.9 || p.paper_label.starts_with("wheel"), "{p:?}");
        out.push((p.paper_label.clone(), p.paper_hz, p.multibody_hz));
        if skip_roll && p.paper_label == "hull roll" {
            continue;
        }
        // a wheel hop at one station (not a left/right pair of one station number)
        let single = p
            .paper_label
            .strip_prefix("wheel hop ")
            .and_then(|station| Some((station, v.layout.parse(station)?)));
        if let Some((station, k)) = single {
            let st = mb.statics();
            let ratio = (st.arm_angle_rad[k] + st.pitch_rad).sin()
                / paper.statics.stations[k].arm_angle_rad.sin();
            let predicted = p.paper_hz * ratio;
            assert!(
                (p.multibody_hz / predicted - 1.0).abs() < 0.005,
                "{station}: {} Hz, predicted {predicted} Hz",
                p.multibody_hz
            );
            assert!(p.difference_percent.abs() < 2.5, "{p:?}");
            continue;
        }
        assert!(
            p.difference_percent.abs() < 2.0,
            "{}: paper {} Hz, multibody {} Hz",
            p.paper_label,
            p.paper_hz,
            p.multibody_hz
        );
    }
    out
}

#[test]
fn modes_agree_within_2_percent_except_roll_which_follows_the_preload_term() {
    let v = VehicleSpec::default().validate().unwrap();
    let pairs = check_pairs(&v, true);
    let c = linear_comparison(&v).unwrap();
    let roll = c
        .undamped
        .iter()
        .find(|p| p.paper_label == "hull roll")
        .unwrap();
    println!("{pairs:?}");
    // the multibody roll is lower, and by what the explanation predicts
    assert!(roll.difference_percent < -3.0, "{roll:?}");
    let predicted = predicted(&c, "roll");
    assert!(
        (predicted / roll.multibody_hz - 1.0).abs() < 0.01,
        "predicted {predicted} Hz, multibody {} Hz",
        roll.multibody_hz
    );
}

/// The M113-class carrier: bounce and wheel hop agree within 0.2 %, pitch within 2 %; roll
/// is softer in the multibody model by what the preload term predicts (within 2 %), and so is
/// pitch.
#[test]
fn m113_modes_agree_and_roll_and_pitch_follow_the_preload_term() {
    let v = m113();
    let pairs = check_pairs(&v, true);
    println!("{pairs:?}");
    let c = linear_comparison(&v).unwrap();
    let find = |label: &str| c.undamped.iter().find(|p| p.paper_label == label).unwrap();
    assert!(find("hull bounce").difference_percent.abs() < 0.2);
    for p in c
        .undamped
        .iter()
        .filter(|p| p.paper_label.starts_with("wheel"))
    {
        assert!(p.difference_percent.abs() < 0.2, "{p:?}");
    }
    for (topic, label) in [("roll", "hull roll"), ("pitch", "hull pitch")] {
        let m = find(label);
        assert!(m.difference_percent < 0.0, "{m:?}");
        let f = predicted(&c, topic);
        assert!(
            (f / m.multibody_hz - 1.0).abs() < 0.02,
            "{topic}: predicted {f} Hz, multibody {} Hz",
            m.multibody_hz
        );
    }
}

/// With the M113's pivots raised so that its wheel centres rest at CG height, the preload
/// term vanishes and every mode agrees within 2 %.
#[test]
fn m113_modes_agree_when_the_wheel_centres_are_at_cg_height() {
    let text = include_str!("../../../examples/m113-vehicle.toml");
    let mut spec: VehicleSpec = toml::from_str(text).unwrap();
    let v = spec.validate().unwrap();
    let rho = Prepared::new(v.clone()).unwrap().model.static_arm_angles();
    let below: Vec<f64> = v
        .stations
        .iter()
        .zip(rho)
        .map(|(s, r)| -s.arm_length_m * r.cos())
        .collect();
    spec.stations.pivot_below_cg_m = PerStation::from_stations(&below);
    check_pairs(&spec.validate().unwrap(), false);
}

#[test]
fn roll_agrees_when_the_wheel_centres_are_at_cg_height() {
    let mut spec = VehicleSpec::default();
    // pivots above the CG by the static L cos ρ, so h_k ≈ 0
    let rho = Prepared::new(spec.validate().unwrap())
        .unwrap()
        .model
        .static_arm_angles();
    let below: Vec<f64> = rho.iter().map(|r| -0.55 * r.cos()).collect();
    spec.stations.pivot_below_cg_m = PerStation::from_stations(&below);
    let v = spec.validate().unwrap();
    check_pairs(&v, false);
}
