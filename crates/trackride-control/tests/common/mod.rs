//! Seeded test systems and independent checks for the Riccati tests.
#![allow(dead_code)]

use nalgebra::{Complex, DMatrix};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};
use trackride_control::{Plant, QuadraticCost};

/// Seeded normal and uniform deviates (Box-Muller on ChaCha8).
pub struct Deviates(ChaCha8Rng);

impl Deviates {
    pub fn new(seed: u64) -> Deviates {
        Deviates(ChaCha8Rng::seed_from_u64(seed))
    }
    /// Uniform in (0, 1).
    pub fn uniform(&mut self) -> f64 {
        ((self.0.next_u64() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }
    pub fn normal(&mut self) -> f64 {
        let (u, v) = (self.uniform(), self.uniform());
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }
    /// Log-uniform in [lo, hi].
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.uniform()).exp()
    }
    pub fn matrix(&mut self, rows: usize, cols: usize) -> DMatrix<f64> {
        DMatrix::from_fn(rows, cols, |_, _| self.normal())
    }
    pub fn orthogonal(&mut self, n: usize) -> DMatrix<f64> {
        self.matrix(n, n).qr().q()
    }
}

/// A test problem: plant and cost.
pub struct Problem {
    pub name: String,
    pub plant: Plant,
    pub cost: QuadraticCost,
}

/// A lightly damped mechanical system in `dof` coordinates, states `[q (m), q' (m/s)]`:
/// unit masses, modes log-uniform between 0.5 and 25 Hz (hull modes to wheel hop), damping
/// ratios 0.02-0.3, one mode made unstable (negative stiffness), `m` force inputs; weights
/// spread over six decades (displacements weighted far above velocities, as mixed units do).
pub fn mechanical(seed: u64, dof: usize, m: usize) -> Problem {
    let mut d = Deviates::new(seed);
    let v = d.orthogonal(dof);
    let omega: Vec<f64> = (0..dof)
        .map(|_| std::f64::consts::TAU * d.log_uniform(0.5, 25.0))
        .collect();
    let zeta: Vec<f64> = (0..dof).map(|_| d.log_uniform(0.02, 0.3)).collect();
    let mut k_diag: Vec<f64> = omega.iter().map(|w| w * w).collect();
    k_diag[0] = -k_diag[0]; // an unstable mode: the regulator must stabilise it
    let c_diag: Vec<f64> = omega.iter().zip(&zeta).map(|(w, z)| 2.0 * z * w).collect();
    let stiffness = &v * DMatrix::from_diagonal(&k_diag.into()) * v.transpose();
    let damping = &v * DMatrix::from_diagonal(&c_diag.into()) * v.transpose();
    let n = 2 * dof;
    let mut a = DMatrix::zeros(n, n);
    a.view_mut((0, dof), (dof, dof)).fill_with_identity();
    a.view_mut((dof, 0), (dof, dof)).copy_from(&(-stiffness));
    a.view_mut((dof, dof), (dof, dof)).copy_from(&(-damping));
    let mut b = DMatrix::zeros(n, m);
    b.view_mut((dof, 0), (dof, m)).copy_from(&d.matrix(dof, m));
    let q = DMatrix::from_fn(n, n, |i, j| {
        if i != j {
            0.0
        } else if i < dof {
            1e4 * d.log_uniform(0.1, 10.0)
        } else {
            1e-2 * d.log_uniform(0.1, 10.0)
        }
    });
    let r = DMatrix::from_fn(m, m, |i, j| {
        if i == j {
            1e-4 * d.log_uniform(0.1, 10.0)
        } else {
            0.0
        }
    });
    Problem {
        name: format!("mechanical seed {seed}, {n} states, {m} inputs"),
        plant: Plant::new(a, b).unwrap(),
        cost: QuadraticCost::new(q, r).unwrap(),
    }
}

/// A dense random plant (eigenvalues in both half-planes), `Q = CᵀC` of rank `p < n`
/// (semidefinite), `R = DᵀD + R₀` and the cross term `N = CᵀD` of an output `y = Cx + Du`.
pub fn dense_with_cross_term(seed: u64, n: usize, m: usize, p: usize) -> Problem {
    let mut d = Deviates::new(seed);
    let a = d.matrix(n, n) * (1.0 / (n as f64).sqrt());
    let b = d.matrix(n, m);
    let c = d.matrix(p, n);
    let dd = d.matrix(p, m) * 0.3;
    let r0 = DMatrix::<f64>::identity(m, m) * 0.1;
    let q = c.transpose() * &c;
    let q = (&q + q.transpose()) * 0.5;
    let r = dd.transpose() * &dd + r0;
    let r = (&r + r.transpose()) * 0.5;
    let nn = c.transpose() * &dd;
    Problem {
        name: format!("dense seed {seed}, {n} states, {m} inputs, rank-{p} Q, cross term"),
        plant: Plant::new(a, b).unwrap(),
        cost: QuadraticCost::with_cross_term(q, r, nn).unwrap(),
    }
}

/// `AᵀX + XA - (XB + N) R⁻¹ (BᵀX + Nᵀ) + Q` relative to the sum of its terms' norms,
/// computed here independently of the crate (R⁻¹ by LU).
pub fn riccati_residual(p: &Problem, x: &DMatrix<f64>) -> f64 {
    let (a, b) = (p.plant.a(), p.plant.b());
    let nt = match p.cost.n() {
        Some(n) => n.transpose(),
        None => DMatrix::zeros(b.ncols(), a.nrows()),
    };
    let bxn = b.transpose() * x + &nt;
    let rinv_bxn = p.cost.r().clone().lu().solve(&bxn).unwrap();
    let quadratic = bxn.transpose() * rinv_bxn;
    let res = a.transpose() * x + x * a - &quadratic + p.cost.q();
    let terms = (a.transpose() * x).norm() + (x * a).norm() + quadratic.norm() + p.cost.q().norm();
    res.norm() / terms
}

/// Eigenvalues by nalgebra's own routine (a check independent of the crate's Schur code).
pub fn eigenvalues(m: &DMatrix<f64>) -> Vec<Complex<f64>> {
    m.clone().complex_eigenvalues().iter().copied().collect()
}

pub fn max_relative_difference(got: &[f64], want: &[f64]) -> f64 {
    let scale = want.iter().fold(0.0f64, |s, v| s.max(v.abs()));
    got.iter()
        .zip(want)
        .fold(0.0f64, |worst, (g, w)| worst.max((g - w).abs() / scale))
}

/// The same residual relative to the magnitudes of the terms' products,
/// `‖|Aᵀ||X|‖ + ‖|X||A|‖ + ‖|XB + N| |R⁻¹(BᵀX + Nᵀ)|‖ + ‖Q‖`: the level that rounding in
/// forming the terms reaches, which for an ill-conditioned X (large entries that cancel)
/// lies far above `eps` times the terms' own norms.
pub fn riccati_residual_componentwise(p: &Problem, x: &DMatrix<f64>) -> f64 {
    let (a, b) = (p.plant.a(), p.plant.b());
    let nt = match p.cost.n() {
        Some(n) => n.transpose(),
        None => DMatrix::zeros(b.ncols(), a.nrows()),
    };
    let bxn = b.transpose() * x + &nt;
    let k = p.cost.r().clone().lu().solve(&bxn).unwrap();
    let res = a.transpose() * x + x * a - bxn.transpose() * &k + p.cost.q();
    let abs = |m: &DMatrix<f64>| m.abs();
    let terms = (abs(&a.transpose()) * abs(x)).norm()
        + (abs(x) * abs(a)).norm()
        + (abs(&bxn.transpose()) * abs(&k)).norm()
        + p.cost.q().norm();
    res.norm() / terms
}
