//! Everything that can go wrong in this crate, with the matrix and the reason named.

/// Why a real Schur decomposition or its reordering failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SchurError {
    #[error("the QR iteration did not converge on the {dim}×{dim} matrix")]
    NoConvergence { dim: usize },
    #[error("the QR iteration left two adjacent subdiagonal entries at row {row}")]
    NotQuasiTriangular { row: usize },
    #[error(
        "the decomposition is inaccurate: backward error {backward_error:e}, \
         orthogonality error {orthogonality_error:e}"
    )]
    Inaccurate {
        backward_error: f64,
        orthogonality_error: f64,
    },
    #[error(
        "swapping the diagonal blocks at row {row} is ill-conditioned \
         (their eigenvalues are too close)"
    )]
    SwapRejected { row: usize },
}

/// Why the Riccati equation has no stabilising solution that can be computed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NoSolutionReason {
    #[error(
        "the Hamiltonian matrix has {stable} eigenvalues with negative real part, not {states}: \
         eigenvalues lie on the imaginary axis (a mode on the axis is uncontrollable, or not \
         seen by the weight Q)"
    )]
    ImaginaryAxis { stable: usize, states: usize },
    #[error(
        "the computed stable subspace is not Lagrangian (relative asymmetry {asymmetry:e}): \
         Hamiltonian eigenvalues lie too close to the imaginary axis"
    )]
    NearImaginaryAxis { asymmetry: f64 },
    #[error(
        "the pair (A, B) is not stabilisable: an unstable mode is not reached by the inputs \
         (smallest singular value of the subspace's upper block {sigma_min:e})"
    )]
    Unstabilisable { sigma_min: f64 },
    #[error(
        "the closed loop A - B K has the eigenvalue {re:e} {im:+e}i, not in the open left half-plane"
    )]
    ClosedLoopUnstable { re: f64, im: f64 },
    #[error("the solution leaves a residual of {relative_residual:e} of the equation's terms")]
    Inaccurate { relative_residual: f64 },
}

/// Errors of the Riccati, Lyapunov and LQR solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ControlError {
    #[error("{matrix} is empty: it needs at least one row and one column")]
    Empty { matrix: &'static str },
    #[error("{matrix} must be square, got {rows}×{cols}")]
    NotSquare {
        matrix: &'static str,
        rows: usize,
        cols: usize,
    },
    #[error(
        "{matrix} must be {expected_rows}×{expected_cols} to match {against}, got {rows}×{cols}"
    )]
    DimensionMismatch {
        matrix: &'static str,
        rows: usize,
        cols: usize,
        expected_rows: usize,
        expected_cols: usize,
        against: &'static str,
    },
    #[error("{matrix}[{row}, {col}] is {value}: every entry must be finite")]
    NonFinite {
        matrix: &'static str,
        row: usize,
        col: usize,
        value: f64,
    },
    #[error(
        "{matrix} is not symmetric: entries differ from their transposes by up to {asymmetry:e} \
         against a largest entry of {scale:e}"
    )]
    NotSymmetric {
        matrix: &'static str,
        asymmetry: f64,
        scale: f64,
    },
    #[error("the input weight R is not positive definite (its Cholesky factorisation fails)")]
    InputWeightNotPositiveDefinite,
    #[error(
        "the state weight {which} is not positive semidefinite: smallest eigenvalue \
         {min_eigenvalue:e} against a largest of {max_eigenvalue:e}"
    )]
    StateWeightNotPositiveSemidefinite {
        which: &'static str,
        min_eigenvalue: f64,
        max_eigenvalue: f64,
    },
    #[error("no stabilising solution of the Riccati equation: {0}")]
    NoStabilisingSolution(NoSolutionReason),
    #[error("the real Schur decomposition of {matrix} failed: {reason}")]
    Schur {
        matrix: &'static str,
        reason: SchurError,
    },
    #[error(
        "the Lyapunov equation is singular: its matrix has eigenvalues λ, μ with λ + μ = 0 to working precision"
    )]
    LyapunovSingular,
    #[error("the gain does not stabilise the plant: A - B K has the eigenvalue {re:e} {im:+e}i")]
    GainNotStabilising { re: f64, im: f64 },
}
