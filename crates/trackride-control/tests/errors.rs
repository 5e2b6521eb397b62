//! Bad input and unsolvable problems give the error that names the matrix and the reason.

use nalgebra::DMatrix;
use trackride_control::{
    ControlError, NoSolutionReason, Plant, QuadraticCost, cost_matrix, lqr,
    solve_continuous_lyapunov,
};

fn m(rows: usize, cols: usize, v: &[f64]) -> DMatrix<f64> {
    DMatrix::from_row_slice(rows, cols, v)
}

fn eye(n: usize) -> DMatrix<f64> {
    DMatrix::identity(n, n)
}

#[test]
fn shapes_are_checked_with_the_matrix_named() {
    let e = Plant::new(m(2, 3, &[0.0; 6]), m(2, 1, &[0.0, 1.0])).unwrap_err();
    assert_eq!(
        e,
        ControlError::NotSquare {
            matrix: "A",
            rows: 2,
            cols: 3
        }
    );
    assert!(e.to_string().contains("A must be square, got 2×3"), "{e}");

    let e = Plant::new(eye(2), m(3, 1, &[0.0; 3])).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::DimensionMismatch {
                matrix: "B",
                rows: 3,
                ..
            }
        ),
        "{e}"
    );

    let e = Plant::new(DMatrix::zeros(0, 0), DMatrix::zeros(0, 1)).unwrap_err();
    assert_eq!(e, ControlError::Empty { matrix: "A" });

    let plant = Plant::new(eye(2), m(2, 1, &[0.0, 1.0])).unwrap();
    let cost = QuadraticCost::new(eye(3), eye(1)).unwrap();
    let e = lqr(&plant, &cost).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::DimensionMismatch {
                matrix: "Q",
                expected_rows: 2,
                ..
            }
        ),
        "{e}"
    );
    let cost = QuadraticCost::new(eye(2), eye(2)).unwrap();
    let e = lqr(&plant, &cost).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::DimensionMismatch {
                matrix: "R",
                expected_rows: 1,
                ..
            }
        ),
        "{e}"
    );

    let e = QuadraticCost::with_cross_term(eye(2), eye(1), m(1, 2, &[0.0, 0.0])).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::DimensionMismatch {
                matrix: "N",
                expected_rows: 2,
                expected_cols: 1,
                ..
            }
        ),
        "{e}"
    );

    let cost = QuadraticCost::new(eye(2), eye(1)).unwrap();
    let e = cost_matrix(&plant, &cost, &m(2, 1, &[1.0, 1.0])).unwrap_err();
    assert!(
        matches!(e, ControlError::DimensionMismatch { matrix: "K", .. }),
        "{e}"
    );
}

#[test]
fn non_finite_entries_are_refused_with_their_position() {
    let e = Plant::new(m(2, 2, &[0.0, 1.0, f64::NAN, 0.0]), m(2, 1, &[0.0, 1.0])).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::NonFinite {
                matrix: "A",
                row: 1,
                col: 0,
                ..
            }
        ),
        "{e}"
    );
    let e = QuadraticCost::new(eye(2), m(1, 1, &[f64::INFINITY])).unwrap_err();
    assert!(
        matches!(e, ControlError::NonFinite { matrix: "R", .. }),
        "{e}"
    );
    let e = QuadraticCost::with_cross_term(eye(1), eye(1), m(1, 1, &[f64::NAN])).unwrap_err();
    assert!(
        matches!(e, ControlError::NonFinite { matrix: "N", .. }),
        "{e}"
    );
}

#[test]
fn weights_must_be_symmetric_and_definite() {
    let e = QuadraticCost::new(m(2, 2, &[1.0, 0.5, 0.0, 1.0]), eye(1)).unwrap_err();
    assert!(
        matches!(e, ControlError::NotSymmetric { matrix: "Q", .. }),
        "{e}"
    );

    let e = QuadraticCost::new(eye(2), m(2, 2, &[1.0, 2.0, 2.0, 1.0])).unwrap_err();
    assert_eq!(e, ControlError::InputWeightNotPositiveDefinite);
    let e = QuadraticCost::new(eye(2), m(1, 1, &[0.0])).unwrap_err();
    assert_eq!(e, ControlError::InputWeightNotPositiveDefinite);

    let e = QuadraticCost::new(m(2, 2, &[1.0, 0.0, 0.0, -1e-3]), eye(1)).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::StateWeightNotPositiveSemidefinite { which: "Q", .. }
        ),
        "{e}"
    );

    // Q ≥ 0 but the whole integrand is not: Q - N R⁻¹ Nᵀ = 1 - 4 < 0
    let e = QuadraticCost::with_cross_term(eye(1), eye(1), m(1, 1, &[2.0])).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::StateWeightNotPositiveSemidefinite {
                which: "Q - N R⁻¹ Nᵀ",
                ..
            }
        ),
        "{e}"
    );

    // a semidefinite Q is fine
    QuadraticCost::new(m(2, 2, &[1.0, 1.0, 1.0, 1.0]), eye(1)).unwrap();
}

#[test]
fn an_unstabilisable_plant_has_no_stabilising_solution() {
    // the unstable mode x1 (eigenvalue +1) is not reached by the input
    let plant = Plant::new(m(2, 2, &[1.0, 0.0, 0.0, -1.0]), m(2, 1, &[0.0, 1.0])).unwrap();
    let cost = QuadraticCost::new(eye(2), eye(1)).unwrap();
    let e = lqr(&plant, &cost).unwrap_err();
    assert!(
        matches!(
            e,
            ControlError::NoStabilisingSolution(NoSolutionReason::Unstabilisable { .. })
        ),
        "{e}"
    );
    assert!(e.to_string().contains("not stabilisable"), "{e}");
}

#[test]
fn an_unweighted_undamped_mode_puts_eigenvalues_on_the_imaginary_axis() {
    // an undamped oscillator that Q does not see: the Hamiltonian has ±i twice
    let plant = Plant::new(m(2, 2, &[0.0, 1.0, -1.0, 0.0]), m(2, 1, &[0.0, 1.0])).unwrap();
    let cost = QuadraticCost::new(DMatrix::zeros(2, 2), eye(1)).unwrap();
    let on_axis = |e: &ControlError| {
        matches!(
            e,
            ControlError::NoStabilisingSolution(
                NoSolutionReason::ImaginaryAxis { .. } | NoSolutionReason::NearImaginaryAxis { .. }
            )
        )
    };
    let e = lqr(&plant, &cost).unwrap_err();
    assert!(on_axis(&e), "{e}");

    // an unweighted integrator: the eigenvalue 0 is on the axis
    let plant = Plant::new(m(2, 2, &[0.0, 0.0, 0.0, -1.0]), m(2, 1, &[0.0, 1.0])).unwrap();
    let cost = QuadraticCost::new(m(2, 2, &[0.0, 0.0, 0.0, 1.0]), eye(1)).unwrap();
    let e = lqr(&plant, &cost).unwrap_err();
    assert!(on_axis(&e), "{e}");
}

#[test]
fn a_lightly_damped_unweighted_mode_is_left_alone() {
    // damping 5e-10 1/s keeps the mode off the axis: the optimum is no control at all
    let plant = Plant::new(m(2, 2, &[0.0, 1.0, -1.0, -1e-9]), m(2, 1, &[0.0, 1.0])).unwrap();
    let cost = QuadraticCost::new(DMatrix::zeros(2, 2), eye(1)).unwrap();
    let design = lqr(&plant, &cost).unwrap();
    assert!(design.riccati.amax() < 1e-12, "{}", design.riccati);
    for l in &design.closed_loop_eigenvalues {
        assert!(
            (l.re + 5e-10).abs() < 1e-15 && (l.im.abs() - 1.0).abs() < 1e-12,
            "{l}"
        );
    }
}

#[test]
fn a_destabilising_gain_has_no_cost() {
    let plant = Plant::new(m(1, 1, &[1.0]), m(1, 1, &[1.0])).unwrap();
    let cost = QuadraticCost::new(eye(1), eye(1)).unwrap();
    let e = cost_matrix(&plant, &cost, &m(1, 1, &[0.5])).unwrap_err();
    assert!(matches!(e, ControlError::GainNotStabilising { .. }), "{e}");
}

#[test]
fn a_lyapunov_equation_checks_its_input() {
    let e = solve_continuous_lyapunov(&eye(2), &eye(3)).unwrap_err();
    assert!(
        matches!(e, ControlError::DimensionMismatch { matrix: "Q", .. }),
        "{e}"
    );
    let e = solve_continuous_lyapunov(&eye(2), &m(2, 2, &[1.0, 2.0, 0.0, 1.0])).unwrap_err();
    assert!(
        matches!(e, ControlError::NotSymmetric { matrix: "Q", .. }),
        "{e}"
    );
}
