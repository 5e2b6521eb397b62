//! Tsitouras' 5(4) pair ("Tsit5": Ch. Tsitouras, "Runge–Kutta pairs of order 5(4) satisfying
//! only the first column simplifying assumption", Comput. Math. Appl. 62 (2011) 770–775) with
//! its own fourth-order continuous extension. Its fifth-order solution has a smaller leading
//! error than Dormand–Prince's, so a looser tolerance gives the same accuracy in fewer steps.
//! The coefficients are the nearest doubles of the paper's (to 40 digits: every row of A sums
//! to its node, b meets the 17 conditions of order 5, bhat the 8 of order 4).

use super::adaptive::{Adaptive, Pair, weighted};

/// Tsitouras 5(4).
#[derive(Clone, Copy, Debug)]
pub struct Tsitouras;

/// The adaptive engine with Tsitouras' pair.
pub type Tsit5<const N: usize> = Adaptive<Tsitouras, N>;

/// The continuous extension: y(t + θh) = y + h Σ_i b_i(θ) k_i with
/// b_i(θ) = Σ_m R[i][m] θ^(m+1), m = 0..3, and b_i(1) = b_i.
const R: [[f64; 4]; 7] = [
    [
        1.0,
        -2.763706197274826,
        2.9132554618219126,
        -1.0530884977290216,
    ],
    [0.0, 0.13169999999999998, -0.2234, 0.1017],
    [
        0.0,
        3.9302962368947516,
        -5.941033872131505,
        2.490627285651253,
    ],
    [
        0.0,
        -12.411077166933676,
        30.33818863028232,
        -16.548102889244902,
    ],
    [0.0, 37.50931341651104, -88.1789048947664, 47.37952196281928],
    [
        0.0,
        -27.896526289197286,
        65.09189467479366,
        -34.87065786149661,
    ],
    [0.0, 1.5, -4.0, 2.5],
];

impl Pair for Tsitouras {
    const NAME: &'static str = "tsit5";
    const C2: f64 = 0.161;
    const C3: f64 = 0.327;
    const C4: f64 = 0.9;
    const C5: f64 = 0.9800255409045097;
    const C6: f64 = 1.0;
    const A21: f64 = 0.161;
    const A31: f64 = -0.008480655492356989;
    const A32: f64 = 0.335480655492357;
    const A41: f64 = 2.8971530571054935;
    const A42: f64 = -6.359448489975075;
    const A43: f64 = 4.3622954328695815;
    const A51: f64 = 5.325864828439257;
    const A52: f64 = -11.748883564062828;
    const A53: f64 = 7.4955393428898365;
    const A54: f64 = -0.09249506636175525;
    const A61: f64 = 5.86145544294642;
    const A62: f64 = -12.92096931784711;
    const A63: f64 = 8.159367898576159;
    const A64: f64 = -0.071584973281401;
    const A65: f64 = -0.028269050394068383;
    const B1: f64 = 0.09646076681806523;
    const B2: f64 = 0.01;
    const B3: f64 = 0.4798896504144996;
    const B4: f64 = 1.379008574103742;
    const B5: f64 = -3.290069515436081;
    const B6: f64 = 2.324710524099774;
    const E1: f64 = -0.0017800110522257714;
    const E2: f64 = -0.0008164344596567469;
    const E3: f64 = 0.007880878010261995;
    const E4: f64 = -0.1447110071732629;
    const E5: f64 = 0.5823571654525552;
    const E6: f64 = -0.45808210592918697;
    const E7: f64 = 1.0 / 66.0;

    /// y and h Σ_i R[i][m] k_i, m = 0..3: the polynomial's coefficients in θ.
    #[inline(always)]
    fn dense<const N: usize>(
        h: f64,
        y: &[f64; N],
        _y_new: &[f64; N],
        k1: &[f64; N],
        k: &[[f64; N]; 6],
        dense: &mut [[f64; N]; 5],
    ) {
        let [k2, k3, k4, k5, k6, k7] = k;
        macro_rules! coefficient {
            ($m:expr, $j:expr) => {
                h * weighted!(
                    $j,
                    [
                        R[0][$m], R[1][$m], R[2][$m], R[3][$m], R[4][$m], R[5][$m], R[6][$m]
                    ],
                    [k1, k2, k3, k4, k5, k6, k7]
                )
            };
        }
        for j in 0..N {
            dense[0][j] = y[j];
            dense[1][j] = coefficient!(0, j);
            dense[2][j] = coefficient!(1, j);
            dense[3][j] = coefficient!(2, j);
            dense[4][j] = coefficient!(3, j);
        }
    }

    #[inline(always)]
    fn interpolate<const N: usize>(th: f64, dense: &[[f64; N]; 5], out: &mut [f64; N]) {
        let d = dense;
        for j in 0..N {
            out[j] = d[0][j] + th * (d[1][j] + th * (d[2][j] + th * (d[3][j] + th * d[4][j])));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::OdeSystem;
    use super::super::adaptive::testing::*;
    use super::*;

    #[test]
    fn tableau_is_consistent() {
        check_tableau::<Tsitouras>();
    }

    /// Local errors of one step of length h from the exact state: the step end is of fifth
    /// order (error ~h^6) and the continuous extension of fourth order (error ~h^5).
    #[test]
    fn tsit5_local_orders_are_five_and_four() {
        let local = |h: f64| {
            let mut int = Tsit5::new(fixed(h));
            let (mut y, mut dy, mut out) = ([0.0, 0.0], [0.0; 2], [0.0; 2]);
            Forced.rhs(0.0, &y, &mut dy).unwrap();
            // grow the step to h (the controller starts at 1 ms), then one step of h from
            // the exact state
            let mut t0 = 0.0;
            while t0 < 1.0 {
                t0 = int.step(&mut Forced, t0, 100.0, &mut y, &mut dy).unwrap();
            }
            y = [exact(t0), dexact(t0)];
            Forced.rhs(t0, &y, &mut dy).unwrap();
            let t1 = int.step(&mut Forced, t0, 100.0, &mut y, &mut dy).unwrap();
            assert!(((t1 - t0) / h - 1.0).abs() < 1e-12);
            int.interpolate(t0 + 0.5 * h, &mut out);
            let end = (y[0] - exact(t1)).abs().max((y[1] - dexact(t1)).abs());
            let mid = (out[0] - exact(t0 + 0.5 * h))
                .abs()
                .max((out[1] - dexact(t0 + 0.5 * h)).abs());
            (end, mid)
        };
        let (e1, m1) = local(0.025);
        let (e2, m2) = local(0.0125);
        let end_order = (e1 / e2).log2() - 1.0;
        let mid_order = (m1 / m2).log2() - 1.0;
        assert!(
            (end_order - 5.0).abs() < 0.3,
            "step order {end_order} ({e1:e} -> {e2:e})"
        );
        assert!(
            (mid_order - 4.0).abs() < 0.3,
            "interpolant order {mid_order} ({m1:e} -> {m2:e})"
        );
    }

    /// Global error at t = 10 with fixed steps h and h/2: fifth order (Tsit5's small
    /// leading error term leaves it at ~5.3 here, still above 4.8).
    #[test]
    fn tsit5_global_order_is_five() {
        let (g1, g2) = (
            free_error::<Tsitouras>(fixed(0.025)),
            free_error::<Tsitouras>(fixed(0.0125)),
        );
        let order = (g1 / g2).log2();
        assert!(
            (4.8..5.5).contains(&order),
            "global order {order} ({g1:e} -> {g2:e})"
        );
    }

    #[test]
    fn tsit5_meets_its_tolerance_on_a_forced_oscillator() {
        check_tolerance::<Tsitouras>();
    }

    #[test]
    fn continuous_extension_is_accurate_between_steps() {
        check_continuous_extension::<Tsitouras>();
    }

    #[test]
    fn steps_at_the_limit_run_on_its_grid() {
        check_grid::<Tsitouras>();
    }

    #[test]
    fn a_change_of_regime_is_located_within_the_step() {
        check_located_regime_change::<Tsitouras>();
    }
}
