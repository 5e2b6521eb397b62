//! With the dampers, the stops and lift-off switched off, the multibody formulation is a
//! conservative Lagrangian system: its kinetic plus potential energy (gravity, pad springs,
//! the spring units' ride laws, gas or bar) must stay constant along the motion. Released from
//! a disturbance of every coordinate and rate, the energy above equilibrium must hold to 1e-6
//! relative over 10 s (≈ 190 wheel-hop periods of the paper tank). A wrong Coriolis term, a
//! mass matrix that is not the Jacobian transpose of the forces, or a spring torque that is not
//! the gradient of its potential all show up as drift far above that. With the dampers on, the
//! energy lost must equal the work the dampers report dissipating (their power, integrated).

use trackride_core::integrate::AdaptiveParameters;
use trackride_core::simulate::free_motion;
use trackride_core::suspension::SpringLaw;
use trackride_core::vehicle::{Vehicle, VehicleSpec};
use trackride_core::{IntegratorChoice, Observer, Sample};
use trackride_multibody::{MultibodyModel, MultibodyOptions};

struct EnergyTrace<'a> {
    model: &'a MultibodyModel,
    road: Vec<f64>,
    t_s: Vec<f64>,
    total_j: Vec<f64>,
    kinetic_j: Vec<f64>,
    /// The dampers' total power at each sample, W.
    damper_w: Vec<f64>,
    /// Smallest and largest arm angle seen, rad.
    arm_range: (f64, f64),
}

impl<'a> EnergyTrace<'a> {
    fn new(model: &'a MultibodyModel, stations: usize) -> Self {
        EnergyTrace {
            model,
            road: vec![0.0; stations],
            t_s: Vec::new(),
            total_j: Vec::new(),
            kinetic_j: Vec::new(),
            damper_w: Vec::new(),
            arm_range: (f64::MAX, f64::MIN),
        }
    }
}

impl Observer for EnergyTrace<'_> {
    fn observe(&mut self, s: &Sample<'_>) {
        let e = self.model.energy(s.state, &self.road);
        self.t_s.push(s.t_s);
        self.total_j.push(e.total_j());
        self.kinetic_j.push(e.kinetic_j);
        self.damper_w
            .push(s.stations.iter().map(|st| st.damper_power_w).sum());
        for st in s.stations.iter() {
            self.arm_range = (
                self.arm_range.0.min(st.arm_angle_rad),
                self.arm_range.1.max(st.arm_angle_rad),
            );
        }
    }
}

/// The paper tank (hydro-gas units) and the M113-class carrier (torsion bars).
fn vehicles() -> Vec<(&'static str, Vehicle)> {
    let m113: VehicleSpec =
        toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
    vec![
        ("paper", VehicleSpec::default().validate().unwrap()),
        ("m113", m113.validate().unwrap()),
    ]
}

/// A few mm and mrad on every coordinate, and rates: the arms stay inside their travel.
fn disturbance(v: &Vehicle) -> Vec<f64> {
    let dof = v.layout.dof();
    let mut y0 = vec![0.0; 2 * dof];
    y0[0] = 0.003;
    y0[1] = 0.001;
    y0[2] = -0.0015;
    for k in 0..v.stations.len() {
        y0[3 + k] = 0.002 * ((k as f64) * 0.9).sin();
        y0[dof + 3 + k] = 0.03 * ((k as f64) * 1.7).cos();
    }
    y0[dof] = 0.01;
    y0[dof + 1] = -0.005;
    y0[dof + 2] = 0.008;
    y0
}

fn tight() -> IntegratorChoice {
    IntegratorChoice::dopri5(AdaptiveParameters {
        rtol: 1e-11,
        atol: 1e-12,
        max_step_s: 1e-3,
        min_step_s: 1e-14,
        ..AdaptiveParameters::default()
    })
}

#[test]
fn energy_is_conserved_to_1e_6_over_10_s_of_free_motion() {
    for (name, v) in vehicles() {
        let mb = MultibodyModel::new(&v, MultibodyOptions::conservative()).unwrap();
        let y0 = disturbance(&v);
        let mut trace = EnergyTrace::new(&mb, v.stations.len());
        let e_static = mb.energy(&vec![0.0; y0.len()], &trace.road).total_j();
        free_motion(&mb, &y0, 10.0, 200.0, tight(), &mut trace).unwrap();
        let e0 = trace.total_j[0];
        let disturbance = e0 - e_static;
        assert!(
            disturbance > 10.0,
            "{name}: the disturbance carries {disturbance} J"
        );
        let stops = &v.stations[1].stops;
        assert!(
            trace.arm_range.0 > stops.rebound_angle_rad && trace.arm_range.1 < stops.bump_angle_rad,
            "{name}: {:?}",
            trace.arm_range
        );
        let drift = trace
            .total_j
            .iter()
            .map(|e| (e - e0).abs())
            .fold(0.0, f64::max)
            / disturbance;
        println!("{name}: disturbance {disturbance:.3} J, max relative drift {drift:.3e}");
        assert!(
            drift < 1e-6,
            "{name}: energy drifted by {drift:e} of the disturbance energy"
        );
        // the motion is real: energy is exchanged between kinetic and potential forms
        let (kmin, kmax) = trace
            .kinetic_j
            .iter()
            .fold((f64::MAX, 0.0_f64), |(a, b), k| (a.min(*k), b.max(*k)));
        assert!(
            kmax - kmin > 0.3 * disturbance,
            "{name}: kinetic energy range {kmin}..{kmax} J"
        );
    }
}

/// The dampers only remove energy, and exactly the work they report: with them on (stops and
/// lift-off still off), the energy above equilibrium falls monotonically between samples, and
/// the energy lost by each time equals the dampers' power integrated up to it (Simpson's rule
/// on 2 kHz samples) within 1e-4 of the initial disturbance.
#[test]
fn the_dampers_dissipate_exactly_the_energy_they_report() {
    for (name, v) in vehicles() {
        // the bars of the M113 are the only springs there: also check a bar is conservative
        assert!(v.stations[0].spring.static_torque_n_m(1.0).is_some());
        let options = MultibodyOptions {
            damping: true,
            ..MultibodyOptions::conservative()
        };
        let mb = MultibodyModel::new(&v, options).unwrap();
        let mut y0 = vec![0.0; 2 * v.layout.dof()];
        y0[0] = 0.03;
        y0[2] = 0.01;
        let mut trace = EnergyTrace::new(&mb, v.stations.len());
        let e_static = mb.energy(&vec![0.0; y0.len()], &trace.road).total_j();
        free_motion(&mb, &y0, 3.0, 2000.0, tight(), &mut trace).unwrap();
        let scale = trace.total_j[0] - e_static;
        for w in trace.total_j.windows(2) {
            assert!(
                w[1] <= w[0] + 1e-9 * scale,
                "{name}: energy rose from {} to {}",
                w[0],
                w[1]
            );
        }
        assert!(
            trace.total_j.last().unwrap() - e_static < 0.2 * scale,
            "{name}: the motion should have decayed"
        );
        assert!(trace.damper_w.iter().all(|p| *p >= 0.0));
        // Simpson's rule over pairs of intervals: work dissipated up to each even sample
        let h = trace.t_s[1] - trace.t_s[0];
        let mut work = 0.0;
        let mut worst = 0.0f64;
        for i in (2..trace.damper_w.len()).step_by(2) {
            let p = &trace.damper_w;
            work += h / 3.0 * (p[i - 2] + 4.0 * p[i - 1] + p[i]);
            let lost = trace.total_j[0] - trace.total_j[i];
            worst = worst.max((lost - work).abs() / scale);
        }
        println!(
            "{name}: {:.3} J of {scale:.3} J dissipated, balance error {worst:.2e}",
            work
        );
        assert!(work > 0.5 * scale, "{name}: only {work} J dissipated");
        assert!(worst < 1e-4, "{name}: energy balance off by {worst:e}");
    }
}
