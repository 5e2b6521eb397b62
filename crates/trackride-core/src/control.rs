//! Controllers in the loop (MODEL.md §10): what a controller commands at each station
//! (`Actuation`: a semi-active damper coefficient replacing the passive damper, or an active
//! force in parallel with the unit), the interface a control law implements (`Controller`),
//! and the station velocities it sees (`StationVelocities`). The laws themselves live in
//! trackride-control.

use crate::eom::sizes::MAX_LANES;
use crate::vehicle::MAX_STATIONS;

/// The commands of one instant, per station.
#[derive(Clone, Debug, PartialEq)]
pub struct Actuation {
    len: usize,
    /// Stations whose passive damper is replaced by a semi-active one.
    pub(crate) semi_active: [bool; MAX_LANES],
    /// The semi-active damper's vertical-equivalent coefficient c_vert at the wheel, N s/m:
    /// arm torque c_vert (L sin γ)² ψ̇ (MODEL.md §10).
    pub(crate) damping_n_s_per_m: [f64; MAX_LANES],
    /// Active force F_a, N, up on the hull and down on the wheel: arm torque -F_a L sin γ.
    pub(crate) force_n: [f64; MAX_LANES],
    any_semi_active: bool,
    any_force: bool,
    /// The controller's switching state (one bit per station and switch), for the
    /// integrator's event control: steps across a switch are shortened like steps across a
    /// contact.
    pub switches: u64,
}

impl Actuation {
    /// No command at `len` stations: the passive vehicle.
    pub fn passive(len: usize) -> Self {
        assert!(
            len <= MAX_STATIONS,
            "{len} stations: at most {MAX_STATIONS}"
        );
        Actuation {
            len,
            semi_active: [false; MAX_LANES],
            damping_n_s_per_m: [0.0; MAX_LANES],
            force_n: [0.0; MAX_LANES],
            any_semi_active: false,
            any_force: false,
            switches: 0,
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Replace station `k`'s passive damper by a semi-active one of coefficient `c` (N s/m,
    /// vertical-equivalent at the wheel).
    pub fn set_damping(&mut self, k: usize, c_n_s_per_m: f64) {
        assert!(k < self.len);
        self.semi_active[k] = true;
        self.damping_n_s_per_m[k] = c_n_s_per_m;
        self.any_semi_active = true;
    }

    /// An active force at station `k`, N (up on the hull).
    pub fn set_force(&mut self, k: usize, force_n: f64) {
        assert!(k < self.len);
        self.force_n[k] = force_n;
        self.any_force = true;
    }

    /// Station `k`'s semi-active coefficient, if its damper is semi-active.
    pub fn damping(&self, k: usize) -> Option<f64> {
        self.semi_active[k].then_some(self.damping_n_s_per_m[k])
    }

    /// Station `k`'s active force, N.
    pub fn force(&self, k: usize) -> f64 {
        self.force_n[k]
    }

    pub fn has_semi_active(&self) -> bool {
        self.any_semi_active
    }

    pub fn has_force(&self) -> bool {
        self.any_force
    }
}

/// A station's geometry as a controller needs it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StationGeometry {
    /// l_i - l_CG, m.
    pub ahead_m: f64,
    /// b_k, m.
    pub lateral_m: f64,
    /// L, m.
    pub arm_m: f64,
    /// ρ, static arm angle, rad.
    pub rho: f64,
}

/// The velocities a controller sees at one station (MODEL.md §10), m/s, up positive.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StationVelocities {
    /// v_s: the hull at the wheel, Ẋ - D θ̇ + b ϕ̇ + C ψ̇ θ.
    pub hull_m_s: f64,
    /// v_w: the wheel centre, v_s + S ψ̇ (S = L sin γ, the wheel's vertical lever).
    pub wheel_m_s: f64,
}

impl StationGeometry {
    /// The velocities at state y = [q, q̇] (deviation state, `dof` coordinates), station `k`.
    pub fn velocities(&self, y: &[f64], dof: usize, k: usize) -> StationVelocities {
        let (x_dot, th, th_dot, ph_dot) = (y[dof], y[1], y[dof + 1], y[dof + 2]);
        let (psi, psi_dot) = (y[3 + k], y[dof + 3 + k]);
        let (sin, cos) = (self.rho + psi).sin_cos();
        let (s, c) = (self.arm_m * sin, self.arm_m * cos);
        let d = self.ahead_m - s;
        let hull = x_dot - d * th_dot + self.lateral_m * ph_dot + c * psi_dot * th;
        StationVelocities {
            hull_m_s: hull,
            wheel_m_s: hull + s * psi_dot,
        }
    }
}

/// A control law in the loop. It reads the vehicle's deviation state y and sets a demand per
/// station (`demand`), either at every evaluation (continuous) or at a fixed update rate with
/// the demands held in between, as a digital controller samples and holds; the demands then
/// command the stations through the controller's own states z (e.g. the lag of a variable
/// damper), which are integrated with the vehicle's (`apply`).
pub trait Controller: Sync {
    /// The number of the controller's own states.
    fn states(&self) -> usize;
    /// Their values at the start (the vehicle at rest).
    fn initial_states(&self, z: &mut [f64]);
    /// Updates per second, Hz: the law reads the state at t = i / rate and its demands hold
    /// until the next update; None: it reads the state at every evaluation.
    fn update_rate_hz(&self) -> Option<f64>;
    /// The demand at each station (one value per station) for the vehicle state `y` at `t`,
    /// and the law's switching state (bits the integrator shortens steps across, for a law
    /// read at every evaluation).
    fn demand(&self, t: f64, y: &[f64], demand: &mut [f64]) -> u64;
    /// The commands from the demands and the own states `z`, and dz/dt.
    fn apply(&self, demand: &[f64], z: &[f64], actuation: &mut Actuation, dz: &mut [f64]);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn velocities_follow_model_md_section_10() {
        let g = StationGeometry {
            ahead_m: 1.5,
            lateral_m: 1.1,
            arm_m: 0.5,
            rho: 1.0,
        };
        let dof = 3 + 2;
        let mut y = vec![0.0; 2 * dof];
        y[dof] = 0.3; // Ẋ
        y[1] = 0.02; // θ
        y[dof + 1] = -0.1; // θ̇
        y[dof + 2] = 0.05; // ϕ̇
        y[3] = 0.1; // ψ_0
        y[dof + 3] = 0.7; // ψ̇_0
        let v = g.velocities(&y, dof, 0);
        let (s, c) = (0.5 * 1.1f64.sin(), 0.5 * 1.1f64.cos());
        let hull = 0.3 - (1.5 - s) * -0.1 + 1.1 * 0.05 + c * 0.7 * 0.02;
        assert!((v.hull_m_s - hull).abs() < 1e-15);
        assert!((v.wheel_m_s - (hull + s * 0.7)).abs() < 1e-15);
        let mut a = Actuation::passive(4);
        assert!(!a.has_semi_active() && !a.has_force());
        a.set_damping(1, 3e4);
        a.set_force(2, -500.0);
        assert_eq!(a.damping(1), Some(3e4));
        assert_eq!(a.damping(0), None);
        assert_eq!(a.force(2), -500.0);
    }
}
