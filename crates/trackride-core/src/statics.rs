//! Static equilibrium on flat ground (MODEL.md §5, §9): the absolute balance of the hull
//! (heave, pitch, roll) and the 2n arms. Each arm is solved by a bracketed root search for a
//! given hull pose (its balance is monotone in γ over the travel), and the three hull balances
//! by Newton's method with a finite-difference Jacobian on top. The spring units enter through
//! their static law (`SpringLaw::static_torque_n_m`), whatever their kind.

use crate::error::StaticError;
use crate::suspension::{GasState, SpringLaw};
use crate::vehicle::{Station, StationId, Vehicle};

/// One station at static equilibrium.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticStation {
    pub id: StationId,
    /// ρ: total arm angle from the downward vertical, rad.
    pub arm_angle_rad: f64,
    /// N: pad contact force, N.
    pub wheel_load_n: f64,
    /// The spring unit's torque about the pivot, resisting bump, N m.
    pub spring_torque_n_m: f64,
    /// Gas state about which the ride law is written (hydro-gas units).
    pub gas: Option<GasState>,
    /// Gas pressure above atmospheric, Pa (hydro-gas units).
    pub gas_gauge_pressure_pa: Option<f64>,
    /// Resting on the rebound stop (ρ < α): a valid "topped out" state.
    pub topped_out: bool,
    /// The wheel carries no load at rest (N = 0): it hangs above the ground.
    pub hanging: bool,
    /// Wheel-centre rise above full rebound, L (cos α - cos ρ), m (negative when topped out).
    pub wheel_rise_m: f64,
    /// Wheel-centre rise left before the bump stop, L (cos ρ - cos γ_bump), m.
    pub bump_travel_m: f64,
}

/// The vehicle at rest on flat ground.
#[derive(Clone, Debug, PartialEq)]
pub struct StaticSolution {
    /// Z: CG height above the level at which the pads just touch the ground, m.
    pub heave_m: f64,
    /// θ_s, rad, positive nose-down.
    pub pitch_rad: f64,
    /// ϕ_s, rad, positive left side up.
    pub roll_rad: f64,
    pub stations: Vec<StaticStation>,
    /// Residuals of the 3 + 2n balances: 3 hull (N, N m, N m), then the arms (N m).
    pub residuals: Vec<f64>,
}

/// Pivot height above the touching level, h_k (MODEL.md §5).
fn pivot_height(v: &Vehicle, s: &Station, z: f64, theta: f64, phi: f64) -> f64 {
    z - s.pivot_below_cg_m - s.pivot_ahead_of_cg_m(&v.hull) * theta + s.lateral_offset_m * phi
}

fn pad_load(s: &Station, gamma: f64, h: f64) -> f64 {
    s.pad_stiffness_n_per_m * (s.arm_length_m * gamma.cos() - h).max(0.0)
}

/// Arm balance T_static - τ_stop - (N - m g) L sin γ, N m (MODEL.md §5, §9); infinite where
/// the unit cannot go.
fn arm_residual(v: &Vehicle, s: &Station, gamma: f64, h: f64) -> f64 {
    let n = pad_load(s, gamma, h);
    let Some(t) = s.spring.static_torque_n_m(gamma) else {
        return f64::INFINITY;
    };
    t - s.stops.torque_n_m(gamma)
        - (n - s.unsprung_mass_kg * v.gravity_m_s2) * s.arm_length_m * gamma.sin()
}

/// Arm angle in balance for pivot height h, by a bracketed search over the whole travel.
fn solve_arm(v: &Vehicle, s: &Station, h: f64) -> Result<f64, StaticError> {
    let lo = (s.stops.rebound_angle_rad - 0.3).max(1e-3);
    let hi = s
        .spring
        .travel_limit_rad()
        .map(|g| g - 1e-9)
        .unwrap_or(std::f64::consts::PI - 1e-6)
        .min(std::f64::consts::PI - 1e-6);
    let (f_lo, f_hi) = (arm_residual(v, s, lo, h), arm_residual(v, s, hi, h));
    if !(f_lo < 0.0 && f_hi > 0.0) {
        return Err(StaticError::Station {
            station: s.id.to_string(),
            cause: format!(
                "the arm balance has no root over its travel (residual {f_lo:.3e} N m at {:.1}°, {f_hi:.3e} N m at {:.1}°)",
                lo.to_degrees(),
                hi.to_degrees()
            ),
        });
    }
    Ok(increasing_root(lo, hi, f_lo, f_hi, |g| {
        arm_residual(v, s, g, h)
    }))
}

/// The root of `f`, increasing through zero on [lo, hi] (f_lo < 0 < f_hi), to a few ulp:
/// regula falsi with the Illinois modification (superlinear; the kinks of a stop contact or
/// lift-off only slow it), halving where the secant crawls.
/// About a dozen evaluations where bisection takes 55.
fn increasing_root(
    mut lo: f64,
    mut hi: f64,
    mut f_lo: f64,
    mut f_hi: f64,
    mut f: impl FnMut(f64) -> f64,
) -> f64 {
    // which end moved last (-1 low, 1 high) and how many times running; the bracket's width
    // two iterations back
    let (mut side, mut run) = (0i8, 0u32);
    let mut widths = [f64::INFINITY; 2];
    for _ in 0..200 {
        let width = hi - lo;
        let tol = 2.0 * f64::EPSILON * lo.abs().max(hi.abs());
        if width <= 2.0 * tol {
            break; // a few ulp: as far as the residual's rounding can tell
        }
        let mid = 0.5 * (lo + hi);
        let secant = lo - f_lo * width / (f_hi - f_lo);
        // where the secant has not halved the bracket in two tries it is crawling (a kink):
        // halve instead, so it never takes more than twice bisection's evaluations
        let crawling = width > 0.5 * widths[0];
        widths = [widths[1], width];
        // at least `tol` inside either end, so that a secant landing on the root from one
        // side is followed by a point just past it, which closes the bracket (as Brent's
        // method does)
        let x = if crawling || secant.is_nan() {
            mid
        } else {
            secant
        }
        .clamp(lo + tol, hi - tol);
        let fx = f(x);
        if fx == 0.0 {
            return x;
        }
        let moved = if fx < 0.0 { -1 } else { 1 };
        run = if moved == side { run + 1 } else { 1 };
        side = moved;
        if fx < 0.0 {
            (lo, f_lo) = (x, fx);
            if run >= 2 {
                f_hi *= 0.5; // Illinois: the stale end's value halved
            }
        } else {
            (hi, f_hi) = (x, fx);
            if run >= 2 {
                f_lo *= 0.5;
            }
        }
    }
    0.5 * (lo + hi)
}

/// Hull residuals [ΣN - W, pitch moment, roll moment] and the arm angles for a pose.
fn hull_residuals(v: &Vehicle, pose: [f64; 3]) -> Result<([f64; 3], Vec<f64>), StaticError> {
    let g = v.gravity_m_s2;
    let mut r = [-v.weight_n(), 0.0, 0.0];
    let mut gammas = Vec::with_capacity(v.stations.len());
    for s in &v.stations {
        let h = pivot_height(v, s, pose[0], pose[1], pose[2]);
        let gamma = solve_arm(v, s, h)?;
        gammas.push(gamma);
        let n = pad_load(s, gamma, h);
        let net = n - s.unsprung_mass_kg * g;
        r[0] += n;
        r[1] += net * (s.pivot_ahead_of_cg_m(&v.hull) - s.arm_length_m * gamma.sin());
        r[2] += net * s.lateral_offset_m;
    }
    Ok((r, gammas))
}

fn norm(r: &[f64; 3], weight: f64) -> f64 {
    // forces in N, moments in N m over a 1 m lever: all relative to the weight
    (r[0].abs().max(r[1].abs()).max(r[2].abs())) / weight
}

/// Solve the static equilibrium. Fails, naming the station, when an arm cannot balance its
/// load inside its travel or rests on its bump stop.
pub fn solve(v: &Vehicle) -> Result<StaticSolution, StaticError> {
    let w = v.weight_n();
    // Heave first, level hull: ΣN falls monotonically as the hull rises. Bisection (the ends
    // of the bracket may have no arm balance) to a micrometre; Newton polishes below.
    let (mut z_lo, mut z_hi) = (-2.0, 2.0);
    while z_hi - z_lo > 1e-6 {
        let z = 0.5 * (z_lo + z_hi);
        let (r, _) = hull_residuals(v, [z, 0.0, 0.0])?;
        if r[0] > 0.0 {
            z_lo = z;
        } else {
            z_hi = z;
        }
    }
    let mut pose = [0.5 * (z_lo + z_hi), 0.0, 0.0];
    let (mut r, mut gammas) = hull_residuals(v, pose)?;
    // a CG outside the wheelbase has no equilibrium: the vehicle would tip
    let wheel_x = v
        .stations
        .iter()
        .zip(&gammas)
        .map(|(s, g)| s.pivot_from_rear_m - s.arm_length_m * g.sin());
    let (rear, front) = wheel_x.fold((f64::MAX, f64::MIN), |(a, b), x| (a.min(x), b.max(x)));
    let cg = v.hull.cg_from_rear_m;
    if !(rear < cg && cg < front) {
        return Err(StaticError::Hull(format!(
            "the CG (hull.cg_from_rear_m = {cg} m) is not between the rear and front wheel centres ({rear:.3} to {front:.3} m from the hull's rear end at rest): the vehicle would tip over"
        )));
    }
    let tol = 1e-13;
    let mut iterations = 0;
    while norm(&r, w) > tol {
        iterations += 1;
        if iterations > 60 {
            return Err(StaticError::Hull(format!(
                "Newton's method did not converge (relative residual {:.2e})",
                norm(&r, w)
            )));
        }
        let mut jac = [[0.0; 3]; 3];
        for j in 0..3 {
            let step = 1e-7;
            let mut p = pose;
            p[j] += step;
            let (rp, _) = hull_residuals(v, p)?;
            p[j] = pose[j] - step;
            let (rm, _) = hull_residuals(v, p)?;
            for i in 0..3 {
                jac[i][j] = (rp[i] - rm[i]) / (2.0 * step);
            }
        }
        let dx = Some(crate::eom::solve3(&jac, &[-r[0], -r[1], -r[2]]))
            .filter(|x| x.iter().all(|v| v.is_finite()))
            .ok_or_else(|| {
                StaticError::Hull("singular Jacobian: the hull is not supported".into())
            })?;
        let mut lambda = 1.0;
        loop {
            let trial = [
                pose[0] + lambda * dx[0],
                pose[1] + lambda * dx[1],
                pose[2] + lambda * dx[2],
            ];
            let (rt, gt) = hull_residuals(v, trial)?;
            if norm(&rt, w) < norm(&r, w) || lambda < 1e-4 {
                pose = trial;
                r = rt;
                gammas = gt;
                break;
            }
            lambda *= 0.5;
        }
        if lambda < 1e-4 && norm(&r, w) > 1e-9 {
            return Err(StaticError::Hull(format!(
                "line search stalled at relative residual {:.2e}",
                norm(&r, w)
            )));
        }
        if lambda < 1e-4 {
            break;
        }
    }

    let mut residuals = Vec::with_capacity(3 + v.stations.len());
    residuals.extend_from_slice(&r);
    let mut stations = Vec::with_capacity(v.stations.len());
    for (k, s) in v.stations.iter().enumerate() {
        let gamma = gammas[k];
        let stops = &s.stops;
        if stops.on_bump(gamma) {
            let remedy = match s.spring.kind() {
                "hydro-gas" => "the charging pressure is too low for the load",
                _ => {
                    "the bar is too soft for the load (raise bar_rate_n_m_per_rad or lower bar_free_angle_deg)"
                }
            };
            return Err(StaticError::Station {
                station: s.id.to_string(),
                cause: format!(
                    "the arm rests on its bump stop at {:.1}° (γ_bump = {:.1}°): {remedy}",
                    gamma.to_degrees(),
                    stops.bump_angle_rad.to_degrees()
                ),
            });
        }
        let h = pivot_height(v, s, pose[0], pose[1], pose[2]);
        residuals.push(arm_residual(v, s, gamma, h));
        let gas = s.spring.as_hydro_gas().map(|u| u.static_state(gamma));
        let gauge = s
            .spring
            .as_hydro_gas()
            .zip(gas)
            .map(|(u, g)| g.pressure_pa - u.atmospheric_pressure_pa);
        let l = s.arm_length_m;
        let wheel_load_n = pad_load(s, gamma, h);
        stations.push(StaticStation {
            id: s.id,
            arm_angle_rad: gamma,
            wheel_load_n,
            spring_torque_n_m: s
                .spring
                .static_torque_n_m(gamma)
                .expect("the arm balance lies inside the unit's travel"),
            gas,
            gas_gauge_pressure_pa: gauge,
            topped_out: stops.on_rebound(gamma),
            hanging: wheel_load_n == 0.0,
            wheel_rise_m: l * (stops.rebound_angle_rad.cos() - gamma.cos()),
            bump_travel_m: l * (gamma.cos() - stops.bump_angle_rad.cos()),
        });
    }
    Ok(StaticSolution {
        heave_m: pose[0],
        pitch_rad: pose[1],
        roll_rad: pose[2],
        stations,
        residuals,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::{CASE_B_PRESSURES_BAR, PerStation, VehicleSpec};

    fn check_residuals(v: &Vehicle, sol: &StaticSolution) {
        let w = v.weight_n();
        for (i, r) in sol.residuals.iter().enumerate() {
            assert!(
                r.abs() < 1e-9 * w,
                "balance {i}: residual {r} N (weight {w} N)"
            );
        }
        let sum: f64 = sol.stations.iter().map(|s| s.wheel_load_n).sum();
        assert!((sum - w).abs() < 1e-9 * w, "loads sum to {sum}, weight {w}");
    }

    /// The Illinois iteration finds bisection's root (to a few ulp) in far fewer
    /// evaluations, kinks included.
    #[test]
    fn illinois_root_matches_bisection_in_few_evaluations() {
        // (the function, and a bracket)
        type Case = (fn(f64) -> f64, f64, f64);
        let cases: [Case; 3] = [
            (|x| x * x * x - 2.0, 0.0, 3.0),
            (|x| (x - 1.0).max(0.0) * 1e4 + x - 1.2, 0.0, 2.0),
            (|x| (x - 0.7).sin() + 1e-3 * (x - 0.7), -0.5, 1.5),
        ];
        for (f, lo, hi) in cases {
            let (mut a, mut b) = (lo, hi);
            loop {
                let m = 0.5 * (a + b);
                if m <= a || m >= b {
                    break;
                }
                if f(m) < 0.0 { a = m } else { b = m }
            }
            let mut calls = 0;
            let x = increasing_root(lo, hi, f(lo), f(hi), |x| {
                calls += 1;
                f(x)
            });
            assert!((x - a).abs() <= 4.0 * f64::EPSILON * a.abs(), "{x} vs {a}");
            assert!(calls <= 20, "{calls} evaluations");
        }
    }

    #[test]
    fn paper_cases_balance_to_machine_precision() {
        for spec in [
            VehicleSpec::default(),
            VehicleSpec::paper(CASE_B_PRESSURES_BAR),
        ] {
            let v = spec.validate().unwrap();
            let sol = solve(&v).unwrap();
            check_residuals(&v, &sol);
            for s in &sol.stations {
                assert!(!s.topped_out, "{} topped out", s.id);
                assert!(s.bump_travel_m > 0.0);
            }
        }
    }

    #[test]
    fn symmetric_vehicle_has_zero_static_roll() {
        let mut spec = VehicleSpec::default();
        spec.hull.cg_from_left_m = spec.hull.track_width_m / 2.0;
        let v = spec.validate().unwrap();
        let sol = solve(&v).unwrap();
        check_residuals(&v, &sol);
        assert!(sol.roll_rad.abs() < 1e-12, "roll {}", sol.roll_rad);
        for i in 0..7 {
            let (l, r) = (&sol.stations[i], &sol.stations[i + 7]);
            assert!((l.wheel_load_n - r.wheel_load_n).abs() < 1e-6 * l.wheel_load_n);
        }
    }

    #[test]
    fn higher_charging_pressure_lowers_the_arms() {
        let a = solve(&VehicleSpec::default().validate().unwrap()).unwrap();
        let b = solve(&VehicleSpec::paper(CASE_B_PRESSURES_BAR).validate().unwrap()).unwrap();
        for k in 0..a.stations.len() {
            assert!(b.stations[k].arm_angle_rad < a.stations[k].arm_angle_rad);
        }
        assert!(b.heave_m > a.heave_m);
    }

    #[test]
    fn very_high_pressure_tops_out_and_is_reported() {
        let mut spec = VehicleSpec::default();
        spec.suspension.charging_pressure_bar = Some(PerStation::uniform(200.0));
        let v = spec.validate().unwrap();
        let sol = solve(&v).unwrap();
        check_residuals(&v, &sol);
        assert!(sol.stations.iter().all(|s| s.topped_out));
    }

    #[test]
    fn too_low_pressure_names_the_station() {
        let mut spec = VehicleSpec::default();
        spec.suspension.charging_pressure_bar = Some(PerStation::uniform(15.0));
        let v = spec.validate().unwrap();
        let e = solve(&v).unwrap_err();
        let StaticError::Station { station, cause } = &e else {
            panic!("{e}")
        };
        assert!(cause.contains("bump stop"), "{e}");
        assert!(
            v.stations.iter().any(|s| &s.id.to_string() == station),
            "{e}"
        );
    }
}
