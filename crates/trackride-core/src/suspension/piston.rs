//! The piston line of a hydro-gas unit or a piston damper: stroke from full rebound x(γ) and
//! its moment arm r(γ) = dx/dγ about the pivot (MODEL.md §3). Angles are total arm angles γ
//! from the downward vertical, rad, +γ bump.

/// How piston stroke follows the arm angle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kinematics {
    /// Lever L0 perpendicular to the arm, piston line fixed in the hull:
    /// x = L0 (cos α - cos γ), r = dx/dγ = L0 sin γ.
    Lever,
    /// x = L0 (γ - α), r = L0.
    ConstantArm,
}

/// The piston line of one station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Piston {
    pub kinematics: Kinematics,
    /// L0, m.
    pub lever_arm_m: f64,
    /// α: arm angle at full rebound (zero stroke), rad.
    pub rebound_angle_rad: f64,
}

impl Piston {
    /// Stroke from full rebound, m; zero below full rebound (MODEL.md §3).
    pub fn stroke_m(&self, gamma: f64) -> f64 {
        let a = self.rebound_angle_rad;
        let x = match self.kinematics {
            Kinematics::Lever => self.lever_arm_m * (a.cos() - gamma.cos()),
            Kinematics::ConstantArm => self.lever_arm_m * (gamma - a),
        };
        x.max(0.0)
    }

    /// Moment arm r(γ) = dx/dγ of the piston force about the pivot, m.
    pub fn moment_arm_m(&self, gamma: f64) -> f64 {
        match self.kinematics {
            Kinematics::Lever => self.lever_arm_m * gamma.sin(),
            Kinematics::ConstantArm => self.lever_arm_m,
        }
    }

    /// The arm angle at which the stroke reaches `x_m`, if within (α, π).
    pub fn angle_at_stroke_rad(&self, x_m: f64) -> Option<f64> {
        let a = self.rebound_angle_rad;
        match self.kinematics {
            Kinematics::Lever => {
                let c = a.cos() - x_m / self.lever_arm_m;
                (c > -1.0).then(|| c.acos())
            }
            Kinematics::ConstantArm => {
                let g = a + x_m / self.lever_arm_m;
                (g < std::f64::consts::PI).then_some(g)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn moment_arm_is_the_derivative_of_the_stroke() {
        for kinematics in [Kinematics::Lever, Kinematics::ConstantArm] {
            let p = Piston {
                kinematics,
                lever_arm_m: 0.137,
                rebound_angle_rad: 32f64.to_radians(),
            };
            for g_deg in [40.0, 55.0, 70.0] {
                let g: f64 = f64::to_radians(g_deg);
                let h = 1e-6;
                let fd = (p.stroke_m(g + h) - p.stroke_m(g - h)) / (2.0 * h);
                assert!(
                    (fd - p.moment_arm_m(g)).abs() < 1e-9,
                    "{kinematics:?} {g_deg}°"
                );
                let x = p.stroke_m(g);
                assert!((p.angle_at_stroke_rad(x).unwrap() - g).abs() < 1e-12);
            }
            assert_eq!(p.stroke_m(p.rebound_angle_rad - 0.1), 0.0);
        }
    }
}
