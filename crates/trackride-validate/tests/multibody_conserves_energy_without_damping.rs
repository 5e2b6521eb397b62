//! With the damper, the stops and lift-off switched off, the multibody formulation is a
//! conservative Lagrangian system: its kinetic plus potential energy (gravity, pad springs,
//! ride-law gas springs) must stay constant along the motion. Released from a disturbance of
//! every coordinate and rate, the energy above equilibrium must hold to 1e-6 relative over
//! 10 s (≈ 190 wheel-hop periods). A wrong Coriolis term, a mass matrix that is not the
//! Jacobian transpose of the forces, or a gas force that is not the gradient of its potential
//! all show up as drift far above that.

use trackride_core::eom::{DOF, STATE};
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::scenario::IntegratorChoice;
use trackride_core::vehicle::{STATIONS, VehicleSpec};
use trackride_core::{Observer, Sample};
use trackride_validate::run::free_motion;
use trackride_validate::{MultibodyModel, MultibodyOptions};

struct EnergyTrace<'a> {
    model: &'a MultibodyModel,
    total_j: Vec<f64>,
    kinetic_j: Vec<f64>,
    /// Smallest and largest arm angle seen, rad.
    arm_range: (f64, f64),
}

impl Observer for EnergyTrace<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        let e = self.model.energy(s.state, &[0.0; STATIONS]);
        self.total_j.push(e.total_j());
        self.kinetic_j.push(e.kinetic_j);
        for st in s.stations {
            self.arm_range = (
                self.arm_range.0.min(st.arm_angle_rad),
                self.arm_range.1.max(st.arm_angle_rad),
            );
        }
    }
}

#[test]
fn energy_is_conserved_to_1e_6_over_10_s_of_free_motion() {
    let v = VehicleSpec::default().validate().unwrap();
    let mb = MultibodyModel::new(&v, MultibodyOptions::conservative()).unwrap();
    let mut y0 = [0.0; STATE];
    // a few mm and mrad: the arms stay inside their travel, where the gas law has a potential
    y0[0] = 0.003;
    y0[1] = 0.001;
    y0[2] = -0.0015;
    for k in 0..STATIONS {
        y0[3 + k] = 0.002 * ((k as f64) * 0.9).sin();
        y0[DOF + 3 + k] = 0.03 * ((k as f64) * 1.7).cos();
    }
    y0[DOF] = 0.01;
    y0[DOF + 1] = -0.005;
    y0[DOF + 2] = 0.008;
    let e_static = mb.energy(&[0.0; STATE], &[0.0; STATIONS]).total_j();
    let integrator = IntegratorChoice::dopri5(AdaptiveParameters {
        rtol: 1e-11,
        atol: 1e-12,
        max_step_s: 1e-3,
        min_step_s: 1e-14,
        ..AdaptiveParameters::default()
    });
    let mut trace = EnergyTrace {
        model: &mb,
        total_j: Vec::new(),
        kinetic_j: Vec::new(),
        arm_range: (f64::MAX, f64::MIN),
    };
    free_motion(&mb, &y0, 10.0, 200.0, integrator, &mut trace).unwrap();
    let e0 = trace.total_j[0];
    let disturbance = e0 - e_static;
    assert!(
        disturbance > 100.0,
        "the disturbance carries {disturbance} J"
    );
    let u = &v.stations[1].unit;
    assert!(
        trace.arm_range.0 > u.rebound_angle_rad && trace.arm_range.1 < u.bump_angle_rad,
        "{:?}",
        trace.arm_range
    );
    let drift = trace
        .total_j
        .iter()
        .map(|e| (e - e0).abs())
        .fold(0.0, f64::max)
        / disturbance;
    println!("disturbance {disturbance:.3} J, max relative drift {drift:.3e}");
    assert!(
        drift < 1e-6,
        "energy drifted by {drift:e} of the disturbance energy"
    );
    // the motion is real: energy is exchanged between kinetic and potential forms
    let (kmin, kmax) = trace
        .kinetic_j
        .iter()
        .fold((f64::MAX, 0.0_f64), |(a, b), k| (a.min(*k), b.max(*k)));
    assert!(
        kmax - kmin > 0.3 * disturbance,
        "kinetic energy range {kmin}..{kmax} J"
    );
}

/// The damper only removes energy: with it on (stops and lift-off still off) the energy
/// above equilibrium falls monotonically between samples.
#[test]
fn the_damper_only_dissipates() {
    let v = VehicleSpec::default().validate().unwrap();
    let options = MultibodyOptions {
        damping: true,
        ..MultibodyOptions::conservative()
    };
    let mb = MultibodyModel::new(&v, options).unwrap();
    let mut y0 = [0.0; STATE];
    y0[0] = 0.03;
    y0[2] = 0.01;
    let integrator = IntegratorChoice::dopri5(AdaptiveParameters {
        rtol: 1e-10,
        atol: 1e-12,
        max_step_s: 1e-3,
        min_step_s: 1e-14,
        ..AdaptiveParameters::default()
    });
    let mut trace = EnergyTrace {
        model: &mb,
        total_j: Vec::new(),
        kinetic_j: Vec::new(),
        arm_range: (f64::MAX, f64::MIN),
    };
    free_motion(&mb, &y0, 3.0, 200.0, integrator, &mut trace).unwrap();
    let e_static = mb.energy(&[0.0; STATE], &[0.0; STATIONS]).total_j();
    let scale = trace.total_j[0] - e_static;
    for w in trace.total_j.windows(2) {
        assert!(
            w[1] <= w[0] + 1e-9 * scale,
            "energy rose from {} to {}",
            w[0],
            w[1]
        );
    }
    assert!(
        trace.total_j.last().unwrap() - e_static < 0.05 * scale,
        "the motion should have decayed"
    );
}
