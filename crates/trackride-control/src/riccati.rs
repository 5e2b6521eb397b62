//! The continuous algebraic Riccati equation `AᵀX + XA - XGX + Q = 0` (G, Q symmetric
//! positive semidefinite) by Laub's Schur method, with a symplectic balancing before.
//!
//! 1. Balancing: a diagonal state scaling `x = S x̂` by powers of 2 (exact), taken from a
//!    Parlett-Reinsch balancing of the Hamiltonian and made symplectic, `diag(S⁻¹, S)`, so
//!    that the scaled matrix is still Hamiltonian. Matters when the states mix units and
//!    time scales (hull modes near 1 Hz and wheel hop near 20 Hz, m beside rad/s).
//! 2. `H = [A -G; -Q -Aᵀ]` in real Schur form, reordered so that its `n` eigenvalues of
//!    negative real part come first: their invariant subspace `[U₁₁; U₂₁]` gives
//!    `X = U₂₁ U₁₁⁻¹`. Checks: exactly `n` stable eigenvalues (else some are on the
//!    imaginary axis), `U₁₁ᵀU₂₁` symmetric (the subspace is Lagrangian, else eigenvalues are
//!    too close to the axis to be separated), `U₁₁` invertible (else `(A, B)` is not
//!    stabilisable).
//!
//! Newton-Kleinman refinement follows in [`crate::lqr`], on the equation in its original
//! form with the cross term: there the residual is formed without the cancellations that
//! removing the cross term brings (`Q - NR⁻¹Nᵀ`, `A - BR⁻¹Nᵀ`), and it reaches rounding level
//! where refining this form stalls.
//!
//! Written here rather than taken from a crate: the Rust CARE solvers found (2026) either
//! iterate without a stable-subspace method, work from eigenvectors rather than Schur
//! vectors, or bring another linear-algebra stack; none offers an ordered real Schur form.

use crate::error::{ControlError, NoSolutionReason};
use crate::matrix_checks;
use crate::schur::RealSchur;
use nalgebra::{DMatrix, DVector, linalg::balancing};

/// `U₁₁` counts as singular below this smallest singular value, in units of `eps · n`.
const SINGULAR_BASIS: f64 = 100.0;
/// Accepted relative asymmetry of `U₁₁ᵀU₂₁` (the threshold of SciPy's check).
const LAGRANGIAN_ASYMMETRY: f64 = 0.1;

/// Solves `AᵀX + XA - XGX + Q = 0` for the stabilising `X` (`A - GX` stable), unrefined.
/// Inputs are checked by the caller: `a`, `g`, `q` `n×n`, finite, `g` and `q` symmetric.
pub(crate) fn solve(
    a: &DMatrix<f64>,
    g: &DMatrix<f64>,
    q: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    let n = a.nrows();
    let s = symplectic_scaling(a, g, q);
    let a_s = DMatrix::from_fn(n, n, |i, j| a[(i, j)] * s[j] / s[i]);
    let g_s = DMatrix::from_fn(n, n, |i, j| g[(i, j)] / (s[i] * s[j]));
    let q_s = DMatrix::from_fn(n, n, |i, j| q[(i, j)] * s[i] * s[j]);

    let mut h = DMatrix::<f64>::zeros(2 * n, 2 * n);
    h.view_mut((0, 0), (n, n)).copy_from(&a_s);
    h.view_mut((0, n), (n, n)).copy_from(&(-&g_s));
    h.view_mut((n, 0), (n, n)).copy_from(&(-&q_s));
    h.view_mut((n, n), (n, n)).copy_from(&(-a_s.transpose()));
    let schur_error = |reason| ControlError::Schur {
        matrix: "the Hamiltonian matrix",
        reason,
    };
    let mut schur = RealSchur::new(&h).map_err(schur_error)?;
    let stable = schur.reorder_stable_first().map_err(schur_error)?;
    schur.check_against(&h).map_err(schur_error)?;
    if stable != n {
        return Err(ControlError::NoStabilisingSolution(
            NoSolutionReason::ImaginaryAxis { stable, states: n },
        ));
    }
    let u11 = schur.z.view((0, 0), (n, n)).into_owned();
    let u21 = schur.z.view((n, 0), (n, n)).into_owned();

    let lagrange = u11.transpose() * &u21;
    let asymmetry = (&lagrange - lagrange.transpose()).lp_norm(1);
    let size = lagrange.lp_norm(1);
    if asymmetry > (LAGRANGIAN_ASYMMETRY * size).max(1000.0 * f64::EPSILON) {
        return Err(ControlError::NoStabilisingSolution(
            NoSolutionReason::NearImaginaryAxis {
                asymmetry: asymmetry / size.max(f64::MIN_POSITIVE),
            },
        ));
    }
    let sigma_min = u11.singular_values().min();
    if sigma_min.is_nan() || sigma_min <= SINGULAR_BASIS * f64::EPSILON * n as f64 {
        return Err(ControlError::NoStabilisingSolution(
            NoSolutionReason::Unstabilisable { sigma_min },
        ));
    }
    // X U₁₁ = U₂₁  ⇔  U₁₁ᵀ Xᵀ = U₂₁ᵀ
    let xt =
        u11.transpose()
            .lu()
            .solve(&u21.transpose())
            .ok_or(ControlError::NoStabilisingSolution(
                NoSolutionReason::Unstabilisable { sigma_min },
            ))?;
    let x = matrix_checks::symmetric_part(&xt);
    Ok(DMatrix::from_fn(n, n, |i, j| x[(i, j)] / (s[i] * s[j])))
}

/// Powers of 2, `s_i`, for the state scaling `x = S x̂`: the geometric mean of the
/// Parlett-Reinsch factors of the Hamiltonian's rows `i` and `n + i` (the second inverted),
/// which keeps `diag(S⁻¹, S) H diag(S, S⁻¹)` Hamiltonian.
fn symplectic_scaling(a: &DMatrix<f64>, g: &DMatrix<f64>, q: &DMatrix<f64>) -> DVector<f64> {
    let n = a.nrows();
    let mut m = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        for j in 0..n {
            if i != j {
                m[(i, j)] = a[(i, j)].abs();
                m[(n + j, n + i)] = a[(i, j)].abs();
            }
            m[(i, n + j)] = g[(i, j)].abs();
            m[(n + i, j)] = q[(i, j)].abs();
        }
    }
    // balanced = D⁻¹ M D; we want D ≈ diag(s, 1/s)
    let d = balancing::balance_parlett_reinsch(&mut m);
    DVector::from_fn(n, |i, _| {
        let e = 0.5 * (d[i].log2() - d[n + i].log2());
        if e.is_finite() {
            (e.round().clamp(-500.0, 500.0)).exp2()
        } else {
            1.0
        }
    })
}
