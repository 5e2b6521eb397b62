//! Equations of motion of the 3 + 2n DOF model (MODEL.md §2-4, §9, §11; paper eqs. 1-17),
//! written about the static equilibrium. `A(q) q̈ = f(t, q, q̇)` has an arrow structure (dense
//! hull rows and columns, diagonal arm block): the arm block is eliminated and a 3×3 Schur
//! complement is solved, O(n) per evaluation with no allocation.
//!
//! Generalised coordinates q = [X, θ, ϕ, ψ_1..ψ_2n] (left 1..n, right 1..n): bounce up (m),
//! pitch nose-down (rad), roll left-up (rad), arm rotations bump-positive (rad).
//!
//! This is the fast evaluation: the force laws of `suspension` held as per-station coefficient
//! tables (a hydro-gas unit, a torsion bar, a piston or rotary damper: the terms of the other
//! kinds are zero), evaluated in short vectorised passes over the stations. `naive` evaluates
//! the same equations through the law objects themselves; the tests hold the two together.

mod fast_math;
#[doc(hidden)]
pub mod naive;
pub(crate) mod sizes;

use std::mem::MaybeUninit;

use crate::statics::StaticSolution;
use crate::suspension::{Damper, Kinematics, Piston, RideSpring, Spring, SpringLaw, Stops};
use crate::vehicle::{Layout, Vehicle};
use sizes::{MAX_LANES, for_station_count};

/// What drives the model at one instant besides its state.
#[derive(Clone, Copy, Debug)]
pub struct Excitation<'a> {
    /// Terrain height under each wheel, m, relative to the start level (MODEL.md §6).
    pub road_m: &'a [f64],
    /// a_x: the vehicle's forward acceleration, m/s² (MODEL.md §11; 0 at constant speed).
    pub longitudinal_acc_m_s2: f64,
}

impl<'a> Excitation<'a> {
    /// At constant speed over `road_m`.
    pub fn road(road_m: &'a [f64]) -> Self {
        Excitation {
            road_m,
            longitudinal_acc_m_s2: 0.0,
        }
    }
}

/// Station constants precomputed from the vehicle and its static solution.
#[derive(Clone, Debug)]
struct StationConstants {
    /// l_i - l_CG, m.
    ahead_m: f64,
    /// b_k, m.
    lateral_m: f64,
    /// d_i, m.
    below_m: f64,
    mass_kg: f64,
    pad_n_per_m: f64,
    arm_m: f64,
    /// L cos ρ, m.
    arm_cos_rho_m: f64,
    /// ρ, rad.
    rho: f64,
    /// N_k, static contact force, N.
    static_load_n: f64,
    /// (N_k - m g), N: the static moment is T_st(γ) = (N - m g) L sin γ (MODEL.md §3).
    static_net_load_n: f64,
    /// The piston line (of the hydro-gas unit or the piston damper), if the station has one.
    piston: Option<Piston>,
    alpha: f64,
    bump: f64,
    stop_n_m_per_rad: f64,
    /// Hydro-gas unit: A, V_c, P_atm, n_ride and the static gas state p_st, V_st.
    gas: Option<GasConstants>,
    /// Torsion bar: k_tb and γ_free.
    bar: Option<(f64, f64)>,
    /// Piston damper: c along the piston, bump and rebound, N s/m.
    piston_damping: (f64, f64),
    /// Rotary damper: c_rot, bump and rebound, N m s/rad.
    rotary_damping: (f64, f64),
}

/// A station's force laws as objects (the generic evaluation, `naive`).
#[derive(Clone, Debug)]
struct StationLaws {
    spring: RideSpring,
    damper: Damper,
    stops: Stops,
}

#[derive(Clone, Copy, Debug)]
struct GasConstants {
    area_m2: f64,
    volume_m3: f64,
    p_atm_pa: f64,
    n_ride: f64,
    pressure_pa: f64,
    static_volume_m3: f64,
}

/// The results of one pass over `L` lanes, `N` arrays (one per quantity) filled lane by
/// lane: nothing is zero-filled first (that memset would cost a tenth of an evaluation).
struct LaneArrays<const N: usize, const L: usize>(MaybeUninit<[[f64; L]; N]>);

impl<const N: usize, const L: usize> LaneArrays<N, L> {
    #[inline(always)]
    fn new() -> Self {
        LaneArrays(MaybeUninit::uninit())
    }

    /// Writes lane `k` of every array.
    #[inline(always)]
    fn set(&mut self, k: usize, values: [f64; N]) {
        let arrays = self.0.as_mut_ptr();
        for (i, v) in values.into_iter().enumerate() {
            // SAFETY: `arrays` points to our own storage; the indexing is bounds-checked and
            // assigning an f64 neither reads nor drops the old (uninitialised) value.
            unsafe { (*arrays)[i][k] = v };
        }
    }

    /// # Safety
    /// `set` was called for every lane.
    #[inline(always)]
    unsafe fn finish(self) -> [[f64; L]; N] {
        // SAFETY: the caller's contract; an f64 has no invalid values.
        unsafe { self.0.assume_init() }
    }
}

/// `per_lane!(L, |k| body)`: evaluates `body`, an array of `N` numbers, for every lane
/// `k < L` and returns the `N` arrays of its results. A pass of the evaluation: the loop
/// vectorises, and the body is inlined (a closure would not always be).
macro_rules! per_lane {
    ($lanes:expr, |$k:ident| $body:expr) => {{
        let mut arrays = LaneArrays::<_, { $lanes }>::new();
        for $k in 0..$lanes {
            arrays.set($k, $body);
        }
        // SAFETY: every lane was set just above.
        unsafe { arrays.finish() }
    }};
}

/// The station constants as one array per quantity (padded to `MAX_LANES` with copies of the
/// last station), with the products the loop needs precomputed (MODEL.md §2-3, §9), so the
/// per-evaluation loop reads them in order. Each station's unit and damper appear as
/// coefficients: those of the kinds it does not have are zero (a torsion bar's gas has no
/// area; a hydro-gas unit's bar has no rate), so every lane runs the same arithmetic.
#[derive(Clone, Debug)]
struct StationTable {
    rho: [f64; MAX_LANES],
    arm_m: [f64; MAX_LANES],
    /// m L², kg m².
    mass_arm2: [f64; MAX_LANES],
    ahead_m: [f64; MAX_LANES],
    lateral_m: [f64; MAX_LANES],
    below_m: [f64; MAX_LANES],
    mass_kg: [f64; MAX_LANES],
    pad_n_per_m: [f64; MAX_LANES],
    arm_cos_rho_m: [f64; MAX_LANES],
    static_load_n: [f64; MAX_LANES],
    static_net_load_n: [f64; MAX_LANES],
    /// L0 for lever kinematics (stroke L0 (cos α - cos γ)), else 0.
    lever_cos_m: [f64; MAX_LANES],
    /// L0 for constant-arm kinematics (stroke L0 (γ - α)), else 0.
    lever_lin_m: [f64; MAX_LANES],
    cos_alpha: [f64; MAX_LANES],
    alpha: [f64; MAX_LANES],
    bump: [f64; MAX_LANES],
    area_m2: [f64; MAX_LANES],
    gas_volume_m3: [f64; MAX_LANES],
    stop_n_m_per_rad: [f64; MAX_LANES],
    p_atm_pa: [f64; MAX_LANES],
    n_ride: [f64; MAX_LANES],
    /// Static gas state p_st, V_st about which the ride law is polytropic.
    gas_pressure_pa: [f64; MAX_LANES],
    gas_static_volume_m3: [f64; MAX_LANES],
    /// k_tb, N m/rad, and γ_free, rad (0 where the unit is not a torsion bar).
    bar_rate: [f64; MAX_LANES],
    bar_free: [f64; MAX_LANES],
    /// Piston damper c, N s/m, bump and rebound (0 where there is none).
    piston_bump: [f64; MAX_LANES],
    piston_rebound: [f64; MAX_LANES],
    /// Rotary damper c_rot, N m s/rad, bump and rebound (0 where there is none).
    rotary_bump: [f64; MAX_LANES],
    rotary_rebound: [f64; MAX_LANES],
}

impl StationTable {
    fn new(st: &[StationConstants]) -> StationTable {
        let f = |g: &dyn Fn(&StationConstants) -> f64| -> [f64; MAX_LANES] {
            std::array::from_fn(|k| g(&st[k.min(st.len() - 1)]))
        };
        let lever = |c: &StationConstants, kin: Kinematics| match c.piston {
            Some(p) if p.kinematics == kin => p.lever_arm_m,
            _ => 0.0,
        };
        // a station without gas: no area, unit volumes and pressures (ratio 1, p = p_atm)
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
            piston_bump: f(&|c| c.piston_damping.0),
            piston_rebound: f(&|c| c.piston_damping.1),
            rotary_bump: f(&|c| c.rotary_damping.0),
            rotary_rebound: f(&|c| c.rotary_damping.1),
        }
    }
}

/// What one evaluation found at a station (for outputs and contact statistics).
///
/// `repr(C)` (48 bytes: five f64, then the three bools and padding) so that the evaluation
/// writes each record as six 64-bit words.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct StationState {
    /// γ = ρ + ψ, rad.
    pub arm_angle_rad: f64,
    /// Ground contact force N - F, N (≥ 0 with lift-off).
    pub contact_force_n: f64,
    /// Gas pressure above atmospheric, Pa (0 for a unit without gas).
    pub gas_gauge_pressure_pa: f64,
    /// The spring unit's torque about the pivot, resisting bump, N m (gas or bar).
    pub spring_torque_n_m: f64,
    /// Power the damper dissipates, W (≥ 0).
    pub damper_power_w: f64,
    pub on_rebound_stop: bool,
    pub on_bump_stop: bool,
    pub lifted_off: bool,
}

const _: () = {
    use std::mem::{offset_of, size_of};
    assert!(size_of::<StationState>() == 48);
    assert!(offset_of!(StationState, contact_force_n) == 8);
    assert!(offset_of!(StationState, gas_gauge_pressure_pa) == 16);
    assert!(offset_of!(StationState, spring_torque_n_m) == 24);
    assert!(offset_of!(StationState, damper_power_w) == 32);
    assert!(offset_of!(StationState, on_rebound_stop) == 40);
    assert!(offset_of!(StationState, on_bump_stop) == 41);
    assert!(offset_of!(StationState, lifted_off) == 42);
};

impl StationState {
    /// The last 64-bit word of a record: the three bools as its first bytes, zero padding.
    #[inline(always)]
    fn flags_word(on_rebound_stop: bool, on_bump_stop: bool, lifted_off: bool) -> u64 {
        u64::from_ne_bytes([
            on_rebound_stop as u8,
            on_bump_stop as u8,
            lifted_off as u8,
            0,
            0,
            0,
            0,
            0,
        ])
    }
}

/// An evaluation that cannot proceed: the gas volume of a station is exhausted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasExhausted {
    pub station: usize,
    pub arm_angle_rad: f64,
}

/// The paper's model of one vehicle about its static equilibrium.
#[derive(Clone, Debug)]
pub struct Model {
    layout: Layout,
    stations: Vec<StationConstants>,
    laws: Vec<StationLaws>,
    table: StationTable,
    /// The build of the evaluation this CPU runs (all give the same bits).
    simd: Simd,
    /// Whether any station has a hydro-gas unit (else the gas passes are skipped).
    any_gas: bool,
    hull_mass_kg: f64,
    pitch_inertia: f64,
    roll_inertia: f64,
    /// M_tot h_cg, kg m: the pitch moment per unit forward acceleration (MODEL.md §11).
    pitch_load_kg_m: f64,
    lift_off: bool,
    driver_x_m: f64,
    driver_y_m: f64,
}

impl Model {
    pub fn new(v: &Vehicle, st: &StaticSolution) -> Model {
        let g = v.gravity_m_s2;
        let stations: Vec<StationConstants> = v
            .stations
            .iter()
            .zip(st.stations.iter())
            .map(|(s, ss)| {
                let rho = ss.arm_angle_rad;
                let gas = match &s.spring {
                    Spring::HydroGas(u) => {
                        let state = u.static_state(rho);
                        Some(GasConstants {
                            area_m2: u.piston_area_m2,
                            volume_m3: u.gas_volume_m3,
                            p_atm_pa: u.atmospheric_pressure_pa,
                            n_ride: u.n_ride,
                            pressure_pa: state.pressure_pa,
                            static_volume_m3: state.volume_m3,
                        })
                    }
                    Spring::TorsionBar(_) => None,
                };
                let bar = match &s.spring {
                    Spring::TorsionBar(b) => Some((b.rate_n_m_per_rad, b.free_angle_rad)),
                    Spring::HydroGas(_) => None,
                };
                let (piston_damping, rotary_damping, damper_piston) = match &s.damper {
                    Damper::Piston(d) => {
                        let c = d.coefficient_n_s_per_m;
                        ((c.bump, c.rebound), (0.0, 0.0), Some(d.piston))
                    }
                    Damper::Rotary(d) => {
                        let c = d.coefficient_n_m_s_per_rad;
                        ((0.0, 0.0), (c.bump, c.rebound), None)
                    }
                };
                let piston = s.spring.as_hydro_gas().map(|u| u.piston).or(damper_piston);
                StationConstants {
                    ahead_m: s.pivot_ahead_of_cg_m(&v.hull),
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
                    piston_damping,
                    rotary_damping,
                }
            })
            .collect();
        let laws = v
            .stations
            .iter()
            .zip(st.stations.iter())
            .map(|(s, ss)| StationLaws {
                spring: s.spring.ride(ss.arm_angle_rad),
                damper: s.damper,
                stops: s.stops,
            })
            .collect();
        Model {
            layout: v.layout,
            laws,
            table: StationTable::new(&stations),
            simd: Simd::detect(),
            any_gas: stations.iter().any(|c| c.gas.is_some()),
            stations,
            hull_mass_kg: v.hull.mass_kg,
            pitch_inertia: v.hull.pitch_inertia_kg_m2,
            roll_inertia: v.hull.roll_inertia_kg_m2,
            pitch_load_kg_m: v.total_mass_kg() * v.hull.h_cg_m,
            lift_off: v.lift_off,
            driver_x_m: v.driver_x_m,
            driver_y_m: v.driver_y_m,
        }
    }

    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Static arm angles ρ_k, rad.
    pub fn static_arm_angles(&self) -> Vec<f64> {
        self.stations.iter().map(|c| c.rho).collect()
    }

    /// Driver's vertical acceleration a_d = Ẍ - x_d θ̈ + y_d ϕ̈ (MODEL.md §7), m/s².
    pub fn driver_acceleration(&self, qdd: &[f64]) -> f64 {
        qdd[0] - self.driver_x_m * qdd[1] + self.driver_y_m * qdd[2]
    }

    /// Driver's vertical displacement from static, m.
    pub fn driver_displacement(&self, q: &[f64]) -> f64 {
        q[0] - self.driver_x_m * q[1] + self.driver_y_m * q[2]
    }

    /// Generalised accelerations q̈ (3 + 2n) for state y = [q, q̇] (2 (3 + 2n)) and the
    /// excitation (the terrain under each of the 2n wheels). Writes each station's state into
    /// `out`; on error `qdd` and `out` are left as they were.
    pub fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut [StationState],
    ) -> Result<(), GasExhausted> {
        let a_x = input.longitudinal_acc_m_s2;
        for_station_count!(self.stations.len(), |N, L, D, S| {
            let y: &[f64; S] = y.try_into().expect("the state holds 2 (3 + 2n) values");
            let road: &[f64; N] = input.road_m.try_into().expect("one road height a wheel");
            let qdd: &mut [f64; D] = qdd.try_into().expect("q̈ holds 3 + 2n values");
            let out: &mut [StationState; N] = out.try_into().expect("one record a station");
            #[cfg(target_arch = "x86_64")]
            match self.simd {
                // SAFETY: `simd` names a build only when the CPU reports its features
                // (`Simd::detect`).
                Simd::Avx512 => {
                    return unsafe {
                        self.accelerations_avx512::<L, N, D, S>(y, road, a_x, qdd, out)
                    };
                }
                Simd::Avx2 => {
                    return unsafe {
                        self.accelerations_avx2::<L, N, D, S>(y, road, a_x, qdd, out)
                    };
                }
                Simd::Portable => {}
            }
            self.accelerations_portable::<N, D, S>(y, road, a_x, qdd, out)
        })
    }

    /// The same code compiled for 4-wide vectors with the FMA instructions. The results are
    /// bit-identical to the portable build's: the same IEEE operations in the same order, and
    /// a fused multiply-add (`f64::mul_add`, one rounding) is exactly specified, so runs do not
    /// depend on the CPU.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn accelerations_avx2<const L: usize, const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<L, N, D, S>(y, road_m, a_x, qdd, out)
    }

    /// The same code compiled for 8-wide vectors; bit-identical to the other builds (the
    /// compiler fuses only the multiply-adds written as `mul_add`, never on its own).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
    unsafe fn accelerations_avx512<
        const L: usize,
        const N: usize,
        const D: usize,
        const S: usize,
    >(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<L, N, D, S>(y, road_m, a_x, qdd, out)
    }

    /// The build without vector extensions beyond the baseline (SSE2 on x86-64, NEON on
    /// AArch64): the stations only, since without masked loads the dummy lanes would
    /// make the first pass scalar. Its `mul_add`s are AArch64's fused instruction, or on
    /// x86-64 libm's correctly rounded `fma` (hardware where the CPU has it, slow software on
    /// the rare CPUs without FMA, which also lack AVX2): the same bits either way.
    fn accelerations_portable<const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<N, N, D, S>(y, road_m, a_x, qdd, out)
    }

    /// The evaluation over `L` lanes (N stations and L - N dummies) as a sequence of short
    /// passes, each a loop that the compiler turns into straight-line vector code with the
    /// lanes' vectors interleaved (in one long fused loop the two or four vectors of lanes run
    /// one after the other: measured 1.3× slower), then the sums and the 3×3 solve. Whenever
    /// an argument is outside a kernel's range or a gas volume is exhausted (one test for all
    /// three), the evaluation is redone by `accelerations_exact_fallbacks`.
    #[inline(always)]
    fn evaluate<const L: usize, const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) -> Result<(), GasExhausted> {
        let c = &self.table;
        let mut unusual = false;
        // [γ, reduced angle, quadrant (bits), ψ̇, road]
        let angles = per_lane!(L, |k| {
            let (psi, psid, road) = lane_inputs::<N, D, S>(y, road_m, k);
            let gamma = c.rho[k] + psi;
            unusual |= !fast_math::sin_cos_in_range(gamma);
            let (r, quadrant) = fast_math::sin_cos_reduce(gamma);
            [gamma, r, f64::from_bits(quadrant), psid, road]
        });
        let [sin_g, cos_g] = per_lane!(L, |k| {
            let (s, co) = fast_math::sin_cos_reduced(angles[1][k], angles[2][k].to_bits());
            [s, co]
        });
        let p = if self.any_gas {
            let [arm_r, ratio] = per_lane!(L, |k| {
                let (arm_r, ratio, exhausted) = c.gas_unit(k, angles[0][k], sin_g[k], cos_g[k]);
                unusual |= exhausted | !fast_math::powf_in_range(ratio, c.n_ride[k]);
                [arm_r, ratio]
            });
            // p = p_st powf_kernel(ratio, n), in two passes
            let [exponent] = per_lane!(L, |k| [c.n_ride[k] * fast_math::ln_normal(ratio[k])]);
            let [p] = per_lane!(L, |k| [
                c.gas_pressure_pa[k] * fast_math::exp_moderate(exponent[k])
            ]);
            (arm_r, p)
        } else {
            // no gas anywhere: only a piston damper's moment arm
            let [arm_r] = per_lane!(L, |k| [c.gas_unit(k, angles[0][k], sin_g[k], cos_g[k]).0]);
            (arm_r, [0.0; L])
        };
        let lanes = Lanes {
            gamma: &angles[0],
            sin_g: &sin_g,
            cos_g: &cos_g,
            arm_r: &p.0,
            p: &p.1,
            psid: &angles[3],
            road: &angles[4],
        };
        let hull = HullState::new::<D, S>(y);
        let rows = per_lane!(L, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(L, |k| self.schur_terms(&rows, k));
        // (the test comes after the station passes: earlier, it keeps them from overlapping
        // the elementary functions' long latencies)
        if unusual {
            return self.accelerations_exact_fallbacks::<N, D, S>(y, road_m, a_x, qdd, out);
        }
        self.finish::<L, N, D>(&lanes, &rows, &schur, a_x, qdd, out);
        Ok(())
    }

    /// The evaluation with the standard library where a kernel is out of range, and the
    /// exhausted-gas check, in the order of the definition: `sin_cos` for all stations if any
    /// angle is out of range, `powf` per station. Rare (non-finite or absurd states).
    #[cold]
    #[inline(never)]
    fn accelerations_exact_fallbacks<const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) -> Result<(), GasExhausted> {
        let c = &self.table;
        let [gamma, psid, road] = per_lane!(N, |k| {
            let (psi, psid, road) = lane_inputs::<N, D, S>(y, road_m, k);
            [c.rho[k] + psi, psid, road]
        });
        let kernel = gamma.iter().all(|&g| fast_math::sin_cos_in_range(g));
        let [sin_g, cos_g] = per_lane!(N, |k| {
            let (s, co) = if kernel {
                fast_math::sin_cos_kernel(gamma[k])
            } else {
                gamma[k].sin_cos()
            };
            [s, co]
        });
        let [arm_r, ratio, exhausted] = per_lane!(N, |k| {
            let (arm_r, ratio, exhausted) = c.gas_unit(k, gamma[k], sin_g[k], cos_g[k]);
            [arm_r, ratio, f64::from(u8::from(exhausted))]
        });
        if let Some(k) = exhausted.iter().position(|&e| e != 0.0) {
            return Err(GasExhausted {
                station: k,
                arm_angle_rad: gamma[k],
            });
        }
        let [p] = per_lane!(N, |k| {
            let (ratio, n) = (ratio[k], c.n_ride[k]);
            if !self.any_gas {
                [0.0]
            } else if fast_math::powf_in_range(ratio, n) {
                [c.gas_pressure_pa[k] * fast_math::powf_kernel(ratio, n)]
            } else {
                [c.gas_pressure_pa[k] * ratio.powf(n)]
            }
        });
        let lanes = Lanes {
            gamma: &gamma,
            sin_g: &sin_g,
            cos_g: &cos_g,
            arm_r: &arm_r,
            p: &p,
            psid: &psid,
            road: &road,
        };
        let hull = HullState::new::<D, S>(y);
        let rows = per_lane!(N, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(N, |k| self.schur_terms(&rows, k));
        self.finish::<N, N, D>(&lanes, &rows, &schur, a_x, qdd, out);
        Ok(())
    }

    /// Lane `k`'s arm row and hull-row coefficients and contact results, indexed by `row::*`.
    #[inline(always)]
    fn station_rows<const L: usize>(
        &self,
        l: &Lanes<L>,
        hull: HullState,
        k: usize,
    ) -> [f64; row::LEN] {
        let c = &self.table;
        let HullState { x, th, ph, thd } = hull;
        let (gamma, arm_r, p, psid) = (l.gamma[k], l.arm_r[k], l.p[k], l.psid[k]);
        let s = c.arm_m[k] * l.sin_g[k]; // S_k
        let cc = c.arm_m[k] * l.cos_g[k]; // C_k
        let d = c.ahead_m[k] - s; // D_k, paper eq. 3
        let b = c.lateral_m[k];
        let m = c.mass_kg[k];
        // MODEL.md §2
        let x_w = b.mul_add(ph, (-d).mul_add(th, x));
        let x_psi = c.arm_cos_rho_m[k] - cc;
        let l_psi = cc + c.below_m[k];
        let psid2 = psid * psid;
        let g_k = (2.0 * cc * psid).mul_add(thd, -(s * psid2) * th);
        let h_k = cc.mul_add(psid2, g_k);
        let e_k = cc.mul_add(th, s);
        // pad force deviation, paper eqs. 8-9, with lift-off (MODEL.md §3)
        let f_raw = c.pad_n_per_m[k] * (x_w + x_psi - l.road[k]);
        let lifted = self.lift_off & (f_raw > c.static_load_n[k]);
        let f = if lifted { c.static_load_n[k] } else { f_raw };
        // the spring unit: gas (MODEL.md §3) and bar (§9) terms, one of them zero
        let torque_gas = (p - c.p_atm_pa[k]) * c.area_m2[k] * arm_r;
        let torque_spring = c.bar_rate[k].mul_add(gamma - c.bar_free[k], torque_gas);
        // the damper: piston (c r² ψ̇) and rotary (c_rot ψ̇) terms, bump or rebound coefficient
        let bump = psid > 0.0;
        let c_piston = if bump {
            c.piston_bump[k]
        } else {
            c.piston_rebound[k]
        };
        let c_rotary = if bump {
            c.rotary_bump[k]
        } else {
            c.rotary_rebound[k]
        };
        let torque_damper = c_rotary.mul_add(psid, c_piston * arm_r * arm_r * psid);
        let torque_stop =
            c.stop_n_m_per_rad[k] * ((c.alpha[k] - gamma).max(0.0) - (gamma - c.bump[k]).max(0.0));
        // (the static moment T_st = (N - m g) S, MODEL.md §3, fused into the sum)
        let q_k = f.mul_add(
            s,
            ((-c.static_net_load_n[k]).mul_add(s, torque_spring) + torque_damper) - torque_stop,
        );
        // arm row (paper eqs. 16-17): m S [1,-D,b]·u + (m L² + m S C θ) ψ̈ = -m S g_k - Q_k
        let ms = m * s;
        let inv = 1.0 / (ms * cc).mul_add(th, c.mass_arm2[k]);
        let rhs = (-ms).mul_add(g_k, -q_k);
        // hull rows: coefficient of ψ̈_k is B_k = m e [1,-D,b] + [0, m L_ψ C, 0], and the
        // right-hand side R_k
        let bk = [m * e_k, (-m * d).mul_add(e_k, m * l_psi * cc), m * b * e_k];
        let rk = [
            (-m).mul_add(h_k, -f),
            (m * d).mul_add(h_k, (m * l_psi * s).mul_add(psid2, f * d)),
            (-m * b).mul_add(h_k, -(f * b)),
        ];
        let flags = StationState::flags_word(gamma < c.alpha[k], gamma > c.bump[k], lifted);
        let mut v = [0.0; row::LEN];
        v[row::B..row::B + 3].copy_from_slice(&bk);
        v[row::R..row::R + 3].copy_from_slice(&rk);
        v[row::RHS] = rhs;
        v[row::INV] = inv;
        v[row::MS] = ms;
        v[row::D] = d;
        v[row::CONTACT] = c.static_load_n[k] - f;
        v[row::GAUGE] = p - c.p_atm_pa[k];
        v[row::SPRING] = torque_spring;
        v[row::DAMPER_POWER] = torque_damper * psid;
        v[row::FLAGS] = f64::from_bits(flags);
        v
    }

    /// Lane `k`'s terms of the Schur complement, [4 i + j] for a_ij and [4 i + 3] for r_i:
    /// eliminating ψ̈_k adds (m w_i - B_i m S / diag) w_j and R_i - B_i rhs / diag, with
    /// w = [1, -D, b].
    #[inline(always)]
    fn schur_terms<const L: usize>(&self, rows: &[[f64; L]; row::LEN], k: usize) -> [f64; 12] {
        let m = self.table.mass_kg[k];
        let (inv, ms, rhs) = (rows[row::INV][k], rows[row::MS][k], rows[row::RHS][k]);
        let w = [1.0, -rows[row::D][k], self.table.lateral_m[k]];
        let mut terms = [0.0; 12];
        for i in 0..3 {
            let bi = rows[row::B + i][k] * inv;
            let wi = (-bi).mul_add(ms, m * w[i]);
            for j in 0..3 {
                terms[4 * i + j] = wi * w[j];
            }
            terms[4 * i + 3] = (-bi).mul_add(rhs, rows[row::R + i][k]);
        }
        terms
    }

    /// The station outputs, the sums over stations (in station order), the 3×3 solve with
    /// the pitch load of a forward acceleration (MODEL.md §11), and the arm accelerations.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // index loops over several arrays, in a set order
    fn finish<const L: usize, const N: usize, const D: usize>(
        &self,
        l: &Lanes<L>,
        rows: &[[f64; L]; row::LEN],
        schur: &[[f64; L]; 12],
        a_x: f64,
        qdd: &mut [f64; D],
        out: &mut [StationState; N],
    ) {
        // Whole 48-byte records (five f64 and the flag word), which vectorise; the layout
        // is fixed by `repr(C)` and checked below `StationState`.
        let records: *mut [u64; 6] = out.as_mut_ptr().cast();
        for k in 0..N {
            let record = [
                l.gamma[k].to_bits(),
                rows[row::CONTACT][k].to_bits(),
                rows[row::GAUGE][k].to_bits(),
                rows[row::SPRING][k].to_bits(),
                rows[row::DAMPER_POWER][k].to_bits(),
                rows[row::FLAGS][k].to_bits(),
            ];
            // SAFETY: `out` holds N records of 48 bytes aligned to 8; the flag bytes are 0
            // or 1 (valid bools) and the rest of the word is padding.
            unsafe { records.add(k).write(record) };
        }
        // Schur complement of the arm block: a u = r, u = [Ẍ, θ̈, ϕ̈]. Twelve running sums
        // side by side: each is the station-order sum of `Iterator::sum` (whose -0.0 start
        // is the exact identity), but they pipeline.
        let mut sum: [f64; 12] = std::array::from_fn(|q| schur[q][0]);
        for k in 1..N {
            for q in 0..12 {
                sum[q] += schur[q][k];
            }
        }
        let mut a = [
            [self.hull_mass_kg, 0.0, 0.0],
            [0.0, self.pitch_inertia, 0.0],
            [0.0, 0.0, self.roll_inertia],
        ];
        let mut r = [0.0; 3];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += sum[4 * i + j];
            }
            r[i] = sum[4 * i + 3];
        }
        // pitch: + M_tot h_cg a_x on the left side (exactly r when a_x = 0)
        r[1] = (-self.pitch_load_kg_m).mul_add(a_x, r[1]);
        let u = solve3(&a, &r);
        qdd[..3].copy_from_slice(&u);
        let [arm] = per_lane!(L, |k| {
            let hull =
                self.table.lateral_m[k].mul_add(u[2], (-rows[row::D][k]).mul_add(u[1], u[0]));
            [(-rows[row::MS][k]).mul_add(hull, rows[row::RHS][k]) * rows[row::INV][k]]
        });
        qdd[3..].copy_from_slice(&arm[..N]);
    }
}

/// Indices of `Model::station_rows`' results.
mod row {
    /// B_k, 3 values.
    pub const B: usize = 0;
    /// R_k, 3 values.
    pub const R: usize = 3;
    /// The arm row's right-hand side, 1/diagonal, m S and D.
    pub const RHS: usize = 6;
    pub const INV: usize = 7;
    pub const MS: usize = 8;
    pub const D: usize = 9;
    /// The `StationState` outputs: contact force, gauge pressure, spring torque, damper
    /// power and the flag word (`StationState::flags_word`, as f64 bits).
    pub const CONTACT: usize = 10;
    pub const GAUGE: usize = 11;
    pub const SPRING: usize = 12;
    pub const DAMPER_POWER: usize = 13;
    pub const FLAGS: usize = 14;
    pub const LEN: usize = 15;
}

/// (ψ, ψ̇, road height) of lane `k`: the station's, or at rest for a dummy lane.
#[inline(always)]
fn lane_inputs<const N: usize, const D: usize, const S: usize>(
    y: &[f64; S],
    road_m: &[f64; N],
    k: usize,
) -> (f64, f64, f64) {
    if k < N {
        (y[3 + k], y[D + 3 + k], road_m[k])
    } else {
        (0.0, 0.0, 0.0)
    }
}

impl StationTable {
    /// The piston line and hydro-gas unit of lane `k` at arm angle γ (MODEL.md §3): moment
    /// arm r, volume ratio V_st / V, and whether the gas volume is exhausted (V ≤ 0). One of
    /// the two kinematic terms is zero (both without a piston line).
    #[inline(always)]
    fn gas_unit(&self, k: usize, gamma: f64, sin_g: f64, cos_g: f64) -> (f64, f64, bool) {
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

/// Hull coordinates the station terms need: bounce, pitch, roll and pitch rate.
#[derive(Clone, Copy)]
struct HullState {
    x: f64,
    th: f64,
    ph: f64,
    thd: f64,
}

impl HullState {
    #[inline(always)]
    fn new<const D: usize, const S: usize>(y: &[f64; S]) -> HullState {
        HullState {
            x: y[0],
            th: y[1],
            ph: y[2],
            thd: y[D + 1],
        }
    }
}

/// Per-lane inputs of the station rows, one array per quantity.
struct Lanes<'a, const L: usize> {
    gamma: &'a [f64; L],
    sin_g: &'a [f64; L],
    cos_g: &'a [f64; L],
    /// Moment arm r of the piston line, m.
    arm_r: &'a [f64; L],
    /// Absolute gas pressure, Pa.
    p: &'a [f64; L],
    psid: &'a [f64; L],
    road: &'a [f64; L],
}

/// Which build of the evaluation the CPU can run (the fastest it has).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Simd {
    Portable,
    #[cfg(target_arch = "x86_64")]
    Avx2,
    #[cfg(target_arch = "x86_64")]
    Avx512,
}

impl Simd {
    fn detect() -> Simd {
        #[cfg(target_arch = "x86_64")]
        {
            // AVX-512 only on Intel: on AMD Zen 4 an earlier AVX-512 build ran slower than AVX2
            // (docs/PERFORMANCE.md). The results are the same whichever build runs.
            if is_intel()
                && std::arch::is_x86_feature_detected!("avx512f")
                && std::arch::is_x86_feature_detected!("avx512dq")
                && std::arch::is_x86_feature_detected!("avx512vl")
            {
                return Simd::Avx512;
            }
            if std::arch::is_x86_feature_detected!("avx2")
                && std::arch::is_x86_feature_detected!("fma")
            {
                return Simd::Avx2;
            }
        }
        Simd::Portable
    }
}

#[cfg(target_arch = "x86_64")]
fn is_intel() -> bool {
    // CPUID leaf 0: the vendor string in EBX, EDX, ECX
    #[allow(unused_unsafe)]
    // SAFETY: CPUID exists on every x86_64 CPU.
    let r = unsafe { std::arch::x86_64::__cpuid(0) };
    (r.ebx, r.edx, r.ecx) == (0x756e_6547, 0x4965_6e69, 0x6c65_746e) // "GenuineIntel"
}

/// 3×3 solve by Cramer's rule (the Schur complement is well conditioned: it is the hull's
/// effective inertia). A singular matrix gives non-finite components.
pub(crate) fn solve3(a: &[[f64; 3]; 3], r: &[f64; 3]) -> [f64; 3] {
    let c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    let c01 = a[1][2] * a[2][0] - a[1][0] * a[2][2];
    let c02 = a[1][0] * a[2][1] - a[1][1] * a[2][0];
    let inv_det = 1.0 / (a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02);
    let c10 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    let c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    let c12 = a[0][1] * a[2][0] - a[0][0] * a[2][1];
    let c20 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    let c21 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    let c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    [
        (c00 * r[0] + c10 * r[1] + c20 * r[2]) * inv_det,
        (c01 * r[0] + c11 * r[1] + c21 * r[2]) * inv_det,
        (c02 * r[0] + c12 * r[1] + c22 * r[2]) * inv_det,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::statics;
    use crate::suspension::{DamperLaw, RideLaw};
    use crate::vehicle::VehicleSpec;

    /// The paper tank; the M113-class carrier (torsion bars, rotary dampers, staggered
    /// sides); the hypothetical 6-station vehicle (torsion bars, asymmetric piston dampers at
    /// some stations only); and a mixed vehicle (hydro-gas units at the end stations,
    /// torsion bars between, asymmetric dampers).
    pub(crate) fn vehicles() -> Vec<(&'static str, Vehicle)> {
        let file = |text: &str| -> Vehicle {
            toml::from_str::<VehicleSpec>(text)
                .unwrap()
                .validate()
                .unwrap()
        };
        let mut mixed = VehicleSpec::default();
        use crate::vehicle::{DamperKind, PerStation, SpringKind};
        let g = SpringKind::HydroGas;
        let t = SpringKind::TorsionBar;
        mixed.suspension.kind = PerStation::both_sides([g, t, t, t, t, t, g]);
        mixed.suspension.bar_rate_n_m_per_rad = Some(PerStation::uniform(3.0e5));
        mixed.suspension.bar_free_angle_deg = Some(PerStation::uniform(20.0));
        mixed.damper.kind = PerStation::Sides {
            left: vec![DamperKind::Piston; 7],
            right: vec![DamperKind::Rotary; 7],
        };
        mixed.damper.coefficient_n_s_per_m = None;
        mixed.damper.bump_coefficient_n_s_per_m = Some(PerStation::uniform(2.0e5));
        mixed.damper.rebound_coefficient_n_s_per_m = Some(PerStation::uniform(5.0e5));
        mixed.damper.coefficient_n_m_s_per_rad = Some(PerStation::uniform(2.5e4));
        vec![
            ("paper", VehicleSpec::default().validate().unwrap()),
            (
                "m113",
                file(include_str!("../../../examples/m113-vehicle.toml")),
            ),
            (
                "ifv",
                file(include_str!(
                    "../../../examples/hypothetical-ifv-vehicle.toml"
                )),
            ),
            ("mixed", mixed.validate().unwrap()),
        ]
    }

    fn model_of(v: &Vehicle) -> Model {
        let st = statics::solve(v).unwrap();
        Model::new(v, &st)
    }

    fn model() -> Model {
        model_of(&VehicleSpec::default().validate().unwrap())
    }

    /// An evaluation into fresh buffers.
    fn eval(m: &Model, y: &[f64], road: &[f64]) -> (Vec<f64>, Vec<StationState>) {
        let n = m.layout().count();
        let mut qdd = vec![0.0; 3 + n];
        let mut out = vec![StationState::default(); n];
        m.accelerations(y, &Excitation::road(road), &mut qdd, &mut out)
            .unwrap();
        (qdd, out)
    }

    fn state(m: &Model, f: impl Fn(usize) -> f64) -> Vec<f64> {
        (0..2 * m.layout().dof()).map(f).collect()
    }

    /// The paper's equations, term by term, for given accelerations (MODEL.md §4), with the
    /// forces from the law objects: the residuals are zero at the accelerations the arrow solve
    /// returns, for every vehicle and unit kind.
    #[test]
    fn arrow_solve_satisfies_the_full_equations() {
        for (name, v) in vehicles() {
            let m = model_of(&v);
            let y = state(&m, |i| 0.01 * ((i as f64) * 1.7).sin());
            let n = m.layout().count();
            let road: Vec<f64> = (0..n).map(|k| 0.02 * (k as f64).cos()).collect();
            let (qdd, _) = eval(&m, &y, &road);
            let res = residuals(&m, &y, &road, &qdd);
            for (i, r) in res.iter().enumerate() {
                assert!(r.abs() < 1e-6, "{name}: equation {i}: residual {r}");
            }
        }
    }

    fn residuals(m: &Model, y: &[f64], road: &[f64], qdd: &[f64]) -> Vec<f64> {
        let dof = m.layout().dof();
        let (x, th, ph) = (y[0], y[1], y[2]);
        let thd = y[dof + 1];
        let mut res = vec![0.0; dof];
        res[0] = m.hull_mass_kg * qdd[0];
        res[1] = m.pitch_inertia * qdd[1];
        res[2] = m.roll_inertia * qdd[2];
        for (k, (c, law)) in m.stations.iter().zip(&m.laws).enumerate() {
            let (psi, psid, psidd) = (y[3 + k], y[dof + 3 + k], qdd[3 + k]);
            let gamma = c.rho + psi;
            let (s, cc) = (c.arm_m * gamma.sin(), c.arm_m * gamma.cos());
            let d = c.ahead_m - s;
            let b = c.lateral_m;
            let xw_dd = qdd[0] - d * qdd[1] + b * qdd[2] + cc * th * psidd + 2.0 * cc * psid * thd
                - s * psid * psid * th;
            let xpsi_dd = s * psidd + cc * psid * psid;
            let ypsi_dd = cc * psidd - s * psid * psid;
            let a_k = xw_dd + xpsi_dd;
            let f = c.pad_n_per_m * (x - d * th + b * ph + c.arm_cos_rho_m - cc - road[k]);
            let f = if m.lift_off {
                f.min(c.static_load_n)
            } else {
                f
            };
            let t = law.spring.torque_n_m(gamma).unwrap();
            let t_st = c.static_net_load_n * s;
            res[0] += c.mass_kg * a_k + f;
            res[1] += -c.mass_kg * a_k * d + c.mass_kg * ypsi_dd * (cc + c.below_m) - f * d;
            res[2] += c.mass_kg * a_k * b + f * b;
            res[3 + k] = c.mass_kg * c.arm_m * c.arm_m * psidd
                + c.mass_kg * xw_dd * s
                + (t - t_st)
                + law.damper.torque_n_m(gamma, psid)
                + f * s
                - law.stops.torque_n_m(gamma);
        }
        res
    }

    /// The fast evaluation and the generic one (`naive`: the law objects, a dense LU and the
    /// standard library's functions) agree to 1e-12 of the largest acceleration, station
    /// records included, for every vehicle and unit kind.
    #[test]
    fn fast_and_generic_evaluations_agree() {
        for (name, v) in vehicles() {
            let m = model_of(&v);
            let n = m.layout().count();
            for case in 0..40 {
                let scale = [0.005, 0.02, 0.06, 0.15][case % 4];
                let y = state(&m, |i| {
                    let rate = if i >= m.layout().dof() { 10.0 } else { 1.0 };
                    rate * scale * ((i * 7 + case * 13) as f64 * 0.37).sin()
                });
                let road: Vec<f64> = (0..n)
                    .map(|k| 0.3 * scale * ((k + case) as f64 * 1.3).cos())
                    .collect();
                let (q1, o1) = eval(&m, &y, &road);
                let mut q2 = vec![0.0; 3 + n];
                let mut o2 = vec![StationState::default(); n];
                naive::accelerations(&m, &y, &Excitation::road(&road), &mut q2, &mut o2).unwrap();
                let big = q2.iter().fold(0.0f64, |s, v| s.max(v.abs()));
                for i in 0..q1.len() {
                    assert!(
                        (q1[i] - q2[i]).abs() <= 1e-12 * big,
                        "{name} case {case} q̈[{i}]: {} vs {}",
                        q1[i],
                        q2[i]
                    );
                }
                for (a, b) in o1.iter().zip(&o2) {
                    let close = |x: f64, y: f64, s: f64| (x - y).abs() <= 1e-12 * (s + y.abs());
                    assert_eq!(a.arm_angle_rad, b.arm_angle_rad);
                    // (the contact force is the small difference of the static load and the
                    // pad force: 1e-12 of the static load)
                    let load = 1e5;
                    assert!(
                        close(a.contact_force_n, b.contact_force_n, load),
                        "{a:?} {b:?}"
                    );
                    assert!(close(a.gas_gauge_pressure_pa, b.gas_gauge_pressure_pa, 1.0));
                    assert!(
                        close(a.spring_torque_n_m, b.spring_torque_n_m, 1.0),
                        "{a:?} {b:?}"
                    );
                    assert!(
                        close(a.damper_power_w, b.damper_power_w, 1e-9),
                        "{a:?} {b:?}"
                    );
                    assert_eq!(
                        (a.on_rebound_stop, a.on_bump_stop, a.lifted_off),
                        (b.on_rebound_stop, b.on_bump_stop, b.lifted_off)
                    );
                }
            }
        }
    }

    /// Everything an evaluation produces, as bits (NaN payloads included), with sentinel
    /// outputs so that "left untouched" is visible too.
    type Evaluation = (
        Result<(), GasExhausted>,
        Vec<u64>,
        Vec<([u64; 5], bool, bool, bool)>,
    );

    const SENTINEL: StationState = StationState {
        arm_angle_rad: 7.0,
        contact_force_n: -3.0,
        gas_gauge_pressure_pa: 11.0,
        spring_torque_n_m: 13.0,
        damper_power_w: -17.0,
        on_rebound_stop: true,
        on_bump_stop: false,
        lifted_off: true,
    };

    fn evaluation(
        m: &Model,
        f: impl FnOnce(&mut [f64], &mut [StationState]) -> Result<(), GasExhausted>,
    ) -> Evaluation {
        let n = m.layout().count();
        let (mut qdd, mut out) = (vec![-5.0; 3 + n], vec![SENTINEL; n]);
        let r = f(&mut qdd, &mut out);
        let station = |s: &StationState| {
            let v = [
                s.arm_angle_rad,
                s.contact_force_n,
                s.gas_gauge_pressure_pa,
                s.spring_torque_n_m,
                s.damper_power_w,
            ];
            (
                v.map(f64::to_bits),
                s.on_rebound_stop,
                s.on_bump_stop,
                s.lifted_off,
            )
        };
        (
            r,
            qdd.iter().map(|v| v.to_bits()).collect(),
            out.iter().map(station).collect(),
        )
    }

    /// States from small motions to absurd ones: suspension travel, lift-off, both stops,
    /// exhausted gas, angles beyond the sine kernel's range and non-finite values.
    fn varied_states(m: &Model) -> Vec<(Vec<f64>, Vec<f64>)> {
        let dof = m.layout().dof();
        let n = m.layout().count();
        let mut v = Vec::new();
        for case in 0..400 {
            let scale = [0.01, 0.08, 0.4, 1.2][case % 4];
            let mut y = state(m, |i| {
                let rate = if i >= dof { 10.0 } else { 1.0 };
                rate * scale * ((i * 7 + case * 13) as f64 * 0.37).sin()
            });
            let road: Vec<f64> = (0..n)
                .map(|k| 0.3 * scale * ((k + case) as f64 * 1.3).cos())
                .collect();
            if case % 40 == 39 {
                y[3 + case % n] = [2.0e5, -3.0e7, f64::NAN, f64::INFINITY, 1e300][case / 40 % 5];
            }
            v.push((y, road));
        }
        v
    }

    /// The builds this CPU can run.
    fn builds() -> Vec<Simd> {
        let all = [
            Simd::Portable,
            #[cfg(target_arch = "x86_64")]
            Simd::Avx2,
            #[cfg(target_arch = "x86_64")]
            Simd::Avx512,
        ];
        // detect() names the fastest build; the ones before it in `all` run too
        let best = all.iter().position(|&s| s == Simd::detect()).unwrap();
        all[..=best].to_vec()
    }

    fn with_build(m: &Model, simd: Simd) -> Model {
        Model { simd, ..m.clone() }
    }

    /// Every vector build the CPU has gives the portable build's bits (the same operations,
    /// fused multiply-adds included, in the same order; the portable build runs the stations
    /// only, the vector builds whole vectors of lanes), including through lift-off, the
    /// stops, exhausted gas and the standard-library fallbacks, for every vehicle.
    #[test]
    fn vector_and_portable_builds_agree_bit_for_bit() {
        for (name, v) in vehicles() {
            let m = model_of(&v);
            let (mut lifted, mut stops, mut errors, mut fallbacks) = (0, 0, 0, 0);
            let portable_model = with_build(&m, Simd::Portable);
            for (case, (y, road)) in varied_states(&m).iter().enumerate() {
                let excitation = Excitation::road(road);
                let portable = evaluation(&m, |q, o| {
                    portable_model.accelerations(y, &excitation, q, o)
                });
                match &portable {
                    (Err(_), ..) => errors += 1,
                    (Ok(()), _, out) => {
                        lifted += out.iter().filter(|s| s.3).count();
                        stops += out.iter().filter(|s| s.1 || s.2).count();
                    }
                }
                let n = m.layout().count();
                let in_range = (0..n).all(|k| (m.table.rho[k] + y[3 + k]).abs() <= 1e5);
                fallbacks += usize::from(!in_range);
                for simd in builds() {
                    let built = with_build(&m, simd);
                    let vector = evaluation(&m, |q, o| built.accelerations(y, &excitation, q, o));
                    assert_eq!(portable, vector, "{name} case {case}, {simd:?}");
                }
            }
            let gas = m.any_gas;
            assert!(
                lifted > 100 && stops > 100 && (errors > 10 || !gas) && fallbacks > 5,
                "{name}: {lifted} {stops} {errors} {fallbacks}"
            );
        }
    }

    /// The fast path (kernels, one range test) and the exact-fallback path agree bit for bit
    /// wherever the kernels are in range, errors included: the fallback path is the
    /// definition the fast path shortcuts.
    #[test]
    fn fast_path_matches_the_fallback_path() {
        for (name, v) in vehicles() {
            let m = model_of(&v);
            for (case, (y, road)) in varied_states(&m).iter().enumerate() {
                let excitation = Excitation::road(road);
                let fast = evaluation(&m, |q, o| m.accelerations(y, &excitation, q, o));
                let exact = evaluation(&m, |q, o| {
                    for_station_count!(m.layout().count(), |N, L, D, S| {
                        m.accelerations_exact_fallbacks::<N, D, S>(
                            y.as_slice().try_into().unwrap(),
                            road.as_slice().try_into().unwrap(),
                            0.0,
                            q.try_into().unwrap(),
                            o.try_into().unwrap(),
                        )
                    })
                });
                assert_eq!(fast, exact, "{name} case {case}");
            }
        }
    }

    /// An exhausted gas volume names the first such station and leaves q̈ and the station
    /// outputs as they were.
    #[test]
    fn exhausted_gas_names_the_first_station_and_touches_nothing() {
        let m = model();
        let mut y = vec![0.0; 34];
        // far beyond the bump stop at stations 4 and 9: the piston sweeps the whole volume
        for k in [9, 4] {
            y[3 + k] = 1.5;
        }
        let road = [0.0; 14];
        let (r, qdd, out) = evaluation(&m, |q, o| {
            m.accelerations(&y, &Excitation::road(&road), q, o)
        });
        let gamma = m.table.rho[4] + 1.5;
        assert_eq!(
            r,
            Err(GasExhausted {
                station: 4,
                arm_angle_rad: gamma
            })
        );
        assert_eq!(qdd, vec![(-5.0f64).to_bits(); 17]);
        let sentinel = evaluation(&m, |_, _| Ok(())).2;
        assert_eq!(out, sentinel);
    }

    /// An arm angle beyond the sine kernel's range takes the standard library for every
    /// station, as the generic evaluation (which uses it throughout) does.
    #[test]
    fn angles_out_of_kernel_range_fall_back_to_the_standard_library() {
        let m = model();
        let mut y: Vec<f64> = (0..34).map(|i| 0.01 * (i as f64 * 0.9).sin()).collect();
        y[3 + 6] = 2.0 * std::f64::consts::PI * 40_000.0;
        let road = [0.0; 14];
        let (q1, o1) = eval(&m, &y, &road);
        let mut q2 = vec![0.0; 17];
        let mut o2 = vec![StationState::default(); 14];
        naive::accelerations(&m, &y, &Excitation::road(&road), &mut q2, &mut o2).unwrap();
        let scale = q2.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..17 {
            assert!(
                (q1[i] - q2[i]).abs() <= 1e-9 * scale,
                "q̈[{i}]: {} vs {}",
                q1[i],
                q2[i]
            );
        }
        assert!(o1[6].on_bump_stop && o1[6].arm_angle_rad == o2[6].arm_angle_rad);
    }

    #[test]
    fn rests_exactly_at_static_equilibrium() {
        for (name, v) in vehicles() {
            let m = model_of(&v);
            let y = vec![0.0; 2 * m.layout().dof()];
            let (qdd, out) = eval(&m, &y, &vec![0.0; m.layout().count()]);
            assert!(qdd.iter().all(|a| a.abs() < 1e-9), "{name}: {qdd:?}");
            assert!(out.iter().all(|s| s.damper_power_w == 0.0));
        }
    }

    /// A forward acceleration loads the pitch balance by M_tot h_cg a_x (MODEL.md §11): at
    /// rest, braking pitches the nose down (θ̈ > 0) and the two evaluations agree.
    #[test]
    fn braking_pitches_the_nose_down() {
        let m = model();
        let y = vec![0.0; 34];
        let road = [0.0; 14];
        let braking = Excitation {
            road_m: &road,
            longitudinal_acc_m_s2: -3.0,
        };
        let mut q1 = vec![0.0; 17];
        let mut o = vec![StationState::default(); 14];
        m.accelerations(&y, &braking, &mut q1, &mut o).unwrap();
        let mut q2 = vec![0.0; 17];
        naive::accelerations(&m, &y, &braking, &mut q2, &mut o).unwrap();
        assert!(q1[1] > 0.0, "{q1:?}");
        assert!((q1[1] - q2[1]).abs() < 1e-12 * q1[1].abs());
    }
}
