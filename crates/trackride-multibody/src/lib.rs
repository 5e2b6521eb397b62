//! trackride-multibody: an independent formulation of the same vehicle, derived from
//! Lagrange's equations (docs/MULTIBODY.md) rather than from the paper's force balances: the
//! hull a rigid body in heave, pitch and roll with exact rotation kinematics, each arm + wheel
//! a point mass on a revolute joint at its pivot, gravity, the spring units (hydro-gas or
//! torsion bar) as absolute non-linear torques through the same law objects as the paper
//! model (`trackride_core::suspension`), the dampers, pad springs on the absolute deflection,
//! the same stops and lift-off, for any station count. It finds its own static equilibrium
//! (Newton, `statics`), and states are deviations from it, as in the paper model, so both feed
//! the same observers, loop and linearisation.

mod energy;
mod error;
mod kinematics;
mod statics;

pub use energy::Energy;
pub use error::MultibodyError;
pub use statics::MultibodyStatics;

use kinematics::{ArmGeometry, Attitude, V3};
use nalgebra::Matrix3;
use trackride_core::Formulation;
use trackride_core::eom::{Excitation, GasExhausted, StationRecords, StationState};
use trackride_core::suspension::{
    Damper, DamperLaw, RideLaw, RideSpring, Spring, SpringLaw, Stops,
};
use trackride_core::vehicle::{Layout, Vehicle};

/// Which force elements act; the energy test switches the dissipative and one-sided ones off.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MultibodyOptions {
    /// The dampers.
    pub damping: bool,
    /// Rebound and bump stops.
    pub stops: bool,
    /// Wheels may leave the ground (contact force clipped at zero); false: a linear pad spring
    /// that also pulls.
    pub lift_off: bool,
    /// Hull yaw inertia, kg m². It enters only through ω_z = -θ̇ sin ϕ (second order); the
    /// paper gives none. ASSUMED default I + J (perpendicular-axis bound) when `None`.
    pub yaw_inertia_kg_m2: Option<f64>,
}

impl MultibodyOptions {
    /// Everything the vehicle file says: damping and stops on, lift-off as the vehicle's.
    pub fn for_vehicle(v: &Vehicle) -> Self {
        MultibodyOptions {
            damping: true,
            stops: true,
            lift_off: v.lift_off,
            yaw_inertia_kg_m2: None,
        }
    }
    /// A conservative system: no damper, no stops, a two-sided pad spring.
    pub fn conservative() -> Self {
        MultibodyOptions {
            damping: false,
            stops: false,
            lift_off: false,
            yaw_inertia_kg_m2: None,
        }
    }
}

/// Which law the spring units follow: slow loading from the charge state (statics) or the
/// ride law about the static state (dynamics), MODEL.md §3.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Law {
    Static,
    Ride,
}

#[derive(Clone, Debug)]
struct StationModel {
    geometry: ArmGeometry,
    mass_kg: f64,
    pad_n_per_m: f64,
    spring: Spring,
    /// The ride law about this formulation's own static state.
    ride: RideSpring,
    damper: Damper,
    stops: Stops,
}

/// `M(q) q̈ = b(q, q̇, road)` in arrow form: dense 3×3 hull block, one coupling column and one
/// diagonal entry per arm (docs/MULTIBODY.md §5).
struct Arrow {
    hull: Matrix3<f64>,
    hull_rhs: V3,
    coupling: Vec<V3>,
    arm_inertia: Vec<f64>,
    arm_rhs: Vec<f64>,
}

/// The Lagrangian multibody model of one vehicle about its own static equilibrium.
#[derive(Clone, Debug)]
pub struct MultibodyModel {
    layout: Layout,
    stations: Vec<StationModel>,
    hull_mass_kg: f64,
    /// Principal inertias about body x (roll J), y (pitch I), z (yaw), kg m².
    inertia: V3,
    gravity_m_s2: f64,
    /// M_tot h_cg, kg m: the pitch moment per unit forward acceleration (MODEL.md §11).
    pitch_load_kg_m: f64,
    driver: V3,
    options: MultibodyOptions,
    statics: MultibodyStatics,
    /// Absolute generalised coordinates at static equilibrium [z, θ, ϕ, γ_1..γ_2n].
    q_static: Vec<f64>,
}

impl MultibodyModel {
    /// Build the model and solve its static equilibrium.
    pub fn new(v: &Vehicle, options: MultibodyOptions) -> Result<MultibodyModel, MultibodyError> {
        if let Some(iz) = options.yaw_inertia_kg_m2
            && !(iz.is_finite() && iz > 0.0)
        {
            return Err(MultibodyError::Parameter {
                field: "yaw_inertia_kg_m2",
                reason: format!("must be a positive finite number, got {iz}"),
            });
        }
        let h = &v.hull;
        let stations = v
            .stations
            .iter()
            .map(|s| StationModel {
                geometry: ArmGeometry {
                    pivot: V3::new(
                        s.pivot_ahead_of_cg_m(h),
                        s.lateral_offset_m,
                        -s.pivot_below_cg_m,
                    ),
                    arm_m: s.arm_length_m,
                },
                mass_kg: s.unsprung_mass_kg,
                pad_n_per_m: s.pad_stiffness_n_per_m,
                spring: s.spring.clone(),
                ride: s.spring.ride(s.stops.rebound_angle_rad),
                damper: s.damper,
                stops: s.stops,
            })
            .collect();
        let yaw = options
            .yaw_inertia_kg_m2
            .unwrap_or(h.pitch_inertia_kg_m2 + h.roll_inertia_kg_m2);
        let mut model = MultibodyModel {
            layout: v.layout,
            stations,
            hull_mass_kg: h.mass_kg,
            inertia: V3::new(h.roll_inertia_kg_m2, h.pitch_inertia_kg_m2, yaw),
            gravity_m_s2: v.gravity_m_s2,
            pitch_load_kg_m: v.total_mass_kg() * h.h_cg_m,
            driver: V3::new(v.driver_x_m, v.driver_y_m, 0.0),
            options,
            statics: MultibodyStatics::unsolved(v.layout),
            q_static: vec![0.0; v.layout.dof()],
        };
        let st = statics::solve(&model)?;
        model.q_static[0] = st.heave_m;
        model.q_static[1] = st.pitch_rad;
        model.q_static[2] = st.roll_rad;
        model.q_static[3..].copy_from_slice(&st.arm_angle_rad);
        for (k, s) in model.stations.iter_mut().enumerate() {
            s.ride = s.spring.ride(st.arm_angle_rad[k]);
        }
        model.statics = st;
        Ok(model)
    }

    pub fn statics(&self) -> &MultibodyStatics {
        &self.statics
    }

    pub fn options(&self) -> &MultibodyOptions {
        &self.options
    }

    fn dof(&self) -> usize {
        self.layout.dof()
    }

    /// Absolute coordinates [z, θ, ϕ, γ_k] and rates of a deviation state.
    fn absolute(&self, y: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let dof = self.dof();
        let q = (0..dof).map(|i| self.q_static[i] + y[i]).collect();
        (q, y[dof..2 * dof].to_vec())
    }

    /// Assemble the equations at absolute coordinates q, rates qd (docs/MULTIBODY.md §3-5).
    fn assemble(
        &self,
        q: &[f64],
        qd: &[f64],
        input: &Excitation,
        law: Law,
        out: &mut StationRecords,
    ) -> Result<Arrow, GasExhausted> {
        let g = self.gravity_m_s2;
        let att = Attitude::new(q[1], q[2], qd[1], qd[2]);
        let ib = self.inertia;
        let iw = ib.component_mul(&att.omega);
        // hull: translation M z̈ = -M g, rotation G^T (I ω̇ + ω × I ω) = 0 (eq. 9), and the
        // pitch load of a forward acceleration (MODEL.md §11)
        let gyro = ib.component_mul(&att.omega_dot_bias) + att.omega.cross(&iw);
        let g_th_i = ib.component_mul(&att.g_theta);
        let mut hull = Matrix3::new(
            self.hull_mass_kg,
            0.0,
            0.0,
            0.0,
            att.g_theta.dot(&g_th_i),
            0.0,
            0.0,
            0.0,
            ib.x,
        );
        let mut hull_rhs = V3::new(
            -self.hull_mass_kg * g,
            -att.g_theta.dot(&gyro) - self.pitch_load_kg_m * input.longitudinal_acc_m_s2,
            -att.g_phi.dot(&gyro),
        );
        let n = self.stations.len();
        let mut coupling = vec![V3::zeros(); n];
        let mut arm_inertia = vec![0.0; n];
        let mut arm_rhs = vec![0.0; n];
        for (k, s) in self.stations.iter().enumerate() {
            let gamma = q[3 + k];
            let gamma_dot = qd[3 + k];
            let (w, dw, ddw) = s.geometry.wheel(gamma);
            // partial velocities of the wheel centre (eq. 4)
            let u = [att.up, att.g_theta.cross(&w), att.g_phi.cross(&w)];
            // wheel acceleration at q̈ = 0 (eq. 5)
            let bias = att.point_bias(&w)
                + 2.0 * gamma_dot * att.omega.cross(&dw)
                + gamma_dot * gamma_dot * ddw;
            // pad on the absolute deflection, vertical in the world (eq. 7)
            let z_w = q[0] + att.up.dot(&w);
            let raw = s.pad_n_per_m * (input.road_m[k] - z_w);
            let lifted = self.options.lift_off && raw < 0.0;
            let pad = if lifted { 0.0 } else { raw };
            let force = att.up * (pad - s.mass_kg * g);
            // spring unit, damper and stops: torques between hull and arm (eq. 8)
            let exhausted = GasExhausted {
                station: k,
                arm_angle_rad: gamma,
            };
            let (spring, gauge) = match law {
                Law::Static => {
                    let t = s.spring.static_torque_n_m(gamma).ok_or(exhausted)?;
                    let gauge = s
                        .spring
                        .as_hydro_gas()
                        .map(|u| u.static_pressure_pa(gamma) - u.atmospheric_pressure_pa);
                    (t, gauge)
                }
                Law::Ride => (
                    s.ride.torque_n_m(gamma).ok_or(exhausted)?,
                    s.ride.gauge_pressure_pa(gamma),
                ),
            };
            let mut torque = -spring;
            // the passive damper, or a semi-active one in its place (MODEL.md §10)
            let control = input.actuation;
            let lever = s.geometry.arm_m * gamma.sin();
            let damper = match (self.options.damping, control.and_then(|a| a.damping(k))) {
                (_, Some(c_vert)) => c_vert * lever * lever * gamma_dot,
                (true, None) => s.damper.torque_n_m(gamma, gamma_dot),
                (false, None) => 0.0,
            };
            torque -= damper;
            // an active force, up on the hull and down on the wheel along the hull's vertical:
            // internal to the vehicle, it acts on the arm alone, -F_a L sin γ (dw·e_z = L sin γ)
            let actuator_n = control.map_or(0.0, |a| a.force(k));
            torque -= actuator_n * dw.z;
            let (on_rebound, on_bump) = if self.options.stops {
                torque += s.stops.torque_n_m(gamma);
                (s.stops.on_rebound(gamma), s.stops.on_bump(gamma))
            } else {
                (false, false)
            };
            let m = s.mass_kg;
            for i in 0..3 {
                for j in 0..3 {
                    hull[(i, j)] += m * u[i].dot(&u[j]);
                }
                hull_rhs[i] += force.dot(&u[i]) - m * u[i].dot(&bias);
                coupling[k][i] = m * u[i].dot(&dw);
            }
            arm_inertia[k] = m * dw.dot(&dw);
            arm_rhs[k] = force.dot(&dw) + torque - m * dw.dot(&bias);
            out.set(
                k,
                StationState {
                    arm_angle_rad: gamma,
                    contact_force_n: pad,
                    gas_gauge_pressure_pa: gauge.unwrap_or(0.0),
                    spring_torque_n_m: spring,
                    damper_power_w: damper * gamma_dot,
                    applied_damping_n_s_per_m: control.and_then(|a| a.damping(k)).unwrap_or(0.0),
                    actuator_force_n: actuator_n,
                    actuator_power_w: -actuator_n * dw.z * gamma_dot,
                    on_rebound_stop: on_rebound,
                    on_bump_stop: on_bump,
                    lifted_off: lifted,
                },
            );
        }
        Ok(Arrow {
            hull,
            hull_rhs,
            coupling,
            arm_inertia,
            arm_rhs,
        })
    }

    /// Generalised forces at rest with the static law: zero at static equilibrium.
    fn static_residuals(&self, q: &[f64]) -> Result<Vec<f64>, GasExhausted> {
        let n = self.stations.len();
        let mut out = StationRecords::new(n);
        let road = vec![0.0; n];
        let a = self.assemble(
            q,
            &vec![0.0; q.len()],
            &Excitation::road(&road),
            Law::Static,
            &mut out,
        )?;
        let mut r = a.hull_rhs.as_slice().to_vec();
        r.extend_from_slice(&a.arm_rhs);
        Ok(r)
    }
}

impl Formulation for MultibodyModel {
    fn name(&self) -> &'static str {
        "multibody"
    }

    fn layout(&self) -> Layout {
        self.layout
    }

    fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        let (q, qd) = self.absolute(y);
        let a = self.assemble(&q, &qd, input, Law::Ride, out)?;
        // eliminate the diagonal arm block: Schur complement on the hull (eq. 10)
        let mut s = a.hull;
        let mut r = a.hull_rhs;
        for k in 0..self.stations.len() {
            let inv = 1.0 / a.arm_inertia[k];
            s -= a.coupling[k] * a.coupling[k].transpose() * inv;
            r -= a.coupling[k] * (a.arm_rhs[k] * inv);
        }
        let u = s
            .lu()
            .solve(&r)
            .expect("the hull's effective inertia is positive definite");
        qdd[..3].copy_from_slice(u.as_slice());
        for k in 0..self.stations.len() {
            qdd[3 + k] = (a.arm_rhs[k] - a.coupling[k].dot(&u)) / a.arm_inertia[k];
        }
        Ok(())
    }

    /// Exact vertical acceleration of the driver's point: z̈ + up·(ω̇ × p + ω × (ω × p)).
    fn driver_acceleration(&self, y: &[f64], qdd: &[f64]) -> f64 {
        let (q, qd) = self.absolute(y);
        let att = Attitude::new(q[1], q[2], qd[1], qd[2]);
        let omega_dot = att.g_theta * qdd[1] + att.g_phi * qdd[2];
        qdd[0]
            + att
                .up
                .dot(&(omega_dot.cross(&self.driver) + att.point_bias(&self.driver)))
    }

    /// Exact vertical displacement of the driver's point from static, m.
    fn driver_displacement(&self, y: &[f64]) -> f64 {
        let (q, _) = self.absolute(y);
        let now = q[0] + Attitude::new(q[1], q[2], 0.0, 0.0).up.dot(&self.driver);
        let qs = &self.q_static;
        let then = qs[0] + Attitude::new(qs[1], qs[2], 0.0, 0.0).up.dot(&self.driver);
        now - then
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::vehicle::VehicleSpec;

    /// The paper tank and the M113-class carrier (torsion bars, rotary dampers).
    fn vehicles() -> Vec<(&'static str, Vehicle)> {
        let m113: VehicleSpec =
            toml::from_str(include_str!("../../../examples/m113-vehicle.toml")).unwrap();
        vec![
            ("paper", VehicleSpec::default().validate().unwrap()),
            ("m113", m113.validate().unwrap()),
        ]
    }

    fn state(mb: &MultibodyModel, scale: f64) -> Vec<f64> {
        let dof = mb.dof();
        (0..2 * dof)
            .map(|i| {
                if i < dof {
                    scale * ((i as f64) * 1.3).sin()
                } else {
                    0.4 * ((i as f64) * 0.7).cos()
                }
            })
            .collect()
    }

    /// Lagrange's equations evaluated numerically from the energy function alone:
    /// d/dt ∂T/∂q̇ - ∂T/∂q + ∂V/∂q = 0 at the accelerations the model returns. This checks the
    /// mass matrix, the Coriolis and gyroscopic terms and every conservative force (gas springs
    /// and torsion bars alike) against T and V independently of how `assemble` writes them.
    #[test]
    fn accelerations_satisfy_lagrange_equations_of_the_energy() {
        for (name, v) in vehicles() {
            let mb = MultibodyModel::new(&v, MultibodyOptions::conservative()).unwrap();
            let road = vec![0.0; mb.layout.count()];
            // small motion, and the hull at large pitch and roll
            let mut large = state(&mb, 0.02);
            large[1] = 0.7;
            large[2] = -0.5;
            for y in [state(&mb, 0.02), large] {
                lagrange_residuals(name, &mb, &road, &y);
            }
        }
    }

    fn lagrange_residuals(name: &str, mb: &MultibodyModel, road: &[f64], y: &[f64]) {
        let dof = mb.dof();
        let mut qdd = vec![0.0; dof];
        let mut out = StationRecords::new(road.len());
        Formulation::accelerations(mb, y, &Excitation::road(road), &mut qdd, &mut out).unwrap();
        let t = |y: &[f64]| mb.energy(y, road).kinetic_j;
        let v = |y: &[f64]| mb.energy(y, road).potential_j;
        // nested fourth-order differences: h = 1e-3 balances truncation and round-off
        let h = 1e-3;
        let d = |f: &dyn Fn(&[f64]) -> f64, y: &[f64], i: usize| {
            // fourth-order central difference
            let at = |x: f64| {
                let mut a = y.to_vec();
                a[i] += x;
                f(&a)
            };
            (at(-2.0 * h) - 8.0 * at(-h) + 8.0 * at(h) - at(2.0 * h)) / (12.0 * h)
        };
        for j in 0..dof {
            // ∂T/∂q̇_j as a function of the state
            let p = |y: &[f64]| d(&t, y, dof + j);
            // d/dt p = Σ ∂p/∂q_i q̇_i + ∂p/∂q̇_i q̈_i
            let mut dpdt = 0.0;
            for i in 0..dof {
                dpdt += d(&p, y, i) * y[dof + i] + d(&p, y, dof + i) * qdd[i];
            }
            let (dt, dv) = (d(&t, y, j), d(&v, y, j));
            let res = dpdt - dt + dv;
            // terms of a wrong Coriolis or gyroscopic expression are ~1e-3 of these
            let scale = dpdt.abs() + dt.abs() + dv.abs() + 1e4;
            assert!(
                res.abs() < 1e-5 * scale,
                "{name}: coordinate {j}: residual {res} (scale {scale})"
            );
        }
    }

    #[test]
    fn rests_at_its_own_static_equilibrium() {
        for (name, v) in vehicles() {
            let mb = MultibodyModel::new(&v, MultibodyOptions::for_vehicle(&v)).unwrap();
            let n = mb.layout.count();
            let mut qdd = vec![1.0; mb.dof()];
            let mut out = StationRecords::new(n);
            let zero = vec![0.0; 2 * mb.dof()];
            let road = vec![0.0; n];
            Formulation::accelerations(&mb, &zero, &Excitation::road(&road), &mut qdd, &mut out)
                .unwrap();
            assert!(qdd.iter().all(|a| a.abs() < 1e-7), "{name}: {qdd:?}");
            let st = mb.statics();
            let load: f64 = st.wheel_load_n.iter().sum();
            assert!(
                (load - v.weight_n()).abs() < 1e-8 * v.weight_n(),
                "{name}: {load} vs {}",
                v.weight_n()
            );
            assert!(st.residual_relative < 1e-10);
        }
    }

    #[test]
    fn symmetric_vehicle_rests_level_in_roll() {
        let mut spec = VehicleSpec::default();
        spec.hull.cg_from_left_m = spec.hull.track_width_m / 2.0;
        let v = spec.validate().unwrap();
        let mb = MultibodyModel::new(&v, MultibodyOptions::for_vehicle(&v)).unwrap();
        assert!(
            mb.statics().roll_rad.abs() < 1e-10,
            "{}",
            mb.statics().roll_rad
        );
        for k in 0..7 {
            let (l, r) = (
                mb.statics().wheel_load_n[k],
                mb.statics().wheel_load_n[k + 7],
            );
            assert!((l - r).abs() < 1e-6 * l);
        }
    }
}
