//! Linear-quadratic regulator design: the gain `K` of `u = -K x` that minimises
//! `J = ∫₀^∞ (xᵀQx + uᵀRu + 2xᵀNu) dt` for `ẋ = A x + B u`, and the cost of any other
//! stabilising gain (for comparisons, e.g. a gain clipped for an actuator).

use crate::cost::QuadraticCost;
use crate::error::{ControlError, NoSolutionReason};
use crate::lyapunov;
use crate::matrix_checks;
use crate::plant::Plant;
use crate::riccati;
use crate::schur::RealSchur;
use nalgebra::{Complex, DMatrix};
use std::cmp::Ordering;

/// A returned solution's residual must be below this fraction of the equation's terms
/// (a solution only near it comes from eigenvalues too close to the imaginary axis).
const RESIDUAL_LIMIT: f64 = 1e-6;
/// Newton-Kleinman refinement steps at most.
const MAX_NEWTON_STEPS: usize = 4;

/// The optimal regulator of a plant for a cost.
#[derive(Debug, Clone)]
pub struct LqrSolution {
    /// `X` (`n×n`, symmetric positive semidefinite), the stabilising solution of
    /// `AᵀX + XA - (XB + N) R⁻¹ (BᵀX + Nᵀ) + Q = 0`: the optimal cost from `x(0)` is
    /// `x(0)ᵀ X x(0)`.
    pub riccati: DMatrix<f64>,
    /// `K = R⁻¹(BᵀX + Nᵀ)` (`m×n`), for the feedback `u = -K x`.
    pub gain: DMatrix<f64>,
    /// Eigenvalues of `A - B K` (1/s when time is in s), by increasing modulus, a conjugate
    /// pair with the negative imaginary part first. All have negative real parts.
    pub closed_loop_eigenvalues: Vec<Complex<f64>>,
    /// `‖Res‖_F / (‖AᵀX‖_F + ‖XA‖_F + ‖(XB + N) R⁻¹ (BᵀX + Nᵀ)‖_F + ‖Q‖_F)`, `Res` the
    /// left-hand side above at the returned `X`.
    pub relative_residual: f64,
    /// Newton-Kleinman refinement steps taken after the Schur solution.
    pub newton_steps: usize,
}

/// Designs the regulator: solves the Riccati equation (Schur method, see
/// [`crate::riccati`]), forms the gain and checks the closed loop.
///
/// Needs `(A, B)` stabilisable and no mode on the imaginary axis unseen by the weights;
/// otherwise [`ControlError::NoStabilisingSolution`] says which condition failed.
pub fn lqr(plant: &Plant, cost: &QuadraticCost) -> Result<LqrSolution, ControlError> {
    check_sizes(plant, cost)?;
    let (a, b) = (plant.a(), plant.b());
    // remove the cross term: u = v - R⁻¹Nᵀx turns the cost into xᵀ(Q - NR⁻¹Nᵀ)x + vᵀRv
    // for ẋ = (A - BR⁻¹Nᵀ) x + B v. With R = LLᵀ, W = B L⁻ᵀ and Y = L⁻¹ Nᵀ:
    let w = cost.l_inverse_times(&b.transpose()).transpose();
    let y = cost.l_inverse_times(&cost.n_transpose());
    let a_net = a - &w * &y;
    let q_net = matrix_checks::symmetric_part(&(cost.q() - y.transpose() * &y));
    let g = matrix_checks::symmetric_part(&(&w * w.transpose()));
    let mut x = riccati::solve(&a_net, &g, &q_net)?;

    // Newton-Kleinman: (A - BK)ᵀΔ + Δ(A - BK) = -Res(X), kept while the residual falls
    let mut state = Refined::at(plant, cost, x.clone())?;
    let mut newton_steps = 0;
    while newton_steps < MAX_NEWTON_STEPS && state.relative_residual > 4.0 * f64::EPSILON {
        let Ok(delta) = lyapunov::solve_with_schur(&state.closed_schur, &state.residual) else {
            break;
        };
        let candidate = matrix_checks::symmetric_part(&(&x + delta));
        let Ok(next) = Refined::at(plant, cost, candidate.clone()) else {
            break;
        };
        if next.relative_residual.partial_cmp(&state.relative_residual) != Some(Ordering::Less) {
            break;
        }
        x = candidate;
        state = next;
        newton_steps += 1;
    }
    let relative_residual = state.relative_residual;
    if relative_residual.is_nan() || relative_residual > RESIDUAL_LIMIT {
        return Err(ControlError::NoStabilisingSolution(
            NoSolutionReason::Inaccurate { relative_residual },
        ));
    }
    let mut closed_loop_eigenvalues = state.closed_schur.eigenvalues();
    if let Some(l) = closed_loop_eigenvalues
        .iter()
        .find(|l| l.re.is_nan() || l.re >= 0.0)
    {
        return Err(ControlError::NoStabilisingSolution(
            NoSolutionReason::ClosedLoopUnstable { re: l.re, im: l.im },
        ));
    }
    closed_loop_eigenvalues
        .sort_by(|x, y| x.norm().total_cmp(&y.norm()).then(x.im.total_cmp(&y.im)));
    let gain = state.gain;
    Ok(LqrSolution {
        riccati: x,
        gain,
        closed_loop_eigenvalues,
        relative_residual,
        newton_steps,
    })
}

/// A candidate solution with its gain, residual and closed loop.
struct Refined {
    gain: DMatrix<f64>,
    residual: DMatrix<f64>,
    relative_residual: f64,
    closed_schur: RealSchur,
}

impl Refined {
    fn at(plant: &Plant, cost: &QuadraticCost, x: DMatrix<f64>) -> Result<Refined, ControlError> {
        let (a, b) = (plant.a(), plant.b());
        let bx_n = b.transpose() * &x + cost.n_transpose();
        let gain = cost.r_inverse_times(&bx_n);
        let xa = &x * a;
        let quadratic = bx_n.transpose() * &gain; // (XB + N) R⁻¹ (BᵀX + Nᵀ)
        let residual =
            matrix_checks::symmetric_part(&(&xa + xa.transpose() - &quadratic + cost.q()));
        let terms = 2.0 * xa.norm() + quadratic.norm() + cost.q().norm();
        let relative_residual = residual.norm() / terms.max(f64::MIN_POSITIVE);
        let closed_schur =
            RealSchur::new(&(a - b * &gain)).map_err(|reason| ControlError::Schur {
                matrix: "A - B K",
                reason,
            })?;
        Ok(Refined {
            gain,
            residual,
            relative_residual,
            closed_schur,
        })
    }
}

/// The cost matrix `P` of the feedback `u = -K x` for any stabilising `gain` (`m×n`):
/// `J = x(0)ᵀ P x(0)`, from `(A - BK)ᵀP + P(A - BK) + Q - NK - KᵀNᵀ + KᵀRK = 0`. For the
/// optimal gain `P = X`; any other gain costs more.
pub fn cost_matrix(
    plant: &Plant,
    cost: &QuadraticCost,
    gain: &DMatrix<f64>,
) -> Result<DMatrix<f64>, ControlError> {
    check_sizes(plant, cost)?;
    matrix_checks::finite("K", gain)?;
    matrix_checks::shape("K", gain, (plant.inputs(), plant.states()), "B transposed")?;
    let closed = plant.a() - plant.b() * gain;
    let schur = RealSchur::new(&closed).map_err(|reason| ControlError::Schur {
        matrix: "A - B K",
        reason,
    })?;
    if let Some(l) = schur
        .eigenvalues()
        .iter()
        .find(|l| l.re.is_nan() || l.re >= 0.0)
    {
        return Err(ControlError::GainNotStabilising { re: l.re, im: l.im });
    }
    let nk = match cost.n() {
        Some(n) => n * gain,
        None => DMatrix::zeros(plant.states(), plant.states()),
    };
    let weight = cost.q() - &nk - nk.transpose() + gain.transpose() * cost.r() * gain;
    lyapunov::solve_with_schur(&schur, &matrix_checks::symmetric_part(&weight))
}

fn check_sizes(plant: &Plant, cost: &QuadraticCost) -> Result<(), ControlError> {
    let (n, m) = (plant.states(), plant.inputs());
    matrix_checks::shape("Q", cost.q(), (n, n), "the states of A")?;
    matrix_checks::shape("R", cost.r(), (m, m), "the inputs of B")?;
    Ok(())
}
