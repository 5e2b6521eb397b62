//! A linear mode frequency means something only if the non-linear equations ring at it:
//! released at small amplitude along an undamped mode shape, each formulation's free motion
//! must have its spectrum peak within 2 % of the linear frequency (damper removed, so the
//! peak is sharp and the comparison is with the undamped frequency).

use trackride_core::Formulation;
use trackride_core::Prepared;
use trackride_core::vehicle::{PerStation, VehicleSpec};
use trackride_linear::{LinearisationParameters, ModalInertia, linearise, modal_analysis};
use trackride_multibody::{MultibodyModel, MultibodyOptions};
use trackride_validate::free_decay::{FreeDecay, free_decay_peak_hz};

fn check(f: &dyn Formulation, w: &ModalInertia) {
    let m = modal_analysis(
        &linearise(f, &LinearisationParameters::default()).unwrap(),
        w,
    )
    .unwrap();
    let lowest_hop = m
        .undamped
        .iter()
        .find(|x| x.label.starts_with("wheel"))
        .unwrap();
    for (mode, coordinate, amplitude) in [
        (
            m.undamped
                .iter()
                .find(|x| x.label == "hull bounce")
                .unwrap(),
            0,
            1e-3,
        ),
        (
            m.undamped.iter().find(|x| x.label == "hull pitch").unwrap(),
            1,
            1e-4,
        ),
        (
            m.undamped.iter().find(|x| x.label == "hull roll").unwrap(),
            2,
            1e-4,
        ),
        (
            lowest_hop,
            3 + (3..17)
                .max_by(|a, b| {
                    lowest_hop.shape[*a]
                        .abs()
                        .total_cmp(&lowest_hop.shape[*b].abs())
                })
                .unwrap()
                - 3,
            1e-4,
        ),
    ] {
        let f0 = mode.frequency_hz;
        let e = FreeDecay {
            shape: mode.shape.clone(),
            amplitude,
            coordinate,
            duration_s: 30.0,
            rate_hz: 100.0,
            band_hz: (0.7 * f0, (1.3 * f0).min(50.0)),
        };
        let peak = free_decay_peak_hz(f, &e).unwrap();
        println!(
            "{} {}: linear {f0:.4} Hz, free decay {peak:.4} Hz",
            f.name(),
            mode.label
        );
        assert!(
            (peak / f0 - 1.0).abs() < 0.02,
            "{} {}: linear {f0} Hz, free decay {peak} Hz",
            f.name(),
            mode.label
        );
    }
}

#[test]
fn both_formulations_ring_at_their_linear_frequencies() {
    let mut spec = VehicleSpec::default();
    spec.damper.coefficient_n_s_per_m = Some(PerStation::uniform(0.0));
    let v = spec.validate().unwrap();
    let p = Prepared::new(v.clone()).unwrap();
    let w = ModalInertia::of_vehicle(&v, &p.model.static_arm_angles());
    check(&p.model, &w);
    let mb = MultibodyModel::new(
        &v,
        MultibodyOptions {
            damping: false,
            ..MultibodyOptions::for_vehicle(&v)
        },
    )
    .unwrap();
    check(&mb, &w);
}
