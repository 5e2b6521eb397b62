//! Modal analysis of a linearised formulation: damped modes from the eigenvalues of the
//! 2 (3 + 2n) square state matrix (complex pairs λ: frequency |λ|/2π, damping ratio -Re λ/|λ|) and undamped
//! modes from M⁻¹K = -∂q̈/∂q (eigenvalues ω²). Shapes come from inverse iteration; each mode is
//! labelled by the share of its kinetic energy in hull bounce, pitch, roll and each wheel.

use crate::error::LinearError;
use crate::linearise::Linearisation;
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;
use trackride_core::vehicle::{Layout, Vehicle};

/// Largest |Im ω²| / Re ω² of an undamped eigenvalue taken as a mode (see `modal_analysis`).
const UNDAMPED_IMAGINARY_SHARE: f64 = 1e-3;

type C64 = Complex<f64>;

/// Diagonal kinetic-energy weights of the 3 + 2n coordinates, used to label mode shapes:
/// bounce M + Σm, pitch I + Σ m D², roll J + Σ m b², arm k m L² (each wheel moving with
/// the hull in the hull coordinates, about its pivot in its own).
#[derive(Clone, Debug, PartialEq)]
pub struct ModalInertia {
    pub layout: Layout,
    pub weights: Vec<f64>,
}

impl ModalInertia {
    pub fn of_vehicle(v: &Vehicle, arm_angle_rad: &[f64]) -> ModalInertia {
        let mut w = vec![0.0; v.layout.dof()];
        w[0] = v.total_mass_kg();
        w[1] = v.hull.pitch_inertia_kg_m2;
        w[2] = v.hull.roll_inertia_kg_m2;
        for (k, s) in v.stations.iter().enumerate() {
            let d = s.pivot_ahead_of_cg_m(&v.hull) - s.arm_length_m * arm_angle_rad[k].sin();
            w[1] += s.unsprung_mass_kg * d * d;
            w[2] += s.unsprung_mass_kg * s.lateral_offset_m * s.lateral_offset_m;
            w[3 + k] = s.unsprung_mass_kg * s.arm_length_m * s.arm_length_m;
        }
        ModalInertia {
            layout: v.layout,
            weights: w,
        }
    }
}

/// Where a mode's kinetic energy sits (fractions summing to 1).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EnergyShare {
    pub bounce: f64,
    pub pitch: f64,
    pub roll: f64,
    pub wheels: f64,
}

/// One mode.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Mode {
    pub label: String,
    /// Undamped modes: ω/2π; damped modes: |λ|/2π (the natural frequency of the pair).
    pub frequency_hz: f64,
    /// -Re λ / |λ|; 0 for undamped modes.
    pub damping_ratio: f64,
    /// The 3 + 2n coordinates [X, θ, ϕ, ψ_1..ψ_2n], scaled so the largest is +1 (damped modes:
    /// the real part after rotating the largest component to the real axis).
    pub shape: Vec<f64>,
    pub energy_share: EnergyShare,
}

/// All modes of one formulation.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModalAnalysis {
    /// Oscillatory modes of the damped system, by frequency.
    pub damped: Vec<Mode>,
    /// Real eigenvalues of the damped system (overdamped motions), decay rates in 1/s.
    pub overdamped_decay_rates_1_s: Vec<f64>,
    /// Modes of the system with the damper removed, by frequency.
    pub undamped: Vec<Mode>,
    /// The linearisation's step-convergence measure (see `Linearisation`).
    pub jacobian_step_convergence: f64,
}

/// Eigenvalues of a real square matrix.
///
/// The QR iteration of `try_schur` deflates a subdiagonal entry below `eps` times its
/// diagonal neighbours and has no exceptional shifts. On an undamped system with identical
/// stations (repeated eigenvalues) rounding can keep the entries just above 1e-14 of their
/// neighbours, or the iteration can cycle. So the tolerance is relaxed in steps to 1e-10
/// (still far below the 1e-6 of the finite-difference Jacobian), and at each step the same
/// eigenvalues are also sought in an orthogonally similar matrix Qᵀ m Q (Q from the QR
/// factors of a fixed pseudo-random matrix: deterministic), which breaks the symmetry a
/// cycle needs.
fn eigenvalues(m: &DMatrix<f64>) -> Result<Vec<C64>, LinearError> {
    let n = m.nrows();
    let mut r = 0x9e37_79b9_7f4a_7c15u64;
    let random = DMatrix::from_fn(n, n, |_, _| {
        r ^= r << 13;
        r ^= r >> 7;
        r ^= r << 17;
        (r >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    });
    let q = random.qr().q();
    let similar = q.transpose() * m * &q;
    for eps in [1e-14, 1e-12, 1e-10] {
        for a in [m, &similar] {
            if let Some(schur) = a.clone().try_schur(eps, 10_000) {
                return Ok(schur.complex_eigenvalues().iter().copied().collect());
            }
        }
    }
    Err(LinearError::LinearAlgebra(
        "the Schur decomposition did not converge".into(),
    ))
}

/// Eigenvector of `a` for eigenvalue `lambda` by shifted inverse iteration, kept orthogonal
/// to `others` (vectors already found for eigenvalues of a near-degenerate cluster).
fn eigenvector(
    a: &DMatrix<C64>,
    lambda: C64,
    others: &[DVector<C64>],
) -> Result<DVector<C64>, LinearError> {
    let n = a.nrows();
    let shift = lambda + C64::new(1e-10, 1e-10) * (lambda.norm() + 1.0);
    let lu = (a - DMatrix::<C64>::identity(n, n) * shift).lu();
    // a fixed, generic start vector (deterministic)
    let mut v = DVector::<C64>::from_fn(n, |i, _| {
        C64::new(1.0 + 0.37 * (i as f64 * 1.3).sin(), 0.11 * i as f64)
    });
    for _ in 0..6 {
        for o in others {
            let c = o.dotc(&v);
            v -= o * c;
        }
        v = lu.solve(&v).ok_or_else(|| {
            LinearError::LinearAlgebra("singular shifted matrix in inverse iteration".into())
        })?;
        let norm = v.norm();
        if !(norm.is_finite() && norm > 0.0) {
            return Err(LinearError::LinearAlgebra(
                "inverse iteration lost the eigenvector".into(),
            ));
        }
        v /= C64::new(norm, 0.0);
    }
    Ok(v)
}

/// The 3 + 2n position components scaled so the largest is +1, real part.
fn normalised_shape(v: &DVector<C64>, dof: usize) -> Vec<f64> {
    let (imax, _) = (0..dof)
        .map(|i| (i, v[i].norm()))
        .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    let pivot = v[imax];
    (0..dof).map(|i| (v[i] / pivot).re).collect()
}

fn energy(shape: &[f64], w: &ModalInertia) -> Vec<f64> {
    let e: Vec<f64> = w
        .weights
        .iter()
        .zip(shape)
        .map(|(w, x)| w * x * x)
        .collect();
    let total: f64 = e.iter().sum();
    e.into_iter().map(|x| x / total).collect()
}

/// Sign changes front to rear among the significant components of one side's arm shape.
fn sign_changes(side: &[f64]) -> usize {
    let max = side.iter().fold(0.0_f64, |a, x| a.max(x.abs()));
    let signs: Vec<bool> = side
        .iter()
        .filter(|x| x.abs() > 0.2 * max)
        .map(|x| *x > 0.0)
        .collect();
    signs.windows(2).filter(|p| p[0] != p[1]).count()
}

/// Label a shape by its dominant motion (kinetic-energy shares).
pub fn label(shape: &[f64], w: &ModalInertia) -> (String, EnergyShare) {
    let e = energy(shape, w);
    let per_side = w.layout.per_side();
    let wheels: f64 = e[3..].iter().sum();
    let share = EnergyShare {
        bounce: e[0],
        pitch: e[1],
        roll: e[2],
        wheels,
    };
    let hull = e[0] + e[1] + e[2];
    if hull >= 0.5 {
        let names = ["bounce", "pitch", "roll"];
        let mut order = [0, 1, 2];
        order.sort_by(|a, b| e[*b].total_cmp(&e[*a]));
        let text = if e[order[1]] >= 0.3 * hull {
            format!("hull {}-{}", names[order[0]], names[order[1]])
        } else {
            format!("hull {}", names[order[0]])
        };
        return (text, share);
    }
    let (kmax, emax) = e[3..]
        .iter()
        .enumerate()
        .fold((0, 0.0), |a, (k, x)| if *x > a.1 { (k, *x) } else { a });
    if emax >= 0.5 * wheels {
        return (format!("wheel hop {}", w.layout.id(kmax)), share);
    }
    let arms = &shape[3..];
    let (left, right) = (&arms[..per_side], &arms[per_side..]);
    let phase = |a: f64, b: f64| {
        if a * b >= 0.0 {
            "in phase"
        } else {
            "anti-phase"
        }
    };
    // one station number on both sides (degenerate left/right pair)
    let (imax, pair) = (0..per_side)
        .map(|i| (i, e[3 + i] + e[3 + per_side + i]))
        .fold((0, 0.0), |a, b| if b.1 > a.1 { b } else { a });
    if pair >= 0.5 * wheels {
        return (
            format!(
                "wheel hop station {}, left/right {}",
                imax + 1,
                phase(left[imax], right[imax])
            ),
            share,
        );
    }
    let e_left: f64 = e[3..3 + per_side].iter().sum();
    let (side, along) = if e_left > 0.8 * wheels {
        ("left".to_string(), left)
    } else if e_left < 0.2 * wheels {
        ("right".to_string(), right)
    } else {
        let corr: f64 = left.iter().zip(right).map(|(a, b)| a * b).sum();
        let phase = if corr >= 0.0 {
            "left/right in phase"
        } else {
            "left/right anti-phase"
        };
        let along = if e_left >= 0.5 * wheels { left } else { right };
        (phase.to_string(), along)
    };
    let n = sign_changes(along);
    let longitudinal = if n == 0 {
        "front to rear in phase".to_string()
    } else {
        format!("{n} sign changes front to rear")
    };
    (format!("wheel group, {side}, {longitudinal}"), share)
}

/// Eigenvectors for a list of eigenvalues of `a`, orthogonalised within clusters.
fn eigenvectors(a: &DMatrix<C64>, lambdas: &[C64]) -> Result<Vec<DVector<C64>>, LinearError> {
    let mut out: Vec<DVector<C64>> = Vec::with_capacity(lambdas.len());
    for (i, l) in lambdas.iter().enumerate() {
        let cluster: Vec<DVector<C64>> = (0..i)
            .filter(|&j| (lambdas[j] - l).norm() < 1e-3 * l.norm().max(1e-9))
            .map(|j| out[j].clone())
            .collect();
        out.push(eigenvector(a, *l, &cluster)?);
    }
    Ok(out)
}

/// Damped and undamped modes of a linearised formulation.
pub fn modal_analysis(lin: &Linearisation, w: &ModalInertia) -> Result<ModalAnalysis, LinearError> {
    // damped: the state matrix
    let a = &lin.state_matrix;
    let dof = lin.dof();
    let mut lambdas = eigenvalues(a)?;
    lambdas.sort_by(|x, y| x.norm().total_cmp(&y.norm()));
    let scale = lambdas.iter().fold(0.0_f64, |m, l| m.max(l.norm()));
    let oscillatory: Vec<C64> = lambdas
        .iter()
        .copied()
        .filter(|l| l.im > 1e-9 * scale)
        .collect();
    let overdamped: Vec<f64> = lambdas
        .iter()
        .filter(|l| l.im.abs() <= 1e-9 * scale)
        .map(|l| -l.re)
        .collect();
    let ac = a.map(|x| C64::new(x, 0.0));
    let vectors = eigenvectors(&ac, &oscillatory)?;
    let damped = oscillatory
        .iter()
        .zip(&vectors)
        .map(|(l, v)| {
            let shape = normalised_shape(v, dof);
            let (label, energy_share) = label(&shape, w);
            Mode {
                label,
                frequency_hz: l.norm() / (2.0 * PI),
                damping_ratio: -l.re / l.norm(),
                shape,
                energy_share,
            }
        })
        .collect();

    // undamped: M⁻¹K = -∂q̈/∂q. The paper's equations are force balances, not a Lagrangian,
    // so M⁻¹K is not symmetric: two nearly equal wheel-hop frequencies can couple into a pair
    // with a small imaginary part (4e-5 of the real part measured on a two-axle vehicle), as
    // can a state feedback's position gains; ω² is then the real part.
    let k = -lin.stiffness_block();
    let mut omega2: Vec<C64> = eigenvalues(&k)?;
    omega2.sort_by(|x, y| x.re.total_cmp(&y.re));
    if let Some(bad) = omega2
        .iter()
        .find(|l| l.re <= 0.0 || l.im.abs() > UNDAMPED_IMAGINARY_SHARE * l.re.abs())
    {
        return Err(LinearError::LinearAlgebra(format!(
            "M⁻¹K has the eigenvalue {bad}: the equilibrium is not a stable minimum"
        )));
    }
    let kc = k.map(|x| C64::new(x, 0.0));
    let real: Vec<C64> = omega2.iter().map(|l| C64::new(l.re, 0.0)).collect();
    let uvectors = eigenvectors(&kc, &real)?;
    let undamped = real
        .iter()
        .zip(&uvectors)
        .map(|(l, v)| {
            let shape = normalised_shape(v, dof);
            let (label, energy_share) = label(&shape, w);
            Mode {
                label,
                frequency_hz: l.re.sqrt() / (2.0 * PI),
                damping_ratio: 0.0,
                shape,
                energy_share,
            }
        })
        .collect();
    Ok(ModalAnalysis {
        damped,
        overdamped_decay_rates_1_s: overdamped,
        undamped,
        jacobian_step_convergence: lin.step_convergence,
    })
}

/// Modal assurance criterion of two real shapes: |a·b|² / (|a|² |b|²), 1 for the same shape.
pub fn mac(a: &[f64], b: &[f64]) -> f64 {
    let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let aa: f64 = a.iter().map(|x| x * x).sum();
    let bb: f64 = b.iter().map(|x| x * x).sum();
    ab * ab / (aa * bb)
}

/// Pair each mode of `a` with a distinct mode of `b`: greedily by the highest MAC, ties in
/// near-degenerate wheel clusters resolved by frequency order. Returns (index in a, index in b, MAC).
pub fn pair_modes(a: &[Mode], b: &[Mode]) -> Vec<(usize, usize, f64)> {
    let mut candidates: Vec<(usize, usize, f64)> = (0..a.len())
        .flat_map(|i| (0..b.len()).map(move |j| (i, j, 0.0)))
        .collect();
    for c in candidates.iter_mut() {
        c.2 = mac(&a[c.0].shape, &b[c.1].shape);
    }
    candidates.sort_by(|x, y| y.2.total_cmp(&x.2));
    let (mut used_a, mut used_b) = (vec![false; a.len()], vec![false; b.len()]);
    let mut pairs = Vec::new();
    for (i, j, m) in candidates {
        if !used_a[i] && !used_b[j] {
            used_a[i] = true;
            used_b[j] = true;
            pairs.push((i, j, m));
        }
    }
    pairs.sort_by_key(|p| p.0);
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two masses on springs, written as a linearisation: the eigenvalues are known in closed form.
    #[test]
    fn inverse_iteration_finds_the_eigenvectors_of_a_known_matrix() {
        let a = DMatrix::from_row_slice(3, 3, &[2.0, 1.0, 0.0, 1.0, 3.0, 1.0, 0.0, 1.0, 4.0]);
        let mut ev = eigenvalues(&a).unwrap();
        ev.sort_by(|x, y| x.re.total_cmp(&y.re));
        let ac = a.map(|x| C64::new(x, 0.0));
        for l in &ev {
            let v = eigenvector(&ac, *l, &[]).unwrap();
            let r = &ac * &v - &v * *l;
            assert!(r.norm() < 1e-9, "residual {} for {l}", r.norm());
        }
        // the trace is the sum of the eigenvalues
        let sum: f64 = ev.iter().map(|l| l.re).sum();
        assert!((sum - 9.0).abs() < 1e-12);
    }

    #[test]
    fn mac_is_one_for_parallel_and_zero_for_orthogonal_shapes() {
        assert!((mac(&[1.0, 2.0], &[-2.0, -4.0]) - 1.0).abs() < 1e-15);
        assert!(mac(&[1.0, 0.0], &[0.0, 3.0]).abs() < 1e-15);
    }

    #[test]
    fn labels_follow_the_energy() {
        let w = ModalInertia {
            layout: Layout::PAPER,
            weights: vec![1.0; 17],
        };
        let mut s = [0.0; 17];
        s[1] = 1.0;
        s[0] = 0.2;
        assert_eq!(label(&s, &w).0, "hull pitch");
        let mut s = [0.0; 17];
        s[3 + 9] = 1.0;
        assert_eq!(label(&s, &w).0, "wheel hop R3");
        let mut s = [0.0; 17];
        for k in 0..7 {
            s[3 + k] = 1.0;
            s[10 + k] = -1.0;
        }
        assert_eq!(
            label(&s, &w).0,
            "wheel group, left/right anti-phase, front to rear in phase"
        );
    }
}
