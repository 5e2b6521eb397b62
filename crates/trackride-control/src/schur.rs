//! Real Schur form `M = Z T Zᵀ` (T quasi-upper-triangular: 1×1 blocks for real eigenvalues,
//! 2×2 blocks for complex pairs; Z orthogonal) with the eigenvalues of negative real part
//! moved to the leading block.
//!
//! The decomposition itself is nalgebra's Francis double-shift QR, checked here (quasi-
//! triangular shape, backward error, orthogonality) since it has no exceptional shifts. 2×2
//! blocks with real eigenvalues are split. The reordering swaps adjacent blocks directly
//! (Bai & Demmel, Linear Algebra Appl. 186, 1993): a small Sylvester equation gives the
//! invariant subspace of the lower block, its QR factor the orthogonal similarity, and the swap
//! is accepted only if the block that must vanish is at rounding level.
#![allow(clippy::needless_range_loop)] // index loops over several small blocks at once

use crate::error::SchurError;
use crate::small_sylvester::{self, Block};
use nalgebra::{Complex, DMatrix, linalg::Schur};

/// Backward-error tolerance of a decomposition, in units of `eps · dim`.
const BACKWARD_TOLERANCE: f64 = 100.0;
/// A swap is accepted when the block it must zero is below this many `eps · max|block|`.
const SWAP_TOLERANCE: f64 = 100.0;

/// `M = Z T Zᵀ`, T quasi-upper-triangular with exact zeros between its diagonal blocks.
#[derive(Debug, Clone)]
pub(crate) struct RealSchur {
    pub t: DMatrix<f64>,
    pub z: DMatrix<f64>,
}

impl RealSchur {
    /// The real Schur form of the square matrix `m` (finite entries).
    pub fn new(m: &DMatrix<f64>) -> Result<RealSchur, SchurError> {
        let dim = m.nrows();
        debug_assert!(m.is_square());
        let decomposition = Schur::try_new(m.clone(), f64::EPSILON, 100 * dim.max(1))
            .ok_or(SchurError::NoConvergence { dim })?;
        let (z, mut t) = decomposition.unpack();
        for j in 0..dim {
            for i in j + 2..dim {
                t[(i, j)] = 0.0;
            }
        }
        for k in 0..dim.saturating_sub(2) {
            if t[(k + 1, k)] != 0.0 && t[(k + 2, k + 1)] != 0.0 {
                return Err(SchurError::NotQuasiTriangular { row: k + 2 });
            }
        }
        let mut s = RealSchur { t, z };
        let mut k = 0;
        while k + 1 < dim {
            if s.t[(k + 1, k)] != 0.0 {
                s.split_real_pair(k);
                k += 2;
            } else {
                k += 1;
            }
        }
        s.check_against(m)?;
        Ok(s)
    }

    pub fn dim(&self) -> usize {
        self.t.nrows()
    }

    /// Size (1 or 2) of the diagonal block starting at row `k`.
    pub fn block_size(&self, k: usize) -> usize {
        if k + 1 < self.dim() && self.t[(k + 1, k)] != 0.0 {
            2
        } else {
            1
        }
    }

    /// Real part of the eigenvalue(s) of the block at `k`.
    fn real_part(&self, k: usize, size: usize) -> f64 {
        if size == 1 {
            self.t[(k, k)]
        } else {
            0.5 * (self.t[(k, k)] + self.t[(k + 1, k + 1)])
        }
    }

    /// Eigenvalues in the order of the diagonal blocks; a complex pair as (re + i·im, re - i·im).
    pub fn eigenvalues(&self) -> Vec<Complex<f64>> {
        let mut out = Vec::with_capacity(self.dim());
        let mut k = 0;
        while k < self.dim() {
            if self.block_size(k) == 1 {
                out.push(Complex::new(self.t[(k, k)], 0.0));
                k += 1;
            } else {
                let (a, b) = (self.t[(k, k)], self.t[(k, k + 1)]);
                let (c, d) = (self.t[(k + 1, k)], self.t[(k + 1, k + 1)]);
                let p = 0.5 * (a - d);
                let im = (-(p * p + b * c)).max(0.0).sqrt();
                let re = 0.5 * (a + d);
                out.push(Complex::new(re, im));
                out.push(Complex::new(re, -im));
                k += 2;
            }
        }
        out
    }

    /// Reorders the form so that every eigenvalue with negative real part comes first; returns
    /// how many rows the leading (stable) block has. Blocks keep their relative order.
    pub fn reorder_stable_first(&mut self) -> Result<usize, SchurError> {
        let dim = self.dim();
        let mut placed = 0;
        let mut k = 0;
        while k < dim {
            let size = self.block_size(k);
            if self.real_part(k, size) >= 0.0 {
                k += size;
                continue;
            }
            let (mut here, mut size) = (k, size);
            while here > placed {
                let before = if here >= placed + 2 && self.t[(here - 1, here - 2)] != 0.0 {
                    2
                } else {
                    1
                };
                let start = here - before;
                self.swap(start, before, size)?;
                here = start;
                size = self.block_size(here);
            }
            placed += size;
            // a block that split while moving leaves its other half behind: look again
            k = placed;
        }
        Ok(placed)
    }

    /// Swaps the adjacent blocks at `j` (size `p`) and `j + p` (size `q`).
    fn swap(&mut self, j: usize, p: usize, q: usize) -> Result<(), SchurError> {
        let m = p + q;
        let mut a11: Block = [[0.0; 2]; 2];
        let mut a12: Block = [[0.0; 2]; 2];
        let mut a22: Block = [[0.0; 2]; 2];
        let mut block_max = 0.0f64;
        for r in 0..m {
            for c in 0..m {
                block_max = block_max.max(self.t[(j + r, j + c)].abs());
            }
        }
        for r in 0..p {
            for c in 0..p {
                a11[r][c] = self.t[(j + r, j + c)];
            }
            for c in 0..q {
                a12[r][c] = -self.t[(j + r, j + p + c)];
            }
        }
        for r in 0..q {
            for c in 0..q {
                a22[r][c] = self.t[(j + p + r, j + p + c)];
            }
        }
        // A11 X - X A22 = -A12: the columns of [X; I] span the invariant subspace of A22
        let sol = small_sylvester::solve(&a11, p, &a22, q, -1.0, &a12);
        let finite = sol.x.iter().flatten().all(|v| v.is_finite());
        if sol.perturbed || !finite {
            return Err(SchurError::SwapRejected { row: j });
        }
        let mut w = [[0.0f64; 2]; 4];
        for r in 0..p {
            w[r][..q].copy_from_slice(&sol.x[r][..q]);
        }
        for c in 0..q {
            w[p + c][c] = 1.0;
        }
        let qm = householder_q(&mut w, m, q);
        self.apply_similarity(j, m, &qm);
        // the block below the new leading one must vanish
        let limit = SWAP_TOLERANCE * f64::EPSILON * block_max;
        for r in q..m {
            for c in 0..q {
                let v = self.t[(j + r, j + c)];
                if v.is_nan() || v.abs() > limit {
                    return Err(SchurError::SwapRejected { row: j });
                }
                self.t[(j + r, j + c)] = 0.0;
            }
        }
        if q == 2 {
            self.split_real_pair(j);
        }
        if p == 2 {
            self.split_real_pair(j + q);
        }
        Ok(())
    }

    /// `T ← Qᵀ T Q`, `Z ← Z Q` with `Q` acting on rows/columns `j .. j + m`.
    fn apply_similarity(&mut self, j: usize, m: usize, qm: &[[f64; 4]; 4]) {
        let dim = self.dim();
        let mut x = [0.0f64; 4];
        for col in j..dim {
            for (r, v) in x.iter_mut().enumerate().take(m) {
                *v = self.t[(j + r, col)];
            }
            for r in 0..m {
                let mut acc = 0.0;
                for (i, v) in x.iter().enumerate().take(m) {
                    acc += qm[i][r] * v;
                }
                self.t[(j + r, col)] = acc;
            }
        }
        let rows_t = (j + m).min(dim);
        for (mat, rows) in [(&mut self.t, rows_t), (&mut self.z, dim)] {
            for row in 0..rows {
                for (c, v) in x.iter_mut().enumerate().take(m) {
                    *v = mat[(row, j + c)];
                }
                for c in 0..m {
                    let mut acc = 0.0;
                    for (i, v) in x.iter().enumerate().take(m) {
                        acc += v * qm[i][c];
                    }
                    mat[(row, j + c)] = acc;
                }
            }
        }
    }

    /// A 2×2 block at `k` with real eigenvalues becomes upper triangular (by one rotation);
    /// a complex pair is left as it is.
    fn split_real_pair(&mut self, k: usize) {
        let (a, b) = (self.t[(k, k)], self.t[(k, k + 1)]);
        let (c, d) = (self.t[(k + 1, k)], self.t[(k + 1, k + 1)]);
        if c == 0.0 {
            return;
        }
        let p = 0.5 * (a - d);
        let disc = p * p + b * c;
        if disc < 0.0 {
            return;
        }
        let root = disc.sqrt();
        let lambda = d + p + if p >= 0.0 { root } else { -root };
        // an eigenvector for `lambda`, from whichever row is better conditioned
        let (v1, v2) = ((b, lambda - a), (lambda - d, c));
        let (x, y) = if v1.0.hypot(v1.1) >= v2.0.hypot(v2.1) {
            v1
        } else {
            v2
        };
        let norm = x.hypot(y);
        let (cs, sn) = (x / norm, y / norm);
        let mut rot = [[0.0f64; 4]; 4];
        rot[0][0] = cs;
        rot[0][1] = -sn;
        rot[1][0] = sn;
        rot[1][1] = cs;
        self.apply_similarity(k, 2, &rot);
        self.t[(k + 1, k)] = 0.0;
    }

    /// Checks `‖Z T Zᵀ - M‖ ≤ tol ‖M‖` and `‖ZᵀZ - I‖ ≤ tol` (Frobenius).
    pub fn check_against(&self, m: &DMatrix<f64>) -> Result<(), SchurError> {
        let dim = self.dim();
        let tol = BACKWARD_TOLERANCE * f64::EPSILON * dim.max(1) as f64;
        let rebuilt = &self.z * &self.t * self.z.transpose();
        let scale = m.norm().max(f64::MIN_POSITIVE);
        let backward = (rebuilt - m).norm() / scale;
        let orthogonality = (self.z.transpose() * &self.z - DMatrix::identity(dim, dim)).norm();
        let all_finite = self.t.iter().chain(self.z.iter()).all(|v| v.is_finite());
        if !all_finite || backward.is_nan() || backward > tol || orthogonality > tol {
            return Err(SchurError::Inaccurate {
                backward_error: backward,
                orthogonality_error: orthogonality,
            });
        }
        Ok(())
    }
}

/// Orthogonal `Q` (m×m, m ≤ 4) whose first `q` columns span the columns of the `m×q` matrix
/// `w` (Householder QR; `w` is overwritten).
fn householder_q(w: &mut [[f64; 2]; 4], m: usize, q: usize) -> [[f64; 4]; 4] {
    let mut qm = [[0.0f64; 4]; 4];
    for (i, row) in qm.iter_mut().enumerate() {
        row[i] = 1.0;
    }
    for c in 0..q {
        let alpha = (c..m).map(|r| w[r][c] * w[r][c]).sum::<f64>().sqrt();
        if alpha == 0.0 {
            continue;
        }
        let beta = if w[c][c] > 0.0 { -alpha } else { alpha };
        let mut v = [0.0f64; 4];
        for r in c..m {
            v[r] = w[r][c];
        }
        v[c] -= beta;
        let vv: f64 = (c..m).map(|r| v[r] * v[r]).sum();
        if vv == 0.0 {
            continue;
        }
        // w ← H w for the remaining columns, H = I - 2 v vᵀ / vᵀv
        for cc in c..q {
            let dot: f64 = (c..m).map(|r| v[r] * w[r][cc]).sum();
            let f = 2.0 * dot / vv;
            for r in c..m {
                w[r][cc] -= f * v[r];
            }
        }
        // Q ← Q H
        for row in qm.iter_mut().take(m) {
            let dot: f64 = (c..m).map(|r| row[r] * v[r]).sum();
            let f = 2.0 * dot / vv;
            for r in c..m {
                row[r] -= f * v[r];
            }
        }
    }
    qm
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic pseudo-random matrix (splitmix64 → uniform in [-1, 1)).
    fn matrix(dim: usize, seed: u64) -> DMatrix<f64> {
        let mut state = seed;
        DMatrix::from_fn(dim, dim, |_, _| {
            state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
            let mut z = state;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
            z ^= z >> 31;
            (z >> 11) as f64 / (1u64 << 52) as f64 - 1.0
        })
    }

    #[test]
    fn reordering_puts_the_stable_eigenvalues_first_and_keeps_the_similarity() {
        for (dim, seed) in [(2, 1), (3, 2), (7, 3), (16, 4), (41, 5), (80, 6)] {
            let m = matrix(dim, seed);
            let mut s = RealSchur::new(&m).unwrap();
            let mut before: Vec<_> = s.eigenvalues();
            let stable = s.reorder_stable_first().unwrap();
            s.check_against(&m).unwrap();
            let after = s.eigenvalues();
            let expected = before.iter().filter(|l| l.re < 0.0).count();
            assert_eq!(stable, expected, "dim {dim}");
            assert!(after[..stable].iter().all(|l| l.re < 0.0));
            assert!(after[stable..].iter().all(|l| l.re >= 0.0));
            // the same spectrum, as a multiset
            let key = |l: &Complex<f64>| (l.re, l.im);
            before.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
            let mut sorted = after.clone();
            sorted.sort_by(|x, y| key(x).partial_cmp(&key(y)).unwrap());
            for (x, y) in before.iter().zip(&sorted) {
                assert!((x - y).norm() < 1e-10 * (1.0 + x.norm()), "{x} vs {y}");
            }
            // quasi-triangular: nothing below the subdiagonal, no two adjacent 2×2 blocks
            for j in 0..dim {
                for i in j + 2..dim {
                    assert_eq!(s.t[(i, j)], 0.0);
                }
            }
        }
    }

    #[test]
    fn a_real_pair_in_one_block_is_split() {
        // eigenvalues 3 and -1, not triangular
        let m = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 1.0]);
        let mut s = RealSchur::new(&m).unwrap();
        assert_eq!(s.block_size(0), 1);
        assert_eq!(s.reorder_stable_first().unwrap(), 1);
        assert!((s.t[(0, 0)] + 1.0).abs() < 1e-14);
        assert!((s.t[(1, 1)] - 3.0).abs() < 1e-14);
        s.check_against(&m).unwrap();
    }
}
