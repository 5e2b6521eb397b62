//! Convergence of the default integration settings: tightening the default
//! adaptive method's tolerances ten times, or halving the RK4 step, changes each Table-2 RMS
//! value by < 0.5 %.
//!
//! On the paper's default road (class H level, σ² = 0.064 m²) the tank flies and its response
//! is chaotic: nearby trajectories separate with an e-folding time of about 1.2 s, so RMS values
//! over 40 s carry a 1-2 % statistical scatter between *any* two integrator settings, however
//! tight. There convergence is checked at tight tolerances over the first 8 s, before the
//! separation grows (at the default tolerance the runs part within that window); on a drivable
//! class-E-level road the default settings are checked over the full 40 s.

mod common;
use common::*;
use trackride_core::IntegratorChoice;
use trackride_core::vehicle::VehicleSpec;

fn assert_close(coarse: &trackride_core::Summary, fine: &trackride_core::Summary, what: &str) {
    for ((name, a), (_, b)) in rms_values(coarse).iter().zip(rms_values(fine).iter()) {
        let rel = (a / b - 1.0).abs();
        eprintln!("{what}: {name} {a:.6} vs {b:.6} ({:.4} %)", rel * 100.0);
        assert!(
            rel < 0.005,
            "{what}: {name} changes by {:.3} % ({a} vs {b})",
            rel * 100.0
        );
    }
}

#[test]
fn default_tolerance_is_converged_on_a_drivable_road() {
    let p = prepared(VehicleSpec::default());
    let road = terrain(MODERATE_ROAD, 420.0);
    let (a, _) = run(&p, &road, &params(40.0, default_integrator()));
    let (b, _) = run(&p, &road, &params(40.0, tighter(default_integrator())));
    assert_close(
        &a,
        &b,
        "default settings vs tenfold tighter, class-E road, 40 s",
    );
}

#[test]
fn rk4_step_halving_is_converged_on_a_drivable_road() {
    let p = prepared(VehicleSpec::default());
    let road = terrain(MODERATE_ROAD, 420.0);
    let (a, _) = run(
        &p,
        &road,
        &params(40.0, IntegratorChoice::Rk4 { step_s: 0.002 }),
    );
    let (b, _) = run(
        &p,
        &road,
        &params(40.0, IntegratorChoice::Rk4 { step_s: 0.001 }),
    );
    assert_close(&a, &b, "rk4 2 ms vs 1 ms, class-E road, 40 s");
}

#[test]
fn tight_tolerances_converge_on_the_paper_road_before_chaos() {
    let p = prepared(VehicleSpec::default());
    let road = terrain("", 100.0); // the scenario defaults: the paper's road
    // Trajectories separate exponentially here, so only tight tolerances keep two runs together
    // for 8 s: at the default tolerance they part within the window whatever the step limits.
    let (a, _) = run(&p, &road, &params(8.0, default_method(1e-6)));
    let (b, _) = run(&p, &road, &params(8.0, default_method(1e-7)));
    // the window is full of the non-smooth events the adaptive method must step through
    let contacts: u64 = a
        .stations
        .iter()
        .map(|c| c.bump_stop_count + c.rebound_stop_count + c.lift_off_count)
        .sum();
    assert!(
        contacts > 50,
        "expected stop contacts and lift-off on the paper road, got {contacts}"
    );
    assert_close(&a, &b, "default method at 1e-6 vs 1e-7, paper road, 8 s");
}
