//! The Dormand–Prince 5(4) pair (Hairer, Nørsett & Wanner, "Solving ODEs I", §II.4-5, Table
//! 5.2) with its fourth-order continuous extension (§II.6, the CONTD5 form of their DOPRI5).

use super::adaptive::{Adaptive, Pair};

/// Dormand–Prince 5(4): exact rational coefficients.
#[derive(Clone, Copy, Debug)]
pub struct DormandPrince;

/// The adaptive engine with the Dormand–Prince pair.
pub type Dopri5<const N: usize> = Adaptive<DormandPrince, N>;

// continuous extension (§II.6; DOPRI5's CONTD5)
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

impl Pair for DormandPrince {
    const NAME: &'static str = "dopri5";
    const C2: f64 = 1.0 / 5.0;
    const C3: f64 = 3.0 / 10.0;
    const C4: f64 = 4.0 / 5.0;
    const C5: f64 = 8.0 / 9.0;
    const C6: f64 = 1.0;
    const A21: f64 = 1.0 / 5.0;
    const A31: f64 = 3.0 / 40.0;
    const A32: f64 = 9.0 / 40.0;
    const A41: f64 = 44.0 / 45.0;
    const A42: f64 = -56.0 / 15.0;
    const A43: f64 = 32.0 / 9.0;
    const A51: f64 = 19372.0 / 6561.0;
    const A52: f64 = -25360.0 / 2187.0;
    const A53: f64 = 64448.0 / 6561.0;
    const A54: f64 = -212.0 / 729.0;
    const A61: f64 = 9017.0 / 3168.0;
    const A62: f64 = -355.0 / 33.0;
    const A63: f64 = 46732.0 / 5247.0;
    const A64: f64 = 49.0 / 176.0;
    const A65: f64 = -5103.0 / 18656.0;
    const B1: f64 = 35.0 / 384.0;
    const B2: f64 = 0.0;
    const B3: f64 = 500.0 / 1113.0;
    const B4: f64 = 125.0 / 192.0;
    const B5: f64 = -2187.0 / 6784.0;
    const B6: f64 = 11.0 / 84.0;
    const E1: f64 = 71.0 / 57600.0;
    const E2: f64 = 0.0;
    const E3: f64 = -71.0 / 16695.0;
    const E4: f64 = 71.0 / 1920.0;
    const E5: f64 = -17253.0 / 339200.0;
    const E6: f64 = 22.0 / 525.0;
    const E7: f64 = -1.0 / 40.0;

    /// y, Δy, h k1 - Δy, Δy - h k7 - (h k1 - Δy) and h Σ d_i k_i: the Hermite-like form
    /// that `interpolate` evaluates in θ and 1 - θ.
    #[inline(always)]
    fn dense<const N: usize>(
        h: f64,
        y: &[f64; N],
        y_new: &[f64; N],
        k1: &[f64; N],
        k: &[[f64; N]; 6],
        dense: &mut [[f64; N]; 5],
    ) {
        let [_, k3, k4, k5, k6, k7] = k;
        for j in 0..N {
            let dy = y_new[j] - y[j];
            let bspl = h * k1[j] - dy;
            dense[0][j] = y[j];
            dense[1][j] = dy;
            dense[2][j] = bspl;
            dense[3][j] = dy - h * k7[j] - bspl;
            dense[4][j] =
                h * (D1 * k1[j] + D3 * k3[j] + D4 * k4[j] + D5 * k5[j] + D6 * k6[j] + D7 * k7[j]);
        }
    }

    #[inline(always)]
    fn interpolate<const N: usize>(th: f64, dense: &[[f64; N]; 5], out: &mut [f64; N]) {
        let th1 = 1.0 - th;
        let d = dense;
        for j in 0..N {
            out[j] = d[0][j] + th * (d[1][j] + th1 * (d[2][j] + th * (d[3][j] + th1 * d[4][j])));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::adaptive::testing::*;
    use super::super::{AdaptiveParameters, Integrator, OdeSystem, Rk4};
    use super::*;

    #[test]
    fn tableau_is_consistent() {
        check_tableau::<DormandPrince>();
    }

    #[test]
    fn rk4_converges_at_fourth_order() {
        let e1 = (run(Rk4::new(0.02), 10.0) - exact(10.0)).abs();
        let e2 = (run(Rk4::new(0.01), 10.0) - exact(10.0)).abs();
        let order = (e1 / e2).log2();
        assert!((order - 4.0).abs() < 0.2, "observed order {order}");
    }

    #[test]
    fn dopri5_meets_its_tolerance_on_a_forced_oscillator() {
        check_tolerance::<DormandPrince>();
    }

    #[test]
    fn continuous_extension_is_accurate_between_steps() {
        check_continuous_extension::<DormandPrince>();
    }

    #[test]
    fn steps_at_the_limit_run_on_its_grid() {
        check_grid::<DormandPrince>();
    }

    #[test]
    fn a_change_of_regime_is_located_within_the_step() {
        check_located_regime_change::<DormandPrince>();
    }

    #[test]
    fn free_steps_ignore_the_interpolation_and_meet_the_tolerance() {
        let p = AdaptiveParameters {
            rtol: 1e-8,
            atol: 1e-10,
            max_step_s: 1.0,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        };
        let mut int = Dopri5::new(p);
        let (mut y, mut dy, mut out) = ([0.0, 0.0], [0.0; 2], [0.0; 2]);
        Forced.rhs(0.0, &y, &mut dy).unwrap();
        let mut t = 0.0;
        while t < 10.0 {
            t = int.step(&mut Forced, t, 10.0, &mut y, &mut dy).unwrap();
            int.interpolate(t - 1e-3, &mut out);
            assert!((out[0] - exact(t - 1e-3)).abs() < 1e-6);
        }
        assert!((y[0] - exact(10.0)).abs() < 1e-6, "{}", y[0] - exact(10.0));
        // steps are set by the tolerance alone (~250 here); landing on a 10 ms output grid
        // would take 1000
        assert!(int.stats().steps < 500, "{:?}", int.stats());
    }
}
