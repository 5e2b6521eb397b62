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
mod kernel;
mod lanes;
#[doc(hidden)]
pub mod naive;
mod records;
pub(crate) mod sizes;
mod table;

pub use records::{Contacts, StationRecords, StationState};

use crate::control::Actuation;
use crate::statics::StaticSolution;
use crate::suspension::{Damper, RideSpring, SpringLaw, Stops};
use crate::vehicle::{Layout, Vehicle};
use sizes::for_station_count;
use table::{StationConstants, StationTable};

/// What drives the model at one instant besides its state.
#[derive(Clone, Copy, Debug)]
pub struct Excitation<'a> {
    /// Terrain height under each wheel, m, relative to the start level (MODEL.md §6).
    pub road_m: &'a [f64],
    /// a_x: the vehicle's forward acceleration, m/s² (MODEL.md §11; 0 at constant speed).
    pub longitudinal_acc_m_s2: f64,
    /// A controller's commands (MODEL.md §10); None: the passive vehicle.
    pub actuation: Option<&'a Actuation>,
}

impl<'a> Excitation<'a> {
    /// At constant speed over `road_m`, passive.
    pub fn road(road_m: &'a [f64]) -> Self {
        Excitation {
            road_m,
            longitudinal_acc_m_s2: 0.0,
            actuation: None,
        }
    }
}

/// A station's force laws as objects (the generic evaluation, `naive`).
#[derive(Clone, Debug)]
struct StationLaws {
    spring: RideSpring,
    damper: Damper,
    stops: Stops,
}

/// An evaluation that cannot proceed: the gas volume of a station is exhausted.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GasExhausted {
    pub station: usize,
    pub arm_angle_rad: f64,
}

/// Which unit and damper kinds the vehicle has: the evaluation skips the passes of kinds it
/// has not (their coefficients would be zero anyway).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Kinds {
    /// A hydro-gas unit somewhere.
    gas: bool,
    /// A torsion bar somewhere.
    bars: bool,
    /// Every damper acts along its station's piston line (none is rotary).
    dampers_on_piston_lines: bool,
    /// Some damper has different bump and rebound coefficients.
    asymmetric_damping: bool,
}

/// One build of the evaluation, for one station count and one instruction set.
type Evaluation =
    fn(&Model, &[f64], &Excitation, &mut [f64], &mut StationRecords) -> Result<(), GasExhausted>;

/// The paper's model of one vehicle about its static equilibrium.
#[derive(Clone, Debug)]
pub struct Model {
    layout: Layout,
    stations: Vec<StationConstants>,
    laws: Vec<StationLaws>,
    table: StationTable,
    kinds: Kinds,
    /// The build of the evaluation this CPU runs (all give the same bits), for this
    /// vehicle's station count.
    evaluation: Evaluation,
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
            .zip(&st.stations)
            .map(|(s, ss)| StationConstants::new(s, ss, &v.hull, g))
            .collect();
        let laws = v
            .stations
            .iter()
            .zip(&st.stations)
            .map(|(s, ss)| StationLaws {
                spring: s.spring.ride(ss.arm_angle_rad),
                damper: s.damper,
                stops: s.stops,
            })
            .collect();
        let kinds = Kinds {
            gas: stations.iter().any(|c| c.gas.is_some()),
            bars: stations.iter().any(|c| c.bar.is_some()),
            dampers_on_piston_lines: stations.iter().all(|c| c.damper_on_piston_line),
            asymmetric_damping: stations.iter().any(|c| c.damping.0 != c.damping.1),
        };
        Model {
            layout: v.layout,
            table: StationTable::new(&stations),
            kinds,
            evaluation: evaluation(Simd::detect(), stations.len()),
            stations,
            laws,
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
    /// excitation (the terrain under each of the 2n wheels). Writes each station's results
    /// into `out`; on error `qdd` and `out` are left as they were.
    #[inline]
    pub fn accelerations(
        &self,
        y: &[f64],
        input: &Excitation,
        qdd: &mut [f64],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        (self.evaluation)(self, y, input, qdd, out)
    }

    /// This model with the evaluation of another build (the tests compare them).
    #[cfg(test)]
    fn with_build(&self, simd: Simd) -> Model {
        Model {
            evaluation: evaluation(simd, self.stations.len()),
            ..self.clone()
        }
    }
}

/// The build of the evaluation for `n` stations and the instruction set `simd`.
fn evaluation(simd: Simd, n: usize) -> Evaluation {
    for_station_count!(n, |N, L, D, S, C| match simd {
        Simd::Portable => portable::<N, D, S>,
        #[cfg(target_arch = "x86_64")]
        Simd::Avx2 => avx2::<L, N, D, S>,
        #[cfg(target_arch = "x86_64")]
        Simd::Avx512 => avx512::<L, N, D, S>,
    })
}

/// The fixed-size arrays of one evaluation's inputs and output, from the caller's slices.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn arrays<'a, const N: usize, const D: usize, const S: usize>(
    y: &'a [f64],
    input: &'a Excitation,
    qdd: &'a mut [f64],
    out: &StationRecords,
) -> (&'a [f64; S], &'a [f64; N], &'a mut [f64; D]) {
    assert_eq!(out.len(), N, "one record a station");
    (
        y.try_into().expect("the state holds 2 (3 + 2n) values"),
        input.road_m.try_into().expect("one road height a wheel"),
        qdd.try_into().expect("q̈ holds 3 + 2n values"),
    )
}

/// The build without vector extensions beyond the baseline (SSE2 on x86-64, NEON on
/// AArch64): the stations only, since without masked loads dummy lanes would make the
/// first pass scalar. Its `mul_add`s are AArch64's fused instruction, or on x86-64 libm's
/// correctly rounded `fma` (hardware where the CPU has it, slow software on the rare CPUs
/// without FMA, which also lack AVX2): the same bits either way.
fn portable<const N: usize, const D: usize, const S: usize>(
    m: &Model,
    y: &[f64],
    input: &Excitation,
    qdd: &mut [f64],
    out: &mut StationRecords,
) -> Result<(), GasExhausted> {
    let (y, road, qdd) = arrays::<N, D, S>(y, input, qdd, out);
    m.evaluate::<N, N, D, S>(y, road, input, qdd, out)
}

/// The evaluation compiled for 4-wide vectors with the FMA instructions, over whole vectors
/// of lanes. The results are bit-identical to the portable build's: the same IEEE operations
/// in the same order, and a fused multiply-add (`f64::mul_add`, one rounding) is exactly
/// specified, so runs do not depend on the CPU.
#[cfg(target_arch = "x86_64")]
fn avx2<const L: usize, const N: usize, const D: usize, const S: usize>(
    m: &Model,
    y: &[f64],
    input: &Excitation,
    qdd: &mut [f64],
    out: &mut StationRecords,
) -> Result<(), GasExhausted> {
    #[target_feature(enable = "avx2,fma")]
    fn build<const L: usize, const N: usize, const D: usize, const S: usize>(
        m: &Model,
        y: &[f64; S],
        road: &[f64; N],
        input: &Excitation,
        qdd: &mut [f64; D],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        m.evaluate::<L, N, D, S>(y, road, input, qdd, out)
    }
    let (y, road, qdd) = arrays::<N, D, S>(y, input, qdd, out);
    // SAFETY: `evaluation` names this build only when the CPU reports AVX2 and FMA
    // (`Simd::detect`, or a test that runs only the builds the CPU has).
    unsafe { build::<L, N, D, S>(m, y, road, input, qdd, out) }
}

/// The evaluation compiled for 8-wide vectors; bit-identical to the other builds (the
/// compiler fuses only the multiply-adds written as `mul_add`, never on its own).
#[cfg(target_arch = "x86_64")]
fn avx512<const L: usize, const N: usize, const D: usize, const S: usize>(
    m: &Model,
    y: &[f64],
    input: &Excitation,
    qdd: &mut [f64],
    out: &mut StationRecords,
) -> Result<(), GasExhausted> {
    #[target_feature(enable = "avx512f,avx512dq,avx512vl,fma")]
    fn build<const L: usize, const N: usize, const D: usize, const S: usize>(
        m: &Model,
        y: &[f64; S],
        road: &[f64; N],
        input: &Excitation,
        qdd: &mut [f64; D],
        out: &mut StationRecords,
    ) -> Result<(), GasExhausted> {
        m.evaluate::<L, N, D, S>(y, road, input, qdd, out)
    }
    let (y, road, qdd) = arrays::<N, D, S>(y, input, qdd, out);
    // SAFETY: as `avx2`, for AVX-512.
    unsafe { build::<L, N, D, S>(m, y, road, input, qdd, out) }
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
mod tests;
