//! Exact kinematics of the hull and the arms (docs/MULTIBODY.md §1-2). The hull attitude is
//! R = R_y(θ) R_x(ϕ): pitch nose-down about +y, then roll left-up about the body x axis. All
//! vectors are in hull (body) axes: x forward, y left, z up.

use nalgebra::Vector3;

pub(crate) type V3 = Vector3<f64>;

/// What the hull attitude and its rates give every station.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Attitude {
    /// World up in body axes, R^T e_z (docs/MULTIBODY.md eq. 2).
    pub up: V3,
    /// Body angular velocity ω = G_θ θ̇ + G_ϕ ϕ̇.
    pub omega: V3,
    /// Partial angular velocity ∂ω/∂θ̇ = (0, cos ϕ, -sin ϕ).
    pub g_theta: V3,
    /// Partial angular velocity ∂ω/∂ϕ̇ = (1, 0, 0).
    pub g_phi: V3,
    /// ω̇ at zero generalised accelerations, Ġ q̇ = (0, -θ̇ϕ̇ sin ϕ, -θ̇ϕ̇ cos ϕ).
    pub omega_dot_bias: V3,
}

impl Attitude {
    pub fn new(theta: f64, phi: f64, theta_dot: f64, phi_dot: f64) -> Attitude {
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        let g_theta = V3::new(0.0, cp, -sp);
        let g_phi = V3::new(1.0, 0.0, 0.0);
        Attitude {
            up: V3::new(-st, ct * sp, ct * cp),
            omega: g_theta * theta_dot + g_phi * phi_dot,
            g_theta,
            g_phi,
            omega_dot_bias: V3::new(0.0, -theta_dot * phi_dot * sp, -theta_dot * phi_dot * cp),
        }
    }

    /// Acceleration (body axes) of a hull point p relative to the CG at zero generalised
    /// accelerations: Ġq̇ × p + ω × (ω × p).
    pub fn point_bias(&self, p: &V3) -> V3 {
        self.omega_dot_bias.cross(p) + self.omega.cross(&self.omega.cross(p))
    }
}

/// Wheel centre of one trailing arm relative to the hull CG, and its derivatives in γ.
#[derive(Clone, Copy, Debug)]
pub(crate) struct ArmGeometry {
    /// Pivot position in body axes: (l_i - l_CG, b_k, -d_i), m.
    pub pivot: V3,
    /// L, m.
    pub arm_m: f64,
}

impl ArmGeometry {
    /// w(γ) = pivot + L (-sin γ, 0, -cos γ): the wheel trails and hangs below the pivot.
    pub fn wheel(&self, gamma: f64) -> (V3, V3, V3) {
        let (s, c) = gamma.sin_cos();
        let l = self.arm_m;
        let w = self.pivot + V3::new(-l * s, 0.0, -l * c);
        let dw = V3::new(-l * c, 0.0, l * s);
        let ddw = V3::new(l * s, 0.0, l * c);
        (w, dw, ddw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R = R_y(θ) R_x(ϕ), built from the two elementary rotation matrices.
    fn rotation(th: f64, ph: f64) -> nalgebra::Matrix3<f64> {
        let (st, ct, sp, cp) = (th.sin(), th.cos(), ph.sin(), ph.cos());
        let ry = nalgebra::Matrix3::new(ct, 0.0, st, 0.0, 1.0, 0.0, -st, 0.0, ct);
        let rx = nalgebra::Matrix3::new(1.0, 0.0, 0.0, 0.0, cp, -sp, 0.0, sp, cp);
        ry * rx
    }

    /// The up vector is the third row of R_y(θ) R_x(ϕ), built here from the two matrices.
    #[test]
    fn up_vector_is_the_transposed_rotation_of_world_up() {
        let (th, ph) = (0.3_f64, -0.2_f64);
        let r = rotation(th, ph);
        let up = r.transpose() * V3::z();
        let a = Attitude::new(th, ph, 0.0, 0.0);
        assert!((a.up - up).norm() < 1e-15);
        // a point ahead of the CG moves down for nose-down pitch, a point on the left up for roll
        assert!((r * V3::x()).z < 0.0);
        let r_roll = Attitude::new(0.0, 0.1, 0.0, 0.0);
        assert!(r_roll.up.dot(&V3::y()) > 0.0);
    }

    /// ω from the rotation rate: R^T Ṙ = [ω]×, by central differences in time.
    #[test]
    fn angular_velocity_matches_the_rotation_rate() {
        let rot = rotation;
        let (th, ph, thd, phd) = (0.2, 0.35, 0.7, -1.1);
        let h = 1e-6;
        let rdot = (rot(th + thd * h, ph + phd * h) - rot(th - thd * h, ph - phd * h)) / (2.0 * h);
        let w = rot(th, ph).transpose() * rdot;
        let a = Attitude::new(th, ph, thd, phd);
        let omega = V3::new(w[(2, 1)], w[(0, 2)], w[(1, 0)]);
        assert!((omega - a.omega).norm() < 1e-8, "{omega} vs {}", a.omega);
        // and the bias of ω̇: d/dt of G(ϕ) at constant rates
        let a2 = Attitude::new(th + thd * h, ph + phd * h, thd, phd);
        let a1 = Attitude::new(th - thd * h, ph - phd * h, thd, phd);
        let wdot = (a2.omega - a1.omega) / (2.0 * h);
        assert!((wdot - a.omega_dot_bias).norm() < 1e-8);
    }

    #[test]
    fn arm_derivatives_are_exact() {
        let g = ArmGeometry {
            pivot: V3::new(2.0, 1.1, -0.3),
            arm_m: 0.55,
        };
        let (gamma, h) = (0.9, 1e-5);
        let (_, dw, ddw) = g.wheel(gamma);
        let fd1 = (g.wheel(gamma + h).0 - g.wheel(gamma - h).0) / (2.0 * h);
        let fd2 = (g.wheel(gamma + h).1 - g.wheel(gamma - h).1) / (2.0 * h);
        assert!((fd1 - dw).norm() < 1e-9 && (fd2 - ddw).norm() < 1e-9);
        // the wheel rises (z grows) as γ grows: bump is +γ
        assert!(dw.z > 0.0);
    }
}
