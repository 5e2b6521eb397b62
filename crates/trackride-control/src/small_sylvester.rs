//! The Sylvester equation `A X + s X B = C` for the 1×1 and 2×2 diagonal blocks of a real
//! Schur form (`X` at most 2×2): the kernel of the block swaps in [`crate::schur`] and of the
//! Bartels-Stewart sweep in [`crate::lyapunov`]. Solved through its Kronecker form (at most
//! 4 unknowns) by Gaussian elimination with complete pivoting.
#![allow(clippy::needless_range_loop)] // index loops over several small blocks at once

/// A block of at most 2×2, stored row-major; only the leading `rows × cols` part is used.
pub(crate) type Block = [[f64; 2]; 2];

/// Solution of a small Sylvester equation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct SmallSolution {
    pub x: Block,
    /// A pivot was below `eps · max|coefficient|` and was raised to that level: the equation
    /// is singular to working precision (the two blocks share an eigenvalue, or `A` and `-B`
    /// do for the `+` sign), and `x` is only a bounded stand-in.
    pub perturbed: bool,
}

/// Solves `A X + s X B = C` with `A` `p×p`, `B` `q×q`, `C` and `X` `p×q`, `p, q ∈ {1, 2}`.
pub(crate) fn solve(a: &Block, p: usize, b: &Block, q: usize, s: f64, c: &Block) -> SmallSolution {
    debug_assert!((1..=2).contains(&p) && (1..=2).contains(&q));
    let n = p * q;
    // unknown X[r][k] at index r + p·k (column-major), one equation per entry (r, k) of C
    let mut m = [[0.0f64; 4]; 4];
    let mut rhs = [0.0f64; 4];
    for k in 0..q {
        for r in 0..p {
            let row = r + p * k;
            rhs[row] = c[r][k];
            // (A X)[r][k] = Σ_i A[r][i] X[i][k]
            for i in 0..p {
                m[row][i + p * k] += a[r][i];
            }
            // s (X B)[r][k] = s Σ_j X[r][j] B[j][k]
            for j in 0..q {
                m[row][r + p * j] += s * b[j][k];
            }
        }
    }
    let scale = m
        .iter()
        .take(n)
        .flat_map(|row| row.iter().take(n))
        .fold(0.0f64, |acc, v| acc.max(v.abs()));
    let floor = (f64::EPSILON * scale).max(f64::MIN_POSITIVE / f64::EPSILON);
    let mut perturbed = false;
    let mut col_of = [0usize, 1, 2, 3];
    for step in 0..n {
        // complete pivoting: the largest remaining entry
        let (mut pr, mut pc, mut best) = (step, step, -1.0);
        for (r, row) in m.iter().enumerate().take(n).skip(step) {
            for (c, v) in row.iter().enumerate().take(n).skip(step) {
                if v.abs() > best {
                    best = v.abs();
                    pr = r;
                    pc = c;
                }
            }
        }
        m.swap(step, pr);
        rhs.swap(step, pr);
        if pc != step {
            for row in m.iter_mut().take(n) {
                row.swap(step, pc);
            }
            col_of.swap(step, pc);
        }
        if m[step][step].abs() < floor {
            m[step][step] = if m[step][step] < 0.0 { -floor } else { floor };
            perturbed = true;
        }
        let pivot = m[step][step];
        for r in step + 1..n {
            let f = m[r][step] / pivot;
            if f != 0.0 {
                for c in step..n {
                    m[r][c] -= f * m[step][c];
                }
                rhs[r] -= f * rhs[step];
            }
        }
    }
    let mut y = [0.0f64; 4];
    for r in (0..n).rev() {
        let mut acc = rhs[r];
        for c in r + 1..n {
            acc -= m[r][c] * y[c];
        }
        y[r] = acc / m[r][r];
    }
    let mut x: Block = [[0.0; 2]; 2];
    for (pos, &unknown) in col_of.iter().enumerate().take(n) {
        x[unknown % p][unknown / p] = y[pos];
    }
    SmallSolution { x, perturbed }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn residual(a: &Block, p: usize, b: &Block, q: usize, s: f64, c: &Block, x: &Block) -> f64 {
        let mut worst = 0.0f64;
        for r in 0..p {
            for k in 0..q {
                let mut v = -c[r][k];
                for i in 0..p {
                    v += a[r][i] * x[i][k];
                }
                for j in 0..q {
                    v += s * x[r][j] * b[j][k];
                }
                worst = worst.max(v.abs());
            }
        }
        worst
    }

    #[test]
    fn every_block_shape_and_sign_is_solved_to_rounding() {
        let a: Block = [[-3.0, 7.5], [-0.4, -2.0]];
        let b: Block = [[1.5, -2.0], [4.0, 0.5]];
        let c: Block = [[0.3, -1.2], [2.2, 0.9]];
        for p in 1..=2 {
            for q in 1..=2 {
                for s in [1.0, -1.0] {
                    let sol = solve(&a, p, &b, q, s, &c);
                    assert!(!sol.perturbed);
                    let r = residual(&a, p, &b, q, s, &c, &sol.x);
                    assert!(r < 1e-14, "p {p} q {q} s {s}: residual {r}");
                }
            }
        }
    }

    #[test]
    fn a_shared_eigenvalue_is_reported_as_perturbed() {
        // A X - X B with A = B = 2: singular
        let a: Block = [[2.0, 0.0], [0.0, 0.0]];
        let sol = solve(&a, 1, &a, 1, -1.0, &[[1.0, 0.0], [0.0, 0.0]]);
        assert!(sol.perturbed);
        assert!(sol.x[0][0].is_finite());
    }
}
