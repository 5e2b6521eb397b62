//! Equations of motion of the 17-DOF model (MODEL.md §2-4, paper eqs. 1-17), written about
//! the static equilibrium. `A(q) q̈ = f(t, q, q̇)` has an arrow structure (dense hull rows and
//! columns, diagonal arm block): the arm block is eliminated and a 3×3 Schur complement is
//! solved, O(17) per evaluation with no allocation.
//!
//! Generalised coordinates q = [X, θ, ϕ, ψ_1..ψ_14] (left 1..7, right 1..7): bounce up (m),
//! pitch nose-down (rad), roll left-up (rad), arm rotations bump-positive (rad).

mod fast_math;
#[doc(hidden)]
pub mod naive;

use std::mem::MaybeUninit;

use crate::hydrogas::{GasState, Kinematics};
use crate::statics::StaticSolution;
use crate::vehicle::{STATIONS, Vehicle};

/// Degrees of freedom.
pub const DOF: usize = 3 + STATIONS;
/// First-order state length: [q, q̇].
pub const STATE: usize = 2 * DOF;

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
    kinematics: Kinematics,
    lever_m: f64,
    area_m2: f64,
    gas_volume_m3: f64,
    cos_alpha: f64,
    alpha: f64,
    bump: f64,
    stop_n_m_per_rad: f64,
    damping_n_s_per_m: f64,
    p_atm_pa: f64,
    n_ride: f64,
    gas: GasState,
}

/// Lanes of the vector builds' station passes: the 14 stations and 2 dummies, so that every
/// pass runs in whole 4- or 8-wide vectors (no masked tail). A dummy lane is a copy of the
/// last station held at its static angle: finite, in range, never read back.
const LANES: usize = 16;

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

/// The station constants as one array per quantity (padded to `LANES`), with the products the
/// loop needs precomputed (MODEL.md §2-3), so the per-evaluation loop reads them in order.
#[derive(Clone, Debug)]
struct StationTable {
    rho: [f64; LANES],
    arm_m: [f64; LANES],
    /// m L², kg m².
    mass_arm2: [f64; LANES],
    ahead_m: [f64; LANES],
    lateral_m: [f64; LANES],
    below_m: [f64; LANES],
    mass_kg: [f64; LANES],
    pad_n_per_m: [f64; LANES],
    arm_cos_rho_m: [f64; LANES],
    static_load_n: [f64; LANES],
    static_net_load_n: [f64; LANES],
    /// L0 for lever kinematics (stroke L0 (cos α - cos γ)), else 0.
    lever_cos_m: [f64; LANES],
    /// L0 for constant-arm kinematics (stroke L0 (γ - α)), else 0.
    lever_lin_m: [f64; LANES],
    cos_alpha: [f64; LANES],
    alpha: [f64; LANES],
    bump: [f64; LANES],
    area_m2: [f64; LANES],
    gas_volume_m3: [f64; LANES],
    stop_n_m_per_rad: [f64; LANES],
    damping_n_s_per_m: [f64; LANES],
    p_atm_pa: [f64; LANES],
    n_ride: [f64; LANES],
    /// Static gas state p_st, V_st about which the ride law is polytropic.
    gas_pressure_pa: [f64; LANES],
    gas_static_volume_m3: [f64; LANES],
}

impl StationTable {
    fn new(st: &[StationConstants]) -> StationTable {
        let f = |g: &dyn Fn(&StationConstants) -> f64| -> [f64; LANES] {
            std::array::from_fn(|k| g(&st[k.min(STATIONS - 1)]))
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
            lever_cos_m: f(&|c| {
                if c.kinematics == Kinematics::Lever {
                    c.lever_m
                } else {
                    0.0
                }
            }),
            lever_lin_m: f(&|c| {
                if c.kinematics == Kinematics::ConstantArm {
                    c.lever_m
                } else {
                    0.0
                }
            }),
            cos_alpha: f(&|c| c.cos_alpha),
            alpha: f(&|c| c.alpha),
            bump: f(&|c| c.bump),
            area_m2: f(&|c| c.area_m2),
            gas_volume_m3: f(&|c| c.gas_volume_m3),
            stop_n_m_per_rad: f(&|c| c.stop_n_m_per_rad),
            damping_n_s_per_m: f(&|c| c.damping_n_s_per_m),
            p_atm_pa: f(&|c| c.p_atm_pa),
            n_ride: f(&|c| c.n_ride),
            gas_pressure_pa: f(&|c| c.gas.pressure_pa),
            gas_static_volume_m3: f(&|c| c.gas.volume_m3),
        }
    }
}

/// What one evaluation found at a station (for outputs and contact statistics).
///
/// `repr(C)` (32 bytes: three f64, then the three bools and padding) so that the evaluation
/// writes each record as four 64-bit words.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C)]
pub struct StationState {
    /// γ = ρ + ψ, rad.
    pub arm_angle_rad: f64,
    /// Ground contact force N - F, N (≥ 0 with lift-off).
    pub contact_force_n: f64,
    /// Gas pressure above atmospheric, Pa.
    pub gas_gauge_pressure_pa: f64,
    pub on_rebound_stop: bool,
    pub on_bump_stop: bool,
    pub lifted_off: bool,
}

const _: () = {
    use std::mem::{offset_of, size_of};
    assert!(size_of::<StationState>() == 32);
    assert!(offset_of!(StationState, contact_force_n) == 8);
    assert!(offset_of!(StationState, gas_gauge_pressure_pa) == 16);
    assert!(offset_of!(StationState, on_rebound_stop) == 24);
    assert!(offset_of!(StationState, on_bump_stop) == 25);
    assert!(offset_of!(StationState, lifted_off) == 26);
};

impl StationState {
    /// The fourth 64-bit word of a record: the three bools as bytes 24-26, zero padding.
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
    stations: Vec<StationConstants>,
    table: StationTable,
    /// The build of the evaluation this CPU runs (all give the same bits).
    simd: Simd,
    hull_mass_kg: f64,
    pitch_inertia: f64,
    roll_inertia: f64,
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
                let u = &s.unit;
                StationConstants {
                    ahead_m: s.pivot_ahead_of_cg_m(&v.hull),
                    lateral_m: s.lateral_offset_m,
                    below_m: s.pivot_below_cg_m,
                    mass_kg: s.unsprung_mass_kg,
                    pad_n_per_m: s.pad_stiffness_n_per_m,
                    arm_m: s.arm_length_m,
                    arm_cos_rho_m: s.arm_length_m * ss.arm_angle_rad.cos(),
                    rho: ss.arm_angle_rad,
                    static_load_n: ss.wheel_load_n,
                    static_net_load_n: ss.wheel_load_n - s.unsprung_mass_kg * g,
                    kinematics: u.kinematics,
                    lever_m: u.lever_arm_m,
                    area_m2: u.piston_area_m2,
                    gas_volume_m3: u.gas_volume_m3,
                    cos_alpha: u.rebound_angle_rad.cos(),
                    alpha: u.rebound_angle_rad,
                    bump: u.bump_angle_rad,
                    stop_n_m_per_rad: u.stop_stiffness_n_m_per_rad,
                    damping_n_s_per_m: u.damping_n_s_per_m,
                    p_atm_pa: u.atmospheric_pressure_pa,
                    n_ride: u.n_ride,
                    gas: ss.gas,
                }
            })
            .collect();
        Model {
            table: StationTable::new(&stations),
            simd: Simd::detect(),
            stations,
            hull_mass_kg: v.hull.mass_kg,
            pitch_inertia: v.hull.pitch_inertia_kg_m2,
            roll_inertia: v.hull.roll_inertia_kg_m2,
            lift_off: v.lift_off,
            driver_x_m: v.driver_x_m,
            driver_y_m: v.driver_y_m,
        }
    }

    /// Static arm angles ρ_k, rad.
    pub fn static_arm_angles(&self) -> [f64; STATIONS] {
        std::array::from_fn(|k| self.stations[k].rho)
    }

    /// Driver's vertical acceleration a_d = Ẍ - x_d θ̈ + y_d ϕ̈ (MODEL.md §7), m/s².
    pub fn driver_acceleration(&self, qdd: &[f64; DOF]) -> f64 {
        qdd[0] - self.driver_x_m * qdd[1] + self.driver_y_m * qdd[2]
    }

    /// Driver's vertical displacement from static, m.
    pub fn driver_displacement(&self, q: &[f64]) -> f64 {
        q[0] - self.driver_x_m * q[1] + self.driver_y_m * q[2]
    }

    /// Generalised accelerations q̈ for state y = [q, q̇] and the terrain height under each
    /// wheel (m, relative to the start level). Writes each station's state into `out`; on
    /// error `qdd` and `out` are left as they were.
    pub fn accelerations(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        #[cfg(target_arch = "x86_64")]
        match self.simd {
            // SAFETY: `simd` names a build only when the CPU reports its features (`Simd::detect`).
            Simd::Avx512 => return unsafe { self.accelerations_avx512(y, road_m, qdd, out) },
            Simd::Avx2 => return unsafe { self.accelerations_avx2(y, road_m, qdd, out) },
            Simd::Portable => {}
        }
        self.accelerations_portable(y, road_m, qdd, out)
    }

    /// The same code compiled for 4-wide vectors with the FMA instructions. The results are
    /// bit-identical to the portable build's: the same IEEE operations in the same order, and
    /// a fused multiply-add (`f64::mul_add`, one rounding) is exactly specified, so runs do not
    /// depend on the CPU.
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn accelerations_avx2(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<LANES>(y, road_m, qdd, out)
    }

    /// The same code compiled for 8-wide vectors; bit-identical to the other builds (the
    /// compiler fuses only the multiply-adds written as `mul_add`, never on its own).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
    unsafe fn accelerations_avx512(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<LANES>(y, road_m, qdd, out)
    }

    /// The build without vector extensions beyond the baseline (SSE2 on x86-64, NEON on
    /// AArch64): the 14 stations only, since without masked loads the dummy lanes would
    /// make the first pass scalar. Its `mul_add`s are AArch64's fused instruction, or on
    /// x86-64 libm's correctly rounded `fma` (hardware where the CPU has it, slow software on
    /// the rare CPUs without FMA, which also lack AVX2): the same bits either way.
    fn accelerations_portable(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        self.evaluate::<STATIONS>(y, road_m, qdd, out)
    }

    /// The evaluation over `L` lanes (`LANES`, or `STATIONS`: no dummies) as a sequence of
    /// short passes, each a loop that the compiler turns into straight-line vector code with
    /// the lanes' vectors interleaved (in one long fused loop the two or four vectors of
    /// lanes run one after the other: measured 1.3× slower), then the sums and the 3×3
    /// solve. Whenever an argument is outside a kernel's range or a gas volume is exhausted
    /// (one test for all three), the evaluation is redone by `accelerations_exact_fallbacks`.
    #[inline(always)]
    fn evaluate<const L: usize>(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        let c = &self.table;
        let mut unusual = false;
        // [γ, reduced angle, quadrant (bits), ψ̇, road]
        let angles = per_lane!(L, |k| {
            let (psi, psid, road) = lane_inputs(y, road_m, k);
            let gamma = c.rho[k] + psi;
            unusual |= !fast_math::sin_cos_in_range(gamma);
            let (r, quadrant) = fast_math::sin_cos_reduce(gamma);
            [gamma, r, f64::from_bits(quadrant), psid, road]
        });
        let [sin_g, cos_g] = per_lane!(L, |k| {
            let (s, co) = fast_math::sin_cos_reduced(angles[1][k], angles[2][k].to_bits());
            [s, co]
        });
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
        let lanes = Lanes {
            gamma: &angles[0],
            sin_g: &sin_g,
            cos_g: &cos_g,
            arm_r: &arm_r,
            p: &p,
            psid: &angles[3],
            road: &angles[4],
        };
        let hull = HullState::new(y);
        let rows = per_lane!(L, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(L, |k| self.schur_terms(&rows, k));
        // (the test comes after the station passes: earlier, it keeps them from overlapping
        // the elementary functions' long latencies)
        if unusual {
            return self.accelerations_exact_fallbacks(y, road_m, qdd, out);
        }
        self.finish(&lanes, &rows, &schur, qdd, out);
        Ok(())
    }

    /// The evaluation with the standard library where a kernel is out of range, and the
    /// exhausted-gas check, in the order of the definition: `sin_cos` for all stations if any
    /// angle is out of range, `powf` per station. Rare (non-finite or absurd states).
    #[cold]
    #[inline(never)]
    fn accelerations_exact_fallbacks(
        &self,
        y: &[f64; STATE],
        road_m: &[f64; STATIONS],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        let c = &self.table;
        let [gamma, psid, road] = per_lane!(STATIONS, |k| {
            let (psi, psid, road) = lane_inputs(y, road_m, k);
            [c.rho[k] + psi, psid, road]
        });
        let kernel = gamma.iter().all(|&g| fast_math::sin_cos_in_range(g));
        let [sin_g, cos_g] = per_lane!(STATIONS, |k| {
            let (s, co) = if kernel {
                fast_math::sin_cos_kernel(gamma[k])
            } else {
                gamma[k].sin_cos()
            };
            [s, co]
        });
        let [arm_r, ratio, exhausted] = per_lane!(STATIONS, |k| {
            let (arm_r, ratio, exhausted) = c.gas_unit(k, gamma[k], sin_g[k], cos_g[k]);
            [arm_r, ratio, f64::from(u8::from(exhausted))]
        });
        if let Some(k) = exhausted.iter().position(|&e| e != 0.0) {
            return Err(GasExhausted {
                station: k,
                arm_angle_rad: gamma[k],
            });
        }
        let [p] = per_lane!(STATIONS, |k| {
            let (ratio, n) = (ratio[k], c.n_ride[k]);
            if fast_math::powf_in_range(ratio, n) {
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
        let hull = HullState::new(y);
        let rows = per_lane!(STATIONS, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(STATIONS, |k| self.schur_terms(&rows, k));
        self.finish(&lanes, &rows, &schur, qdd, out);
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
        let torque_gas = (p - c.p_atm_pa[k]) * c.area_m2[k] * arm_r;
        let torque_damper = c.damping_n_s_per_m[k] * arm_r * arm_r * psid;
        let torque_stop =
            c.stop_n_m_per_rad[k] * ((c.alpha[k] - gamma).max(0.0) - (gamma - c.bump[k]).max(0.0));
        // (the static moment T_st = (N - m g) S, MODEL.md §3, fused into the sum)
        let q_k = f.mul_add(
            s,
            ((-c.static_net_load_n[k]).mul_add(s, torque_gas) + torque_damper) - torque_stop,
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

    /// The station outputs, the sums over stations (in station order), the 3×3 solve and the
    /// arm accelerations.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // index loops over several arrays, in a set order
    fn finish<const L: usize>(
        &self,
        l: &Lanes<L>,
        rows: &[[f64; L]; row::LEN],
        schur: &[[f64; L]; 12],
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) {
        // Whole 32-byte records (three f64 and the flag word), which vectorise; the layout
        // is fixed by `repr(C)` and checked below `StationState`.
        let records: *mut [u64; 4] = out.as_mut_ptr().cast();
        for k in 0..STATIONS {
            let record = [
                l.gamma[k].to_bits(),
                rows[row::CONTACT][k].to_bits(),
                rows[row::GAUGE][k].to_bits(),
                rows[row::FLAGS][k].to_bits(),
            ];
            // SAFETY: `out` holds STATIONS records of 32 bytes aligned to 8; the flag bytes
            // are 0 or 1 (valid bools) and the rest of the word is padding.
            unsafe { records.add(k).write(record) };
        }
        // Schur complement of the arm block: a u = r, u = [Ẍ, θ̈, ϕ̈]. Twelve running sums
        // side by side: each is the station-order sum of `Iterator::sum` (whose -0.0 start
        // is the exact identity), but they pipeline.
        let mut sum: [f64; 12] = std::array::from_fn(|q| schur[q][0]);
        for k in 1..STATIONS {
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
        let u = solve3(&a, &r);
        qdd[..3].copy_from_slice(&u);
        let [arm] = per_lane!(L, |k| {
            let hull =
                self.table.lateral_m[k].mul_add(u[2], (-rows[row::D][k]).mul_add(u[1], u[0]));
            [(-rows[row::MS][k]).mul_add(hull, rows[row::RHS][k]) * rows[row::INV][k]]
        });
        qdd[3..].copy_from_slice(&arm[..STATIONS]);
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
    /// `StationState::contact_force_n`, `gas_gauge_pressure_pa` and the flag word
    /// (`StationState::flags_word`, as f64 bits).
    pub const CONTACT: usize = 10;
    pub const GAUGE: usize = 11;
    pub const FLAGS: usize = 12;
    pub const LEN: usize = 13;
}

/// (ψ, ψ̇, road height) of lane `k`: the station's, or at rest for a dummy lane.
#[inline(always)]
fn lane_inputs(y: &[f64; STATE], road_m: &[f64; STATIONS], k: usize) -> (f64, f64, f64) {
    if k < STATIONS {
        (y[3 + k], y[DOF + 3 + k], road_m[k])
    } else {
        (0.0, 0.0, 0.0)
    }
}

impl StationTable {
    /// Hydro-gas unit of lane `k` at arm angle γ (MODEL.md §3): moment arm r, volume ratio
    /// V_st / V, and whether the gas volume is exhausted (V ≤ 0). One of the two kinematic
    /// terms is zero.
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
    fn new(y: &[f64; STATE]) -> HullState {
        HullState {
            x: y[0],
            th: y[1],
            ph: y[2],
            thd: y[DOF + 1],
        }
    }
}

/// Per-lane inputs of the station rows, one array per quantity.
struct Lanes<'a, const L: usize> {
    gamma: &'a [f64; L],
    sin_g: &'a [f64; L],
    cos_g: &'a [f64; L],
    /// Moment arm r of the hydro-gas unit, m.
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
    use crate::vehicle::VehicleSpec;

    fn model() -> Model {
        let v = VehicleSpec::default().validate().unwrap();
        let st = statics::solve(&v).unwrap();
        Model::new(&v, &st)
    }

    /// Build the full 17×17 system column by column from the evaluation (A e_j = f(0) - f(e_j)
    /// is linear in q̈), then check the arrow solve against it, with a naive dense solve.
    #[test]
    fn arrow_solve_satisfies_the_full_equations() {
        let m = model();
        let mut y = [0.0; STATE];
        for (i, yi) in y.iter_mut().enumerate() {
            *yi = 0.01 * ((i as f64) * 1.7).sin();
        }
        let road: [f64; STATIONS] = std::array::from_fn(|k| 0.02 * (k as f64).cos());
        let mut qdd = [0.0; DOF];
        let mut out = [StationState::default(); STATIONS];
        m.accelerations(&y, &road, &mut qdd, &mut out).unwrap();
        // residual of the original (un-eliminated) equations, recomputed independently
        let res = residuals(&m, &y, &road, &qdd);
        for (i, r) in res.iter().enumerate() {
            assert!(r.abs() < 1e-6, "equation {i}: residual {r}");
        }
    }

    /// The paper's equations evaluated term by term for given accelerations (MODEL.md §4).
    fn residuals(
        m: &Model,
        y: &[f64; STATE],
        road: &[f64; STATIONS],
        qdd: &[f64; DOF],
    ) -> [f64; DOF] {
        let (x, th, ph) = (y[0], y[1], y[2]);
        let thd = y[DOF + 1];
        let mut res = [0.0; DOF];
        res[0] = m.hull_mass_kg * qdd[0];
        res[1] = m.pitch_inertia * qdd[1];
        res[2] = m.roll_inertia * qdd[2];
        for (k, c) in m.stations.iter().enumerate() {
            let (psi, psid, psidd) = (y[3 + k], y[DOF + 3 + k], qdd[3 + k]);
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
            let u = crate::hydrogas::HydroGasUnit {
                kinematics: c.kinematics,
                lever_arm_m: c.lever_m,
                piston_area_m2: c.area_m2,
                gas_volume_m3: c.gas_volume_m3,
                charging_pressure_pa: 0.0,
                atmospheric_pressure_pa: c.p_atm_pa,
                n_static: 1.0,
                n_ride: c.n_ride,
                rebound_angle_rad: c.alpha,
                bump_angle_rad: c.bump,
                stop_stiffness_n_m_per_rad: c.stop_n_m_per_rad,
                damping_n_s_per_m: c.damping_n_s_per_m,
            };
            let p = u.ride_pressure_pa(&c.gas, gamma).unwrap();
            let r = u.moment_arm_m(gamma);
            let t = u.gas_torque_n_m(p, gamma);
            let t_st = c.static_net_load_n * s;
            res[0] += c.mass_kg * a_k + f;
            res[1] += -c.mass_kg * a_k * d + c.mass_kg * ypsi_dd * (cc + c.below_m) - f * d;
            res[2] += c.mass_kg * a_k * b + f * b;
            res[3 + k] = c.mass_kg * c.arm_m * c.arm_m * psidd
                + c.mass_kg * xw_dd * s
                + (t - t_st)
                + c.damping_n_s_per_m * r * psid * r
                + f * s
                - u.stop_torque_n_m(gamma);
        }
        res
    }

    /// Everything an evaluation produces, as bits (NaN payloads included), with sentinel
    /// outputs so that "left untouched" is visible too.
    type Evaluation = (
        Result<(), GasExhausted>,
        [u64; DOF],
        [([u64; 3], bool, bool, bool); STATIONS],
    );

    const SENTINEL: StationState = StationState {
        arm_angle_rad: 7.0,
        contact_force_n: -3.0,
        gas_gauge_pressure_pa: 11.0,
        on_rebound_stop: true,
        on_bump_stop: false,
        lifted_off: true,
    };

    fn evaluation(
        f: impl FnOnce(&mut [f64; DOF], &mut [StationState; STATIONS]) -> Result<(), GasExhausted>,
    ) -> Evaluation {
        let (mut qdd, mut out) = ([-5.0; DOF], [SENTINEL; STATIONS]);
        let r = f(&mut qdd, &mut out);
        let station = |s: &StationState| {
            let v = [s.arm_angle_rad, s.contact_force_n, s.gas_gauge_pressure_pa];
            (
                v.map(f64::to_bits),
                s.on_rebound_stop,
                s.on_bump_stop,
                s.lifted_off,
            )
        };
        (r, qdd.map(f64::to_bits), out.each_ref().map(station))
    }

    /// States from small motions to absurd ones: suspension travel, lift-off, both stops,
    /// exhausted gas, angles beyond the sine kernel's range and non-finite values.
    fn varied_states() -> Vec<([f64; STATE], [f64; STATIONS])> {
        let mut v = Vec::new();
        for case in 0..400 {
            let scale = [0.01, 0.08, 0.4, 1.2][case % 4];
            let mut y: [f64; STATE] = std::array::from_fn(|i| {
                let rate = if i >= DOF { 10.0 } else { 1.0 };
                rate * scale * ((i * 7 + case * 13) as f64 * 0.37).sin()
            });
            let road: [f64; STATIONS] =
                std::array::from_fn(|k| 0.3 * scale * ((k + case) as f64 * 1.3).cos());
            if case % 40 == 39 {
                y[3 + case % STATIONS] =
                    [2.0e5, -3.0e7, f64::NAN, f64::INFINITY, 1e300][case / 40 % 5];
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

    fn accelerations_with(
        m: &Model,
        simd: Simd,
        (y, road): &([f64; STATE], [f64; STATIONS]),
        qdd: &mut [f64; DOF],
        out: &mut [StationState; STATIONS],
    ) -> Result<(), GasExhausted> {
        match simd {
            Simd::Portable => m.accelerations_portable(y, road, qdd, out),
            // SAFETY (both): `builds` lists only what the CPU has.
            #[cfg(target_arch = "x86_64")]
            Simd::Avx2 => unsafe { m.accelerations_avx2(y, road, qdd, out) },
            #[cfg(target_arch = "x86_64")]
            Simd::Avx512 => unsafe { m.accelerations_avx512(y, road, qdd, out) },
        }
    }

    /// Every vector build the CPU has gives the portable build's bits (the same operations,
    /// fused multiply-adds included, in the same order;
    /// the portable build runs 14 lanes, the vector builds 16), including through lift-off,
    /// the stops, exhausted gas and the standard-library fallbacks.
    #[test]
    fn vector_and_portable_builds_agree_bit_for_bit() {
        let m = model();
        let (mut lifted, mut stops, mut errors, mut fallbacks) = (0, 0, 0, 0);
        for (case, state) in varied_states().iter().enumerate() {
            let portable = evaluation(|q, o| accelerations_with(&m, Simd::Portable, state, q, o));
            match &portable {
                (Err(_), ..) => errors += 1,
                (Ok(()), _, out) => {
                    lifted += out.iter().filter(|s| s.3).count();
                    stops += out.iter().filter(|s| s.1 || s.2).count();
                }
            }
            let in_range = (0..STATIONS).all(|k| (m.table.rho[k] + state.0[3 + k]).abs() <= 1e5);
            fallbacks += usize::from(!in_range);
            for simd in builds() {
                let vector = evaluation(|q, o| accelerations_with(&m, simd, state, q, o));
                assert_eq!(portable, vector, "case {case}, {simd:?}");
            }
        }
        assert!(lifted > 100 && stops > 100 && errors > 10 && fallbacks > 5);
    }

    /// The fast path (kernels, one range test) and the exact-fallback path agree bit for bit
    /// wherever the kernels are in range, errors included: the fallback path is the
    /// definition the fast path shortcuts.
    #[test]
    fn fast_path_matches_the_fallback_path() {
        let m = model();
        let mut errors = 0;
        for (case, (y, road)) in varied_states().iter().enumerate() {
            let fast = evaluation(|q, o| m.accelerations(y, road, q, o));
            let exact = evaluation(|q, o| m.accelerations_exact_fallbacks(y, road, q, o));
            assert_eq!(fast, exact, "case {case}");
            errors += usize::from(fast.0.is_err());
        }
        assert!(errors > 10);
    }

    /// An exhausted gas volume names the first such station and leaves q̈ and the station
    /// outputs as they were.
    #[test]
    fn exhausted_gas_names_the_first_station_and_touches_nothing() {
        let m = model();
        let mut y = [0.0; STATE];
        // far beyond the bump stop at stations 4 and 9: the piston sweeps the whole volume
        for k in [9, 4] {
            y[3 + k] = 1.5;
        }
        let (r, qdd, out) = evaluation(|q, o| m.accelerations(&y, &[0.0; STATIONS], q, o));
        let gamma = m.table.rho[4] + 1.5;
        assert_eq!(
            r,
            Err(GasExhausted {
                station: 4,
                arm_angle_rad: gamma
            })
        );
        assert_eq!(qdd, [(-5.0f64).to_bits(); DOF]);
        let sentinel = evaluation(|_, _| Ok(())).2;
        assert_eq!(out, sentinel);
    }

    /// The station records (written as whole 64-bit words) hold each field where it
    /// belongs: against the naive baseline's independently assembled `StationState`s, for
    /// states that put stations on both stops and in the air.
    #[test]
    fn station_records_match_the_naive_evaluation() {
        let m = model();
        let (mut rebound, mut bump, mut lifted) = (0, 0, 0);
        for (y, road) in varied_states()
            .iter()
            .filter(|(y, _)| y.iter().all(|v| v.abs() < 1e3))
        {
            let (mut q1, mut q2) = ([0.0; DOF], [0.0; DOF]);
            let (mut o1, mut o2) = ([SENTINEL; STATIONS], [StationState::default(); STATIONS]);
            let r1 = m.accelerations(y, road, &mut q1, &mut o1);
            let r2 = naive::accelerations(&m, y, road, &mut q2, &mut o2);
            assert_eq!(r1.is_ok(), r2.is_ok());
            if r1.is_err() {
                continue;
            }
            for (a, b) in o1.iter().zip(&o2) {
                assert_eq!(a.arm_angle_rad, b.arm_angle_rad);
                let close = |x: f64, y: f64| (x - y).abs() <= 1e-9 * (1.0 + y.abs());
                assert!(close(a.contact_force_n, b.contact_force_n), "{a:?} {b:?}");
                assert!(
                    close(a.gas_gauge_pressure_pa, b.gas_gauge_pressure_pa),
                    "{a:?} {b:?}"
                );
                assert_eq!(
                    (a.on_rebound_stop, a.on_bump_stop, a.lifted_off),
                    (b.on_rebound_stop, b.on_bump_stop, b.lifted_off),
                    "{a:?} {b:?}"
                );
                rebound += usize::from(a.on_rebound_stop);
                bump += usize::from(a.on_bump_stop);
                lifted += usize::from(a.lifted_off);
            }
        }
        assert!(
            rebound > 50 && bump > 50 && lifted > 50,
            "{rebound} {bump} {lifted}"
        );
    }

    /// An arm angle beyond the sine kernel's range takes the standard library for every
    /// station, as the naive baseline (which uses it throughout) does.
    #[test]
    fn angles_out_of_kernel_range_fall_back_to_the_standard_library() {
        let m = model();
        let mut y: [f64; STATE] = std::array::from_fn(|i| 0.01 * (i as f64 * 0.9).sin());
        y[3 + 6] = 2.0 * std::f64::consts::PI * 40_000.0;
        let road = [0.0; STATIONS];
        let (mut q1, mut q2) = ([0.0; DOF], [0.0; DOF]);
        let (mut o1, mut o2) = ([SENTINEL; STATIONS], [StationState::default(); STATIONS]);
        m.accelerations(&y, &road, &mut q1, &mut o1).unwrap();
        naive::accelerations(&m, &y, &road, &mut q2, &mut o2).unwrap();
        let scale = q2.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        for i in 0..DOF {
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
        let m = model();
        let y = [0.0; STATE];
        let mut qdd = [1.0; DOF];
        let mut out = [StationState::default(); STATIONS];
        m.accelerations(&y, &[0.0; STATIONS], &mut qdd, &mut out)
            .unwrap();
        assert!(qdd.iter().all(|a| a.abs() < 1e-9), "{qdd:?}");
    }
}
