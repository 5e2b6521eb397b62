//! Active control (MODEL.md §10): the LQR design lowers its own quadratic cost against the
//! passive vehicle on the linear model, and an actuator's power F_a (v_s - v_w) is exactly the
//! work it does on the multibody model (its energy balance closes).

use nalgebra::DVector;
use trackride_control::laws::{ActiveSkyhook, Law};
use trackride_control::{Actuators, LqrWeights, StationController, design_lqr, release_cost};
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::simulate::free_motion_controlled;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{IntegratorChoice, Observer, Prepared, RunParameters, Sample};
use trackride_multibody::{MultibodyModel, MultibodyOptions};

fn vehicles() -> Vec<(&'static str, Prepared)> {
    let m113: VehicleSpec =
        toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
    vec![
        (
            "paper",
            Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap(),
        ),
        ("m113", Prepared::new(m113.validate().unwrap()).unwrap()),
    ]
}

/// LQR minimises its cost over every stabilising linear feedback, K = 0 (the passive vehicle)
/// among them: the passive cost matrix exceeds the design's by a positive semidefinite
/// difference, so every release costs less with the feedback.
#[test]
fn lqr_lowers_its_own_cost_against_the_passive_vehicle() {
    for (name, p) in vehicles() {
        let all: Vec<usize> = (0..p.vehicle.stations.len()).collect();
        let front = vec![0, p.vehicle.layout.per_side()];
        for stations in [all, front] {
            let d = design_lqr(&p.model, &p, &stations, &LqrWeights::default()).unwrap();
            let gap = &d.cost_passive - &d.cost_with_feedback;
            let gap = (&gap + gap.transpose()) * 0.5;
            let eig = gap.clone().symmetric_eigen().eigenvalues;
            let (least, most) = eig
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(*x), b.max(*x)));
            println!(
                "{name} at {} stations: cost gap eigenvalues {least:.3e}..{most:.3e}",
                stations.len()
            );
            assert!(most > 0.0, "{name}: the feedback gains nothing");
            assert!(
                least > -1e-9 * most,
                "{name}: a release costs more with the feedback ({least:e})"
            );
            let n = gap.nrows();
            for seed in 0..5u32 {
                let x0 = DVector::from_fn(n, |i, _| {
                    (f64::from(seed) * 1.3 + i as f64 * 0.77).sin() * 0.01
                });
                let (lqr, passive) = (
                    release_cost(&d.cost_with_feedback, &x0),
                    release_cost(&d.cost_passive, &x0),
                );
                assert!(lqr < passive, "{name}: {lqr} against {passive}");
            }
            // the closed loop is stable and damps the hull's slowest mode more
            let slowest = |m: &trackride_linear::ModalAnalysis| {
                m.damped
                    .iter()
                    .filter(|m| m.label.starts_with("hull"))
                    .map(|m| m.damping_ratio)
                    .fold(f64::MAX, f64::min)
            };
            assert!(slowest(&d.closed_loop) > slowest(&d.open_loop));
        }
    }
}

/// Energy above equilibrium, and the dampers' and actuators' power, at each sample.
struct Balance<'a> {
    model: &'a MultibodyModel,
    road: Vec<f64>,
    t_s: Vec<f64>,
    energy_j: Vec<f64>,
    /// Actuator power delivered minus damper power dissipated, W.
    net_w: Vec<f64>,
    actuator_w: Vec<f64>,
}

impl Observer for Balance<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        self.t_s.push(s.t_s);
        self.energy_j
            .push(self.model.energy(s.state, &self.road).total_j());
        let actuators: f64 = s.stations.actuator_power_w().iter().sum();
        let dampers: f64 = s.stations.damper_power_w().iter().sum();
        self.net_w.push(actuators - dampers);
        self.actuator_w.push(actuators);
    }
}

/// The multibody model released from a disturbance under an active skyhook (force limit high
/// enough never to clip): the energy gained by each time equals the actuators' reported power
/// F_a (v_s - v_w) minus the dampers', integrated (Simpson's rule on 2 kHz samples), within 1e-4
/// of the disturbance's energy. With the opposite sign, F_a (v_w - v_s), the balance would be
/// off by twice the actuators' work.
#[test]
fn the_actuators_power_is_the_work_they_do() {
    for (name, p) in vehicles() {
        let options = MultibodyOptions {
            damping: true,
            ..MultibodyOptions::conservative()
        };
        let mb = MultibodyModel::new(&p.vehicle, options).unwrap();
        let n = p.vehicle.stations.len();
        let controller = StationController::new(
            Law::ActiveSkyhook(ActiveSkyhook {
                c_sky_n_s_per_m: 3e4,
            }),
            Actuators {
                c_min_n_s_per_m: 0.0,
                c_max_n_s_per_m: 0.0,
                force_max_n: 1e7,
                lag_s: 0.0,
                update_rate_hz: None,
            },
            &p,
            &(0..n).collect::<Vec<_>>(),
        );
        let dof = p.vehicle.layout.dof();
        let mut y0 = vec![0.0; 2 * dof];
        y0[0] = 0.03;
        y0[2] = 0.01;
        y0[dof + 1] = 0.05;
        let mut b = Balance {
            model: &mb,
            road: vec![0.0; n],
            t_s: Vec::new(),
            energy_j: Vec::new(),
            net_w: Vec::new(),
            actuator_w: Vec::new(),
        };
        let e_static = mb.energy(&vec![0.0; y0.len()], &b.road).total_j();
        let run = RunParameters {
            speed_m_s: 0.0,
            duration_s: 2.0,
            output_rate_hz: 2000.0,
            integrator: IntegratorChoice::dopri5(AdaptiveParameters {
                rtol: 1e-11,
                atol: 1e-12,
                max_step_s: 1e-3,
                min_step_s: 1e-14,
                ..AdaptiveParameters::default()
            }),
        };
        free_motion_controlled(&mb, Some(&controller), &y0, &run, &mut b).unwrap();
        let scale = b.energy_j[0] - e_static;
        let h = b.t_s[1] - b.t_s[0];
        let (mut net, mut actuators, mut worst) = (0.0, 0.0, 0.0f64);
        for i in (2..b.net_w.len()).step_by(2) {
            let simpson = |p: &[f64]| h / 3.0 * (p[i - 2] + 4.0 * p[i - 1] + p[i]);
            net += simpson(&b.net_w);
            actuators += simpson(&b.actuator_w);
            let gained = b.energy_j[i] - b.energy_j[0];
            worst = worst.max((gained - net).abs() / scale);
        }
        println!(
            "{name}: {scale:.2} J released, actuators {actuators:.2} J, balance error {worst:.2e}"
        );
        assert!(
            actuators.abs() > 0.05 * scale,
            "{name}: the actuators do little work ({actuators} J)"
        );
        assert!(worst < 1e-4, "{name}: the balance is off by {worst:e}");
    }
}
