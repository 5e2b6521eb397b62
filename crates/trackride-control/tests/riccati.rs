//! The Riccati solver and LQR design against closed forms, SciPy and the defining properties
//! of the stabilising solution: the residual vanishes, X is symmetric positive semidefinite,
//! the closed loop is stable and no other stabilising gain costs less.

mod common;

use common::{Deviates, Problem, dense_with_cross_term, eigenvalues, mechanical, riccati_residual};
use nalgebra::DMatrix;
use trackride_control::{Plant, QuadraticCost, cost_matrix, lqr, solve_continuous_lyapunov};

fn scalar(v: f64) -> DMatrix<f64> {
    DMatrix::from_element(1, 1, v)
}

#[test]
fn a_scalar_plant_has_the_closed_form_solution() {
    // ẋ = a x + b u, cost q x² + r u² + 2 n x u: with ã = a - b n / r and q̃ = q - n²/r,
    // X = r (ã + √(ã² + b² q̃ / r)) / b², K = (b X + n) / r, closed loop -√(ã² + b² q̃ / r)
    for (a, b, q, r, n) in [
        (2.0, 1.0, 1.0, 1.0, 0.0),
        (-3.0, 0.5, 4.0, 0.1, 0.0),
        (0.0, 2.0, 9.0, 4.0, 0.0),
        (1.5, -0.7, 3.0, 0.2, 0.4),
        (-0.2, 3.0, 1e4, 1e-6, 0.05),
    ] {
        let plant = Plant::new(scalar(a), scalar(b)).unwrap();
        let cost = if n == 0.0 {
            QuadraticCost::new(scalar(q), scalar(r)).unwrap()
        } else {
            QuadraticCost::with_cross_term(scalar(q), scalar(r), scalar(n)).unwrap()
        };
        let design = lqr(&plant, &cost).unwrap();
        let at = a - b * n / r;
        let qt = q - n * n / r;
        let root = (at * at + b * b * qt / r).sqrt();
        let x = r * (at + root) / (b * b);
        let k = (b * x + n) / r;
        let case = format!("a {a} b {b} q {q} r {r} n {n}");
        assert!(
            (design.riccati[(0, 0)] - x).abs() <= 1e-12 * x.abs(),
            "{case}: X {} vs {x}",
            design.riccati[(0, 0)]
        );
        assert!(
            (design.gain[(0, 0)] - k).abs() <= 1e-12 * k.abs(),
            "{case}: K {} vs {k}",
            design.gain[(0, 0)]
        );
        let l = design.closed_loop_eigenvalues[0];
        assert!(
            (l.re + root).abs() <= 1e-12 * root && l.im == 0.0,
            "{case}: pole {l}"
        );
    }
}

/// SciPy 1.17.1 `solve_continuous_are` on the quarter car of tests/reference/quarter_car.py
/// (printed by that script): body 250 kg, wheel 35 kg, spring 16 kN/m, damper 1 kN·s/m,
/// tyre 160 kN/m, an ideal actuator force u in N; states [zs - zu, zs', zu - zr, zu'].
mod quarter_car {
    pub const CROSS_X: [f64; 16] = [
        1463.1407498006015,
        106.16231268139028,
        1015.4175148813479,
        0.8083062365394326,
        106.16231268139028,
        17.224418043612733,
        39.47491777495671,
        0.33869811694808977,
        1015.4175148813479,
        39.47491777495671,
        4260.004840324104,
        10.79188846177222,
        0.8083062365394326,
        0.33869811694808977,
        10.79188846177222,
        0.6732060532193153,
    ];
    pub const CROSS_K: [f64; 4] = [
        8562.046283790261,
        2542.3872422818367,
        -8849.411719795431,
        -110.56859974215567,
    ];
    pub const CROSS_EIG_RE: [f64; 4] = [
        -6.025883436641421,
        -6.025883436641421,
        -16.924156758524454,
        -16.924156758524454,
    ];
    pub const CROSS_EIG_IM: [f64; 4] = [
        -7.1596116910928025,
        7.1596116910928025,
        -69.58706392766453,
        69.58706392766453,
    ];
    pub const DIAG_X: [f64; 16] = [
        1034.48681264742,
        48.29887595287237,
        730.8690970970705,
        3.7773257410863366,
        48.29887595287237,
        6.248776987699264,
        12.784206678792696,
        0.5467761015421666,
        730.8690970970705,
        12.784206678792696,
        1963.903914904319,
        7.757604801818883,
        3.7773257410863366,
        0.5467761015421666,
        7.757604801818883,
        0.15200988587112282,
    ];
    pub const DIAG_K: [f64; 4] = [
        85271.91120902274,
        9372.93362102087,
        -170509.02476536873,
        -2156.0351901491285,
    ];
    pub const DIAG_EIG_RE: [f64; 4] = [
        -7.9014484264371205,
        -7.9014484264371205,
        -57.93063581773508,
        -57.93063581773508,
    ];
    pub const DIAG_EIG_IM: [f64; 4] = [
        -10.488952825600535,
        10.488952825600535,
        -85.92050107962855,
        85.92050107962855,
    ];
}

fn quarter_car_plant() -> Plant {
    let (ms, mu, ks, cs, kt) = (250.0, 35.0, 16000.0, 1000.0, 160000.0);
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 1.0, 0.0, -1.0,
        -ks / ms, -cs / ms, 0.0, cs / ms,
        0.0, 0.0, 0.0, 1.0,
        ks / mu, cs / mu, -kt / mu, -cs / mu,
    ]);
    let b = DMatrix::from_row_slice(4, 1, &[0.0, 1.0 / ms, 0.0, -1.0 / mu]);
    Plant::new(a, b).unwrap()
}

fn agrees(what: &str, got: &[f64], want: &[f64], tol: f64) {
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        assert!(
            (g - w).abs() <= tol * w.abs().max(1e-300),
            "{what}[{i}]: {g} vs SciPy {w}"
        );
    }
}

#[test]
fn the_quarter_car_matches_scipy_with_and_without_a_cross_term() {
    let plant = quarter_car_plant();
    let (ms, ks, cs) = (250.0, 16000.0, 1000.0);
    // body acceleration c x + d u, weighted with travel and tyre deflection
    let c = DMatrix::from_row_slice(1, 4, &[-ks / ms, -cs / ms, 0.0, cs / ms]);
    let d = scalar(1.0 / ms);
    let q1 = c.transpose() * &c
        + DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[1e4, 0.0, 1e5, 0.0]));
    let n1 = c.transpose() * &d;
    let r1 = d.transpose() * &d + scalar(1e-6);
    let q2 = DMatrix::from_diagonal(&nalgebra::DVector::from_row_slice(&[1e4, 10.0, 1e5, 1.0]));
    let r2 = scalar(1e-6);
    use quarter_car::*;
    for (name, cost, x, k, re, im) in [
        (
            "cross",
            QuadraticCost::with_cross_term(q1, r1, n1).unwrap(),
            CROSS_X,
            CROSS_K,
            CROSS_EIG_RE,
            CROSS_EIG_IM,
        ),
        (
            "diagonal",
            QuadraticCost::new(q2, r2).unwrap(),
            DIAG_X,
            DIAG_K,
            DIAG_EIG_RE,
            DIAG_EIG_IM,
        ),
    ] {
        let design = lqr(&plant, &cost).unwrap();
        // row-major reference, column-major storage: X is symmetric, K is one row
        agrees(&format!("{name} X"), design.riccati.as_slice(), &x, 1e-9);
        agrees(&format!("{name} K"), design.gain.as_slice(), &k, 1e-9);
        let got_re: Vec<f64> = design
            .closed_loop_eigenvalues
            .iter()
            .map(|l| l.re)
            .collect();
        let got_im: Vec<f64> = design
            .closed_loop_eigenvalues
            .iter()
            .map(|l| l.im)
            .collect();
        agrees(&format!("{name} Re λ"), &got_re, &re, 1e-9);
        agrees(&format!("{name} Im λ"), &got_im, &im, 1e-9);
    }
}

/// Every property of the stabilising solution, checked independently of the solver.
fn check_solution(p: &Problem, seed: u64) {
    let design = lqr(&p.plant, &p.cost).unwrap_or_else(|e| panic!("{}: {e}", p.name));
    let x = &design.riccati;
    let n = p.plant.states();

    let residual = riccati_residual(p, x);
    assert!(
        residual < 1e-10,
        "{}: relative residual {residual:e}",
        p.name
    );
    assert!((design.relative_residual - residual).abs() < 1e-12);

    assert_eq!(x, &x.transpose(), "{}: X not symmetric", p.name);
    let eig = x.symmetric_eigenvalues();
    assert!(
        eig.min() >= -1e-10 * eig.max().abs(),
        "{}: X has eigenvalue {:e} (largest {:e})",
        p.name,
        eig.min(),
        eig.max()
    );

    let closed = p.plant.a() - p.plant.b() * &design.gain;
    let poles = eigenvalues(&closed);
    assert_eq!(poles.len(), n);
    let slowest = poles.iter().fold(f64::MIN, |m, l| m.max(l.re));
    assert!(
        slowest < 0.0,
        "{}: closed-loop pole with real part {slowest:e}",
        p.name
    );
    // the reported eigenvalues are those of A - BK
    let mut reported = design.closed_loop_eigenvalues.clone();
    let mut independent = poles.clone();
    for v in [&mut reported, &mut independent] {
        v.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
    }
    for (r, i) in reported.iter().zip(&independent) {
        assert!(
            (r - i).norm() < 1e-7 * (1.0 + i.norm()),
            "{}: pole {r} vs {i}",
            p.name
        );
    }

    // the optimal gain's cost matrix is X (to the Lyapunov solve's forward error: the dense
    // cases have X up to 1e11 with condition numbers near 1e12); a perturbed stabilising
    // gain costs more
    let optimal = cost_matrix(&p.plant, &p.cost, &design.gain).unwrap();
    let scale = x.norm();
    assert!(
        (&optimal - x).norm() < 1e-6 * scale,
        "{}: cost of K differs from X by {:e}",
        p.name,
        (&optimal - x).norm() / scale
    );
    let mut d = Deviates::new(seed ^ 0xC057);
    let dk = d.matrix(design.gain.nrows(), design.gain.ncols());
    // the largest of 1e-3, 5e-4, ... of ‖K‖ that still stabilises
    let mut size = 1e-3 * design.gain.norm();
    let worse = loop {
        match cost_matrix(
            &p.plant,
            &p.cost,
            &(&design.gain + &dk * (size / dk.norm())),
        ) {
            Ok(worse) => break worse,
            Err(_) if size > 1e-9 * design.gain.norm() => size *= 0.5,
            Err(e) => panic!("{}: no stabilising perturbation: {e}", p.name),
        }
    };
    assert!(
        worse.trace() > optimal.trace(),
        "{}: perturbed gain costs {} ≤ {}",
        p.name,
        worse.trace(),
        optimal.trace()
    );
    // and more from every initial state: P(K') - X is positive semidefinite
    let gap = (&worse - &optimal).symmetric_eigenvalues();
    assert!(
        gap.min() > -1e-9 * scale,
        "{}: P(K') - X has eigenvalue {:e}",
        p.name,
        gap.min()
    );
}

#[test]
fn random_mechanical_systems_of_20_to_60_states_are_solved_to_rounding() {
    for (seed, dof, m) in [(1, 10, 1), (2, 15, 2), (3, 20, 3), (4, 25, 4), (5, 30, 2)] {
        check_solution(&mechanical(seed, dof, m), seed);
    }
}

#[test]
fn random_dense_systems_with_a_cross_term_are_solved_to_rounding() {
    for (seed, n, m, p) in [
        (11, 20, 1, 3),
        (12, 33, 3, 10),
        (13, 40, 2, 25),
        (14, 60, 5, 30),
    ] {
        check_solution(&dense_with_cross_term(seed, n, m, p), seed);
    }
}

#[test]
fn the_same_problem_gives_bit_identical_results() {
    let p = mechanical(7, 20, 3);
    let a = lqr(&p.plant, &p.cost).unwrap();
    let b = lqr(&p.plant, &p.cost).unwrap();
    assert_eq!(a.riccati, b.riccati);
    assert_eq!(a.gain, b.gain);
}

#[test]
fn the_lyapunov_solution_of_a_random_stable_system_has_a_rounding_level_residual() {
    let mut d = Deviates::new(99);
    for n in [5, 20, 45] {
        // stable: shift the spectrum left of the imaginary axis
        let mut a = d.matrix(n, n);
        let shift = eigenvalues(&a).iter().fold(f64::MIN, |m, l| m.max(l.re)) + 0.5;
        for i in 0..n {
            a[(i, i)] -= shift;
        }
        let c = d.matrix(n, n);
        let q = c.transpose() * &c;
        let q = (&q + q.transpose()) * 0.5;
        let x = solve_continuous_lyapunov(&a, &q).unwrap();
        let r = a.transpose() * &x + &x * &a + &q;
        let terms = 2.0 * (&x * &a).norm() + q.norm();
        assert!(
            r.norm() < 1e-12 * terms,
            "n {n}: residual {:e}",
            r.norm() / terms
        );
        assert!(
            x.symmetric_eigenvalues().min() > 0.0,
            "n {n}: X not positive definite"
        );
    }
}

/// A matrix from one of the CSV files of tests/reference/paper_tank (`#` lines skipped).
fn csv_matrix(text: &str) -> DMatrix<f64> {
    let rows: Vec<Vec<f64>> = text
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split(',').map(|v| v.trim().parse().unwrap()).collect())
        .collect();
    DMatrix::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
}

#[test]
fn the_linearised_paper_tank_matches_scipy() {
    // tests/reference/paper_tank.py: 34 states (hull modes near 0.6-0.9 Hz, wheel hop near
    // 17-19 Hz), a torque on each of the 14 arms, the driver's acceleration weighted with its
    // feedthrough (cross term, R nearly singular), SciPy 1.17.1 solve_continuous_are
    macro_rules! load {
        ($name:literal) => {
            csv_matrix(include_str!(concat!(
                "reference/paper_tank/",
                $name,
                ".csv"
            )))
        };
    }
    let plant = Plant::new(load!("a"), load!("b")).unwrap();
    let cost = QuadraticCost::with_cross_term(load!("q"), load!("r"), load!("n")).unwrap();
    let design = lqr(&plant, &cost).unwrap();
    let (x, k) = (load!("x"), load!("k"));
    let dx = (&design.riccati - &x).norm() / x.norm();
    let dk = (&design.gain - &k).norm() / k.norm();
    assert!(dx < 1e-9, "X differs from SciPy's by {dx:e}");
    assert!(dk < 1e-7, "K differs from SciPy's by {dk:e}");
    let p = Problem {
        name: "paper tank".into(),
        plant,
        cost,
    };
    let residual = riccati_residual(&p, &design.riccati);
    assert!(residual < 1e-12, "residual {residual:e}");
    assert!(design.closed_loop_eigenvalues.iter().all(|l| l.re < -1.0));
}
