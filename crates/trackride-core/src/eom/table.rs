//! The station constants of the fast evaluation: each station's geometry, static state and
//! force laws (MODEL.md §2-3, §9) as one array per quantity, padded to whole vectors with
//! copies of the last station, with the products the passes need precomputed. A station's
//! unit and damper appear as coefficients; those of the kinds it does not have are zero (a
//! torsion bar's gas has no area, a hydro-gas unit's bar no rate, a rotary damper a unit
//! moment arm), so every lane runs the same arithmetic.

use super::sizes::MAX_LANES;
use crate::statics::StaticStation;
use crate::suspension::{Damper, Kinematics, Piston, Spring};
use crate::vehicle::{Hull, Station};

/// One station's constants, from the vehicle and its static solution.
#[derive(Clone, Debug)]
pub(super) struct StationConstants {
    /// l_i - l_CG, m.
    pub ahead_m: f64,
    /// b_k, m.
    pub lateral_m: f64,
    /// d_i, m.
    pub below_m: f64,
    pub mass_kg: f64,
    pub pad_n_per_m: f64,
    pub arm_m: f64,
    /// L cos ρ, m.
    pub arm_cos_rho_m: f64,
    /// ρ, rad.
    pub rho: f64,
    /// N_k, static contact force, N.
    pub static_load_n: f64,
    /// (N_k - m g), N: the static moment is T_st(γ) = (N - m g) L sin γ (MODEL.md §3).
    pub static_net_load_n: f64,
    /// The piston line of the hydro-gas unit, or else of the piston damper.
    pub piston: Option<Piston>,
    pub alpha: f64,
    pub bump: f64,
    pub stop_n_m_per_rad: f64,
    pub gas: Option<GasConstants>,
    /// Torsion bar: k_tb (N m/rad) and γ_free (rad).
    pub bar: Option<(f64, f64)>,
    /// The damper's coefficient along its moment arm, bump and rebound: c (N s/m) along the
    /// piston line, or c_rot (N m s/rad) on a unit moment arm.
    pub damping: (f64, f64),
    /// The damper's moment arm as (lever-kinematics L0, constant arm): the piston line's for a
    /// piston damper, (0, 1) for a rotary one.
    pub damper_arm: (f64, f64),
    /// Whether the damper's moment arm is the piston line's (a piston damper).
    pub damper_on_piston_line: bool,
}

/// A hydro-gas unit's constants: A, V_c, P_atm, n_ride and the static gas state p_st, V_st.
#[derive(Clone, Copy, Debug)]
pub(super) struct GasConstants {
    pub area_m2: f64,
    pub volume_m3: f64,
    pub p_atm_pa: f64,
    pub n_ride: f64,
    pub pressure_pa: f64,
    pub static_volume_m3: f64,
}

impl StationConstants {
    pub(super) fn new(s: &Station, ss: &StaticStation, hull: &Hull, g: f64) -> Self {
        let rho = ss.arm_angle_rad;
        let gas = s.spring.as_hydro_gas().map(|u| {
            let state = u.static_state(rho);
            GasConstants {
                area_m2: u.piston_area_m2,
                volume_m3: u.gas_volume_m3,
                p_atm_pa: u.atmospheric_pressure_pa,
                n_ride: u.n_ride,
                pressure_pa: state.pressure_pa,
                static_volume_m3: state.volume_m3,
            }
        });
        let bar = match &s.spring {
            Spring::TorsionBar(b) => Some((b.rate_n_m_per_rad, b.free_angle_rad)),
            Spring::HydroGas(_) => None,
        };
        let unit_line = s.spring.as_hydro_gas().map(|u| u.piston);
        let lever = |p: &Piston| match p.kinematics {
            Kinematics::Lever => (p.lever_arm_m, 0.0),
            Kinematics::ConstantArm => (0.0, p.lever_arm_m),
        };
        let (damping, damper_arm, damper_line) = match &s.damper {
            Damper::Piston(d) => {
                let c = d.coefficient_n_s_per_m;
                ((c.bump, c.rebound), lever(&d.piston), Some(d.piston))
            }
            Damper::Rotary(d) => {
                let c = d.coefficient_n_m_s_per_rad;
                ((c.bump, c.rebound), (0.0, 1.0), None)
            }
        };
        let piston = unit_line.or(damper_line);
        StationConstants {
            ahead_m: s.pivot_ahead_of_cg_m(hull),
            lateral_m: s.lateral_offset_m,
            below_m: s.pivot_below_cg_m,
            mass_kg: s.unsprung_mass_kg,
            pad_n_per_m: s.pad_stiffness_n_per_m,
            arm_m: s.arm_length_m,
            arm_cos_rho_m: s.arm_length_m * rho.cos(),
            rho,
            static_load_n: ss.wheel_load_n,
            static_net_load_n: ss.wheel_load_n - s.unsprung_mass_kg * g,
            piston,
            alpha: s.stops.rebound_angle_rad,
            bump: s.stops.bump_angle_rad,
            stop_n_m_per_rad: s.stops.stiffness_n_m_per_rad,
            gas,
            bar,
            damping,
            damper_arm,
            damper_on_piston_line: damper_line.is_some() && damper_line == piston,
        }
    }
}

/// The station constants as one array per quantity (padded to `MAX_LANES`).
#[derive(Clone, Debug)]
pub(super) struct StationTable {
    pub rho: [f64; MAX_LANES],
    pub arm_m: [f64; MAX_LANES],
    /// m L², kg m².
    pub mass_arm2: [f64; MAX_LANES],
    pub ahead_m: [f64; MAX_LANES],
    pub lateral_m: [f64; MAX_LANES],
    pub below_m: [f64; MAX_LANES],
    pub mass_kg: [f64; MAX_LANES],
    pub pad_n_per_m: [f64; MAX_LANES],
    pub arm_cos_rho_m: [f64; MAX_LANES],
    pub static_load_n: [f64; MAX_LANES],
    pub static_net_load_n: [f64; MAX_LANES],
    /// L0 for lever kinematics (stroke L0 (cos α - cos γ)), else 0.
    pub lever_cos_m: [f64; MAX_LANES],
    /// L0 for constant-arm kinematics (stroke L0 (γ - α)), else 0.
    pub lever_lin_m: [f64; MAX_LANES],
    pub cos_alpha: [f64; MAX_LANES],
    pub alpha: [f64; MAX_LANES],
    pub bump: [f64; MAX_LANES],
    pub area_m2: [f64; MAX_LANES],
    pub gas_volume_m3: [f64; MAX_LANES],
    pub stop_n_m_per_rad: [f64; MAX_LANES],
    pub p_atm_pa: [f64; MAX_LANES],
    pub n_ride: [f64; MAX_LANES],
    /// Static gas state p_st, V_st about which the ride law is polytropic.
    pub gas_pressure_pa: [f64; MAX_LANES],
    pub gas_static_volume_m3: [f64; MAX_LANES],
    /// k_tb, N m/rad, and γ_free, rad (0 where the unit is not a torsion bar).
    pub bar_rate: [f64; MAX_LANES],
    pub bar_free: [f64; MAX_LANES],
    /// The damper's coefficient, bump and rebound (0: no damper).
    pub damping_bump: [f64; MAX_LANES],
    pub damping_rebound: [f64; MAX_LANES],
    /// The damper's moment arm, L0 sin γ + arm.
    pub damper_lever_cos_m: [f64; MAX_LANES],
    pub damper_lever_lin_m: [f64; MAX_LANES],
}

impl StationTable {
    pub(super) fn new(st: &[StationConstants]) -> StationTable {
        let f = |g: &dyn Fn(&StationConstants) -> f64| -> [f64; MAX_LANES] {
            std::array::from_fn(|k| g(&st[k.min(st.len() - 1)]))
        };
        let lever = |c: &StationConstants, kin: Kinematics| match c.piston {
            Some(p) if p.kinematics == kin => p.lever_arm_m,
            _ => 0.0,
        };
        // a station without gas: no area, unit volumes and zero pressures (ratio 1, p = 0)
        let gas = |c: &StationConstants| {
            c.gas.unwrap_or(GasConstants {
                area_m2: 0.0,
                volume_m3: 1.0,
                p_atm_pa: 0.0,
                n_ride: 1.0,
                pressure_pa: 0.0,
                static_volume_m3: 1.0,
            })
        };
        StationTable {
            rho: f(&|c| c.rho),
            arm_m: f(&|c| c.arm_m),
            mass_arm2: f(&|c| c.mass_kg * c.arm_m * c.arm_m),
            ahead_m: f(&|c| c.ahead_m),
            lateral_m: f(&|c| c.lateral_m),
            below_m: f(&|c| c.below_m),
            mass_kg: f(&|c| c.mass_kg),
            pad_n_per_m: f(&|c| c.pad_n_per_m),
            arm_cos_rho_m: f(&|c| c.arm_cos_rho_m),
            static_load_n: f(&|c| c.static_load_n),
            static_net_load_n: f(&|c| c.static_net_load_n),
            lever_cos_m: f(&|c| lever(c, Kinematics::Lever)),
            lever_lin_m: f(&|c| lever(c, Kinematics::ConstantArm)),
            cos_alpha: f(&|c| c.alpha.cos()),
            alpha: f(&|c| c.alpha),
            bump: f(&|c| c.bump),
            area_m2: f(&|c| gas(c).area_m2),
            gas_volume_m3: f(&|c| gas(c).volume_m3),
            stop_n_m_per_rad: f(&|c| c.stop_n_m_per_rad),
            p_atm_pa: f(&|c| gas(c).p_atm_pa),
            n_ride: f(&|c| gas(c).n_ride),
            gas_pressure_pa: f(&|c| gas(c).pressure_pa),
            gas_static_volume_m3: f(&|c| gas(c).static_volume_m3),
            bar_rate: f(&|c| c.bar.map_or(0.0, |b| b.0)),
            bar_free: f(&|c| c.bar.map_or(0.0, |b| b.1)),
            damping_bump: f(&|c| c.damping.0),
            damping_rebound: f(&|c| c.damping.1),
            damper_lever_cos_m: f(&|c| c.damper_arm.0),
            damper_lever_lin_m: f(&|c| c.damper_arm.1),
        }
    }

    /// The piston line and hydro-gas unit of lane `k` at arm angle γ (MODEL.md §3): moment
    /// arm r, volume ratio V_st / V, and whether the gas volume is exhausted (V ≤ 0). One of
    /// the two kinematic terms is zero (both without a piston line).
    #[inline(always)]
    pub(super) fn gas_unit(
        &self,
        k: usize,
        gamma: f64,
        sin_g: f64,
        cos_g: f64,
    ) -> (f64, f64, bool) {
        let stroke = self.lever_lin_m[k].mul_add(
            gamma - self.alpha[k],
            self.lever_cos_m[k] * (self.cos_alpha[k] - cos_g),
        );
        let arm_r = self.lever_cos_m[k].mul_add(sin_g, self.lever_lin_m[k]);
        let volume = (-self.area_m2[k]).mul_add(stroke.max(0.0), self.gas_volume_m3[k]);
        let ratio = self.gas_static_volume_m3[k] / volume;
        (arm_r, ratio, volume <= 0.0)
    }
}
