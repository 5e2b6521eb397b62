//! The fast evaluation as a sequence of short passes over the station lanes (MODEL.md §2-4,
//! §9, §11): arm angles and their sines, the piston lines and gas units, the spring and damper
//! torques, the station rows of the arrow system and their Schur terms, then the sums over
//! stations, the 3×3 solve and the arm accelerations. Each pass is a loop that the compiler
//! turns into straight-line vector code with the lanes' vectors interleaved (in one long
//! fused loop the vectors of lanes run one after the other: measured 1.3× slower). Passes for
//! kinds the vehicle does not have are skipped, not run on zero coefficients.

use super::fast_math;
use super::lanes::per_lane;
use super::records::{StationRecords, contact_word};
use super::{Excitation, GasExhausted, Model};
use crate::control::Actuation;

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
    /// The contact force and the contact word (`records::contact_word`, as f64 bits).
    pub const CONTACT: usize = 10;
    pub const CONTACTS: usize = 11;
    pub const LEN: usize = 12;
}

/// Indices of `Model::unit_terms`' results.
mod unit {
    /// The spring unit's torque resisting bump, N m.
    pub const SPRING: usize = 0;
    /// The damper's torque resisting the arm's motion, with an active actuator's F_a L sin γ,
    /// N m: what the arm equation carries.
    pub const DAMPER: usize = 1;
    /// Gas pressure above atmospheric, Pa (0 without gas).
    pub const GAUGE: usize = 2;
    /// The power the damper dissipates, W.
    pub const DAMPER_POWER: usize = 3;
    pub const LEN: usize = 4;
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
    psid: &'a [f64; L],
    road: &'a [f64; L],
    /// Spring and damper torques, gauge pressure, damper power (`unit`).
    units: &'a [[f64; L]; unit::LEN],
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

impl Model {
    /// The evaluation over `L` lanes (N stations and L - N dummies, copies of the last station
    /// at rest: finite, in range, never read back). Whenever an argument is outside a kernel's
    /// range or a gas volume is exhausted (one test for all three), the evaluation is redone
    /// by `evaluate_exact_fallbacks`.
    #[inline(always)]
    pub(super) fn evaluate<const L: usize, const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        input: &Excitation,
        qdd: &mut [f64; D],
        out: &mut StationRecords,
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
        // the piston lines' moment arms and, where there is gas, its pressure
        // p = p_st powf_kernel(V_st / V, n), in two passes
        let [arm_r, p] = if self.kinds.gas {
            let [arm_r, ratio] = per_lane!(L, |k| {
                let (arm_r, ratio, exhausted) = c.gas_unit(k, angles[0][k], sin_g[k], cos_g[k]);
                unusual |= exhausted | !fast_math::powf_in_range(ratio, c.n_ride[k]);
                [arm_r, ratio]
            });
            let [exponent] = per_lane!(L, |k| [c.n_ride[k] * fast_math::ln_normal(ratio[k])]);
            let [p] = per_lane!(L, |k| [
                c.gas_pressure_pa[k] * fast_math::exp_moderate(exponent[k])
            ]);
            [arm_r, p]
        } else {
            let [arm_r] = per_lane!(L, |k| [c.gas_unit(k, angles[0][k], sin_g[k], cos_g[k]).0]);
            [arm_r, [0.0; L]]
        };
        let units =
            self.unit_terms::<L>(&angles[0], &sin_g, &angles[3], &arm_r, &p, input.actuation);
        let lanes = Lanes {
            gamma: &angles[0],
            sin_g: &sin_g,
            cos_g: &cos_g,
            psid: &angles[3],
            road: &angles[4],
            units: &units,
        };
        let hull = HullState::new::<D, S>(y);
        let rows = per_lane!(L, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(L, |k| self.schur_terms(&rows, k));
        // (the test comes after the station passes: earlier, it keeps them from overlapping
        // the elementary functions' long latencies)
        if unusual {
            return self.evaluate_exact_fallbacks::<N, D, S>(y, road_m, input, qdd, out);
        }
        self.finish::<L, N, D>(&lanes, &rows, &schur, input, qdd, out);
        Ok(())
    }

    /// The evaluation with the standard library where a kernel is out of range, and the
    /// exhausted-gas check, in the order of the definition: `sin_cos` for all stations if any
    /// angle is out of range, `powf` per station. Rare (non-finite or absurd states).
    #[cold]
    #[inline(never)]
    pub(super) fn evaluate_exact_fallbacks<const N: usize, const D: usize, const S: usize>(
        &self,
        y: &[f64; S],
        road_m: &[f64; N],
        input: &Excitation,
        qdd: &mut [f64; D],
        out: &mut StationRecords,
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
            if !self.kinds.gas {
                [0.0]
            } else if fast_math::powf_in_range(ratio, n) {
                [c.gas_pressure_pa[k] * fast_math::powf_kernel(ratio, n)]
            } else {
                [c.gas_pressure_pa[k] * ratio.powf(n)]
            }
        });
        let units = self.unit_terms::<N>(&gamma, &sin_g, &psid, &arm_r, &p, input.actuation);
        let lanes = Lanes {
            gamma: &gamma,
            sin_g: &sin_g,
            cos_g: &cos_g,
            psid: &psid,
            road: &road,
            units: &units,
        };
        let hull = HullState::new::<D, S>(y);
        let rows = per_lane!(N, |k| self.station_rows(&lanes, hull, k));
        let schur = per_lane!(N, |k| self.schur_terms(&rows, k));
        self.finish::<N, N, D>(&lanes, &rows, &schur, input, qdd, out);
        Ok(())
    }

    /// The spring and damper torques, the gauge pressure and the damper power of every lane
    /// (`unit::*`), from the piston lines' moment arms r and the gas pressures p: gas torque
    /// (p - P_atm) A r (MODEL.md §3) plus the bar's k_tb (γ - γ_free) (§9); damper c r_d² ψ̇
    /// with the bump or rebound coefficient, r_d the piston line's moment arm (piston damper)
    /// or 1 (rotary), or a semi-active damper's c_vert (L sin γ)² ψ̇ in its place; an active
    /// actuator's F_a L sin γ on top (§10).
    #[inline(always)]
    fn unit_terms<const L: usize>(
        &self,
        gamma: &[f64; L],
        sin_g: &[f64; L],
        psid: &[f64; L],
        arm_r: &[f64; L],
        p: &[f64; L],
        control: Option<&Actuation>,
    ) -> [[f64; L]; unit::LEN] {
        let c = &self.table;
        let [gas, gauge] = per_lane!(L, |k| {
            let gauge = p[k] - c.p_atm_pa[k];
            [gauge * c.area_m2[k] * arm_r[k], gauge]
        });
        let spring = if self.kinds.bars {
            per_lane!(L, |k| [
                c.bar_rate[k].mul_add(gamma[k] - c.bar_free[k], gas[k])
            ])[0]
        } else {
            gas
        };
        let damper_arm = if self.kinds.dampers_on_piston_lines {
            *arm_r
        } else {
            per_lane!(L, |k| [
                c.damper_lever_cos_m[k].mul_add(sin_g[k], c.damper_lever_lin_m[k])
            ])[0]
        };
        let [damper] = if self.kinds.asymmetric_damping {
            per_lane!(L, |k| {
                let c_d = if psid[k] > 0.0 {
                    c.damping_bump[k]
                } else {
                    c.damping_rebound[k]
                };
                [c_d * damper_arm[k] * damper_arm[k] * psid[k]]
            })
        } else {
            per_lane!(L, |k| {
                let c_d = c.damping_bump[k];
                [c_d * damper_arm[k] * damper_arm[k] * psid[k]]
            })
        };
        let Some(a) = control else {
            let [power] = per_lane!(L, |k| [damper[k] * psid[k]]);
            return [spring, damper, gauge, power];
        };
        // (every lane reads the commands: those past the stations are never set, so passive)
        let damper = if a.has_semi_active() {
            per_lane!(L, |k| {
                let s = c.arm_m[k] * sin_g[k];
                let c_vert = a.damping_n_s_per_m[k];
                [if a.semi_active[k] {
                    c_vert * s * s * psid[k]
                } else {
                    damper[k]
                }]
            })[0]
        } else {
            damper
        };
        let [power] = per_lane!(L, |k| [damper[k] * psid[k]]);
        let total = if a.has_force() {
            per_lane!(L, |k| [
                a.force_n[k].mul_add(c.arm_m[k] * sin_g[k], damper[k])
            ])[0]
        } else {
            damper
        };
        [spring, total, gauge, power]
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
        let (gamma, psid) = (l.gamma[k], l.psid[k]);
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
        let torque_stop =
            c.stop_n_m_per_rad[k] * ((c.alpha[k] - gamma).max(0.0) - (gamma - c.bump[k]).max(0.0));
        // (the static moment T_st = (N - m g) S, MODEL.md §3, fused into the sum)
        let q_k = f.mul_add(
            s,
            ((-c.static_net_load_n[k]).mul_add(s, l.units[unit::SPRING][k])
                + l.units[unit::DAMPER][k])
                - torque_stop,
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
        let contacts = contact_word(gamma < c.alpha[k], gamma > c.bump[k], lifted);
        let mut v = [0.0; row::LEN];
        v[row::B..row::B + 3].copy_from_slice(&bk);
        v[row::R..row::R + 3].copy_from_slice(&rk);
        v[row::RHS] = rhs;
        v[row::INV] = inv;
        v[row::MS] = ms;
        v[row::D] = d;
        v[row::CONTACT] = c.static_load_n[k] - f;
        v[row::CONTACTS] = f64::from_bits(contacts);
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

    /// The station records (whole arrays), the sums over stations (in station order), the 3×3
    /// solve with the pitch load of a forward acceleration (MODEL.md §11), and the arm
    /// accelerations.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // index loops over several arrays, in a set order
    fn finish<const L: usize, const N: usize, const D: usize>(
        &self,
        l: &Lanes<L>,
        rows: &[[f64; L]; row::LEN],
        schur: &[[f64; L]; 12],
        input: &Excitation,
        qdd: &mut [f64; D],
        out: &mut StationRecords,
    ) {
        out.arm_angle_rad[..N].copy_from_slice(&l.gamma[..N]);
        out.contact_force_n[..N].copy_from_slice(&rows[row::CONTACT][..N]);
        out.gas_gauge_pressure_pa[..N].copy_from_slice(&l.units[unit::GAUGE][..N]);
        out.spring_torque_n_m[..N].copy_from_slice(&l.units[unit::SPRING][..N]);
        out.damper_power_w[..N].copy_from_slice(&l.units[unit::DAMPER_POWER][..N]);
        for k in 0..N {
            out.contacts[k] = rows[row::CONTACTS][k].to_bits();
        }
        if let Some(a) = input.actuation {
            for k in 0..N {
                let s = self.table.arm_m[k] * l.sin_g[k];
                out.applied_damping_n_s_per_m[k] = a.damping(k).unwrap_or(0.0);
                out.actuator_force_n[k] = a.force_n[k];
                // F_a (v_s - v_w) with v_w - v_s = S ψ̇
                out.actuator_power_w[k] = -(a.force_n[k] * s) * l.psid[k];
            }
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
        r[1] = (-self.pitch_load_kg_m).mul_add(input.longitudinal_acc_m_s2, r[1]);
        let u = super::solve3(&a, &r);
        qdd[..3].copy_from_slice(&u);
        let [arm] = per_lane!(L, |k| {
            let hull =
                self.table.lateral_m[k].mul_add(u[2], (-rows[row::D][k]).mul_add(u[1], u[0]));
            [(-rows[row::MS][k]).mul_add(hull, rows[row::RHS][k]) * rows[row::INV][k]]
        });
        qdd[3..].copy_from_slice(&arm[..N]);
    }
}
