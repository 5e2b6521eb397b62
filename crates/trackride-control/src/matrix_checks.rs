//! Input checks shared by the solvers: emptiness, shape, finiteness, symmetry.

use crate::error::ControlError;
use nalgebra::DMatrix;

/// Relative asymmetry accepted in a matrix that must be symmetric (products such as `CᵀC`
/// computed in blocks differ from their transposes at rounding level).
pub(crate) const SYMMETRY_TOLERANCE: f64 = 1e-10;

pub(crate) fn finite(matrix: &'static str, m: &DMatrix<f64>) -> Result<(), ControlError> {
    if m.is_empty() {
        return Err(ControlError::Empty { matrix });
    }
    for c in 0..m.ncols() {
        for r in 0..m.nrows() {
            let value = m[(r, c)];
            if !value.is_finite() {
                return Err(ControlError::NonFinite {
                    matrix,
                    row: r,
                    col: c,
                    value,
                });
            }
        }
    }
    Ok(())
}

pub(crate) fn square(matrix: &'static str, m: &DMatrix<f64>) -> Result<(), ControlError> {
    finite(matrix, m)?;
    if !m.is_square() {
        return Err(ControlError::NotSquare {
            matrix,
            rows: m.nrows(),
            cols: m.ncols(),
        });
    }
    Ok(())
}

pub(crate) fn shape(
    matrix: &'static str,
    m: &DMatrix<f64>,
    expected: (usize, usize),
    against: &'static str,
) -> Result<(), ControlError> {
    if m.shape() != expected {
        return Err(ControlError::DimensionMismatch {
            matrix,
            rows: m.nrows(),
            cols: m.ncols(),
            expected_rows: expected.0,
            expected_cols: expected.1,
            against,
        });
    }
    Ok(())
}

/// Checks symmetry to [`SYMMETRY_TOLERANCE`] and returns the symmetric part `(M + Mᵀ)/2`.
pub(crate) fn symmetric(
    matrix: &'static str,
    m: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    square(matrix, m)?;
    let scale = m.amax();
    let asymmetry = (m - m.transpose()).amax();
    if asymmetry > SYMMETRY_TOLERANCE * scale {
        return Err(ControlError::NotSymmetric {
            matrix,
            asymmetry,
            scale,
        });
    }
    Ok(symmetric_part(m))
}

pub(crate) fn symmetric_part(m: &DMatrix<f64>) -> DMatrix<f64> {
    (m + m.transpose()) * 0.5
}
