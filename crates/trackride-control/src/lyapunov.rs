//! The continuous Lyapunov equation `AᵀX + XA + Q = 0` (Q symmetric) by the Bartels-Stewart
//! method: with `A = U S Uᵀ` in real Schur form it becomes `SᵀY + YS + UᵀQU = 0` for
//! `Y = UᵀXU`, solved block by block (1×1 and 2×2 diagonal blocks of S) in O(n³).
//!
//! For a stable `A` the solution is `X = ∫₀^∞ e^{Aᵀt} Q e^{At} dt`: the cost matrix of a
//! closed loop (and the Newton correction of the Riccati solver).
#![allow(clippy::needless_range_loop)] // index loops over several small blocks at once

use crate::error::ControlError;
use crate::matrix_checks;
use crate::schur::RealSchur;
use crate::small_sylvester::{self, Block};
use nalgebra::DMatrix;

/// Solves `AᵀX + XA + Q = 0` for the symmetric `X`. `A` square, `Q` symmetric of the same
/// size, all entries finite. Unique when no two eigenvalues of `A` add up to zero (in
/// particular when `A` is stable); otherwise [`ControlError::LyapunovSingular`].
pub fn solve_continuous_lyapunov(
    a: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    matrix_checks::square("A", a)?;
    let q = matrix_checks::symmetric("Q", q)?;
    matrix_checks::shape("Q", &q, a.shape(), "A")?;
    let schur = RealSchur::new(a).map_err(|reason| ControlError::Schur {
        matrix: "A",
        reason,
    })?;
    solve_with_schur(&schur, &q)
}

/// The same, with the real Schur form of `A` given (`q` symmetric).
pub(crate) fn solve_with_schur(
    s: &RealSchur,
    q: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    let n = s.dim();
    let (t, u) = (&s.t, &s.z);
    let c = u.transpose() * q * u;
    let mut blocks = Vec::with_capacity(n);
    let mut k = 0;
    while k < n {
        let size = s.block_size(k);
        blocks.push((k, size));
        k += size;
    }
    let mut y = DMatrix::<f64>::zeros(n, n);
    for (bi, &(i0, p)) in blocks.iter().enumerate() {
        let mut a_blk: Block = [[0.0; 2]; 2];
        for r in 0..p {
            for cc in 0..p {
                a_blk[r][cc] = t[(i0 + cc, i0 + r)]; // S_iiᵀ
            }
        }
        for &(j0, qs) in &blocks[bi..] {
            let mut b_blk: Block = [[0.0; 2]; 2];
            let mut rhs: Block = [[0.0; 2]; 2];
            for r in 0..qs {
                for cc in 0..qs {
                    b_blk[r][cc] = t[(j0 + r, j0 + cc)];
                }
            }
            for r in 0..p {
                for cc in 0..qs {
                    let (ii, jj) = (i0 + r, j0 + cc);
                    let mut v = -c[(ii, jj)];
                    for k in 0..i0 {
                        v -= t[(k, ii)] * y[(k, jj)];
                    }
                    for k in 0..j0 {
                        v -= y[(ii, k)] * t[(k, jj)];
                    }
                    rhs[r][cc] = v;
                }
            }
            let sol = small_sylvester::solve(&a_blk, p, &b_blk, qs, 1.0, &rhs);
            if sol.perturbed {
                return Err(ControlError::LyapunovSingular);
            }
            for r in 0..p {
                for cc in 0..qs {
                    y[(i0 + r, j0 + cc)] = sol.x[r][cc];
                    y[(j0 + cc, i0 + r)] = sol.x[r][cc];
                }
            }
        }
    }
    let x = u * y * u.transpose();
    Ok(matrix_checks::symmetric_part(&x))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_scalar_equation_has_the_closed_form() {
        // 2 a x + q = 0
        let x = solve_continuous_lyapunov(
            &DMatrix::from_element(1, 1, -3.0),
            &DMatrix::from_element(1, 1, 2.0),
        )
        .unwrap();
        assert!((x[(0, 0)] - 1.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn a_damped_oscillator_matches_the_closed_form() {
        // A = [0 1; -ω² -2ζω], Q = diag(q1, q2): entry by entry, AᵀX + XA + Q = 0 gives
        // x12 = q1/(2ω²), x22 = (q1 + ω² q2)/(4ζω³), x11 = ω² x22 + ζ q1/ω
        let (w, z, q1, q2) = (6.0, 0.2, 3.0, 0.5);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let q = DMatrix::from_row_slice(2, 2, &[q1, 0.0, 0.0, q2]);
        let x = solve_continuous_lyapunov(&a, &q).unwrap();
        let x12 = q1 / (2.0 * w * w);
        let x22 = (q1 + w * w * q2) / (4.0 * z * w * w * w);
        let x11 = w * w * x22 + z * q1 / w;
        for (got, want) in [
            (x[(0, 0)], x11),
            (x[(0, 1)], x12),
            (x[(1, 0)], x12),
            (x[(1, 1)], x22),
        ] {
            assert!((got - want).abs() < 1e-13 * want.abs(), "{got} vs {want}");
        }
    }

    #[test]
    fn a_singular_equation_is_refused() {
        // eigenvalues ±1 add up to zero
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 0.0, 0.0, -1.0]);
        let q = DMatrix::identity(2, 2);
        assert_eq!(
            solve_continuous_lyapunov(&a, &q),
            Err(ControlError::LyapunovSingular)
        );
    }
}
