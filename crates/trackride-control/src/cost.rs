//! The quadratic cost `J = ∫₀^∞ (xᵀQx + uᵀRu + 2xᵀNu) dt` of a linear-quadratic regulator.

use crate::error::ControlError;
use crate::matrix_checks;
use nalgebra::DMatrix;

/// Relative tolerance on negative eigenvalues of a state weight that must be positive
/// semidefinite, in units of `eps · n` (weights built as `CᵀWC - …` carry rounding).
const SEMIDEFINITE_TOLERANCE: f64 = 1000.0;

/// A validated quadratic cost: `Q` (`n×n`) symmetric, `R` (`m×m`) symmetric positive definite,
/// the optional cross term `N` (`n×m`), and `Q - N R⁻¹ Nᵀ` positive semidefinite (which, with
/// `R > 0`, is the whole integrand `[x; u]ᵀ [Q N; Nᵀ R] [x; u]` being nonnegative).
///
/// Units: `Q` in cost per (state unit)², `R` per (input unit)², `N` per (state · input unit),
/// consistent with the [`crate::Plant`]; only their ratios matter to the gain.
#[derive(Debug, Clone, PartialEq)]
pub struct QuadraticCost {
    q: DMatrix<f64>,
    r: DMatrix<f64>,
    n: Option<DMatrix<f64>>,
    /// Lower Cholesky factor `L` of `R = L Lᵀ`.
    r_factor: DMatrix<f64>,
}

impl QuadraticCost {
    /// `xᵀQx + uᵀRu`.
    pub fn new(q: DMatrix<f64>, r: DMatrix<f64>) -> Result<QuadraticCost, ControlError> {
        QuadraticCost::build(q, r, None)
    }

    /// `xᵀQx + uᵀRu + 2xᵀNu`.
    pub fn with_cross_term(
        q: DMatrix<f64>,
        r: DMatrix<f64>,
        n: DMatrix<f64>,
    ) -> Result<QuadraticCost, ControlError> {
        QuadraticCost::build(q, r, Some(n))
    }

    fn build(
        q: DMatrix<f64>,
        r: DMatrix<f64>,
        n: Option<DMatrix<f64>>,
    ) -> Result<QuadraticCost, ControlError> {
        let q = matrix_checks::symmetric("Q", &q)?;
        let r = matrix_checks::symmetric("R", &r)?;
        let r_factor = r
            .clone()
            .cholesky()
            .ok_or(ControlError::InputWeightNotPositiveDefinite)?
            .l();
        if let Some(n) = &n {
            matrix_checks::finite("N", n)?;
            matrix_checks::shape("N", n, (q.nrows(), r.nrows()), "Q and R")?;
        }
        let cost = QuadraticCost { q, r, n, r_factor };
        let (q_net, which) = match &cost.n {
            None => (cost.q.clone(), "Q"),
            Some(_) => {
                let y = cost.l_inverse_times(&cost.n_transpose());
                (&cost.q - y.transpose() * y, "Q - N R⁻¹ Nᵀ")
            }
        };
        let eig = q_net.symmetric_eigenvalues();
        let min = eig.min();
        let max = eig.max();
        let scale = cost.q.norm().max(max.abs());
        let limit = SEMIDEFINITE_TOLERANCE * f64::EPSILON * cost.q.nrows() as f64 * scale;
        if min < -limit {
            return Err(ControlError::StateWeightNotPositiveSemidefinite {
                which,
                min_eigenvalue: min,
                max_eigenvalue: max,
            });
        }
        Ok(cost)
    }

    /// The state weight `Q` (`n×n`, symmetric).
    pub fn q(&self) -> &DMatrix<f64> {
        &self.q
    }

    /// The input weight `R` (`m×m`, symmetric positive definite).
    pub fn r(&self) -> &DMatrix<f64> {
        &self.r
    }

    /// The cross weight `N` (`n×m`), if any.
    pub fn n(&self) -> Option<&DMatrix<f64>> {
        self.n.as_ref()
    }

    /// `n`, the number of states weighted.
    pub fn states(&self) -> usize {
        self.q.nrows()
    }

    /// `m`, the number of inputs weighted.
    pub fn inputs(&self) -> usize {
        self.r.nrows()
    }

    /// `Nᵀ` (`m×n`), zero without a cross term.
    pub(crate) fn n_transpose(&self) -> DMatrix<f64> {
        match &self.n {
            Some(n) => n.transpose(),
            None => DMatrix::zeros(self.inputs(), self.states()),
        }
    }

    /// `L⁻¹ M` for `M` with `m` rows (`R = L Lᵀ`).
    pub(crate) fn l_inverse_times(&self, m: &DMatrix<f64>) -> DMatrix<f64> {
        self.r_factor
            .solve_lower_triangular(m)
            .expect("the Cholesky factor of a positive definite matrix is invertible")
    }

    /// `R⁻¹ M` for `M` with `m` rows.
    pub(crate) fn r_inverse_times(&self, m: &DMatrix<f64>) -> DMatrix<f64> {
        let y = self.l_inverse_times(m);
        self.r_factor
            .tr_solve_lower_triangular(&y)
            .expect("the Cholesky factor of a positive definite matrix is invertible")
    }
}
