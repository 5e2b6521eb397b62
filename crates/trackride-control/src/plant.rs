//! The linear plant `ẋ = A x + B u` that a regulator is designed for.

use crate::error::ControlError;
use crate::matrix_checks;
use nalgebra::DMatrix;

/// A linear time-invariant plant `ẋ = A x + B u`: `A` is `n×n`, `B` is `n×m`, all entries
/// finite. Units are the caller's (SI in trackride: states in m, rad, m/s, rad/s; inputs in N
/// or N·m); the weights of a [`crate::QuadraticCost`] must use the same ones.
#[derive(Debug, Clone, PartialEq)]
pub struct Plant {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
}

impl Plant {
    /// Checks the shapes (`A` square, `B` with as many rows as `A`) and the finiteness.
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>) -> Result<Plant, ControlError> {
        matrix_checks::square("A", &a)?;
        matrix_checks::finite("B", &b)?;
        if b.nrows() != a.nrows() {
            return Err(ControlError::DimensionMismatch {
                matrix: "B",
                rows: b.nrows(),
                cols: b.ncols(),
                expected_rows: a.nrows(),
                expected_cols: b.ncols(),
                against: "the states of A",
            });
        }
        Ok(Plant { a, b })
    }

    /// The state matrix `A` (`n×n`).
    pub fn a(&self) -> &DMatrix<f64> {
        &self.a
    }

    /// The input matrix `B` (`n×m`).
    pub fn b(&self) -> &DMatrix<f64> {
        &self.b
    }

    /// `n`, the number of states.
    pub fn states(&self) -> usize {
        self.a.nrows()
    }

    /// `m`, the number of inputs.
    pub fn inputs(&self) -> usize {
        self.b.ncols()
    }
}
